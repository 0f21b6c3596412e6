"""One generated example moved into an arena of its own: every name renamed from the pools, consistently.

Why (issue 37): a planner trained in one arena learns its names. `rename_example` gives a training example a
freshly drawn arena (`draw_renaming`: rooms, locations, categories, objects and people from
`voiceplan.augment.pools`) and renames, with that one mapping, the command, the frame, the plan's fields, the
goals, the world state, the semantic map and an operator paraphrase's original command. The map's order is
shuffled and its distances moved (the order of distances from the robot is kept, so "bring me a drink" still
goes to the nearest match). The simulator runs every renamed ground-truth plan at SR 1.0 in the renamed world
(tests/augment).

How text is renamed (`TextRenamer`): one pass over the text with every training-arena name as whole words,
case-insensitively, longest first ("bedroom door" before "bedroom", "chocolate drink" before "drink"); each
match becomes the new name in the match's case ("Mary" -> "Anna", "MARY" -> "ANNA"); an object's plural
("apples") becomes the new name's plural; an "a"/"an" before a renamed name is chosen again for the new name
("an apple" -> "a kiwi"); the command language's phrases that contain a name without meaning it
("something to drink") are left alone. Names that are also words of the command language (the colour
"orange"; "cup" and "bowl", which EGPSR pours into) and every arena's entrance and exit keep their names.
A category is renamed to a pool category of its role (what is poured, what is served, anything else), so the
commands the generators make for that role stay sensible.

What is not renamed: ASR hypotheses (a garbled name, "the site table" for "the side table", cannot be mapped;
`training_file` draws them again from the renamed command with the project's noise model), and ALFRED
examples (their names are ALFRED's object types, which its evaluation splits and the ALFRED grammar use).

What is skipped (`Unrenamable`, with a short reason to count): ALFRED; an operator paraphrase that said a
place loosely ("book shelf" for "bookcase": a form no mapping knows); a command with a word of a
training-arena name outside every whole name ("the storage" for "storage table"); a world or map that does
not follow the arena (a name the arena lacks, a map that is not the world's semantic map).
"""
from __future__ import annotations

import math
import random
import re
from collections import Counter
from collections.abc import Callable, Mapping
from dataclasses import dataclass
from typing import Any

from voiceplan.arenas.model import Arena
from voiceplan.arenas.semantic_map import semantic_map
from voiceplan.augment.pools import NamePools, PoolCategory, alternation, fold, plural
from voiceplan.datasets.example import Example
from voiceplan.language.vocabulary import vocabulary
from voiceplan.plans.schema import Action, Plan
from voiceplan.world.goals import GOALS
from voiceplan.world.state import WorldState

RENAMED_SUFFIX = "~renamed"  # appended to WorldState.arena


class Unrenamable(ValueError):
    """An example the renamer cannot rename safely; `reason` is short and fixed, for counting."""

    def __init__(self, reason: str, detail: str = "") -> None:
        super().__init__(f"{reason}: {detail}" if detail else reason)
        self.reason = reason


class PoolsExhausted(ValueError):
    """The pools cannot fill an arena of this size (a pools file too small, not an example's fault)."""


# -- drawing an arena ------------------------------------------------------------------------------------
@dataclass(frozen=True)
class Renaming:
    """One drawn arena, as the mapping from each training-arena name to its new name."""

    places: dict[str, str]          # rooms and locations
    categories: dict[str, str]      # category names and singulars
    objects: dict[str, str]
    people: dict[str, str]

    def forms(self) -> dict[str, str]:
        """Every spoken form the text renamer replaces (lower case) -> its new form; objects in both numbers."""
        out: dict[str, str] = {}
        for mapping in (self.places, self.categories, self.objects, self.people):
            out.update({old.casefold(): new for old, new in mapping.items()})
        for old, new in self.objects.items():
            if plural(old).casefold() not in out:
                out[plural(old).casefold()] = plural(new)
        return out


