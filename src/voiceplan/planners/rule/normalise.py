"""Text normalisation shared by the lexicon and the parser, so an arena word and a spoken word compare equal.

Why one function for both sides: "TV table", "t-shirt", "your team's name" and "Gabriëlle" are stored
in their canonical spelling (that is what a plan must say), while a transcript may read "tv table",
"t shirt", "your teams name" or "gabrielle". Lexicon entries are keyed by the normalised form and keep
their canonical value, so the parser only ever compares normalised tokens.
"""
from __future__ import annotations

import re
import unicodedata

_APOSTROPHES = re.compile(r"['\u2019\u2018`]")
_NON_WORD = re.compile(r"[^\w\s]")
_SPACES = re.compile(r"\s+")
# Spoken articles vary ("an apple" / "a apple" from a recogniser): both read as "a".
_ARTICLES = {"an": "a"}


def _strip_accents(text: str) -> str:
    decomposed = unicodedata.normalize("NFKD", text)
    return "".join(ch for ch in decomposed if not unicodedata.combining(ch))


def normalise(text: str) -> str:
    """Lower case, no accents, no apostrophes ("team's" -> "teams"), hyphens and other punctuation read as
    spaces, "an" read as "a", single spaces."""
    text = _strip_accents(text).lower().replace("_", " ")
    text = _APOSTROPHES.sub("", text)
    text = _NON_WORD.sub(" ", text)
    return " ".join(_ARTICLES.get(w, w) for w in _SPACES.split(text) if w)


def tokens(text: str) -> tuple[str, ...]:
    """The normalised words of `text`."""
    return tuple(normalise(text).split())
