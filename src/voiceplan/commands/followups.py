"""The follow-ups of gpsr2024 commands: what the robot does with a person or object once found
("... and guide them to the kitchen", "... and bring it to me"): words, plan steps, goals, frame slot.
"""
from __future__ import annotations

from dataclasses import dataclass
from typing import Any

from voiceplan.commands.objects import ObjRef, object_matches
from voiceplan.commands.people import who_phrase
from voiceplan.commands.scene import Scene
from voiceplan.commands.templates import render
from voiceplan.language.vocabulary import vocabulary
from voiceplan.plans.schema import OPERATOR, Action
from voiceplan.plans.steps import a, deliver_to_operator, go, say_to
from voiceplan.world.goals import Answered, Followed, Goal, Guided, Holding, ObjectAt, Told
from voiceplan.world.state import Person


@dataclass
class Followup:
    """The part of a command after a person or object was found: words, plan steps, goals, frame slot."""

    phrase: str
    steps: list[Action]
    goals: list[Goal]
    frame: dict[str, Any]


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
    who, person, steps, person_var = scene.meet_who(room, ("name", "gesture", "pose", "clothing"))
    return Followup(render(rng, template, who=who_phrase(rng, who, scene.place_phrase(room))),
                    steps + [a("give", object=obj_var, person=person_var)],
                    [Holding(person=person.id, object=ref.ref)],
                    {"action": "deliver", "room": room, "person": who.frame()})


def template_count() -> int:
    """Number of follow-up templates (added to the task templates in gpsr2024.template_count)."""
    return sum(map(len, PERSON_FOLLOWUPS.values())) + sum(map(len, OBJECT_FOLLOWUPS.values()))


__all__ = ["OBJECT_FOLLOWUPS", "PERSON_FOLLOWUPS", "Followup", "object_followup", "person_followup",
           "template_count"]