def kept_names(arena: Arena, pools: NamePools) -> frozenset[str]:
    """Training-arena names every renamed arena keeps: `keep`, and names that are words of the
    `keep_vocabulary` lists of the command language (name_pools.yaml says why)."""
    vocab = vocabulary()
    words = {str(w).casefold() for key in pools.keep_vocabulary for w in vocab[key]}
    names = {loc.name for loc in arena.locations} | {o.name for o in arena.objects}
    return frozenset(pools.keep | {n for n in names if n.casefold() in words})


def _draw(rng: random.Random, pool: tuple[str, ...], n: int, used: set[str], what: str) -> list[str]:
    free = [p for p in pool if fold(p) not in used]
    if len(free) < n:
        raise PoolsExhausted(f"the {what} pool has {len(free)} free names, the arena needs {n}")
    chosen = rng.sample(free, n)
    used.update(fold(c) for c in chosen)
    return chosen


def _door_room(name: str, rooms: list[str]) -> str | None:
    """The room a door is named after ("bedroom door" -> "bedroom"), if it is."""
    head, _, last = name.rpartition(" ")
    return head if last == "door" and head in rooms else None


def draw_renaming(arena: Arena, pools: NamePools, rng: random.Random) -> Renaming:
    """A fresh arena for `arena`'s names, all distinct (also in the singular), drawn from `pools` with `rng`.

    Doors named after a room are named after its new name; a category goes to a pool category of its role
    holding enough names for its objects (and listing its kept objects); people keep their names' genders
    (a name the arena gives both genders draws from `unisex`)."""
    kept = kept_names(arena, pools)
    used = {fold(n) for n in kept}
    rooms = dict(zip(arena.rooms, _draw(rng, pools.rooms, len(arena.rooms), used, "room")))
    places: dict[str, str] = dict(rooms)
    plain = [loc for loc in arena.locations if loc.name not in kept and not loc.door]
    for placement, pool, what in ((True, pools.surfaces, "surface"), (False, pools.places, "place")):
        group = [loc.name for loc in plain if loc.placement == placement]
        places.update(zip(group, _draw(rng, pool, len(group), used, what)))
    for loc in arena.locations:
        if loc.name in kept:
            places[loc.name] = loc.name
        elif loc.door:
            room = _door_room(loc.name, arena.rooms)
            if room is None:
                places[loc.name] = _draw(rng, pools.places, 1, used, "place")[0]
                continue
            places[loc.name] = door = f"{rooms[room]} door"
            if fold(door) in used:
                raise PoolsExhausted(f"the door {door!r} has the name of another place")
            used.add(fold(door))
    categories, objects = _draw_categories(arena, pools, kept, used, rng)
    people = _draw_people(arena, pools, used, rng)
    return Renaming(places=places, categories=categories, objects=objects, people=people)


def _draw_categories(arena: Arena, pools: NamePools, kept: frozenset[str], used: set[str],
                     rng: random.Random) -> tuple[dict[str, str], dict[str, str]]:
    members = {c.name: [o.name for o in arena.objects if arena.category(o.category).name == c.name]
               for c in arena.categories}
    # the most constrained first: kept objects, then the most objects
    order = sorted(arena.categories, key=lambda c: (-sum(o in kept for o in members[c.name]),
                                                    -len(members[c.name]), c.name))
    taken: set[str] = set()
    categories: dict[str, str] = {}
    objects: dict[str, str] = {}
    for cat in order:
        own_kept = [o for o in members[cat.name] if o in kept]
        need = len(members[cat.name]) - len(own_kept)

        def fits(p: PoolCategory) -> bool:
            free = [o for o in p.objects if fold(o) not in used and o not in kept]
            return (p.name not in taken and p.role == pools.role_of(cat.name) and fold(p.name) not in used
                    and all(k in p.objects for k in own_kept) and len(free) >= need)

        candidates = [p for p in pools.categories if fits(p)]
        if not candidates:
            raise PoolsExhausted(f"no pool category of role {pools.role_of(cat.name)!r} fits {cat.name!r}")
        new = rng.choice(candidates)
        taken.add(new.name)
        used.add(fold(new.name))
        categories[cat.name], categories[cat.singular] = new.name, new.singular
        names = iter(_draw(rng, tuple(o for o in new.objects if o not in kept), need, used, new.name))
        for old in members[cat.name]:
            objects[old] = old if old in kept else next(names)
    return categories, objects


