"""The scene of one generated command, for every family: the world being built around the command,
and the rules that keep its ground truth unique while distractors are added.

A task places what its plan needs (the cola on the kitchen cabinet, a waving person in the kitchen),
registers which later objects and people would change the answer, then `world()` fills the arena
with distractors that pass those rules. gpsr2024 tasks call `sample()` with the steps and goals they
built; the GPSR/EGPSR recipes write into a `RecipeCommand` (recipe_command.py), a Scene that also accumulates the plan.
"""
from __future__ import annotations

import random
from collections.abc import Callable
from typing import Any

from voiceplan.arenas.model import Arena
from voiceplan.commands.builder import NotExecutable, WorldBuilder
from voiceplan.commands.objects import ObjRef
from voiceplan.commands.people import Who, sample_who, who_phrase
from voiceplan.commands.places import destinations, in_scope, person_rooms, person_spots, placements_in, room_of
from voiceplan.commands.registry import Sample, TaskContext
from voiceplan.commands.templates import render
from voiceplan.commands.words import article, place_phrase
from voiceplan.plans.schema import Action, Plan
from voiceplan.plans.steps import Vars, find_person
from voiceplan.world.goals import Goal
from voiceplan.world.state import Person, WorldObject, WorldState


class Scene:
    """Places what a command needs and remembers which distractors would change the ground truth."""

    def __init__(self, ctx: TaskContext) -> None:
        self.ctx = ctx
        self.arena: Arena = ctx.arena
        self.rng: random.Random = ctx.rng
        self.builder: WorldBuilder = ctx.builder
        self.vars = Vars()
        self._person_rules: list[Callable[[Person], bool]] = []
        self._object_rules: list[Callable[[WorldObject], bool]] = []

    # places ---------------------------------------------------------------------------------------
    def is_room(self, name: str) -> bool:
        return name in self.arena.rooms

    def room_of(self, name: str) -> str:
        return room_of(self.arena, name)

    def place_phrase(self, name: str) -> str:
        """"in the kitchen" for a room, "at the desk" for a location."""
        return place_phrase(self.arena, name)

    def spots(self, room: str | None = None) -> list[str]:
        """Where people can stand (places.person_spots, from this world's start)."""
        return [loc.name for loc in person_spots(self.arena, room, self.builder.start)]

    def person_rooms(self) -> list[str]:
        """Rooms a person is looked for in (places.person_rooms, from this world's start)."""
        return person_rooms(self.arena, self.builder.start)

    def placements(self, room: str | None = None) -> list[str]:
        return [loc.name for loc in placements_in(self.arena, room)]

    def object_rooms(self) -> list[str]:
        return [r for r in self.arena.rooms if self.placements(r)]

    def destinations(self, away_from: str) -> list[str]:
        """Rooms and locations (not doors) a person can be guided or followed to from the room `away_from`."""
        return destinations(self.arena, [away_from])

    def pick(self, options: list[str], what: str) -> str:
        if not options:
            raise NotExecutable(f"arena has no {what}")
        return self.rng.choice(options)

    # people ---------------------------------------------------------------------------------------
    def new_who(self, kinds: tuple[str, ...]) -> Who:
        """A random person description of one of `kinds` (a name nobody in the world has yet)."""
        return sample_who(self.arena, self.rng, kinds, self.builder)

    def who_words(self, who: Who, where: str) -> dict[str, str]:
        """Template words `who` ("the waving person in the kitchen") and `who_here` (without the place)."""
        return {"who": who_phrase(self.rng, who, self.place_phrase(where)), "who_here": who_phrase(self.rng, who)}

    def place_person(self, where: str, who: Who, unique: bool = True, tries: int = 20,
                     **attributes: str) -> Person:
        """Put a person matching `who` at location / in room `where`; with `unique`, no one else there
        may match `who` (distractors included), so the plan's find_person can only find this one."""
        spots = self.spots(where) if self.is_room(where) else [where]
        if not spots:
            raise NotExecutable("nowhere for a person to stand")
        for _ in range(tries):
            person = self.builder.add_person(self.rng.choice(spots), **who.attributes(), **attributes)
            if all(ok(person) for ok in self._person_rules):
                break
            self.builder.people.pop()
        else:
            raise NotExecutable(f"a person by {who.kind} would break another reference")
        if unique:
            def ok(q: Person, where: str = where, who: Who = who) -> bool:
                return not (in_scope(self.arena, where, q.location) and who.matches(q))
            if not all(ok(q) for q in self.builder.people if q is not person):
                raise NotExecutable(f"a person by {who.kind} would be ambiguous")
            self._person_rules.append(ok)
        return person

    def meet_who(self, where: str, kinds: tuple[str, ...]) -> tuple[Who, Person, list[Action], str]:
        """A new person described by one of `kinds`, the only match at `where`, and the plan steps that
        go there and find them: (who, person, steps, person variable)."""
        who = self.new_who(kinds)
        person = self.place_person(where, who)
        steps, var = find_person(self.vars, where, who.person, who.info)
        return who, person, steps, var

    def reject_people(self, reject: Callable[[Person], bool]) -> None:
        """Distractor people for which `reject` is true are not added (the ones placed so far stay)."""
        self._person_rules.append(lambda p: not reject(p))

    # objects --------------------------------------------------------------------------------------
    def new_object_ref(self, by_category_share: float = 0.4) -> ObjRef:
        """Refer to a random object by name ("the cola") or to its category ("a drink")."""
        spec = self.rng.choice(self.arena.objects)
        if self.rng.random() < by_category_share:
            cat = self.arena.category(spec.category)
            return ObjRef(ref=cat.singular, phrase=article(cat.singular), category=cat.name)
        return ObjRef(ref=spec.name, phrase=f"the {spec.name}", name=spec.name)

    def place_object(self, where: str, ref: ObjRef) -> WorldObject:
        """Put an object matching `ref` on placement `where` (or on a placement in room `where`); it must
        pass every rule registered so far."""
        location = self.pick(self.placements(where), f"placement in {where!r}") if self.is_room(where) else where
        obj = self.builder.add_object(name=ref.name, category=ref.category, location=location)
        if not all(ok(obj) for ok in self._object_rules):
            raise NotExecutable("an object would break another reference")
        return obj

    def keep_objects(self, ok: Callable[[WorldObject], bool]) -> None:
        """Only objects that `ok` accepts are added from now on, and the placed ones must pass too."""
        if not all(ok(o) for o in self.builder.objects):
            raise NotExecutable("a placed object contradicts the command")
        self._object_rules.append(ok)

    def reject_objects(self, reject: Callable[[WorldObject], bool]) -> None:
        """Distractor objects for which `reject` is true are not added (the ones placed so far stay:
        they are what the command is about)."""
        self._object_rules.append(lambda o: not reject(o))

    # the sample -----------------------------------------------------------------------------------
    def world(self, objects: tuple[int, int] = (3, 8), people: tuple[int, int] = (1, 4)) -> WorldState:
        """Add distractors (how many: uniform in the ranges) that keep every reference unique, then
        freeze the world state."""
        self.builder.add_distractors(
            self.rng.randint(*objects), self.rng.randint(*people),
            object_ok=lambda o: all(ok(o) for ok in self._object_rules),
            person_ok=lambda p: all(ok(p) for ok in self._person_rules),
        )
        return self.builder.build()

    def sample(self, kind: str, template: str, slots: dict[str, Any], steps: list[Action],
               goals: list[Goal], **words: str) -> Sample:
        """The Sample of a command spoken from `template` and `words`, then its world (`world()`)."""
        command = render(self.rng, template, **words)
        return Sample(command=command, frame={"task": kind, "slots": slots}, plan=Plan(actions=steps),
                      goals=goals, world=self.world())


__all__ = ["Scene"]
