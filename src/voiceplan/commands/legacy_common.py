"""What the older GPSR and EGPSR families share: template filling, world recipes and plan recipes.

EGPSR grew out of GPSR, so their task kinds overlap. Each recipe here builds one piece of a command at
once -- what the world must hold, the ground-truth plan steps (through `steps`), the goals, the frame
slots and the words a template speaks -- and guards the distractors that would change the answer.
The family modules (`gpsr.py`, `egpsr.py`) only hold their templates and combine recipes. What every
family shares with gpsr2024 (object matching, superlatives, where people stand, articles) is in `common`.

Templates are plain strings: `{word}` is a slot word set by a recipe, or a verb group of
vocabulary.yaml (`{take}` -> take / get / grasp / ...), or a list-valued top-level key (`{bring_me}`).

Ground-truth conventions beyond docs/actions.md ("Plan conventions") that a parser must reproduce:
- "the person at the couch" is `find_person(person)` at that location (nobody else stands there);
  "the person waving" is `person_info="waving"`, "the sitting person" `sitting`, "the person wearing a
  blue shirt" `blue shirt`, "the man"/"the woman" `man`/`woman`.
- Telling a person's name, pose, gender, gesture or clothing: `describe(person_info=ATTR)` into `infoN`,
  then `move_to(operator)`, `say("{infoN}")`; counts and found objects are said the same way.
- "bring me a drink" with no place: the placement nearest to the robot's start (straight line, as the
  map's `distance`) holding a matching object.
- "... and come back to me": `move_to(operator)`; "follow me to X": one `follow(operator, X)`.
- "offer X to everyone in ROOM": every non-door location of the room in map order (surfaces, then the
  other locations), each `move_to`, `find_person(person)`, `say("would you like X")`.
- "introduce A to B in ROOM": find A, `guide` A to ROOM, find B there, `say("this is A")` to B;
  "introduce yourself": `say("something about yourself")`; greeting "by their name": `say("hello {infoN}")`.
- "pour the drink into the cup on the desk": fetch the drink, `move_to(desk)`, `find_object(cup)`,
  `place(drink, desk)` (the executor has no pour action).
"""
from __future__ import annotations

import math
import re
from collections.abc import Callable, Mapping, Sequence
from dataclasses import dataclass
from typing import Any

from voiceplan.arenas.model import Arena, ArenaObject
from voiceplan.plans import steps
from voiceplan.commands.builder import NotExecutable
from voiceplan.commands.common import (
    article, destinations, in_scope, metric, object_matches, person_rooms, person_spots, place_phrase,
    placements_in, room_of, spec_matches, unused_name,
)
from voiceplan.commands.registry import Sample, TaskContext
from voiceplan.plans.steps import Vars, a
from voiceplan.language.vocabulary import vocabulary
from voiceplan.datasets.example import Example
from voiceplan.language.refs import person_matches
from voiceplan.plans.schema import OPERATOR, Action, Plan
from voiceplan.world.goals import (
    Answered,
    Followed,
    FoundObject,
    FoundPerson,
    Goal,
    Guided,
    Holding,
    ObjectAt,
    PersonAt,
    RobotAt,
    Told,
)
from voiceplan.world.state import Person, WorldObject

Templates = Mapping[str, Sequence[str]]
_FIELD = re.compile(r"\{(\w+)\}")
_GENDER_NOUN = {"male": ("man", "men"), "female": ("woman", "women")}


# --- words --------------------------------------------------------------------------------------

def choices(name: str) -> list[str] | None:
    """The synonyms a template field stands for: a verb group, or a list-valued vocabulary key."""
    vocab = vocabulary()
    if name in vocab["verbs"]:
        return list(vocab["verbs"][name])
    value = vocab.get(name)
    if isinstance(value, list) and value and all(isinstance(v, str) for v in value):
        return list(value)
    return None


def fill(rng: Any, template: str, words: Mapping[str, str]) -> str:
    """The command for `template`: slot words as given, each verb field a random synonym (left to right)."""

    def one(match: re.Match[str]) -> str:
        key = match.group(1)
        if key in words:
            return words[key]
        options = choices(key)
        if options is None:
            raise KeyError(f"template field {{{key}}} has no word: {template!r}")
        return rng.choice(options)

    return " ".join(_FIELD.sub(one, template).split())


