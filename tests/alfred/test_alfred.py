"""ALFRED conversion on the real json_2.1.0 data ($ALFRED_ROOT; skipped when it is not set)."""
import functools
import json
import os
from collections import Counter
from pathlib import Path

import jsonschema
import pytest

from voiceplan.alfred.convert import convert_split, convert_trajectory
from voiceplan.alfred.scene import Unconvertible
from voiceplan.alfred.trajectory import load_trajectory
from voiceplan.io import write_jsonl
from voiceplan.plans.schema import plan_json_schema

pytestmark = pytest.mark.needs_alfred

MOVABLE = "pick_and_place_with_movable_recep"
TASK_TYPES = {"look_at_obj_in_light", "pick_and_place_simple", "pick_two_obj_and_place",
              "pick_and_place_with_movable_recep", "pick_clean_then_place_in_recep",
              "pick_heat_then_place_in_recep", "pick_cool_then_place_in_recep"}


@pytest.fixture(scope="module")
def layouts(alfred_root):
    value = os.environ.get("ALFRED_LAYOUTS")
    candidate = Path(value) if value else alfred_root.parent / "layouts"
    return candidate if candidate.is_dir() else None


@pytest.fixture(scope="module")
def valid(alfred_root, layouts):
    return {split: convert_split(alfred_root, split, layouts, progress=False)
            for split in ("valid_seen", "valid_unseen")}


def _raw(root, split):
    for path in sorted((root / split).glob("*/*/traj_data.json")):
        yield path, json.loads(path.read_text(encoding="utf-8"))


def test_slicing_trajectories_are_dropped(alfred_root, valid):
    for split, (examples, report) in valid.items():
        slicing = {p.parent.parent.name + "/" + p.parent.name for p, d in _raw(alfred_root, split)
                   if d["pddl_params"]["object_sliced"]
                   or any(h["discrete_action"]["action"] == "SliceObject" for h in d["plan"]["high_pddl"])}
        assert report["dropped"]["slices"] == len(slicing) > 0
        kept = {e.id.split("/", 2)[2].rsplit("/", 1)[0] for e in examples}
        assert not kept & slicing
        assert report["trajectories"] == report["kept_trajectories"] + sum(report["dropped"].values())


def test_every_task_type_maps_to_plan_and_goals(valid):
    examples = [e for ex, _ in valid.values() for e in ex]
    assert {e.task_type for e in examples} == TASK_TYPES
    for e in examples:
        acts = [a.action for a in e.plan.actions]
        preds = [g.pred for g in e.goals]
        obj = e.frame["object_target"].lower()
        assert acts and acts[0] == "move_to"
        assert set(acts) <= {"move_to", "pick", "place", "toggle", "heat", "cool", "clean"}
        if e.task_type == "look_at_obj_in_light":
            assert preds == ["holding", "is_on"] and e.goals[0].person == "robot" and "toggle" in acts
            assert e.goals[1].object == e.frame["toggle_target"].lower()
        elif e.task_type == "pick_two_obj_and_place":
            assert preds == ["object_at"] and e.goals[0].count == 2 and acts.count("pick") == 2
        elif e.task_type == "pick_and_place_with_movable_recep":
            mrecep = e.frame["mrecep_target"].lower()
            parent = e.frame["parent_target"].lower()
            assert [(g.object, g.location) for g in e.goals] == [(obj, mrecep), (mrecep, parent)]
            assert e.world.location(mrecep).placement and any(o.id == mrecep for o in e.world.objects)
        elif e.task_type == "pick_and_place_simple":
            assert preds == ["object_at"] and e.goals[0].count == 1
        else:
            kind = e.task_type.split("_")[1]  # clean / heat / cool
            assert preds == [{"clean": "cleaned", "heat": "heated", "cool": "cooled"}[kind], "object_at"]
            assert kind in acts
        assert e.goals[0].object == obj


def test_names_agree_between_plan_goals_and_world(valid):
    for examples, _ in valid.values():
        for e in examples:
            w = e.world
            locations = {loc.name for loc in w.locations}
            names = {o.name for o in w.objects}
            assert len(locations) == len(w.locations) and len({o.id for o in w.objects}) == len(w.objects)
            assert all(loc.is_open for loc in w.locations) and w.robot_location == w.operator_location == "start"
            assert w.robot_xy is not None and len(w.rooms) == 1
            assert {o.location for o in w.objects} <= locations
            for a in e.plan.actions:
                assert a.destination is None or a.destination in locations
                assert a.object is None or a.object in names
            for g in e.goals:
                assert g.object in names
                assert getattr(g, "location", None) in (None, *locations)
            for loc in w.locations:
                if loc.appliance:
                    assert loc.name == {"heat": "microwave", "cool": "fridge", "clean": "sinkbasin"}[loc.appliance]


