"""Planners: text (or ASR hypotheses) plus the robot's semantic map -> a plan."""
from voiceplan.planners.base import Planner, PlanResult, get_planner

__all__ = ["PlanResult", "Planner", "get_planner"]
