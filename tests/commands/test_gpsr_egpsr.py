"""The older GPSR / EGPSR generators: coverage, well-formed ground truth, determinism, executability."""
from __future__ import annotations

import importlib.util
import json
import math
import random
import re

import jsonschema
import pytest

from voiceplan.arenas.model import load_arena
from voiceplan.commands import egpsr, gpsr
from voiceplan.commands.builder import NotExecutable, WorldBuilder
from voiceplan.commands.generate import generate_split
from voiceplan.commands.registry import TaskContext, task_kinds
from voiceplan.commands.recipe_command import RecipeCommand
from voiceplan.commands.map_check import leaves_out_location, nearest_in_map_check
from voiceplan.commands.objects import object_matches
from voiceplan.commands.templates import count_templates, render
from voiceplan.commands.registry import REGISTRY
from voiceplan.language.vocabulary import vocabulary
from voiceplan.plans.schema import OPERATOR, Plan, plan_json_schema
from voiceplan.world.goals import GOALS

FAMILIES = {"gpsr": gpsr, "egpsr": egpsr}
ARENAS = ("gpsr2018", "robocup2024")
VAR = re.compile(r"^(obj|person|count|info)(\d+)$")
MENTION = re.compile(r"\{(\w+)\}")


@pytest.fixture(scope="module")
def splits() -> dict[tuple[str, str], list]:
    """150 examples per family and arena (the round robin reaches every kind many times)."""
    out = {}
    for family in FAMILIES:
        for arena_name in ARENAS:
            examples, _ = generate_split(family, load_arena(arena_name), 150, 7, "test", progress=False)
            out[family, arena_name] = examples
    return out


@pytest.mark.parametrize("family,n_kinds", [("gpsr", 9), ("egpsr", 17)])
def test_every_task_kind_appears(splits, family, n_kinds):
    kinds = task_kinds(family)
    assert len(kinds) == n_kinds
    for arena_name in ARENAS:
        seen = {e.task_type for e in splits[family, arena_name]}
        assert seen == set(kinds), f"{family}/{arena_name} misses {set(kinds) - seen}"


def test_template_counts_match_the_older_generators_size():
    # the older generators had 61 (GPSR) and 86 (EGPSR) templates; ours are at least as many
    assert count_templates(gpsr.TEMPLATES) >= 61
    assert count_templates(egpsr.TEMPLATES) >= 86
    for module in FAMILIES.values():
        assert all(len(variants) >= 1 for variants in module.TEMPLATES.values())


def _arena_words(arena):
    places = {loc.name for loc in arena.locations} | set(arena.rooms)
    objects = {o.name for o in arena.objects}
    objects |= {c.name for c in arena.categories} | {c.singular for c in arena.categories}
    names = {n.name for n in arena.names}
    return places, objects, names


def _person_infos(arena) -> set[str]:
    v = vocabulary()
    infos = set(v["poses"]) | set(arena.gestures) | {"man", "woman"}
    infos |= {f"{c} {g}" for c in v["colors"] for g in v["garments"]}
    return infos


@pytest.mark.parametrize("family", list(FAMILIES))
@pytest.mark.parametrize("arena_name", ARENAS)
def test_plans_validate_and_use_only_arena_words(splits, family, arena_name):
    arena = load_arena(arena_name)
    places, objects, names = _arena_words(arena)
    validator = jsonschema.Draft202012Validator(plan_json_schema(locations=sorted(places)))
    person_infos = _person_infos(arena)
    object_infos = set(vocabulary()["superlatives"]) | set(vocabulary()["colors"])
    attributes = {"name", "pose", "gesture", "clothing", "gender"}
    for e in splits[family, arena_name]:
        record = e.plan.to_dict()
        validator.validate(record)
        Plan.model_validate(record)
        GOALS.validate_python([g.model_dump() for g in e.goals])
        assert e.plan.actions and e.goals, e.command
        bound: list[str] = []
        for act in e.plan.actions:
            where = f"{e.command!r}: {act.to_dict()}"
            for place in (act.source, act.destination):
                assert place is None or place in places or place == OPERATOR, where
            if act.object is not None:
                assert act.object in objects or act.object == "object" or act.object in bound, where
            if act.person is not None:
                assert act.person in names or act.person in ("person", OPERATOR) or act.person in bound, where
            if act.object_info is not None:
                assert act.object_info in object_infos, where
            if act.person_info is not None:
                assert act.person_info in (attributes if act.action == "describe" else person_infos), where
            if act.text is not None:
                assert all(v in bound for v in MENTION.findall(act.text)), where
            if act.output is not None:
                match = VAR.match(act.output)
                assert match, where
                kind_count = sum(1 for b in bound if b.startswith(match.group(1)))
                assert int(match.group(2)) == kind_count + 1, f"variables out of binding order: {where}"
                bound.append(act.output)
        world_people = {p.id for p in e.world.people} | {OPERATOR}
        world_places = {loc.name for loc in e.world.locations} | set(e.world.rooms)
        for goal in e.goals:
            data = goal.model_dump(exclude_none=True)
            if "person" in data:
                assert data["person"] in world_people, (e.command, data)
            if "location" in data:
                assert data["location"] in world_places, (e.command, data)
            if "object" in data:
                assert any(object_matches(arena, o, data["object"]) for o in e.world.objects), (e.command, data)


