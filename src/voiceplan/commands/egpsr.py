"""The older EGPSR command family: our own templates for its task kinds, with ground truth.

EGPSR commands are longer and use more action types than GPSR. As in `gpsr.py`, each task kind draws a
template variant (one plan shape) and builds world, plan and goals into a `RecipeCommand` with the recipes of
`recipes.py`. Template syntax: `templates.py`.
"""
from __future__ import annotations

from voiceplan.commands import recipes
from voiceplan.commands.builder import NotExecutable
from voiceplan.commands.recipe_command import RecipeCommand
from voiceplan.commands.places import person_spots
from voiceplan.commands.registry import Sample, TaskContext, task
from voiceplan.language.vocabulary import vocabulary
from voiceplan.plans import steps
from voiceplan.plans.steps import a
from voiceplan.world.goals import IsClosed, IsOpen, Told

TEMPLATES: dict[str, dict[str, list[str]]] = {
    "bring_by_description": {
        "color_me": ["{w_bring_me} the {color} {object} from the {source}",
                     "{v_take} the {color} {object} from the {source} and {v_bring} it to me"],
        "color_room": ["{w_bring_me} the {color} {object} from the {room}"],
        "superlative_me": ["{w_bring_me} the {superlative} {object} from the {source}",
                           "{v_go} the {source}, {v_take} the {superlative} {object}, and {v_bring} it to me"],
        "superlative_place": ["{v_take} the {superlative} {object} from the {source} "
                              "and {v_place} it on the {destination}",
                              "{v_carry} the {superlative} {object} from the {source} to the {destination}"],
        "category_me": ["{w_bring_me} {object} from the {source}"],
    },
    "store": {
        "one": ["{v_store} {object} from the {source} on the {destination}",
                "{v_take} {object} from the {source} and store it on the {destination}",
                "{v_go} the {source}, {v_take} {object}, and store it on the {destination}"],
        "two": ["{v_store} {object} and {object2} from the {source} on the {destination}"],
        "room": ["{v_store} {object} from the {room} on the {destination}"],
    },
    "bring_to_person": {
        "described": ["{v_bring} {object} from the {source} to {who} {in_where}",
                      "{v_take} {object} from the {source} and {v_bring} it to {who} {in_where}",
                      "{v_go} the {source}, {v_take} {object}, and {v_bring} it to {who} {in_where}"],
        "superlative": ["{v_bring} the {superlative} {object} from the {source} to {who} {in_where}"],
    },
    "chained_triple": {
        "go_find_bring": ["{v_go_room} the {room}, {v_find} {object}, and {v_bring} it to me"],
        "go_take_place": ["{v_go} the {source}, {v_take} {object}, and {v_place} it on the {destination}"],
        "go_take_give": ["{v_go} the {source}, {v_take} {object}, and {v_bring} it to {who} {in_where}"],
        "go_find_guide": ["{v_go} the {where}, {v_find} {who}, and {v_guide} {pron} to the {destination}"],
        "go_find_follow": ["{v_go} the {where}, {v_find} {who}, and {v_follow} {pron}"],
        "go_find_tell": ["{v_go} the {where}, {v_find} {who}, and tell {pron} {topic}"],
        "go_find_answer": ["{v_go} the {where}, {v_find} {who}, and {v_answer} a {w_question_nouns}"],
        "take_place_tell": ["{v_take} {object} from the {source}, {v_place} it on the {destination}, "
                            "and tell me {topic}"],
        "tell_go_find": ["tell me {topic}, {v_go} the {where}, and {v_find} {who}"],
    },
    "count_objects": {
        "at": ["{v_count} {objects} there are on the {source}",
               "{v_go} the {source}, count the {objects}, and tell me how many there are",
               "count the {objects} on the {source} and {v_report} me"],
        "room": ["{v_count} {objects} there are in the {room}",
                 "{v_go_room} the {room} and {v_count} {objects} there are"],
    },
    "count_people": {
        "described": ["{v_count} {group} are in the {room}",
                      "{v_go_room} the {room} and {v_count} {group} are there",
                      "count the {group} in the {room} and tell me how many there are"],
        "everyone": ["{v_count} people there are in the {room}",
                     "{v_go_room} the {room} and {v_count} people there are",
                     "count the people in the {room} and tell me how many there are"],
    },
    "describe_person": {
        "clothing": ["tell me what {who} {in_where} is wearing",
                     "{v_find} {who} {in_where} and tell me what {subj_is} wearing"],
        "pose": ["tell me the pose of {who} {in_where}",
                 "{v_describe} the pose of {who} {in_where} to me"],
        "gesture": ["tell me what gesture {who} {in_where} is making",
                    "{v_describe} the gesture of {who} {in_where} to me"],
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
        "me": ["{v_retrieve} {object} from the {room} and {v_bring} it to me",
               "{w_bring_me} {object} from the {room}"],
        "place": ["{v_retrieve} {object} from the {room} and {v_place} it on the {destination}",
                  "{v_take} {object} from the {room} and {v_place} it on the {destination}",
                  "{v_carry} {object} from the {room} to the {destination}"],
        "person": ["{v_retrieve} {object} from the {room} and {v_bring} it to {who} {in_where}"],
    },
    "doors": {
        "open": ["{v_open} the {door}", "{v_go} the {door} and {v_open} it"],
        "close": ["{v_close} the {door}", "{v_go} the {door} and {v_close} it"],
        "open_go": ["{v_open} the {door} and {v_go_room} the {room}"],
        "open_bring": ["{v_open} the {door}, then {w_bring_me} {object} from the {source}"],
        "close_back": ["{v_close} the {door} and {v_come_back} to me"],
    },
    "find_object": {
        "room": ["{v_find} {object} in the {room}", "{v_go_room} the {room} and {v_find} {object}"],
        "at": ["{v_find} {object} on the {source}", "{v_go} the {source} and {v_find} {object}"],
        "superlative": ["{v_find} the {superlative} {object} in the {room}"],
        "color": ["{v_find} the {color} {object} in the {room}"],
    },
    "follow_guide": {
        "follow_to": ["{v_follow} {who} from the {where} to the {destination}",
                      "{v_meet} {who} {in_where} and {v_follow} {pron} to the {destination}"],
        "follow": ["{v_follow} {who} {in_where}"],
        "guide": ["{v_guide} {who} from the {where} to the {destination}",
                  "{v_find} {who} {in_where} and {v_guide} {pron} to the {destination}"],
    },
    "greet": {
        "greet": ["{v_greet} {who} {in_where}",
                  "{v_go} the {where} and {v_greet} {who}",
                  "{v_find} {who} {in_where} and {v_greet} {pron}"],
    },
    "offer_to_all": {
        "offer": ["{v_offer} {thing} to everyone in the {room}",
                  "{v_offer} {thing} to all the people in the {room}",
                  "{v_go_room} the {room} and {v_offer} {thing} to everyone there"],
    },
    "meet_and_greet": {
        "greet_by_name": ["{v_meet} the person at the {where}, ask their name, and {v_greet} them by their name"],
        "greet": ["{v_meet} {who} {in_where} and {v_greet} {pron}"],
        "greet_guide": ["{v_meet} {who} {in_where}, {v_greet} {pron}, and {v_guide} {pron} to the {destination}"],
        "greet_answer": ["{v_meet} {who} {in_where}, {v_greet} {pron}, and {v_answer} {poss} {w_question_nouns}"],
        "name_to_me": ["{v_meet} the person at the {where} and tell me their name"],
    },
    "pour": {
        "sourced": ["{v_take} the {object} from the {source} and {v_pour} it into the {container} on the {destination}",
                    "{v_pour} the {object} from the {source} into the {container} on the {destination}"],
        "nearest": ["{v_pour} some {object} into the {container} on the {destination}"],
    },
    "serve": {
        "person": ["{v_serve} {object} from the {source} to {who} {in_where}",
                   "{v_take} {object} from the {source} and {v_serve} it to {who} {in_where}"],
        "table": ["{v_serve} {object} from the {source} on the {destination}",
                  "{v_take} {object} from the {source} and {v_serve} it on the {destination}"],
        "two": ["{v_serve} {object} and {object2} from the {source} on the {destination}"],
    },
}


