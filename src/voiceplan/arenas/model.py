"""Arena definitions, loaded from the YAML files under conf/env (the Hydra `env` group)."""
from __future__ import annotations

import os
from functools import cached_property
from pathlib import Path
from typing import Any

import yaml
from pydantic import BaseModel, ConfigDict, ValidationError, model_validator

from voiceplan.paths import conf_dir
from voiceplan.world.state import Location


class ArenaLocation(BaseModel):
    model_config = ConfigDict(extra="forbid")
    name: str
    room: str
    placement: bool = False
    door: bool = False
    x: float
    y: float


class Category(BaseModel):
    model_config = ConfigDict(extra="forbid")
    name: str
    singular: str
    default_location: str | None = None


class ArenaObject(BaseModel):
    model_config = ConfigDict(extra="forbid")
    name: str
    category: str
    size_cm: float
    weight_g: float
    width_cm: float


class PersonName(BaseModel):
    model_config = ConfigDict(extra="forbid")
    name: str
    gender: str | None = None


class Question(BaseModel):
    model_config = ConfigDict(extra="forbid")
    q: str
    a: str


class Arena(BaseModel):
    """A competition arena: the static part of every world state generated in it."""

    model_config = ConfigDict(extra="forbid")

    name: str
    start: str
    rooms: list[str]
    locations: list[ArenaLocation]
    categories: list[Category]
    objects: list[ArenaObject]
    names: list[PersonName]
    gestures: list[str]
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
    """PyYAML's safe loader without anchors/aliases: a few hundred bytes of nested aliases (a "billion
    laughs" file) expand to gigabytes, and an arena never needs them."""

    def compose_node(self, parent: Any, index: Any) -> Any:
        if self.check_event(yaml.AliasEvent):
            event = self.peek_event()
            raise yaml.composer.ComposerError(None, None, f"YAML aliases (*{event.anchor}) are not allowed "
                                                          "in arena files", event.start_mark)
        return super().compose_node(parent, index)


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


def _validate(data: Any, source: str) -> Arena:
    try:
        return Arena.model_validate(data)
    except ValidationError as exc:
        first = exc.errors()[0]
        where = ".".join(str(p) for p in first["loc"])
        more = f" (and {exc.error_count() - 1} more)" if exc.error_count() > 1 else ""
        raise ArenaError(f"arena {source}: {where + ': ' if where else ''}{first['msg']}{more}") from None


def load_arena(name_or_path: str | os.PathLike[str] | dict[str, Any]) -> Arena:
    """An arena from a name under conf/env, a YAML path, or an already-composed config mapping."""
    if isinstance(name_or_path, dict):
        return Arena.model_validate(name_or_path)
    if hasattr(name_or_path, "items"):  # an OmegaConf DictConfig
        from omegaconf import OmegaConf

        return Arena.model_validate(OmegaConf.to_container(name_or_path, resolve=True))
    path = Path(name_or_path)
    if path.suffix not in (".yaml", ".yml"):
        candidate = conf_dir() / "env" / f"{name_or_path}.yaml"
        if not candidate.exists():
            known = sorted(p.stem for p in (conf_dir() / "env").glob("*.yaml"))
            raise FileNotFoundError(f"unknown arena {name_or_path!r}; known arenas: {', '.join(known)}")
        path = candidate
    return _validate(read_arena_yaml(path), os.fspath(path))
