"""What the planner reads off the robot's semantic map (the prompt's environment JSON, paper Fig. 2).

Why a view: the map is untrusted input (a JSONL line may carry any `map`), so it is read once,
defensively, into plain lists; a malformed map gives MapError with the reason instead of a traceback.
"""
from __future__ import annotations

import math
from collections.abc import Callable, Mapping
from dataclasses import dataclass, field
from typing import Any


class MapError(ValueError):
    """The semantic map is not in the environment-JSON shape."""


@dataclass(frozen=True)
class Surface:
    name: str
    room: str
    distance: float
    objects: tuple[str, ...]
    order: int          # position in the map (rooms in order, surfaces in order): breaks distance ties


@dataclass
class MapView:
    rooms: list[str] = field(default_factory=list)
    surfaces: list[Surface] = field(default_factory=list)
    # room -> names in map order: surfaces first, then the other locations
    room_locations: dict[str, list[str]] = field(default_factory=dict)
    distances: dict[str, float] = field(default_factory=dict)

    @property
    def placements(self) -> list[str]:
        return [s.name for s in self.surfaces]

    @property
    def locations(self) -> list[str]:
        return [name for names in self.room_locations.values() for name in names]

    @property
    def object_names(self) -> list[str]:
        return sorted({o for s in self.surfaces for o in s.objects})

    def nearest_holding(self, matches: Callable[[str], bool]) -> str | None:
        """The surface nearest to the robot (map `distance`; ties: map order) that lists an object for which
        `matches(object name)` holds -- where an incomplete command ("bring me a drink") sends the robot."""
        holding = [s for s in self.surfaces if any(matches(o) for o in s.objects)]
        if not holding:
            return None
        return min(holding, key=lambda s: (s.distance, s.order)).name


def _name(entry: Any, what: str) -> str:
    if not isinstance(entry, Mapping) or not isinstance(entry.get("name"), str) or not entry["name"].strip():
        raise MapError(f"semantic map: every {what} needs a 'name' string")
    return entry["name"]


def _distance(entry: Mapping[str, Any]) -> float:
    value = entry.get("distance", 0.0)
    if isinstance(value, bool) or not isinstance(value, (int, float)):
        raise MapError(f"semantic map: distance of {entry['name']!r} is not a number")
    number = float(value) if isinstance(value, float) or abs(value) < 10**300 else math.inf
    if not math.isfinite(number):  # NaN compares false with everything: the "nearest" would be arbitrary
        raise MapError(f"semantic map: distance of {entry['name']!r} is not a finite number")
    return number


def read_map(semantic_map: Mapping[str, Any] | None) -> MapView:
    """The view of a semantic map (None: an empty view)."""
    view = MapView()
    if semantic_map is None:
        return view
    if not isinstance(semantic_map, Mapping) or not isinstance(semantic_map.get("rooms", []), list):
        raise MapError("semantic map: expected an object with a 'rooms' list")
    order = 0
    for room in semantic_map.get("rooms", []):
        room_name = _name(room, "room")
        view.rooms.append(room_name)
        names = view.room_locations.setdefault(room_name, [])
        surfaces = room.get("contains_surfaces", []) or []
        others = room.get("contains_locations", []) or []
        if not isinstance(surfaces, list) or not isinstance(others, list):
            raise MapError(f"semantic map: room {room_name!r} has malformed surfaces/locations")
        for surface in surfaces:
            name = _name(surface, "surface")
            objects = surface.get("contains_objects", []) or []
            if not isinstance(objects, list) or not all(isinstance(o, str) for o in objects):
                raise MapError(f"semantic map: 'contains_objects' of {name!r} must be a list of names")
            view.surfaces.append(Surface(name, room_name, _distance(surface), tuple(objects), order))
            view.distances[name] = _distance(surface)
            names.append(name)
            order += 1
        for location in others:
            name = _name(location, "location")
            view.distances[name] = _distance(location)
            names.append(name)
    return view
