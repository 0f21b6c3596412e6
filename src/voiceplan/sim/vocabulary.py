"""The command-language words the simulator resolves, loaded once from `vocabulary.yaml`.

They are data, not code, so a new arena's words (another gesture synonym, a superlative) are a YAML edit.
"""
from __future__ import annotations

import re
from dataclasses import dataclass
from functools import lru_cache
from importlib import resources
from typing import Any

import yaml

_SPACES = re.compile(r"\s+")
_PUNCT = re.compile(r"[^\w\s{}]")


@lru_cache(maxsize=65536)
def _norm(text: str) -> str:
    return _SPACES.sub(" ", text.replace("-", " ").lower()).strip()


def norm(text: str | None) -> str:
    """Lower case, '-' read as a space, single spaces: how names are compared."""
    return "" if text is None else _norm(text)


def norm_text(text: str | None) -> str:
    """`norm` without punctuation: how spoken texts are compared ("Hello!" == "hello")."""
    return _SPACES.sub(" ", _PUNCT.sub(" ", norm(text))).strip()


@dataclass(frozen=True)
class Superlative:
    field: str      # WorldObject attribute compared
    largest: bool   # True: the instance with the largest value wins


@dataclass(frozen=True, eq=False)  # hashed by identity: one instance per process
class Vocabulary:
    object_words: frozenset[str]
    anyone_words: frozenset[str]
    genders: dict[str, str]
    filler_words: frozenset[str]
    superlatives: dict[str, Superlative]
    person_attributes: dict[str, str]
    object_attributes: dict[str, str]
    irregular_plurals: dict[str, str]

    def singular(self, phrase: str) -> str:
        return _singular(self, phrase)

    def _singular(self, phrase: str) -> str:
        """Singular of a normalised noun phrase (its last word): drinks -> drink, supplies -> supply."""
        if not phrase:
            return phrase
        head, _, last = phrase.rpartition(" ")
        word = self.irregular_plurals.get(last, last)
        if word == last and len(last) > 3:
            if last.endswith("ies"):
                word = last[:-3] + "y"
            elif last.endswith(("ches", "shes", "xes", "sses", "zes")):
                word = last[:-2]
            elif last.endswith("s") and not last.endswith(("ss", "us", "is")):
                word = last[:-1]
        return f"{head} {word}" if head else word

    def plain(self, phrase: str) -> str:
        """A description without filler words, for comparing gestures, poses and clothing."""
        return " ".join(w for w in norm(phrase).split() if w not in self.filler_words)


@lru_cache(maxsize=65536)
def _singular(vocab: Vocabulary, phrase: str) -> str:
    return vocab._singular(phrase)


@lru_cache(maxsize=1)
def vocabulary() -> Vocabulary:
    raw: dict[str, Any] = yaml.safe_load(
        resources.files("voiceplan.sim").joinpath("vocabulary.yaml").read_text(encoding="utf-8"))
    return Vocabulary(
        object_words=frozenset(norm(w) for w in raw["object_words"]),
        anyone_words=frozenset(norm(w) for w in raw["anyone_words"]),
        genders={norm(k): v for k, v in raw["genders"].items()},
        filler_words=frozenset(norm(w) for w in raw["filler_words"]),
        superlatives={norm(k): Superlative(v["field"], v["extreme"] == "max")
                      for k, v in raw["superlatives"].items()},
        person_attributes={norm(k): v for k, v in raw["person_attributes"].items()},
        object_attributes={norm(k): v for k, v in raw["object_attributes"].items()},
        irregular_plurals={norm(k): norm(v) for k, v in raw["irregular_plurals"].items()},
    )
