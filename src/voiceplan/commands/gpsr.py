"""The older GPSR command family: our own templates for its 9 task kinds, with ground truth.

Each task kind draws one of its template variants (a variant is one plan shape), builds the world and
plan into a `RecipeCommand` with the recipes of `recipes.py`, and speaks the template. Template syntax: see
`templates.py` (slot words such as `{object}`, `{who}`, `{in_where}`; verb groups such as `{v_take}`).
"""
from __future__ import annotations

from voiceplan.commands import recipes
from voiceplan.commands.recipe_command import RecipeCommand
from voiceplan.commands.registry import Sample, TaskContext, task
from voiceplan.language.vocabulary import vocabulary
from voiceplan.plans.schema import OPERATOR

TEMPLATES: dict[str, dict[str, list[str]]] = {
    "find_people": {
        "name_at": ["tell me the name of the person at the {where}",
                    "{v_go} the {where} and tell me the name of the person there",
                    "{v_find} the person at the {where} and tell me their name"],
        "name_desc": ["tell me the name of {who} {in_where}",
                      "{v_find} {who} {in_where} and tell me their name"],
        "attribute_at": ["tell me the {attribute} of the person at the {where}",
                         "{v_go} the {where} and tell me the {attribute} of the person there"],
        "gender_at": ["tell me if the person at the {where} is a man or a woman"],
        "pose_named": ["tell me the pose of {who} {in_where}",
                       "{v_find} {who} {in_where} and tell me if {subj_is} sitting, standing or lying"],
        "count": ["{v_count} {group} are in the {room}",
                  "{v_go_room} the {room} and {v_count} {group} are there"],
        "count_are": ["{v_count} people in the {room} are {predicate}"],   # the official word order
        "locate": ["{v_find} {who} {in_where}",
                   "{v_go} the {where} and {v_find} {who}"],
        # the official "$talk to $whowhere" / "$findp in the room and $talk": tell something or answer
        "talk": ["{v_tell} {topic} to {who} {in_where}",
                 "{v_find} {who} {in_where} and {v_tell} {topic}",
                 "{v_go} the {where}, {v_find} {who}, and {v_tell} {topic}"],
        "someone": ["{v_find} someone {in_where} and {v_tell} {topic}",     # Category I "$vbfind someone"
                    "{v_go} the {where}, {v_find} someone, and {v_tell} {topic}"],
        "answer": ["{v_answer} a {w_question_nouns} to {who} {in_where}",
                   "{v_find} {who} {in_where} and {v_answer} a {w_question_nouns}",
                   "{v_go} the {where}, {v_find} {who}, and {v_answer} a {w_question_nouns}"],
    },
    "find_objects": {
        "find_room": ["{v_find} {object} in the {room}",
                      "{v_go_room} the {room} and {v_find} {object}"],
        "find_at": ["{v_find} {object} on the {source}"],
        "count_at": ["{v_count} {objects} there are on the {source}",
                     "{v_go} the {source} and {v_count} {objects} there are"],
        "count_room": ["{v_count} {objects} there are in the {room}"],
        "superlative_at": ["tell me which is the {superlative} {object} on the {source}",
                           "tell me what the {superlative} {object} on the {source} is",
                           "tell me what's the {superlative} {object} on the {source}",
                           "{v_find} the {superlative} {object} on the {source} and tell me what it is"],
        "superlative_room": ["tell me which is the {superlative} {object} in the {room}"],
    },
    "guide": {
        "named": ["{v_guide} {who} from the {where} to the {destination}",
                  "{v_meet} {who} {in_where} and {v_guide} {pron} to the {destination}",
                  "{v_go} the {where}, {v_find} {who}, and {v_guide} {pron} to the {destination}"],
        "described": ["{v_guide} {who} {in_where} to the {destination}",
                      "{v_find} {who} {in_where} and {v_guide} {pron} to the {destination}"],
    },
    "follow": {
        "to": ["{v_follow} {who} from the {where} to the {destination}",
               "{v_meet} {who} {in_where} and {v_follow} {pron} to the {destination}"],
        "open": ["{v_meet} {who} {in_where} and {v_follow} {pron}",
                 "{v_find} {who} {in_where} and {v_follow} {pron}",
                 "{v_follow} {who} {in_where}"],
        "me": ["{v_follow} me to the {destination}"],
    },
    "follow_out_and_back": {
        "to_me": ["{v_follow} {who} from the {where} to the {destination} and {v_come_back} to me",
                  "{v_meet} {who} {in_where}, {v_follow} {pron} to the {destination}, then {v_come_back} to me",
                  "{v_find} {who} {in_where}, {v_follow} {pron} to the {destination}, and {v_come_back} to me"],
        "to_place": ["{v_follow} {who} from the {where} to the {destination} and {v_come_back} to the {back}",
                     "{v_meet} {who} {in_where}, {v_follow} {pron} to the {destination}, "
                     "and {v_come_back} to the {back}"],
    },
    "incomplete": {
        "to_me": ["{w_bring_me} {object}",
                  "{v_take} {object} and {v_bring} it to me"],
        "to_place": ["{v_take} {object} and {v_place} it on the {destination}",
                     "{v_place} {object} on the {destination}",
                     "{v_carry} {object} to the {destination}"],
        "find": ["{v_find} {object}"],
        "something": ["{w_bring_me} something from the {source}",
                      "{v_take} an object from the {source} and {v_bring} it to me"],
        "to_person": ["{v_take} {object} and {v_bring} it to {who} {in_where}"],
    },
    "deliver": {
        "place": ["{v_take} {object} from the {source} and {v_place} it on the {destination}",
                  "{v_place} {object} from the {source} on the {destination}",
                  "{v_go} the {source}, {v_take} {object}, and {v_place} it on the {destination}",
                  "{v_carry} {object} from the {source} to the {destination}"],
        "me": ["{w_bring_me} {object} from the {source}",
               "{v_take} {object} from the {source} and {v_bring} it to me",
               "{v_go} the {source}, {v_take} {object}, and {v_bring} it to me"],
        "person": ["{v_bring} {object} from the {source} to {who} {in_where}",
                   "{v_take} {object} from the {source} and {v_bring} it to {who} {in_where}",
                   "{v_bring} to {who} {in_where} {object} from the {source}"],   # GPSRCmdGen Category I
    },
    "complex_manipulation": {
        "superlative_place": ["{v_take} the {superlative} {object} from the {source} "
                              "and {v_place} it on the {destination}"],
        "superlative_me": ["{w_bring_me} the {superlative} {object} from the {source}",
                           "{v_take} the {superlative} {object} from the {source} and {v_bring} it to me"],
        "superlative_room": ["{w_bring_me} the {superlative} {object} from the {room}"],
        "two_objects": ["{v_take} {object} and {object2} from the {source} and {v_place} them on the {destination}",
                        "{v_place} {object} and {object2} from the {source} on the {destination}"],
        "place_then_bring": ["{v_take} {object} from the {source}, {v_place} it on the {destination}, "
                             "and {w_bring_me} {object2} from the {source2}"],
    },
    "party_host": {
        "serve": ["{v_serve} {object} from the {source} to {who} {in_where}",
                  "{v_offer} {object} from the {source} to {who} {in_where}"],
        "offer": ["{v_offer} {thing} to {who} {in_where}",
                  "{v_find} {who} {in_where} and {v_offer} {pron} {thing}"],
        "introduce": ["{v_introduce} {who} {in_where} to {who2} {in_where2}",
                      "{v_meet} {who} {in_where} and {v_introduce} {pron} to {who2} {in_where2}",
                      "{v_meet} {who} {in_where}, {v_guide} {pron} to the {where2}, "
                      "and {v_introduce} {pron} to {who2}"],
        "introduce_self": ["{v_introduce} yourself to {who} {in_where}",
                           "{v_go} the {where}, {v_find} {who}, and {v_introduce} yourself"],
        "welcome": ["{v_greet} {who} {in_where} and {v_guide} {pron} to the {destination}"],
    },
}


