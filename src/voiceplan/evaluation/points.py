"""Evaluation points: which copy of which split a planner is scored on (clean, at a WER level, spoken).

A point knows where its dataset lives (from the composed config), how many of its commands an LLM plans and
how its files are named, so the one point stage (`evaluate`) asks for points, not paths, and the rule
baseline and the LLM planners are scored on exactly the same files.
"""
from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass
from pathlib import Path

from omegaconf import DictConfig

from voiceplan.datasets.splits import dataset_path, noisy_path, spoken_path
from voiceplan.reporting.reported import CLEAN, SPOKEN


@dataclass(frozen=True)
class EvalPoint:
    """One split as the planner hears it: clean (`wer` None), at a simulated WER, or spoken."""

    split: str
    wer: float | None = None
    spoken: bool = False

    def __post_init__(self) -> None:
        if self.spoken and self.wer is not None:
            raise ValueError(f"{self.split}: a spoken point has the recogniser's errors, not a simulated WER")
        if self.wer is not None and not 0.0 <= self.wer <= 1.0:
            raise ValueError(f"{self.split}: WER {self.wer} is outside [0, 1]")

    @property
    def kind(self) -> str:
        """`clean`, `wer` or `spoken`: which copy of the split the point reads."""
        return SPOKEN if self.spoken else CLEAN if self.wer is None else "wer"

    @property
    def level(self) -> float | str:
        """The `wer` field of the point's metrics file (and MLflow param): the level, `clean` or `spoken`."""
        return self.kind if self.wer is None else self.wer

    @property
    def label(self) -> str:
        if self.spoken:
            return f"{self.split} spoken"
        return self.split if self.wer is None else f"{self.split} WER {self.wer:.1f}"

    def name(self, planner: str, adaptation: str) -> str:
        """`<planner>-<adaptation>/<split>-wer_<level>` (or `-clean`, `-spoken`): the point's files and run name."""
        level = self.kind if self.wer is None else f"wer_{self.wer:.1f}"
        return f"{planner}-{adaptation}/{self.split}-{level}"

    def path(self, cfg: DictConfig) -> Path:
        """The dataset file this point reads (generate/convert/make_operator, inject_noise or spoken output)."""
        if self.spoken:
            return spoken_path(cfg, self.split)
        if self.wer is None:
            return dataset_path(cfg, self.split)
        return noisy_path(cfg, self.split, self.wer)

    def llm_sample(self, cfg: DictConfig) -> int | None:
        """How many of the point's commands an LLM plans (`eval.llm_sample`: a seeded draw per split, the same
        commands at every point of a split); None: all. The spoken sample is a sample already."""
        if self.spoken:
            return None
        sizes = cfg.eval.llm_sample
        size = (sizes.operator if self.split in cfg.eval.operator_splits else sizes.clean) if self.wer is None \
            else sizes.wer
        if isinstance(size, Mapping):   # split -> size; a split not named: all
            size = size.get(self.split)
        return None if size is None else int(size)
