"""Goal conditions of an ALFRED task, from its task_type and pddl_params (ALFRED's PDDL goal templates).

Why here: ALFRED's goals are defined per task type over class names; this maps them onto voiceplan's goal
predicates (voiceplan.world.goals) with the same lower-case names the plan and world use.
"""
from __future__ import annotations

from typing import Any

from pydantic import TypeAdapter

from voiceplan.alfred.facts import name_of
from voiceplan.world.goals import Goal

ROBOT = "robot"  # the holder in look_at_obj_in_light: the robot keeps the object in hand
_GOAL = TypeAdapter(Goal)

_PROCESS = {
    "pick_clean_then_place_in_recep": "cleaned",
    "pick_heat_then_place_in_recep": "heated",
    "pick_cool_then_place_in_recep": "cooled",
}


class UnknownTaskType(ValueError):
    def __init__(self, task_type: str) -> None:
        super().__init__(f"unknown ALFRED task type {task_type!r}")
        self.reason = f"unknown_task_type: {task_type}"


def _param(params: dict[str, Any], key: str) -> str:
    value = params.get(key) or ""
    if not isinstance(value, str) or not value.strip():
        raise ValueError(f"pddl_params.{key} is empty")
    return name_of(value)


def alfred_goals(task_type: str, params: dict[str, Any]) -> list[Goal]:
    """Goal predicates for one ALFRED task; raises UnknownTaskType / ValueError (missing parameter)."""
    obj = _param(params, "object_target")
    if task_type == "look_at_obj_in_light":
        raw = [{"pred": "holding", "person": ROBOT, "object": obj},
               {"pred": "is_on", "object": _param(params, "toggle_target")}]
    elif task_type == "pick_and_place_simple":
        raw = [{"pred": "object_at", "object": obj, "location": _param(params, "parent_target")}]
    elif task_type == "pick_two_obj_and_place":
        raw = [{"pred": "object_at", "object": obj, "location": _param(params, "parent_target"), "count": 2}]
    elif task_type == "pick_and_place_with_movable_recep":
        mrecep = _param(params, "mrecep_target")
        raw = [{"pred": "object_at", "object": obj, "location": mrecep},
               {"pred": "object_at", "object": mrecep, "location": _param(params, "parent_target")}]
    elif task_type in _PROCESS:
        raw = [{"pred": _PROCESS[task_type], "object": obj},
               {"pred": "object_at", "object": obj, "location": _param(params, "parent_target")}]
    else:
        raise UnknownTaskType(task_type)
    return [_GOAL.validate_python(g) for g in raw]
