"""Reference resolution over one world (docs/actions.md, "Resolving references").

`WorldIndex` holds a world's static facts (which room a location is in, what each object and person looks
like) and answers "which instances does this reference match?". It never holds the changing state: where
things are now lives in the Petri net's marking, and callers pass it in.

Why a second implementation: the simulator judges the plans that the generators' ground truth and the
planners produce, so it must not share their code (`voiceplan.language.refs`); a bug there would then pass
unnoticed on both sides. It is deliberately independent and more lenient (normalised spelling, plurals,
filler words, a colour alone, gender words as references), since an LLM planner may word a reference
differently. tests/test_reference_matching.py holds one table of cases that both must agree on.
"""
from __future__ import annotations

from collections.abc import Iterable, Mapping
from functools import cached_property, lru_cache

from voiceplan.plans.schema import OPERATOR
from voiceplan.sim.vocabulary import norm, vocabulary
from voiceplan.world.state import Person, WorldObject, WorldState

ROBOT = "robot"  # WorldObject.location of an object the robot holds


def here(place: str, carried: Iterable[tuple[str, str]]) -> str:
    """Where `place` really is: a movable receptacle's location is wherever its object is (followed
    through nesting); any other place is itself."""
    where = {loc: at for loc, at in carried}  # iterate tokens: dict(MultiSet) would give multiplicities
    for _ in range(len(where) + 1):
        if place not in where:
            break
        place = where[place]
    return place


def chain(place: str, carried: Iterable[tuple[str, str]]) -> list[str]:
    """`place`, then the places holding it: ["butterknife's mug", "countertop"] for something in the mug."""
    where = {loc: at for loc, at in carried}  # iterate tokens: dict(MultiSet) would give multiplicities
    out = [place]
    for _ in range(len(where)):
        if out[-1] not in where:
            break
        out.append(where[out[-1]])
    return out


class WorldError(ValueError):
    """A world state that cannot be simulated (a dangling name): the dataset is broken, not the plan."""


@lru_cache(maxsize=65536)
def _forms(oid: str, name: str, category: str) -> frozenset[str]:
    """The spellings that denote an instance: its id, its name and its category, plural or singular."""
    v = vocabulary()
    name, cat = norm(name), norm(category)
    return frozenset({norm(oid), name, v.singular(name), cat, v.singular(cat)})


