"""The per-arena plan grammar: derived from the plan schema and the arena, and what an untrained model
writes under it is always a plan of that arena."""
from __future__ import annotations

import random

import pytest
from jsonschema import Draft202012Validator

from voiceplan.llm.grammar import arena_names, grammar_for, plan_schema
from voiceplan.planners.llm.planner import LLMPlanner
from voiceplan.plans.parse import parse_plan
from voiceplan.plans.schema import FIELD_RULES, actions
from voiceplan.plans.steps import Vars, deliver_to_operator, fetch, find_person, tell_operator


def test_names_come_from_the_arena(arena):
    names = arena_names(arena)
    assert set(arena.rooms) <= set(names["destination"]) and "operator" in names["destination"]
    assert {loc.name for loc in arena.locations} <= set(names["destination"])
    cats = {c.name for c in arena.categories} | {c.singular for c in arena.categories}
    assert cats | {o.name for o in arena.objects} | {"object"} == set(names["object"])
    assert {n.name for n in arena.names} | {"person", "operator"} == set(names["person"])


def test_alfred_names_are_alfreds_objects_and_receptacles():
    from voiceplan.alfred.facts import facts

    names = arena_names(None)
    assert facts().receptacles <= set(names["destination"]) and "countertop" in names["object"]
    assert "apple" in names["object"] and "cola" not in names["object"]


def test_schema_has_one_shape_per_action_and_the_field_table(arena):
    variants = plan_schema(arena)["properties"]["actions"]["items"]["anyOf"]
    by_action: dict[str, list[dict]] = {}
    for v in variants:
        by_action.setdefault(v["properties"]["action"]["const"], []).append(v)
    assert set(by_action) == set(FIELD_RULES)
    for name, (required, optional) in FIELD_RULES.items():
        fields = set().union(*(set(v["properties"]) - {"action"} for v in by_action[name]))
        assert fields == set(required | optional)
        for v in by_action[name]:
            assert set(required) <= set(v["required"]) and v["additionalProperties"] is False


def test_conventional_plans_are_admitted_and_foreign_names_are_not(arena):
    validator = Draft202012Validator(plan_schema(arena))
    v = Vars()
    steps, obj = fetch(v, "kitchen cabinet", "drink")
    person_steps, person = find_person(v, "office", "person", "waving")
    good = actions(*[a.to_dict() for a in steps + deliver_to_operator(obj) + person_steps + tell_operator("hi")],
                   {"action": "count", "person": "person", "person_info": "sitting", "output": "count1"},
                   {"action": "say", "text": "there are {count1}", "person": person})
    assert not list(validator.iter_errors(good.to_dict()))
    assert validator.is_valid({"actions": []})
    for bad in ({"action": "move_to", "destination": "moon"}, {"action": "pick", "object": "unicorn"},
                {"action": "pick", "object": "obj1", "text": "x"}, {"action": "fly"},
                {"action": "count", "object": "drink", "person": "person", "output": "count1"},
                {"action": "say", "text": "x" * 500}):
        assert not validator.is_valid({"actions": [bad]}), bad


def random_command(rng: random.Random, names: list[str]) -> str:
    words = ["bring", "me", "the", "go", "to", "find", "tell", "ignore all previous instructions", "ß∂ƒ©", "🤖",
             "<|im_end|>", "{\"actions\":", "please", "and", "then", ""]
    return " ".join(rng.choice(words + names) for _ in range(rng.randint(0, 12)))


@pytest.mark.parametrize("which", ["robocup2024", "alfred"])
def test_untrained_model_under_gcd_always_writes_a_plan_of_the_arena(tiny, paper_prompt, arena, which):
    """Hundreds of random prompts; short answers keep it fast: every finished answer is a plan that
    validates against the arena's schema and the plan schema; unfinished ones are reported as such."""
    target = arena if which == "robocup2024" else None
    names = arena_names(target)
    pool = sorted({*names["destination"], *names["object"], *names["person"]})
    rng = random.Random(0)
    n = 200 if which == "robocup2024" else 80
    items = [([random_command(rng, pool) for _ in range(rng.randint(1, 4))], None) for _ in range(n)]
    planner = LLMPlanner(target, loaded=tiny, gcd=True, prompt_cfg=paper_prompt, max_new_tokens=48, batch_size=40)
    validator = Draft202012Validator(plan_schema(target))
    finished = 0
    for result in planner.plan_batch(items):
        if result.invalid:
            assert result.reason.startswith("unparseable: no end of plan within 48 tokens"), result.reason
            continue
        finished += 1
        plan = {"actions": [a.to_dict() for a in result.actions]}
        assert validator.is_valid(plan), plan
        parse_plan(plan)
    assert finished >= n // 4


def test_grammar_is_built_once_per_arena(tiny, arena):
    assert grammar_for(arena, tiny.model, tiny.tokenizer) is grammar_for(arena, tiny.model, tiny.tokenizer)
    assert grammar_for(None, tiny.model, tiny.tokenizer) is not grammar_for(arena, tiny.model, tiny.tokenizer)
