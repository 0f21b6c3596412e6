"""The older EGPSR command family: our own templates for its task kinds, with ground truth.

EGPSR commands are longer and use more action types than GPSR. As in `gpsr.py`, each task kind draws a
template variant (one plan shape) and builds world, plan and goals with the recipes of `legacy_common`.
"""
from __future__ import annotations

from voiceplan.commands import legacy_common as lc
from voiceplan.plans import steps
from voiceplan.commands.builder import NotExecutable
from voiceplan.commands.common import person_spots
from voiceplan.commands.registry import Sample, TaskContext, task
from voiceplan.plans.steps import a
from voiceplan.language.vocabulary import vocabulary
from voiceplan.world.goals import IsClosed, IsOpen, Told

TEMPLATES: dict[str, dict[str, list[str]]] = {
    "bring_by_description": {
        "color_me": ["{bring_me} the {color} {object} from the {source}",
                     "{take} the {color} {object} from the {source} and {bring} it to me"],
        "color_room": ["{bring_me} the {color} {object} from the {room}"],
        "superlative_me": ["{bring_me} the {superlative} {object} from the {source}",
                           "{go} the {source}, {take} the {superlative} {object}, and {bring} it to me"],
        "superlative_place": ["{take} the {superlative} {object} from the {source} "
                              "and {place} it on the {destination}"],
        "category_me": ["{bring_me} {object} from the {source}"],
    },
    "store": {
        "one": ["{store} {object} from the {source} on the {destination}",
                "{take} {object} from the {source} and store it on the {destination}",
                "{go} the {source}, {take} {object}, and store it on the {destination}"],
        "two": ["{store} {object} and {object2} from the {source} on the {destination}"],
        "room": ["{store} {object} from the {room} on the {destination}"],
    },
    "bring_to_person": {
        "described": ["{bring} {object} from the {source} to {who} {in_where}",
                      "{take} {object} from the {source} and {bring} it to {who} {in_where}",
                      "{go} the {source}, {take} {object}, and {bring} it to {who} {in_where}"],
        "superlative": ["{bring} the {superlative} {object} from the {source} to {who} {in_where}"],
    },
    "chained_triple": {
        "go_find_bring": ["{go} the {room}, {find} {object}, and {bring} it to me"],
        "go_take_place": ["{go} the {source}, {take} {object}, and {place} it on the {destination}"],
        "go_take_give": ["{go} the {source}, {take} {object}, and {bring} it to {who} {in_where}"],
        "go_find_guide": ["{go} the {where}, {find} {who}, and {guide} {pron} to the {destination}"],
        "go_find_follow": ["{go} the {where}, {find} {who}, and {follow} {pron}"],
        "go_find_tell": ["{go} the {where}, {find} {who}, and tell {pron} {topic}"],
        "go_find_answer": ["{go} the {where}, {find} {who}, and {answer} a {question_nouns}"],
        "take_place_tell": ["{take} {object} from the {source}, {place} it on the {destination}, and tell me {topic}"],
        "tell_go_find": ["tell me {topic}, {go} the {where}, and {find} {who}"],
    },
    "count_objects": {
        "at": ["{count} {objects} there are on the {source}",
               "{go} the {source}, count the {objects}, and tell me how many there are"],
        "room": ["{count} {objects} there are in the {room}",
                 "{go} the {room} and {count} {objects} there are"],
    },
    "count_people": {
        "described": ["{count} {group} are in the {room}",
                      "{go} the {room} and {count} {group} are there",
                      "count the {group} in the {room} and tell me how many there are"],
        "everyone": ["{count} people there are in the {room}",
                     "{go} the {room} and {count} people there are",
                     "count the people in the {room} and tell me how many there are"],
    },
    "describe_person": {
        "clothing": ["tell me what {who} {in_where} is wearing",
                     "{find} {who} {in_where} and tell me what {subj_is} wearing"],
        "pose": ["tell me the pose of {who} {in_where}",
                 "{describe} the pose of {who} {in_where} to me"],
        "gesture": ["tell me what gesture {who} {in_where} is making",
                    "{describe} the gesture of {who} {in_where} to me"],
        "gender": ["tell me the gender of {who} {in_where}",
                   "tell me if {who} {in_where} is a man or a woman"],
    },
    "describe_objects": {
        "superlative": ["tell me which is the {superlative} {object} on the {source}",
                        "tell me the name of the {superlative} {object} on the {source}"],
        "superlative_room": ["tell me which is the {superlative} {object} in the {room}"],
        "color": ["tell me what the {color} {object} on the {source} is",
                  "tell me the name of the {color} {object} on the {source}"],
    },
    "retrieve_from_storage": {
        "me": ["{retrieve} {object} from the {room} and {bring} it to me",
               "{bring_me} {object} from the {room}"],
        "place": ["{retrieve} {object} from the {room} and {place} it on the {destination}",
                  "{take} {object} from the {room} and {place} it on the {destination}"],
        "person": ["{retrieve} {object} from the {room} and {bring} it to {who} {in_where}"],
    },
    "doors": {
        "open": ["{open} the {door}", "{go} the {door} and {open} it"],
        "close": ["{close} the {door}", "{go} the {door} and {close} it"],
        "open_go": ["{open} the {door} and {go} the {room}"],
        "open_bring": ["{open} the {door}, then {bring_me} {object} from the {source}"],
        "close_back": ["{close} the {door} and {come_back} to me"],
    },
    "find_object": {
        "room": ["{find} {object} in the {room}", "{go} the {room} and {find} {object}"],
        "at": ["{find} {object} on the {source}", "{go} the {source} and {find} {object}"],
        "superlative": ["{find} the {superlative} {object} in the {room}"],
        "color": ["{find} the {color} {object} in the {room}"],
    },
    "follow_guide": {
        "follow_to": ["{follow} {who} from the {where} to the {destination}",
                      "{meet} {who} {in_where} and {follow} {pron} to the {destination}"],
        "follow": ["{follow} {who} {in_where}"],
        "guide": ["{guide} {who} from the {where} to the {destination}",
                  "{find} {who} {in_where} and {guide} {pron} to the {destination}"],
    },
    "greet": {
        "greet": ["{greet} {who} {in_where}",
                  "{go} the {where} and {greet} {who}",
                  "{find} {who} {in_where} and {greet} {pron}"],
    },
    "offer_to_all": {
        "offer": ["{offer} {thing} to everyone in the {room}",
                  "{offer} {thing} to all the people in the {room}",
                  "{go} the {room} and {offer} {thing} to everyone there"],
    },
    "meet_and_greet": {
        "greet_by_name": ["{meet} the person at the {where}, ask their name, and {greet} them by their name"],
        "greet": ["{meet} {who} {in_where} and {greet} {pron}"],
        "greet_guide": ["{meet} {who} {in_where}, {greet} {pron}, and {guide} {pron} to the {destination}"],
        "greet_answer": ["{meet} {who} {in_where}, {greet} {pron}, and {answer} {poss} {question_nouns}"],
        "name_to_me": ["{meet} the person at the {where} and tell me their name"],
    },
    "pour": {
        "sourced": ["{take} the {object} from the {source} and {pour} it into the {container} on the {destination}",
                    "{pour} the {object} from the {source} into the {container} on the {destination}"],
        "nearest": ["{pour} some {object} into the {container} on the {destination}"],
    },
    "serve": {
        "person": ["{serve} {object} from the {source} to {who} {in_where}",
                   "{take} {object} from the {source} and {serve} it to {who} {in_where}"],
        "table": ["{serve} {object} from the {source} on the {destination}",
                  "{take} {object} from the {source} and {serve} it on the {destination}"],
        "two": ["{serve} {object} and {object2} from the {source} on the {destination}"],
    },
}


