"""Arena geography the generators sample from: rooms, placements, where people may stand, destinations.

Pure functions of the arena (no RNG): the families decide what to sample.
"""
from __future__ import annotations

import math
from collections.abc import Sequence

from voiceplan.arenas.model import Arena, ArenaLocation


def room_of(arena: Arena, place: str) -> str:
    """The room a location is in (a room is its own room)."""
    return place if place in arena.rooms else arena.location(place).room


def in_scope(arena: Arena, where: str, location: str) -> bool:
    """Whether something on/at `location` is in the robot's scope at `where` (a location or a room)."""
    if where == location:
        return True
    if where in arena.rooms:
        try:
            return arena.location(location).room == where
        except KeyError:  # held by someone: not on a location
            return False
    return False


def placements_in(arena: Arena, room: str | None = None) -> list[ArenaLocation]:
    """The placements of `room` (None: of the whole arena), in map order."""
    return [loc for loc in arena.placements if room is None or loc.room == room]


def person_spots(arena: Arena, room: str | None = None, start: str | None = None) -> list[ArenaLocation]:
    """Where a person can stand: not a door, not the operator's spot at the robot's start
    (`start`, default the arena's)."""
    start = start or arena.start
    return [loc for loc in arena.locations
            if not loc.door and loc.name != start and (room is None or loc.room == room)]


def person_rooms(arena: Arena, start: str | None = None) -> list[str]:
    """Rooms searched for people: ones with spots, except the start room, so `person` never means the
    operator (who stands at the start)."""
    start = start or arena.start
    start_room = arena.location(start).room
    return [r for r in arena.rooms if r != start_room and person_spots(arena, r, start)]


def destinations(arena: Arena, exclude: Sequence[str] = ()) -> list[str]:
    """Where a person can be guided or followed to: the rooms, then the locations that are not doors,
    leaving out the places in `exclude` and every location of a room in `exclude`."""
    pool = [r for r in arena.rooms if r not in exclude]
    pool += [loc.name for loc in arena.locations if not loc.door and loc.name not in exclude
             and loc.room not in exclude]
    return pool


def distance_from_start(arena: Arena, location: str) -> float:
    """Straight-line distance from the robot's start (what the semantic map's `distance` measures)."""
    start, loc = arena.location(arena.start), arena.location(location)
    return math.hypot(start.x - loc.x, start.y - loc.y)


__all__ = ["destinations", "distance_from_start", "in_scope", "person_rooms", "person_spots", "placements_in",
           "room_of"]
