"""`make bench`'s robot benchmark (issue 36 item 7) on the rule parser and Whisper tiny.en, two commands: every
field is written, the WAVs are planned in a fresh process, and the load test stops by itself whatever the server
does (the numbers are the real run's business; here the path and the record's shape)."""
from __future__ import annotations

import dataclasses
import json
import os
import sys
import threading
from pathlib import Path
from typing import Any

import pytest

from voiceplan.bench.robot import RobotBench, child_env, robot_settings
from voiceplan.bench.service_load import LoadBounds, load_test

HERE = Path(__file__).resolve().parent
sys.path.insert(0, str(HERE.parent / "llm"))
sys.path.insert(0, str(HERE.parent / "asr"))
from speech_marks import needs_espeak, needs_tiny  # noqa: E402  (the speech tests' own markers)
from test_planner_bench import bench_data  # noqa: E402,F401  (the planner benchmark's split of 4 commands)

HANG_GUARD_S = 300   # not a timing assert: a bench that never returns fails here instead of hanging the suite


def small(**changes: Any) -> RobotBench:
    """robot.yaml cut down to two commands, the rule parser, tiny.en, 1 and 2 clients of 2 requests."""
    shipped = robot_settings()
    service = dataclasses.replace(shipped.service, clients=(1, 2), requests_per_client=2, start_timeout_s=120,
                                  time_limit_s=120, request_timeout_s=60, stop_timeout_s=60)
    return dataclasses.replace(shipped, **{"commands": 2, "planners": ("rule",), "asr": "tiny", "service": service,
                                           "wav_time_limit_s": 240, **changes})


def within_guard(work: Any) -> Any:
    """`work()` on a thread, its result or its exception; fails if it is still running after HANG_GUARD_S."""
    box: dict[str, Any] = {}

    def run() -> None:
        try:
            box["out"] = work()
        except BaseException as exc:   # re-raised on the test's thread
            box["error"] = exc

    thread = threading.Thread(target=run, daemon=True)
    thread.start()
    thread.join(HANG_GUARD_S)
    assert not thread.is_alive(), "the benchmark did not stop by itself"
    if "error" in box:
        raise box["error"]
    return box["out"]


def test_the_shipped_settings_are_read_whole(tmp_path: Path) -> None:
    shipped = robot_settings()
    assert shipped.planners == ("llm", "cascade") and shipped.service.clients == (1, 8)
    assert shipped.asr == "base" and shipped.split == "gpsr2024_unseen"
    bad = tmp_path / "robot.yaml"
    text = (Path(__file__).resolve().parents[2] / "src/voiceplan/bench/robot.yaml").read_text(encoding="utf-8")
    bad.write_text(text + "threads: 3\n", encoding="utf-8")
    with pytest.raises(ValueError, match="robot.yaml.*threads"):
        robot_settings(bad)