def _person_by(d: lc.Draft) -> str:
    return d.rng.choice(["name", "desc", "desc", "at"])


@task("egpsr", "bring_by_description")
def bring_by_description(ctx: TaskContext) -> Sample:
    d = lc.Draft(ctx, "bring_by_description", TEMPLATES)
    v = d.variant
    if v == "category_me":
        var, ref = lc.fetch_named(d, "category")
        d.deliver_to_operator(var, ref)
        return d.finish()
    if v.startswith("color"):
        var, _, target = lc.fetch_colored(d, room_scope=v == "color_room",
                                          ref_mode=d.rng.choice(["name", "name", "category"]))
    else:
        var, _, target = lc.fetch_superlative(d, any_object=d.rng.random() < 0.25)
    lc.pick_and_deliver(d, var, target, to_placement=v == "superlative_place")
    return d.finish()


@task("egpsr", "store")
def store(ctx: TaskContext) -> Sample:
    d = lc.Draft(ctx, "store", TEMPLATES)
    v = d.variant
    if v == "two":
        lc.move_two(d)
        return d.finish()
    var, ref = lc.fetch_from_room(d) if v == "room" else lc.fetch_named(d)
    taken_from = d.slots.get("source") or d.slots["room"]
    d.place_elsewhere(var, ref, exclude=[taken_from] + [loc.name for loc in d.arena.locations_in(taken_from)])
    return d.finish()


