"""Arena definitions, loaded from the YAML files under conf/env (the Hydra `env` group).

An arena is checked as fully as a semantic map (voiceplan.planners.request) when it loads, before any planner or
model code sees it: finite coordinates and sizes (no NaN), names that are non-empty valid Unicode within
max_name_chars, at most max_rooms rooms and max_names_per_room names in one room (its locations and the
objects the arena's map puts there: arena_semantic_map), no duplicate YAML keys, no aliases. A fault is one
ArenaError line naming the file and the field; otherwise every command would be refused with a reason about
"the semantic map" the user never gave, a batch without maps would plan past the map limits, and the LLM
would fail only after loading its model.
"""
from __future__ import annotations

import os
from functools import cached_property
from pathlib import Path
from typing import Annotated, Any

import yaml
from pydantic import AfterValidator, BaseModel, ConfigDict, ValidationError, ValidationInfo, model_validator

from voiceplan.limits import Limits, default_limits, name_problem
from voiceplan.paths import conf_dir
from voiceplan.world.state import Location


def _limits(info: ValidationInfo) -> Limits:
    """The limits an arena is checked against: load_arena's (the validation context), else conf/limits."""
    given = (info.context or {}).get("limits") if isinstance(info.context, dict) else None
    return given if isinstance(given, Limits) else default_limits()


def _check_name(value: str, info: ValidationInfo) -> str:
    """A room, location, category, object, person or gesture name follows the semantic map's rule."""
    problem = name_problem(value, _limits(info))
    if problem is not None:
        raise ValueError(problem)
    return value


def _check_sentence(value: str, info: ValidationInfo) -> str:
    """A question or its answer: non-empty valid Unicode within max_chars (the hypothesis bound)."""
    problem = name_problem(value)
    limit = _limits(info).max_chars
    if problem is None and len(value) > limit:
        problem = f"has {len(value)} characters, over the limit of {limit} (max_chars in conf/limits)"
    if problem is not None:
        raise ValueError(problem)
    return value


Name = Annotated[str, AfterValidator(_check_name)]
Sentence = Annotated[str, AfterValidator(_check_sentence)]


class ArenaLocation(BaseModel):
    model_config = ConfigDict(extra="forbid", allow_inf_nan=False)
    name: Name
    room: Name
    placement: bool = False
    door: bool = False
    x: float
    y: float


class Category(BaseModel):
    model_config = ConfigDict(extra="forbid")
    name: Name
    singular: Name
    default_location: str | None = None


class ArenaObject(BaseModel):
    model_config = ConfigDict(extra="forbid", allow_inf_nan=False)
    name: Name
    category: str
    size_cm: float
    weight_g: float
    width_cm: float


class PersonName(BaseModel):
    model_config = ConfigDict(extra="forbid")
    name: Name
    gender: str | None = None


class Question(BaseModel):
    model_config = ConfigDict(extra="forbid")
    q: Sentence
    a: Sentence


