"""Scoring plans against examples: metrics, invalid outputs, catastrophic ASR, aggregation, files, CLI."""
from __future__ import annotations

import json

import pytest

from voiceplan.datasets.example import Example
from voiceplan.io import read_json
from voiceplan.plans.schema import Plan, actions
from voiceplan.plans.parse import parse_plan
from voiceplan.evaluation.plan_files import simulate_files
from voiceplan.sim.metrics import aggregate, score
from voiceplan.bench.simulator import bench_simulator, synth_examples
from voiceplan.world import goals as g
from voiceplan.world.state import Location, Person, WorldObject, WorldState


def tiny_world() -> WorldState:
    return WorldState(
        arena="test", rooms=["hall", "kitchen"],
        locations=[Location(name="door", room="hall"), Location(name="counter", room="kitchen", placement=True),
                   Location(name="table", room="kitchen", placement=True)],
        objects=[WorldObject(id="coke_1", name="coke", category="drinks", location="counter")],
        people=[Person(id="p1", name="Ann", location="table", gesture="waving")],
        robot_location="door", operator_location="door")


BRING = actions({"action": "move_to", "destination": "counter"}, {"action": "pick", "object": "coke"},
                {"action": "move_to", "destination": "operator"}, {"action": "give", "person": "operator"})


def example(ex_id: str = "e1", plan: Plan = BRING, goals=None, split: str = "valid", task: str = "bring_me") -> Example:
    goals = [g.Holding(person="operator", object="coke"), g.RobotAt(location="door")] if goals is None else goals
    return Example(id=ex_id, source="gpsr", split=split, task_type=task, command="bring me a coke", frame={},
                   plan=plan, goals=goals, world=tiny_world(), map={})


CATASTROPHIC = dict(plan=Plan(), goals=[], task="catastrophic")


def test_ground_truth_scores_one_everywhere():
    s = score(BRING, example())
    assert (s.action_success, s.ec, s.sr, s.gc, s.sr_or_empty, s.empty, s.invalid) == (1, 1, 1, 1, 1, False, False)
    assert s.reason is None and s.goals_met == s.goals_total == 2


def test_plan_like_inputs_are_equivalent():
    ex = example()
    as_dict = BRING.to_dict()
    as_text = BRING.to_json()
    assert score(as_dict, ex) == score(as_text, ex) == score(BRING, ex)


def test_alternative_plan_succeeds_without_action_success():
    alt = actions({"action": "move_to", "destination": "kitchen"}, {"action": "find_object", "object": "drink"},
                  {"action": "pick", "object": "drink"}, {"action": "move_to", "destination": "door"},
                  {"action": "give", "person": "operator"})
    s = score(alt, example())
    assert s.sr == 1 and s.action_success == 0


def test_partial_execution_scores_ec_and_gc():
    broken = actions({"action": "move_to", "destination": "counter"}, {"action": "pick", "object": "coke"},
                     {"action": "give", "person": "operator"}, {"action": "move_to", "destination": "door"})
    s = score(broken, example())
    assert s.ec == pytest.approx(2 / 4) and s.sr == 0 and s.stopped_at == 2
    assert s.gc == 0 and "operator is at 'door'" in s.reason
    s = score(actions({"action": "move_to", "destination": "door"}), example())
    assert s.ec == 1 and s.sr == 0 and s.gc == 0.5 and s.failed_goals == ["holding(person='operator', object='coke')"]


@pytest.mark.parametrize("raw, why", [
    ("{not json", "not JSON"),
    ('{"actions": [{"action": "fly", "destination": "moon"}]}', "violates the plan schema: actions.0.action"),
    ('{"actions": [{"action": "pick", "object": "coke", "colour": "red"}]}', "violates the plan schema"),
    ('{"actions": {"action": "pick"}}', "violates the plan schema"),
    ('[{"action": "pick", "object": "coke"}]', "expected an object with 'actions'"),
    ('{"actions": [{"action": "pick", "object": 3}]}', "violates the plan schema"),
    ('{"actions": [{"action": "pick", "object": null}]}', "actions.0.object: None is not of type 'string'"),
    ("", "not JSON"),
    (None, "no plan"),
])
def test_invalid_output_scores_zero_with_reason(raw, why):
    s = score(raw, example())
    assert s.invalid and not s.empty
    assert (s.action_success, s.ec, s.sr, s.gc, s.sr_or_empty) == (0, 0, 0, 0, 0)
    assert why in s.reason


def test_empty_plan_on_a_real_command():
    s = score({"actions": []}, example())
    assert s.empty and (s.ec, s.sr, s.gc) == (0, 0, 0) and s.sr_or_empty == 1 and s.reason == "empty plan"


def test_catastrophic_asr_wants_an_empty_plan():
    ex = example(**CATASTROPHIC)
    s = score(Plan(), ex)
    assert s.catastrophic and (s.sr, s.gc, s.ec, s.sr_or_empty, s.action_success) == (1, 1, 1, 1, 1)
    s = score(BRING, ex)
    assert (s.sr, s.gc, s.ec, s.sr_or_empty, s.action_success) == (0, 0, 0, 0, 0) and not s.empty
    assert "plan should be empty" in s.reason
    assert score("oops", ex).invalid


def test_parse_plan_round_trip():
    assert parse_plan(BRING.to_json()) == BRING


