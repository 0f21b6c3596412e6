"""Our own generator of RoboCup@Home 2024-style GPSR commands (family `gpsr2024`), with ground truth.

Each task kind samples its slots, places what the plan needs in the world (distractors keep every
reference unique), and renders one of its templates. TEMPLATES is the whole task grammar; follow-ups
("... then guide them to the kitchen") are in followups.py, person phrases in people.py, and the
scene a command is built in is scene.py (shared with gpsr/egpsr). Plans follow
docs/actions.md "Plan conventions" through the helpers of voiceplan.plans.steps.
"""
from __future__ import annotations

from voiceplan.arenas.model import ArenaObject
from voiceplan.commands.builder import NotExecutable
from voiceplan.commands.followups import object_followup, person_followup
from voiceplan.commands.followups import template_count as _followup_template_count
from voiceplan.commands.objects import ObjRef, metric, object_matches
from voiceplan.commands.people import Who, unused_name, who_phrase
from voiceplan.commands.registry import Sample, TaskContext, task
from voiceplan.commands.scene import Scene
from voiceplan.commands.templates import count_templates
from voiceplan.language.vocabulary import vocabulary
from voiceplan.plans.schema import OPERATOR
from voiceplan.plans.steps import (
    a, count_at, deliver_to_operator, describe_person, fetch, find_object, find_person, mention,
    say_to, tell_operator,
)
from voiceplan.world.goals import (
    Answered, FoundObject, FoundPerson, Followed, Guided, Holding, Told,
)
from voiceplan.world.state import Person

FAMILY = "gpsr2024"

# kind -> variant -> templates. Slots: {v_X} verb synonyms, {w_X} vocabulary words, {then} a joiner;
# {who} is a person phrase with its place ("the waving person in the kitchen"), {who_here} one without.
TEMPLATES: dict[str, dict[str, list[str]]] = {
    "go_find": {
        "object": ["{v_go} the {place} {then} {v_find} {obj}"],
        "person": ["{v_go} the {place} {then} {v_find} {who_here}"],
        "meet": ["{v_go} the {place} {then} {v_meet} {who_here}"],
    },
    "take_object": {
        "": ["{v_take} {obj} from the {source} {then} {follow}",
             "{v_go} the {source} {then} {v_take} {obj} and {follow}"],
    },
    "find_person_then": {
        "find": ["{v_find} {who} {then} {follow}",
                 "{v_go} the {room} {then} {v_find} {who_here} and {follow}"],
        "meet": ["{v_meet} {who} {then} {follow}",
                 "{v_go} the {room} {then} {v_meet} {who_here} and {follow}"],
    },
    "find_object_then": {
        "": ["{v_find} {obj} in the {room} {then} {v_take} it and {follow}",
             "{v_go} the {room} {then} {v_find} {obj} and {v_take} it and {follow}"],
    },
    "count_objects": {
        "": ["{v_count} {category} there are on the {place}",
             "{v_count} {category} are on the {place}",
             "{v_go} the {place} {then} {v_count} {category} there are"],
    },
    "count_people": {
        "": ["{v_count} people are {desc} in the {room}",
             "{v_count} people in the {room} are {desc}",
             "{v_go} the {room} {then} {v_count} people are {desc} there"],
    },
    "count_clothing": {
        "": ["{v_count} people in the {room} are wearing {clothes}",
             "{v_count} people are wearing {clothes} in the {room}",
             "{v_go} the {room} {then} {v_count} people there are wearing {clothes}"],
    },
    "tell_person_info": {
        "": ["tell me the {attribute} of {who}",
             "tell me what is the {attribute} of {who}",
             "{v_go} the {place} {then} tell me the {attribute} of the person there"],
    },
    "tell_object_property": {
        "": ["tell me what is the {superlative} {thing} on the {place}",
             "tell me which is the {superlative} {thing} on the {place}",
             "{v_go} the {place} {then} tell me which is the {superlative} {thing} there"],
    },
    "tell_topic": {
        "": ["{v_tell} {topic} to {who}",
             "{v_go} the {room} {then} {v_tell} {topic} to {who_here}"],
    },
    "answer_question": {
        "": ["{v_answer} the {w_question_nouns} of {who}",
             "{v_go} the {room} {then} {v_answer} the {w_question_nouns} of {who_here}"],
    },
    "follow_named": {
        "": ["{v_follow} {name} from the {source} to the {room}",
             "{v_meet} {name} at the {source} {then} {v_follow} them to the {room}"],
    },
    "guide_person": {
        "": ["{v_guide} {who_here} from the {source} to the {dest}",
             "{v_guide} {who} to the {dest}"],
    },
    "bring_me": {
        "": ["{w_bring_me} {obj} from the {source}",
             "{v_go} the {source} {then} {w_bring_me} {obj}"],
    },
    "greet_person": {
        "": ["{v_greet} {who} {then} {follow}",
             "{v_go} the {room} {then} {v_greet} {who_here} and {follow}"],
    },
    "meet_then_find": {
        "": ["{v_meet} {name} at the {source} {then} {v_find} them in the {room}",
             "{v_go} the {source} {then} {v_meet} {name} and {v_find} them in the {room}"],
    },
    "relay_person_info": {
        "": ["{v_tell} the {attribute} of the person at the {source} to the person at the {dest}",
             "tell the person at the {dest} the {attribute} of the person at the {source}"],
    },
    "follow_gesture": {
        "": ["{v_follow} {who}",
             "{v_go} the {place} {then} {v_follow} {who_here}"],
    },
}
GESTURE_OR_POSE = ("gesture", "pose")


