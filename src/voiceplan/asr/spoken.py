"""The `spoken` noise regime: speak dataset commands with espeak-ng and transcribe them with Whisper.

Where the noise simulator (voiceplan.asr.noise) perturbs text, this regime runs the real acoustic
chain on a deterministic sample of examples, so the planner can be evaluated on genuine recogniser
errors. It also measures the recogniser: WER of the first hypothesis against the clean command (after
normalisation), the oracle WER of the best of the hypotheses, and seconds per command. WER is
measured exactly as for simulated noise (voiceplan.asr.wer.word_error_rate), so the regimes compare.
"""
from __future__ import annotations

import os
import random
import re
import time
from collections.abc import Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import TYPE_CHECKING, Any

from tqdm import tqdm

from voiceplan.asr.arena_words import EntityCounts, PhraseMatcher, arena_vocabulary, entity_counts
from voiceplan.asr.wer import noise_summary, word_error_rate
from voiceplan.asr.recognize import Recognizer, Transcription
from voiceplan.asr.speech import NoiseKind, speak_to_wav
from voiceplan.datasets.example import Example

if TYPE_CHECKING:
    from voiceplan.arenas.model import Arena

_UNSAFE = re.compile(r"[^A-Za-z0-9_.-]+")


@dataclass(frozen=True)
class SpokenResult:
    """One command through synthesis and recognition."""

    text: str
    wav: Path
    transcription: Transcription
    wers: list[float]   # each hypothesis vs the command

    @property
    def wer(self) -> float:
        """WER of the first (likeliest) hypothesis."""
        return self.wers[0]


def speak_and_transcribe(
    texts: Sequence[str],
    names: Sequence[str],
    workdir: str | os.PathLike[str],
    recognizer: Recognizer,
    *,
    seed: int = 0,
    snr_db: float | None = None,
    noise: NoiseKind = "white",
    voice: str = "en-us",
    rate_wpm: int = 160,
    desc: str = "spoken",
    arena: Arena | None = None,
) -> list[SpokenResult]:
    """Synthesise each text to `workdir`/<name>.wav (noise seeded by (seed, position)) and transcribe it
    (biased to `arena`'s words when the recogniser's `bias` asks for it)."""
    out_dir = Path(workdir)
    results = []
    for pos, (text, name) in enumerate(tqdm(list(zip(texts, names, strict=True)), desc=desc, unit="cmd")):
        wav = out_dir / f"{pos:05d}-{_UNSAFE.sub('_', name)[:80]}.wav"  # position first: names never collide
        speak_to_wav(text, wav, voice=voice, rate_wpm=rate_wpm, snr_db=snr_db, noise=noise, seed=[seed, pos])
        tr = recognizer.transcribe_file(wav, arena)
        wers = [word_error_rate([text], [h]) for h in tr.hypotheses]
        results.append(SpokenResult(text=text, wav=wav, transcription=tr, wers=wers))
    return results


def summarize(results: Sequence[SpokenResult], recognizer: Recognizer, arena: Arena | None = None) -> dict[str, Any]:
    """Corpus metrics: WER of the first hypotheses, oracle WER (best hypothesis per command),
    mean number of distinct hypotheses, recognition seconds per command, and with an arena the entity
    error rates (voiceplan.asr.arena_words: its phrases the first hypothesis, and every hypothesis, lost)."""
    if not results:
        raise ValueError("no spoken commands to summarise")
    refs = [r.text for r in results]
    best = [r.transcription.hypotheses[min(range(len(r.wers)), key=r.wers.__getitem__)] for r in results]
    n = len(results)
    entities: dict[str, Any] = {}
    if arena is not None:
        vocabulary = arena_vocabulary(arena)
        matcher = PhraseMatcher(p for group in vocabulary.values() for p in group)
        counts = sum((entity_counts(matcher, r.text, r.transcription.hypotheses) for r in results), EntityCounts())
        entities = counts.rates()
    return {
        "asr_model": recognizer.model_name,
        "decoding": recognizer.decoding,
        "bias": recognizer.bias,
        **entities,
        "n": n,
        "wer": word_error_rate(refs, [r.transcription.hypotheses[0] for r in results]),
        "oracle_wer": word_error_rate(refs, best),
        "distinct_hypotheses": sum(r.transcription.distinct for r in results) / n,
        "seconds_per_command": sum(r.transcription.seconds for r in results) / n,
    }


def sample_indices(total: int, n: int, seed: int) -> list[int]:
    """A seeded sample of min(n, total) positions, in dataset order."""
    if n < 1:
        raise ValueError(f"the spoken sample size must be at least 1, got {n}")
    return sorted(random.Random(seed).sample(range(total), min(n, total)))


def transcribe_sample(
    examples: list[Example],
    n: int,
    seed: int,
    workdir: str | os.PathLike[str],
    recognizer: Recognizer,
    *,
    snr_db: float | None = None,
    noise: NoiseKind = "white",
    arena: Arena | None = None,
) -> tuple[list[Example], dict[str, Any]]:
    """Speak and transcribe a seeded sample of `n` examples (all of them when n >= len(examples)).

    Returns copies of the sampled examples with `hypotheses` (num_hypotheses, normalised, likeliest
    first) and `noise` set in the simulator's format (voiceplan.asr.noise), and the recogniser's metrics.
    noise = {"regime": "spoken", "asr_model", "decoding", "bias", "wer" (this example's first hypothesis),
    "wer_example" (its hypotheses together), "wer_corpus" (all hypotheses of the sample),
    "wer_target": None, "seed", "snr_db"}. Metrics = summarize() + noise_summary() keys
    ("wer_realised", "wer_first", "n_hypotheses", "regime") + "snr_db" and
    "synthesis_seconds_per_command" (espeak-ng and file writing).
    """
    if not examples:
        raise ValueError("no examples to speak")
    chosen = [examples[i] for i in sample_indices(len(examples), n, seed)]
    start = time.perf_counter()
    results = speak_and_transcribe(
        [ex.command for ex in chosen], [ex.id for ex in chosen], workdir, recognizer,
        seed=seed, snr_db=snr_db, noise=noise, arena=arena,
    )
    wall = time.perf_counter() - start
    corpus = word_error_rate([r.text for r in results for _ in r.wers],
                             [h for r in results for h in r.transcription.hypotheses])
    spoken = [
        ex.model_copy(update={
            "hypotheses": list(res.transcription.hypotheses),
            "noise": {
                "regime": "spoken",
                "asr_model": recognizer.model_name,
                "decoding": recognizer.decoding,
                "bias": recognizer.bias,
                "wer": round(res.wer, 6),
                "wer_example": round(sum(res.wers) / len(res.wers), 6),
                "wer_corpus": round(corpus, 6),
                "wer_target": None,
                "seed": seed,
                "snr_db": snr_db,
            },
        }, deep=True)
        for ex, res in zip(chosen, results)
    ]
    metrics = {**noise_summary(spoken), **summarize(results, recognizer, arena)}
    metrics["wer_target"] = None
    metrics["snr_db"] = snr_db
    recognition = sum(r.transcription.seconds for r in results)
    metrics["synthesis_seconds_per_command"] = (wall - recognition) / len(results)
    return spoken, metrics
