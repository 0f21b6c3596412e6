"""Task frame -> plan: each clause kind becomes plan steps through the shared fragments of
`voiceplan.plans.steps`, so plans follow docs/actions.md "Plan conventions" like the ground truth.

Clauses are read in order with a little discourse state, as a person would: "go to the kitchen" is a
pending move that the next clause needing a place takes over ("... then find the cola" looks for it in
the kitchen); "it" is the last object, "them"/"him"/"her" the last person; "there" is the pending place.
A clause that cannot be planned (a pronoun with nothing before it, a place the robot cannot know)
raises PlanningError with the reason.
"""
from __future__ import annotations

from collections.abc import Callable, Mapping
from dataclasses import dataclass
from typing import Any

from voiceplan.arenas.model import Arena
from voiceplan.language.refs import refers_to_object
from voiceplan.plans import steps
from voiceplan.plans.steps import Vars, a
from voiceplan.planners.rule.mapview import MapView
from voiceplan.planners.rule.parser import Frame
from voiceplan.plans.schema import OPERATOR, Action


class PlanningError(ValueError):
    """A reading of the command that cannot be turned into a plan; the message says why."""


class Knowledge:
    """What the planner knows of the world: the arena (may be None) and the semantic map."""

    def __init__(self, arena: Arena | None, view: MapView, start: str | None = None) -> None:
        self.arena = arena
        self.view = view
        self.start = start if start is not None else (arena.start if arena else None)
        self._category_of = {o.name: arena.category(o.category) for o in arena.objects} if arena else {}

    def object_matches(self, name: str, ref: str) -> bool:
        """Whether `ref` denotes an object called `name` (`voiceplan.language.refers_to_object`)."""
        return refers_to_object(ref, name, self._category_of.get(name))

    def nearest_source(self, ref: str) -> str:
        """Where an incomplete command ("bring me a drink") looks: the nearest surface the map lists a
        matching object on (ties: map order); without one, the category's usual place in the arena."""
        found = self.view.nearest_holding(lambda name: self.object_matches(name, ref))
        if found:
            return found
        if self.arena:
            for cat in self.arena.categories:
                if ref in (cat.name, cat.singular) and cat.default_location:
                    return cat.default_location
            for obj in self.arena.objects:
                if obj.name == ref and self.arena.category(obj.category).default_location:
                    return str(self.arena.category(obj.category).default_location)
        raise PlanningError(f"I do not know where to find {ref!r}: say where it is")

    def is_room(self, place: str) -> bool:
        return place in (self.arena.rooms if self.arena else self.view.rooms)

    def is_door(self, place: str) -> bool:
        if self.arena:
            return any(loc.name == place and loc.door for loc in self.arena.locations)
        return place.lower().endswith(" door")

    def person_spots(self, room: str) -> list[str]:
        """Where people can stand in a room, in map order (surfaces, then the other locations), without
        doors and the operator's spot (the robot's start)."""
        if not self.is_room(room):
            return [room]
        names = self.view.room_locations.get(room)
        if names is None and self.arena:
            locs = sorted(self.arena.locations_in(room), key=lambda loc: not loc.placement)
            names = [loc.name for loc in locs]
        return [n for n in names or [] if not self.is_door(n) and n != self.start]


@dataclass
class Held:
    """The last object the command spoke of: its variable, and whether the robot holds it."""

    var: str
    ref: str
    held: bool


