"""The older GPSR command family: our own templates for its 9 task kinds, with ground truth.

Each task kind draws one of its template variants (a variant is one plan shape), builds the world and
plan with the recipes of `legacy_common`, and speaks the template. Template fields: see
`legacy_common` (slot words such as `{object}`, `{who}`, `{in_where}`; verb groups such as `{take}`).
"""
from __future__ import annotations

from voiceplan.commands import legacy_common as lc
from voiceplan.commands.registry import Sample, TaskContext, task
from voiceplan.language.vocabulary import vocabulary
from voiceplan.plans.schema import OPERATOR

TEMPLATES: dict[str, dict[str, list[str]]] = {
    "find_people": {
        "name_at": ["tell me the name of the person at the {where}",
                    "{go} the {where} and tell me the name of the person there",
                    "{find} the person at the {where} and tell me their name"],
        "name_desc": ["tell me the name of {who} {in_where}",
                      "{find} {who} {in_where} and tell me their name"],
        "attribute_at": ["tell me the {attribute} of the person at the {where}",
                         "{go} the {where} and tell me the {attribute} of the person there"],
        "gender_at": ["tell me if the person at the {where} is a man or a woman"],
        "pose_named": ["tell me the pose of {who} {in_where}",
                       "{find} {who} {in_where} and tell me if {subj_is} sitting, standing or lying"],
        "count": ["{count} {group} are in the {room}",
                  "{go} the {room} and {count} {group} are there"],
        "locate": ["{find} {who} {in_where}",
                   "{go} the {where} and {find} {who}"],
    },
    "find_objects": {
        "find_room": ["{find} {object} in the {room}",
                      "{go} the {room} and {find} {object}"],
        "find_at": ["{find} {object} on the {source}"],
        "count_at": ["{count} {objects} there are on the {source}",
                     "{go} the {source} and {count} {objects} there are"],
        "count_room": ["{count} {objects} there are in the {room}"],
        "superlative_at": ["tell me which is the {superlative} {object} on the {source}",
                           "tell me what the {superlative} {object} on the {source} is",
                           "{find} the {superlative} {object} on the {source} and tell me what it is"],
        "superlative_room": ["tell me which is the {superlative} {object} in the {room}"],
    },
    "guide": {
        "named": ["{guide} {who} from the {where} to the {destination}",
                  "{meet} {who} {in_where} and {guide} {pron} to the {destination}",
                  "{go} the {where}, {find} {who}, and {guide} {pron} to the {destination}"],
        "described": ["{guide} {who} {in_where} to the {destination}",
                      "{find} {who} {in_where} and {guide} {pron} to the {destination}"],
    },
    "follow": {
        "to": ["{follow} {who} from the {where} to the {destination}",
               "{meet} {who} {in_where} and {follow} {pron} to the {destination}"],
        "open": ["{meet} {who} {in_where} and {follow} {pron}",
                 "{find} {who} {in_where} and {follow} {pron}",
                 "{follow} {who} {in_where}"],
        "me": ["{follow} me to the {destination}"],
    },
    "follow_out_and_back": {
        "to_me": ["{follow} {who} from the {where} to the {destination} and {come_back} to me",
                  "{meet} {who} {in_where}, {follow} {pron} to the {destination}, then {come_back} to me",
                  "{find} {who} {in_where}, {follow} {pron} to the {destination}, and {come_back} to me"],
        "to_place": ["{follow} {who} from the {where} to the {destination} and {come_back} to the {back}",
                     "{meet} {who} {in_where}, {follow} {pron} to the {destination}, and {come_back} to the {back}"],
    },
    "incomplete": {
        "to_me": ["{bring_me} {object}",
                  "{take} {object} and {bring} it to me"],
        "to_place": ["{take} {object} and {place} it on the {destination}",
                     "{place} {object} on the {destination}"],
        "find": ["{find} {object}"],
        "something": ["{bring_me} something from the {source}",
                      "{take} an object from the {source} and {bring} it to me"],
        "to_person": ["{take} {object} and {bring} it to {who} {in_where}"],
    },
    "deliver": {
        "place": ["{take} {object} from the {source} and {place} it on the {destination}",
                  "{place} {object} from the {source} on the {destination}",
                  "{go} the {source}, {take} {object}, and {place} it on the {destination}"],
        "me": ["{bring_me} {object} from the {source}",
               "{take} {object} from the {source} and {bring} it to me",
               "{go} the {source}, {take} {object}, and {bring} it to me"],
        "person": ["{bring} {object} from the {source} to {who} {in_where}",
                   "{take} {object} from the {source} and {bring} it to {who} {in_where}"],
    },
    "complex_manipulation": {
        "superlative_place": ["{take} the {superlative} {object} from the {source} "
                              "and {place} it on the {destination}"],
        "superlative_me": ["{bring_me} the {superlative} {object} from the {source}",
                           "{take} the {superlative} {object} from the {source} and {bring} it to me"],
        "superlative_room": ["{bring_me} the {superlative} {object} from the {room}"],
        "two_objects": ["{take} {object} and {object2} from the {source} and {place} them on the {destination}",
                        "{place} {object} and {object2} from the {source} on the {destination}"],
        "place_then_bring": ["{take} {object} from the {source}, {place} it on the {destination}, "
                             "and {bring_me} {object2} from the {source2}"],
    },
    "party_host": {
        "serve": ["{serve} {object} from the {source} to {who} {in_where}",
                  "{offer} {object} from the {source} to {who} {in_where}"],
        "offer": ["{offer} {thing} to {who} {in_where}",
                  "{find} {who} {in_where} and {offer} {pron} {thing}"],
        "introduce": ["{introduce} {who} {in_where} to {who2} {in_where2}",
                      "{meet} {who} {in_where}, {guide} {pron} to the {where2}, and {introduce} {pron} to {who2}"],
        "introduce_self": ["{introduce} yourself to {who} {in_where}",
                           "{go} the {where}, {find} {who}, and {introduce} yourself"],
        "welcome": ["{greet} {who} {in_where} and {guide} {pron} to the {destination}"],
    },
}