def template_fields(template: str) -> list[str]:
    return _FIELD.findall(template)


# --- people descriptions ----------------------------------------------------------------------------

@dataclass(frozen=True)
class PersonDesc:
    """How a command singles a person out without a name, and how the plan says it (`person_info`)."""

    kind: str       # gesture | pose | clothing | gender
    info: str       # person_info in the plan ("waving", "blue t shirt", "man")
    phrase: str     # singular noun phrase: "the person waving", "the sitting person", "the man"
    group: str      # plural, for counting: "people waving", "sitting people", "men"
    attrs: dict[str, str]  # add_person keyword arguments that make a person match


def sample_desc(arena: Arena, rng: Any, kinds: Sequence[str] = ("gesture", "pose", "clothing", "gender")) -> PersonDesc:
    vocab = vocabulary()
    kind = rng.choice(list(kinds))
    if kind == "gesture":
        g = rng.choice(arena.gestures)
        return PersonDesc(kind, g, f"the person {g}", f"people {g}", {"gesture": g})
    if kind == "pose":
        p = rng.choice(vocab["poses"])
        return PersonDesc(kind, p, f"the {p} person", f"{p} people", {"pose": p})
    if kind == "clothing":
        c, g = rng.choice(vocab["colors"]), rng.choice(vocab["garments"])
        return PersonDesc(kind, f"{c} {g}", f"the person wearing {article(c + ' ' + g)}",
                          f"people wearing {article(c + ' ' + g)}", {"color": c, "garment": g})
    gender = rng.choice(["male", "female"])
    noun, plural = _GENDER_NOUN[gender]
    return PersonDesc("gender", noun, f"the {noun}", plural, {"gender": gender})


def pronouns(person: Person, arena: Arena | None = None) -> dict[str, str]:
    """Template pronouns: `pron` (him/her), `poss` (his/her), `subj_is` (he is/she is).

    they/their/they are when the speaker cannot know the gender: a name the arena gives no gender.
    """
    gender = person.gender
    if person.name and arena is not None and not any(n.gender for n in arena.names if n.name == person.name):
        gender = None
    if gender == "male":
        return {"pron": "him", "poss": "his", "subj_is": "he is"}
    if gender == "female":
        return {"pron": "her", "poss": "her", "subj_is": "she is"}
    return {"pron": "them", "poss": "their", "subj_is": "they are"}


# --- arena geography (the rest: common) ------------------------------------------------------------

def distance_from_start(arena: Arena, location: str) -> float:
    start, loc = arena.location(arena.start), arena.location(location)
    return math.hypot(start.x - loc.x, start.y - loc.y)


# --- the draft of one command ------------------------------------------------------------------------

