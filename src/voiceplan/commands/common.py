"""What every command family (gpsr/egpsr through `legacy_common`, gpsr2024 through `gpsr2024_parts`)
needs to agree on: how an object reference matches (docs/actions.md, "Resolving references"), what a
superlative compares, where people may stand, and a few words of the command language.

One definition each, so the ground truth of all families follows the same rules as the parser and the
simulator read them. Everything here is pure (no RNG): the families decide what to sample.
"""
from __future__ import annotations

from collections.abc import Mapping, Sequence

from voiceplan.arenas.model import Arena, ArenaLocation, ArenaObject
from voiceplan.commands.builder import WorldBuilder
from voiceplan.language.refs import refers_to_object
from voiceplan.language.vocabulary import vocabulary
from voiceplan.world.state import WorldObject


# --- words ------------------------------------------------------------------------------------------

def article(phrase: str) -> str:
    """The phrase with its indefinite article: `a coke`, `an apple`, `an orange t shirt`."""
    return ("an " if phrase[:1].lower() in "aeiou" else "a ") + phrase


def place_phrase(arena: Arena, where: str) -> str:
    """"in the kitchen" for a room, "at the desk" for a location."""
    return f"in the {where}" if where in arena.rooms else f"at the {where}"


def count_templates(table: Mapping[str, Mapping[str, Sequence[str]]]) -> int:
    """How many templates a family's table (task kind -> variant -> templates) holds."""
    return sum(len(ts) for variants in table.values() for ts in variants.values())


# --- matching (docs/actions.md, "Resolving references") ---------------------------------------------

def spec_matches(arena: Arena, spec: ArenaObject | WorldObject, ref: str) -> bool:
    """Whether an object of this kind matches `ref` (`voiceplan.language.refers_to_object`)."""
    return refers_to_object(ref, spec.name, arena.category(spec.category))


def object_matches(arena: Arena, obj: WorldObject, ref: str) -> bool:
    """Whether a placed object matches `ref`: its id, or anything its kind matches (`spec_matches`)."""
    return ref == obj.id or spec_matches(arena, obj, ref)


def metric(obj: WorldObject | ArenaObject, superlative: str) -> float:
    """The value a superlative maximises (vocabulary `superlatives`: `-size_cm` means smallest)."""
    field = vocabulary()["superlatives"][superlative]
    sign = -1.0 if field.startswith("-") else 1.0
    return sign * float(getattr(obj, field.lstrip("-")))


# --- arena geography --------------------------------------------------------------------------------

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


# --- people -----------------------------------------------------------------------------------------

def unused_name(builder: WorldBuilder) -> str:
    """A random arena name nobody in the world has yet (a name then singles one person out)."""
    return builder.random_name({p.name for p in builder.people if p.name})
