"""ALFRED's class facts (alfred.yaml) and the naming rule shared by plans, worlds and goals.

Why one module: the plan's argument names, the world's location/object names and the goals' names must
agree exactly, so every ALFRED class name or objectId is turned into a voiceplan name here and nowhere else.
"""
from __future__ import annotations

import math
from dataclasses import dataclass
from functools import lru_cache
from importlib import resources

import yaml

from voiceplan.world.state import ApplianceKind


@dataclass(frozen=True)
class AlfredFacts:
    rooms: tuple[tuple[int, int, str], ...]
    objects: frozenset[str]              # lower-case names of every ALFRED object class
    receptacles: frozenset[str]          # lower-case names
    movable_receptacles: frozenset[str]  # lower-case names
    appliances: dict[str, ApplianceKind]  # lower-case location name -> kind
    vertical_weight: float
    enclosed: frozenset[str]
    enclosed_above_penalty: float

    def room_of(self, floor_plan: str) -> str:
        """Room type of `FloorPlanN` from ALFRED's numbering (1-30 kitchens, 201-230 living rooms, ...)."""
        digits = "".join(ch for ch in floor_plan if ch.isdigit())
        if not digits:
            raise ValueError(f"not an ALFRED floor plan name: {floor_plan!r}")
        number = int(digits)
        for first, last, room in self.rooms:
            if first <= number <= last:
                return room
        raise ValueError(f"floor plan {floor_plan!r} is outside ALFRED's scene ranges")

    def is_static_receptacle(self, name: str) -> bool:
        return name in self.receptacles and name not in self.movable_receptacles

    def receptacle_score(self, obj: tuple[float, float, float], receptacle: str,
                         at: tuple[float, float, float]) -> float:
        """How unlikely an object at `obj` lies on/in the `receptacle` instance at `at` (lower: likelier)."""
        dy = obj[1] - at[1]
        score = math.hypot(obj[0] - at[0], obj[2] - at[2]) + self.vertical_weight * (dy if dy > 0 else -dy)
        if dy > 0 and receptacle in self.enclosed:
            score += self.enclosed_above_penalty
        return score


@lru_cache(maxsize=1)
def facts() -> AlfredFacts:
    with resources.files("voiceplan.alfred").joinpath("alfred.yaml").open(encoding="utf-8") as fh:
        raw = yaml.safe_load(fh)
    return AlfredFacts(
        rooms=tuple((int(r["first"]), int(r["last"]), str(r["room"])) for r in raw["rooms"]),
        objects=frozenset(name_of(c) for c in raw["objects"]),
        receptacles=frozenset(name_of(c) for c in raw["receptacles"]),
        movable_receptacles=frozenset(name_of(c) for c in raw["movable_receptacles"]),
        appliances={name_of(c): kind for c, kind in raw["appliances"].items()},
        vertical_weight=float(raw["nearest_receptacle"]["vertical_weight"]),
        enclosed=frozenset(name_of(c) for c in raw["nearest_receptacle"]["enclosed"]),
        enclosed_above_penalty=float(raw["nearest_receptacle"]["enclosed_above_penalty"]),
    )


def name_of(alfred_class: str) -> str:
    """voiceplan name of an ALFRED class: lower case, as in high_pddl discrete_action args."""
    return alfred_class.strip().lower()


def class_of_object_id(object_id: str) -> str:
    """Class of an AI2-THOR objectId: `Apple|+00.04|+00.83|+06.46` -> `apple`; a sub-object such as
    `Sink|+01.10|+00.91|-01.60|SinkBasin` is named by its last part (`sinkbasin`)."""
    parts = object_id.split("|")
    return name_of(parts[4] if len(parts) >= 5 and parts[4] else parts[0])


def position_of_object_id(object_id: str) -> tuple[float, float, float] | None:
    """(x, y, z) encoded in an objectId, or None when it encodes none."""
    parts = object_id.split("|")
    try:
        return float(parts[1]), float(parts[2]), float(parts[3])
    except (IndexError, ValueError):
        return None
