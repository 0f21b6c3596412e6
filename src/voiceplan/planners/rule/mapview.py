"""What the planner reads off the robot's semantic map (the prompt's environment JSON, paper Fig. 2).

Why a view: the map is untrusted input (a JSONL line may carry any `map`), so it is checked first by the
check every planner shares (voiceplan.planners.request.check_map: a malformed map gives MapError, the same
reason the LLM planner gives) and then read once into plain lists.
"""
from __future__ import annotations

from collections.abc import Callable, Mapping
from dataclasses import dataclass, field
from typing import Any

from voiceplan.planners.request import MapShapeError as MapError
from voiceplan.planners.request import check_map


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


def read_map(semantic_map: Mapping[str, Any] | None) -> MapView:
    """The view of a semantic map (None: an empty view); MapError when it is not of the documented shape."""
    view = MapView()
    check_map(semantic_map)
    if semantic_map is None:
        return view
    order = 0
    for room in semantic_map.get("rooms") or []:
        room_name = room["name"]
        view.rooms.append(room_name)
        names = view.room_locations.setdefault(room_name, [])
        for surface in room.get("contains_surfaces") or []:
            name, distance = surface["name"], float(surface["distance"])
            objects = tuple(surface.get("contains_objects") or [])
            view.surfaces.append(Surface(name, room_name, distance, objects, order))
            view.distances[name] = distance
            names.append(name)
            order += 1
        for location in room.get("contains_locations") or []:
            view.distances[location["name"]] = float(location["distance"])
            names.append(location["name"])
    return view


__all__ = ["MapError", "MapView", "Surface", "read_map"]
