"""Word error rate, measured one way for every regime (simulated noise and real speech alike).

Its own module so that what measures (this) and what makes noise (voiceplan.asr.noise) change apart: the
spoken stage measures its recogniser's WER here and does not rerun when the noise model changes.
"""
from __future__ import annotations

import functools
import unicodedata
from collections.abc import Sequence
from typing import Any

import jiwer

from voiceplan.datasets.example import Example


@functools.lru_cache(maxsize=65536)
def normal_word(token: str) -> str:
    return "".join(ch for ch in token.lower() if not unicodedata.category(ch).startswith("P"))


def normalise_words(text: str) -> list[str]:
    """The words WER compares: lowercase, punctuation (Unicode P*) removed — jiwer's ToLowerCase +
    RemovePunctuation, applied per whitespace token."""
    return [w for w in (normal_word(t) for t in text.split()) if w]


def word_error_rate(references: Sequence[str], hypotheses: Sequence[str]) -> float:
    """Corpus WER (total edits / total reference words) measured by jiwer on normalised text."""
    if len(references) != len(hypotheses):
        raise ValueError("references and hypotheses differ in length")
    if not references:
        raise ValueError("no transcripts to measure")
    refs = [" ".join(normalise_words(r)) for r in references]
    if not all(refs):
        raise ValueError("a reference transcript is empty")
    return float(jiwer.wer(refs, [" ".join(normalise_words(h)) for h in hypotheses]))


def measure_wer(examples: Sequence[Example], first_only: bool = False) -> float:
    """Corpus WER of the examples' hypotheses against their clean `command` (all hypotheses, or the first)."""
    refs: list[str] = []
    hyps: list[str] = []
    for ex in examples:
        if not ex.hypotheses:
            raise ValueError(f"example {ex.id} has no hypotheses (noise it first)")
        for hyp in ex.hypotheses[:1] if first_only else ex.hypotheses:
            refs.append(ex.command)
            hyps.append(hyp)
    return word_error_rate(refs, hyps)


def noise_summary(examples: Sequence[Example]) -> dict[str, Any]:
    """{"wer_target", "wer_realised" (all hypotheses), "wer_first", "n", "n_hypotheses", "regime"}."""
    targets = sorted({ex.noise["wer_target"] for ex in examples
                      if ex.noise and ex.noise.get("wer_target") is not None})
    regimes = sorted({ex.noise.get("regime") for ex in examples if ex.noise})
    return {
        "wer_target": targets[0] if len(targets) == 1 else targets,
        "wer_realised": round(measure_wer(examples), 6),
        "wer_first": round(measure_wer(examples, first_only=True), 6),
        "n": len(examples),
        "n_hypotheses": sum(len(ex.hypotheses or []) for ex in examples),
        "regime": regimes[0] if len(regimes) == 1 else regimes,
    }
