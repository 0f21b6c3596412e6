"""The semantic map the robot knows, as the prompt's environment JSON (the paper's Fig. 2)."""
from __future__ import annotations

import math
import random
from typing import TYPE_CHECKING, Any

from voiceplan.world.state import WorldObject, WorldState

if TYPE_CHECKING:
    from voiceplan.arenas.model import Arena


def _distance(a: tuple[float, float], b: tuple[float, float]) -> float:
    return round(math.hypot(a[0] - b[0], a[1] - b[1]), 3)


def semantic_map(world: WorldState, omit_share: float = 0.0, rng: random.Random | None = None) -> dict[str, Any]:
    """Rooms → surfaces (with straight-line distance from the robot and the objects known on them)
    plus the generic locations. `omit_share` of the objects are left out: the map is the robot's
    knowledge, which may be incomplete, while the world state stays the truth."""
    rng = rng or random.Random(0)
    if world.robot_xy is not None:
        origin = world.robot_xy
    else:
        start = world.location(world.robot_location)
        origin = (start.x, start.y) if start else (0.0, 0.0)
    known = [o for o in world.objects if not (omit_share and rng.random() < omit_share)]
    rooms = []
    for room in world.rooms:
        surfaces, generic = [], []
        for loc in world.locations:
            if loc.room != room:
                continue
            dist = _distance(origin, (loc.x, loc.y))
            if loc.placement:
                surfaces.append({"name": loc.name, "distance": dist,
                                 "contains_objects": [o.name for o in known if o.location == loc.name]})
            else:
                entry_loc: dict[str, Any] = {"name": loc.name, "distance": dist}
                here = [o.name for o in known if o.location == loc.name]
                if here:  # e.g. ALFRED's desk lamp: an object the robot walks up to
                    entry_loc["contains_objects"] = here
                generic.append(entry_loc)
        entry: dict[str, Any] = {"name": room, "contains_surfaces": surfaces}
        if generic:
            entry["contains_locations"] = generic
        rooms.append(entry)
    return {"rooms": rooms}


def arena_semantic_map(arena: "Arena") -> dict[str, Any]:
    """The map a robot has before exploring: every object on its category's default location.

    Used when a plan is requested for an arena without a particular world state (`voiceplan plan --env`).
    """
    objects = []
    for obj in arena.objects:
        where = arena.category(obj.category).default_location
        if where:
            objects.append(WorldObject(id=obj.name, name=obj.name, category=obj.category, location=where))
    world = WorldState(arena=arena.name, rooms=list(arena.rooms), locations=arena.world_locations(),
                       objects=objects, robot_location=arena.start, operator_location=arena.start)
    return semantic_map(world)
