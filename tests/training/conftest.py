"""Shared fixtures for the training tests: the tiny random Llama (built once per session, as stage
prepare_model builds it) and a small noisy training set made by the project's own generators and noise model."""
from __future__ import annotations

import dataclasses
from pathlib import Path
from typing import Any

import pytest
from omegaconf import OmegaConf

from voiceplan.datasets.example import Example

ROOT = Path(__file__).resolve().parents[2]


def compose_prompt(name: str) -> dict[str, Any]:
    """A conf/prompt entry as Hydra composes it (compact extends paper)."""
    paper = OmegaConf.load(ROOT / "conf/prompt/paper.yaml")
    merged = OmegaConf.merge(paper, OmegaConf.load(ROOT / f"conf/prompt/{name}.yaml")) if name != "paper" else paper
    cfg = OmegaConf.to_container(merged, resolve=True)
    cfg.pop("defaults", None)
    return cfg


@pytest.fixture(scope="session")
def prompt_cfg() -> dict[str, Any]:
    return compose_prompt("compact")


@pytest.fixture(scope="session")
def tiny_model_cfg(tmp_path_factory) -> dict[str, Any]:
    from voiceplan.llm.models import build_checkpoint

    cfg = OmegaConf.to_container(OmegaConf.load(ROOT / "conf/model/tiny_random.yaml"), resolve=True)
    cfg["checkpoint"] = str(tmp_path_factory.mktemp("tiny") / cfg["name"])
    build_checkpoint(cfg, cfg["checkpoint"])
    return cfg


@pytest.fixture()
def tiny(tiny_model_cfg):
    """A fresh tiny model (fp32 master weights) with the run's autocast dtype, as stage train loads it."""
    from voiceplan.llm.models import load_model, pick_dtype

    loaded = load_model(tiny_model_cfg, dtype="fp32")
    return dataclasses.replace(loaded, dtype=pick_dtype("auto"))


@pytest.fixture(scope="session")
def noisy_train() -> list[Example]:
    """What inject_noise writes to data/noisy/train.jsonl, in small: two training splits at 10 % WER plus
    catastrophic copies."""
    from voiceplan.arenas.model import load_arena
    from voiceplan.asr.noise import NoiseModel
    from voiceplan.commands.generate import generate_split

    arena = load_arena("gpsr2018")
    clean = []
    for family in ("gpsr", "egpsr"):
        examples, _ = generate_split(family, arena, 12, 0, f"{family}_train", progress=False)
        clean += examples
    model = NoiseModel(seed=0)
    return [*model.noisy_copy(clean, 0.1, 0), *model.catastrophic_examples(clean, 4, 0)]


