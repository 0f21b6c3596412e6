"""CascadePlanner: the planner of the `cascade` family, what a robot runs (issue 36), and its registry factory
`cascade_planner`.

Why a cascade: measured, the rule parser and the LLM fail in opposite ways. The rule parser is precise (SR or
empty 0.99-1.00 at every WER level) but refuses whatever it cannot parse; the LLM answers nearly everything and
is wrong more often on text the parser reads. So the first part (the rule parser) plans every request, and only
what it refuses goes to the second (the LLM), in one batch. A request the shared input check refuses
(voiceplan.planners.request) is refused here, once, and reaches neither part.

Its parts are built by name through the registry (the families `conf/planner/cascade.yaml` `uses`), so this
module imports no planner family (pyproject.toml, contracts `planner-families` and `plan-by-name`), and an
evaluation point of it depends on both families' code through the registry (tests/test_dvc_deps.py).
"""
from __future__ import annotations

from collections.abc import Mapping, Sequence
from typing import Any

from voiceplan.arenas.model import Arena
from voiceplan.limits import Limits, default_limits
from voiceplan.planners.base import Planner, PlanResult, describe, model_name
from voiceplan.planners.registry import get_planner, planner_entry
from voiceplan.planners.request import refusal

NAME = "cascade"   # conf/planner/cascade.yaml

Item = tuple[list[str], Mapping[str, Any] | None]


class CascadePlanner:
    """Implements voiceplan.planners.base.Planner: `first` plans every request, `fallback` (one `plan_batch`)
    only those `first` refused. A fallback's plan carries a `note` naming the part that answered and why the
    first refused; when neither plans, the `reason` gives both parts' reasons. `describe()` counts who answered."""

    name = NAME

    def __init__(self, first: Planner, fallback: Planner, limits: Limits | None = None) -> None:
        self.first = first
        self.fallback = fallback
        self.limits = limits or default_limits()
        self.answered: dict[str, int] = {first.name: 0, fallback.name: 0, "none": 0}

    @property
    def model_name(self) -> str:
        """The model of the part that has one (the LLM's)."""
        return model_name(self.fallback)

    def plan(self, hypotheses: list[str], semantic_map: Mapping[str, Any] | None = None) -> PlanResult:
        return self.plan_batch([(hypotheses, semantic_map)])[0]

    def plan_batch(self, items: Sequence[Item]) -> list[PlanResult]:
        """Results in input order: the input check's refusals as they are, `first`'s plans, and for the rest
        `fallback`'s answers from one batch."""
        results: list[PlanResult | None] = [None] * len(items)
        checked: list[int] = []
        asked: list[Item] = []   # a bare string is one hypothesis, as each part reads it
        for i, (hypotheses, semantic_map) in enumerate(items):
            hyps = [hypotheses] if isinstance(hypotheses, str) else hypotheses
            asked.append((hyps, semantic_map))
            why = refusal(hyps, semantic_map, self.limits)
            if why is None:
                checked.append(i)
            else:   # final: neither part could plan it either
                results[i] = PlanResult(reason=why)
                self.answered["none"] += 1
        firsts = self.first.plan_batch([asked[i] for i in checked]) if checked else []
        refused: dict[int, PlanResult] = {}
        for i, result in zip(checked, firsts):
            if result.actions:
                results[i] = result
                self.answered[self.first.name] += 1
            else:
                refused[i] = result
        answers = self.fallback.plan_batch([asked[i] for i in refused]) if refused else []
        for (i, first), answer in zip(refused.items(), answers):
            results[i] = self._fallback_result(answer, first)
        return [r for r in results if r is not None]

    def _fallback_result(self, answer: PlanResult, first: PlanResult) -> PlanResult:
        """The fallback's answer, saying that the first part refused and why (PlanResult's contract: a `reason`
        only without a plan, a `note` on a plan)."""
        first_reason = first.reason or "no plan"
        if answer.actions:
            self.answered[self.fallback.name] += 1
            note = f"planned by the {self.fallback.name} planner (the {self.first.name} planner: {first_reason})"
            return PlanResult(actions=answer.actions, note=f"{note}; {answer.note}" if answer.note else note)
        self.answered["none"] += 1
        reason = f"{self.first.name}: {first_reason}; {self.fallback.name}: {answer.reason or 'no plan'}"
        return PlanResult(reason=reason, invalid=answer.invalid, note=answer.note)

    def describe(self) -> dict[str, Any]:
        """What an evaluation point records: the fallback's own record (the LLM's number format) and how many
        commands each part answered (`none`: neither, or the input check refused)."""
        return {**describe(self.fallback), "answered_by": dict(self.answered)}


def cascade_planner(arena: Arena | None, *, cfg: Any = None, limits: Limits | None = None,
                    **llm_options: Any) -> CascadePlanner:
    """The registry's factory: the families `conf/planner/cascade.yaml` `uses` (rule, then llm), each built by
    name through the registry; `llm_options` (model, adapter, adaptation, decoding values) go to the second,
    the one with a model. Both parts and the cascade's own check share one set of limits (`limits`, else the
    second part's, which it reads from `cfg.limits`), so no part refuses what another accepted. A `drafter`
    named like the first part is dropped: the second part only sees what the first refused, so that drafter's
    guess would always be empty, a parse spent for nothing."""
    uses = planner_entry(NAME).uses
    if len(uses) != 2:
        raise ValueError(f"conf/planner/{NAME}.yaml: uses must name two planners (first, fallback), got {list(uses)}")
    if getattr(llm_options.get("drafter"), "name", None) == uses[0]:
        llm_options.pop("drafter")
    fallback = get_planner(uses[1], arena, cfg=cfg, limits=limits, **llm_options)
    limits = limits or getattr(fallback, "limits", None) or default_limits()
    first = get_planner(uses[0], arena, cfg=cfg, limits=limits)
    return CascadePlanner(first, fallback, limits)


__all__ = ["CascadePlanner", "cascade_planner"]
