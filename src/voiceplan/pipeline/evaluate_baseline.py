"""Stage `evaluate_baseline`: the baseline planner (`eval.baseline.planner`, the rule-based parser) on
every split, on every simulated WER level, and on the spoken sample (real synthesis + recognition)."""
from __future__ import annotations

from typing import Any

from omegaconf import DictConfig

from voiceplan.datasets.splits import split_arena
from voiceplan.evaluation import configured_points, evaluate_points, write_reports
from voiceplan.planners import Planner, get_planner
from voiceplan.runner.stage import StageError
from voiceplan.tracking import tracked_run


def run(cfg: DictConfig) -> dict[str, Any]:
    spec = cfg.eval.baseline
    params = {"planner": spec.planner, "eval.splits": list(cfg.eval.splits),
              "noise.wer_levels": list(cfg.noise.wer_levels), "noise.eval_splits": list(cfg.noise.eval_splits)}

    def planner_for(split: str) -> Planner:
        return get_planner(spec.planner, split_arena(cfg, split))

    with tracked_run("evaluate_baseline", params, cfg) as run_log:
        try:
            results = evaluate_points(planner_for, configured_points(cfg), cfg)
        except FileNotFoundError as exc:
            raise StageError(str(exc)) from None
        report = write_reports(results, cfg.paths.reports, "baseline", spec.title)
        run_log.metrics_from(report.spoken, "spoken.")
        run_log.metrics_from(report.clean_summaries())
        run_log.metrics_from(report.sweep, "wer.")
        run_log.artifact(report.figure)
    return {"clean": report.clean, "sweep": report.sweep, "spoken": report.spoken}
