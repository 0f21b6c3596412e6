"""What a planner is asked (hypotheses + semantic map), checked once and the same way for every planner.

Why one check: the rule planner and the LLM planner read the same untrusted input (a JSONL line may carry any
`map`, any text), and each used to find its own faults its own way: the rule planner refused a malformed map
on its line, the LLM's prompt code raised on it and lost the batch, and neither bounded the map. Here the
request is refused, with a reason naming the field or the limit (conf/limits/default.yaml), before any
planner or model code runs; nothing over a limit is cut to fit. The batch reader (voiceplan.planners.batch),
the single-command CLI and each planner's own plan/plan_batch call `refusal`, so a library caller
(evaluation, training's dev check) gets the same answers as the command line.

The map shape (docs/data.md) is the one voiceplan.arenas.semantic_map writes and llm.prompt.map_text reads:
`{"rooms": [{"name", "contains_surfaces": [{"name", "distance", "contains_objects": [names]}],
"contains_locations": [{"name", "distance", "contains_objects"?: [names]}]}]}`. Fields outside it are
refused too: the LLM reads the map as JSON, so an unknown field would be free text in its prompt.
"""
from __future__ import annotations

import json
import math
from collections.abc import Mapping, Sequence
from typing import Any

from voiceplan.limits import Limits, default_limits, kind_of, name_problem

EMPTY_COMMAND = "empty command"

_ROOM_FIELDS = ("name", "contains_surfaces", "contains_locations")
_PLACE_FIELDS = ("name", "distance", "contains_objects")
_HUGE = 10**300  # an int this large overflows float: not a usable distance


class MapShapeError(ValueError):
    """The semantic map is not in the documented shape, or is over a size limit (the message names which)."""


def _too_many_names(where: str, limits: Limits) -> MapShapeError:
    return MapShapeError(f"semantic map: {where} has more than {limits.max_names_per_room} names (surfaces, "
                         "locations and the objects they list), the limit (max_names_per_room in conf/limits)")


def _fields(entry: Any, where: str, known: tuple[str, ...]) -> Mapping[str, Any]:
    if not isinstance(entry, Mapping):
        raise MapShapeError(f"semantic map: {where} must be an object, got {kind_of(entry)}")
    unknown = [k for k in entry if k not in known]
    if unknown:
        raise MapShapeError(f"semantic map: {where} has the unknown field {str(unknown[0])[:40]!r} "
                            f"(known: {', '.join(known)})")
    return entry


def _name(value: Any, where: str, limits: Limits | None) -> str:
    problem = name_problem(value, limits)
    if problem is not None:
        raise MapShapeError(f"semantic map: {where}.name {problem}")
    return value


def _distance(entry: Mapping[str, Any], where: str, name: str) -> float:
    if "distance" not in entry:
        raise MapShapeError(f"semantic map: {where}.distance is missing (metres from the robot, for {name!r})")
    value = entry["distance"]
    if isinstance(value, bool) or not isinstance(value, (int, float)):
        raise MapShapeError(f"semantic map: {where}.distance of {name!r} is not a number, got {kind_of(value)}")
    number = float(value) if isinstance(value, float) or abs(value) < _HUGE else math.inf
    if not math.isfinite(number):  # NaN compares false with everything: the "nearest" would be arbitrary
        raise MapShapeError(f"semantic map: {where}.distance of {name!r} is not a finite number")
    return number


def _list(entry: Mapping[str, Any], key: str, where: str) -> list[Any]:
    value = entry.get(key, [])
    if value is None:
        return []
    if not isinstance(value, list):
        raise MapShapeError(f"semantic map: {where}.{key} must be a list, got {kind_of(value)}")
    return value


def _place(entry: Any, where: str, limits: Limits | None) -> int:
    """Checks one surface or location; returns how many names it holds (itself and its objects)."""
    place = _fields(entry, where, _PLACE_FIELDS)
    name = _name(place.get("name"), where, limits)
    _distance(place, where, name)
    objects = _list(place, "contains_objects", where)
    if limits is not None and len(objects) >= limits.max_names_per_room:
        raise _too_many_names(where, limits)
    for i, obj in enumerate(objects):
        problem = name_problem(obj, limits)
        if problem is not None:
            raise MapShapeError(f"semantic map: {where}.contains_objects[{i}] {problem}")
    return 1 + len(objects)


def check_map(semantic_map: Any, limits: Limits | None = None) -> None:
    """Raise MapShapeError unless `semantic_map` is None or a map of the documented shape within `limits`
    (None: the shape only). Counts are checked before the entries they count, so the work is bounded too."""
    if semantic_map is None:
        return
    smap = _fields(semantic_map, "map", ("rooms",))
    rooms = _list(smap, "rooms", "map")
    if limits is not None and len(rooms) > limits.max_rooms:
        raise MapShapeError(f"semantic map: {len(rooms)} rooms, over the limit of {limits.max_rooms} "
                            "(max_rooms in conf/limits)")
    for r, entry in enumerate(rooms):
        where = f"rooms[{r}]"
        room = _fields(entry, where, _ROOM_FIELDS)
        _name(room.get("name"), where, limits)
        names = 0
        for key in ("contains_surfaces", "contains_locations"):
            places = _list(room, key, where)
            if limits is not None and names + len(places) > limits.max_names_per_room:
                raise _too_many_names(where, limits)
            for i, place in enumerate(places):
                names += _place(place, f"{where}.{key}[{i}]", limits)
                if limits is not None and names > limits.max_names_per_room:
                    raise _too_many_names(where, limits)


def _hypotheses_refusal(hypotheses: Any, limits: Limits) -> str | None:
    if isinstance(hypotheses, str) or not isinstance(hypotheses, Sequence):
        return "the hypotheses must be a list of strings"
    if len(hypotheses) > limits.max_hypotheses:
        return f"{len(hypotheses)} hypotheses, over the limit of {limits.max_hypotheses} (--max-hypotheses)"
    if not all(isinstance(h, str) for h in hypotheses):
        return "a hypothesis is not text"
    if not any(h.strip() for h in hypotheses):
        return EMPTY_COMMAND
    longest = max(len(h) for h in hypotheses)
    if longest > limits.max_chars:
        return f"a hypothesis of {longest} characters, over the limit of {limits.max_chars} (--max-chars)"
    return None


def input_chars(hypotheses: Sequence[str], semantic_map: Any) -> int:
    """The request's size in characters: the map as compact JSON (what the LLM reads) plus every hypothesis."""
    smap = 0 if semantic_map is None else len(json.dumps(semantic_map, ensure_ascii=False, separators=(",", ":")))
    return smap + sum(len(h) for h in hypotheses)


def refusal(hypotheses: Any, semantic_map: Any, limits: Limits | None = None) -> str | None:
    """Why this request cannot be planned (the reason for its empty plan), or None when it can: hypotheses
    that are not a list of strings, too many or too long, all blank ("empty command"); a map not of the
    documented shape or over a size limit; a request over `max_input_chars` in all."""
    limits = limits or default_limits()
    reason = _hypotheses_refusal(hypotheses, limits)
    if reason is not None:
        return reason
    try:
        check_map(semantic_map, limits)
    except MapShapeError as exc:
        return str(exc)
    except RecursionError:
        return "semantic map: nested too deeply"
    size = input_chars(hypotheses, semantic_map)
    if size > limits.max_input_chars:
        return (f"the request (map and hypotheses) has {size} characters, over the limit of "
                f"{limits.max_input_chars} (max_input_chars in conf/limits)")
    return None


__all__ = ["EMPTY_COMMAND", "MapShapeError", "check_map", "input_chars", "refusal"]
