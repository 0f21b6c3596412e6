"""The plan schema, written once: every other representation (JSON schema, grammar) derives from it.

Field names mirror the executor's ROS action message so a plan can be sent to the robot unchanged.
"""
from __future__ import annotations

import json
from typing import Any, Literal, get_args

from pydantic import BaseModel, ConfigDict, Field

ActionName = Literal[
    "move_to", "find_object", "pick", "place", "give", "find_person", "follow", "guide", "say",
    "answer_question", "ask", "count", "describe", "open", "close", "toggle", "heat", "cool", "clean",
]
ACTION_NAMES: tuple[str, ...] = get_args(ActionName)

# Message fields in the executor's order; serialisation keeps this order so plans are byte-stable.
FIELDS: tuple[str, ...] = (
    "source", "destination", "object", "object_info", "person", "person_info", "text", "output",
)

OPERATOR = "operator"

# action -> (required fields, optional fields), as docs/actions.md lists them; any other field must be absent.
# The executor checks plans against it and the decoding grammar is built from it.
FIELD_RULES: dict[str, tuple[frozenset[str], frozenset[str]]] = {
    name: (frozenset(req), frozenset(opt)) for name, req, opt in (
        ("move_to", {"destination"}, set()),
        ("find_object", {"object"}, {"object_info", "output"}),
        ("pick", {"object"}, set()),
        ("place", {"destination"}, {"object"}),
        ("give", {"person"}, {"object"}),
        ("find_person", set(), {"person", "person_info", "output"}),
        ("follow", {"person"}, {"destination"}),
        ("guide", {"person", "destination"}, set()),
        ("say", {"text"}, {"person"}),
        ("answer_question", set(), {"person"}),
        ("ask", {"person", "text"}, {"output"}),
        ("count", {"output"}, {"object", "object_info", "person", "person_info"}),
        ("describe", set(), {"object", "object_info", "person", "person_info", "output"}),
        ("open", {"destination"}, set()),
        ("close", {"destination"}, set()),
        ("toggle", {"object"}, set()),
        ("heat", {"object"}, set()),
        ("cool", {"object"}, set()),
        ("clean", {"object"}, set()),
    )
}
# these take exactly one of object / person (object_info goes with object, person_info with person)
EITHER_OBJECT_OR_PERSON = frozenset({"count", "describe"})


class Action(BaseModel):
    """One executor action; unset fields are omitted when serialised."""

    model_config = ConfigDict(extra="forbid", frozen=True)

    action: ActionName
    source: str | None = None
    destination: str | None = None
    object: str | None = None
    object_info: str | None = None
    person: str | None = None
    person_info: str | None = None
    text: str | None = None
    output: str | None = None

    def to_dict(self) -> dict[str, str]:
        """Compact dict: `action` first, then the set fields in message order."""
        return self.model_dump(exclude_none=True)


class Plan(BaseModel):
    """A plan; `actions == []` is the "please repeat" answer to a command that cannot be understood."""

    model_config = ConfigDict(extra="forbid")

    actions: list[Action] = Field(default_factory=list)

    def to_dict(self) -> dict[str, Any]:
        return {"actions": [a.to_dict() for a in self.actions]}

    def to_json(self) -> str:
        return json.dumps(self.to_dict(), ensure_ascii=False)

    @property
    def is_empty(self) -> bool:
        return not self.actions


def actions(*steps: dict[str, str]) -> Plan:
    """Build a plan from plain dicts (convenience for generators and tests)."""
    return Plan(actions=[Action(**s) for s in steps])


def plan_json_schema(
    locations: list[str] | None = None,
    objects: list[str] | None = None,
) -> dict[str, Any]:
    """JSON schema of a plan, derived from the pydantic model.

    With `locations`, `source`/`destination` are narrowed to those names (plus `operator`); this is
    what grammar-constrained decoding uses so that only known places can be generated. `objects` is
    accepted for symmetry but not enforced: variables bound by `output` are legal object references.
    """
    schema = Plan.model_json_schema()
    action_schema = schema["$defs"]["Action"]
    action_schema["additionalProperties"] = False
    for name, prop in action_schema["properties"].items():
        if "anyOf" in prop:  # Optional[str] -> plain string; absence already means "unset"
            prop.pop("anyOf")
            prop.pop("default", None)
            prop["type"] = "string"
    if locations is not None:
        allowed = sorted(set(locations) | {OPERATOR})
        for key in ("source", "destination"):
            action_schema["properties"][key] = {"type": "string", "enum": allowed, "title": key.title()}
    schema["additionalProperties"] = False
    return schema
