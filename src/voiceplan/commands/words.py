"""Word forms the templates speak around arena words: articles, place phrases, pronouns."""
from __future__ import annotations

from voiceplan.arenas.model import Arena
from voiceplan.world.state import Person


def article(phrase: str) -> str:
    """The phrase with its indefinite article: `a coke`, `an apple`, `an orange t shirt`."""
    return ("an " if phrase[:1].lower() in "aeiou" else "a ") + phrase


def place_phrase(arena: Arena, where: str) -> str:
    """"in the kitchen" for a room, "at the desk" for a location."""
    return f"in the {where}" if where in arena.rooms else f"at the {where}"


def pronouns(person: Person, arena: Arena | None = None) -> dict[str, str]:
    """Template pronouns: `pron` (him/her), `poss` (his/her), `subj_is` (he is/she is).

    they/their/they are when the speaker cannot know the gender: a name the arena gives no gender.
    """
    gender = person.gender
    if person.name and arena is not None and not any(n.gender for n in arena.names if n.name == person.name):
        gender = None
    if gender == "male":
        return {"pron": "him", "poss": "his", "subj_is": "he is"}
    if gender == "female":
        return {"pron": "her", "poss": "her", "subj_is": "she is"}
    return {"pron": "them", "poss": "their", "subj_is": "they are"}


__all__ = ["article", "place_phrase", "pronouns"]