def template_count() -> tuple[int, int]:
    """(task templates, follow-up templates) of the gpsr2024 grammar."""
    return count_templates(TEMPLATES), _followup_template_count()


def _template(scene: Scene, kind: str, variant: str = "") -> str:
    return scene.rng.choice(TEMPLATES[kind][variant])


def _person_places(scene: Scene) -> list[str]:
    """Rooms and locations a person can be looked for at."""
    return scene.person_rooms() + scene.spots()


# go somewhere and find / meet ---------------------------------------------------------------------------
@task(FAMILY, "go_find")
def go_find(ctx: TaskContext) -> Sample:
    scene = Scene(ctx)
    variant = ctx.rng.choice(sorted(TEMPLATES["go_find"]))
    if variant == "object":
        place = scene.pick(scene.object_rooms() + scene.placements(), "place with objects")
        ref = scene.new_object_ref()
        scene.place_object(place, ref)
        steps, _ = find_object(scene.vars, place, ref.ref)
        return scene.sample("go_find", _template(scene, "go_find", variant),
                            {"place": place, "object": ref.ref}, steps, [FoundObject(object=ref.ref)],
                            place=place, obj=ref.phrase)
    place = scene.pick(_person_places(scene), "place with people")
    who, person, steps, _ = scene.meet_who(place, ("name",) if variant == "meet" else GESTURE_OR_POSE)
    return scene.sample("go_find", _template(scene, "go_find", variant),
                        {"place": place, "person": who.frame()}, steps, [FoundPerson(person=person.id)],
                        place=place, who_here=who_phrase(ctx.rng, who))


# objects: take, find, bring ----------------------------------------------------------------------------
@task(FAMILY, "take_object")
def take_object(ctx: TaskContext) -> Sample:
    scene = Scene(ctx)
    source = scene.pick(scene.placements(), "placement")
    ref = scene.new_object_ref()
    scene.place_object(source, ref)
    steps, var = fetch(scene.vars, source, ref.ref)
    follow = object_followup(scene, var, ref, source)
    return scene.sample("take_object", _template(scene, "take_object"),
                        {"object": ref.ref, "source": source, "followup": follow.frame},
                        steps + follow.steps, follow.goals, obj=ref.phrase, source=source, follow=follow.phrase)


@task(FAMILY, "find_object_then")
def find_object_then(ctx: TaskContext) -> Sample:
    scene = Scene(ctx)
    room = scene.pick(scene.object_rooms(), "room with placements")
    ref = scene.new_object_ref()
    obj = scene.place_object(room, ref)
    steps, var = fetch(scene.vars, room, ref.ref)
    follow = object_followup(scene, var, ref, obj.location)
    return scene.sample("find_object_then", _template(scene, "find_object_then"),
                        {"object": ref.ref, "room": room, "followup": follow.frame},
                        steps + follow.steps, [FoundObject(object=ref.ref)] + follow.goals,
                        obj=ref.phrase, room=room, follow=follow.phrase)