class Draft:
    """One command being generated: its template, world, plan, goals, frame slots and words.

    The template is drawn first (variant uniformly, then a template of it) because it decides which
    recipes build the plan; the words are filled in last. Distractors are added by `finish`, each kept
    only when no guard registered by a recipe rejects it.
    """

    def __init__(self, ctx: TaskContext, kind: str, family: Mapping[str, Templates]) -> None:
        """A draft of task kind `kind`, with a template of the family's table (kind -> variant -> templates)."""
        self.ctx = ctx
        self.arena = ctx.arena
        self.rng = ctx.rng
        self.builder = ctx.builder
        self.kind = kind
        table = family[kind]
        self.variant = self.rng.choice(list(table))
        self.template = self.rng.choice(list(table[self.variant]))
        self.vars = Vars()
        self.actions: list[Action] = []
        self.goals: list[Goal] = []
        self.slots: dict[str, Any] = {}
        self.words: dict[str, str] = {}
        self._object_guards: list[Callable[[WorldObject], bool]] = []
        self._person_guards: list[Callable[[Person], bool]] = []
        self._taken_spots: set[str] = set()

    # bookkeeping -----------------------------------------------------------------------------------
    def set(self, key: str, value: Any, word: str | None = None) -> None:
        """A frame slot that a template also speaks (as `word`, default the value itself)."""
        self.slots[key] = value
        self.word(**{key: word if word is not None else str(value)})

    def word(self, **words: str) -> None:
        clash = [k for k in words if choices(k) is not None]
        if clash:  # a slot word would hide a verb group of the same name
            raise ValueError(f"word names {clash} are vocabulary groups")
        self.words.update(words)

    def add(self, actions: Sequence[Action]) -> None:
        self.actions.extend(actions)

    def goal(self, *goals: Goal) -> None:
        self.goals.extend(goals)

    def guard_objects(self, reject: Callable[[WorldObject], bool]) -> None:
        """Distractor objects for which `reject` is true are not added."""
        self._object_guards.append(reject)

    def guard_people(self, reject: Callable[[Person], bool]) -> None:
        self._person_guards.append(reject)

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
        pool = [p.name for p in placements_in(self.arena, room) if p.name not in exclude]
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
        pool = [r for r in person_rooms(self.arena) if r not in exclude]
        if not pool:
            raise NotExecutable("no room to meet a person in")
        return self.rng.choice(pool)

    def person_spot(self, room: str | None = None, exclude: Sequence[str] = ()) -> str:
        pool = [loc.name for loc in person_spots(self.arena, room)
                if loc.name not in exclude and loc.name not in self._taken_spots]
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

    def room_of(self, place: str) -> str:
        return room_of(self.arena, place)

    def name(self) -> str:
        return unused_name(self.builder)

    def topic(self) -> str:
        """Something to tell, set as slot/word `topic`."""
        topic = self.rng.choice(vocabulary()["tell_topics"])
        self.set("topic", topic)
        return topic

    # objects -----------------------------------------------------------------------------------------
    def put(self, spec: ArenaObject, where: str, color: str | None = None) -> WorldObject:
        """Place one object of `spec` on `where` (a placement, or a random placement of a room)."""
        if where in self.arena.rooms:
            spots = placements_in(self.arena, where)
            if not spots:
                raise NotExecutable(f"no placement in {where!r}")
            where = self.rng.choice(spots).name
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
        self.guard_objects(lambda o: in_scope(arena, where, o.location) and object_matches(arena, o, ref))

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
        self.guard_objects(lambda o: o.location == destination and object_matches(arena, o, goal_ref))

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
    def person(self, spot: str, name: str | None = None, desc: PersonDesc | None = None) -> Person:
        """A target person at `spot` (a location) with the name and/or description the command uses."""
        self._taken_spots.add(spot)
        return self.builder.add_person(spot, name=name, **(desc.attrs if desc else {}))

    def find_person(self, where: str, person: Person, ref: str, info: str | None = None) -> str:
        """Go to `where` and find the person; no distractor there may match the same reference."""
        steps_, var = steps.find_person(self.vars, where, ref, info)
        self.add(steps_)
        arena = self.arena
        self.guard_people(lambda p: in_scope(arena, where, p.location) and person_matches(p, ref, info))
        return var

    def keep_scope_empty(self, where: str) -> None:
        """No distractor person at / in `where` (the person there is then the only one)."""
        arena = self.arena
        self.guard_people(lambda p: in_scope(arena, where, p.location))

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
            desc = sample_desc(self.arena, self.rng, desc_kinds)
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
        object_guards, person_guards = list(self._object_guards), list(self._person_guards)
        self.builder.add_distractors(
            self.rng.randint(*objects), self.rng.randint(*people),
            object_ok=lambda o: not any(g(o) for g in object_guards),
            person_ok=lambda p: not any(g(p) for g in person_guards))
        world = self.builder.build()
        missing = [f for f in template_fields(self.template) if f not in self.words and choices(f) is None]
        if missing:
            raise KeyError(f"{self.kind}/{self.variant}: no words for {missing} in {self.template!r}")
        command = fill(self.rng, self.template, self.words)
        frame = {"task": self.kind, "slots": dict(self.slots)}
        return Sample(command=command, frame=frame, plan=Plan(actions=list(self.actions)),
                      goals=list(self.goals), world=world)


# --- recipes both families use -------------------------------------------------------------------------
# Each takes a Draft, builds its piece of world/plan/goals and sets words; the family modules pick the
# templates. Words they set: object, object2, objects (plural), source, source2, destination, room,
# who, where, in_where, pron, poss, subj_is (and the same with suffix 2), topic, superlative, color,
# group, thing, door, container, back, attribute.