@pytest.mark.parametrize("family", list(FAMILIES))
def test_commands_are_lowercase_except_names(splits, family):
    for arena_name in ARENAS:
        arena = load_arena(arena_name)
        keep = sorted({n.name for n in arena.names} | {loc.name for loc in arena.locations}
                      | {o.name for o in arena.objects}, key=len, reverse=True)
        for e in splits[family, arena_name]:
            text = e.command
            for word in keep:
                text = text.replace(word, "")
            assert text == text.lower(), e.command
            assert e.command == " ".join(e.command.split()), e.command
            assert e.frame["task"] == e.task_type and isinstance(e.frame["slots"], dict)
            json.dumps(e.frame)


@pytest.mark.parametrize("family", list(FAMILIES))
def test_same_seed_same_bytes_other_seed_other_commands(family):
    arena = load_arena("gpsr2018")
    first, report1 = generate_split(family, arena, 40, 11, "det", progress=False)
    again, report2 = generate_split(family, arena, 40, 11, "det", progress=False)
    other, _ = generate_split(family, arena, 40, 12, "det", progress=False)
    dump = [json.dumps(e.to_record(), sort_keys=True) for e in first]
    assert dump == [json.dumps(e.to_record(), sort_keys=True) for e in again]
    assert report1 == report2
    assert [e.command for e in first] != [e.command for e in other]


@pytest.mark.parametrize("family,n", [("gpsr", 60), ("egpsr", 70)])
def test_generate_split_counts(family, n):
    examples, report = generate_split(family, load_arena("gpsr2018"), n, 3, "counts", progress=False)
    assert len(examples) == n == report["kept"]
    assert report["attempts"] == n + sum(report["dropped"].values())
    assert sum(report["by_task_type"].values()) == n
    assert len({e.id for e in examples}) == n and len({e.command for e in examples}) == n


@pytest.mark.parametrize("family", list(FAMILIES))
def test_every_template_is_spoken(family, monkeypatch):
    """Each template of each kind is drawn and completes (no missing word, no wrong recipe)."""
    used: set[tuple[str, str]] = set()
    finish = RecipeCommand.finish

    def recording(self, *args, **kwargs):
        sample = finish(self, *args, **kwargs)
        used.add((self.kind, self.template))
        return sample

    monkeypatch.setattr(RecipeCommand, "finish", recording)
    arena = load_arena("gpsr2018")
    for kind in task_kinds(family):
        # enough draws that every template of a kind with many variants comes up (seeded: deterministic)
        n_templates = sum(len(ts) for ts in FAMILIES[family].TEMPLATES[kind].values())
        for i in range(max(120, 10 * n_templates)):
            rng = random.Random(f"templates/{family}/{kind}/{i}")
            try:
                REGISTRY[family][kind](TaskContext(arena=arena, rng=rng, builder=WorldBuilder(arena, rng)))
            except NotExecutable:
                pass
    expected = {(kind, t) for kind, variants in FAMILIES[family].TEMPLATES.items()
                for ts in variants.values() for t in ts}
    assert expected - used == set()