def _draw_people(arena: Arena, pools: NamePools, used: set[str], rng: random.Random) -> dict[str, str]:
    genders: dict[str, set[str | None]] = {}
    for person in arena.names:
        genders.setdefault(person.name, set()).add(person.gender)
    people: dict[str, str] = {}
    for name, given in genders.items():
        pool = {frozenset({"female"}): "female", frozenset({"male"}): "male"}.get(frozenset(given), "unisex")
        people[name] = _draw(rng, pools.people[pool], 1, used, f"{pool} person")[0]
    return people


# -- renaming text ---------------------------------------------------------------------------------------
def _cased(said: str, new: str) -> str:
    """`new` in the case `said` was written in: lower, UPPER, Capitalised, else as the pool writes it."""
    if said.isupper() and len(said) > 1:
        return new.upper()
    if said.islower():
        return new if new.islower() else new.lower()
    if said[:1].isupper() and said[1:] == said[1:].lower():
        return new[:1].upper() + new[1:]
    return new


class TextRenamer:
    """Renames the names in free text with one `Renaming` (the module docstring gives the rules)."""

    def __init__(self, forms: Mapping[str, str], protected: tuple[str, ...], name_words: frozenset[str]) -> None:
        self.forms = dict(forms)
        self.name_words = name_words  # words of training-arena names, lower case (the leftover check)
        self._protected = {p.casefold() for p in protected}
        body = alternation([*self.forms, *self._protected]) or r"(?!x)x"
        self._pattern = re.compile(rf"(?<!\w)(?:(?P<article>an?)\s+)?(?P<name>{body})(?!\w)", re.IGNORECASE)

    def _replace(self, m: re.Match[str]) -> str:
        said, article = m.group("name"), m.group("article")
        key = " ".join(said.casefold().split())
        if key in self._protected or key not in self.forms:
            return m.group(0)
        new = _cased(said, self.forms[key])
        if article is None:
            return new
        chosen = "an" if new[:1].casefold() in "aeiou" else "a"
        return f"{_cased(article, chosen)} {new}"

    def __call__(self, text: str) -> str:
        return self._pattern.sub(self._replace, text)

    def leftovers(self, text: str) -> list[str]:
        """Words of training-arena names that no whole name covers (what a mapping cannot rename)."""
        rest = self._pattern.sub(" ", text)
        return [w for w in re.findall(r"\w+", rest.casefold()) if w in self.name_words]


def _deep(value: Any, rename: Callable[[str], str]) -> Any:
    if isinstance(value, str):
        return rename(value)
    if isinstance(value, list):
        return [_deep(v, rename) for v in value]
    if isinstance(value, dict):
        return {k: _deep(v, rename) for k, v in value.items()}
    return value


# -- renaming an example ---------------------------------------------------------------------------------
def _slug(name: str) -> str:
    return name.replace(" ", "_")


def _object_ids(world: WorldState, objects: Mapping[str, str]) -> dict[str, str]:
    """Generated object ids are `<name>_<n>` ("potato_chips_1"): the same number with the new name."""
    ids = {}
    for o in world.objects:
        prefix = _slug(o.name) + "_"
        if o.id.startswith(prefix) and o.name in objects:
            ids[o.id] = _slug(objects[o.name]) + "_" + o.id[len(prefix):]
    if len(set(ids.values())) != len(ids):
        raise Unrenamable("object ids collide", str(sorted(ids.values())))
    return ids


