"""voiceplan.evaluation: points know their files, a sweep builds one planner per split and scores every
point, and the report files take the shape every evaluation stage shares."""
from __future__ import annotations

from pathlib import Path

import pytest
import yaml
from omegaconf import OmegaConf

from voiceplan.datasets.example import Example
from voiceplan.evaluation import (EvalPoint, PointResult, configured_points, evaluate_planner, evaluate_points,
                                  write_reports)
from voiceplan.io import read_json, write_jsonl
from voiceplan.planners.base import PlanResult
from voiceplan.plans.schema import Plan, actions
from voiceplan.runner.params import compose_params
from voiceplan.world import goals as g
from voiceplan.world.state import Location, WorldObject, WorldState

BRING = actions({"action": "move_to", "destination": "counter"}, {"action": "pick", "object": "coke"},
                {"action": "move_to", "destination": "operator"}, {"action": "give", "person": "operator"})


def world() -> WorldState:
    return WorldState(arena="test", rooms=["hall", "kitchen"],
                      locations=[Location(name="door", room="hall"),
                                 Location(name="counter", room="kitchen", placement=True)],
                      objects=[WorldObject(id="coke_1", name="coke", category="drinks", location="counter")],
                      people=[], robot_location="door", operator_location="door")


def example(ex_id: str, command: str, split: str, hypotheses: list[str] | None = None) -> Example:
    return Example(id=ex_id, source="gpsr", split=split, task_type="bring_me", command=command, frame={},
                   plan=BRING, goals=[g.Holding(person="operator", object="coke")], world=world(), map={},
                   hypotheses=hypotheses or [])


class KnownCommands:
    """Plans the commands it was given, refuses the rest: a planner whose scores the test can predict."""

    name = "known"

    def __init__(self, known: dict[str, Plan]) -> None:
        self.known = known
        self.heard: list[list[str]] = []

    def plan(self, hypotheses: list[str], semantic_map: dict | None = None) -> PlanResult:
        self.heard.append(hypotheses)
        if hypotheses[0] in self.known:
            return PlanResult(list(self.known[hypotheses[0]].actions))
        return PlanResult(reason="unknown command")


@pytest.fixture()
def cfg(tmp_path: Path):
    cfg = OmegaConf.create({
        "data": {"commands": {"splits": {"gen": {}}, "out_dir": str(tmp_path / "commands")},
                 "alfred": {"out_dir": str(tmp_path / "alfred")},
                 "operator": {"eval_splits": {}, "train": {"split": "operator_train"},
                              "out_dir": str(tmp_path / "operator")}},
        "noise": {"out_dir": str(tmp_path / "noisy"), "spoken": {"out_dir": str(tmp_path / "spoken")}},
    })
    write_jsonl(tmp_path / "commands" / "gen.jsonl",
                [example("a", "bring me a coke", "gen"), example("b", "bring me a coke please", "gen")])
    write_jsonl(tmp_path / "noisy" / "gen" / "wer_0.5.jsonl",
                [example("a", "bring me a coke", "gen", ["bring me a cake", "bring me a coke"]),
                 example("b", "bring me a coke please", "gen", ["bring me a coke"])])
    write_jsonl(tmp_path / "noisy" / "gen" / "wer_0.0.jsonl",
                [example("a", "bring me a coke", "gen", ["bring me a coke"]),
                 example("b", "bring me a coke please", "gen", ["bring me a coke please"])])
    write_jsonl(tmp_path / "spoken" / "gen.jsonl", [example("a", "bring me a coke", "gen", ["bring me a coke"])])
    return cfg


def test_points_know_their_files(cfg, tmp_path: Path) -> None:
    assert EvalPoint("gen").path(cfg) == tmp_path / "commands" / "gen.jsonl"
    assert EvalPoint("alfred_valid_seen").path(cfg) == tmp_path / "alfred" / "alfred_valid_seen.jsonl"
    assert EvalPoint("gen", 0.5).path(cfg) == tmp_path / "noisy" / "gen" / "wer_0.5.jsonl"
    assert EvalPoint("gen", spoken=True).path(cfg) == tmp_path / "spoken" / "gen.jsonl"
    assert [EvalPoint("gen").kind, EvalPoint("gen", 0.0).kind, EvalPoint("gen", spoken=True).kind] == \
        ["clean", "wer", "spoken"]
    with pytest.raises(ValueError, match="unknown split"):
        EvalPoint("nowhere").path(cfg)


@pytest.mark.parametrize("bad", [dict(wer=0.1, spoken=True), dict(wer=1.5), dict(wer=-0.1)])
def test_impossible_points_are_refused(bad) -> None:
    with pytest.raises(ValueError):
        EvalPoint("gen", **bad)