@task(FAMILY, "bring_me")
def bring_me(ctx: TaskContext) -> Sample:
    scene = Scene(ctx)
    source = scene.pick(scene.placements(), "placement")
    ref = scene.new_object_ref()
    scene.place_object(source, ref)
    steps, var = fetch(scene.vars, source, ref.ref)
    return scene.sample("bring_me", _template(scene, "bring_me"), {"object": ref.ref, "source": source},
                        steps + deliver_to_operator(var), [Holding(person=OPERATOR, object=ref.ref)],
                        obj=ref.phrase, source=source)


# people: find / meet / greet, then a follow-up --------------------------------------------------------
@task(FAMILY, "find_person_then")
def find_person_then(ctx: TaskContext) -> Sample:
    scene = Scene(ctx)
    variant = ctx.rng.choice(sorted(TEMPLATES["find_person_then"]))
    room = scene.pick(scene.person_rooms(), "room with people")
    who, person, steps, var = scene.meet_who(room, ("name",) if variant == "meet" else GESTURE_OR_POSE)
    follow = person_followup(scene, var, person)
    return scene.sample("find_person_then", _template(scene, "find_person_then", variant),
                        {"room": room, "person": who.frame(), "followup": follow.frame},
                        steps + follow.steps, [FoundPerson(person=person.id)] + follow.goals,
                        room=room, **scene.who_words(who, room), follow=follow.phrase)


@task(FAMILY, "greet_person")
def greet_person(ctx: TaskContext) -> Sample:
    scene = Scene(ctx)
    room = scene.pick(scene.person_rooms(), "room with people")
    who, person, steps, var = scene.meet_who(room, ("name", "clothing"))
    follow = person_followup(scene, var, person)
    hello = vocabulary()["dialogue"]["greeting"]
    return scene.sample("greet_person", _template(scene, "greet_person"),
                        {"room": room, "person": who.frame(), "followup": follow.frame},
                        steps + say_to(var, hello) + follow.steps,
                        [Told(person=person.id, text=hello)] + follow.goals,
                        room=room, **scene.who_words(who, room), follow=follow.phrase)


@task(FAMILY, "tell_topic")
def tell_topic(ctx: TaskContext) -> Sample:
    scene = Scene(ctx)
    room = scene.pick(scene.person_rooms(), "room with people")
    who, person, steps, var = scene.meet_who(room, ("gesture",))
    topic = ctx.rng.choice(vocabulary()["tell_topics"])
    return scene.sample("tell_topic", _template(scene, "tell_topic"),
                        {"room": room, "person": who.frame(), "topic": topic},
                        steps + say_to(var, topic), [Told(person=person.id, text=topic)],
                        topic=topic, room=room, **scene.who_words(who, room))


@task(FAMILY, "answer_question")
def answer_question(ctx: TaskContext) -> Sample:
    scene = Scene(ctx)
    room = scene.pick(scene.person_rooms(), "room with people")
    who, person, steps, var = scene.meet_who(room, GESTURE_OR_POSE)
    return scene.sample("answer_question", _template(scene, "answer_question"),
                        {"room": room, "person": who.frame()},
                        steps + [a("answer_question", person=var)], [Answered(person=person.id)],
                        room=room, **scene.who_words(who, room))


@task(FAMILY, "meet_then_find")
def meet_then_find(ctx: TaskContext) -> Sample:
    # Worlds are static: the person met at a location is still there when looked for again, so the
    # room must be the location's own room for the plan to be executable.
    scene = Scene(ctx)
    source = scene.pick(scene.spots(), "place for a person")
    room = scene.room_of(source)
    who, person, steps, var = scene.meet_who(source, ("name",))
    steps += [a("move_to", destination=room), a("find_person", person=var)]
    return scene.sample("meet_then_find", _template(scene, "meet_then_find"),
                        {"name": who.value, "source": source, "room": room}, steps,
                        [FoundPerson(person=person.id)], name=who.value or "", source=source, room=room)


# follow and guide ---------------------------------------------------------------------------------------
@task(FAMILY, "follow_named")
def follow_named(ctx: TaskContext) -> Sample:
    scene = Scene(ctx)
    source = scene.pick(scene.spots(), "place for a person")
    room = scene.pick([r for r in scene.arena.rooms if r != scene.room_of(source)], "other room")
    who, person, steps, var = scene.meet_who(source, ("name",))
    return scene.sample("follow_named", _template(scene, "follow_named"),
                        {"name": who.value, "source": source, "destination": room},
                        steps + [a("follow", person=var, destination=room)],
                        [Followed(person=person.id, location=room)],
                        name=who.value or "", source=source, room=room)


