"""Where each split's dataset files live (clean, noisy, spoken), and loading them: every stage and
every evaluation finds a split's data here, from the composed config."""
from __future__ import annotations

from pathlib import Path

from omegaconf import DictConfig

from voiceplan.datasets.example import Example
from voiceplan.io import read_jsonl


def dataset_path(cfg: DictConfig, split: str) -> Path:
    if split in cfg.data.commands.splits:
        return Path(cfg.data.commands.out_dir) / f"{split}.jsonl"
    if split.startswith("alfred_"):
        return Path(cfg.data.alfred.out_dir) / f"{split}.jsonl"
    raise ValueError(f"unknown split {split!r}")


def load_examples(path: str | Path) -> list[Example]:
    return [Example.model_validate(rec) for rec in read_jsonl(path)]


def noisy_path(cfg: DictConfig, split: str, wer: float) -> Path:
    """The eval copy of `split` at word error rate `wer` (inject_noise's output)."""
    return Path(cfg.noise.out_dir) / split / f"wer_{wer:.1f}.jsonl"


def split_arena(cfg: DictConfig, split: str):
    """The arena a generated split was made in (None for ALFRED: each scene is its own world)."""
    from voiceplan.arenas.model import load_arena

    if split in cfg.data.commands.splits:
        return load_arena(cfg.arenas[cfg.data.commands.splits[split].arena])
    return None


def spoken_path(cfg: DictConfig, split: str) -> Path:
    """The spoken sample of `split` (synthesised, then recognised: the spoken stage's output)."""
    return Path(cfg.noise.spoken.out_dir) / f"{split}.jsonl"
