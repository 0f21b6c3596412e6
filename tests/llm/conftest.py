"""Fixtures for the LLM planner tests: the tiny random Llama (SmolLM2's tokenizer), built once per session
exactly as stage prepare_model builds it, and the prompt configs as Hydra composes them."""
from __future__ import annotations

from pathlib import Path
from typing import Any

import pytest
from omegaconf import OmegaConf

ROOT = Path(__file__).resolve().parents[2]


def conf(group: str, name: str) -> dict[str, Any]:
    """conf/<group>/<name>.yaml as Hydra composes it (its `defaults` merged first)."""
    raw = OmegaConf.load(ROOT / "conf" / group / f"{name}.yaml")
    merged = OmegaConf.create()
    for base in raw.get("defaults", []):
        if base != "_self_":
            merged = OmegaConf.merge(merged, conf(group, base))
    raw.pop("defaults", None)
    return OmegaConf.to_container(OmegaConf.merge(merged, raw), resolve=True)


@pytest.fixture(scope="session")
def paper_prompt() -> dict[str, Any]:
    return conf("prompt", "paper")


@pytest.fixture(scope="session")
def tiny_cfg(tmp_path_factory) -> dict[str, Any]:
    from voiceplan.llm.models import build_checkpoint

    cfg = conf("model", "tiny_random")
    cfg["checkpoint"] = str(tmp_path_factory.mktemp("models") / cfg["name"])
    build_checkpoint(cfg, cfg["checkpoint"])
    return cfg


@pytest.fixture(scope="session")
def tiny(tiny_cfg):
    """The tiny model in fp32 (exact comparisons between decoding paths)."""
    from voiceplan.llm.models import load_model

    return load_model(tiny_cfg, dtype="fp32")


@pytest.fixture(scope="session")
def arena():
    from voiceplan.arenas.model import load_arena

    return load_arena("robocup2024")


@pytest.fixture(scope="session")
def arena_map(arena) -> dict[str, Any]:
    from voiceplan.arenas.semantic_map import arena_semantic_map

    return arena_semantic_map(arena)