def _person_by(d: recipes.RecipeCommand) -> str:
    return d.rng.choice(["name", "desc", "desc", "at"])


@task("egpsr", "bring_by_description")
def bring_by_description(ctx: TaskContext) -> Sample:
    d = RecipeCommand(ctx, "bring_by_description", TEMPLATES)
    v = d.variant
    if v == "category_me":
        var, ref = recipes.fetch_named(d, "category")
        d.deliver_to_operator(var, ref)
        return d.finish()
    if v.startswith("color"):
        var, _, target = recipes.fetch_colored(d, room_scope=v == "color_room",
                                          ref_mode=d.rng.choice(["name", "name", "category"]))
    else:
        var, _, target = recipes.fetch_superlative(d, any_object=d.rng.random() < 0.25)
    recipes.pick_and_deliver(d, var, target, to_placement=v == "superlative_place")
    return d.finish()


@task("egpsr", "store")
def store(ctx: TaskContext) -> Sample:
    d = RecipeCommand(ctx, "store", TEMPLATES)
    v = d.variant
    if v == "two":
        recipes.move_two(d)
        return d.finish()
    var, ref = recipes.fetch_from_room(d) if v == "room" else recipes.fetch_named(d)
    taken_from = d.slots.get("source") or d.slots["room"]
    d.place_elsewhere(var, ref, exclude=[taken_from] + [loc.name for loc in d.arena.locations_in(taken_from)])
    return d.finish()