@task("egpsr", "bring_to_person")
def bring_to_person(ctx: TaskContext) -> Sample:
    d = lc.Draft(ctx, "bring_to_person", TEMPLATES)
    if d.variant == "superlative":
        var, ref, _ = lc.fetch_superlative(d, any_object=d.rng.random() < 0.25)
        d.add([a("pick", object=var)])
    else:
        var, ref = lc.fetch_named(d, d.rng.choice(["name", "name", "category"]))
    d.give_to_someone(var, ref, d.rng.choice(["desc", "desc", "at"]))
    return d.finish()


@task("egpsr", "chained_triple")
def chained_triple(ctx: TaskContext) -> Sample:
    d = lc.Draft(ctx, "chained_triple", TEMPLATES)
    v = d.variant
    if v == "go_find_bring":
        var, ref = lc.fetch_from_room(d)
        d.deliver_to_operator(var, ref)
    elif v in ("go_take_place", "take_place_tell"):
        var, ref = lc.fetch_named(d)
        d.place_elsewhere(var, ref, exclude=[d.slots["source"]])
        if v == "take_place_tell":
            d.tell_operator_topic(d.topic())
    elif v == "go_take_give":
        var, ref = lc.fetch_named(d)
        d.give_to_someone(var, ref, _person_by(d))
    elif v == "tell_go_find":
        d.tell_operator_topic(d.topic())
        person, _, _ = d.meet(d.rng.choice(["name", "desc"]))
        lc.found(d, person)
    else:
        person, pvar, where = d.meet(d.rng.choice(["name", "desc"]))
        if v == "go_find_guide":
            lc.guide_to(d, person, pvar, d.destination_away_from(where))
        elif v == "go_find_follow":
            lc.follow(d, person, pvar, None)
        elif v == "go_find_tell":
            lc.tell_person_topic(d, person, pvar, d.topic())
        else:  # go_find_answer
            lc.answer(d, person, pvar)
    return d.finish()


@task("egpsr", "count_objects")
def count_objects(ctx: TaskContext) -> Sample:
    d = lc.Draft(ctx, "count_objects", TEMPLATES)
    lc.count_objects(d, room_scope=d.variant == "room")
    return d.finish()


@task("egpsr", "count_people")
def count_people(ctx: TaskContext) -> Sample:
    d = lc.Draft(ctx, "count_people", TEMPLATES)
    lc.count_people(d, desc_share=1.0 if d.variant == "described" else 0.0)
    return d.finish()


