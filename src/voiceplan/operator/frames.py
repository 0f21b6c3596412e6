"""What a paraphrase template is matched against: an example's meaning, as slots plus an action signature.

The generators' frames are lossy about the plan ("locate the fruits" and "tell me how many fruits" share a
frame) and differ between families in names only (`source`, `room`, `place`; 2024 nests persons and
follow-ups). A template is therefore chosen by two things that together fix the ground-truth plan:
  - the *signature*: the plan's actions without `move_to`, `(me)` marking those aimed at the operator,
    `count_people` for a count of people, and a `say` named by what it says (`greet`, `greet_by_name`,
    `report` a found value, `offer`, `introduce`, `tell` a topic), e.g. `find_object pick give(me)`;
  - the *canonical slots*: the frame flattened (below), and exactly this set must be what the template names,
    so no slot of the frame is left unsaid and none is invented.
Flattening and canonicalising:
  - a slot whose value is "operator" becomes `<slot>_me` ("come back to me"), except where the signature
    already says it (`follow(me)`, a follow-up that brings the object to the operator);
  - a 2024 `greeting` slot (the text said: "hello" or the introduce-yourself line) is dropped: the signature
    already names it (`greet` or `tell`, from the `say` step's text), so a core says the greeting in its verb;
  - a 2024 follow-up's keys join the frame (`destination`, `topic`; its `person` and `room` become `person`
    and `person_location`); its action is in the signature;
  - a person (a name, a generic "person", a 2024 descriptor dict or the older families' `person_info`) is one
    slot, `person`, whose value is a `Person`; a 2024 `name` slot is that person's name;
  - `category` is `object`; `room`/`place` is `source` when the command is about an object and
    `person_location` when it is about a person (their rendering asks the arena whether it is a room).
"""
from __future__ import annotations

from dataclasses import dataclass
from typing import Any

OPERATOR = "operator"


@dataclass(frozen=True)
class Person:
    """Who the command is about: a name, or a description (kind: gender|pose|gesture|clothing), or anyone."""

    name: str | None = None
    kind: str | None = None
    value: str | None = None


def descriptor_kind(info: str, vocab: dict[str, Any]) -> str:
    """Which kind of person descriptor `info` is (the older families keep every kind in `person_info`)."""
    if info in vocab["poses"]:
        return "pose"
    if info in vocab["gestures"]:
        return "gesture"
    if any(info in words for words in vocab["genders"].values()):
        return "gender"
    words = info.split()
    if words[-1] in vocab["garments"] or " ".join(words[-2:]) in vocab["garments"]:
        return "clothing"
    raise ValueError(f"unknown person descriptor {info!r}")


def _person(value: Any, info: str | None, vocab: dict[str, Any]) -> Person:
    if isinstance(value, dict):
        if "name" in value:
            return Person(name=value["name"])
        ((kind, val),) = value.items()
        return Person(kind=kind, value=val)
    if value not in (None, "person"):
        return Person(name=str(value))
    if not info:
        return Person()
    return Person(kind=descriptor_kind(info, vocab), value=info)


def signature(actions: list[dict[str, Any]]) -> str:
    """The plan's shape: action names without `move_to`; `(me)` on those aimed at the operator."""
    parts = []
    for step in actions:
        name = step["action"]
        if name == "move_to":
            continue
        if name == "count" and "person" in step:
            name = "count_people"
        elif name == "say":
            name = _say_kind(step["text"])
        if step.get("person") == OPERATOR and name != "count_people":
            name += "(me)"
        parts.append(name)
    return " ".join(parts)


def _say_kind(text: str) -> str:
    """What a `say` step does, from its text: the frame does not always say (greet and introduce-yourself
    share a frame)."""
    if text == "hello":
        return "greet"
    if text.startswith("hello {"):
        return "greet_by_name"
    if text.startswith("{"):
        return "report"
    if text.startswith("would you like"):
        return "offer"
    if text.startswith("this is"):
        return "introduce"
    return "tell"


def canonical_slots(frame: dict[str, Any], vocab: dict[str, Any]) -> dict[str, Any]:
    """The frame's slots under the names templates use (module docstring)."""
    slots = dict(frame["slots"])
    flat: dict[str, Any] = {}
    followup = slots.pop("followup", None) or {}
    info = slots.pop("person_info", None)
    for key, value in slots.items():
        if key == "person" and value == OPERATOR:
            continue  # "follow me": the signature's follow(me) says it
        if key == "greeting":
            continue  # "greet" or "tell" in the signature says it ("say hi to", "present yourself to")
        if value == OPERATOR:
            flat[f"{key}_me"] = "me"
        elif key in ("person", "person2"):
            flat[key] = _person(value, info if key == "person" else None, vocab)
        elif key == "name":
            flat["person"] = Person(name=value)
        elif key == "category":
            flat["object"] = value
        else:
            flat[key] = value
    if info is not None and "person" not in flat:
        flat["person"] = _person(None, info, vocab)
    for key, value in followup.items():
        if key == "action" or value == OPERATOR:
            continue  # the signature holds the action and a hand-over to the operator
        target = {"person": "person", "room": "person_location"}.get(key, key)
        if target in flat:
            raise ValueError(f"follow-up slot {key!r} collides with the frame's {target!r}")
        flat[target] = _person(value, None, vocab) if key == "person" else value
    about_object = "object" in flat
    about_person = "person" in flat or "attribute" in flat or not about_object
    for key in ("place", "room"):
        if key not in flat:
            continue
        if about_object and "source" not in flat:
            flat["source"] = flat.pop(key)
        elif about_person and "person_location" not in flat and key == "place":
            flat["person_location"] = flat.pop(key)
        elif about_person and "person_location" not in flat and "person" in flat:
            flat["person_location"] = flat.pop(key)
    return flat