@task("egpsr", "bring_to_person")
def bring_to_person(ctx: TaskContext) -> Sample:
    d = RecipeCommand(ctx, "bring_to_person", TEMPLATES)
    if d.variant == "superlative":
        var, ref, _ = recipes.fetch_superlative(d, any_object=d.rng.random() < 0.25)
        d.add([a("pick", object=var)])
    else:
        var, ref = recipes.fetch_named(d, d.rng.choice(["name", "name", "category"]))
    d.give_to_someone(var, ref, d.rng.choice(["desc", "desc", "at"]))
    return d.finish()


@task("egpsr", "chained_triple")
def chained_triple(ctx: TaskContext) -> Sample:
    d = RecipeCommand(ctx, "chained_triple", TEMPLATES)
    v = d.variant
    if v == "go_find_bring":
        var, ref = recipes.fetch_from_room(d)
        d.deliver_to_operator(var, ref)
    elif v in ("go_take_place", "take_place_tell"):
        var, ref = recipes.fetch_named(d)
        d.place_elsewhere(var, ref, exclude=[d.slots["source"]])
        if v == "take_place_tell":
            d.tell_operator_topic(d.topic())
    elif v == "go_take_give":
        var, ref = recipes.fetch_named(d)
        d.give_to_someone(var, ref, _person_by(d))
    elif v == "tell_go_find":
        d.tell_operator_topic(d.topic())
        person, _, _ = d.meet(d.rng.choice(["name", "desc"]))
        recipes.found(d, person)
    else:
        person, pvar, where = d.meet(d.rng.choice(["name", "desc"]))
        if v == "go_find_guide":
            recipes.guide_to(d, person, pvar, d.destination_away_from(where))
        elif v == "go_find_follow":
            recipes.follow(d, person, pvar, None)
        elif v == "go_find_tell":
            recipes.tell_person_topic(d, person, pvar, d.topic())
        else:  # go_find_answer
            recipes.answer(d, person, pvar)
    return d.finish()


@task("egpsr", "count_objects")
def count_objects(ctx: TaskContext) -> Sample:
    d = RecipeCommand(ctx, "count_objects", TEMPLATES)
    recipes.count_objects(d, room_scope=d.variant == "room")
    return d.finish()


@task("egpsr", "count_people")
def count_people(ctx: TaskContext) -> Sample:
    d = RecipeCommand(ctx, "count_people", TEMPLATES)
    recipes.count_people(d, desc_share=1.0 if d.variant == "described" else 0.0)
    return d.finish()


@task("egpsr", "describe_person")
def describe_person(ctx: TaskContext) -> Sample:
    d = RecipeCommand(ctx, "describe_person", TEMPLATES)
    attribute = d.variant
    # a description must not give the answer away
    kinds = [k for k in ("gesture", "pose", "clothing", "gender") if k != attribute]
    person, var, _ = d.meet(_person_by(d), desc_kinds=kinds)
    d.slots["attribute"] = attribute
    recipes.describe_and_tell(d, person, var, attribute)
    return d.finish()


@task("egpsr", "describe_objects")
def describe_objects(ctx: TaskContext) -> Sample:
    d = RecipeCommand(ctx, "describe_objects", TEMPLATES)
    if d.variant == "color":
        var, target_id, _ = recipes.fetch_colored(d, ref_mode=d.rng.choice(["object", "object", "category"]))
    else:
        var, target_id, _ = recipes.fetch_superlative(d, room_scope=d.variant == "superlative_room",
                                                 any_object=d.rng.random() < 0.3)
    d.tell_operator_var(var, {"object": target_id})
    return d.finish()


@task("egpsr", "retrieve_from_storage")
def retrieve_from_storage(ctx: TaskContext) -> Sample:
    d = RecipeCommand(ctx, "retrieve_from_storage", TEMPLATES)
    var, ref = recipes.fetch_from_room(d, d.rng.choice(["name", "name", "category"]))
    if d.variant == "me":
        d.deliver_to_operator(var, ref)
    elif d.variant == "place":
        d.place_elsewhere(var, ref, exclude=[loc.name for loc in d.arena.locations_in(d.slots["room"])])
    else:
        d.give_to_someone(var, ref, _person_by(d))
    return d.finish()