@task("egpsr", "describe_person")
def describe_person(ctx: TaskContext) -> Sample:
    d = lc.Draft(ctx, "describe_person", TEMPLATES)
    attribute = d.variant
    # a description must not give the answer away
    kinds = [k for k in ("gesture", "pose", "clothing", "gender") if k != attribute]
    person, var, _ = d.meet(_person_by(d), desc_kinds=kinds)
    d.slots["attribute"] = attribute
    lc.describe_and_tell(d, person, var, attribute)
    return d.finish()


@task("egpsr", "describe_objects")
def describe_objects(ctx: TaskContext) -> Sample:
    d = lc.Draft(ctx, "describe_objects", TEMPLATES)
    if d.variant == "color":
        var, target_id, _ = lc.fetch_colored(d, ref_mode=d.rng.choice(["object", "object", "category"]))
    else:
        var, target_id, _ = lc.fetch_superlative(d, room_scope=d.variant == "superlative_room",
                                                 any_object=d.rng.random() < 0.3)
    d.tell_operator_var(var, {"object": target_id})
    return d.finish()


@task("egpsr", "retrieve_from_storage")
def retrieve_from_storage(ctx: TaskContext) -> Sample:
    d = lc.Draft(ctx, "retrieve_from_storage", TEMPLATES)
    var, ref = lc.fetch_from_room(d, d.rng.choice(["name", "name", "category"]))
    if d.variant == "me":
        d.deliver_to_operator(var, ref)
    elif d.variant == "place":
        d.place_elsewhere(var, ref, exclude=[loc.name for loc in d.arena.locations_in(d.slots["room"])])
    else:
        d.give_to_someone(var, ref, _person_by(d))
    return d.finish()


@task("egpsr", "doors")
def doors(ctx: TaskContext) -> Sample:
    d = lc.Draft(ctx, "doors", TEMPLATES)
    v = d.variant
    door_names = [loc.name for loc in d.arena.locations if loc.door]
    if not door_names:
        raise NotExecutable("the arena has no doors")
    door = d.rng.choice(door_names)
    d.set("door", door)
    opening = v.startswith("open")
    if opening:
        d.builder.close_door(door)
    d.add(steps.go(door) + [a("open" if opening else "close", destination=door)])
    d.goal(IsOpen(location=door) if opening else IsClosed(location=door))
    if v == "open_go":
        lc.go_and_stay(d, "room", d.room(exclude=[d.room_of(door)]))
    elif v == "open_bring":
        var, ref = lc.fetch_named(d)
        d.deliver_to_operator(var, ref)
    elif v == "close_back":
        lc.come_back_to_operator(d)
    return d.finish()


@task("egpsr", "find_object")
def find_object(ctx: TaskContext) -> Sample:
    d = lc.Draft(ctx, "find_object", TEMPLATES)
    v = d.variant
    if v in ("room", "at"):
        lc.find_object_in(d, room_scope=v == "room")
        return d.finish()
    if v == "superlative":
        _, target_id, _ = lc.fetch_superlative(d, room_scope=True)
    else:
        _, target_id, _ = lc.fetch_colored(d, room_scope=True, ref_mode=d.rng.choice(["name", "category"]))
    lc.found_object(d, target_id)
    return d.finish()


@task("egpsr", "follow_guide")
def follow_guide(ctx: TaskContext) -> Sample:
    d = lc.Draft(ctx, "follow_guide", TEMPLATES)
    person, var, where = d.meet(d.rng.choice(["name", "name", "desc"]))
    if d.variant == "follow":
        lc.follow(d, person, var, None)
        return d.finish()
    destination = d.destination_away_from(where)
    if d.variant == "follow_to":
        lc.follow(d, person, var, destination)
    else:
        lc.guide_to(d, person, var, destination)
    return d.finish()