@needs_espeak
@needs_tiny
def test_every_field_is_written_from_a_fresh_process(bench_data: Path, tmp_path: Path, monkeypatch) -> None:
    import voiceplan.asr.settings
    import voiceplan.bench.robot
    import voiceplan.planners.cli
    from voiceplan.bench.run import main

    def not_here(*args: Any, **kwargs: Any) -> Any:
        raise AssertionError("the WAVs must be recognised and planned in a fresh process, not the benchmark's")

    # the benchmark's own process may neither load a recogniser nor build a planner: only its children do
    monkeypatch.setattr(voiceplan.asr.settings, "recognizer", not_here)
    monkeypatch.setattr(voiceplan.planners.cli, "make_planner", not_here)
    monkeypatch.setattr(voiceplan.bench.robot, "robot_settings", lambda: small())
    within_guard(lambda: main(["robot", "--data", str(bench_data), "--out", str(tmp_path)]))
    report = json.loads((tmp_path / "robot.json").read_text(encoding="utf-8"))
    assert report["benchmark"] == "robot" and {"cpus", "load_average", "dtype_auto"} <= set(report["machine"])
    assert report["commands"] == 2 and report["split"] == "gpsr2024_unseen" and report["asr"]["model"] == "tiny.en"
    rule = report["planners"]["rule"]
    assert rule["planner_args"] == ["--planner", "rule"] and rule["adapter"] is None and rule["decoding"] is None
    wav = rule["wav_to_plan"]
    assert "skipped" not in wav and "failed" not in wav, wav
    assert wav["pid"] != os.getpid() and wav["planner"] == "rule" and wav["model"] == "none"
    assert wav["commands"] == 2 and wav["not_recognised"] == 0 and wav["asr_model"] == "tiny.en"
    for part in ("recognition", "planning", "total"):
        assert set(wav[part]) == {"p50_s", "p90_s", "max_s"} and wav[part]["p50_s"] <= wav[part]["p90_s"]
    assert wav["total"]["max_s"] >= wav["recognition"]["max_s"]
    assert set(wav["load_s"]) == {"recogniser", "planner"} and wav["spawn_to_ready_s"] > 0
    assert {"recognition_s", "planning_s", "total_s", "heard", "actions"} <= set(wav["first_command"])
    assert 0 <= wav["wer"] <= 1 and 0 <= wav["empty_plans"] <= 2
    service = rule["service"]
    assert service["health"]["planner"] == "rule" and service["first_request"]["outcome"] == "ok"
    assert set(service["clients"]) == {"1", "2"}
    for clients, level in service["clients"].items():
        assert level["requests"] == level["answered"] == 2 * int(clients), level
        assert level["timeouts"] == level["not_sent"] == level["errors"] == 0
        assert level["p50_s"] <= level["p90_s"] <= level["max_s"] and level["throughput_per_s"] > 0
    assert service["exit_code"] == 0 and service["stopped_cleanly"] and not service["time_limit_reached"]


@needs_espeak
@needs_tiny
def test_a_missing_model_is_skipped_in_both_parts(bench_data: Path, tmp_path: Path) -> None:
    from voiceplan.bench.robot import bench_robot

    settings = small(planners=("llm",), model=str(tmp_path / "no-model"))
    report = within_guard(lambda: bench_robot(bench_data, settings))
    assert "no-model" in report["skipped"]   # nothing was timed: the file says so first
    llm = report["planners"]["llm"]
    assert llm["planner_args"] == ["--planner", "llm", "--model", str(tmp_path / "no-model")]
    assert "no-model" in llm["wav_to_plan"]["skipped"], llm["wav_to_plan"]
    assert llm["service"]["skipped"].startswith("the server exited with 2 before serving: ")
    assert "no-model" in llm["service"]["skipped"]


def test_missing_data_is_skipped(tmp_path: Path) -> None:
    from voiceplan.bench.robot import bench_robot

    assert "no gpsr2024_unseen commands" in bench_robot(tmp_path, small())["skipped"]


def test_the_load_test_stops_by_itself_when_the_server_hangs() -> None:
    bounds = LoadBounds(clients=(1, 3), requests_per_client=2, start_timeout_s=60, time_limit_s=2,
                        request_timeout_s=1, stop_timeout_s=1)
    result = within_guard(lambda: load_test([sys.executable, str(HERE / "hung_server.py")], child_env(),
                                            ["go to the office"], bounds))
    assert result["health"]["planner"] == "hung" and result["first_request"]["outcome"] == "timeout"
    for clients, level in result["clients"].items():
        assert level["answered"] == 0 and level["requests"] == 2 * int(clients)
        assert level["timeouts"] + level["not_sent"] == level["requests"]
        assert level["p50_s"] is None and level["throughput_per_s"] == 0
    assert result["clients"]["3"]["not_sent"] == 6   # nothing is sent past the time limit
    assert result["time_limit_reached"]
    assert result["killed_after_stop_timeout"] and not result["stopped_cleanly"] and result["exit_code"] != 0


def test_a_server_that_never_listens_is_skipped_with_its_reason() -> None:
    bounds = LoadBounds(clients=(1,), requests_per_client=1, start_timeout_s=60, time_limit_s=5,
                        request_timeout_s=1, stop_timeout_s=5)
    exits = "import sys; print('voiceplan serve: error: no prepared model', file=sys.stderr); sys.exit(2)"
    result = within_guard(lambda: load_test([sys.executable, "-c", exits], child_env(), ["go"], bounds))
    assert result == {"skipped": "the server exited with 2 before serving: voiceplan serve: error: no prepared model",
                      "exit_code": 2, "killed_after_stop_timeout": False, "stopped_cleanly": False}
