"""One GPSR/EGPSR command built from recipes: the scene plus the command being written into it.

Their recipes (recipes.py) compose: "take the cup from the desk" + "and bring it to the person waving
in the kitchen" each add plan steps, goals, frame slots and template words, and guard the distractors
that would change the answer. A RecipeCommand collects those pieces and, at `finish`, adds the
distractors and speaks the template drawn at the start. gpsr2024 tasks are one function each, so they use the Scene
directly and pass their steps and goals to `Scene.sample`.
"""
from __future__ import annotations

from collections.abc import Mapping, Sequence
from typing import Any

from voiceplan.arenas.model import ArenaObject
from voiceplan.commands.builder import NotExecutable
from voiceplan.commands.objects import metric, object_matches
from voiceplan.commands.people import Who, sample_who, unused_name
from voiceplan.commands.places import destinations, in_scope
from voiceplan.commands.registry import Sample, TaskContext
from voiceplan.commands.scene import Scene
from voiceplan.commands.templates import Templates, is_vocabulary_field, missing_words, render
from voiceplan.commands.words import place_phrase, pronouns, spoken_possessive
from voiceplan.language.refs import person_matches
from voiceplan.language.vocabulary import vocabulary
from voiceplan.plans import steps
from voiceplan.plans.schema import OPERATOR, Action, Plan
from voiceplan.plans.steps import a
from voiceplan.world.goals import Goal, Holding, ObjectAt, Told
from voiceplan.world.state import Person, WorldObject


