"""Stage `report`: figures byte-stable from fixed metrics files; results.md puts ours beside the paper's."""
import json
import shutil
from pathlib import Path

import pytest

SPLITS = ("gpsr2024_seen", "gpsr2024_unseen", "alfred_valid_seen", "alfred_valid_unseen")
FIGURES = ("fig3_generalization.png", "fig4_wer.png", "fig5_ablation.png")


def _m(sr: float, n: int = 20, **extra: float) -> dict:
    return {"n": n, "sr": sr, "gc": sr, "ec": sr, "empty": 1 - sr, "sr_or_empty": 1.0, "action_success": sr,
            "invalid": 0.0, **extra}


def _write(path: Path, data) -> None:
    path.parent.mkdir(parents=True, exist_ok=True)
    path.write_text(json.dumps(data))


def _fixed_metrics(reports: Path, llm: bool) -> None:
    metrics = reports / "metrics"
    _write(metrics / "baseline.json", {s: _m(1.0 if s.startswith("gpsr") else 0.0) for s in SPLITS})
    _write(metrics / "baseline_wer.json", {s: {"0.0": _m(1.0), "0.3": _m(0.1)} for s in SPLITS[:2]})
    _write(metrics / "baseline_spoken.json", {s: _m(0.6, n=10) for s in SPLITS[:2]})
    _write(metrics / "asr.json", {s: {"wer_first": 0.09} for s in SPLITS[:2]})
    for split in SPLITS[:2]:
        for wer, sr in ((0.0, 1.0), (0.3, 0.12)):
            _write(metrics / "eval" / "rule-none" / f"{split}-wer_{wer:.1f}.json", _m(sr))
    if llm:
        _write(metrics / "llm.json", {"gpsr2024_seen": _m(0.75), "gpsr2024_unseen": _m(0.65),
                                      "alfred_valid_seen": _m(0.5), "alfred_valid_unseen": _m(0.45)})
        for split in SPLITS[:2]:
            for adaptation, sr in (("lora_gcd", 0.6), ("gcd", 0.05)):
                for wer in (0.0, 0.3):
                    _write(metrics / "eval" / f"llm-{adaptation}" / f"{split}-wer_{wer:.1f}.json",
                           _m(sr - wer / 3, invalid=0.1))
        _write(metrics / "eval" / "llm-lora_gcd" / "gpsr2024_seen-spoken.json", _m(0.4, n=10))
        _write(metrics / "operator.json", {"rule": {"operator_gpsr2018": _m(0.114, n=317)},
                                           "llm": {"operator_gpsr2018": _m(0.375, n=24)}})


def _cfg(root: Path, reports: Path):
    from hydra import compose, initialize_config_dir
    from hydra.core.global_hydra import GlobalHydra

    GlobalHydra.instance().clear()
    with initialize_config_dir(str(root / "conf"), version_base=None):
        cfg = compose("config", overrides=["profile=smoke", f"paths.reports={reports}"])
    GlobalHydra.instance().clear()
    return cfg


@pytest.mark.parametrize("llm", [False, True])
def test_report_figures_are_byte_stable_and_follow_the_metrics(root, tmp_path, llm):
    from voiceplan.pipeline.report import build

    first, second = tmp_path / "a", tmp_path / "b"
    _fixed_metrics(first, llm)
    shutil.copytree(first / "metrics", second / "metrics")
    built = build(_cfg(root, first))
    build(_cfg(root, second))
    for name in FIGURES:
        assert (first / "figures" / name).read_bytes() == (second / "figures" / name).read_bytes(), name
    # a changed number changes the figure: the figures are drawn from the files
    _write(second / "metrics" / "baseline.json", {s: _m(0.5) for s in SPLITS})
    build(_cfg(root, second))
    assert (first / "figures" / FIGURES[0]).read_bytes() != (second / "figures" / FIGURES[0]).read_bytes()

    ours = {c.name: c for c in built["comparisons"]}
    assert ours["sr_rule_clean"].ours == 1.0 and ours["sr_rule_clean"].n == [20, 20]
    assert ours["sr_rule_wer_03"].ours == pytest.approx(0.12)
    saved = json.loads((first / "metrics" / "paper_comparison.json").read_text())
    assert saved["sr_rule_clean"] == {"paper": 1.0, "ours": 1.0, "n": 40}
    text = (first / "results.md").read_text()
    assert "profile `smoke`" in text and "Measured" in text and "CPUs" in text
    if llm:
        assert ours["sr_robocup"].ours == pytest.approx(0.70)
        assert ours["drop_unseen_robocup"].ours == pytest.approx(0.10)
        assert ours["sr_llm_wer_03"].ours == pytest.approx(0.5)
        assert ours["sr_or_empty_min"].ours == 1.0
        assert "The LLM rows are not yet produced" not in text
        assert "| llm operator_gpsr2018 | 24 | 0.375 |" in text and "| rule operator_gpsr2018 | 317 | 0.114 |" in text
        rows = json.loads((first / "plots" / "fig5_ablation.json").read_text())
        assert [r["adaptation"] for r in rows] == ["gcd", "lora_gcd", "rule-based"]
        wer_rows = json.loads((first / "plots" / "fig4_wer.json").read_text())
        spoken = [r for r in wer_rows if r.get("spoken")]
        assert {(r["planner"], r["split"], r["n"], r["sr"]) for r in spoken} >= {("llm", "gpsr2024_seen", 10, 0.4)}
        assert all(r["wer"] == 0.09 for r in spoken)       # drawn at the recogniser's measured WER
        assert "| llm gpsr2024_seen spoken (measured WER 0.090) | 10 | 0.400 |" in text
    else:
        assert ours["sr_robocup"].ours is None and "llm.json" in ours["sr_robocup"].missing
        assert "The LLM rows are not yet produced" in text
        assert "operator splits" not in text          # no operator.json: no section
        rows = json.loads((first / "plots" / "fig4_wer.json").read_text())
        assert {r["planner"] for r in rows} == {"rule"}


def test_paper_results_are_cited_and_never_ours():
    from voiceplan.reporting.paper import load_paper

    paper = load_paper()
    assert len(paper["claims"]) >= 8
    for name, claim in paper["claims"].items():
        assert claim["cite"].startswith(("Sec.", "Abstract", "Fig.")), name
        assert 0.0 <= claim["value"] <= 1.0 and claim["ours"]["source"] in ("llm", "rule", "eval"), name