def object_word(d: Draft, spec: ArenaObject, mode: str) -> tuple[str, str]:
    """(reference, phrase) naming an object: `name` ("coke", "the coke") or `category` ("drink", "a drink")."""
    if mode == "name":
        return spec.name, f"the {spec.name}"
    _, singular = d.category_of(spec)
    return singular, article(singular)


def sample_object_ref(d: Draft, mode: str) -> tuple[ArenaObject, str, str]:
    """A random object with its reference and phrase (see `object_word`)."""
    spec = d.object_spec()
    return (spec, *object_word(d, spec, mode))


def place_named(d: Draft, spec: ArenaObject, mode: str, room_scope: bool = False,
                exclude_sources: Sequence[str] = (), suffix: str = "") -> tuple[str, str]:
    """Put an object of `spec` where it is kept (`source_for`), or anywhere in that place's room with
    `room_scope`; words `object` (see `object_word`) and `source` or `room`, each with `suffix` appended.
    Returns (where, reference)."""
    ref, phrase = object_word(d, spec, mode)
    source = d.source_for(spec, exclude_sources)
    where = d.room_of(source) if room_scope else source
    d.put(spec, where)
    d.set("object" + suffix, ref, phrase)
    d.set(("room" if room_scope else "source") + suffix, where)
    return where, ref


def fetch_named(d: Draft, mode: str = "name", exclude_sources: Sequence[str] = ()) -> tuple[str, str]:
    """An object on a placement, fetched: words `object` ("the coke"/"a drink") and `source`.

    Returns (variable, goal reference).
    """
    source, ref = place_named(d, d.object_spec(), mode, exclude_sources=exclude_sources)
    return d.fetch(source, ref), ref


def fetch_from_room(d: Draft, mode: str = "name") -> tuple[str, str]:
    """An object somewhere in a room, searched and fetched there (words `object`, `room`)."""
    room, ref = place_named(d, d.object_spec(), mode, room_scope=True)
    return d.fetch(room, ref), ref


def fetch_superlative(d: Draft, room_scope: bool = False, any_object: bool = False) -> tuple[str, str, WorldObject]:
    """"the heaviest drink on the counter": words `superlative`, `object`, `source` or `room`.

    Returns (variable, goal reference = the extreme object's id, that object). Does not pick it up.
    """
    superlative = d.rng.choice(list(vocabulary()["superlatives"]))
    # a category whose objects differ in what the superlative compares (one object alone tells nothing)
    spec = d.rng.choice([o for o in d.arena.objects
                         if len({metric(x, superlative) for x in d.arena.objects_in(o.category)}) > 1]
                        or list(d.arena.objects))
    category, singular = d.category_of(spec)
    ref = "object" if any_object else singular
    source = d.source_for(spec)
    where = d.arena.location(source).room if room_scope else source
    target = d.superlative_set(where, ref, None if any_object else category, superlative)
    d.set("superlative", superlative)
    d.set("object", ref)
    d.set("room" if room_scope else "source", where)
    return d.find_object(where, ref, superlative), target.id, target


def object_colors(arena: Arena) -> list[str]:
    """Colours an object can be described by; not ones that are also object names ("the orange orange")."""
    names = {o.name for o in arena.objects}
    names |= {c.name for c in arena.categories} | {c.singular for c in arena.categories}
    return [c for c in vocabulary()["colors"] if c not in names]


def fetch_colored(d: Draft, room_scope: bool = False, ref_mode: str = "name") -> tuple[str, str, WorldObject]:
    """"the red cup on the storage table": a coloured object, and maybe the same one in another colour.

    `ref_mode` says how it is named: `name` (cup), `category` (tableware) or `object`. Words `color`,
    `object`, `source` or `room`; returns (variable, goal reference = its id, object). Does not pick it up.
    """
    colors = object_colors(d.arena)
    color = d.rng.choice(colors)
    spec = d.object_spec()
    _, singular = d.category_of(spec)
    ref = {"name": spec.name, "category": singular, "object": "object"}[ref_mode]
    source = d.source_for(spec)
    where = d.arena.location(source).room if room_scope else source
    target = d.put(spec, where, color=color)
    if d.rng.random() < 0.6:
        d.put(spec, where, color=d.rng.choice([c for c in colors if c != color]))
    d.only_placed_match(where, ref)
    d.set("color", color)
    d.set("object", ref)
    d.set("room" if room_scope else "source", where)
    return d.find_object(where, ref, color), target.id, target


