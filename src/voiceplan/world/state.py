"""World state: where everything really is when a command is given.

The semantic map in the prompt is derived from this (and may omit objects); the simulator executes
plans in it. One model serves generated GPSR worlds and ALFRED scenes.
"""
from __future__ import annotations

from typing import Literal

from pydantic import BaseModel, ConfigDict, Field

ApplianceKind = Literal["heat", "cool", "clean"]


class Location(BaseModel):
    model_config = ConfigDict(extra="forbid")

    name: str
    room: str
    placement: bool = False          # can hold objects (a surface or receptacle)
    x: float = 0.0
    y: float = 0.0
    door: bool = False               # a door the robot can open / close
    openable: bool = False           # door or container with an open/closed state
    is_open: bool = True
    appliance: ApplianceKind | None = None  # microwave (heat), fridge (cool), sink (clean)


class WorldObject(BaseModel):
    model_config = ConfigDict(extra="forbid")

    id: str
    name: str
    category: str
    location: str                    # a location name, "robot" (held), or a person id / "operator"
    size_cm: float = 10.0
    weight_g: float = 100.0
    width_cm: float = 5.0
    color: str | None = None
    toggleable: bool = False
    is_on: bool = False


class Person(BaseModel):
    model_config = ConfigDict(extra="forbid")

    id: str
    name: str | None = None
    location: str
    gender: Literal["male", "female"] | None = None
    pose: str | None = None          # sitting, standing, lying
    gesture: str | None = None       # waving, raising their left arm, ...
    color: str | None = None         # clothing colour
    garment: str | None = None       # t shirt, shirt, blouse, sweater, coat, jacket


class WorldState(BaseModel):
    model_config = ConfigDict(extra="forbid")

    arena: str
    rooms: list[str]
    locations: list[Location]
    objects: list[WorldObject] = Field(default_factory=list)
    people: list[Person] = Field(default_factory=list)
    robot_location: str
    operator_location: str
    robot_xy: tuple[float, float] | None = None  # where distances are measured from (default: robot_location)

    def location(self, name: str) -> Location | None:
        for loc in self.locations:
            if loc.name == name:
                return loc
        return None

    def room_of(self, place: str) -> str | None:
        """Room of a location name, or the name itself when it is a room."""
        if place in self.rooms:
            return place
        loc = self.location(place)
        return loc.room if loc else None