@task(FAMILY, "follow_gesture")
def follow_gesture(ctx: TaskContext) -> Sample:
    scene = Scene(ctx)
    place = scene.pick(_person_places(scene), "place with people")
    who, person, steps, var = scene.meet_who(place, GESTURE_OR_POSE)
    return scene.sample("follow_gesture", _template(scene, "follow_gesture"),
                        {"place": place, "person": who.frame()},
                        steps + [a("follow", person=var)], [Followed(person=person.id)],
                        place=place, **scene.who_words(who, place))


@task(FAMILY, "guide_person")
def guide_person(ctx: TaskContext) -> Sample:
    scene = Scene(ctx)
    source = scene.pick(scene.spots(), "place for a person")
    dest = scene.pick(scene.destinations(scene.room_of(source)), "destination")
    who, person, steps, var = scene.meet_who(source, ("name", "gesture", "pose", "clothing"))
    return scene.sample("guide_person", _template(scene, "guide_person"),
                        {"person": who.frame(), "source": source, "destination": dest},
                        steps + [a("guide", person=var, destination=dest)],
                        [Guided(person=person.id, location=dest)],
                        source=source, dest=dest, **scene.who_words(who, source))


# counting ------------------------------------------------------------------------------------------------
def _count_sample(scene: Scene, kind: str, where: str, ref: str, info: str | None, person: bool,
                  slots: dict, **words: str) -> Sample:
    """Count matches at `where`, then tell the operator: the count is compared by meaning (`about`)."""
    if person:
        steps, var = count_at(scene.vars, where, person=ref, info=info)
    else:
        steps, var = count_at(scene.vars, where, obj=ref, info=info)
    about = {"count": ref, "info": info, "in": where}
    return scene.sample(kind, _template(scene, kind), slots, steps + tell_operator(mention(var)),
                        [Told(person=OPERATOR, about=about)], **words)


@task(FAMILY, "count_objects")
def count_objects(ctx: TaskContext) -> Sample:
    scene = Scene(ctx)
    place = scene.pick(scene.placements(), "placement")
    category = ctx.rng.choice(scene.arena.categories).name
    for _ in range(ctx.rng.randint(0, 3)):
        scene.place_object(place, ObjRef(ref=category, phrase="", category=category))
    for _ in range(ctx.rng.randint(0, 2)):
        scene.place_object(place, scene.new_object_ref(by_category_share=0.0))
    return _count_sample(scene, "count_objects", place, category, None, False,
                         {"category": category, "place": place}, category=category, place=place)


def _place_crowd(scene: Scene, room: str, who: Who) -> None:
    """Some people matching `who` and some random ones in `room` (counts include zero)."""
    for _ in range(scene.rng.randint(0, 3)):
        scene.place_person(room, who, unique=False)
    for _ in range(scene.rng.randint(0, 2)):
        scene.place_person(room, Who("any"), unique=False)


@task(FAMILY, "count_people")
def count_people(ctx: TaskContext) -> Sample:
    scene = Scene(ctx)
    room = scene.pick(scene.person_rooms(), "room with people")
    who = scene.new_who(GESTURE_OR_POSE)
    _place_crowd(scene, room, who)
    return _count_sample(scene, "count_people", room, "person", who.info, True,
                         {"room": room, "person": who.frame()}, room=room, desc=who.value or "")


@task(FAMILY, "count_clothing")
def count_clothing(ctx: TaskContext) -> Sample:
    scene = Scene(ctx)
    room = scene.pick(scene.person_rooms(), "room with people")
    who = scene.new_who(("clothing",))
    _place_crowd(scene, room, who)
    color, garment = (who.value or "").split(" ", 1)
    return _count_sample(scene, "count_clothing", room, "person", who.info, True,
                         {"room": room, "person": who.frame()}, room=room, clothes=f"{color} {garment}s")


