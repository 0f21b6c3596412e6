"""Building blocks of the gpsr2024 commands: template rendering, person and object references, the
scene a command is executed in, and the follow-ups ("... and guide them to the kitchen").

The command language is kept regular so a rule-based parser can invert it: every phrase below is built
from one of a few fixed patterns around arena words (locations, rooms, objects, names) and the word lists
in vocabulary.yaml. The rules every family shares (object matching, superlatives, where people stand,
articles) come from `common`.
"""
from __future__ import annotations

import random
import string
from collections.abc import Callable
from dataclasses import dataclass
from typing import Any

from voiceplan.arenas.model import Arena
from voiceplan.commands.builder import NotExecutable, WorldBuilder
from voiceplan.commands.common import (
    article, destinations, in_scope, object_matches, person_rooms, person_spots, place_phrase, placements_in,
    room_of, unused_name,
)
from voiceplan.commands.registry import Sample, TaskContext
from voiceplan.plans.steps import (
    Vars, a, deliver_to_operator, find_person, go, say_to,
)
from voiceplan.language.refs import person_matches
from voiceplan.language.vocabulary import vocabulary
from voiceplan.plans.schema import OPERATOR, Action, Plan
from voiceplan.world.goals import Answered, Followed, Goal, Guided, Holding, ObjectAt, Told
from voiceplan.world.state import Person, WorldObject, WorldState

_FORMATTER = string.Formatter()


def render(rng: random.Random, template: str, **slots: str) -> str:
    """Fill `template`'s slots; `{v_X}` takes a random synonym of verb X, `{w_X}` a random word of the
    vocabulary list X, `{then}` a joiner; every other slot must be given."""
    vocab = vocabulary()
    values: dict[str, str] = {}
    for _, name, _, _ in _FORMATTER.parse(template):
        if name is None or name in values:
            continue
        if name in slots:
            values[name] = slots[name]
        elif name.startswith("v_"):
            values[name] = rng.choice(vocab["verbs"][name[2:]])
        elif name.startswith("w_"):
            values[name] = rng.choice(vocab[name[2:]])
        elif name == "then":
            values[name] = rng.choice(vocab["joiners"])
        else:
            raise KeyError(f"template slot {name!r} not given: {template!r}")
    return " ".join(template.format(**values).split())


# people ---------------------------------------------------------------------------------------------
@dataclass(frozen=True)
class Who:
    """How a command refers to a person: by name, by gesture, pose or clothing, or just `person`."""

    kind: str                      # "name" | "gesture" | "pose" | "clothing" | "any"
    value: str | None = None       # the name, gesture, pose or "<colour> <garment>"

    @property
    def person(self) -> str:
        """The plan's `person` field."""
        return self.value if self.kind == "name" and self.value else "person"

    @property
    def info(self) -> str | None:
        """The plan's `person_info` field."""
        return self.value if self.kind in ("gesture", "pose", "clothing") else None

    def matches(self, p: Person) -> bool:
        """Whether this description picks out `p` (`voiceplan.language.person_matches`)."""
        return person_matches(p, self.person, self.info)

    def attributes(self) -> dict[str, str]:
        """Keyword arguments for WorldBuilder.add_person that make the person match."""
        if self.kind in ("name", "gesture", "pose"):
            return {self.kind: self.value} if self.value else {}
        if self.kind == "clothing" and self.value:
            color, garment = self.value.split(" ", 1)
            return {"color": color, "garment": garment}
        return {}

    def frame(self) -> dict[str, str]:
        return {self.kind: self.value} if self.value else {}


def who_phrase(rng: random.Random, who: Who, where: str = "", determiner: str | None = None) -> str:
    """A noun phrase for `who`, with the place phrase `where` ("in the kitchen", "at the desk", "")."""
    if who.kind == "name":
        return f"{who.value} {where}"
    art = determiner or rng.choice(["the", "a"])
    if who.kind == "any" or not who.value:
        return f"the person {where}"
    if who.kind == "clothing":
        clothes = article(who.value)
        return rng.choice([f"{art} person wearing {clothes} {where}",
                           f"{art} person {where} who is wearing {clothes}"])
    forms = [f"{art} person {who.value} {where}", f"{art} person {where} who is {who.value}"]
    if " " not in who.value:
        forms.append(f"{art} {who.value} person {where}")
    return rng.choice(forms)


