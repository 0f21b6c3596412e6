"""The cascade (issue 36): the rule parser answers what it parses, only what it refuses reaches the fallback,
in one batch, results in input order; the input check's refusals reach neither part. The fallback here is a
counting fake, so these tests say exactly which requests it saw; tests/llm/test_cascade_llm.py builds the real
one (the tiny random LLM) through the registry."""
from __future__ import annotations

from collections.abc import Mapping, Sequence
from typing import Any

import pytest

from voiceplan.arenas.model import load_arena
from voiceplan.arenas.semantic_map import arena_semantic_map
from voiceplan.planners.base import PlanResult, describe, plan_many
from voiceplan.planners.cascade import CascadePlanner
from voiceplan.planners.registry import get_planner, planner_entry
from voiceplan.plans.schema import Action

PARSED = "go to the office"
UNPARSED = "please do the thing with the stuff over there"


class CountingFallback:
    """Plans anything as one `say` of its first hypothesis, recording every batch it is given."""

    name = "fake"
    model_name = "fake-model"

    def __init__(self, empty: bool = False) -> None:
        self.batches: list[list[list[str]]] = []
        self.empty = empty

    def plan(self, hypotheses: list[str], semantic_map: Mapping[str, Any] | None = None) -> PlanResult:
        raise AssertionError("the cascade calls plan_batch, once")

    def plan_batch(self, items: Sequence[tuple[list[str], Mapping[str, Any] | None]]) -> list[PlanResult]:
        self.batches.append([list(h) for h, _ in items])
        if self.empty:
            return [PlanResult(reason="the model answered with the empty plan", invalid=True) for _ in items]
        return [PlanResult(actions=[Action(action="say", text=h[0][:20])]) for h, _ in items]

    def describe(self) -> dict[str, Any]:
        return {"compute_dtype": "float32"}


ARENA = load_arena("robocup2024")


@pytest.fixture(scope="module")
def smap() -> dict[str, Any]:
    return arena_semantic_map(ARENA)


@pytest.fixture(scope="module")
def rule():
    return get_planner("rule", ARENA)


def test_registered_with_the_families_it_uses() -> None:
    entry = planner_entry("cascade")
    assert entry.adapted and entry.uses == ("rule", "llm")
    assert entry.module == "voiceplan.planners.cascade"


def test_the_rule_parser_answers_what_it_parses_and_the_fallback_only_the_rest(rule, smap) -> None:
    fake = CountingFallback()
    cascade = CascadePlanner(rule, fake)
    items = [([UNPARSED], smap), ([PARSED], smap), ([UNPARSED + " now"], smap), (["find a person in the kitchen"], smap)]
    results = cascade.plan_batch(items)
    assert fake.batches == [[[UNPARSED], [UNPARSED + " now"]]]   # one batch, the refused ones only, in order
    alone = rule.plan([PARSED], smap)
    assert alone.actions and results[1].to_record("x") == alone.to_record("x")
    assert results[1].note is None
    assert [r.actions[0].text for r in (results[0], results[2])] == [UNPARSED[:20], (UNPARSED + " now")[:20]]
    assert results[0].note.startswith("planned by the fake planner (the rule planner: ")
    assert results[3].actions and results[3].note is None   # "find a person in the kitchen" parses
    assert describe(cascade) == {"compute_dtype": "float32", "answered_by": {"rule": 2, "fake": 2, "none": 0}}
    assert cascade.model_name == "fake-model"


def test_nothing_reaches_the_fallback_when_everything_parses(rule, smap) -> None:
    fake = CountingFallback()
    results = CascadePlanner(rule, fake).plan_batch([([PARSED], smap), (["find a person in the kitchen"], smap)])
    assert fake.batches == [] and all(r.actions for r in results)


def test_input_check_refusals_are_final(rule, smap) -> None:
    fake = CountingFallback()
    cascade = CascadePlanner(rule, fake)
    bad_map = {"rooms": [{"name": "kitchen", "contains_surfaces": [{"name": "desk", "distance": "far"}]}]}
    items = [(["   "], smap), ([UNPARSED], bad_map), (["x" * 20000], smap), ([1, 2], smap), ([UNPARSED], smap)]
    results = cascade.plan_batch(items)
    assert fake.batches == [[[UNPARSED]]]
    assert results[0].reason == "empty command"
    assert results[1].reason.startswith("semantic map: rooms[0].contains_surfaces[0].distance")
    assert "over the limit" in results[2].reason
    assert results[3].reason == "a hypothesis is not text"
    assert results[4].actions
    assert cascade.answered == {"rule": 0, "fake": 1, "none": 4}


def test_a_bare_string_is_one_hypothesis_as_each_part_reads_it(rule, smap) -> None:
    fake = CountingFallback()
    results = CascadePlanner(rule, fake).plan_batch([(PARSED, smap), (UNPARSED, smap)])
    assert results[0].actions == rule.plan([PARSED], smap).actions and fake.batches == [[[UNPARSED]]]


def test_when_neither_part_plans_the_reason_gives_both(rule, smap) -> None:
    result = CascadePlanner(rule, CountingFallback(empty=True)).plan([UNPARSED], smap)
    assert not result.actions and result.invalid and result.note is None
    assert result.reason.startswith("rule: ") and result.reason.endswith(
        "; fake: the model answered with the empty plan")


def test_the_batch_step_keeps_order_over_a_mixed_batch(rule, smap) -> None:
    fake = CountingFallback()
    texts = [PARSED if i % 3 == 0 else f"{UNPARSED} {i}" for i in range(12)]
    results = plan_many(CascadePlanner(rule, fake), [([t], smap) for t in texts])
    assert len(fake.batches) == 1 and len(fake.batches[0]) == 8
    for text, result in zip(texts, results):
        expected = rule.plan([PARSED], smap).actions if text == PARSED else [Action(action="say", text=text[:20])]
        assert result.actions == expected
