"""Compile a WorldState into the executor net's initial marking, once per distinct world.

A dataset has thousands of examples but far fewer distinct worlds (ALFRED annotations share a scene,
noisy copies of a command share its world), so compiled worlds are cached by a fingerprint of the world.
"""
from __future__ import annotations

import hashlib
from collections import Counter, OrderedDict
from dataclasses import dataclass

from voiceplan.plans.schema import OPERATOR
from voiceplan.sim.net import EMPTY, Marking, MultiSet
from voiceplan.sim.refs import ROBOT, WorldIndex
from voiceplan.world.state import WorldState


@dataclass
class CompiledWorld:
    """A world as the net sees it: its static index and the initial marking (copied for every run)."""

    fingerprint: str
    index: WorldIndex
    initial: Marking


def fingerprint(world: WorldState) -> str:
    return hashlib.blake2b(world.model_dump_json().encode("utf-8"), digest_size=16).hexdigest()


def initial_marking(index: WorldIndex) -> Marking:
    """Tokens for where everything is when the command is given (docs/actions.md, "World state")."""
    w = index.world
    held = [o.id for o in w.objects if o.location == ROBOT]
    people = [(p.id, p.location) for p in w.people]
    if not any(pid == OPERATOR for pid, _ in people):
        people.append((OPERATOR, w.operator_location))
    places = {
        "robot": [w.robot_location],
        "hand": [held[0] if held else EMPTY],
        "object_at": [(o.id, o.location) for o in w.objects],
        "person_at": people,
        "met": [OPERATOR],
        "is_open": [(loc.name, loc.is_open if loc.openable else True) for loc in w.locations],
        "switch": [(o.id, o.is_on) for o in w.objects if o.toggleable],
        "carried": list(index.initial_carried),
        "places": sorted(index.room_of),
        "scope": sorted(index.scope_pairs),
        "placement": [loc.name for loc in w.locations if loc.placement],
        "openable": [loc.name for loc in w.locations if loc.openable],
        "appliance": [(loc.name, loc.appliance) for loc in w.locations if loc.appliance],
    }
    return Marking((name, multiset(tokens)) for name, tokens in places.items() if tokens)


def multiset(tokens: list) -> MultiSet:
    """A MultiSet filled the way `MultiSet.copy` fills one (a value -> multiplicity update), not token by token."""
    ms = MultiSet()
    ms.update(Counter(tokens))
    return ms


def compile_world(world: WorldState, key: str | None = None) -> CompiledWorld:
    """Index the world and build its initial marking (raises WorldError for a broken world)."""
    index = WorldIndex(world)
    return CompiledWorld(key or fingerprint(world), index, initial_marking(index))


class WorldCache:
    """Least-recently-used cache of compiled worlds, keyed by fingerprint."""

    def __init__(self, size: int = 4096) -> None:
        self.size = size
        self._items: OrderedDict[str, CompiledWorld] = OrderedDict()
        self.hits = self.misses = 0

    def get(self, world: WorldState) -> CompiledWorld:
        key = fingerprint(world)
        hit = self._items.get(key)
        if hit is not None:
            self.hits += 1
            self._items.move_to_end(key)
            return hit
        self.misses += 1
        compiled = compile_world(world, key)
        self._items[key] = compiled
        if len(self._items) > self.size:
            self._items.popitem(last=False)
        return compiled
