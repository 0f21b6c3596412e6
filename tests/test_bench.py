"""`make bench`'s command line: a wrong adapter is one clear line, before any model loads."""
import pytest

from voiceplan.bench.run import main


def test_planner_bench_rejects_a_missing_adapter(tmp_path, capsys):
    with pytest.raises(SystemExit) as exc:
        main(["planner", "--adapter", str(tmp_path / "nowhere"), "--out", str(tmp_path / "bench")])
    assert "no trained adapter" in str(exc.value) and "stage train" in str(exc.value)
    assert not (tmp_path / "bench").exists()


def test_unknown_benchmark_is_a_usage_error(capsys):
    with pytest.raises(SystemExit) as exc:
        main(["nonsense"])
    assert exc.value.code == 2 and "unknown benchmark" in capsys.readouterr().err
