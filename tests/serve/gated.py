"""A planner for the service's tests: its first batch waits at a gate until the test opens it, so the requests
sent meanwhile queue up and must be planned together; it records every batch, and "boom" fails as a planner
bug would. What it plans comes from `inner` (a plan_batch)."""
from __future__ import annotations

import threading
from collections.abc import Callable, Mapping, Sequence
from typing import Any

from voiceplan.planners.base import PlanResult
from voiceplan.plans.schema import Action

Items = Sequence[tuple[list[str], Mapping[str, Any] | None]]


def say_each(items: Items) -> list[PlanResult]:
    """Plans each command as `say <its first hypothesis>`."""
    return [PlanResult(actions=[Action(action="say", text=h[0])]) for h, _ in items]


class Gated:
    name = "gated"

    def __init__(self, inner: Callable[[Items], list[PlanResult]] = say_each) -> None:
        self.inner = inner
        self.entered = threading.Event()
        self.gate = threading.Event()
        self.batches: list[list[str]] = []

    def plan(self, hypotheses: list[str], semantic_map: Mapping[str, Any] | None = None) -> PlanResult:
        return self.plan_batch([(hypotheses, semantic_map)])[0]

    def plan_batch(self, items: Items) -> list[PlanResult]:
        self.entered.set()
        self.gate.wait(30)
        self.batches.append([h[0] for h, _ in items])
        if any(h[0] == "boom" for h, _ in items):
            raise KeyError("a planner bug")
        return self.inner(items)