class WorldIndex:
    """Static facts of one world, with memoised reference matching."""

    def __init__(self, world: WorldState) -> None:
        self.world = world
        self.rooms: tuple[str, ...] = tuple(world.rooms)
        self.locations = {loc.name: loc for loc in world.locations}
        self.room_of: dict[str, str] = {room: room for room in self.rooms}
        self.room_of.update({loc.name: loc.room for loc in world.locations})
        # normalised spelling -> canonical name; a location wins over a room spelled the same
        self._place_key = {norm(room): room for room in self.rooms}
        self._place_key.update({norm(loc.name): loc.name for loc in world.locations})
        self.objects: dict[str, WorldObject] = {o.id: o for o in world.objects}
        operator = Person(id=OPERATOR, location=world.operator_location)
        self.people: dict[str, Person] = {p.id: p for p in world.people}
        self.people.setdefault(OPERATOR, operator)
        self._object_forms = {o.id: _forms(o.id, o.name, o.category) for o in world.objects}
        # movable receptacles: a location named like an object id is that object (ALFRED's bowl, mug)
        self.carriers: frozenset[str] = frozenset(name for name in self.locations if name in self.objects)
        self._object_memo: dict[str, tuple[str, ...]] = {}
        self._person_memo: dict[tuple[str, str], tuple[str, ...]] = {}
        self.validate()

    # ---- places -------------------------------------------------------------------------------
    def place(self, name: str | None) -> str | None:
        """Canonical location or room name for a spelling, else None."""
        return self._place_key.get(norm(name)) if name else None

    def is_room(self, name: str) -> bool:
        return name in self.room_of and self.room_of[name] == name and name not in self.locations

    @cached_property
    def scope_pairs(self) -> frozenset[tuple[str, str]]:
        """(viewpoint, place) pairs: from `viewpoint` the robot perceives what is at `place`.

        At a location: that location (and people standing in its room without a location).
        In a room: every location of the room, and the room itself.
        """
        pairs = {(room, room) for room in self.rooms}
        for loc in self.world.locations:
            pairs |= {(loc.name, loc.name), (loc.room, loc.name), (loc.name, loc.room)}
        return frozenset(pairs)

    @cached_property
    def order(self) -> dict[str, int]:
        """Position of each object and person in the world's lists: the tie-break between equal candidates."""
        positions = {oid: i for i, oid in enumerate(self.objects)}
        positions.update({pid: i for i, pid in enumerate(self.people)})
        return positions

    def in_scope(self, where: str, viewpoint: str) -> bool:
        return (viewpoint, where) in self.scope_pairs

    def satisfies(self, place: str | None, target: str) -> bool:
        """Whether being at `place` counts as being at `target` (a location, or a room containing it)."""
        if place is None:
            return False
        canon = self.place(target) or target
        return place == canon or (self.is_room(canon) and self.room_of.get(place) == canon)

    def validate(self) -> None:
        names = [loc.name for loc in self.world.locations]
        dup = sorted({n for n in names if names.count(n) > 1})
        if dup:
            raise WorldError(f"duplicate location names: {dup}")
        for loc in self.world.locations:
            if loc.room not in self.rooms:
                raise WorldError(f"location {loc.name!r} is in unknown room {loc.room!r}")
        for what, where in (("robot_location", self.world.robot_location),
                            ("operator_location", self.world.operator_location)):
            if where not in self.room_of:
                raise WorldError(f"{what} {where!r} is not a location or room of the world")
        for p in self.world.people:
            if p.location not in self.room_of:
                raise WorldError(f"person {p.id!r} is at unknown place {p.location!r}")
        holders = set(self.people) | {ROBOT}
        for o in self.world.objects:
            if o.location not in self.room_of and o.location not in holders:
                raise WorldError(f"object {o.id!r} is at unknown place {o.location!r}")
        for c in self.carriers:
            if c in chain(self.objects[c].location, self.initial_carried):
                raise WorldError(f"movable receptacle {c!r} is inside itself")
        held = [o.id for o in self.world.objects if o.location == ROBOT]
        if len(held) > 1:
            raise WorldError(f"the robot holds more than one object: {held}")

    # ---- objects ------------------------------------------------------------------------------
    def objects_matching(self, ref: str) -> tuple[str, ...]:
        """Ids (world order) of the instances a name / category / `object` reference matches.

        The simulator's own rule, independent of `voiceplan.language.refers_to_object` (see the module doc)."""
        key = norm(ref)
        hit = self._object_memo.get(key)
        if hit is None:
            v = vocabulary()
            if key in v.object_words:
                hit = tuple(self.objects)
            else:
                forms = {key, v.singular(key)}
                hit = tuple(oid for oid, f in self._object_forms.items() if forms & f)
            self._object_memo[key] = hit
        return hit

    def object_matches(self, oid: str, ref: str) -> bool:
        return oid in self.objects_matching(ref)

    def select_by_info(self, ids: Iterable[str], info: str | None) -> list[str]:
        """Instances that fit `object_info`: a superlative keeps the extreme one, a colour the ones of that colour."""
        ids = list(ids)
        key = norm(info)
        if not key:
            return ids
        sup = vocabulary().superlatives.get(key)
        if sup is not None:
            if not ids:
                return []
            values = [getattr(self.objects[i], sup.field) for i in ids]
            best = max(values) if sup.largest else min(values)
            return [ids[values.index(best)]]
        return [i for i in ids if norm(self.objects[i].color) == key]

    def object_name(self, oid: str) -> str:
        obj = self.objects.get(oid)
        return obj.name if obj else oid

    # ---- people -------------------------------------------------------------------------------
    def person_matches_ref(self, pid: str, ref: str | None) -> bool:
        key = norm(ref)
        if key == OPERATOR:
            return pid == OPERATOR
        if pid == OPERATOR:
            return False
        if not key or key in vocabulary().anyone_words:
            return True
        person = self.people[pid]
        if key in vocabulary().genders:  # "a woman": anyone of that gender
            return person.gender == vocabulary().genders[key]
        return key == norm(pid) or (person.name is not None and key == norm(person.name))

    def person_info_matches(self, pid: str, info: str | None) -> bool:
        """`person_info` as a filter: a gender word, a pose, a gesture, or clothing
        ("blue t shirt", "t shirt", or the colour alone). The simulator's own rule, independent of
        `voiceplan.language.person_info_matches` (see the module doc)."""
        v = vocabulary()
        key = norm(info)
        if not key:
            return True
        p = self.people[pid]
        if key in v.genders:
            return p.gender == v.genders[key]
        plain = v.plain(key)
        candidates = [p.pose, p.gesture, p.garment, p.color]
        if p.color and p.garment:
            candidates.append(f"{p.color} {p.garment}")
        return any(c is not None and v.plain(c) == plain for c in candidates)

    def people_matching(self, ref: str | None, info: str | None = None) -> tuple[str, ...]:
        key = (norm(ref), norm(info))
        hit = self._person_memo.get(key)
        if hit is None:
            hit = tuple(pid for pid in self.people
                        if self.person_matches_ref(pid, ref) and self.person_info_matches(pid, info))
            self._person_memo[key] = hit
        return hit

    def is_person_ref(self, ref: str) -> bool:
        """Whether a bare reference (no variable) names people rather than objects."""
        key, v = norm(ref), vocabulary()
        return (key == OPERATOR or key in v.anyone_words or v.singular(key) in v.anyone_words or key in v.genders
                or any(p.name is not None and norm(p.name) == key for p in self.people.values()))

    def person_name(self, pid: str) -> str:
        if pid == OPERATOR:
            return OPERATOR
        p = self.people.get(pid)
        return (p.name if p and p.name else pid)

    def person_attribute(self, pid: str, attr: str) -> str:
        p = self.people.get(pid)
        if p is None:
            return "unknown"
        if attr == "clothing":
            return " ".join(x for x in (p.color, p.garment) if x) or "unknown"
        if attr == "all":
            attrs = ("name", "gender", "pose", "gesture", "clothing")
            return ", ".join(f"{a}: {self.person_attribute(pid, a)}" for a in attrs)
        value = getattr(p, attr, None)
        return str(value) if value else "unknown"

    def object_attribute(self, oid: str, attr: str) -> str:
        o = self.objects.get(oid)
        if o is None:
            return "unknown"
        fields = {"name": o.name, "category": o.category, "color": o.color, "size": f"{o.size_cm:g} cm",
                  "weight": f"{o.weight_g:g} g", "width": f"{o.width_cm:g} cm"}
        if attr == "all":
            return ", ".join(f"{k}: {v}" for k, v in fields.items() if v)
        return str(fields.get(attr) or "unknown")

    # ---- counting -----------------------------------------------------------------------------
    @cached_property
    def initial_carried(self) -> tuple[tuple[str, str], ...]:
        return tuple((c, self.objects[c].location) for c in sorted(self.carriers))

    @cached_property
    def initial_object_where(self) -> dict[str, str]:
        """Where each object really is at the start (inside a movable receptacle: where that is)."""
        return {o.id: here(o.location, self.initial_carried) for o in self.world.objects}

    @cached_property
    def initial_person_where(self) -> dict[str, str]:
        return {pid: p.location for pid, p in self.people.items()}

    def count_set(self, kind: str, ref: str, info: str | None, viewpoint: str | None,
                  where: Mapping[str, str]) -> tuple[str, ...]:
        """Sorted ids of the `kind` ("object"/"person") entities matching ref+info in scope of `viewpoint`
        (None: anywhere), with `where` giving each entity's current place."""
        ids = self.people_matching(ref, info) if kind == "person" else self.objects_matching(ref)
        in_scope = [i for i in ids if i in where and (viewpoint is None or self.in_scope(where[i], viewpoint))]
        if kind == "object":
            in_scope = self.select_by_info(in_scope, info)
        return tuple(sorted(in_scope))

    # ---- knowledge-base values ----------------------------------------------------------------
    def render(self, value: tuple) -> str:
        """What the robot says for a variable's value."""
        kind = value[0]
        if kind == "object":
            return self.object_name(value[1])
        if kind == "person":
            return self.person_name(value[1])
        if kind == "count":
            return str(len(value[2]))
        if kind == "attribute":
            _, attr, entity_kind, eid = value
            return self.person_attribute(eid, attr) if entity_kind == "person" else self.object_attribute(eid, attr)
        if kind == "answer":
            return f"{self.person_name(value[1])}'s answer"
        return str(value)
