"""Name pools for renamed training arenas, and the names that only the unseen evaluation arena has.

Why: the LLM planner learnt the training arena's names (issue 37). Training examples are therefore moved into
arenas drawn from large pools of household names (`name_pools.yaml`). The one thing such a draw must never do
is put into training a name that only the unseen evaluation arena has: the unseen arena would then not be
unseen. `load_pools` enforces that when it loads, from the two arena configs (`arenas.seen`,
`arenas.unseen`), so no later edit of the pools can leak a name.

The rule (`UnseenNames`):

- An arena's *names* are its rooms, location names, category names and singulars, object names and person
  names (not gestures or questions: they are the command language, not the arena).
- Names are compared case-insensitively, with runs of spaces as one, and in the singular: the last word of a
  name is folded to its singular (`fold`: "sponges" is "sponge", "dishes" is "dish", "strawberries" is
  "strawberry"), so a number form of a training-arena name counts as that name.
- A name is *unique to the unseen arena* when its folded form is not the folded form of any training-arena
  name: "kitchen" and "sponges" are shared, "shelf", "cola", "Sophie" and "kitchen counter" are unique.
- Of a multi-word unique name, each word that is no word of any training-arena name (folded) is a unique
  *word* too: "cabinet" of "kitchen cabinet", "coffee" of "coffee table"; "kitchen" and "table" are not.
- A pool entry is dropped when it is a unique name, or has a unique name or a unique word among its words
  (folded): "coffee table", "floor lamp" ("lamp") and "sparkling water" ("water") go, "armchair" stays.
- Text (`UnseenNames.find`) contains a unique name when a unique name or word occurs in it as whole words,
  case-insensitively, in the singular or plural.
"""
from __future__ import annotations

import re
from collections.abc import Iterable, Sequence
from dataclasses import dataclass
from functools import cached_property
from importlib import resources
from pathlib import Path
from typing import Any, Literal

import yaml

from voiceplan.arenas.model import Arena

Role = Literal["drink", "edible", "other"]
_SPACES = re.compile(r"\s+")
_KEEP_PLURAL = ("ss", "us", "is")


def fold(name: str) -> str:
    """A name as the leak rule compares it: lower case, single spaces, the last word in the singular."""
    words = _SPACES.sub(" ", name.strip().casefold()).split(" ")
    last = words[-1]
    if len(last) > 3:
        if last.endswith("ies"):
            last = last[:-3] + "y"
        elif last.endswith(("ches", "shes", "xes", "sses", "zes")):
            last = last[:-2]
        elif last.endswith("s") and not last.endswith(_KEEP_PLURAL):
            last = last[:-1]
    return " ".join([*words[:-1], last])


def plural(name: str) -> str:
    """The regular English plural of a name's last word ("cherry" -> "cherries", "peach" -> "peaches")."""
    head, _, last = name.rpartition(" ")
    if last.endswith("y") and last[-2:-1] not in ("a", "e", "i", "o", "u", ""):
        last = last[:-1] + "ies"
    elif last.endswith(("s", "x", "z", "ch", "sh")):
        last += "es"
    else:
        last += "s"
    return f"{head} {last}" if head else last


def arena_names(arena: Arena) -> list[str]:
    """Every name an arena gives: rooms, locations, category names and singulars, objects, people."""
    return [*arena.rooms, *(loc.name for loc in arena.locations),
            *(c.name for c in arena.categories), *(c.singular for c in arena.categories),
            *(o.name for o in arena.objects), *(p.name for p in arena.names)]


def alternation(terms: Iterable[str]) -> str | None:
    """A regex group matching any of `terms` (longest first, any run of spaces between words); None for none."""
    alternatives = sorted({t for t in terms if t}, key=lambda t: (-len(t), t))
    if not alternatives:
        return None
    return "(?:" + "|".join(re.escape(t).replace(r"\ ", r"\s+") for t in alternatives) + ")"


def whole_words(terms: Iterable[str]) -> re.Pattern[str] | None:
    """One case-insensitive pattern for `terms` as whole words, longest first (None for no terms)."""
    body = alternation(terms)
    return re.compile(rf"(?<!\w){body}(?!\w)", re.IGNORECASE) if body else None


@dataclass(frozen=True)
class UnseenNames:
    """The names and words only the unseen arena has (the module docstring gives the rule)."""

    names: frozenset[str]   # folded
    words: frozenset[str]   # folded; includes the one-word names

    @classmethod
    def of(cls, seen: Arena, unseen: Arena) -> UnseenNames:
        seen_names = {fold(n) for n in arena_names(seen)}
        seen_words = {fold(w) for n in seen_names for w in n.split()}
        names = {fold(n) for n in arena_names(unseen)} - seen_names
        words = {fold(w) for n in names for w in n.split() if fold(w) not in seen_words}
        return cls(frozenset(names), frozenset(words | {n for n in names if " " not in n}))

    def admits(self, name: str) -> bool:
        """Whether a pool entry may be drawn: not a unique name, no unique name or word in it."""
        key = fold(name)
        if key in self.names or any(fold(w) in self.words for w in key.split()):
            return False
        tokens = key.split()
        return not any(fold(" ".join(tokens[i:j])) in self.names
                       for i in range(len(tokens)) for j in range(i + 1, len(tokens) + 1))

    def find(self, text: str) -> list[str]:
        """The unique names and words that occur in `text` (whole words, either number), in text order."""
        pattern = self._pattern
        return [m.group(0) for m in pattern.finditer(text)] if pattern else []

    @cached_property
    def _pattern(self) -> re.Pattern[str] | None:
        forms = self.names | self.words
        return whole_words([*forms, *(plural(f) for f in forms)])