def _origin(world: WorldState) -> tuple[float, float]:
    if world.robot_xy is not None:
        return world.robot_xy
    start = world.location(world.robot_location)
    return (start.x, start.y) if start else (0.0, 0.0)


def moved_layout(world: WorldState, pools: NamePools, rng: random.Random) -> dict[str, tuple[float, float]]:
    """New coordinates for every location: scaled, jittered distances from the robot handed out in the old
    order (ties stay ties, others at least `min_gap` apart), each location moved along its line from the robot."""
    ox, oy = _origin(world)
    dist = {loc.name: math.hypot(loc.x - ox, loc.y - oy) for loc in world.locations}
    levels = sorted({round(d, 6) for d in dist.values()})
    scale = rng.uniform(*pools.layout.scale)
    drawn = sorted(d * scale * (1 + rng.uniform(-pools.layout.jitter, pools.layout.jitter)) for d in levels)
    new_level: dict[float, float] = {}
    previous = None
    for old, new in zip(levels, drawn):
        if old == 0:
            new = 0.0
        elif previous is not None:
            new = max(new, previous + pools.layout.min_gap)
        new_level[old] = previous = new
    out = {}
    for loc in world.locations:
        d = dist[loc.name]
        factor = new_level[round(d, 6)] / d if d > 0 else 1.0
        out[loc.name] = (round(ox + (loc.x - ox) * factor, 3), round(oy + (loc.y - oy) * factor, 3))
    return out


def _shown(example: Example) -> Counter[tuple[str, str]]:
    """(location, object name) pairs the example's map shows."""
    shown: Counter[tuple[str, str]] = Counter()
    for room in example.map.get("rooms", []):
        for entry in [*room.get("contains_surfaces", []), *room.get("contains_locations", [])]:
            shown.update((entry["name"], name) for name in entry.get("contains_objects", []))
    return shown


def _visible(world: WorldState, shown: Counter[tuple[str, str]]) -> WorldState:
    """The world with only the objects the map shows (the map may omit some; the world stays the truth)."""
    left = Counter(shown)
    keep = []
    for o in world.objects:
        if left[(o.location, o.name)] > 0:
            left[(o.location, o.name)] -= 1
            keep.append(o)
    return world.model_copy(update={"objects": keep})


def _shuffled_map(world: WorldState, rng: random.Random) -> dict[str, Any]:
    """The semantic map of `world` (whose rooms and locations are already in a shuffled order), with the
    objects on each surface shuffled too."""
    new_map = semantic_map(world)
    for room in new_map["rooms"]:
        for entry in [*room["contains_surfaces"], *room.get("contains_locations", [])]:
            if "contains_objects" in entry:
                rng.shuffle(entry["contains_objects"])
    return new_map


def _check_arena(example: Example, arena: Arena) -> None:
    world = example.world
    if set(world.rooms) != set(arena.rooms) or {loc.name for loc in world.locations} != {
            loc.name for loc in arena.locations}:
        raise Unrenamable("world is not the arena's", f"{world.arena} vs {arena.name}")
    names = {o.name for o in arena.objects}
    people = {p.name for p in arena.names}
    if any(o.name not in names for o in world.objects):
        raise Unrenamable("world object not in the arena")
    if any(p.name is not None and p.name not in people for p in world.people):
        raise Unrenamable("person name not in the arena")
    if _unordered(semantic_map(_visible(world, _shown(example)))) != _unordered(example.map):
        raise Unrenamable("map is not the world's semantic map")


def _unordered(semantic: dict[str, Any]) -> dict[str, Any]:
    """A map with each entry's objects sorted: which of two same-named objects the map shows is not said."""
    rooms = []
    for room in semantic.get("rooms", []):
        room = dict(room)
        for key in ("contains_surfaces", "contains_locations"):
            if key in room:
                room[key] = [{**e, "contains_objects": sorted(e["contains_objects"])} if "contains_objects" in e
                             else e for e in room[key]]
        rooms.append(room)
    return {**semantic, "rooms": rooms}


