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
    var = vars_.new("obj")
    return [a("move_to", destination=location),
            a("find_object", object=obj, object_info=info, output=var),
            a("pick", object=var)], var


def deliver_to_operator(var: str) -> list[Action]:
    return [a("move_to", destination=OPERATOR), a("give", object=var, person=OPERATOR)]


def find_person(vars_: Vars, where: str, person: str = "person", info: str | None = None) -> tuple[list[Action], str]:
    """Go to a room or location and find a person there (by name, or `person` plus a description)."""
    var = vars_.new("person")
    return [a("move_to", destination=where),
            a("find_person", person=person, person_info=info, output=var)], var


def tell_operator(text: str) -> list[Action]:
    return [a("move_to", destination=OPERATOR), a("say", text=text, person=OPERATOR)]