def nearest_source(d: Draft, ref: str, spec: ArenaObject) -> str:
    """Incomplete commands ("bring me a drink"): where the plan goes is the placement nearest to the
    robot's start (straight line) that holds a matching object. One or two matching objects are placed;
    distractor matches are kept only farther away, so the nearest stays unique."""
    pool = [o for o in d.arena.objects if spec_matches(d.arena, o, ref)]
    n = d.rng.choice([1, 2, 2, 3])
    spots = d.rng.sample([p.name for p in d.arena.placements], min(n, len(d.arena.placements)))
    spots_by_distance = sorted(spots, key=lambda s: distance_from_start(d.arena, s))
    nearest = spots_by_distance[0]
    others = spots_by_distance[1:]
    if others and math.isclose(distance_from_start(d.arena, others[0]), distance_from_start(d.arena, nearest)):
        raise NotExecutable("two places holding the object are equally near")
    d.put(spec, nearest)
    for spot in others:
        d.put(d.rng.choice(pool), spot)
    limit = distance_from_start(d.arena, nearest)
    arena = d.arena
    d.guard_objects(lambda o: object_matches(arena, o, ref)
                    and distance_from_start(arena, o.location) <= limit + 1e-9)
    return nearest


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


def guide_to(d: Draft, person: Person, var: str, destination: str) -> None:
    d.add([a("guide", person=var, destination=destination)])
    d.goal(Guided(person=person.id, location=destination), PersonAt(person=person.id, location=destination))


def follow(d: Draft, person: Person, var: str, destination: str | None) -> None:
    d.add([a("follow", person=var, destination=destination)])
    d.goal(Followed(person=person.id, location=destination))


def follow_operator(d: Draft, destination: str) -> None:
    """"follow me to the kitchen": the operator is with the robot from the start, nothing to find."""
    d.add([a("follow", person=OPERATOR, destination=destination)])
    d.goal(Followed(person=OPERATOR, location=destination))


def greet(d: Draft, person: Person, var: str) -> None:
    text = vocabulary()["dialogue"]["greeting"]
    d.add(steps.say_to(var, text))
    d.goal(Told(person=person.id, text=text))


def tell_person_topic(d: Draft, person: Person, var: str, topic: str) -> None:
    d.add(steps.say_to(var, topic))
    d.goal(Told(person=person.id, text=topic))


def answer(d: Draft, person: Person, var: str) -> None:
    d.add([a("answer_question", person=var)])
    d.goal(Answered(person=person.id))


def found(d: Draft, person: Person) -> None:
    d.goal(FoundPerson(person=person.id))


def found_object(d: Draft, ref: str) -> None:
    d.goal(FoundObject(object=ref))


def robot_at(d: Draft, where: str) -> None:
    d.goal(RobotAt(location=where))


def go_and_stay(d: Draft, key: str, where: str) -> None:
    """"... and go to the kitchen": slot/word `key`, a move, and the robot ends there."""
    d.set(key, where)
    d.add(steps.go(where))
    robot_at(d, where)


def come_back_to_operator(d: Draft) -> None:
    """"... and come back to me": the operator stands at the robot's start (slot `back`)."""
    d.slots["back"] = OPERATOR
    d.add(steps.go(OPERATOR))
    robot_at(d, d.arena.start)


def describe_and_tell(d: Draft, person: Person, var: str, attribute: str) -> None:
    """Describe one attribute of a found person and tell it to the operator."""
    steps_, info = steps.describe_person(d.vars, var, attribute)
    d.add(steps_)
    d.tell_operator_var(info, {"attribute": attribute, "person": person.id})


