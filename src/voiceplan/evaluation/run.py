"""Plan every example with a planner and score the plans in the simulator."""
from __future__ import annotations

from typing import Any

from tqdm import tqdm

from voiceplan.datasets.example import Example
from voiceplan.planners.base import TOO_DEEP, Planner, PlanResult, plan_many

CHUNK = 64  # examples handed to plan_batch at a time (a progress step; the planner batches within it)


def evaluate_planner(planner: Planner, examples: list[Example], desc: str = "",
                     progress: bool = True) -> tuple[list[dict[str, Any]], dict[str, Any]]:
    """The planner sees what a robot would: the example's hypotheses (its clean command when it has
    none) and its semantic map, planned through its batch method. Returns the plan records
    (`voiceplan plan` format) and the aggregated metrics (overall, by split, by task type); an output
    the planner reports as not a plan (`invalid`, e.g. "unparseable: ...") is scored invalid."""
    from voiceplan.sim.metrics import aggregate, score

    records, scores = [], []
    with tqdm(total=len(examples), desc=desc or f"evaluating {planner.name}", disable=not progress,
              leave=False) as bar:
        for start in range(0, len(examples), CHUNK):
            chunk = examples[start:start + CHUNK]
            results = plan_many(planner, [(e.hypotheses or [e.command], e.map) for e in chunk])
            for example, result in zip(chunk, results):
                if result is None:   # a map nested too deeply for the planner: that example alone is invalid
                    result = PlanResult(reason=TOO_DEEP, invalid=True)
                records.append(result.to_record(example.id))
                scores.append(score(result.plan, example, error=result.reason if result.invalid else None))
            bar.update(len(chunk))
    return records, aggregate(scores, examples)
