"""One planner over many evaluation points: build a planner per split once, plan, score, summarise.

`evaluate_baseline` (the rule planner over many points in one process) calls `evaluate_points`; the LLM
stages (`evaluate`, `plan_eval`, `evaluate_operator`) still plan and score through their own loops around
`evaluate_planner` (issue 18 folds them into one evaluator).
"""
from __future__ import annotations

from collections.abc import Callable, Sequence
from dataclasses import dataclass
from typing import Any

from omegaconf import DictConfig

from voiceplan.datasets.splits import load_examples
from voiceplan.evaluation.points import EvalPoint
from voiceplan.evaluation.run import evaluate_planner
from voiceplan.planners.base import Planner

# The overall metrics a report shows, in this order (those a planner's aggregate lacks are left out).
REPORTED: tuple[str, ...] = ("n", "sr", "gc", "ec", "empty", "sr_or_empty", "action_success", "invalid")

_MAKER = {"clean": "generate_commands / convert_alfred", "wer": "inject_noise", "spoken": "spoken"}

# split -> the planner for it (a split's arena decides the planner's map and vocabulary)
PlannerFactory = Callable[[str], Planner]


def summary(metrics: dict[str, Any]) -> dict[str, Any]:
    """The reported overall metrics of an aggregate (`voiceplan.sim.aggregate`)."""
    overall = metrics["overall"]
    return {k: overall[k] for k in REPORTED if k in overall}


@dataclass
class PointResult:
    """A point's outcome: the aggregated metrics, one plan record per example (`voiceplan plan` format)."""

    point: EvalPoint
    metrics: dict[str, Any]
    records: list[dict[str, Any]]

    @property
    def summary(self) -> dict[str, Any]:
        return summary(self.metrics)

    @property
    def row(self) -> dict[str, Any]:
        """A flat table/plot row: the split, its WER level or spoken flag, the reported metrics."""
        where: dict[str, Any] = {"split": self.point.split}
        if self.point.wer is not None:
            where["wer"] = self.point.wer
        if self.point.spoken:
            where["spoken"] = True
        return {**where, **self.summary}


def evaluate_points(factory: PlannerFactory, points: Sequence[EvalPoint], cfg: DictConfig,
                    progress: bool = True) -> list[PointResult]:
    """Score the planner `factory(split)` on every point, in order; each split's planner is built once.

    A point whose dataset file is missing stops the sweep with a FileNotFoundError naming the point."""
    planners: dict[str, Planner] = {}
    results = []
    for point in points:
        if point.split not in planners:
            planners[point.split] = factory(point.split)
        planner = planners[point.split]
        path = point.path(cfg)
        if not path.exists():
            raise FileNotFoundError(f"{point.label}: {path} is missing (made by the {_MAKER[point.kind]} stage)")
        records, metrics = evaluate_planner(planner, load_examples(path),
                                            desc=f"{planner.name} {point.label}", progress=progress)
        results.append(PointResult(point, metrics, records))
    return results
