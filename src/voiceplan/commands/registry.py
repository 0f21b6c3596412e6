"""Task-kind registry: each family module registers one function per task kind it can generate."""
from __future__ import annotations

import random
from collections.abc import Callable
from dataclasses import dataclass, field
from typing import Any

from voiceplan.arenas.model import Arena
from voiceplan.commands.builder import WorldBuilder
from voiceplan.plans.schema import Plan
from voiceplan.world.goals import Goal
from voiceplan.world.state import WorldState


@dataclass
class Sample:
    """What a task function returns: the command and everything needed to check a plan for it."""

    command: str
    frame: dict[str, Any]
    plan: Plan
    goals: list[Goal]
    world: WorldState


@dataclass
class TaskContext:
    arena: Arena
    rng: random.Random
    builder: WorldBuilder
    extra: dict[str, Any] = field(default_factory=dict)


TaskFn = Callable[[TaskContext], Sample]
REGISTRY: dict[str, dict[str, TaskFn]] = {}
# the family modules (voiceplan.commands.<name>), loaded by name: importing one registers its task kinds
FAMILY_MODULES: tuple[str, ...] = ("gpsr", "egpsr", "gpsr2024")


def task(family: str, kind: str) -> Callable[[TaskFn], TaskFn]:
    """Register `fn` as the generator of task kind `kind` in command family `family`."""

    def wrap(fn: TaskFn) -> TaskFn:
        kinds = REGISTRY.setdefault(family, {})
        if kind in kinds:
            raise ValueError(f"task kind {family}/{kind} registered twice")
        kinds[kind] = fn
        return fn

    return wrap


def task_kinds(family: str) -> list[str]:
    _load_families()
    if family not in REGISTRY:
        raise KeyError(f"unknown command family {family!r}; known: {', '.join(sorted(REGISTRY))}")
    return sorted(REGISTRY[family])


def _load_families() -> None:
    # Importing a family module registers its tasks.
    import importlib

    for module in FAMILY_MODULES:
        try:
            importlib.import_module(f"voiceplan.commands.{module}")
        except ModuleNotFoundError as exc:
            if exc.name != f"voiceplan.commands.{module}":
                raise
