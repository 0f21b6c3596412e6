"""The recipes of the GPSR and EGPSR families: each builds one piece of a command at once.

EGPSR grew out of GPSR, so their task kinds overlap. A recipe takes a RecipeCommand and adds what the
world must hold, the ground-truth plan steps (through `voiceplan.plans.steps`), the goals, the frame slots
and the words a template speaks -- and guards the distractors that would change the answer. The family
modules (`gpsr.py`, `egpsr.py`) hold their templates and combine recipes.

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

Words the recipes set: object, object2, objects (plural), source, source2, destination, room, who,
where, in_where, pron, poss, subj_is (and the same with suffix 2), topic, superlative, color, group,
thing, door, container, back, attribute.
"""
from __future__ import annotations

import math
from collections.abc import Sequence

from voiceplan.arenas.model import ArenaObject
from voiceplan.commands.builder import NotExecutable
from voiceplan.commands.recipe_command import RecipeCommand
from voiceplan.commands.objects import metric, object_colors, object_matches, spec_matches
from voiceplan.commands.people import sample_who
from voiceplan.commands.places import distance_from_start
from voiceplan.commands.words import article
from voiceplan.language.vocabulary import vocabulary
from voiceplan.plans import steps
from voiceplan.plans.schema import OPERATOR
from voiceplan.plans.steps import a
from voiceplan.world.goals import Answered, Followed, FoundObject, FoundPerson, Guided, PersonAt, RobotAt, Told
from voiceplan.world.state import Person, WorldObject

# The ways a GPSR/EGPSR command describes a person without a name.
DESCRIPTIONS = ("gesture", "pose", "clothing", "gender")


# Each takes a RecipeCommand, builds its piece of world/plan/goals and sets words; the family modules pick the
# templates. Words they set: object, object2, objects (plural), source, source2, destination, room,
# who, where, in_where, pron, poss, subj_is (and the same with suffix 2), topic, superlative, color,
# group, thing, door, container, back, attribute.

def object_word(d: RecipeCommand, spec: ArenaObject, mode: str) -> tuple[str, str]:
    """(reference, phrase) naming an object: `name` ("coke", "the coke") or `category` ("drink", "a drink")."""
    if mode == "name":
        return spec.name, f"the {spec.name}"
    _, singular = d.category_of(spec)
    return singular, article(singular)


def sample_object_ref(d: RecipeCommand, mode: str) -> tuple[ArenaObject, str, str]:
    """A random object with its reference and phrase (see `object_word`)."""
    spec = d.object_spec()
    return (spec, *object_word(d, spec, mode))