class Arena(BaseModel):
    """A competition arena: the static part of every world state generated in it."""

    model_config = ConfigDict(extra="forbid")

    name: Name
    start: str
    rooms: list[Name]
    locations: list[ArenaLocation]
    categories: list[Category]
    objects: list[ArenaObject]
    names: list[PersonName]
    gestures: list[Name]
    questions: list[Question]

    @model_validator(mode="after")
    def _names_resolve(self) -> "Arena":
        """Every name an arena refers to is defined in it, so a lookup can never fail later (KeyError)."""
        rooms, locations = set(self.rooms), {loc.name for loc in self.locations}
        categories = {c.name for c in self.categories} | {c.singular for c in self.categories}
        if self.start not in locations:
            raise ValueError(f"start {self.start!r} is not one of the arena's locations")
        for loc in self.locations:
            if loc.room not in rooms:
                raise ValueError(f"location {loc.name!r} is in room {loc.room!r}, which is not in 'rooms'")
        for cat in self.categories:
            if cat.default_location is not None and cat.default_location not in locations:
                raise ValueError(f"category {cat.name!r}: default_location {cat.default_location!r} is not a location")
        for obj in self.objects:
            if obj.category not in categories:
                raise ValueError(f"object {obj.name!r} has category {obj.category!r}, which the arena does not define")
        return self

    @model_validator(mode="after")
    def _within_limits(self, info: ValidationInfo) -> "Arena":
        """The sizes check_map bounds in a map, bounded in the arena whose map it becomes (arena_semantic_map):
        rooms, and names in one room (its locations and the objects on their category's default location);
        each other list is one choice list of the grammar and the prompt, bounded like one room's names."""
        limits = _limits(info)
        if len(self.rooms) > limits.max_rooms:
            raise ValueError(f"rooms: {len(self.rooms)} rooms, over the limit of {limits.max_rooms} "
                             "(max_rooms in conf/limits)")
        for key in ("categories", "objects", "names", "gestures", "questions"):
            n = len(getattr(self, key))
            if n > limits.max_names_per_room:
                raise ValueError(f"{key}: {n} entries, over the limit of {limits.max_names_per_room} "
                                 "(max_names_per_room in conf/limits)")
        room_of = {loc.name: loc.room for loc in self.locations}
        names = {room: 0 for room in self.rooms}
        for loc in self.locations:
            names[loc.room] += 1
        for obj in self.objects:
            home = self.category(obj.category).default_location
            if home in room_of:
                names[room_of[home]] += 1
        for r, room in enumerate(self.rooms):
            if names[room] > limits.max_names_per_room:
                raise ValueError(f"rooms[{r}] ({room[:40]!r}) has {names[room]} names (its locations and the "
                                 f"objects on them), over the limit of {limits.max_names_per_room} "
                                 "(max_names_per_room in conf/limits)")
        return self

    @cached_property
    def placements(self) -> list[ArenaLocation]:
        return [loc for loc in self.locations if loc.placement]

    def location(self, name: str) -> ArenaLocation:
        for loc in self.locations:
            if loc.name == name:
                return loc
        raise KeyError(f"unknown location {name!r} in arena {self.name}")

    def category(self, name: str) -> Category:
        for cat in self.categories:
            if name in (cat.name, cat.singular):
                return cat
        raise KeyError(f"unknown category {name!r} in arena {self.name}")

    def objects_in(self, category: str) -> list[ArenaObject]:
        cat = self.category(category)
        return [o for o in self.objects if o.category == cat.name]

    def locations_in(self, room: str) -> list[ArenaLocation]:
        return [loc for loc in self.locations if loc.room == room]

    def world_locations(self, closed_doors: frozenset[str] | set[str] = frozenset()) -> list[Location]:
        """The arena's locations as a world state holds them (doors open unless listed as closed)."""
        return [Location(name=loc.name, room=loc.room, placement=loc.placement, x=loc.x, y=loc.y, door=loc.door,
                         openable=loc.door, is_open=loc.name not in closed_doors)
                for loc in self.locations]


class ArenaError(ValueError):
    """An arena file that cannot be used: the message names the file and what is wrong, in one line."""


class _NoAliasLoader(yaml.SafeLoader):
    """PyYAML's safe loader without anchors/aliases (a few hundred bytes of nested aliases, a "billion
    laughs" file, expand to gigabytes, and an arena never needs them) and without duplicate keys (PyYAML
    keeps the last one silently, so a second `x:` would override the first unseen)."""

    def compose_node(self, parent: Any, index: Any) -> Any:
        if self.check_event(yaml.AliasEvent):
            event = self.peek_event()
            raise yaml.composer.ComposerError(None, None, f"YAML aliases (*{event.anchor}) are not allowed "
                                                          "in arena files", event.start_mark)
        return super().compose_node(parent, index)

    def construct_mapping(self, node: Any, deep: bool = False) -> Any:
        seen: set[Any] = set()
        for key_node, _ in node.value:
            key = self.construct_object(key_node, deep=True)
            try:
                duplicate = key in seen
            except TypeError:  # an unhashable key: SafeLoader's own error says so
                break
            if duplicate:
                raise yaml.constructor.ConstructorError(None, None, f"duplicate key {str(key)[:40]!r}",
                                                        key_node.start_mark)
            seen.add(key)
        return super().construct_mapping(node, deep)


