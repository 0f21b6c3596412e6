"""The parser's lexicon: every word or phrase the command language can use, with its type and canonical value.

Built per arena (locations, rooms, objects, categories, names, gestures) plus the semantic map in hand
(names the robot knows) plus the command language of `language/vocabulary.yaml` (verbs, poses, colours,
garments, topics, ...) plus the parser's own words in `grammar.yaml`. A phrase may have several entries
("orange" is an object and a colour; "food" is a category in singular and plural); the grammar asks for
a type and gets the candidates at a position longest first ("kitchen cabinet" before "kitchen").
"""
from __future__ import annotations

from collections import defaultdict
from collections.abc import Iterable, Mapping
from dataclasses import dataclass
from typing import Any

from voiceplan.arenas.model import Arena
from voiceplan.planners.rule.mapview import MapView
from voiceplan.planners.rule.normalise import tokens


@dataclass(frozen=True)
class Entry:
    words: tuple[str, ...]
    type: str
    value: str


class Lexicon:
    """Phrases indexed by their first normalised word."""

    def __init__(self) -> None:
        self._by_first: dict[str, list[Entry]] = defaultdict(list)
        self._seen: set[tuple[tuple[str, ...], str, str]] = set()
        self.types: set[str] = set()

    def add(self, type_: str, phrase: str, value: str | None = None) -> None:
        words = tokens(phrase)
        if not words:
            return
        value = phrase if value is None else value
        key = (words, type_, value)
        if key in self._seen:
            return
        self._seen.add(key)
        self._by_first[words[0]].append(Entry(words, type_, value))
        self.types.add(type_)

    def add_all(self, type_: str, phrases: Iterable[str]) -> None:
        for phrase in phrases:
            self.add(type_, phrase)

    def match(self, type_: str, toks: tuple[str, ...], pos: int) -> list[tuple[int, str]]:
        """(end, canonical value) of every `type_` entry that starts at `pos`, longest first."""
        if pos >= len(toks):
            return []
        found = [(pos + len(e.words), e.value) for e in self._by_first.get(toks[pos], ())
                 if e.type == type_ and toks[pos:pos + len(e.words)] == e.words]
        found.sort(key=lambda hit: -hit[0])
        return found

    def values(self, type_: str) -> list[str]:
        """Canonical values of a type (sorted, unique): what the parser knows of that kind."""
        return sorted({e.value for entries in self._by_first.values() for e in entries if e.type == type_})


def article(phrase: str) -> str:
    """"a coke", "an orange": how the command language says one of something."""
    return ("an " if phrase[:1].lower() in "aeiou" else "a ") + phrase


def plural(word: str) -> str:
    """The regular plural the command language uses for garments ("t shirts", "blouses")."""
    return word + ("es" if word.endswith(("s", "sh", "ch", "x")) else "s")


def _vocab_list(vocab: Mapping[str, Any], dotted: str) -> list[str]:
    node: Any = vocab
    for part in dotted.split("."):
        node = node[part]
    return list(node.keys()) if isinstance(node, Mapping) else [str(v) for v in node]


def build_lexicon(arena: Arena | None, view: MapView, vocab: Mapping[str, Any], spec: Mapping[str, Any]) -> Lexicon:
    """The lexicon for one arena (or, without one, for the names in the semantic map `view`).

    `spec` is the `lexicon` section of grammar.yaml: which vocabulary lists give which type, and the
    parser's own phrases.
    """
    lex = Lexicon()
    # the command language: verb groups and word lists are `$name` in the grammar
    for group, synonyms in vocab["verbs"].items():
        lex.add_all(f"${group}", synonyms)
    for key, value in vocab.items():
        if isinstance(value, list) and all(isinstance(v, str) for v in value):
            lex.add_all(f"${key}", value)
    for type_, key in spec.get("vocabulary", {}).items():
        lex.add_all(type_, _vocab_list(vocab, key))
    for gender, words in vocab["genders"].items():
        for word in words:
            lex.add("gender", word, word if " " not in word else gender)
    for type_, phrases in spec.get("phrases", {}).items():
        for surface, value in phrases.items():
            lex.add(type_, surface, value)

    # places
    rooms = list(arena.rooms) if arena else []
    locations = [loc.name for loc in arena.locations] if arena else []
    placements = [loc.name for loc in arena.placements] if arena else []
    doors = [loc.name for loc in arena.locations if loc.door] if arena else []
    rooms += view.rooms
    locations += view.locations
    placements += view.placements
    if arena is None:
        doors += [name for name in view.locations if tokens(name)[-1:] == ("door",)]
    lex.add_all("room", rooms)
    lex.add_all("location", locations)
    lex.add_all("placement", placements)
    lex.add_all("door", doors)
    lex.add_all("place", rooms + locations)

    # objects: names, categories (plural for counting, singular for one of them)
    names = [o.name for o in arena.objects] if arena else []
    names += view.object_names
    lex.add_all("object", names)
    lex.add_all("objref", names)
    for name in names:
        lex.add("offer_thing", article(name))
    if arena:
        for cat in arena.categories:
            lex.add("category", cat.name)
            lex.add("objref", cat.singular)

    # people: names, descriptions
    if arena:
        lex.add_all("name", [n.name for n in arena.names])
        lex.add_all("gesture", arena.gestures)
    for word in lex.values("pose") + lex.values("gesture"):
        if " " not in word:
            lex.add("desc_word", word)
    for color in lex.values("color"):
        for garment in lex.values("garment"):
            lex.add("clothing", f"{color} {garment}")
            lex.add("clothing", f"{color} {plural(garment)}", f"{color} {garment}")
    return lex
