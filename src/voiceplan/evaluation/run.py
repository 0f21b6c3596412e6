"""Plan every example with a planner and score the plans in the simulator."""
from __future__ import annotations

from typing import Any

from tqdm import tqdm

from voiceplan.datasets.example import Example
from voiceplan.planners.base import Planner


def evaluate_planner(planner: Planner, examples: list[Example], desc: str = "",
                     progress: bool = True) -> tuple[list[dict[str, Any]], dict[str, Any]]:
    """The planner sees what a robot would: the example's hypotheses (its clean command when it has
    none) and its semantic map. Returns the plan records (`voiceplan plan` format) and the aggregated
    metrics (overall, by split, by task type)."""
    from voiceplan.sim import aggregate, score

    records, scores = [], []
    for example in tqdm(examples, desc=desc or f"evaluating {planner.name}", disable=not progress, leave=False):
        result = planner.plan(example.hypotheses or [example.command], example.map)
        records.append(result.to_record(example.id))
        scores.append(score(result.plan, example))
    return records, aggregate(scores, examples)
