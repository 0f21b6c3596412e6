"""Experiment tracking: every stage run is an MLflow run; evaluation points are nested runs of one experiment."""
from voiceplan.tracking.mlflow_run import EVALUATION, tracked_point, tracked_run

__all__ = ["EVALUATION", "tracked_point", "tracked_run"]