@task("gpsr", "find_people")
def find_people(ctx: TaskContext) -> Sample:
    d = RecipeCommand(ctx, "find_people", TEMPLATES)
    v = d.variant
    if v in ("name_at", "name_desc"):
        person, var, _ = d.meet("at" if v == "name_at" else "desc", "room", named=True)
        recipes.describe_and_tell(d, person, var, "name")
        d.slots["attribute"] = "name"
    elif v in ("attribute_at", "gender_at"):
        attribute = d.rng.choice(["pose", "gender"]) if v == "attribute_at" else "gender"
        person, var, _ = d.meet("at")
        d.set("attribute", attribute)
        recipes.describe_and_tell(d, person, var, attribute)
    elif v == "pose_named":
        person, var, _ = d.meet("name")
        d.slots["attribute"] = "pose"
        recipes.describe_and_tell(d, person, var, "pose")
    elif v in ("count", "count_are"):
        recipes.count_people(d, desc_share=1.0 if v == "count_are" else 0.8)
    elif v in ("talk", "someone"):  # someone: the only person at a location
        person, var, _ = d.meet("at" if v == "someone" else d.rng.choice(["name", "desc"]))
        recipes.tell_person_topic(d, person, var, d.topic())
    elif v == "answer":
        person, var, _ = d.meet(d.rng.choice(["name", "desc"]))
        recipes.answer(d, person, var)
    else:  # locate
        person, _, _ = d.meet(d.rng.choice(["name", "desc"]))
        recipes.found(d, person)
    return d.finish()