@functools.lru_cache(maxsize=None)
def _plan_validator(places: tuple[str, ...]) -> jsonschema.Draft202012Validator:
    return jsonschema.Draft202012Validator(plan_json_schema(locations=list(places)))


def test_plans_validate_against_the_plan_schema(valid):
    for examples, _ in valid.values():
        for e in examples:
            places = tuple(sorted([loc.name for loc in e.world.locations] + e.world.rooms))
            _plan_validator(places).validate(e.plan.to_dict())
            assert e.to_record()["plan"] == e.plan.to_dict()


def test_ids_unique_and_stable_across_splits_and_annotations(alfred_root, layouts):
    ids = []
    for split in ("valid_seen", "valid_unseen"):
        examples, report = convert_split(alfred_root, split, layouts, annotations="all", progress=False)
        assert report["kept"] == len(examples) > report["kept_trajectories"]
        ids += [e.id for e in examples]
    assert len(ids) == len(set(ids))
    assert all(i.startswith("alfred/valid_") and i.rsplit("/", 1)[1].isdigit() for i in ids)


def test_output_is_byte_identical_on_rerun_and_seeded(alfred_root, layouts, tmp_path):
    def run(name, seed):
        examples, _ = convert_split(alfred_root, "valid_unseen", layouts, map_omit_share=0.3, seed=seed,
                                    limit=40, progress=False)
        write_jsonl(tmp_path / name, (e.to_record() for e in examples))
        return (tmp_path / name).read_bytes()

    first = run("a.jsonl", 1)
    assert first == run("b.jsonl", 1)
    assert first != run("c.jsonl", 2), "another seed omits other objects from the map"


def test_limit_spreads_over_task_types(alfred_root, layouts):
    examples, report = convert_split(alfred_root, "valid_seen", layouts, limit=14, progress=False)
    assert report["trajectories"] == 14
    assert len({e.task_type for e in examples}) >= 6


def _train(alfred_root, rel):
    path = alfred_root / "train" / rel / "traj_data.json"
    if not path.is_file():
        pytest.skip(f"{rel} not in this ALFRED copy")
    return load_trajectory(path, "train")


@pytest.mark.parametrize("rel", [
    # pick the pan, put it on the table, put the apple into it (robot at the table, not 'at' the pan)
    "pick_and_place_with_movable_recep-Apple-Pan-DiningTable-18/trial_T20190908_055822_495768",
    # go to the plate, put the apple on it, carry the plate into the microwave
    "pick_and_place_with_movable_recep-Apple-Plate-Microwave-5/trial_T20190907_052446_780366",
])
def test_movable_receptacle_patterns(alfred_root, layouts, rel):
    (e,) = convert_trajectory(_train(alfred_root, rel), layouts)
    mrecep = e.frame["mrecep_target"].lower()
    holder = next(o for o in e.world.objects if o.id == mrecep)
    assert holder.location in {loc.name for loc in e.world.locations if loc.placement} - {mrecep}
    into = {"action": "place", "object": e.frame["object_target"].lower(), "destination": mrecep}
    assert into in e.plan.to_dict()["actions"]


def test_object_already_in_the_movable_receptacle(alfred_root, layouts):
    (e,) = convert_trajectory(_train(alfred_root, "pick_and_place_with_movable_recep-Fork-Cup-SinkBasin-6/"
                                                  "trial_T20190908_085354_970425"), layouts)
    assert [a.action for a in e.plan.actions] == ["move_to", "pick", "move_to", "place"]
    assert any(o.name == "fork" and o.location == "cup" for o in e.world.objects)


def test_clean_away_from_the_sink_is_dropped_with_its_reason(alfred_root, layouts):
    # ALFRED cleans the fork from the counter (the sink is in reach); the executor must be at the sink
    traj = _train(alfred_root, "pick_clean_then_place_in_recep-Fork-None-CounterTop-24/trial_T20190912_093456_886121")
    with pytest.raises(Unconvertible) as err:
        convert_trajectory(traj, layouts)
    assert err.value.reason == "appliance_not_at_robot: CleanObject"


def _simulator_failures(valid, movable):
    sim = pytest.importorskip("voiceplan.sim", reason="voiceplan.sim not available")
    if not hasattr(sim, "score"):
        pytest.skip("voiceplan.sim does not expose score() yet")
    failures = Counter()
    for examples, _ in valid.values():
        for e in examples:
            if (e.task_type == MOVABLE) != movable:
                continue
            result = sim.score(e.plan, e)
            if result.sr != 1:
                failures[f"{e.task_type}: {result.reason}"] += 1
    return failures


def test_ground_truth_succeeds_in_the_simulator(valid):
    failures = _simulator_failures(valid, movable=False)
    assert not failures, failures.most_common(5)


def test_movable_receptacle_ground_truth_succeeds_in_the_simulator(valid):
    failures = _simulator_failures(valid, movable=True)
    assert not failures, failures.most_common(5)
