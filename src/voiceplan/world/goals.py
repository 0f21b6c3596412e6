"""Goal conditions: what a command asks for, checked on the simulator's final state and facts.

Goals are data (a discriminated union on `pred`) so datasets carry them and any evaluator can read them.
See docs/actions.md for what each predicate means.
"""
from __future__ import annotations

from typing import Annotated, Any, Literal, Union

from pydantic import BaseModel, ConfigDict, Field, TypeAdapter


class _Goal(BaseModel):
    model_config = ConfigDict(extra="forbid", frozen=True)


class RobotAt(_Goal):
    pred: Literal["robot_at"] = "robot_at"
    location: str


class ObjectAt(_Goal):
    pred: Literal["object_at"] = "object_at"
    object: str
    location: str
    count: int = 1


class Holding(_Goal):
    pred: Literal["holding"] = "holding"
    person: str
    object: str


class PersonAt(_Goal):
    pred: Literal["person_at"] = "person_at"
    person: str
    location: str


class FoundPerson(_Goal):
    pred: Literal["found_person"] = "found_person"
    person: str


class FoundObject(_Goal):
    pred: Literal["found_object"] = "found_object"
    object: str


class Followed(_Goal):
    pred: Literal["followed"] = "followed"
    person: str
    location: str | None = None


class Guided(_Goal):
    pred: Literal["guided"] = "guided"
    person: str
    location: str


class Told(_Goal):
    pred: Literal["told"] = "told"
    person: str
    text: str | None = None
    about: dict[str, Any] | None = None


class Answered(_Goal):
    pred: Literal["answered"] = "answered"
    person: str


class IsOpen(_Goal):
    pred: Literal["is_open"] = "is_open"
    location: str


class IsClosed(_Goal):
    pred: Literal["is_closed"] = "is_closed"
    location: str


class IsOn(_Goal):
    pred: Literal["is_on"] = "is_on"
    object: str


class Heated(_Goal):
    pred: Literal["heated"] = "heated"
    object: str


class Cooled(_Goal):
    pred: Literal["cooled"] = "cooled"
    object: str


class Cleaned(_Goal):
    pred: Literal["cleaned"] = "cleaned"
    object: str


Goal = Annotated[
    Union[RobotAt, ObjectAt, Holding, PersonAt, FoundPerson, FoundObject, Followed, Guided, Told,
          Answered, IsOpen, IsClosed, IsOn, Heated, Cooled, Cleaned],
    Field(discriminator="pred"),
]
GOALS = TypeAdapter(list[Goal])