class RecipeCommand(Scene):
    """One command being generated: a Scene that also holds its template, plan, goals, frame slots and words.

    The template is drawn first (variant uniformly, then a template of it) because it decides which
    recipes build the plan; the words are filled in last. Distractors are added by `finish`, each kept
    only when no guard registered by a recipe rejects it (`Scene.reject_objects` / `reject_people`).
    """

    def __init__(self, ctx: TaskContext, kind: str, family: Mapping[str, Templates]) -> None:
        """A command of task kind `kind`, with a template of the family's table (kind -> variant -> templates)."""
        super().__init__(ctx)
        self.kind = kind
        table = family[kind]
        self.variant = self.rng.choice(list(table))
        self.template = self.rng.choice(list(table[self.variant]))
        self.actions: list[Action] = []
        self.goals: list[Goal] = []
        self.slots: dict[str, Any] = {}
        self.words: dict[str, str] = {}
        self._taken_spots: set[str] = set()

    # bookkeeping -----------------------------------------------------------------------------------
    def set(self, key: str, value: Any, word: str | None = None) -> None:
        """A frame slot that a template also speaks (as `word`, default the value itself)."""
        self.slots[key] = value
        self.word(**{key: word if word is not None else str(value)})

    def word(self, **words: str) -> None:
        clash = [k for k in words if is_vocabulary_field(k)]
        if clash:  # a slot word would hide a vocabulary field of the same name
            raise ValueError(f"word names {clash} are vocabulary fields")
        self.words.update(words)

    def add(self, actions: Sequence[Action]) -> None:
        self.actions.extend(actions)

    def goal(self, *goals: Goal) -> None:
        self.goals.extend(goals)

    # sampling ----------------------------------------------------------------------------------------
    def object_spec(self, category: str | None = None, exclude: Sequence[str] = ()) -> ArenaObject:
        pool = [o for o in (self.arena.objects_in(category) if category else self.arena.objects)
                if o.name not in exclude]
        if not pool:
            raise NotExecutable(f"no object of category {category!r} left")
        return self.rng.choice(pool)

    def category_of(self, spec: ArenaObject) -> tuple[str, str]:
        cat = self.arena.category(spec.category)
        return cat.name, cat.singular

    def placement(self, exclude: Sequence[str] = (), room: str | None = None) -> str:
        pool = [p for p in self.placements(room) if p not in exclude]
        if not pool:
            raise NotExecutable(f"no placement left in {room or 'the arena'}")
        return self.rng.choice(pool)

    def source_for(self, spec: ArenaObject, exclude: Sequence[str] = ()) -> str:
        """Where the object is: usually its category's default location, sometimes any placement."""
        default = self.arena.category(spec.category).default_location
        if default and default not in exclude and self.rng.random() < 0.6:
            return default
        return self.placement(exclude)

    def placement_without(self, ref: str) -> str:
        """A placement where no object placed so far matches `ref` (putting one there then means something)."""
        holding = [o.location for o in self.builder.objects if object_matches(self.arena, o, ref)]
        return self.placement(exclude=holding)

    def room(self, exclude: Sequence[str] = ()) -> str:
        pool = [r for r in self.arena.rooms if r not in exclude]
        return self.rng.choice(pool)

    def person_room(self, exclude: Sequence[str] = ()) -> str:
        pool = [r for r in self.person_rooms() if r not in exclude]
        if not pool:
            raise NotExecutable("no room to meet a person in")
        return self.rng.choice(pool)

    def person_spot(self, room: str | None = None, exclude: Sequence[str] = ()) -> str:
        pool = [s for s in self.spots(room) if s not in exclude and s not in self._taken_spots]
        if not pool:
            raise NotExecutable(f"no free spot for a person in {room or 'the arena'}")
        return self.rng.choice(pool)

    def destination(self, exclude: Sequence[str] = ()) -> str:
        """Where to guide or follow someone to: a room or a location that is not a door."""
        return self.rng.choice(destinations(self.arena, exclude))

    def destination_away_from(self, where: str, also: Sequence[str] = ()) -> str:
        """A `destination` outside the room of `where` (and not in `also`), set as slot/word `destination`."""
        destination = self.destination(exclude=[where, self.room_of(where), *also])
        self.set("destination", destination)
        return destination

    def name(self) -> str:
        return unused_name(self.builder)

    def topic(self) -> str:
        """Something to tell, set as slot `topic` (canonical) and word (possessive with or without apostrophe)."""
        topic = self.rng.choice(vocabulary()["tell_topics"])
        self.set("topic", topic, spoken_possessive(self.rng, topic))
        return topic

    # objects -----------------------------------------------------------------------------------------
    def put(self, spec: ArenaObject, where: str, color: str | None = None) -> WorldObject:
        """Place one object of `spec` on `where` (a placement, or a random placement of a room),
        unchecked: a recipe places its targets first, then guards the distractors."""
        if where in self.arena.rooms:
            spots = self.placements(where)
            if not spots:
                raise NotExecutable(f"no placement in {where!r}")
            where = self.rng.choice(spots)
        return self.builder.add_object(spec.name, location=where, color=color)

    def fetch(self, where: str, ref: str, info: str | None = None) -> str:
        steps_, var = steps.fetch(self.vars, where, ref, info)
        self.add(steps_)
        return var

    def find_object(self, where: str, ref: str, info: str | None = None) -> str:
        steps_, var = steps.find_object(self.vars, where, ref, info)
        self.add(steps_)
        return var

    def only_placed_match(self, where: str, ref: str) -> None:
        """No distractor in scope may match `ref` (superlatives and colours then have one answer)."""
        arena = self.arena
        self.reject_objects(lambda o: in_scope(arena, where, o.location) and object_matches(arena, o, ref))

    def deliver_to_operator(self, var: str, goal_ref: str) -> None:
        self.add(steps.deliver_to_operator(var))
        self.goal(Holding(person=OPERATOR, object=goal_ref))

    def place_elsewhere(self, var: str, goal_ref: str, exclude: Sequence[str]) -> None:
        """Take the held object to a placement not in `exclude` (slot/word `destination`) and put it there."""
        destination = self.placement(exclude=exclude)
        self.set("destination", destination)
        self.place_on(var, destination, goal_ref)

    def place_on(self, var: str, destination: str, goal_ref: str) -> None:
        """Take the held object to `destination` and put it there."""
        self.add(steps.go(destination))
        self.place_here(var, destination, goal_ref)

    def place_here(self, var: str, destination: str, goal_ref: str) -> None:
        """Put the held object on `destination` (the robot is there); no distractor meets the goal already."""
        self.add([a("place", object=var, destination=destination)])
        self.goal(ObjectAt(object=goal_ref, location=destination))
        arena = self.arena
        self.reject_objects(lambda o: o.location == destination and object_matches(arena, o, goal_ref))

    def give_to(self, var: str, person_var: str, person: Person, goal_ref: str) -> None:
        self.add([a("give", object=var, person=person_var)])
        self.goal(Holding(person=person.id, object=goal_ref))

    def give_to_someone(self, var: str, goal_ref: str, by: str) -> None:
        """Meet a person (`meet(by)`: by name, description or place) and hand them the held object."""
        person, person_var, _ = self.meet(by)
        self.give_to(var, person_var, person, goal_ref)

    def superlative_set(self, where: str, ref: str, category: str | None, superlative: str) -> WorldObject:
        """Two or three objects matching `ref` in scope with one clear extreme; returns the extreme one."""
        pool = self.arena.objects_in(category) if category else list(self.arena.objects)
        values = sorted({metric(o, superlative) for o in pool}, reverse=True)
        if len(values) < 2:
            raise NotExecutable(f"no {superlative} {ref} can be told apart")
        for _ in range(20):
            chosen = self.rng.sample(pool, min(len(pool), self.rng.choice([2, 3])))
            ranked = sorted((metric(o, superlative) for o in chosen), reverse=True)
            if ranked[0] > ranked[1]:
                break
        else:
            raise NotExecutable(f"no {superlative} {ref} can be told apart")
        placed = [self.put(spec, where) for spec in chosen]
        self.only_placed_match(where, ref)
        return max(placed, key=lambda o: metric(o, superlative))

    # people ------------------------------------------------------------------------------------------
    def person(self, spot: str, name: str | None = None, desc: Who | None = None) -> Person:
        """A target person at `spot` (a location) with the name and/or description the command uses."""
        self._taken_spots.add(spot)
        return self.builder.add_person(spot, name=name, **(desc.attributes() if desc else {}))

    def find_person(self, where: str, person: Person, ref: str, info: str | None = None) -> str:
        """Go to `where` and find the person; no distractor there may match the same reference."""
        steps_, var = steps.find_person(self.vars, where, ref, info)
        self.add(steps_)
        arena = self.arena
        self.reject_people(lambda p: in_scope(arena, where, p.location) and person_matches(p, ref, info))
        return var

    def keep_scope_empty(self, where: str) -> None:
        """No distractor person at / in `where` (the person there is then the only one)."""
        arena = self.arena
        self.reject_people(lambda p: in_scope(arena, where, p.location))

    def target_person(self, by: str, where_kind: str = "any", named: bool | None = None,
                      desc_kinds: Sequence[str] = ("gesture", "pose", "clothing", "gender"),
                      exclude_rooms: Sequence[str] = (), suffix: str = "") -> tuple[Person, str, str, str | None]:
        """Sample and place the person a command is about, with the words to say who and where.

        `by` is `name`, `desc` (a description) or `at` (the only person at a location: "the person at
        the couch"). `where_kind` is `room`, `location` or `any`; `named` forces whether a person met by
        description has a name (None: at random). Sets the words `who`, `where`, `in_where` ("in the
        kitchen" / "at the couch"), `pron`, `poss` and the slots `person`, `person_info`,
        `person_location`, each with `suffix` appended. Returns (person, where, ref, info).
        """
        if by == "at":
            where_kind = "location"
        if where_kind == "any":
            where_kind = self.rng.choice(["room", "location"])
        if where_kind == "room":
            where = self.person_room(exclude_rooms)
            spot = self.person_spot(where)
        else:
            spot = self.person_spot(exclude=[loc.name for r in exclude_rooms for loc in self.arena.locations_in(r)])
            where = spot
        with_name = named if named is not None else self.rng.random() < 0.5
        if by == "name":
            person = self.person(spot, name=self.name())
            ref, info, who = str(person.name), None, str(person.name)
        elif by == "desc":
            desc = sample_who(self.arena, self.rng, desc_kinds)
            person = self.person(spot, name=self.name() if with_name else None, desc=desc)
            ref, info, who = "person", desc.info, desc.phrase
        else:
            person = self.person(spot, name=self.name() if with_name else None)
            ref, info, who = "person", None, "the person"
            self.keep_scope_empty(where)
        self.slots["person" + suffix] = ref
        if info:
            self.slots["person_info" + suffix] = info
        self.slots["person_location" + suffix] = where
        self.word(**{k + suffix: v for k, v in dict(who=who, where=where, in_where=place_phrase(self.arena, where),
                                                     **pronouns(person, self.arena)).items()})
        return person, where, ref, info

    def meet(self, by: str, where_kind: str = "any", **kwargs: Any) -> tuple[Person, str, str]:
        """`target_person`, then go where the command says and find them: (person, variable, where)."""
        person, where, ref, info = self.target_person(by, where_kind, **kwargs)
        return person, self.find_person(where, person, ref, info), where

    # telling -----------------------------------------------------------------------------------------
    def tell_operator_var(self, var: str, about: dict[str, Any]) -> None:
        self.add(steps.tell_operator(steps.mention(var)))
        self.goal(Told(person=OPERATOR, about=about))

    def tell_operator_topic(self, topic: str) -> None:
        self.add(steps.tell_operator(topic))
        self.goal(Told(person=OPERATOR, text=topic))

    # finishing ---------------------------------------------------------------------------------------
    def finish(self, objects: tuple[int, int] = (3, 9), people: tuple[int, int] = (1, 4)) -> Sample:
        """Add distractors, build the world, speak the template; the Sample a task returns."""
        world = self.world(objects, people)
        missing = missing_words(self.template, self.words)
        if missing:
            raise KeyError(f"{self.kind}/{self.variant}: no words for {missing} in {self.template!r}")
        command = render(self.rng, self.template, **self.words)
        frame = {"task": self.kind, "slots": dict(self.slots)}
        return Sample(command=command, frame=frame, plan=Plan(actions=list(self.actions)),
                      goals=list(self.goals), world=world)


__all__ = ["RecipeCommand"]
