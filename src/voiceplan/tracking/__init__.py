"""Experiment tracking: every stage run is an MLflow run."""
from voiceplan.tracking.mlflow_run import tracked_run

__all__ = ["tracked_run"]
