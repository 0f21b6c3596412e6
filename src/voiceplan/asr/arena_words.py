"""The arena's words: what a plan needs the recogniser to get right, and how often it does not.

A plan is only as good as the names in it: "bring the apple from the side tables to Sophie" planned
from "bring the apple from the sight tables to sofie" fails however well the rest is heard. So the
recogniser is biased with these words (voiceplan.asr.recognize, conf/asr `bias`), and measured on them:
the entity error rate is the share of the arena phrases in a command (person names, rooms, locations,
object categories and objects) that a hypothesis does not contain.

Phrases are compared after the recogniser's own normalisation (lower case, no punctuation), and a command's
phrases are found longest first without overlap, so "dining table" is one phrase, not also "table".
"""
from __future__ import annotations

from collections import Counter
from collections.abc import Iterable, Sequence
from dataclasses import dataclass
from typing import TYPE_CHECKING

from voiceplan.asr.text import normalize_transcript

if TYPE_CHECKING:
    from voiceplan.arenas.model import Arena

# The vocabulary's groups in the order the bias lists them: Whisper's context slot holds about 220 tokens,
# and faster-whisper keeps the start of an over-long hotword list, so the likeliest-misheard come first.
GROUPS = ("names", "rooms", "locations", "categories", "objects")


def arena_vocabulary(arena: Arena) -> dict[str, list[str]]:
    """The arena's words by group (GROUPS), as the arena spells them, each phrase once (first group wins)."""
    groups = {
        "names": [n.name for n in arena.names],
        "rooms": list(arena.rooms),
        "locations": [loc.name for loc in arena.locations],
        "categories": [name for c in arena.categories for name in (c.name, c.singular)],
        "objects": [o.name for o in arena.objects],
    }
    seen: set[str] = set()
    vocabulary: dict[str, list[str]] = {}
    for group in GROUPS:
        kept = []
        for phrase in groups[group]:
            key = normalize_transcript(phrase.replace("_", " "))
            if key and key not in seen:
                seen.add(key)
                kept.append(phrase.replace("_", " "))
        vocabulary[group] = kept
    return vocabulary


def hotword_text(vocabulary: dict[str, list[str]]) -> str:
    """The vocabulary as one comma-separated list (faster-whisper's `hotwords`)."""
    return ", ".join(p for group in GROUPS for p in vocabulary.get(group, []))


def prompt_text(vocabulary: dict[str, list[str]], template: str) -> str:
    """The vocabulary in a sentence (`initial_prompt`): `template` names the groups as {names}, {rooms}, ..."""
    try:
        return template.format(**{group: ", ".join(vocabulary.get(group, [])) for group in GROUPS})
    except (KeyError, IndexError, ValueError) as exc:
        raise ValueError(f"asr.prompt_template: {exc!r} is not one of {{{'}, {'.join(GROUPS)}}}") from None


class PhraseMatcher:
    """Finds the arena phrases in a normalised text, longest first, without overlap."""

    def __init__(self, phrases: Iterable[str]) -> None:
        self._phrases = {tuple(normalize_transcript(p).split()) for p in phrases} - {()}
        self._longest = max((len(p) for p in self._phrases), default=0)

    def find(self, text: str) -> Counter[str]:
        words = normalize_transcript(text).split()
        found: Counter[str] = Counter()
        i = 0
        while i < len(words):
            for n in range(min(self._longest, len(words) - i), 0, -1):
                if tuple(words[i:i + n]) in self._phrases:
                    found[" ".join(words[i:i + n])] += 1
                    i += n
                    break
            else:
                i += 1
        return found


@dataclass(frozen=True)
class EntityCounts:
    """Arena phrases in the references, and how many of them the hypotheses lost."""

    entities: int = 0
    missing_first: int = 0   # not in the first hypothesis
    missing_all: int = 0     # in none of the hypotheses

    def __add__(self, other: EntityCounts) -> EntityCounts:
        return EntityCounts(self.entities + other.entities, self.missing_first + other.missing_first,
                            self.missing_all + other.missing_all)

    def rates(self) -> dict[str, float | None]:
        """The entity error rates, first hypothesis and all of them (None when no command named one)."""
        if not self.entities:
            return {"entity_error_first": None, "entity_error_all": None, "entities": 0}
        return {"entity_error_first": round(self.missing_first / self.entities, 6),
                "entity_error_all": round(self.missing_all / self.entities, 6), "entities": self.entities}


def entity_counts(matcher: PhraseMatcher, reference: str, hypotheses: Sequence[str]) -> EntityCounts:
    """How many arena phrases `reference` holds, and how many of them the first hypothesis, and every
    hypothesis, lacks (a phrase said twice must be heard twice)."""
    wanted = matcher.find(reference)
    if not wanted:
        return EntityCounts()
    heard = [matcher.find(h) for h in hypotheses] or [Counter()]
    total = sum(wanted.values())
    first = sum(max(0, n - heard[0][p]) for p, n in wanted.items())
    every = sum(max(0, n - max(h[p] for h in heard)) for p, n in wanted.items())
    return EntityCounts(total, first, every)