class PlanBuilder:
    """Plans one reading (Frame) of a command."""

    def __init__(self, knowledge: Knowledge, dialogue: Mapping[str, Any]) -> None:
        self.k = knowledge
        self.dialogue = dialogue
        self.vars = Vars()
        self.steps: list[Action] = []
        self.pending: str | None = None       # "go to X" said, not yet needed
        self.here: str | None = None          # where the robot is after the steps so far
        self.obj: Held | None = None
        self.deferred: tuple[str | None, list[dict[str, Any]]] | None = None  # "take A and B from S"
        self.person: str | None = None
        self.person_name: str | None = None
        self.info: str | None = None

    # ------------------------------------------------------------------------------------------------
    def plan(self, frame: Frame) -> list[Action]:
        for clause in frame.clauses:
            handler = HANDLERS.get(clause.kind)
            if handler is None:
                raise PlanningError(f"no plan for a {clause.kind!r} clause")
            handler(self, clause.slots)
        self._flush()
        if self.deferred:
            raise PlanningError("two objects were taken but the command does not say where to put them")
        if not self.steps:
            raise PlanningError("the command asks for nothing to do")
        return self.steps

    # places --------------------------------------------------------------------------------------------
    def _add(self, actions: list[Action]) -> None:
        for action in actions:
            if action.action == "move_to":
                self.here = action.destination
        self.steps.extend(actions)

    def _flush(self) -> None:
        """Carry out a pending "go to X" that no clause took over."""
        if self.pending is not None:
            self._add(steps.go(self.pending))
            self.pending = None

    def _place(self, explicit: str | None, there: bool = False) -> str | None:
        """The place a clause acts at: the one it names, else the pending "go to" place (taken over)."""
        if explicit and not there:
            self._flush()
            return explicit
        if self.pending is not None:
            place, self.pending = self.pending, None
            return place
        if there:
            raise PlanningError("'there' does not refer to any place said before")
        return None

    def _need_place(self, explicit: str | None, what: str) -> str:
        place = self._place(explicit)
        if place is None:
            raise PlanningError(f"the command does not say where to {what}")
        return place

    # objects -------------------------------------------------------------------------------------------
    def _last_object(self) -> Held:
        if self.obj is None:
            raise PlanningError("'it' does not refer to any object said before")
        return self.obj

    def _acquire(self, obj: Mapping[str, Any], source: str | None) -> str:
        """The variable of an object the robot then holds: picks up 'it', or fetches one from `source`
        (or the pending place, or for an incomplete command the nearest place that has one)."""
        if obj.get("it"):
            held = self._last_object()
            if not held.held:
                self._add([a("pick", object=held.var)])
                held.held = True
            return held.var
        where = self._place(source) or self.k.nearest_source(obj["ref"])
        fetched, var = steps.fetch(self.vars, where, obj["ref"], obj.get("info"))
        self._add(fetched)
        self.obj = Held(var, obj["ref"], True)
        return var

    def _put(self, var: str, dest: str) -> None:
        self._add(steps.go(dest) + [a("place", object=var, destination=dest)])
        self._release()

    def _release(self) -> None:
        if self.obj:
            self.obj.held = False

    # people --------------------------------------------------------------------------------------------
    def _who(self, who: Mapping[str, Any], source: str | None = None) -> str:
        """The variable of the person a phrase means (found now when needed), or `operator`."""
        if who.get("operator"):
            return OPERATOR
        if who.get("pronoun"):
            if self.person is None:
                raise PlanningError("'them' does not refer to any person said before")
            if who.get("place"):  # "find them in the office": look for the same person there
                self._flush()
                self._add(steps.go(who["place"]) + [a("find_person", person=self.person)])
            return self.person
        where = self._place(source or who.get("place"), there=bool(who.get("there")) and not source)
        if where is None:
            if self.here is None or self.here == OPERATOR:
                raise PlanningError("the command does not say where to look for the person")
            where = self.here
        found, var = steps.find_person(self.vars, where, who.get("name") or "person", who.get("info"))
        self._add(found)
        self.person, self.person_name = var, who.get("name")
        return var

    def _tell(self, to: Mapping[str, Any], text: str) -> None:
        if to.get("operator"):
            self._add(steps.tell_operator(text))
        else:
            self._add(steps.say_to(self._who(to), text))

    # clause kinds ----------------------------------------------------------------------------------------
    def go(self, s: dict[str, Any]) -> None:
        self._flush()
        self.pending = s["place"]

    def come_back(self, s: dict[str, Any]) -> None:
        self._flush()
        self._add(steps.go(OPERATOR if s.get("operator") else s["place"]))

    def take(self, s: dict[str, Any]) -> None:
        if "obj2" in s:
            self.deferred = (self._place(s.get("source")), [s["obj"], s["obj2"]])
            return
        self._acquire(s["obj"], s.get("source"))

    def bring(self, s: dict[str, Any]) -> None:
        var = self._acquire(s["obj"], s.get("source"))
        to = s["to"]
        if to.get("operator"):
            self._add(steps.deliver_to_operator(var))
        else:
            self._add([a("give", object=var, person=self._who(to))])
        self._release()

    def place(self, s: dict[str, Any]) -> None:
        dest = s["dest"]
        if s.get("them") or "obj2" in s:
            if s.get("them"):
                if not self.deferred:
                    raise PlanningError("'them' does not refer to objects taken before")
                source, objs = self.deferred
                self.deferred = None
            else:
                source, objs = self._place(s.get("source")), [s["obj"], s["obj2"]]
            for obj in objs:  # one hand: fetch and place each in turn
                self._put(self._acquire(obj, source), dest)
            return
        self._put(self._acquire(s["obj"], s.get("source")), dest)

    def pour(self, s: dict[str, Any]) -> None:
        """Not an executor action: bring the drink to the container, find it, put the drink down there."""
        var = self._acquire(s["obj"], s.get("source"))
        found, _ = steps.find_object(self.vars, s["dest"], s["container"])
        self._add(found + [a("place", object=var, destination=s["dest"])])
        self._release()

    def find_object(self, s: dict[str, Any]) -> None:
        obj = s["obj"]
        where = self._place(s.get("place")) or self.k.nearest_source(obj["ref"])
        found, var = steps.find_object(self.vars, where, obj["ref"], obj.get("info"))
        self._add(found)
        self.obj = Held(var, obj["ref"], False)

    def find_person(self, s: dict[str, Any]) -> None:
        self._who(s["who"])

    def count_objects(self, s: dict[str, Any]) -> None:
        counted, var = steps.count_at(self.vars, self._need_place(s.get("place"), "count"), obj=s["what"])
        self._add(counted + steps.tell_operator(steps.mention(var)))

    def count_people(self, s: dict[str, Any]) -> None:
        counted, var = steps.count_at(self.vars, self._need_place(s.get("place"), "count"), person="person",
                                      info=s.get("info"))
        self._add(counted + steps.tell_operator(steps.mention(var)))

    def tell_attribute(self, s: dict[str, Any]) -> None:
        person = self._who(s["about"])
        described, var = steps.describe_person(self.vars, person, s["attr"])
        self._add(described)
        self._tell(s["to"], steps.mention(var))

    def tell_object(self, s: dict[str, Any]) -> None:
        obj = s["obj"]
        if obj.get("it"):
            var = self._last_object().var
        else:
            where = self._place(s.get("place")) or self.k.nearest_source(obj["ref"])
            found, var = steps.find_object(self.vars, where, obj["ref"], obj.get("info"))
            self._add(found)
            self.obj = Held(var, obj["ref"], False)
        self._add(steps.tell_operator(steps.mention(var)))

    def ask_name(self, s: dict[str, Any]) -> None:
        described, self.info = steps.describe_person(self.vars, self._who(s["about"]), "name")
        self._add(described)

    def greet(self, s: dict[str, Any]) -> None:
        person = self._who(s["who"])
        text = self.dialogue["greeting"]
        if s.get("by_name"):
            if self.info is None:
                described, self.info = steps.describe_person(self.vars, person, "name")
                self._add(described)
            text = f"{text} {steps.mention(self.info)}"
        self._add(steps.say_to(person, text))

    def tell_topic(self, s: dict[str, Any]) -> None:
        self._tell(s["to"], s["topic"])

    def answer(self, s: dict[str, Any]) -> None:
        self._add([a("answer_question", person=self._who(s["who"]))])

    def follow(self, s: dict[str, Any]) -> None:
        person = self._who(s["who"], s.get("source"))
        self._add([a("follow", person=person, destination=s.get("dest"))])
        if s.get("dest"):
            self.here = s["dest"]

    def guide(self, s: dict[str, Any]) -> None:
        person = self._who(s["who"], s.get("source"))
        self._add([a("guide", person=person, destination=s["dest"])])
        self.here = s["dest"]

    def offer(self, s: dict[str, Any]) -> None:
        self._add(steps.say_to(self._who(s["to"]), self.dialogue["offer"].format(thing=s["thing"])))

    def offer_all(self, s: dict[str, Any]) -> None:
        """Everyone in a room: visit each spot of the room in map order and offer to the person there."""
        room = self._need_place(s.get("place"), "offer")
        text = self.dialogue["offer"].format(thing=s["thing"])
        spots = self.k.person_spots(room)
        if not spots:
            raise PlanningError(f"the map has no place for people in {room!r}")
        for spot in spots:
            found, var = steps.find_person(self.vars, spot)
            self._add(found + steps.say_to(var, text))

    def introduce_self(self, s: dict[str, Any]) -> None:
        person = self._who(s["who"]) if s.get("who") else self.person
        if person is None:
            raise PlanningError("the command does not say whom to introduce myself to")
        self._add(steps.say_to(person, self.dialogue["introduce_yourself"]))

    def introduce(self, s: dict[str, Any]) -> None:
        """Bring the first person to the second one (where the command says they are) and introduce them."""
        first = self._who(s["who"])
        name = self.person_name  # of the person just found, or of the one "them" refers to
        if not name:
            raise PlanningError("I can only introduce a person whose name I know")
        to = s["to"]
        if to.get("place"):
            self._add([a("guide", person=first, destination=to["place"])])
            self.here = to["place"]
        self._add(steps.say_to(self._who(to), self.dialogue["introduce"].format(name=name)))

    def door(self, s: dict[str, Any]) -> None:
        door = self._place(s.get("door"))
        if door is None or not self.k.is_door(door):
            raise PlanningError("the command does not say which door")
        self._add(steps.go(door) + [a(s["act"], destination=door)])


HANDLERS: dict[str, Callable[[PlanBuilder, dict[str, Any]], None]] = {
    kind: getattr(PlanBuilder, kind) for kind in (
        "go", "come_back", "take", "bring", "place", "pour", "find_object", "find_person", "count_objects",
        "count_people", "tell_attribute", "tell_object", "ask_name", "greet", "tell_topic", "answer", "follow",
        "guide", "offer", "offer_all", "introduce_self", "introduce", "door",
    )
}


def plan_frame(frame: Frame, knowledge: Knowledge, dialogue: Mapping[str, Any]) -> list[Action]:
    """The plan of one reading; PlanningError when it has none."""
    return PlanBuilder(knowledge, dialogue).plan(frame)


def check_clause_kinds(kinds: list[str]) -> None:
    """Every clause kind of the grammar has a handler (a grammar edit cannot silently drop plans)."""
    missing = [k for k in kinds if k not in HANDLERS]
    if missing:
        raise PlanningError(f"grammar clause kinds without a planner: {missing}")


__all__ = ["Knowledge", "PlanBuilder", "PlanningError", "check_clause_kinds", "plan_frame"]
