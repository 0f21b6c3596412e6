"""The gpsr2024 command family: coverage of its task kinds, well-formed and arena-bound plans, unique
references in the generated worlds, determinism, and (when the simulator exists) SR = 1 ground truth."""
from __future__ import annotations

import importlib.util
import json
import random
import re
from functools import lru_cache

import pytest

from voiceplan.arenas.model import Arena, load_arena
from voiceplan.commands import followups, gpsr2024, scene
from voiceplan.commands.generate import generate_split
from voiceplan.commands.registry import task_kinds
from voiceplan.commands.builder import NotExecutable, WorldBuilder
from voiceplan.commands.registry import REGISTRY, TaskContext
from voiceplan.commands.gpsr2024 import template_count
from voiceplan.language.vocabulary import vocabulary
from voiceplan.datasets.example import Example
from voiceplan.plans.schema import OPERATOR, Plan
from voiceplan.world.goals import GOALS
from voiceplan.world.state import Person, WorldState

ARENAS = ["gpsr2018", "robocup2024"]
N = 100
VAR = re.compile(r"^(obj|person|count|info)\d+$")


@lru_cache(maxsize=None)
def _split(arena: str, n: int = N, seed: int = 7) -> tuple[list[Example], dict]:
    return generate_split("gpsr2024", load_arena(arena), n, seed, "test", progress=False)


def examples(arena: str) -> list[Example]:
    return _split(arena)[0]


@pytest.mark.parametrize("arena", ARENAS)
def test_every_task_kind_appears(arena: str) -> None:
    kinds = task_kinds("gpsr2024")
    assert len(kinds) >= 15
    seen = {e.task_type for e in examples(arena)}
    assert seen == set(kinds)


def test_grammar_has_many_templates() -> None:
    tasks, followups = template_count()
    assert tasks >= 37 and followups >= 5


@pytest.mark.parametrize("arena", ARENAS)
def test_generate_split_returns_requested_count(arena: str) -> None:
    exs, report = _split(arena)
    assert len(exs) == N == report["kept"]
    assert sum(report["by_task_type"].values()) == N
    assert len({e.command for e in exs}) == N
    small, _ = generate_split("gpsr2024", load_arena(arena), 13, 1, "small", progress=False)
    assert len(small) == 13


def test_deterministic() -> None:
    arena = load_arena("robocup2024")

    def records(seed: int) -> list[str]:
        exs, _ = generate_split("gpsr2024", arena, 40, seed, "det", progress=False)
        return [json.dumps(e.to_record(), sort_keys=True) for e in exs]

    assert records(3) == records(3)
    assert records(3) != records(4)


def _arena_words(arena: Arena) -> dict[str, set[str]]:
    vocab = vocabulary()
    places = {loc.name for loc in arena.locations if not loc.door} | set(arena.rooms)
    categories = {c.name for c in arena.categories} | {c.singular for c in arena.categories}
    clothing = {f"{c} {g}" for c in vocab["colors"] for g in vocab["garments"]}
    return {
        "destination": places | {OPERATOR},
        "object": {o.name for o in arena.objects} | categories | {"object"},
        "object_info": set(vocab["superlatives"]),
        "person": {n.name for n in arena.names} | {"person", OPERATOR},
        "person_info": set(arena.gestures) | set(vocab["poses"]) | clothing | set(vocab["person_attributes"]),
        "text": set(vocab["tell_topics"]) | {vocab["dialogue"]["greeting"]},
    }


@pytest.mark.parametrize("arena", ARENAS)
def test_plans_validate_and_use_only_arena_words(arena: str) -> None:
    words = _arena_words(load_arena(arena))
    for e in examples(arena):
        record = e.to_record()
        Example.model_validate(record)
        Plan.model_validate(record["plan"])
        GOALS.validate_python(record["goals"])
        assert e.frame["task"] == e.task_type and isinstance(e.frame["slots"], dict)
        bound: set[str] = set()
        for action in e.plan.actions:
            fields = action.to_dict()
            for key, value in fields.items():
                if key in ("action", "output"):
                    continue
                if key == "text":
                    refs = re.findall(r"\{(\w+)\}", value)
                    assert (refs and set(refs) <= bound and value == "{" + refs[0] + "}") or value in words["text"], (e.command, value)
                    continue
                if value in bound:
                    continue
                assert value in words[key], (e.command, key, value)
            if action.output:
                assert VAR.match(action.output) and action.output not in bound, (e.command, action.output)
                bound.add(action.output)


def _room_of(world: WorldState, place: str) -> str:
    return place if place in world.rooms else world.location(place).room


def _matches(p: Person, person: str, info: str | None) -> bool:
    if person != "person" and p.name != person:
        return False
    return info is None or info in (p.pose, p.gesture, f"{p.color} {p.garment}")


@pytest.mark.parametrize("arena", ARENAS)
def test_people_found_are_unique_where_looked_for(arena: str) -> None:
    """A find_person right after a move_to must have exactly one candidate, or the goals (which name
    the intended person's id) could fail for a correct plan."""
    checked = 0
    for e in examples(arena):
        acts = e.plan.actions
        for prev, act in zip(acts, acts[1:]):
            if act.action != "find_person" or prev.action != "move_to" or act.person not in (
                    "person", *{n.name for n in load_arena(arena).names}):
                continue
            where = prev.destination
            candidates = [p for p in e.world.people
                          if (p.location == where or _room_of(e.world, p.location) == where)
                          and _matches(p, act.person, act.person_info)]
            assert len(candidates) == 1, (e.command, where, candidates)
            checked += 1
    assert checked > N / 3