@dataclass(frozen=True)
class ObjRef:
    """How a command refers to an object: by name ("the cola") or by category ("a drink")."""

    ref: str        # the plan's `object` field and the goals' object reference
    phrase: str     # the words in the command
    name: str | None = None      # the object name, when referred to by name
    category: str | None = None  # the category (plural), when referred to by category


@dataclass
class Followup:
    """The part of a command after a person or object was found: words, plan steps, goals, frame slot."""

    phrase: str
    steps: list[Action]
    goals: list[Goal]
    frame: dict[str, Any]


# the scene --------------------------------------------------------------------------------------------
class Scene:
    """Places what a command needs and remembers which distractors would change the ground truth."""

    def __init__(self, ctx: TaskContext) -> None:
        self.arena: Arena = ctx.arena
        self.rng: random.Random = ctx.rng
        self.builder: WorldBuilder = ctx.builder
        self.vars = Vars()
        self._person_rules: list[tuple[str, Callable[[Person], bool]]] = []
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
        """Where people can stand (common.person_spots, from this world's start)."""
        return [loc.name for loc in person_spots(self.arena, room, self.builder.start)]

    def person_rooms(self) -> list[str]:
        """Rooms a person is looked for in (common.person_rooms, from this world's start)."""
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
        """A random person description of one of `kinds`."""
        vocab = vocabulary()
        kind = self.rng.choice(kinds)
        if kind == "name":
            return Who("name", unused_name(self.builder))
        if kind == "gesture":
            return Who("gesture", self.rng.choice(self.arena.gestures))
        if kind == "pose":
            return Who("pose", self.rng.choice(vocab["poses"]))
        if kind == "clothing":
            return Who("clothing", f"{self.rng.choice(vocab['colors'])} {self.rng.choice(vocab['garments'])}")
        return Who("any")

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
            if all(ok(person) for _, ok in self._person_rules):
                break
            self.builder.people.pop()
        else:
            raise NotExecutable(f"a person by {who.kind} would break another reference")
        if unique:
            def ok(q: Person, where: str = where, who: Who = who) -> bool:
                return not (in_scope(self.arena, where, q.location) and who.matches(q))
            if not all(ok(q) for q in self.builder.people if q is not person):
                raise NotExecutable(f"a person by {who.kind} would be ambiguous")
            self._person_rules.append((person.id, ok))
        return person

    def meet(self, where: str, kinds: tuple[str, ...]) -> tuple[Who, Person, list[Action], str]:
        """A new person described by one of `kinds`, the only match at `where`, and the plan steps that
        go there and find them: (who, person, steps, person variable)."""
        who = self.new_who(kinds)
        person = self.place_person(where, who)
        steps, var = find_person(self.vars, where, who.person, who.info)
        return who, person, steps, var

    # objects --------------------------------------------------------------------------------------
    def new_object_ref(self, by_category_share: float = 0.4) -> ObjRef:
        """Refer to a random object by name ("the cola") or to its category ("a drink")."""
        spec = self.rng.choice(self.arena.objects)
        if self.rng.random() < by_category_share:
            cat = self.arena.category(spec.category)
            return ObjRef(ref=cat.singular, phrase=article(cat.singular), category=cat.name)
        return ObjRef(ref=spec.name, phrase=f"the {spec.name}", name=spec.name)

    def place_object(self, where: str, ref: ObjRef) -> WorldObject:
        """Put an object matching `ref` on placement `where` (or on a placement in room `where`)."""
        location = self.pick(self.placements(where), f"placement in {where!r}") if self.is_room(where) else where
        obj = self.builder.add_object(name=ref.name, category=ref.category, location=location)
        if not all(ok(obj) for ok in self._object_rules):
            raise NotExecutable("an object would break another reference")
        return obj

    def keep_objects(self, ok: Callable[[WorldObject], bool]) -> None:
        """Only distractor objects that `ok` accepts are added (and placed ones must pass too)."""
        if not all(ok(o) for o in self.builder.objects):
            raise NotExecutable("a placed object contradicts the command")
        self._object_rules.append(ok)

    # the sample -----------------------------------------------------------------------------------
    def world(self) -> WorldState:
        """Add distractors that keep every reference unique, then freeze the world state."""
        self.builder.add_distractors(
            self.rng.randint(3, 8), self.rng.randint(1, 4),
            object_ok=lambda o: all(ok(o) for ok in self._object_rules),
            person_ok=lambda p: all(ok(p) for _, ok in self._person_rules),
        )
        return self.builder.build()

    def sample(self, kind: str, template: str, slots: dict[str, Any], steps: list[Action],
               goals: list[Goal], **words: str) -> Sample:
        command = render(self.rng, template, **words)
        return Sample(command=command, frame={"task": kind, "slots": slots}, plan=Plan(actions=steps),
                      goals=goals, world=self.world())


