"""Stage `report`: figures byte-stable from fixed metrics files; results.md puts ours beside the paper's."""
import json
import shutil
from pathlib import Path

import pytest

SPLITS = ("gpsr2024_seen", "gpsr2024_unseen", "alfred_valid_seen", "alfred_valid_unseen")
FIGURES = ("fig3_generalization.png", "fig4_wer.png", "fig5_ablation.png")
EVERY_SPLIT = ["eval.splits=${splits.all}", "eval.operator_splits=${splits.operator}",
               "noise.eval_splits=${splits.test}", "noise.spoken.splits=${splits.test}"]


def _m(sr: float, n: int = 20, **extra: float) -> dict:
    return {"n": n, "sr": sr, "gc": sr, "ec": sr, "empty": 1 - sr, "sr_or_empty": 1.0, "action_success": sr,
            "invalid": 0.0, **extra}


def _write(path: Path, data) -> None:
    path.parent.mkdir(parents=True, exist_ok=True)
    path.write_text(json.dumps(data))


def _point(metrics: Path, planner: str, adaptation: str, split: str, level, data: dict) -> None:
    """A point file as stage `evaluate` writes it: its identity, then its metrics (the file name is not read)."""
    name = level if isinstance(level, str) else f"wer_{level:.1f}"
    _write(metrics / "eval" / f"{planner}-{adaptation}" / f"{split}-{name}.json",
           {"model": "none" if planner == "rule" else "tiny", "planner": planner, "adaptation": adaptation,
            "wer": level, "split": split, "sample_size": data["n"], **data})


def _fixed_metrics(reports: Path, llm: bool) -> None:
    metrics = reports / "metrics"
    for s in SPLITS:
        _point(metrics, "rule", "none", s, "clean",
               {**_m(1.0 if s.startswith("gpsr") else 0.0), "by_task_type": {"bring_me": _m(1.0, n=5)}})
    for s in SPLITS[:2]:
        _point(metrics, "rule", "none", s, "spoken", _m(0.6, n=10))
    _write(metrics / "asr.json", {s: {"wer_first": 0.09} for s in SPLITS[:2]})
    for split in SPLITS[:2]:
        for wer, sr in ((0.0, 1.0), (0.3, 0.12)):
            _point(metrics, "rule", "none", split, wer, _m(sr))
    if llm:
        for split, sr in zip(SPLITS, (0.75, 0.65, 0.5, 0.45)):
            _point(metrics, "llm", "lora_gcd", split, "clean", _m(sr))
        for split in SPLITS[:2]:
            for adaptation, sr in (("lora_gcd", 0.6), ("gcd", 0.05)):
                for wer in (0.0, 0.3):
                    _point(metrics, "llm", adaptation, split, wer, _m(sr - wer / 3, invalid=0.1))
        _point(metrics, "llm", "lora_gcd", "gpsr2024_seen", "spoken", _m(0.4, n=10))
        _point(metrics, "rule", "none", "operator_gpsr2018", "clean",
               {**_m(0.114, n=317), "by_task_type": {"egpsr/count_objects": _m(0.2, n=7)}})
        _point(metrics, "llm", "lora_gcd", "operator_gpsr2018", "clean", _m(0.375, n=24))