def place_named(d: RecipeCommand, spec: ArenaObject, mode: str, room_scope: bool = False,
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


def fetch_named(d: RecipeCommand, mode: str = "name", exclude_sources: Sequence[str] = ()) -> tuple[str, str]:
    """An object on a placement, fetched: words `object` ("the coke"/"a drink") and `source`.

    Returns (variable, goal reference).
    """
    source, ref = place_named(d, d.object_spec(), mode, exclude_sources=exclude_sources)
    return d.fetch(source, ref), ref


def fetch_from_room(d: RecipeCommand, mode: str = "name") -> tuple[str, str]:
    """An object somewhere in a room, searched and fetched there (words `object`, `room`)."""
    room, ref = place_named(d, d.object_spec(), mode, room_scope=True)
    return d.fetch(room, ref), ref


def fetch_superlative(d: RecipeCommand, room_scope: bool = False,
                      any_object: bool = False) -> tuple[str, str, WorldObject]:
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


def fetch_colored(d: RecipeCommand, room_scope: bool = False, ref_mode: str = "name") -> tuple[str, str, WorldObject]:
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


def nearest_source(d: RecipeCommand, ref: str, spec: ArenaObject) -> str:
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
    d.reject_objects(lambda o: object_matches(arena, o, ref)
                    and distance_from_start(arena, o.location) <= limit + 1e-9)
    return nearest


def guide_to(d: RecipeCommand, person: Person, var: str, destination: str) -> None:
    d.add([a("guide", person=var, destination=destination)])
    d.goal(Guided(person=person.id, location=destination), PersonAt(person=person.id, location=destination))


def follow(d: RecipeCommand, person: Person, var: str, destination: str | None) -> None:
    d.add([a("follow", person=var, destination=destination)])
    d.goal(Followed(person=person.id, location=destination))


def follow_operator(d: RecipeCommand, destination: str) -> None:
    """"follow me to the kitchen": the operator is with the robot from the start, nothing to find."""
    d.add([a("follow", person=OPERATOR, destination=destination)])
    d.goal(Followed(person=OPERATOR, location=destination))


def greet(d: RecipeCommand, person: Person, var: str) -> None:
    text = vocabulary()["dialogue"]["greeting"]
    d.add(steps.say_to(var, text))
    d.goal(Told(person=person.id, text=text))


def tell_person_topic(d: RecipeCommand, person: Person, var: str, topic: str) -> None:
    d.add(steps.say_to(var, topic))
    d.goal(Told(person=person.id, text=topic))


def answer(d: RecipeCommand, person: Person, var: str) -> None:
    d.add([a("answer_question", person=var)])
    d.goal(Answered(person=person.id))


def found(d: RecipeCommand, person: Person) -> None:
    d.goal(FoundPerson(person=person.id))


def found_object(d: RecipeCommand, ref: str) -> None:
    d.goal(FoundObject(object=ref))


def robot_at(d: RecipeCommand, where: str) -> None:
    d.goal(RobotAt(location=where))


def go_and_stay(d: RecipeCommand, key: str, where: str) -> None:
    """"... and go to the kitchen": slot/word `key`, a move, and the robot ends there."""
    d.set(key, where)
    d.add(steps.go(where))
    robot_at(d, where)


def come_back_to_operator(d: RecipeCommand) -> None:
    """"... and come back to me": the operator stands at the robot's start (slot `back`)."""
    d.slots["back"] = OPERATOR
    d.add(steps.go(OPERATOR))
    robot_at(d, d.arena.start)


def describe_and_tell(d: RecipeCommand, person: Person, var: str, attribute: str) -> None:
    """Describe one attribute of a found person and tell it to the operator."""
    steps_, info = steps.describe_person(d.vars, var, attribute)
    d.add(steps_)
    d.tell_operator_var(info, {"attribute": attribute, "person": person.id})


def count_and_tell(d: RecipeCommand, where: str, obj: str | None = None, person: str | None = None,
                   info: str | None = None) -> None:
    steps_, var = steps.count_at(d.vars, where, obj=obj, person=person, info=info)
    d.add(steps_)
    d.tell_operator_var(var, {"count": obj if obj is not None else person, "info": info, "in": where})


def count_objects(d: RecipeCommand, room_scope: bool) -> None:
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


def count_people(d: RecipeCommand, desc_share: float = 0.8) -> None:
    """"tell me how many people waving are in the kitchen": words `group`, `room`."""
    room = d.person_room()
    d.set("room", room)
    desc = sample_who(d.arena, d.rng, DESCRIPTIONS) if d.rng.random() < desc_share else None
    info = desc.info if desc else None
    d.word(group=desc.group if desc else "people", predicate=desc.predicate if desc else "")
    if info:
        d.slots["person_info"] = info
    spots = d.spots(room)
    for _ in range(d.rng.randint(1, 3)):  # some who match (a spot may hold several); distractors may add more
        d.builder.add_person(d.rng.choice(spots), **(desc.attributes() if desc else {}))
    count_and_tell(d, room, person="person", info=info)


def find_object_in(d: RecipeCommand, room_scope: bool, mode: str | None = None) -> None:
    """"find the coke in the kitchen" / "find a drink on the counter": words `object`, `room`/`source`."""
    mode = mode or d.rng.choice(["name", "category"])
    where, ref = place_named(d, d.object_spec(), mode, room_scope)
    d.find_object(where, ref)
    found_object(d, ref)


def party_category(d: RecipeCommand) -> str:
    """Something to serve: a drink, snack, fruit or food category when the arena has them."""
    cats = [c.name for c in d.arena.categories if any(w in c.name for w in ("drink", "snack", "fruit", "food"))]
    return d.rng.choice(cats) if cats else d.object_spec().category


def fetch_party_object(d: RecipeCommand) -> tuple[str, str]:
    """A drink/snack/... on a placement, fetched; words `object` (name or category) and `source`."""
    spec = d.object_spec(party_category(d))
    source, ref = place_named(d, spec, d.rng.choice(["name", "category"]))
    return d.fetch(source, ref), ref


def pick_and_deliver(d: RecipeCommand, var: str, target: WorldObject, to_placement: bool) -> None:
    """Pick up a found object, then put it on another placement (word `destination`) or bring it to the operator."""
    d.add([a("pick", object=var)])
    if to_placement:
        d.place_elsewhere(var, target.id, exclude=[target.location])
    else:
        d.deliver_to_operator(var, target.id)


def move_two(d: RecipeCommand, party: bool = False) -> None:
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


def offer_text(d: RecipeCommand) -> str:
    """"offer a drink / something to eat / a coke to ...": sets word `thing`, returns what the robot says."""
    things = list(vocabulary()["dialogue"]["offer_things"])
    things += [article(o.name) for o in d.arena.objects_in(party_category(d))]
    thing = d.rng.choice(things)
    d.set("thing", thing)
    return vocabulary()["dialogue"]["offer"].format(thing=thing)