# follow-ups -------------------------------------------------------------------------------------------
PERSON_FOLLOWUPS: dict[str, list[str]] = {
    "tell": ["tell them {topic}", "say {topic} to them"],
    "answer": ["{v_answer} their {w_question_nouns}", "{v_answer} a {w_question_nouns}"],
    "follow": ["{v_follow} them"],
    "follow_to": ["{v_follow} them to the {dest}"],
    "guide": ["{v_guide} them to the {dest}"],
}
OBJECT_FOLLOWUPS: dict[str, list[str]] = {
    "to_operator": ["{v_bring} it to me"],
    "place": ["{v_place} it on the {dest}"],
    "to_person": ["{v_bring} it to {who}"],
}


def person_followup(scene: Scene, person_var: str, person: Person) -> Followup:
    """What to do with a person once found: tell them something, answer them, follow or guide them."""
    rng = scene.rng
    kind = rng.choice(sorted(PERSON_FOLLOWUPS))
    template = rng.choice(PERSON_FOLLOWUPS[kind])
    if kind == "tell":
        topic = rng.choice(vocabulary()["tell_topics"])
        return Followup(render(rng, template, topic=topic), say_to(person_var, topic),
                        [Told(person=person.id, text=topic)], {"action": "tell", "topic": topic})
    if kind == "answer":
        return Followup(render(rng, template), [a("answer_question", person=person_var)],
                        [Answered(person=person.id)], {"action": "answer"})
    if kind == "follow":
        return Followup(render(rng, template), [a("follow", person=person_var)],
                        [Followed(person=person.id)], {"action": "follow"})
    dest = scene.pick(scene.destinations(scene.room_of(person.location)), "destination")
    if kind == "follow_to":
        return Followup(render(rng, template, dest=dest), [a("follow", person=person_var, destination=dest)],
                        [Followed(person=person.id, location=dest)], {"action": "follow", "destination": dest})
    return Followup(render(rng, template, dest=dest), [a("guide", person=person_var, destination=dest)],
                    [Guided(person=person.id, location=dest)], {"action": "guide", "destination": dest})


def object_followup(scene: Scene, obj_var: str, ref: ObjRef, source: str) -> Followup:
    """What to do with an object once picked up at `source`: bring it to the operator, place it on
    another placement, or deliver it to a person (named or described) in a room."""
    rng = scene.rng
    kind = rng.choice(sorted(OBJECT_FOLLOWUPS))
    template = rng.choice(OBJECT_FOLLOWUPS[kind])
    if kind == "to_operator":
        return Followup(render(rng, template), deliver_to_operator(obj_var),
                        [Holding(person=OPERATOR, object=ref.ref)], {"action": "bring", "destination": OPERATOR})
    if kind == "place":
        dest = scene.pick([p for p in scene.placements() if p != source], "other placement")
        # The goal must not hold before the plan runs: nothing matching `ref` starts on `dest`.
        scene.keep_objects(lambda o, dest=dest: not (o.location == dest and object_matches(scene.arena, o, ref.ref)))
        return Followup(render(rng, template, dest=dest), go(dest) + [a("place", object=obj_var, destination=dest)],
                        [ObjectAt(object=ref.ref, location=dest)], {"action": "place", "destination": dest})
    room = scene.pick(scene.person_rooms(), "room with people")
    who, person, steps, person_var = scene.meet(room, ("name", "gesture", "pose", "clothing"))
    return Followup(render(rng, template, who=who_phrase(rng, who, scene.place_phrase(room))),
                    steps + [a("give", object=obj_var, person=person_var)],
                    [Holding(person=person.id, object=ref.ref)],
                    {"action": "deliver", "room": room, "person": who.frame()})


def template_count() -> int:
    """Number of follow-up templates (added to the task templates in gpsr2024.template_count)."""
    return sum(map(len, PERSON_FOLLOWUPS.values())) + sum(map(len, OBJECT_FOLLOWUPS.values()))
