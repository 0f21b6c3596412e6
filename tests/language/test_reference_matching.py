"""One table of reference cases that every implementation of "does this reference denote that thing"
agrees on (docs/actions.md, "Resolving references").

The generators and the rule planner share `voiceplan.language.refs`; the simulator keeps its own,
deliberately independent rules (`voiceplan.sim.refs`, more lenient). Each case is checked against all of
them, so a change to one side that the other does not follow fails here.
"""
from __future__ import annotations

from functools import lru_cache

import pytest

from voiceplan.arenas.model import load_arena
from voiceplan.arenas.model import Arena
from voiceplan.arenas.semantic_map import arena_semantic_map
from voiceplan.commands.objects import object_matches, spec_matches
from voiceplan.commands.people import Who
from voiceplan.language.refs import person_info_matches, person_matches, refers_to_object
from voiceplan.planners.rule.frame_to_plan import Knowledge
from voiceplan.planners.rule.mapview import read_map
from voiceplan.sim.refs import WorldIndex
from voiceplan.world.state import Person, WorldObject, WorldState

# (reference, object name in the gpsr2018 arena, expected)
OBJECT_CASES = [
    ("coke", "coke", True),
    ("drink", "coke", True),          # category, singular
    ("drinks", "coke", True),         # category, plural
    ("object", "coke", True),
    ("snack", "coke", False),
    ("sprite", "coke", False),
    ("drink", "chocolate drink", True),
    ("chocolate drink", "chocolate drink", True),
    ("orange", "orange juice", False),  # a word of the name is not the name
    ("orange", "orange", True),
    ("fruit", "orange", True),
    ("juice", "orange juice", False),
    ("cleaning stuff", "sponge", True),
    ("container", "basket", True),
    ("containers", "basket", True),
    ("cutlery", "cup", False),
    ("tableware", "cup", True),
]

PEOPLE = {
    "anna": Person(id="person_1", name="anna", location="bed", gender="female", pose="sitting",
                   gesture="waving", color="blue", garment="t shirt"),
    "someone": Person(id="person_2", location="bed", gender="male", pose="standing",
                      gesture="pointing to the left", color="red", garment="jacket"),
}

# (reference, person_info, person, expected)
PERSON_CASES = [
    ("person", None, "anna", True),
    ("person", None, "someone", True),
    ("anna", None, "anna", True),
    ("anna", None, "someone", False),
    ("person", "waving", "anna", True),
    ("person", "waving", "someone", False),
    ("person", "pointing to the left", "someone", True),
    ("person", "sitting", "anna", True),
    ("person", "sitting", "someone", False),
    ("person", "blue t shirt", "anna", True),
    ("person", "red t shirt", "anna", False),
    ("person", "t shirt", "anna", True),
    ("person", "jacket", "someone", True),
    ("person", "woman", "anna", True),
    ("person", "man", "anna", False),
    ("person", "girl", "anna", True),
    ("person", "man", "someone", True),
    ("anna", "waving", "anna", True),
    ("anna", "standing", "anna", False),
]


@lru_cache(maxsize=1)
def arena() -> Arena:
    return load_arena("gpsr2018")


def world_object(name: str) -> WorldObject:
    spec = next(o for o in arena().objects if o.name == name)
    return WorldObject(id=f"{name.replace(' ', '_')}_1", name=name, category=spec.category, location="desk")


def world(objects: list[WorldObject] = (), people: list[Person] = ()) -> WorldState:
    a = arena()
    return WorldState(arena=a.name, rooms=list(a.rooms), locations=a.world_locations(), objects=list(objects),
                      people=list(people), robot_location=a.start, operator_location=a.start)


@pytest.mark.parametrize("ref,name,expected", OBJECT_CASES)
def test_object_references_agree(ref: str, name: str, expected: bool) -> None:
    a = arena()
    spec = next(o for o in a.objects if o.name == name)
    obj = world_object(name)
    knowledge = Knowledge(a, read_map(arena_semantic_map(a)))
    verdicts = {
        "language": refers_to_object(ref, name, a.category(spec.category)),
        "generators (arena object)": spec_matches(a, spec, ref),
        "generators (placed object)": object_matches(a, obj, ref),
        "rule planner": knowledge.object_matches(name, ref),
        "simulator": WorldIndex(world(objects=[obj])).object_matches(obj.id, ref),
    }
    assert verdicts == dict.fromkeys(verdicts, expected)


@pytest.mark.parametrize("ref,info,who,expected", PERSON_CASES)
def test_person_references_agree(ref: str, info: str | None, who: str, expected: bool) -> None:
    person = PEOPLE[who]
    verdicts = {
        "language": person_matches(person, ref, info),
        "simulator": person.id in WorldIndex(world(people=[person])).people_matching(ref, info),
    }
    if ref == "person":
        verdicts["language (info alone)"] = person_info_matches(person, info)
    assert verdicts == dict.fromkeys(verdicts, expected)


@pytest.mark.parametrize("kind,value,who,expected", [
    ("name", "anna", "anna", True), ("name", "anna", "someone", False), ("gesture", "waving", "anna", True),
    ("gesture", "waving", "someone", False), ("pose", "standing", "someone", True),
    ("clothing", "blue t shirt", "anna", True), ("clothing", "blue t shirt", "someone", False),
    ("gender", "woman", "anna", True), ("gender", "man", "anna", False), ("any", None, "someone", True),
])
def test_person_descriptions_follow_the_shared_rule(kind: str, value: str | None, who: str,
                                                            expected: bool) -> None:
    who_ = Who(kind, value)
    person = PEOPLE[who]
    assert who_.matches(person) is expected
    assert (person.id in WorldIndex(world(people=[person])).people_matching(who_.person, who_.info)) is expected
