"""Arena definitions, loaded from the YAML files under conf/env (the Hydra `env` group)."""
from __future__ import annotations

import os
from functools import cached_property
from pathlib import Path
from typing import Any

import yaml
from pydantic import BaseModel, ConfigDict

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
    with open(path, encoding="utf-8") as fh:
        return Arena.model_validate(yaml.safe_load(fh))
