"""Text normalisation shared by the lexicon and the parser, so an arena word and a spoken word compare equal.

Why one function for both sides: "TV table", "t-shirt", "your team's name" and "Gabriëlle" are stored
in their canonical spelling (that is what a plan must say), while a transcript may read "tv table",
"t shirt", "your teams name" or "gabrielle". Lexicon entries are keyed by the normalised form and keep
their canonical value, so the parser only ever compares normalised tokens.
"""
from __future__ import annotations

import re
import unicodedata
from functools import lru_cache

_APOSTROPHES = re.compile(r"['\u2019\u2018`]")
_NON_WORD = re.compile(r"[^\w\s]")
_SPACES = re.compile(r"\s+")
# Spoken articles vary ("an apple" / "a apple" from a recogniser): both read as "a".
_ARTICLES = {"an": "a"}


# What people add around a command without changing it (issue 10): hesitations, politeness and address.
# Dropped only as whole words at the edges (or, for fillers, anywhere), so what is left must still parse
# under the grammar: a garbled command stays unparsed and gets the empty plan.
_FILLERS = {"uh", "um", "uhm", "er", "erm", "hmm", "ah"}
_LEADING = ("please", "kindly", "could you please", "could you", "can you please", "can you", "would you please",
            "would you", "will you", "do you think you could", "robot", "hey robot", "hey", "okay robot", "ok robot",
            "okay", "ok", "so", "right", "excuse me", "i need you to", "i want you to", "id like you to",
            "do me a favour and", "do me a favor and", "go ahead and", "when you get a chance")
_TRAILING = ("please", "thanks", "thank you", "thanks robot", "if you can", "if you could")
_LONGEST_REPEAT = 10  # words a speaker repeats when restarting: "could you uh could you bring me ..."


@lru_cache(maxsize=1)
def _edges() -> tuple[list[tuple[str, ...]], list[tuple[str, ...]]]:
    by_length = lambda phrases: sorted((tuple(p.split()) for p in phrases), key=len, reverse=True)  # noqa: E731
    return by_length(_LEADING), by_length(_TRAILING)


def _drop_disfluencies(words: list[str]) -> list[str]:
    """Fillers go; a restart marked by a filler or "i mean" ("could you uh could you bring me ...",
    "bring me i mean bring me the cola") keeps only the second attempt. Only a marked repeat is a restart:
    an unmarked "the the" is more likely a recognition error, and is left for the parser to refuse."""
    out: list[str] = []
    i = 0
    while i < len(words):
        width = 1 if words[i] in _FILLERS else 2 if words[i:i + 2] == ["i", "mean"] else 0
        if not width:
            out.append(words[i])
            i += 1
            continue
        after = words[i + width:]
        after = [w for w in after[:_LONGEST_REPEAT] if w not in _FILLERS]
        repeat = next((k for k in range(min(len(out), len(after)), 0, -1) if out[-k:] == after[:k]), 0)
        if repeat:
            del out[-repeat:]
        elif width == 2:
            out += ["i", "mean"]  # a correction ("the cola i mean the sprite"): not ours to resolve
        i += width
    return out


def _strip_courtesy(words: list[str]) -> list[str]:
    leading, trailing = _edges()
    changed = True
    while changed and words:
        changed = False
        for phrase in leading:
            if tuple(words[:len(phrase)]) == phrase and len(words) > len(phrase):
                words, changed = words[len(phrase):], True
                break
        for phrase in trailing:
            if tuple(words[-len(phrase):]) == phrase and len(words) > len(phrase):
                words, changed = words[:-len(phrase)], True
                break
    return words


def _strip_accents(text: str) -> str:
    decomposed = unicodedata.normalize("NFKD", text)
    return "".join(ch for ch in decomposed if not unicodedata.combining(ch))


def normalise(text: str) -> str:
    """Lower case, no accents, no apostrophes ("team's" -> "teams"), hyphens and other punctuation read as
    spaces, "an" read as "a", single spaces; spoken fillers, restarts and the politeness around a command
    ("could you ... please", "robot, ...") dropped."""
    text = _strip_accents(text).lower().replace("_", " ")
    text = _APOSTROPHES.sub("", text)
    text = _NON_WORD.sub(" ", text)
    words = [_ARTICLES.get(w, w) for w in _SPACES.split(text) if w]
    return " ".join(_strip_courtesy(_drop_disfluencies(words)))


def tokens(text: str) -> tuple[str, ...]:
    """The normalised words of `text`."""
    return tuple(normalise(text).split())