@task("gpsr", "find_people")
def find_people(ctx: TaskContext) -> Sample:
    d = lc.Draft(ctx, "find_people", TEMPLATES)
    v = d.variant
    if v in ("name_at", "name_desc"):
        person, var, _ = d.meet("at" if v == "name_at" else "desc", "room", named=True)
        lc.describe_and_tell(d, person, var, "name")
        d.slots["attribute"] = "name"
    elif v in ("attribute_at", "gender_at"):
        attribute = d.rng.choice(["pose", "gender"]) if v == "attribute_at" else "gender"
        person, var, _ = d.meet("at")
        d.set("attribute", attribute)
        lc.describe_and_tell(d, person, var, attribute)
    elif v == "pose_named":
        person, var, _ = d.meet("name")
        d.slots["attribute"] = "pose"
        lc.describe_and_tell(d, person, var, "pose")
    elif v == "count":
        lc.count_people(d)
    else:  # locate
        person, _, _ = d.meet(d.rng.choice(["name", "desc"]))
        lc.found(d, person)
    return d.finish()


@task("gpsr", "find_objects")
def find_objects(ctx: TaskContext) -> Sample:
    d = lc.Draft(ctx, "find_objects", TEMPLATES)
    v = d.variant
    if v in ("find_room", "find_at"):
        lc.find_object_in(d, room_scope=v == "find_room")
    elif v in ("count_at", "count_room"):
        lc.count_objects(d, room_scope=v == "count_room")
    else:
        var, target_id, _ = lc.fetch_superlative(d, room_scope=v == "superlative_room",
                                                 any_object=d.rng.random() < 0.25)
        d.tell_operator_var(var, {"object": target_id})
    return d.finish()


@task("gpsr", "guide")
def guide(ctx: TaskContext) -> Sample:
    d = lc.Draft(ctx, "guide", TEMPLATES)
    person, var, where = d.meet("name" if d.variant == "named" else "desc")
    lc.guide_to(d, person, var, d.destination_away_from(where))
    return d.finish()


@task("gpsr", "follow")
def follow(ctx: TaskContext) -> Sample:
    d = lc.Draft(ctx, "follow", TEMPLATES)
    if d.variant == "me":
        destination = d.destination_away_from(d.arena.start)
        d.slots["person"] = OPERATOR
        lc.follow_operator(d, destination)
        return d.finish()
    person, var, where = d.meet(d.rng.choice(["name", "name", "desc"]))
    lc.follow(d, person, var, d.destination_away_from(where) if d.variant == "to" else None)
    return d.finish()