@task("egpsr", "doors")
def doors(ctx: TaskContext) -> Sample:
    d = RecipeCommand(ctx, "doors", TEMPLATES)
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
        recipes.go_and_stay(d, "room", d.room(exclude=[d.room_of(door)]))
    elif v == "open_bring":
        var, ref = recipes.fetch_named(d)
        d.deliver_to_operator(var, ref)
    elif v == "close_back":
        recipes.come_back_to_operator(d)
    return d.finish()


@task("egpsr", "find_object")
def find_object(ctx: TaskContext) -> Sample:
    d = RecipeCommand(ctx, "find_object", TEMPLATES)
    v = d.variant
    if v in ("room", "at"):
        recipes.find_object_in(d, room_scope=v == "room")
        return d.finish()
    if v == "superlative":
        _, target_id, _ = recipes.fetch_superlative(d, room_scope=True)
    else:
        _, target_id, _ = recipes.fetch_colored(d, room_scope=True, ref_mode=d.rng.choice(["name", "category"]))
    recipes.found_object(d, target_id)
    return d.finish()


@task("egpsr", "follow_guide")
def follow_guide(ctx: TaskContext) -> Sample:
    d = RecipeCommand(ctx, "follow_guide", TEMPLATES)
    person, var, where = d.meet(d.rng.choice(["name", "name", "desc"]))
    if d.variant == "follow":
        recipes.follow(d, person, var, None)
        return d.finish()
    destination = d.destination_away_from(where)
    if d.variant == "follow_to":
        recipes.follow(d, person, var, destination)
    else:
        recipes.guide_to(d, person, var, destination)
    return d.finish()


@task("egpsr", "greet")
def greet(ctx: TaskContext) -> Sample:
    d = RecipeCommand(ctx, "greet", TEMPLATES)
    person, var, _ = d.meet(_person_by(d))
    recipes.greet(d, person, var)
    return d.finish()


@task("egpsr", "offer_to_all")
def offer_to_all(ctx: TaskContext) -> Sample:
    """Everyone in a room: the robot visits each spot of the room in map order (surfaces, then the other
    locations; never doors) and offers to the one person standing there. The world puts exactly one
    person on every spot and no other person in the room, so the plan reaches everyone."""
    d = RecipeCommand(ctx, "offer_to_all", TEMPLATES)
    room = d.person_room()
    d.set("room", room)
    spots = sorted(person_spots(d.arena, room), key=lambda loc: not loc.placement)
    text = recipes.offer_text(d)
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
    d = RecipeCommand(ctx, "meet_and_greet", TEMPLATES)
    v = d.variant
    if v in ("greet_by_name", "name_to_me"):
        person, var, _ = d.meet("at", named=True)
        d.slots["attribute"] = "name"
        if v == "name_to_me":
            recipes.describe_and_tell(d, person, var, "name")
        else:
            described, info = steps.describe_person(d.vars, var, "name")
            d.add(described)
            greeting = vocabulary()["dialogue"]["greeting"]
            d.add(steps.say_to(var, f"{greeting} {steps.mention(info)}"))
            d.goal(Told(person=person.id, about={"attribute": "name", "person": person.id}))
        return d.finish()
    person, var, where = d.meet(d.rng.choice(["name", "name", "desc"]))
    recipes.greet(d, person, var)
    if v == "greet_guide":
        recipes.guide_to(d, person, var, d.destination_away_from(where))
    elif v == "greet_answer":
        recipes.answer(d, person, var)
    return d.finish()


@task("egpsr", "pour")
def pour(ctx: TaskContext) -> Sample:
    """Pouring is not an executor action: the plan brings the drink to the container, finds the container
    and puts the drink down beside it (fetch drink; move_to + find_object container; place)."""
    d = RecipeCommand(ctx, "pour", TEMPLATES)
    containers = [o for o in d.arena.objects if o.name in vocabulary()["pour_containers"]]
    drinks = [o for o in d.arena.objects if "drink" in o.category]
    if not containers or not drinks:
        raise NotExecutable("the arena has no drinks or no containers to pour into")
    drink = d.rng.choice(drinks)
    d.set("object", drink.name)
    if d.variant == "nearest":
        source = recipes.nearest_source(d, drink.name, drink)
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
    recipes.found_object(d, container.name)
    d.place_here(var, destination, drink.name)
    return d.finish()


@task("egpsr", "serve")
def serve(ctx: TaskContext) -> Sample:
    d = RecipeCommand(ctx, "serve", TEMPLATES)
    v = d.variant
    if v == "two":
        recipes.move_two(d, party=True)
        return d.finish()
    var, ref = recipes.fetch_party_object(d)
    if v == "person":
        d.give_to_someone(var, ref, _person_by(d))
    else:
        d.place_elsewhere(var, ref, exclude=[d.slots["source"]])
    return d.finish()
