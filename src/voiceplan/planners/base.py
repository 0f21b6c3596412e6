"""What every planner offers, so evaluation and the CLI treat the rule parser and the LLM alike."""
from __future__ import annotations

import importlib
from dataclasses import dataclass, field
from typing import Any, Protocol

from voiceplan.arenas.model import Arena
from voiceplan.plans.schema import Action, Plan


@dataclass
class PlanResult:
    """A plan, or an empty one with the reason (the robot then asks the operator to repeat)."""

    actions: list[Action] = field(default_factory=list)
    reason: str | None = None

    @property
    def plan(self) -> Plan:
        return Plan(actions=list(self.actions))

    def to_record(self, example_id: Any) -> dict[str, Any]:
        rec: dict[str, Any] = {"id": example_id, "actions": [a.to_dict() for a in self.actions]}
        if not self.actions:
            rec["reason"] = self.reason or "no plan"
        return rec


class Planner(Protocol):
    name: str

    def plan(self, hypotheses: list[str], semantic_map: dict[str, Any] | None = None) -> PlanResult:
        """Plan for the likeliest-first `hypotheses` of one command, given the robot's semantic map."""
        ...


# planner name -> "module:factory"; a factory takes (arena, **options)
PLANNERS: dict[str, str] = {
    "rule": "voiceplan.planners.rule:RulePlanner",
}


def get_planner(name: str, arena: Arena, **options: Any) -> Planner:
    if name not in PLANNERS:
        raise ValueError(f"unknown planner {name!r}; known: {', '.join(sorted(PLANNERS))}")
    module, factory = PLANNERS[name].split(":")
    return getattr(importlib.import_module(module), factory)(arena, **options)
