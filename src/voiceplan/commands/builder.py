"""Builds the world state a generated command is executed in.

A task first places what its ground-truth plan needs (the cola on the kitchen cabinet, a waving person
in the kitchen), then fills the rest of the arena with distractors that must not change the answer
(the caller says which ones would, through the `*_ok` predicates).
"""
from __future__ import annotations

import random
from collections.abc import Callable

from voiceplan.arenas.model import Arena, ArenaObject
from voiceplan.language.vocabulary import vocabulary
from voiceplan.world.state import Person, WorldObject, WorldState


class NotExecutable(Exception):
    """The sampled command cannot be made executable in this arena; it is dropped and counted."""


class WorldBuilder:
    def __init__(self, arena: Arena, rng: random.Random, start: str | None = None) -> None:
        self.arena = arena
        self.rng = rng
        self.start = start or arena.start
        self.objects: list[WorldObject] = []
        self.people: list[Person] = []
        self._closed_doors: set[str] = set()

    # objects ------------------------------------------------------------------------------------
    def object_spec(self, name: str | None = None, category: str | None = None) -> ArenaObject:
        """An arena object by name, or a random one of `category` (or of any category)."""
        if name is not None:
            for obj in self.arena.objects:
                if obj.name == name:
                    return obj
            raise KeyError(f"unknown object {name!r}")
        pool = self.arena.objects_in(category) if category else self.arena.objects
        if not pool:
            raise NotExecutable(f"no objects of category {category!r}")
        return self.rng.choice(pool)

    def default_location(self, spec: ArenaObject) -> str:
        cat = self.arena.category(spec.category)
        if cat.default_location:
            return cat.default_location
        return self.rng.choice(self.arena.placements).name

    def add_object(self, name: str | None = None, category: str | None = None,
                   location: str | None = None, color: str | None = None) -> WorldObject:
        spec = self.object_spec(name, category)
        where = location or self.default_location(spec)
        if not self.arena.location(where).placement:
            raise NotExecutable(f"{where!r} is not a placement location")
        index = sum(1 for o in self.objects if o.name == spec.name) + 1
        obj = WorldObject(id=f"{spec.name.replace(' ', '_')}_{index}", name=spec.name,
                          category=spec.category, location=where, size_cm=spec.size_cm,
                          weight_g=spec.weight_g, width_cm=spec.width_cm, color=color)
        self.objects.append(obj)
        return obj

    # people -------------------------------------------------------------------------------------
    def add_person(self, location: str, name: str | None = None, gender: str | None = None,
                   pose: str | None = None, gesture: str | None = None, color: str | None = None,
                   garment: str | None = None) -> Person:
        """A person at `location`; unspecified attributes are random (the world is complete)."""
        vocab = vocabulary()
        if name is not None and gender is None:
            genders = {n.gender for n in self.arena.names if n.name == name and n.gender}
            gender = self.rng.choice(sorted(genders)) if genders else None
        person = Person(
            id=f"person_{len(self.people) + 1}", name=name, location=location,
            gender=gender or self.rng.choice(["male", "female"]),
            pose=pose or self.rng.choice(vocab["poses"]),
            gesture=gesture or self.rng.choice(self.arena.gestures),
            color=color or self.rng.choice(vocab["colors"]),
            garment=garment or self.rng.choice(vocab["garments"]),
        )
        self.people.append(person)
        return person

    def random_name(self, exclude: set[str] | None = None) -> str:
        names = sorted({n.name for n in self.arena.names} - (exclude or set()))
        return self.rng.choice(names)

    # doors --------------------------------------------------------------------------------------
    def close_door(self, name: str) -> None:
        if not self.arena.location(name).door:
            raise NotExecutable(f"{name!r} is not a door")
        self._closed_doors.add(name)

    # distractors --------------------------------------------------------------------------------
    def add_distractors(self, n_objects: int, n_people: int,
                        object_ok: Callable[[WorldObject], bool] = lambda o: True,
                        person_ok: Callable[[Person], bool] = lambda p: True,
                        tries: int = 50) -> None:
        """Add up to n random objects/people, each kept only if the task's predicate accepts it."""
        for _ in range(n_objects):
            for _ in range(tries):
                spec = self.rng.choice(self.arena.objects)
                where = self.rng.choice([self.default_location(spec)] * 3 + [p.name for p in self.arena.placements])
                obj = self.add_object(spec.name, location=where)
                if object_ok(obj):
                    break
                self.objects.pop()
        named = {p.name for p in self.people if p.name}
        spots = [loc.name for loc in self.arena.locations if not loc.door and loc.name != self.start]
        for _ in range(n_people):
            for _ in range(tries):
                name = self.random_name(named) if self.rng.random() < 0.5 else None
                person = self.add_person(self.rng.choice(spots), name=name)
                if person_ok(person):
                    if name:
                        named.add(name)
                    break
                self.people.pop()

    def build(self) -> WorldState:
        return WorldState(arena=self.arena.name, rooms=list(self.arena.rooms),
                          locations=self.arena.world_locations(self._closed_doors),
                          objects=list(self.objects), people=list(self.people),
                          robot_location=self.start, operator_location=self.start)
