"""Plan fragments every command family reuses, so all ground truth follows one convention.

Conventions (docs/actions.md, "Plan conventions"): an object is found before it is handled and is then
referred to by the variable `objN`; people are found into `personN`, counts into `countN`, other
information into `infoN`, numbered in order of binding within a plan.
"""
from __future__ import annotations

from voiceplan.plans.schema import OPERATOR, Action


class Vars:
    """Hands out variable names in binding order (obj1, obj2, person1, ...)."""

    def __init__(self) -> None:
        self._counts: dict[str, int] = {}

    def new(self, kind: str) -> str:
        self._counts[kind] = self._counts.get(kind, 0) + 1
        return f"{kind}{self._counts[kind]}"


def a(action: str, **fields: str | None) -> Action:
    return Action(action=action, **{k: v for k, v in fields.items() if v is not None})


def go(destination: str) -> list[Action]:
    return [a("move_to", destination=destination)]


def fetch(vars_: Vars, location: str, obj: str, info: str | None = None) -> tuple[list[Action], str]:
    """Go to `location`, find `obj` there and pick it up; returns the steps and the object variable."""
    steps, var = find_object(vars_, location, obj, info)
    return steps + [a("pick", object=var)], var


def find_object(vars_: Vars, where: str, obj: str, info: str | None = None) -> tuple[list[Action], str]:
    """Go to a room or location and find `obj` there (a superlative `info` picks the extreme match)."""
    var = vars_.new("obj")
    return [a("move_to", destination=where),
            a("find_object", object=obj, object_info=info, output=var)], var


def deliver_to_operator(var: str) -> list[Action]:
    return [a("move_to", destination=OPERATOR), a("give", object=var, person=OPERATOR)]


def find_person(vars_: Vars, where: str, person: str = "person", info: str | None = None) -> tuple[list[Action], str]:
    """Go to a room or location and find a person there (by name, or `person` plus a description)."""
    var = vars_.new("person")
    return [a("move_to", destination=where),
            a("find_person", person=person, person_info=info, output=var)], var


def tell_operator(text: str) -> list[Action]:
    return [a("move_to", destination=OPERATOR), a("say", text=text, person=OPERATOR)]


def mention(var: str) -> str:
    """The `text` that tells a bound variable's value (docs/actions.md: `{var}` references)."""
    return "{" + var + "}"


def say_to(person: str, text: str) -> list[Action]:
    """Say `text` to a found person (a variable) or `operator` (the robot must already be with them)."""
    return [a("say", text=text, person=person)]


def count_at(vars_: Vars, where: str, obj: str | None = None, person: str | None = None,
             info: str | None = None) -> tuple[list[Action], str]:
    """Go to a room or location and count the objects (`obj`) or people (`person`) matching there."""
    if (obj is None) == (person is None):
        raise ValueError("count_at counts either objects or people")
    var = vars_.new("count")
    what = {"object": obj, "object_info": info} if obj is not None else {"person": person, "person_info": info}
    return [a("move_to", destination=where), a("count", **what, output=var)], var


def describe_person(vars_: Vars, person_var: str, attribute: str) -> tuple[list[Action], str]:
    """Describe one attribute (`name`, `pose`, `gesture`, ...) of a found person into `infoN`."""
    var = vars_.new("info")
    return [a("describe", person=person_var, person_info=attribute, output=var)], var