def test_configured_points_follow_the_config_in_report_order() -> None:
    cfg = OmegaConf.create(yaml.safe_load(compose_params(overrides=["profile=smoke"])))
    points = configured_points(cfg)
    clean = [p.split for p in points if p.kind == "clean"]
    wer = [(p.split, p.wer) for p in points if p.kind == "wer"]
    spoken = [p.split for p in points if p.kind == "spoken"]
    assert clean == list(cfg.splits.all) == list(cfg.eval.splits)
    assert wer == [(s, float(w)) for s in cfg.splits.test for w in cfg.noise.wer_levels]
    assert spoken == list(cfg.splits.test)
    assert [p.kind for p in points] == sorted((p.kind for p in points), key=["clean", "wer", "spoken"].index)


def test_sweep_builds_one_planner_per_split_and_scores_every_point(cfg) -> None:
    built: list[str] = []
    planners: dict[str, KnownCommands] = {}

    def factory(split: str) -> KnownCommands:
        built.append(split)
        planners[split] = KnownCommands({"bring me a coke": BRING})
        return planners[split]

    points = [EvalPoint("gen"), EvalPoint("gen", 0.5), EvalPoint("gen", spoken=True)]
    results = evaluate_points(factory, points, cfg, progress=False)
    assert built == ["gen"]
    assert [r.point for r in results] == points
    clean, noisy, spoken = results
    # clean: "a" is known, "b" is refused; noisy: the likeliest hypothesis of "a" is wrong, "b"'s is right
    assert clean.summary["sr"] == 0.5 and clean.summary["empty"] == 0.5 and clean.summary["n"] == 2
    assert noisy.summary["sr"] == 0.5
    assert spoken.summary["sr"] == 1.0 and spoken.summary["n"] == 1
    assert planners["gen"].heard[2] == ["bring me a cake", "bring me a coke"]  # hypotheses, likeliest first
    assert clean.records[1] == {"id": "b", "actions": [], "reason": "unknown command"}
    assert noisy.row == {"split": "gen", "wer": 0.5, **noisy.summary}
    assert spoken.row["spoken"] is True and "wer" not in clean.row


def test_evaluate_planner_keeps_its_signature(cfg, tmp_path: Path) -> None:
    from voiceplan.datasets.splits import load_examples

    records, metrics = evaluate_planner(KnownCommands({"bring me a coke": BRING}),
                                        load_examples(tmp_path / "commands" / "gen.jsonl"), progress=False)
    assert [r["id"] for r in records] == ["a", "b"] and metrics["overall"]["sr"] == 0.5


def test_reports_have_the_shared_shape(cfg, tmp_path: Path) -> None:
    points = [EvalPoint("gen"), EvalPoint("gen", 0.0), EvalPoint("gen", 0.5), EvalPoint("gen", spoken=True)]
    results = evaluate_points(lambda split: KnownCommands({"bring me a coke": BRING}), points, cfg, progress=False)
    out = tmp_path / "reports"
    report = write_reports(results, out, "known", "Known-commands planner")
    assert read_json(out / "metrics" / "known.json") == {"gen": results[0].summary}
    assert list(read_json(out / "metrics" / "known_wer.json")["gen"]) == ["0.0", "0.5"]
    assert read_json(out / "metrics" / "known_spoken.json") == {"gen": results[3].summary}
    assert read_json(out / "plots" / "known_wer.json") == [results[1].row, results[2].row]
    assert read_json(out / "tables" / "known_by_task_type.json")["gen"]["bring_me"]["n"] == 2
    table = (out / "tables" / "known.md").read_text(encoding="utf-8")
    assert table.startswith("# Known-commands planner\n") and "## gen under simulated ASR errors" in table
    assert "## gen by task type" in table
    assert report.figure == out / "figures" / "known_wer.png" and report.figure.read_bytes()[:4] == b"\x89PNG"
    assert "by_task_type" in report.clean["gen"] and "by_task_type" not in report.clean_summaries()["gen"]


def test_a_missing_dataset_names_the_point(cfg) -> None:
    with pytest.raises(FileNotFoundError, match="gen WER 0.3: .*wer_0.3.jsonl is missing"):
        evaluate_points(lambda split: KnownCommands({}), [EvalPoint("gen", 0.3)], cfg, progress=False)


def test_point_result_summary_lists_only_reported_metrics() -> None:
    result = PointResult(EvalPoint("gen"), {"overall": {"n": 3, "sr": 1.0, "n_catastrophic": 0}}, [])
    assert result.summary == {"n": 3, "sr": 1.0}
