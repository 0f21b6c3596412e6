"""Scoring a planner on evaluation points; the `evaluate` stage (voiceplan.pipeline.evaluate) is its one caller
that writes reports.

Import from the submodules: `voiceplan.evaluation.run.evaluate_planner` (plan and score one list of examples)
and `voiceplan.evaluation.points` (`EvalPoint`: which copy of which split, its file, its sample size). This
package imports nothing, so a caller of one of them loads neither the other nor the reporting figures.
"""
from typing import Any


def __getattr__(name: str) -> Any:
    """`from voiceplan.evaluation import evaluate_planner`, still used by the training callback, resolved on
    first use (nothing is imported with the package); new callers import `voiceplan.evaluation.run`."""
    if name == "evaluate_planner":
        from voiceplan.evaluation.run import evaluate_planner

        return evaluate_planner
    raise AttributeError(f"module {__name__!r} has no attribute {name!r}")