class ArenaRenamer:
    """Renames examples of one training arena into arenas drawn from `pools` (build once, call per copy)."""

    def __init__(self, arena: Arena, pools: NamePools) -> None:
        self.arena, self.pools = arena, pools
        names = [*arena.rooms, *(loc.name for loc in arena.locations), *(o.name for o in arena.objects),
                 *(c.name for c in arena.categories), *(c.singular for c in arena.categories)]
        kept = {w for n in kept_names(arena, pools) for w in re.findall(r"\w+", n.casefold())}
        self.name_words = frozenset(w for n in names for w in re.findall(r"\w+", n.casefold()) if w not in kept)

    def rename(self, example: Example, rng: random.Random) -> Example:
        """A renamed copy of `example` in a fresh arena drawn with `rng` (same id; hypotheses and noise
        dropped: see the module docstring). Raises Unrenamable with the reason to count."""
        if example.source == "alfred":
            raise Unrenamable("alfred (its own scene; not renamed)")
        if example.world.arena != self.arena.name:
            raise Unrenamable("not in the training arena", example.world.arena)
        if example.paraphrase and "loose" in example.paraphrase.get("phenomena", []):
            raise Unrenamable("operator paraphrase says a place loosely")
        _check_arena(example, self.arena)
        renaming = draw_renaming(self.arena, self.pools, rng)
        text = TextRenamer(renaming.forms(), self.pools.protected, self.name_words)
        left = text.leftovers(example.command)
        if left:
            raise Unrenamable("a name word outside a whole name", " ".join(left))
        ids = _object_ids(example.world, renaming.objects)
        world = self._world(example.world, renaming, ids, rng)

        def value(s: str) -> str:
            return ids.get(s) or text(s)

        plan = Plan(actions=[Action(**{k: (v if k == "action" else text(v)) for k, v in a.to_dict().items()})
                             for a in example.plan.actions])
        goals = GOALS.validate_python(_deep(GOALS.dump_python(example.goals, mode="json"), value))
        paraphrase = None
        if example.paraphrase is not None:
            paraphrase = {**example.paraphrase, "original": text(str(example.paraphrase.get("original", "")))}
        return example.model_copy(update={
            "command": text(example.command), "frame": _deep(example.frame, text), "plan": plan, "goals": goals,
            "world": world, "map": _shuffled_map(_visible(world, self._renamed_shown(example, renaming)), rng),
            "hypotheses": None, "noise": None, "paraphrase": paraphrase})

    @staticmethod
    def _renamed_shown(example: Example, renaming: Renaming) -> Counter[tuple[str, str]]:
        return Counter({(renaming.places[loc], renaming.objects[obj]): n for (loc, obj), n in _shown(example).items()})

    def _world(self, world: WorldState, renaming: Renaming, ids: Mapping[str, str],
               rng: random.Random) -> WorldState:
        place = renaming.places
        xy = moved_layout(world, self.pools, rng)
        rooms = [place[r] for r in world.rooms]
        locations = [loc.model_copy(update={"name": place[loc.name], "room": place[loc.room],
                                            "x": xy[loc.name][0], "y": xy[loc.name][1]})
                     for loc in world.locations]
        rng.shuffle(rooms)
        rng.shuffle(locations)

        def at(where: str) -> str:
            return place.get(where, ids.get(where, where))  # a place, else a holder (robot, person, operator)

        objects = [o.model_copy(update={"id": ids.get(o.id, o.id), "name": renaming.objects[o.name],
                                        "category": renaming.categories[self.arena.category(o.category).name],
                                        "location": at(o.location)})
                   for o in world.objects]
        people = [p.model_copy(update={"name": renaming.people.get(p.name) if p.name else None,
                                       "location": at(p.location)}) for p in world.people]
        return world.model_copy(update={
            "arena": world.arena + RENAMED_SUFFIX, "rooms": rooms, "locations": locations,
            "objects": objects, "people": people,
            "robot_location": at(world.robot_location), "operator_location": at(world.operator_location)})