def read_arena_yaml(path: str | os.PathLike[str]) -> Any:
    """The YAML document of an arena file, loaded safely and without aliases; errors name the file."""
    if Path(path).is_dir():
        raise ArenaError(f"arena {os.fspath(path)}: is a directory, not a YAML file")
    with open(path, encoding="utf-8") as fh:
        try:
            return yaml.load(fh, Loader=_NoAliasLoader)  # noqa: S506 - a SafeLoader subclass
        except yaml.YAMLError as exc:
            raise ArenaError(f"arena {os.fspath(path)}: not a usable YAML file: "
                             f"{' '.join(str(exc).split())}") from None
        except UnicodeDecodeError:
            raise ArenaError(f"arena {os.fspath(path)}: not UTF-8 text") from None


def _where(loc: tuple[Any, ...]) -> str:
    """A field path as an arena file spells it: locations[3].x."""
    return "".join(f"[{p}]" if isinstance(p, int) else f".{p}" for p in loc).lstrip(".")


def _bad_text(data: Any, path: tuple[Any, ...] = ()) -> tuple[Any, ...] | None:
    """The path of the first string (key or value) holding a lone surrogate: it cannot be written as UTF-8,
    so a plan, a prompt or a grammar repeating it would fail far from the file."""
    if isinstance(data, str):
        try:
            data.encode("utf-8")
        except UnicodeEncodeError:
            return path
        return None
    if isinstance(data, dict):
        items: Any = [(k, v) for k, v in data.items()]
    elif isinstance(data, list):
        items = list(enumerate(data))
    else:
        return None
    for key, value in items:
        found = _bad_text(key, path) if isinstance(key, str) else None
        found = found if found is not None else _bad_text(value, (*path, key))
        if found is not None:
            return found
    return None


def _validate(data: Any, source: str, limits: Limits | None = None) -> Arena:
    """The arena in `data`, checked whole (the module docstring); ArenaError names `source` and the field."""
    bad = _bad_text(data)
    if bad is not None:
        raise ArenaError(f"arena {source}: {_where(bad) or 'a key'}: holds a lone surrogate (\\ud800-\\udfff), "
                         "not valid Unicode")
    try:
        return Arena.model_validate(data, context={"limits": limits or default_limits()})
    except ValidationError as exc:
        first = exc.errors()[0]
        where = _where(tuple(first["loc"]))
        error = first.get("ctx", {}).get("error") if first["type"] == "value_error" else None
        msg = str(error) if error is not None else first["msg"]  # ours, without pydantic's "Value error, "
        more = f" (and {exc.error_count() - 1} more)" if exc.error_count() > 1 else ""
        raise ArenaError(f"arena {source}: {where + ': ' if where else ''}{msg}{more}") from None


def load_arena(name_or_path: str | os.PathLike[str] | dict[str, Any], limits: Limits | None = None) -> Arena:
    """An arena from a name under conf/env, a YAML path, or an already-composed config mapping, checked
    whole against `limits` (default: conf/limits); ArenaError names the file (or arena) and the field."""
    if isinstance(name_or_path, dict):
        return _validate(name_or_path, repr(str(name_or_path.get("name", "?")))[:60], limits)
    if hasattr(name_or_path, "items"):  # an OmegaConf DictConfig
        from omegaconf import OmegaConf

        data = OmegaConf.to_container(name_or_path, resolve=True)
        return _validate(data, repr(str(data.get("name", "?")))[:60] if isinstance(data, dict) else "config", limits)
    path = Path(name_or_path)
    if path.suffix not in (".yaml", ".yml"):
        candidate = conf_dir() / "env" / f"{name_or_path}.yaml"
        if not candidate.exists():
            known = sorted(p.stem for p in (conf_dir() / "env").glob("*.yaml"))
            raise FileNotFoundError(f"unknown arena {name_or_path!r}; known arenas: {', '.join(known)}")
        path = candidate
    return _validate(read_arena_yaml(path), os.fspath(path), limits)