def test_scores_aggregate_by_group():
    exs = [example("a", split="valid", task="bring_me"), example("b", split="valid", task="bring_me"),
           example("c", split="test", **CATASTROPHIC), example("d", split="test")]
    plans = [BRING, "garbage", Plan(), Plan()]
    scores = [score(plan, ex) for plan, ex in zip(plans, exs)]
    agg = aggregate(scores, exs)
    assert set(agg) == {"overall", "by_split", "by_task_type", "by_source"}
    o = agg["overall"]
    assert o["n"] == 4 and o["sr"] == 0.5 and o["invalid"] == 0.25 and o["empty"] == 0.5
    assert o["sr_or_empty"] == 0.75 and o["n_catastrophic"] == 1
    assert agg["by_split"]["valid"]["sr"] == 0.5 and agg["by_split"]["test"]["sr"] == 0.5
    assert agg["by_task_type"]["catastrophic"] == {**agg["by_task_type"]["catastrophic"], "n": 1, "sr": 1.0}
    assert agg["by_task_type"]["bring_me"]["n"] == 3
    json.dumps(agg)


def _write_jsonl(path, rows):
    path.write_text("".join((r if isinstance(r, str) else json.dumps(r)) + "\n" for r in rows), encoding="utf-8")


@pytest.fixture()
def files(tmp_path):
    exs = [example("a"), example("b"), example("c", **CATASTROPHIC), example("d"), example("e")]
    ex_path = tmp_path / "examples.jsonl"
    _write_jsonl(ex_path, [json.dumps(e.to_record()) for e in exs])
    plans_path = tmp_path / "plans.jsonl"
    _write_jsonl(plans_path, [
        {"id": "a", "actions": BRING.to_dict()["actions"], "reason": ""},
        {"id": "b", "error": "transcript was empty"},
        {"id": "c", "actions": [], "reason": "garbled command"},
        "{this line is broken",
        {"id": "e", "actions": [{"action": "teleport"}]},
        {"id": "zzz", "actions": []},
    ])
    return plans_path, ex_path, tmp_path


def test_simulate_files_counts_missing_and_bad_lines(files):
    plans, exs, tmp = files
    out = tmp / "metrics.json"
    scores_path = tmp / "scores.jsonl"
    result = simulate_files(plans, exs, out, scores_jsonl=scores_path, progress=False)
    assert read_json(out) == json.loads(json.dumps(result))
    o = result["overall"]
    assert o["n"] == 5 and o["sr"] == 0.4 and o["n_invalid"] == 3
    assert result["inputs"] == {"n_examples": 5, "n_plans": 5, "unmatched_plans": 1, "unreadable_plan_lines": 1,
                                "duplicate_plan_ids": 0}
    per = {json.loads(line)["id"]: json.loads(line) for line in scores_path.read_text().splitlines()}
    assert per["b"]["reason"] == "planner error: transcript was empty"
    assert per["d"]["reason"] == "no plan"
    assert per["e"]["invalid"] and "violates the plan schema" in per["e"]["reason"]
    assert per["c"]["sr"] == 1


def test_simulate_files_is_deterministic(files):
    plans, exs, tmp = files
    simulate_files(plans, exs, tmp / "m1.json", progress=False)
    simulate_files(plans, exs, tmp / "m2.json", progress=False)
    assert (tmp / "m1.json").read_bytes() == (tmp / "m2.json").read_bytes()


def test_broken_examples_file_is_a_clear_error(tmp_path):
    bad = tmp_path / "bad.jsonl"
    bad.write_text('{"id": "x"}\n', encoding="utf-8")
    plans = tmp_path / "plans.jsonl"
    plans.write_text("", encoding="utf-8")
    with pytest.raises(ValueError, match="bad.jsonl:1: not an example record"):
        simulate_files(plans, bad, progress=False)


def test_cli_simulate(files, capsys):
    from voiceplan.cli import main

    plans, exs, tmp = files
    out = tmp / "cli.json"
    # 1: scored, but the plans file has an unreadable line (the fixture's "{not json")
    assert main(["simulate", "--plans", str(plans), "--examples", str(exs), "--output", str(out), "--no-progress"]) == 1
    printed = capsys.readouterr().out
    assert "overall" in printed and "split: valid" in printed and "task: catastrophic" in printed
    assert read_json(out)["overall"]["n"] == 5
    assert main(["simulate", "--plans", str(tmp / "missing.jsonl"), "--examples", str(exs)]) == 2


def test_synthetic_ground_truth_always_succeeds():
    exs = synth_examples(150, seed=3, n_worlds=30)
    scores = [score(e.plan, e) for e in exs]
    failures = [(s.id, s.reason, s.failed_goals) for s in scores if s.sr != 1]
    assert not failures
    assert {e.task_type for e in exs} >= {"bring_me", "take_to", "greet", "count_objects", "guide",
                                           "describe_person", "heaviest_object"}


def test_bench_reports_throughput():
    result = bench_simulator(40)
    assert result["plans"] == 40 and result["sr"] == 1.0 and result["plans_per_s"] > 0
    assert result["distinct_worlds"] == 40


def test_synth_is_seeded():
    a = [e.model_dump() for e in synth_examples(10, seed=5)]
    b = [e.model_dump() for e in synth_examples(10, seed=5)]
    assert a == b