@task("gpsr", "find_objects")
def find_objects(ctx: TaskContext) -> Sample:
    d = RecipeCommand(ctx, "find_objects", TEMPLATES)
    v = d.variant
    if v in ("find_room", "find_at"):
        recipes.find_object_in(d, room_scope=v == "find_room")
    elif v in ("count_at", "count_room"):
        recipes.count_objects(d, room_scope=v == "count_room")
    else:
        var, target_id, _ = recipes.fetch_superlative(d, room_scope=v == "superlative_room",
                                                 any_object=d.rng.random() < 0.25)
        d.tell_operator_var(var, {"object": target_id})
    return d.finish()


@task("gpsr", "guide")
def guide(ctx: TaskContext) -> Sample:
    d = RecipeCommand(ctx, "guide", TEMPLATES)
    person, var, where = d.meet("name" if d.variant == "named" else "desc")
    recipes.guide_to(d, person, var, d.destination_away_from(where))
    return d.finish()


@task("gpsr", "follow")
def follow(ctx: TaskContext) -> Sample:
    d = RecipeCommand(ctx, "follow", TEMPLATES)
    if d.variant == "me":
        destination = d.destination_away_from(d.arena.start)
        d.slots["person"] = OPERATOR
        recipes.follow_operator(d, destination)
        return d.finish()
    person, var, where = d.meet(d.rng.choice(["name", "name", "desc"]))
    recipes.follow(d, person, var, d.destination_away_from(where) if d.variant == "to" else None)
    return d.finish()


@task("gpsr", "follow_out_and_back")
def follow_out_and_back(ctx: TaskContext) -> Sample:
    d = RecipeCommand(ctx, "follow_out_and_back", TEMPLATES)
    person, var, where = d.meet(d.rng.choice(["name", "name", "desc"]))
    destination = d.destination_away_from(where, also=[d.arena.start])
    recipes.follow(d, person, var, destination)
    if d.variant == "to_me":
        recipes.come_back_to_operator(d)
    else:
        recipes.go_and_stay(d, "back", d.destination(exclude=[destination, d.room_of(destination)]))
    return d.finish()


