"""What a reference in a command denotes (docs/actions.md, "Resolving references").

One definition for the generators (whose ground truth picks the objects and people a command means) and
for the rule planner (which reads the same words back). Pure functions of the words and the thing's
attributes: no arena lookups, no world state, so both layers can call them.
"""
from __future__ import annotations

from voiceplan.arenas.model import Category
from voiceplan.world.state import Person

# docs/actions.md: the gender words a `person_info` may use.
GENDER_WORDS: dict[str, str] = {"man": "male", "boy": "male", "male": "male", "woman": "female", "girl": "female",
                                "female": "female"}


def refers_to_object(ref: str, name: str, category: Category | None) -> bool:
    """Whether `ref` denotes an object called `name` of `category`: its name, its category (plural or
    singular), or `object`. Without a known category only the name and `object` match."""
    if ref in ("object", name):
        return True
    return category is not None and ref in (category.name, category.singular)


def person_info_matches(person: Person, info: str | None) -> bool:
    """Whether a `person_info` describes `person`: a gender word, a pose, a gesture, a garment or
    "<colour> <garment>" (None describes everyone)."""
    if info is None:
        return True
    if info in GENDER_WORDS:
        return person.gender == GENDER_WORDS[info]
    return info in (person.pose, person.gesture, person.garment, f"{person.color} {person.garment}")


def person_matches(person: Person, ref: str, info: str | None = None) -> bool:
    """Whether `ref` (a name, or `person` for anyone) with `info` picks out `person`."""
    return (ref == "person" or person.name == ref) and person_info_matches(person, info)


__all__ = ["GENDER_WORDS", "person_info_matches", "person_matches", "refers_to_object"]
