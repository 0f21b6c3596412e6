"""voiceplan.evaluation: points know their files, names and LLM sample sizes; evaluate_planner scores one list
of examples; the package itself imports nothing."""
from __future__ import annotations

from pathlib import Path

import pytest
from omegaconf import OmegaConf

from voiceplan.datasets.example import Example
from voiceplan.evaluation.points import EvalPoint
from voiceplan.evaluation.run import evaluate_planner
from voiceplan.io import write_jsonl
from voiceplan.planners.base import PlanResult
from voiceplan.plans.schema import Plan, actions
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


def test_a_point_names_its_files_and_records_its_level() -> None:
    assert EvalPoint("gen", 0.3).name("rule", "none") == "rule-none/gen-wer_0.3"
    assert EvalPoint("gen").name("llm", "lora_gcd") == "llm-lora_gcd/gen-clean"
    assert EvalPoint("gen", spoken=True).name("llm", "lora_gcd") == "llm-lora_gcd/gen-spoken"
    assert [EvalPoint("gen", 0.3).level, EvalPoint("gen").level, EvalPoint("gen", spoken=True).level] == \
        [0.3, "clean", "spoken"]


def test_an_llm_point_samples_by_its_kind() -> None:
    cfg = OmegaConf.create({"eval": {"operator_splits": ["op"],
                                     "llm_sample": {"wer": 8, "clean": {"gen": 15}, "operator": 24}}})
    assert EvalPoint("gen", 0.3).llm_sample(cfg) == 8
    assert EvalPoint("gen").llm_sample(cfg) == 15
    assert EvalPoint("other").llm_sample(cfg) is None          # a split the clean sizes do not name: all
    assert EvalPoint("op").llm_sample(cfg) == 24
    assert EvalPoint("gen", spoken=True).llm_sample(cfg) is None   # the spoken sample is a sample already
    everything = OmegaConf.create({"eval": {"operator_splits": [], "llm_sample": {"wer": None, "clean": None,
                                                                                  "operator": None}}})
    assert EvalPoint("gen").llm_sample(everything) is None and EvalPoint("gen", 0.1).llm_sample(everything) is None


@pytest.mark.parametrize("bad", [dict(wer=0.1, spoken=True), dict(wer=1.5), dict(wer=-0.1)])
def test_impossible_points_are_refused(bad) -> None:
    with pytest.raises(ValueError):
        EvalPoint("gen", **bad)


def test_evaluate_planner_plans_the_hypotheses_and_scores(cfg, tmp_path: Path) -> None:
    from voiceplan.datasets.splits import load_examples

    planner = KnownCommands({"bring me a coke": BRING})
    records, metrics = evaluate_planner(planner, load_examples(tmp_path / "noisy" / "gen" / "wer_0.5.jsonl"),
                                        progress=False)
    # the likeliest hypothesis of "a" is wrong, "b"'s is right
    assert [r["id"] for r in records] == ["a", "b"] and metrics["overall"]["sr"] == 0.5
    assert planner.heard[0] == ["bring me a cake", "bring me a coke"]  # hypotheses, likeliest first
    records, metrics = evaluate_planner(KnownCommands({"bring me a coke": BRING}),
                                        load_examples(tmp_path / "commands" / "gen.jsonl"), progress=False)
    assert records[1] == {"id": "b", "actions": [], "reason": "unknown command"}
    assert metrics["overall"]["empty"] == 0.5 and metrics["by_task_type"]["bring_me"]["n"] == 2


def test_the_package_imports_nothing(root: Path) -> None:
    """Importing voiceplan.evaluation loads no submodule, no reporting and no plotting: callers import
    voiceplan.evaluation.run or .points."""
    import subprocess
    import sys

    probe = ("import sys, voiceplan.evaluation; "
             "print(sorted(m for m in sys.modules if m.startswith(('voiceplan.', 'matplotlib', 'tqdm')) "
             "and m != 'voiceplan.evaluation'))")
    out = subprocess.run([sys.executable, "-c", probe], capture_output=True, text=True, check=True,
                         env={"PYTHONPATH": str(root / "src"), "PATH": "/usr/bin:/bin"})
    assert out.stdout.strip() == "[]"
