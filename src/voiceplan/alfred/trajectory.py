"""One ALFRED trajectory (traj_data.json), parsed into the few typed facts the converter uses.

Why a parsed form: the raw JSON nests what we need (which instance an action touches, where the agent
stands) in planner-specific fields; reading them once here keeps the plan, world and goal builders simple
and turns malformed files into one clear error instead of a KeyError deep inside conversion.
"""
from __future__ import annotations

import json
import re
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from voiceplan.alfred.facts import class_of_object_id, name_of, position_of_object_id

Xyz = tuple[float, float, float]

GRID = 0.25  # GotoLocation poses `loc|gx|gz|rotation|horizon` are in 0.25 m grid units
_SPACES = re.compile(r"\s+")


class TrajectoryError(ValueError):
    """A traj_data.json that cannot be read as an ALFRED trajectory; `reason` is a short drop key."""

    def __init__(self, reason: str, detail: str = "") -> None:
        super().__init__(f"{reason}: {detail}" if detail else reason)
        self.reason = reason


@dataclass(frozen=True)
class Ref:
    """An instance a planner action names: its class and where it is (None when not recorded)."""

    name: str
    object_id: str | None
    xyz: Xyz | None


@dataclass(frozen=True)
class Step:
    """One plan.high_pddl entry."""

    action: str                  # ALFRED discrete action (GotoLocation, PickupObject, ...)
    args: tuple[str, ...]        # discrete_action args: ALFRED's lower-case names
    target: Ref | None = None    # the object acted on
    receptacle: Ref | None = None  # where it is taken from / put into / processed in
    agent_xz: tuple[float, float] | None = None  # GotoLocation: where the agent ends up


@dataclass(frozen=True)
class Pose:
    """An object instance of the scene's initial state (scene.object_poses)."""

    name: str
    object_name: str
    xyz: Xyz


@dataclass(frozen=True)
class Trajectory:
    split: str
    task: str
    trial: str
    task_type: str
    pddl_params: dict[str, Any]
    floor_plan: str
    start_xz: tuple[float, float]
    poses: tuple[Pose, ...]
    toggles_on: dict[str, bool]   # class name -> initial isOn (scene.object_toggles)
    steps: tuple[Step, ...]
    instructions: tuple[str, ...]  # normalised task_desc of each annotation

    @property
    def key(self) -> str:
        return f"{self.split}/{self.task}/{self.trial}"

    @property
    def slices(self) -> bool:
        return bool(self.pddl_params.get("object_sliced")) or any(s.action == "SliceObject" for s in self.steps)


def normalise_text(text: str) -> str:
    return _SPACES.sub(" ", text).strip()


def _coordinate_ref(value: Any) -> Ref | None:
    """`coordinate*ObjectId` = [Class, [x, x, z, z, y, y] * 4] (ALFRED's quarter-metre planner grid)."""
    if not (isinstance(value, list) and len(value) == 2 and isinstance(value[0], str)):
        return None
    c = value[1]
    try:
        xyz = ((c[0] + c[1]) / 8.0, (c[4] + c[5]) / 8.0, (c[2] + c[3]) / 8.0)
    except (IndexError, TypeError):
        xyz = None
    return Ref(name_of(value[0]), None, xyz)


def _id_ref(object_id: Any) -> Ref | None:
    if not isinstance(object_id, str) or not object_id:
        return None
    return Ref(class_of_object_id(object_id), object_id, position_of_object_id(object_id))


def _agent_xz(location: Any) -> tuple[float, float] | None:
    parts = location.split("|") if isinstance(location, str) else []
    try:
        return float(parts[1]) * GRID, float(parts[2]) * GRID
    except (IndexError, ValueError):
        return None


def _step(entry: dict[str, Any]) -> Step:
    discrete, planner = entry["discrete_action"], entry.get("planner_action", {})
    action = discrete["action"]
    args = tuple(name_of(a) for a in discrete.get("args", []))
    if action == "GotoLocation":
        return Step(action, args, agent_xz=_agent_xz(planner.get("location")))
    if action in ("HeatObject", "CoolObject", "CleanObject"):
        # objectId is the appliance here; CleanObject also records the cleaned object's id
        return Step(action, args, target=_id_ref(planner.get("cleanObjectId")),
                    receptacle=_id_ref(planner.get("objectId")))
    receptacle = _id_ref(planner.get("receptacleObjectId")) or _coordinate_ref(
        planner.get("coordinateReceptacleObjectId"))
    if action == "ToggleObject":
        receptacle = None  # its "receptacle" is the toggled object itself
    return Step(action, args, target=_id_ref(planner.get("objectId")), receptacle=receptacle)


def parse_trajectory(data: dict[str, Any], split: str, task: str, trial: str) -> Trajectory:
    try:
        scene = data["scene"]
        init = scene["init_action"]
        poses = tuple(
            Pose(name_of(p["objectName"].split("_")[0]), p["objectName"],
                 (float(p["position"]["x"]), float(p["position"]["y"]), float(p["position"]["z"])))
            for p in scene.get("object_poses", []))
        toggles = {name_of(t["objectType"]): bool(t["isOn"]) for t in scene.get("object_toggles", [])}
        steps = tuple(_step(h) for h in data["plan"]["high_pddl"])
        anns = data["turk_annotations"]["anns"]
        return Trajectory(
            split=split, task=task, trial=trial, task_type=str(data["task_type"]),
            pddl_params=dict(data["pddl_params"]), floor_plan=str(scene["floor_plan"]),
            start_xz=(float(init["x"]), float(init["z"])), poses=poses, toggles_on=toggles, steps=steps,
            instructions=tuple(normalise_text(str(a.get("task_desc", ""))) for a in anns))
    except (KeyError, TypeError, ValueError, AttributeError) as exc:
        raise TrajectoryError("malformed_trajectory", f"{split}/{task}/{trial}: {exc!r}") from exc


def load_trajectory(path: Path, split: str) -> Trajectory:
    """Read `<root>/<split>/<task>/<trial>/traj_data.json`."""
    try:
        with open(path, encoding="utf-8") as fh:
            data = json.load(fh)
    except (OSError, json.JSONDecodeError) as exc:
        raise TrajectoryError("unreadable_trajectory", f"{path}: {exc}") from exc
    if not isinstance(data, dict):
        raise TrajectoryError("malformed_trajectory", str(path))
    return parse_trajectory(data, split, path.parent.parent.name, path.parent.name)


def trajectory_paths(root: Path, split: str) -> list[Path]:
    """Every traj_data.json of a split, in a fixed (sorted) order."""
    return sorted((root / split).glob("*/*/traj_data.json"), key=lambda p: (p.parent.parent.name, p.parent.name))