@dataclass(frozen=True)
class PoolCategory:
    """A category a training-arena category may be renamed to: its two forms, its role, its objects."""

    name: str
    singular: str
    objects: tuple[str, ...]
    role: Role = "other"


@dataclass(frozen=True)
class Layout:
    scale: tuple[float, float]   # distances from the robot are scaled by a factor in this range
    jitter: float                # ... then each moved by up to this share of itself (order kept)
    min_gap: float               # metres between two distances that differed (no new ties)


@dataclass(frozen=True)
class NamePools:
    """The pools a renamed arena is drawn from, with what every renamed arena keeps (see name_pools.yaml)."""

    categories: tuple[PoolCategory, ...]
    rooms: tuple[str, ...]
    surfaces: tuple[str, ...]                # locations with `placement: true`
    places: tuple[str, ...]                  # locations without
    people: dict[str, tuple[str, ...]]       # female / male / unisex
    roles: dict[str, tuple[str, ...]]        # role -> words of a category name that give it
    keep: frozenset[str]                     # training-arena names every arena keeps
    keep_vocabulary: tuple[str, ...]         # vocabulary lists whose words keep their name
    protected: tuple[str, ...]               # phrases of the command language that are never renamed
    layout: Layout
    unseen: UnseenNames
    dropped: tuple[str, ...]                 # pool entries the leak rule removed, for the report

    def role_of(self, category_name: str) -> Role:
        """A category's role by the words of its name, as the generators give it (name_pools.yaml, roles)."""
        words = set(fold(category_name).split()) | set(category_name.casefold().split())
        for role, keys in self.roles.items():
            if words & set(keys):
                return role  # type: ignore[return-value]
        return "other"

    def all_names(self) -> list[str]:
        """Every entry of every pool, category names and singulars included (duplicates refused at load)."""
        return [*self.rooms, *self.surfaces, *self.places,
                *(n for c in self.categories for n in (c.name, c.singular, *c.objects)),
                *(p for names in self.people.values() for p in names)]


def default_pools_path() -> Path:
    return Path(str(resources.files("voiceplan.augment") / "name_pools.yaml"))


def _names(values: Sequence[Any], where: str) -> list[str]:
    if not isinstance(values, list) or not all(isinstance(v, str) and v.strip() for v in values):
        raise ValueError(f"name pools: {where} must be a list of non-empty names")
    return [_SPACES.sub(" ", v.strip()) for v in values]


def load_pools(seen: Arena, unseen: Arena, path: str | Path | None = None) -> NamePools:
    """The pools of `path` (default: the package's name_pools.yaml) without any name only `unseen` has.

    `seen` and `unseen` are the pipeline's `arenas.seen` and `arenas.unseen` (load them with
    `voiceplan.arenas.model.load_arena(cfg.arenas.seen)`), never fixed names here: the rule follows the
    config. Raises ValueError for a malformed file or a name listed twice (also in the singular), so two
    entries can never become one name in the simulator."""
    raw = yaml.safe_load(Path(path or default_pools_path()).read_text(encoding="utf-8"))
    rule = UnseenNames.of(seen, unseen)
    dropped: list[str] = []

    def keep(names: Iterable[str]) -> tuple[str, ...]:
        out = []
        for n in names:
            (out if rule.admits(n) else dropped).append(n)
        return tuple(out)

    categories = []
    for i, c in enumerate(raw["categories"]):
        if c.get("role") not in ("drink", "edible", "other"):
            raise ValueError(f"name pools: category {c.get('name')!r} needs a role: drink, edible or other")
        if not (rule.admits(c["name"]) and rule.admits(c["singular"])):
            dropped.append(c["name"])
            continue
        categories.append(PoolCategory(name=c["name"], singular=c["singular"], role=c["role"],
                                       objects=keep(_names(c["objects"], f"categories[{i}].objects"))))
    pools = NamePools(
        rooms=keep(_names(raw["rooms"], "rooms")), surfaces=keep(_names(raw["surfaces"], "surfaces")),
        places=keep(_names(raw["places"], "places")), categories=tuple(categories),
        people={g: keep(_names(raw["people"][g], f"people.{g}")) for g in ("female", "male", "unisex")},
        roles={r: tuple(_names(w, f"roles.{r}")) for r, w in raw["roles"].items()},
        keep=frozenset(_names(raw["keep"], "keep")),
        keep_vocabulary=tuple(_names(raw["keep_vocabulary"], "keep_vocabulary")),
        protected=tuple(_names(raw["protected"], "protected")),
        layout=Layout(scale=(float(raw["layout"]["scale"][0]), float(raw["layout"]["scale"][1])),
                      jitter=float(raw["layout"]["jitter"]), min_gap=float(raw["layout"]["min_gap"])),
        unseen=rule, dropped=tuple(dropped))
    folded = [fold(n) for n in pools.all_names() if n not in {c.singular for c in pools.categories}]
    twice = sorted({n for n in folded if folded.count(n) > 1})
    if twice:
        raise ValueError(f"name pools: listed twice (in the singular): {', '.join(twice)}")
    return pools