@task("egpsr", "greet")
def greet(ctx: TaskContext) -> Sample:
    d = lc.Draft(ctx, "greet", TEMPLATES)
    person, var, _ = d.meet(_person_by(d))
    lc.greet(d, person, var)
    return d.finish()


@task("egpsr", "offer_to_all")
def offer_to_all(ctx: TaskContext) -> Sample:
    """Everyone in a room: the robot visits each spot of the room in map order (surfaces, then the other
    locations; never doors) and offers to the one person standing there. The world puts exactly one
    person on every spot and no other person in the room, so the plan reaches everyone."""
    d = lc.Draft(ctx, "offer_to_all", TEMPLATES)
    room = d.person_room()
    d.set("room", room)
    spots = sorted(person_spots(d.arena, room), key=lambda loc: not loc.placement)
    text = lc.offer_text(d)
    d.keep_scope_empty(room)
    for spot in spots:
        person = d.person(spot.name, name=d.name() if d.rng.random() < 0.5 else None)
        var = d.vars.new("person")
        d.add([a("move_to", destination=spot.name), a("find_person", person="person", output=var)])
        d.add(steps.say_to(var, text))
        d.goal(Told(person=person.id, text=text))
    return d.finish()


@task("egpsr", "meet_and_greet")
def meet_and_greet(ctx: TaskContext) -> Sample:
    d = lc.Draft(ctx, "meet_and_greet", TEMPLATES)
    v = d.variant
    if v in ("greet_by_name", "name_to_me"):
        person, var, _ = d.meet("at", named=True)
        d.slots["attribute"] = "name"
        if v == "name_to_me":
            lc.describe_and_tell(d, person, var, "name")
        else:
            described, info = steps.describe_person(d.vars, var, "name")
            d.add(described)
            greeting = vocabulary()["dialogue"]["greeting"]
            d.add(steps.say_to(var, f"{greeting} {steps.mention(info)}"))
            d.goal(Told(person=person.id, about={"attribute": "name", "person": person.id}))
        return d.finish()
    person, var, where = d.meet(d.rng.choice(["name", "name", "desc"]))
    lc.greet(d, person, var)
    if v == "greet_guide":
        lc.guide_to(d, person, var, d.destination_away_from(where))
    elif v == "greet_answer":
        lc.answer(d, person, var)
    return d.finish()


@task("egpsr", "pour")
def pour(ctx: TaskContext) -> Sample:
    """Pouring is not an executor action: the plan brings the drink to the container, finds the container
    and puts the drink down beside it (fetch drink; move_to + find_object container; place)."""
    d = lc.Draft(ctx, "pour", TEMPLATES)
    containers = [o for o in d.arena.objects if o.name in vocabulary()["pour_containers"]]
    drinks = [o for o in d.arena.objects if "drink" in o.category]
    if not containers or not drinks:
        raise NotExecutable("the arena has no drinks or no containers to pour into")
    drink = d.rng.choice(drinks)
    d.set("object", drink.name)
    if d.variant == "nearest":
        source = lc.nearest_source(d, drink.name, drink)
    else:
        source = d.source_for(drink)
        d.put(drink, source)
        d.set("source", source)
    var = d.fetch(source, drink.name)
    container = d.rng.choice(containers)
    destination = d.placement_without(drink.name)
    d.put(container, destination)
    d.set("container", container.name)
    d.set("destination", destination)
    d.find_object(destination, container.name)
    lc.found_object(d, container.name)
    d.place_here(var, destination, drink.name)
    return d.finish()


@task("egpsr", "serve")
def serve(ctx: TaskContext) -> Sample:
    d = lc.Draft(ctx, "serve", TEMPLATES)
    v = d.variant
    if v == "two":
        lc.move_two(d, party=True)
        return d.finish()
    var, ref = lc.fetch_party_object(d)
    if v == "person":
        d.give_to_someone(var, ref, _person_by(d))
    else:
        d.place_elsewhere(var, ref, exclude=[d.slots["source"]])
    return d.finish()
