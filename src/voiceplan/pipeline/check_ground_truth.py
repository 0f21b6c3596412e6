"""Stage `check_ground_truth`: every ground-truth plan must succeed in the simulator (SR = 1).

This guards the measuring instrument itself: a generator, converter or simulator bug shows up here as
named failing examples before any planner is scored.
"""
from __future__ import annotations

from pathlib import Path
from typing import Any

from omegaconf import DictConfig

from voiceplan.io import write_json
from voiceplan.datasets.splits import dataset_path, load_examples
from voiceplan.runner.stage import StageError
from voiceplan.tracking.mlflow_run import tracked_run


def check_split(examples: list) -> dict[str, Any]:
    from voiceplan.sim.metrics import score

    failures = []
    for example in examples:
        result = score(example.plan, example)
        if result.sr != 1:
            failures.append({"id": example.id, "reason": result.reason})
    n = len(examples)
    return {"n": n, "sr": (n - len(failures)) / n if n else 0.0, "failures": failures}


def run(cfg: DictConfig) -> dict[str, Any]:
    metrics: dict[str, Any] = {}
    failures: dict[str, list] = {}
    # the generated and converted splits, then the operator splits re-said from fresh generated examples
    splits = [*cfg.eval.splits, *cfg.eval.operator_splits]
    with tracked_run("check_ground_truth", {"eval.splits": splits}, cfg) as run_log:
        for split in splits:
            result = check_split(load_examples(dataset_path(cfg, split)))
            metrics[split] = {"n": result["n"], "sr": result["sr"]}
            if result["failures"]:
                failures[split] = result["failures"]
        out = Path(cfg.paths.reports) / "metrics" / "ground_truth.json"
        write_json(out, metrics)
        run_log.metrics_from(metrics)
        run_log.artifact(out)
    if failures:
        listed = "; ".join(f"{f['id']}: {f['reason']}" for fs in failures.values() for f in fs[:5])
        raise StageError(f"{sum(map(len, failures.values()))} ground-truth plans fail in the simulator: {listed}")
    return metrics