@task("gpsr", "incomplete")
def incomplete(ctx: TaskContext) -> Sample:
    d = RecipeCommand(ctx, "incomplete", TEMPLATES)
    if d.variant == "something":
        spec = d.object_spec()
        source = d.source_for(spec)
        d.put(spec, source)
        d.set("source", source)
        d.slots["object"] = "object"
        var = d.fetch(source, "object")
        d.deliver_to_operator(var, "object")
        return d.finish()
    spec, ref, phrase = recipes.sample_object_ref(d, d.rng.choice(["name", "category", "category"]))
    d.set("object", ref, phrase)
    source = recipes.nearest_source(d, ref, spec)  # not said: the plan reads it off the map
    if d.variant == "find":
        d.find_object(source, ref)
        recipes.found_object(d, ref)
        return d.finish()
    var = d.fetch(source, ref)
    if d.variant == "to_me":
        d.deliver_to_operator(var, ref)
    elif d.variant == "to_place":
        destination = d.placement_without(ref)
        d.set("destination", destination)
        d.place_on(var, destination, ref)
    else:
        d.give_to_someone(var, ref, "name")
    return d.finish()


@task("gpsr", "deliver")
def deliver(ctx: TaskContext) -> Sample:
    d = RecipeCommand(ctx, "deliver", TEMPLATES)
    var, ref = recipes.fetch_named(d, d.rng.choice(["name", "name", "name", "category"]))
    if d.variant == "place":
        d.place_elsewhere(var, ref, exclude=[d.slots["source"]])
    elif d.variant == "me":
        d.deliver_to_operator(var, ref)
    else:
        d.give_to_someone(var, ref, d.rng.choice(["name", "name", "desc"]))
    return d.finish()


@task("gpsr", "complex_manipulation")
def complex_manipulation(ctx: TaskContext) -> Sample:
    d = RecipeCommand(ctx, "complex_manipulation", TEMPLATES)
    v = d.variant
    if v.startswith("superlative"):
        var, _, target = recipes.fetch_superlative(d, room_scope=v == "superlative_room",
                                              any_object=d.rng.random() < 0.25)
        recipes.pick_and_deliver(d, var, target, to_placement=v == "superlative_place")
        return d.finish()
    if v == "two_objects":
        recipes.move_two(d)
        return d.finish()
    # place_then_bring
    var, first = recipes.fetch_named(d)  # by name: the reference is the object's name
    d.place_elsewhere(var, first, exclude=[d.slots["source"]])
    source2, second = recipes.place_named(d, d.object_spec(exclude=[first]), "name",
                                     exclude_sources=[d.slots["destination"]], suffix="2")
    d.deliver_to_operator(d.fetch(source2, second), second)
    return d.finish()


@task("gpsr", "party_host")
def party_host(ctx: TaskContext) -> Sample:
    d = RecipeCommand(ctx, "party_host", TEMPLATES)
    v = d.variant
    dialogue = vocabulary()["dialogue"]
    if v == "serve":
        var, ref = recipes.fetch_party_object(d)
        d.give_to_someone(var, ref, d.rng.choice(["name", "desc"]))
    elif v == "offer":
        text = recipes.offer_text(d)
        person, pvar, _ = d.meet(d.rng.choice(["name", "desc"]))
        recipes.tell_person_topic(d, person, pvar, text)
    elif v == "introduce":
        first, var1, where1 = d.meet("name", "location" if d.rng.random() < 0.5 else "room")
        person2, where2, ref2, _ = d.target_person("name", "room", exclude_rooms=[d.room_of(where1)], suffix="2")
        recipes.guide_to(d, first, var1, where2)
        var2 = d.find_person(where2, person2, ref2)
        text = dialogue["introduce"].format(name=first.name)
        recipes.tell_person_topic(d, person2, var2, text)
    elif v == "introduce_self":
        person, pvar, _ = d.meet(d.rng.choice(["name", "desc"]))
        recipes.tell_person_topic(d, person, pvar, dialogue["introduce_yourself"])
    else:  # welcome
        person, pvar, where = d.meet(d.rng.choice(["name", "desc"]))
        recipes.greet(d, person, pvar)
        recipes.guide_to(d, person, pvar, d.destination_away_from(where))
    return d.finish()
