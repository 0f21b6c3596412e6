"""The "please repeat" rule (voiceplan.augment.repeat_rule): an example whose hypotheses all lost a phrase the
plan needs gets the empty plan, with its plan kept in `noise`; otherwise it keeps its plan."""
from __future__ import annotations

import pytest

from voiceplan.augment.repeat_rule import apply_repeat_rule, is_repeat, lost_phrases, needed_phrases
from voiceplan.datasets.example import Example
from voiceplan.plans.schema import Plan

PLAN = {"actions": [{"action": "move_to", "destination": "side table"},
                    {"action": "find_object", "object": "apple", "output": "obj1"},
                    {"action": "pick", "object": "obj1"},
                    {"action": "move_to", "destination": "operator"},
                    {"action": "give", "object": "obj1", "person": "operator"}]}


def example(hypotheses: list[str] | None, command: str = "bring me the apple from the side table") -> Example:
    # the rule reads the command, the plan and the hypotheses only: no world is needed to test it
    return Example.model_construct(id="gpsr_train/0001", source="gpsr", split="gpsr_train", task_type="deliver",
                                   command=command, frame={}, plan=Plan.model_validate(PLAN), goals=[], world=None,
                                   map={}, hypotheses=hypotheses, noise=None, paraphrase=None)


def test_needed_phrases_are_the_plans_names_the_command_says():
    assert needed_phrases(example(None)) == ["apple", "side table"]
    # the plan's "operator" is never said: the map and the plan's grammar supply it, not the ear
    assert "operator" not in needed_phrases(example(None))


def test_a_phrase_lost_from_every_hypothesis_asks_to_repeat():
    heard = ["bring me the apple from the sight table", "bring me the apple from this site table",
             "bring me an apple from the side tables", "bring me the apple for the sight able"]
    assert lost_phrases(example(heard)) == ["side table"]
    out = apply_repeat_rule(example(heard))
    assert out.plan == Plan() and out.goals == [] and is_repeat(out)
    assert out.noise["lost"] == ["side table"] and out.noise["clean_plan"] == PLAN


@pytest.mark.parametrize("heard", [
    ["bring me the apple from the sight table", "bring me the apple from the side table"],   # one keeps it
    None,                                                                                     # clean text
])
def test_a_recoverable_example_keeps_its_plan(heard):
    original = example(heard)
    out = apply_repeat_rule(original)
    assert out is original and not is_repeat(out)


def test_case_and_punctuation_do_not_lose_a_phrase():
    out = apply_repeat_rule(example(["Bring me the Apple, from the SIDE table."]))
    assert not is_repeat(out) and out.plan.actions
