"""Evaluation points: which copy of which split a planner is scored on (clean, at a WER level, spoken).

A point knows where its dataset lives (from the composed config), so every evaluation stage asks for
points, not paths, and the rule baseline and the LLM planners are scored on exactly the same files.
"""
from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

from omegaconf import DictConfig

from voiceplan.datasets.splits import dataset_path, noisy_path, spoken_path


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
        """`clean`, `wer` or `spoken`: which report table the point belongs to."""
        return "spoken" if self.spoken else "clean" if self.wer is None else "wer"

    @property
    def label(self) -> str:
        if self.spoken:
            return f"{self.split} spoken"
        return self.split if self.wer is None else f"{self.split} WER {self.wer:.1f}"

    def path(self, cfg: DictConfig) -> Path:
        """The dataset file this point reads (generate/convert, inject_noise or spoken stage output)."""
        if self.spoken:
            return spoken_path(cfg, self.split)
        if self.wer is None:
            return dataset_path(cfg, self.split)
        return noisy_path(cfg, self.split, self.wer)


def configured_points(cfg: DictConfig) -> list[EvalPoint]:
    """Every point the config asks for, in report order: the clean `eval.splits`, each of
    `noise.eval_splits` at every `noise.wer_levels`, and the spoken sample of `noise.spoken.splits`."""
    return [*(EvalPoint(split) for split in cfg.eval.splits),
            *(EvalPoint(split, float(level)) for split in cfg.noise.eval_splits for level in cfg.noise.wer_levels),
            *(EvalPoint(split, spoken=True) for split in cfg.noise.spoken.splits)]
