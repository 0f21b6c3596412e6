"""What every planner offers, so evaluation and the CLI treat the rule parser and the LLM alike."""
from __future__ import annotations

from collections.abc import Mapping, Sequence
from dataclasses import dataclass, field
from typing import Any, Protocol

from voiceplan.arenas.model import Arena
from voiceplan.plans.schema import Action, Plan


@dataclass
class PlanResult:
    """A plan, or an empty one with the reason (the robot then asks the operator to repeat).

    `reason` is why there is no plan; a remark on a plan that was found (the LLM read only the first 4 of 9
    hypotheses) is a `note`, so a consumer can take "has a reason" to mean "please repeat"."""

    actions: list[Action] = field(default_factory=list)
    reason: str | None = None
    invalid: bool = False   # the planner's output was not a plan (e.g. "unparseable: ..."); scored as invalid
    note: str | None = None

    @property
    def plan(self) -> Plan:
        return Plan(actions=list(self.actions))

    def to_record(self, example_id: Any) -> dict[str, Any]:
        rec: dict[str, Any] = {"id": example_id, "actions": [a.to_dict() for a in self.actions]}
        if not self.actions:
            rec["reason"] = self.reason or "no plan"
        elif self.note:  # a plan with a remark, e.g. that only the first hypotheses were read
            rec["note"] = self.note
        return rec


class Planner(Protocol):
    name: str

    def plan(self, hypotheses: list[str], semantic_map: dict[str, Any] | None = None) -> PlanResult:
        """Plan for the likeliest-first `hypotheses` of one command, given the robot's semantic map."""
        ...

    def plan_batch(self, items: Sequence[tuple[list[str], Mapping[str, Any] | None]]) -> list[PlanResult]:
        """Plan many commands at once, (hypotheses, semantic map) each, results in input order; a planner
        that gains nothing from batching uses `plan_each`."""
        ...


def plan_each(planner: Planner, items: Sequence[tuple[list[str], Mapping[str, Any] | None]]) -> list[PlanResult]:
    """The plain batch: one `plan` call per item (the rule planner's plan_batch)."""
    # the map goes as given: the planner itself says why a malformed one (not an object) cannot be used
    return [planner.plan(list(hyps), smap) for hyps, smap in items]


def plan_many(planner: Planner, items: Sequence[tuple[list[str], Mapping[str, Any] | None]]
              ) -> list[PlanResult | None]:
    """`planner.plan_batch` where the planner has one, else one `plan` per item: the one batch step of the
    CLI's files and of every evaluation point. A request nested too deeply for the planner's recursion costs
    only its own result: it is None (the caller says "JSON nested too deeply"), the others are planned."""
    batch = getattr(planner, "plan_batch", None)
    try:
        return list(batch(items) if callable(batch) else plan_each(planner, items))
    except RecursionError:
        results: list[PlanResult | None] = []
        for item in items:
            try:
                results.append(planner.plan(*item))
            except RecursionError:
                results.append(None)
        return results


TOO_DEEP = "JSON nested too deeply"   # the reason for a request plan_many could not plan


def describe(planner: Planner) -> dict[str, Any]:
    """What an evaluation point records about how its planner planned (the LLM: its number format and why),
    from the planner's optional `describe()`; {} for a planner that says nothing."""
    say = getattr(planner, "describe", None)
    return dict(say()) if callable(say) else {}


def model_name(planner: Planner) -> str:
    """The model a planner plans with (`model_name`), "none" for one without a model (the rule parser)."""
    return str(getattr(planner, "model_name", "none"))
