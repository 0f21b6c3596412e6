"""Where each split's dataset files live (clean, noisy, spoken), and loading them: every stage and
every evaluation finds a split's data here, from the composed config."""
from __future__ import annotations

import random
from collections.abc import Sequence
from pathlib import Path

from omegaconf import DictConfig

from voiceplan.datasets.example import Example
from voiceplan.io import read_jsonl


def dataset_path(cfg: DictConfig, split: str) -> Path:
    if split in cfg.data.commands.splits:
        return Path(cfg.data.commands.out_dir) / f"{split}.jsonl"
    if split.startswith("alfred_"):
        return Path(cfg.data.alfred.out_dir) / f"{split}.jsonl"
    if split in cfg.data.operator.eval_splits or split == cfg.data.operator.train.split:
        return Path(cfg.data.operator.out_dir) / f"{split}.jsonl"
    raise ValueError(f"unknown split {split!r}")


def load_examples(path: str | Path) -> list[Example]:
    return [Example.model_validate(rec) for rec in read_jsonl(path)]


def noisy_path(cfg: DictConfig, split: str, wer: float) -> Path:
    """The eval copy of `split` at word error rate `wer` (inject_noise's output)."""
    return Path(cfg.noise.out_dir) / split / f"wer_{wer:.1f}.jsonl"


def arena_key(cfg: DictConfig, split: str) -> str:
    """Which arena a split's commands live in (`seen`, `unseen`: keys of `arenas`), or `alfred` (each scene
    its own world). The one map from split to arena: every stage and the dev evaluation ask it."""
    if split in cfg.data.commands.splits:
        return str(cfg.data.commands.splits[split].arena)
    if split in cfg.data.operator.eval_splits:
        return str(cfg.data.operator.eval_splits[split].arena)
    if split == cfg.data.operator.train.split:
        return str(cfg.data.operator.train.arena)
    return "alfred"


def split_arena(cfg: DictConfig, split: str):
    """The arena a generated split was made in (None for ALFRED: each scene is its own world)."""
    from voiceplan.arenas.model import load_arena

    key = arena_key(cfg, split)
    return None if key == "alfred" else load_arena(cfg.arenas[key])


def spoken_path(cfg: DictConfig, split: str) -> Path:
    """The spoken sample of `split` (synthesised, then recognised: the spoken stage's output)."""
    return Path(cfg.noise.spoken.out_dir) / f"{split}.jsonl"


def sample_examples(examples: Sequence[Example], size: int | None, seed: int, split: str) -> list[Example]:
    """A seeded sample of `size` examples in file order (all of them when `size` is null or larger).

    The draw depends only on the seed and the split's name (the `plan_eval` in the seed string is the name of
    the stage that first drew it, kept so every sample stays the same), so every LLM evaluation point of
    a split (each WER copy keeps its clean split's order) score the same commands and compare directly."""
    if size is None or size >= len(examples):
        return list(examples)
    rng = random.Random(f"{seed}/plan_eval/{split}")
    keep = set(rng.sample(range(len(examples)), int(size)))
    return [e for i, e in enumerate(examples) if i in keep]