def _cfg(root: Path, reports: Path):
    from hydra import compose, initialize_config_dir
    from hydra.core.global_hydra import GlobalHydra

    GlobalHydra.instance().clear()
    with initialize_config_dir(str(root / "conf"), version_base=None):
        # the fixed metrics cover every split: the report's split lists as committed, not smoke's one per arena
        cfg = compose("config", overrides=["profile=smoke", f"paths.reports={reports}", *EVERY_SPLIT])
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
    for s in SPLITS:
        _point(second / "metrics", "rule", "none", s, "clean", _m(0.5))
    build(_cfg(root, second))
    assert (first / "figures" / FIGURES[0]).read_bytes() != (second / "figures" / FIGURES[0]).read_bytes()

    ours = {c.name: c for c in built["comparisons"]}
    assert ours["sr_rule_clean"].ours == 1.0 and ours["sr_rule_clean"].n == [20, 20]
    assert ours["sr_rule_wer_03"].ours == pytest.approx(0.12)
    saved = json.loads((first / "metrics" / "paper_comparison.json").read_text())
    assert saved["sr_rule_clean"] == {"paper": 1.0, "ours": 1.0, "n": 40, "ci95": [0.9124, 1.0], "verdict": "reproduced"}
    text = (first / "results.md").read_text()
    baseline = (first / "tables" / "baseline.md").read_text()
    assert baseline.startswith("# Rule-based baseline\n") and "## gpsr2024_seen under simulated ASR errors" in baseline
    assert "| 0.3 | 20 | 0.120 |" in baseline and "| gpsr2024_seen | 10 | 0.600 |" in baseline   # WER, spoken
    assert "## gpsr2024_seen by task type" in baseline and "alfred_valid_seen by task type" not in baseline
    assert json.loads((first / "plots" / "baseline_wer.json").read_text())[1] == {
        "split": "gpsr2024_seen", "wer": 0.3, **_m(0.12)}
    assert json.loads((first / "tables" / "baseline_by_task_type.json").read_text())["gpsr2024_seen"] == \
        {"bring_me": _m(1.0, n=5)}
    assert (first / "figures" / "baseline_wer.png").read_bytes()[:4] == b"\x89PNG"
    assert "profile `smoke`" in text and "Measured" in text and "CPUs" in text
    if llm:
        assert ours["sr_robocup"].ours == pytest.approx(0.70)
        assert ours["drop_unseen_robocup"].ours == pytest.approx(0.10)
        assert ours["sr_llm_wer_03"].ours == pytest.approx(0.5)
        assert ours["sr_or_empty_min"].ours == 1.0
        assert "The LLM rows are not yet produced" not in text
        # the project's targets (targets.yaml): met, within the interval (n = 20 cannot tell), missed, not yet
        bar = saved["targets"]
        assert bar["sr_gpsr2024_seen_clean"] == {"target": 0.7, "ours": 0.75, "n": 20, "status": "met"}
        assert bar["sr_alfred_valid_seen"]["status"] == "within the interval"
        assert bar["ambition_gpsr2024"]["status"] == "missed" and bar["ambition_gpsr2024"]["n"] == 40
        assert bar["empty_wer_1"]["status"] is None and bar["empty_wer_1"]["ours"] is None
        # operator commands within 5 points of the generated split of the same arena: 0.375 - 0.75 is far below
        gap = bar["operator_gap_gpsr2018"]
        assert gap["ours"] == pytest.approx(-0.375) and gap["n"] == 44 and gap["status"] == "missed"
        assert "## Our targets for the shipped planner" in text and "| SR ALFRED valid seen | 55.0 % | 50.0 %" in text
        assert "| llm operator_gpsr2018 | 24 | 0.375 [0.21, 0.57] |" in text
        assert "| rule operator_gpsr2018 | 317 | 0.114 [0.08, 0.15] |" in text
        rows = json.loads((first / "plots" / "fig5_ablation.json").read_text())
        assert [r["adaptation"] for r in rows] == ["gcd", "lora_gcd", "rule-based"]
        wer_rows = json.loads((first / "plots" / "fig4_wer.json").read_text())
        spoken = [r for r in wer_rows if r.get("spoken")]
        assert {(r["planner"], r["split"], r["n"], r["sr"]) for r in spoken} >= {("llm", "gpsr2024_seen", 10, 0.4)}
        assert all(r["wer"] == 0.09 for r in spoken)       # drawn at the recogniser's measured WER
        assert all(r["sr_ci95"][0] <= r["sr"] <= r["sr_ci95"][1] for r in wer_rows)   # the error bars
        assert "| llm gpsr2024_seen spoken (measured WER 0.090) | 10 | 0.400 [0.17, 0.69] |" in text
        operator = (first / "tables" / "operator.md").read_text()
        assert operator.startswith("# Planners on the held-out operator commands\n")
        assert "| operator_gpsr2018 | 317 | 0.114 |" in operator and "| operator_gpsr2018 | 24 | 0.375 |" in operator
        assert "## rule, operator_gpsr2018 by task type" in operator and "| egpsr/count_objects | 7 |" in operator
    else:
        assert ours["sr_robocup"].ours is None and "evaluate_llm_clean" in ours["sr_robocup"].missing
        assert "The LLM rows are not yet produced" in text
        assert "operator splits" not in text          # no operator points: no section
        rows = json.loads((first / "plots" / "fig4_wer.json").read_text())
        assert {r["planner"] for r in rows} == {"rule"}


def test_paper_results_are_cited_and_never_ours():
    from voiceplan.reporting.paper import load_paper

    paper = load_paper()
    assert len(paper["claims"]) >= 8
    for name, claim in paper["claims"].items():
        assert claim["cite"].startswith(("Sec.", "Abstract", "Fig.")), name
        assert 0.0 <= claim["value"] <= 1.0 and claim["ours"]["source"] in ("llm", "rule", "eval"), name


def test_a_point_is_known_by_its_fields_not_its_file_name(tmp_path):
    from voiceplan.reporting.measured import Measured

    metrics = tmp_path / "metrics"
    _write(metrics / "eval" / "somewhere" / "else.json",
           {"planner": "rule", "adaptation": "none", "split": "gpsr2024_seen", "wer": 0.30000001, **_m(0.2)})
    _write(metrics / "eval" / "rule-none" / "gpsr2024_seen-spoken.json",
           {"planner": "rule", "adaptation": "none", "split": "gpsr2024_seen", "wer": "spoken", **_m(0.6, n=10)})
    measured = Measured.load(metrics)
    assert measured.point("rule", "none", "gpsr2024_seen", 0.3)["sr"] == 0.2
    assert measured.levels("rule", "none", "gpsr2024_seen") == [0.3]     # the spoken point is no WER level
    assert measured.spoken("rule", "none", "gpsr2024_seen")["n"] == 10
    _write(metrics / "eval" / "rule-none" / "gpsr2024_seen-wer_0.5.json", _m(0.1))
    with pytest.raises(ValueError, match="gpsr2024_seen-wer_0.5.json: not an evaluation point file"):
        Measured.load(metrics)