@task("gpsr", "follow_out_and_back")
def follow_out_and_back(ctx: TaskContext) -> Sample:
    d = lc.Draft(ctx, "follow_out_and_back", TEMPLATES)
    person, var, where = d.meet(d.rng.choice(["name", "name", "desc"]))
    destination = d.destination_away_from(where, also=[d.arena.start])
    lc.follow(d, person, var, destination)
    if d.variant == "to_me":
        lc.come_back_to_operator(d)
    else:
        lc.go_and_stay(d, "back", d.destination(exclude=[destination, d.room_of(destination)]))
    return d.finish()


@task("gpsr", "incomplete")
def incomplete(ctx: TaskContext) -> Sample:
    d = lc.Draft(ctx, "incomplete", TEMPLATES)
    if d.variant == "something":
        spec = d.object_spec()
        source = d.source_for(spec)
        d.put(spec, source)
        d.set("source", source)
        d.slots["object"] = "object"
        var = d.fetch(source, "object")
        d.deliver_to_operator(var, "object")
        return d.finish()
    spec, ref, phrase = lc.sample_object_ref(d, d.rng.choice(["name", "category", "category"]))
    d.set("object", ref, phrase)
    source = lc.nearest_source(d, ref, spec)  # not said: the plan reads it off the map
    if d.variant == "find":
        d.find_object(source, ref)
        lc.found_object(d, ref)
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
    d = lc.Draft(ctx, "deliver", TEMPLATES)
    var, ref = lc.fetch_named(d, d.rng.choice(["name", "name", "name", "category"]))
    if d.variant == "place":
        d.place_elsewhere(var, ref, exclude=[d.slots["source"]])
    elif d.variant == "me":
        d.deliver_to_operator(var, ref)
    else:
        d.give_to_someone(var, ref, d.rng.choice(["name", "name", "desc"]))
    return d.finish()


@task("gpsr", "complex_manipulation")
def complex_manipulation(ctx: TaskContext) -> Sample:
    d = lc.Draft(ctx, "complex_manipulation", TEMPLATES)
    v = d.variant
    if v.startswith("superlative"):
        var, _, target = lc.fetch_superlative(d, room_scope=v == "superlative_room",
                                              any_object=d.rng.random() < 0.25)
        lc.pick_and_deliver(d, var, target, to_placement=v == "superlative_place")
        return d.finish()
    if v == "two_objects":
        lc.move_two(d)
        return d.finish()
    # place_then_bring
    var, first = lc.fetch_named(d)  # by name: the reference is the object's name
    d.place_elsewhere(var, first, exclude=[d.slots["source"]])
    source2, second = lc.place_named(d, d.object_spec(exclude=[first]), "name",
                                     exclude_sources=[d.slots["destination"]], suffix="2")
    d.deliver_to_operator(d.fetch(source2, second), second)
    return d.finish()


@task("gpsr", "party_host")
def party_host(ctx: TaskContext) -> Sample:
    d = lc.Draft(ctx, "party_host", TEMPLATES)
    v = d.variant
    dialogue = vocabulary()["dialogue"]
    if v == "serve":
        var, ref = lc.fetch_party_object(d)
        d.give_to_someone(var, ref, d.rng.choice(["name", "desc"]))
    elif v == "offer":
        text = lc.offer_text(d)
        person, pvar, _ = d.meet(d.rng.choice(["name", "desc"]))
        lc.tell_person_topic(d, person, pvar, text)
    elif v == "introduce":
        first, var1, where1 = d.meet("name", "location" if d.rng.random() < 0.5 else "room")
        person2, where2, ref2, _ = d.target_person("name", "room", exclude_rooms=[d.room_of(where1)], suffix="2")
        lc.guide_to(d, first, var1, where2)
        var2 = d.find_person(where2, person2, ref2)
        text = dialogue["introduce"].format(name=first.name)
        lc.tell_person_topic(d, person2, var2, text)
    elif v == "introduce_self":
        person, pvar, _ = d.meet(d.rng.choice(["name", "desc"]))
        lc.tell_person_topic(d, person, pvar, dialogue["introduce_yourself"])
    else:  # welcome
        person, pvar, where = d.meet(d.rng.choice(["name", "desc"]))
        lc.greet(d, person, pvar)
        lc.guide_to(d, person, pvar, d.destination_away_from(where))
    return d.finish()
