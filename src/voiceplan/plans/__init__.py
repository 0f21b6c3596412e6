"""Plans: the executor's action vocabulary, its schema, and validation against an arena."""
from voiceplan.plans.schema import ACTION_NAMES, Action, Plan, plan_json_schema

__all__ = ["ACTION_NAMES", "Action", "Plan", "plan_json_schema"]