@pytest.mark.parametrize("arena", ARENAS)
def test_goals_refer_to_world_and_are_not_met_at_start(arena: str) -> None:
    for e in examples(arena):
        ids = {p.id for p in e.world.people} | {OPERATOR}
        for goal in e.goals:
            person = getattr(goal, "person", None)
            if person is not None:
                assert person in ids, (e.command, goal)
            if goal.pred == "told" and goal.about and "person" in goal.about:
                assert goal.about["person"] in ids
            if goal.pred == "told" and goal.about and "object" in goal.about:
                assert goal.about["object"] in {o.id for o in e.world.objects}
            if goal.pred == "object_at":
                already = [o for o in e.world.objects if o.location == goal.location
                           and goal.object in (o.name, o.category, _singular(load_arena(arena), o.category))]
                assert not already, (e.command, already)


def _singular(arena: Arena, category: str) -> str:
    return arena.category(category).singular


@pytest.mark.parametrize("arena", ARENAS)
def test_superlatives_have_a_unique_answer(arena: str) -> None:
    a = load_arena(arena)
    fields = vocabulary()["superlatives"]
    n = 0
    for e in examples(arena):
        for act in e.plan.actions:
            if act.action != "find_object" or not act.object_info:
                continue
            field = fields[act.object_info].lstrip("-")
            there = [o for o in e.world.objects if o.location == e.plan.actions[0].destination
                     and (act.object == "object" or act.object in (o.category, _singular(a, o.category)))]
            values = sorted((getattr(o, field) for o in there), reverse=not fields[act.object_info].startswith("-"))
            assert there and (len(values) == 1 or values[0] != values[1]), (e.command, values)
            n += 1
    assert n > 0


@pytest.mark.parametrize("arena", ARENAS)
def test_commands_are_lowercase_except_arena_words(arena: str) -> None:
    a = load_arena(arena)
    proper = sorted({n.name for n in a.names} | {loc.name for loc in a.locations} | {o.name for o in a.objects},
                    key=len, reverse=True)
    for e in examples(arena):
        text = e.command
        for word in proper:
            text = re.sub(rf"\b{re.escape(word)}\b", "", text)
        assert text == text.lower(), e.command
        assert "  " not in e.command and e.command == e.command.strip()


@pytest.mark.skipif(importlib.util.find_spec("voiceplan.sim") is None, reason="simulator not built yet")
@pytest.mark.parametrize("arena", ARENAS)
def test_ground_truth_plans_succeed_in_simulator(arena: str) -> None:
    sim = pytest.importorskip("voiceplan.sim")
    if not hasattr(sim, "score"):
        pytest.skip("voiceplan.sim has no score() yet")
    failures = []
    for e in examples(arena):
        result = sim.score(e.plan, e)
        if result.sr != 1:
            failures.append((e.task_type, e.command, getattr(result, "reason", None)))
    assert not failures, failures[:5]


@pytest.mark.skipif(importlib.util.find_spec("voiceplan.sim") is None, reason="simulator not built yet")
@pytest.mark.parametrize("arena", ARENAS)
def test_goals_need_the_whole_plan(arena: str) -> None:
    """Goals are not met before the plan runs, nor by the plan without its last step (except
    meet_then_find, whose second find_person re-finds a person already found: worlds are static)."""
    sim = pytest.importorskip("voiceplan.sim")
    if not hasattr(sim, "score"):
        pytest.skip("voiceplan.sim has no score() yet")
    for e in examples(arena):
        assert sim.score(Plan(), e).sr == 0, e.command
        if e.task_type != "meet_then_find":
            assert sim.score(Plan(actions=e.plan.actions[:-1]), e).sr == 0, e.command


def test_every_template_and_followup_is_spoken(monkeypatch: pytest.MonkeyPatch) -> None:
    """Each task template and follow-up template is drawn and completes (the official phrasings that
    commands/official.yaml points at are all generated)."""
    used: set[str] = set()

    def recording(render):
        def wrapped(rng, template, **words):
            used.add(template)
            return render(rng, template, **words)
        return wrapped

    monkeypatch.setattr(scene, "render", recording(scene.render))
    monkeypatch.setattr(followups, "render", recording(followups.render))
    for arena_name in ARENAS:
        arena = load_arena(arena_name)
        for kind in task_kinds("gpsr2024"):
            for i in range(60):
                rng = random.Random(f"templates/gpsr2024/{arena_name}/{kind}/{i}")
                try:
                    REGISTRY["gpsr2024"][kind](TaskContext(arena=arena, rng=rng, builder=WorldBuilder(arena, rng)))
                except NotExecutable:
                    pass
    expected = {t for variants in gpsr2024.TEMPLATES.values() for ts in variants.values() for t in ts}
    expected |= {t for table in (followups.PERSON_FOLLOWUPS, followups.OBJECT_FOLLOWUPS)
                 for ts in table.values() for t in ts}
    assert expected - used == set()