def count_and_tell(d: Draft, where: str, obj: str | None = None, person: str | None = None,
                   info: str | None = None) -> None:
    steps_, var = steps.count_at(d.vars, where, obj=obj, person=person, info=info)
    d.add(steps_)
    d.tell_operator_var(var, {"count": obj if obj is not None else person, "info": info, "in": where})


def count_objects(d: Draft, room_scope: bool) -> None:
    """"tell me how many drinks there are on the counter": words `objects`, `source` or `room`."""
    spec = d.object_spec()
    category, _ = d.category_of(spec)
    ref = category if d.rng.random() < 0.8 else "object"
    source = d.source_for(spec)
    where = d.room_of(source) if room_scope else source
    for _ in range(d.rng.randint(1, 3)):  # some that match; distractors may add more
        d.put(d.object_spec(category), where)
    d.slots["object"] = ref
    d.word(objects="objects" if ref == "object" else category)
    d.set("room" if room_scope else "source", where)
    count_and_tell(d, where, obj=ref)


def count_people(d: Draft, desc_share: float = 0.8) -> None:
    """"tell me how many people waving are in the kitchen": words `group`, `room`."""
    room = d.person_room()
    d.set("room", room)
    desc = sample_desc(d.arena, d.rng) if d.rng.random() < desc_share else None
    info = desc.info if desc else None
    d.word(group=desc.group if desc else "people")
    if info:
        d.slots["person_info"] = info
    spots = [loc.name for loc in person_spots(d.arena, room)]
    for _ in range(d.rng.randint(1, 3)):  # some who match (a spot may hold several); distractors may add more
        d.builder.add_person(d.rng.choice(spots), **(desc.attrs if desc else {}))
    count_and_tell(d, room, person="person", info=info)


def find_object_in(d: Draft, room_scope: bool, mode: str | None = None) -> None:
    """"find the coke in the kitchen" / "find a drink on the counter": words `object`, `room`/`source`."""
    mode = mode or d.rng.choice(["name", "category"])
    where, ref = place_named(d, d.object_spec(), mode, room_scope)
    d.find_object(where, ref)
    found_object(d, ref)


def party_category(d: Draft) -> str:
    """Something to serve: a drink, snack, fruit or food category when the arena has them."""
    cats = [c.name for c in d.arena.categories if any(w in c.name for w in ("drink", "snack", "fruit", "food"))]
    return d.rng.choice(cats) if cats else d.object_spec().category


def fetch_party_object(d: Draft) -> tuple[str, str]:
    """A drink/snack/... on a placement, fetched; words `object` (name or category) and `source`."""
    spec = d.object_spec(party_category(d))
    source, ref = place_named(d, spec, d.rng.choice(["name", "category"]))
    return d.fetch(source, ref), ref


def pick_and_deliver(d: Draft, var: str, target: WorldObject, to_placement: bool) -> None:
    """Pick up a found object, then put it on another placement (word `destination`) or bring it to the operator."""
    d.add([a("pick", object=var)])
    if to_placement:
        d.place_elsewhere(var, target.id, exclude=[target.location])
    else:
        d.deliver_to_operator(var, target.id)


def move_two(d: Draft, party: bool = False) -> None:
    """"put the fork and the spoon from the table on the counter": two different objects (of a party
    category with `party`), two fetch-and-place rounds (one hand).

    Words `object`, `object2`, `source`, `destination`.
    """
    first = d.object_spec(party_category(d) if party else None)
    second = d.object_spec(party_category(d) if party else None, exclude=[first.name])
    source = d.source_for(first)
    destination = d.placement(exclude=[source])
    d.set("source", source)
    d.set("destination", destination)
    for key, spec in (("object", first), ("object2", second)):
        d.put(spec, source)
        d.set(key, spec.name, f"the {spec.name}")
        d.place_on(d.fetch(source, spec.name), destination, spec.name)


def offer_text(d: Draft) -> str:
    """"offer a drink / something to eat / a coke to ...": sets word `thing`, returns what the robot says."""
    things = list(vocabulary()["dialogue"]["offer_things"])
    things += [article(o.name) for o in d.arena.objects_in(party_category(d))]
    thing = d.rng.choice(things)
    d.set("thing", thing)
    return vocabulary()["dialogue"]["offer"].format(thing=thing)
