"""Parsing and validating a plan: the one place that decides whether text or a dict is a plan.

Planners (to turn model output into a plan or an "unparseable" refusal), the simulator (to score) and the
CLI all call `parse_plan`; it lives beside the schema so none of them has to import another to get it.
"""
from __future__ import annotations

import json
from collections.abc import Mapping
from functools import lru_cache
from typing import Any

from jsonschema import Draft202012Validator
from pydantic import ValidationError

from voiceplan.io import bounded_int
from voiceplan.plans.schema import Plan, plan_json_schema

PlanLike = Plan | Mapping[str, Any] | str | None


class PlanError(ValueError):
    """The model's output is not a plan; the message says why."""


def _schema_error(exc: ValidationError) -> str:
    errors = exc.errors()
    first = errors[0]
    where = ".".join(str(p) for p in first["loc"]) or "plan"
    more = f" (+{len(errors) - 1} more)" if len(errors) > 1 else ""
    return f"violates the plan schema: {where}: {first['msg']}{more}"


def parse_plan(plan_like: PlanLike) -> Plan:
    """A Plan from a Plan, a dict, or a model's raw JSON text; PlanError says what is wrong, for any value:
    text that is not JSON, an integer too long to convert, nesting too deep for the validators."""
    try:
        return _parse(plan_like)
    except RecursionError:
        raise PlanError("violates the plan schema: nested too deeply") from None


def parse_plan_entry(entry: Mapping[str, Any]) -> Plan:
    """The plan of one line of a plans file (`{"id", "actions"}`, `actions` a list or JSON text, or the older
    `{"id", "error"}`): the one reader `simulate` scores with, so any bad value is an invalid plan, never an
    exception."""
    if "error" in entry:
        raise PlanError(f"planner error: {entry['error']}")
    if "actions" not in entry:
        raise PlanError("violates the plan schema: no 'actions' field")
    actions = entry["actions"]
    return parse_plan(actions if isinstance(actions, str) else {"actions": actions})


def _parse(plan_like: PlanLike) -> Plan:
    if isinstance(plan_like, Plan):
        return plan_like
    if plan_like is None:
        raise PlanError("no plan")
    if isinstance(plan_like, (str, bytes)):
        try:
            plan_like = json.loads(plan_like, parse_int=bounded_int)
        except ValueError as exc:  # JSONDecodeError, UnicodeDecodeError, an integer of thousands of digits
            raise PlanError(f"not JSON: {exc}") from None
    if not isinstance(plan_like, Mapping):
        raise PlanError(f"violates the plan schema: expected an object with 'actions', got {type(plan_like).__name__}")
    try:
        plan = Plan.model_validate(dict(plan_like))
    except ValidationError as exc:
        raise PlanError(_schema_error(exc)) from None
    # the JSON schema (the decoding grammar's source) is stricter than the model: e.g. no null fields
    error = next(iter(_validator().iter_errors(dict(plan_like))), None)
    if error is not None:
        where = ".".join(str(p) for p in error.absolute_path) or "plan"
        raise PlanError(f"violates the plan schema: {where}: {error.message}")
    return plan


@lru_cache(maxsize=1)
def _validator() -> Draft202012Validator:
    return Draft202012Validator(plan_json_schema())
