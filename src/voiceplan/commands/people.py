"""How a command singles a person out: one description type (`Who`) for every family.

A person is meant by name, by a gesture, pose, clothing or gender, or as just `person`; `Who` gives the
plan's fields (`person`, `person_info`), the attributes that make a placed person match, and the words.
Whether a description picks someone out follows `voiceplan.language.person_matches` (shared with the
rule planner).
"""
from __future__ import annotations

import random
from collections.abc import Sequence
from dataclasses import dataclass

from voiceplan.arenas.model import Arena
from voiceplan.commands.builder import WorldBuilder
from voiceplan.commands.words import article
from voiceplan.language.refs import GENDER_WORDS, person_matches
from voiceplan.language.vocabulary import vocabulary
from voiceplan.world.state import Person

_GENDER_NOUN = {"male": ("man", "men"), "female": ("woman", "women")}


@dataclass(frozen=True)
class Who:
    """How a command refers to a person: by name, gesture, pose, clothing or gender, or just `person`."""

    kind: str                      # "name" | "gesture" | "pose" | "clothing" | "gender" | "any"
    value: str | None = None       # the name, gesture, pose, "<colour> <garment>", or "man" / "woman"

    @property
    def person(self) -> str:
        """The plan's `person` field."""
        return self.value if self.kind == "name" and self.value else "person"

    @property
    def info(self) -> str | None:
        """The plan's `person_info` field."""
        return self.value if self.kind in ("gesture", "pose", "clothing", "gender") else None

    def matches(self, p: Person) -> bool:
        """Whether this description picks out `p` (`voiceplan.language.person_matches`)."""
        return person_matches(p, self.person, self.info)

    def attributes(self) -> dict[str, str]:
        """Keyword arguments for WorldBuilder.add_person that make the person match."""
        if self.kind in ("name", "gesture", "pose"):
            return {self.kind: self.value} if self.value else {}
        if self.kind == "clothing" and self.value:
            color, garment = self.value.split(" ", 1)
            return {"color": color, "garment": garment}
        if self.kind == "gender" and self.value:
            return {"gender": GENDER_WORDS[self.value]}
        return {}

    def frame(self) -> dict[str, str]:
        return {self.kind: self.value} if self.value else {}

    @property
    def phrase(self) -> str:
        """The GPSR/EGPSR singular noun phrase: "the person waving", "the sitting person", "the man"."""
        if self.kind == "pose":
            return f"the {self.value} person"
        if self.kind == "clothing":
            return f"the person wearing {article(str(self.value))}"
        if self.kind == "gender":
            return f"the {self.value}"
        return f"the person {self.value}" if self.value else "the person"

    @property
    def group(self) -> str:
        """The plural, for counting: "people waving", "sitting people", "men"."""
        if self.kind == "pose":
            return f"{self.value} people"
        if self.kind == "clothing":
            return f"people wearing {article(str(self.value))}"
        if self.kind == "gender":
            return next(plural for noun, plural in _GENDER_NOUN.values() if noun == self.value)
        return f"people {self.value}" if self.value else "people"


def unused_name(builder: WorldBuilder) -> str:
    """A random arena name nobody in the world has yet (a name then singles one person out)."""
    return builder.random_name({p.name for p in builder.people if p.name})


def sample_who(arena: Arena, rng: random.Random, kinds: Sequence[str], builder: WorldBuilder | None = None) -> Who:
    """A random description of one of `kinds` (a `name` needs the `builder`: one nobody has yet)."""
    vocab = vocabulary()
    kind = rng.choice(list(kinds))
    if kind == "name":
        if builder is None:
            raise ValueError("a description by name needs the world builder")
        return Who("name", unused_name(builder))
    if kind == "gesture":
        return Who("gesture", rng.choice(arena.gestures))
    if kind == "pose":
        return Who("pose", rng.choice(vocab["poses"]))
    if kind == "clothing":
        return Who("clothing", f"{rng.choice(vocab['colors'])} {rng.choice(vocab['garments'])}")
    if kind == "gender":
        return Who("gender", _GENDER_NOUN[rng.choice(["male", "female"])][0])
    return Who("any")


def who_phrase(rng: random.Random, who: Who, where: str = "", determiner: str | None = None) -> str:
    """A gpsr2024 noun phrase for `who`, in one of its forms, with the place phrase `where`
    ("in the kitchen", "at the desk", "")."""
    if who.kind == "name":
        return f"{who.value} {where}"
    art = determiner or rng.choice(["the", "a"])
    if who.kind == "any" or not who.value:
        return f"the person {where}"
    if who.kind == "clothing":
        clothes = article(who.value)
        return rng.choice([f"{art} person wearing {clothes} {where}",
                           f"{art} person {where} who is wearing {clothes}"])
    forms = [f"{art} person {who.value} {where}", f"{art} person {where} who is {who.value}"]
    if " " not in who.value:
        forms.append(f"{art} {who.value} person {where}")
    return rng.choice(forms)


__all__ = ["Who", "sample_who", "unused_name", "who_phrase"]
