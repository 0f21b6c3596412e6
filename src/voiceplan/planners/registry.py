"""The planners by name, for the CLI and the rule-planner stages: `get_planner("rule", arena)`.

Why its own module: the registry loads its planners by name (importlib), so whatever imports it depends on
every planner. Kept apart from planners.base, a stage that plans with the rule parser does not depend on the
LLM code, nor the LLM stages on the rule parser (the dvc.yaml deps are each stage's import closure).
"""
from __future__ import annotations

import importlib
from typing import Any

from voiceplan.arenas.model import Arena
from voiceplan.planners.base import Planner

# planner name -> "module:factory"; a factory takes (arena, **options)
PLANNERS: dict[str, str] = {
    "rule": "voiceplan.planners.rule.planner:RulePlanner",
    "llm": "voiceplan.planners.llm:llm_planner",
}


def get_planner(name: str, arena: Arena, **options: Any) -> Planner:
    if name not in PLANNERS:
        raise ValueError(f"unknown planner {name!r}; known: {', '.join(sorted(PLANNERS))}")
    module, factory = PLANNERS[name].split(":")
    return getattr(importlib.import_module(module), factory)(arena, **options)


def draft_planner(name: str | None, arena: Arena, limits: Any = None) -> Planner | None:
    """The planner whose plans seed the LLM's drafts on the robot's path (`decoding.draft_plan`: a planner's
    name, or null for none); only a guess, which the LLM checks token by token (voiceplan.llm.decoding)."""
    return get_planner(str(name), arena, limits=limits) if name else None
