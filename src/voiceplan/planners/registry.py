"""The planners by name: where the planner families meet, and nowhere else.

`get_planner("rule", arena, cfg=...)` builds one for the CLI, the evaluation stage and the benchmark. Each
family is one option of the conf group `conf/planner/` (its factory and whether it plans with an adapted
model), loaded by name (importlib), so only what chooses a planner by name depends on all of them. An
evaluation point depends on its own family only: the dvc.yaml deps of each `evaluate_<planner>_*` stage are
its own `conf/planner/<planner>.yaml` and the import closure of the stage with this registry narrowed to that
family and the families its entry `uses` (a planner built of others by name: the cascade) (tests/test_dvc_deps.py);
adding a planner touches no file another planner's points depend on (docs/architecture.md, "Where new work goes").
"""
from __future__ import annotations

import importlib
from dataclasses import dataclass
from typing import Any

from voiceplan.arenas.model import Arena
from voiceplan.config import conf_group, conf_options
from voiceplan.planners.base import Planner

GROUP = "planner"   # conf/planner/<name>.yaml


@dataclass(frozen=True)
class PlannerEntry:
    """How to build a family's planner and what its evaluation points are (conf/planner/<name>.yaml)."""

    factory: str            # "module:callable", called as factory(arena, cfg=..., **options) -> Planner
    adapted: bool = False   # plans with a model and an adaptation (conf/adaptation): an evaluation point names
                            # its adaptation, plans a seeded sample (eval.llm_sample) and records its model
    uses: tuple[str, ...] = ()   # the families its factory builds by name (get_planner), in its order: the code
                                 # its points run includes theirs (the cascade: rule, then llm)

    @property
    def module(self) -> str:
        return self.factory.split(":")[0]


def planner_names() -> list[str]:
    """The planner families conf/planner defines (rule, llm, ...)."""
    return conf_options(GROUP)


def planner_entry(name: str) -> PlannerEntry:
    """Family `name`'s entry; an unknown name is a ValueError listing the known ones."""
    if name not in planner_names():
        raise ValueError(f"unknown planner {name!r}; known: {', '.join(planner_names())}")
    values = conf_group(GROUP, name)
    try:
        entry = PlannerEntry(**{**values, "uses": tuple(values.get("uses") or ())})
    except TypeError as exc:
        raise ValueError(f"conf/{GROUP}/{name}.yaml: {exc}") from None
    unknown = [used for used in entry.uses if used == name or used not in planner_names()]
    if unknown:
        raise ValueError(f"conf/{GROUP}/{name}.yaml: uses {unknown[0]!r}, not another known planner; known: "
                         f"{', '.join(planner_names())}")
    return entry


def used_families(name: str) -> list[str]:
    """`name` and every family it builds by name, transitively, each once: whose code its points run."""
    found: list[str] = []
    todo = [name]
    while todo:
        family = todo.pop(0)
        if family not in found:
            found.append(family)
            todo.extend(planner_entry(family).uses)
    return found


def get_planner(name: str, arena: Arena | None, **options: Any) -> Planner:
    """Planner `name` for `arena` (None: ALFRED, each example brings its map). `options` go to the family's
    factory: `cfg` (the pipeline's configuration, default params.yaml or conf/), `limits`, and the family's
    own (the LLM's model, adapter, adaptation, drafter and decoding values)."""
    module, factory = planner_entry(name).factory.split(":")
    return getattr(importlib.import_module(module), factory)(arena, **options)


def draft_planner(name: str | None, arena: Arena | None, limits: Any = None) -> Planner | None:
    """The planner whose plans seed the LLM's drafts on the robot's path (`decoding.draft_plan`: a planner's
    name, or null for none); only a guess, which the LLM checks token by token (voiceplan.llm.decoding)."""
    return get_planner(str(name), arena, limits=limits) if name else None