# telling what the robot finds out -----------------------------------------------------------------------
def _attribute_person(scene: Scene, where: str, attribute: str) -> Person:
    """The one person at `where` (a name when the name will be asked for)."""
    extra = {"name": unused_name(scene.builder)} if attribute == "name" else {}
    return scene.place_person(where, Who("any"), **extra)


@task(FAMILY, "tell_person_info")
def tell_person_info(ctx: TaskContext) -> Sample:
    scene = Scene(ctx)
    place = scene.pick(_person_places(scene), "place with people")
    attribute = ctx.rng.choice(vocabulary()["person_attributes"])
    person = _attribute_person(scene, place, attribute)
    steps, pvar = find_person(scene.vars, place)
    described, ivar = describe_person(scene.vars, pvar, attribute)
    return scene.sample("tell_person_info", _template(scene, "tell_person_info"),
                        {"place": place, "attribute": attribute},
                        steps + described + tell_operator(mention(ivar)),
                        [Told(person=OPERATOR, about={"attribute": attribute, "person": person.id})],
                        place=place, attribute=attribute,
                        who=who_phrase(ctx.rng, Who("any"), scene.place_phrase(place)))


@task(FAMILY, "relay_person_info")
def relay_person_info(ctx: TaskContext) -> Sample:
    scene = Scene(ctx)
    source = scene.pick(scene.spots(), "place for a person")
    dest = scene.pick([s for s in scene.spots() if s != source], "second place for a person")
    attribute = ctx.rng.choice(vocabulary()["person_attributes"])
    described_person = _attribute_person(scene, source, attribute)
    listener = scene.place_person(dest, Who("any"))
    steps, pvar = find_person(scene.vars, source)
    described, ivar = describe_person(scene.vars, pvar, attribute)
    to_steps, lvar = find_person(scene.vars, dest)
    return scene.sample("relay_person_info", _template(scene, "relay_person_info"),
                        {"attribute": attribute, "source": source, "destination": dest},
                        steps + described + to_steps + say_to(lvar, mention(ivar)),
                        [Told(person=listener.id, about={"attribute": attribute, "person": described_person.id})],
                        attribute=attribute, source=source, dest=dest)


def _superlative_set(scene: Scene, thing: str, superlative: str, tries: int = 10) -> list[ArenaObject]:
    """2-4 distinct objects matching `thing` (plus up to 2 others) whose `superlative` one is strictly
    extreme, so the answer is unique."""
    pool = [o for o in scene.arena.objects if thing == "object" or _is_of(scene, o, thing)]
    for _ in range(tries):
        k = scene.rng.randint(min(2, len(pool)), min(4, len(pool)))
        chosen = scene.rng.sample(pool, k)
        chosen += [scene.rng.choice(scene.arena.objects) for _ in range(scene.rng.randint(0, 2))]
        values = sorted((metric(o, superlative) for o in chosen if o in pool), reverse=True)
        if len(values) == 1 or values[0] != values[1]:
            return chosen
    raise NotExecutable("superlative: no set of objects with a unique extreme")


def _is_of(scene: Scene, spec: ArenaObject, singular: str) -> bool:
    return scene.arena.category(spec.category).singular == singular


@task(FAMILY, "tell_object_property")
def tell_object_property(ctx: TaskContext) -> Sample:
    scene = Scene(ctx)
    place = scene.pick(scene.placements(), "placement")
    superlative = ctx.rng.choice(sorted(vocabulary()["superlatives"]))
    thing = "object" if ctx.rng.random() < 0.5 else ctx.rng.choice(scene.arena.categories).singular
    for spec in _superlative_set(scene, thing, superlative):
        scene.place_object(place, ObjRef(ref=spec.name, phrase="", name=spec.name))
    matches = [o for o in scene.builder.objects if object_matches(scene.arena, o, thing)]
    best = max(matches, key=lambda o: metric(o, superlative))
    # Every object on the placement is placed here: distractors go elsewhere.
    placed = {o.id for o in scene.builder.objects}
    scene.keep_objects(lambda o: o.location != place or o.id in placed)
    steps, var = find_object(scene.vars, place, thing, superlative)
    return scene.sample("tell_object_property", _template(scene, "tell_object_property"),
                        {"place": place, "object": thing, "superlative": superlative},
                        steps + tell_operator(mention(var)), [Told(person=OPERATOR, about={"object": best.id})],
                        superlative=superlative, thing=thing, place=place)
