"""Commands spoken in several voices and speaking rates, then recognised: real recogniser output for training.

Why (issue 37): a planner trained only on the noise simulator's errors meets other errors on the robot, where
Whisper hears "sprite" as "spright" and merges or drops short words. `transcribe_voiced` gives each sampled
command one voice and one rate (cycling through every pair in sample order, so each pair is equally common),
speaks it with espeak-ng and keeps the recogniser's four hypotheses, in the noise format of the spoken
regime (voiceplan.asr.spoken) with the voice and rate added; `heard_copies` puts them back on the examples. The evaluation's spoken sample
(one voice, one rate) stays a separate regime.
"""
from __future__ import annotations

import os
from collections import defaultdict
from collections.abc import Sequence
from pathlib import Path
from typing import TYPE_CHECKING, Any

from voiceplan.asr.recognize import Recognizer
from voiceplan.asr.spoken import SpokenResult, speak_and_transcribe, summarize
from voiceplan.datasets.example import Example

if TYPE_CHECKING:
    from voiceplan.arenas.model import Arena

SPOKEN_SUFFIX = "#spoken"   # a recognised copy's id: <command id>#spoken (datasets.dev_slice.base_id names the command)


def voice_plan(n: int, voices: Sequence[str], rates_wpm: Sequence[int]) -> list[tuple[str, int]]:
    """The (voice, rate) of each of `n` commands: every pair in turn, so each pair speaks n / pairs commands."""
    if not voices or not rates_wpm:
        raise ValueError("recognised training needs at least one voice and one speaking rate")
    pairs = [(str(v), int(r)) for r in rates_wpm for v in voices]
    return [pairs[i % len(pairs)] for i in range(n)]


def transcribe_voiced(
    examples: Sequence[Example],
    voices: Sequence[str],
    rates_wpm: Sequence[int],
    seed: int,
    workdir: str | os.PathLike[str],
    recognizer: Recognizer,
    *,
    arena: Arena | None = None,
    desc: str = "recognised",
) -> tuple[list[dict[str, Any]], dict[str, Any]]:
    """What the recogniser heard for each of `examples` (in input order) and its metrics, overall and by
    voice and rate (voiceplan.asr.spoken.summarize, timings included: the caller keeps them out of committed
    files). A record is {"id": "<id>#spoken", "source_id", "split", "hypotheses", "noise"}: the command,
    plan and world stay in the split's file (`heard_copies` joins them), so the records are small enough
    to commit."""
    if not examples:
        raise ValueError("no examples to speak")
    assignment = voice_plan(len(examples), voices, rates_wpm)
    by_pair: dict[tuple[str, int], list[int]] = defaultdict(list)
    for pos, pair in enumerate(assignment):
        by_pair[pair].append(pos)
    results: dict[int, SpokenResult] = {}
    for (voice, rate), positions in by_pair.items():
        group = [examples[p] for p in positions]
        heard = speak_and_transcribe([e.command for e in group], [e.id for e in group],
                                     Path(workdir) / f"{voice}-{rate}", recognizer, seed=seed, voice=voice,
                                     rate_wpm=rate, desc=f"{desc} {voice} {rate} wpm", arena=arena)
        results.update(zip(positions, heard, strict=True))
    out = []
    for pos, example in enumerate(examples):
        res, (voice, rate) = results[pos], assignment[pos]
        out.append({
            "id": f"{example.id}{SPOKEN_SUFFIX}", "source_id": example.id, "split": example.split,
            "hypotheses": list(res.transcription.hypotheses),
            "noise": {"regime": "spoken", "asr_model": recognizer.model_name, "decoding": recognizer.decoding,
                      "bias": recognizer.bias, "voice": voice, "rate_wpm": rate, "wer": round(res.wer, 6),
                      "wer_example": round(sum(res.wers) / len(res.wers), 6), "wer_target": None, "seed": seed},
        })
    ordered = [results[p] for p in range(len(examples))]
    metrics: dict[str, Any] = {**summarize(ordered, recognizer, arena), "by_voice": {}}
    for (voice, rate), positions in sorted(by_pair.items()):
        metrics["by_voice"][f"{voice} {rate}"] = summarize([results[p] for p in positions], recognizer, arena)
    return out, metrics


def heard_copies(records: Sequence[dict[str, Any]], examples: Sequence[Example]) -> list[Example]:
    """The recognised copies: each record's hypotheses and noise on the example it was made from."""
    by_id = {e.id: e for e in examples}
    out = []
    for record in records:
        source = by_id.get(str(record["source_id"]))
        if source is None:
            raise ValueError(f"recognised record {record['id']}: no command {record['source_id']} in its split")
        out.append(source.model_copy(update={"id": str(record["id"]), "hypotheses": list(record["hypotheses"]),
                                             "noise": dict(record["noise"])}, deep=True))
    return out
