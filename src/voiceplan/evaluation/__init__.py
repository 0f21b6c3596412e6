"""Running a planner over datasets and scoring it in the simulator (shared by every evaluation stage).

`evaluate_planner(planner, examples)` scores one list of examples; `evaluate_points(factory, points, cfg)`
sweeps a planner over evaluation points (clean, simulated WER, spoken); `write_reports` turns the results
into the metrics, plot, table and figure files every evaluation stage writes.
"""
from voiceplan.evaluation.points import EvalPoint, configured_points
from voiceplan.evaluation.report import write_reports
from voiceplan.evaluation.run import evaluate_planner
from voiceplan.evaluation.sweep import REPORTED, PlannerFactory, PointResult, evaluate_points, summary

__all__ = ["REPORTED", "EvalPoint", "PlannerFactory", "PointResult", "configured_points", "evaluate_planner",
           "evaluate_points", "summary", "write_reports"]
