"""The map-consistency check `generate_commands` runs on every example of an incomplete command.

"bring me a drink" leaves out where the drink is: the ground truth goes to the placement nearest to
the robot that holds a matching object in the world. The semantic map may leave objects out
(`map_omit_share`); then the nearest match a planner can see may be elsewhere, and the example would
ask for knowledge the robot does not have. Such examples are dropped.
"""
from __future__ import annotations

from collections.abc import Callable, Mapping
from typing import Any

from voiceplan.arenas.model import Arena
from voiceplan.commands.objects import spec_matches
from voiceplan.datasets.example import Example


def leaves_out_location(frame: Mapping[str, Any]) -> bool:
    """Whether a command names an object but not where it is ("bring me a drink"): the plan then
    goes to the nearest placement holding a match, read off the map."""
    slots = frame.get("slots", {})
    return "object" in slots and not ({"source", "room", "place"} & set(slots))


def nearest_in_map_check(arena: Arena) -> Callable[[Example], str | None]:
    """A `generate_split` check for `arena`: None, or why the map contradicts an incomplete command's plan.

    The ground truth goes to the placement nearest to the robot that holds a matching object in the
    world; the semantic map may leave objects out (`map_omit_share`), and then the nearest match the
    planner can see may be elsewhere. Such examples should be dropped (compose with the simulator check).
    """
    def check(example: Example) -> str | None:
        if not leaves_out_location(example.frame):
            return None
        ref = example.frame["slots"]["object"]
        target = next((act.destination for act in example.plan.actions if act.action == "move_to"), None)
        near: list[tuple[float, str]] = []
        for room in example.map.get("rooms", []):
            for surface in room.get("contains_surfaces", []):
                if any(spec.name in surface.get("contains_objects", []) and spec_matches(arena, spec, ref)
                       for spec in arena.objects):
                    near.append((surface["distance"], surface["name"]))
        if not near:
            return "the map shows no place holding the object"
        near.sort()
        if len(near) > 1 and near[0][0] == near[1][0]:
            return "two places in the map hold the object equally near"
        return None if near[0][1] == target else "the map's nearest match is not where the plan goes"

    return check


__all__ = ["leaves_out_location", "nearest_in_map_check"]
