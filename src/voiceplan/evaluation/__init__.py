"""Running a planner over datasets and scoring it in the simulator (shared by every evaluation stage)."""
from voiceplan.evaluation.run import evaluate_planner

__all__ = ["evaluate_planner"]