def test_incomplete_commands_go_to_the_nearest_matching_placement(splits):
    checked = 0
    for arena_name in ARENAS:
        arena = load_arena(arena_name)
        start = arena.location(arena.start)
        for family in FAMILIES:
            for e in splits[family, arena_name]:
                if not leaves_out_location(e.frame):
                    continue
                ref = e.frame["slots"]["object"]
                holding = {o.location for o in e.world.objects if object_matches(arena, o, ref)}
                dist = {loc: math.hypot(start.x - arena.location(loc).x, start.y - arena.location(loc).y)
                        for loc in holding}
                nearest = min(dist, key=dist.get)
                assert sorted(dist.values()).count(dist[nearest]) == 1
                assert e.plan.actions[0].destination == nearest, e.command
                checked += 1
    assert checked >= 10


def test_map_check_drops_incomplete_commands_the_map_contradicts():
    arena = load_arena("gpsr2018")
    check = nearest_in_map_check(arena)
    full, report = generate_split("gpsr", arena, 80, 5, "map", 0.0, check=check, progress=False)
    assert not any(k.startswith("rejected") for k in report["dropped"])
    sparse, report = generate_split("gpsr", arena, 150, 5, "map", 0.5, check=check, progress=False)
    assert any(k.startswith("rejected") for k in report["dropped"])
    assert all(check(e) is None for e in sparse)


def test_offer_to_all_reaches_everyone_in_the_room(splits):
    for arena_name in ARENAS:
        for e in splits["egpsr", arena_name]:
            if e.task_type != "offer_to_all":
                continue
            room = e.frame["slots"]["room"]
            in_room = {p.id for p in e.world.people if e.world.room_of(p.location) == room}
            told = {g.person for g in e.goals if g.pred == "told"}
            assert told == in_room and len(told) >= 1


def test_render_speaks_vocabulary_fields_and_rejects_unknown_slots():
    """One template syntax for every family: `{v_X}` verb synonyms, `{w_X}` vocabulary words, `{then}`."""
    rng = random.Random(0)
    text = render(rng, "{v_take} the {object} from the {source} {then} {w_bring_me} it", object="cup", source="desk")
    verb = text[: text.index(" the cup")]
    assert verb in vocabulary()["verbs"]["take"]
    assert any(f" {j} " in text for j in vocabulary()["joiners"])
    assert any(text.endswith(f"{w} it") for w in vocabulary()["bring_me"])
    with pytest.raises(KeyError):
        render(rng, "{no_such_field}")


def test_every_family_speaks_one_template_syntax():
    """gpsr, egpsr and gpsr2024 templates draw vocabulary only through `{v_X}` (a verb group), `{w_X}`
    (a word list) and `{then}`; each names a real entry of vocabulary.yaml."""
    from voiceplan.commands import gpsr2024
    from voiceplan.commands.templates import template_fields

    vocab = vocabulary()
    seen = set()
    for module in (gpsr, egpsr, gpsr2024):
        for variants in module.TEMPLATES.values():
            for templates in variants.values():
                for t in templates:
                    for field in template_fields(t):
                        if field.startswith("v_"):
                            assert field[2:] in vocab["verbs"], (module.__name__, t)
                        elif field.startswith("w_"):
                            assert isinstance(vocab.get(field[2:]), list), (module.__name__, t)
                        seen.add((module.__name__, field[:2]))
    assert {(m.__name__, "v_") for m in (gpsr, egpsr, gpsr2024)} <= seen


def test_doors_need_doors():
    raw = load_arena("gpsr2018").model_dump()
    raw["locations"] = [loc for loc in raw["locations"] if not loc["door"]]
    arena = load_arena(raw)
    rng = random.Random(0)
    with pytest.raises(NotExecutable):
        REGISTRY["egpsr"]["doors"](TaskContext(arena=arena, rng=rng, builder=WorldBuilder(arena, rng)))


@pytest.mark.skipif(importlib.util.find_spec("voiceplan.sim") is None, reason="simulator not available")
@pytest.mark.parametrize("family", list(FAMILIES))
@pytest.mark.parametrize("arena_name", ARENAS)
def test_every_ground_truth_plan_succeeds_in_the_simulator(splits, family, arena_name):
    from voiceplan.sim.metrics import score

    failures = []
    for e in splits[family, arena_name]:
        result = score(e.plan, e)
        if result.sr != 1:
            failures.append((e.task_type, e.command, getattr(result, "reason", None)))
    assert failures == []
