"""ALFRED's per-scene layout files (gen/layouts): the receptacle instances of a floor plan.

`FloorPlanN-openable.json` maps each receptacle's objectId (which encodes its position) to the agent pose
used to interact with it. (`FloorPlanN-objects.json` only lists class names, without positions, so nothing
in a world state can be placed from it; it is not read.) Many trajectories share a floor plan, so each
file is read once per process (cached).
"""
from __future__ import annotations

import json
from dataclasses import dataclass
from functools import lru_cache
from pathlib import Path

from voiceplan.alfred.facts import class_of_object_id, position_of_object_id
from voiceplan.alfred.source import AlfredSourceError

Xyz = tuple[float, float, float]


@dataclass(frozen=True)
class Receptacle:
    name: str        # lower-case class, e.g. "countertop", "sinkbasin"
    object_id: str
    xyz: Xyz


@dataclass(frozen=True)
class SceneLayout:
    floor_plan: str
    receptacles: tuple[Receptacle, ...]


class LayoutError(AlfredSourceError):
    """A layout file that exists but cannot be read (a setup problem, reported like missing data)."""


def _read(path: Path) -> object:
    try:
        with open(path, encoding="utf-8") as fh:
            return json.load(fh)
    except (OSError, json.JSONDecodeError) as exc:
        raise LayoutError(f"cannot read ALFRED layout {path}: {exc}") from exc


@lru_cache(maxsize=None)
def _load(layouts_dir: str, floor_plan: str) -> SceneLayout | None:
    openable = Path(layouts_dir) / f"{floor_plan}-openable.json"
    if not openable.is_file():
        return None
    raw = _read(openable)
    if not isinstance(raw, dict):
        raise LayoutError(f"{openable}: expected an object keyed by receptacle objectIds")
    receptacles = []
    for object_id in sorted(raw):
        xyz = position_of_object_id(object_id)
        if xyz is not None:
            receptacles.append(Receptacle(class_of_object_id(object_id), object_id, xyz))
    return SceneLayout(floor_plan, tuple(receptacles))


def load_layout(layouts_dir: str | Path | None, floor_plan: str) -> SceneLayout | None:
    """The layout of `floor_plan`, or None when no layouts dir is given or it has no file for the scene."""
    if layouts_dir is None:
        return None
    return _load(str(Path(layouts_dir).resolve()), floor_plan)
