"""Speech recognition and its errors.

`noise` simulates ASR errors on clean transcripts (the paper's dataset expansion, Sec. IV.B), built on
the phonetic neighbours of `phonetic`; the speech modules turn audio into N-best hypotheses.
Importing this package is cheap: the noise API below is loaded on first use.
"""
from __future__ import annotations

from typing import Any

_NOISE_API = (
    "NoiseModel", "corrupt", "hypotheses", "catastrophic", "noisy_copy", "catastrophic_examples",
    "measure_wer", "noise_summary",
)

__all__ = list(_NOISE_API)


def __getattr__(name: str) -> Any:
    if name in _NOISE_API:
        from voiceplan.asr import noise

        return getattr(noise, name)
    raise AttributeError(f"module 'voiceplan.asr' has no attribute {name!r}")
