"""Plans: the executor's action vocabulary, its schema, parsing/validation, and the plan conventions
(`steps`) that the generators and the planners share."""
from voiceplan.plans.parse import PlanError, PlanLike, parse_plan
from voiceplan.plans.schema import ACTION_NAMES, Action, Plan, plan_json_schema

__all__ = ["ACTION_NAMES", "Action", "Plan", "PlanError", "PlanLike", "parse_plan", "plan_json_schema"]
