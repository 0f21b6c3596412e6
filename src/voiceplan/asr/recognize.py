"""Whisper speech recognition that returns several transcription hypotheses, not one.

The planner's prompt holds four hypotheses (paper, Sec. III), but faster-whisper's high-level
`transcribe` returns a single text. So we use faster-whisper for what it does well (loading the
CTranslate2 model, log-Mel features, tokenizer) and call CTranslate2's Whisper decoder ourselves:

* beam search (default): `Whisper.generate(..., beam_size=B, num_hypotheses=B)`, the B final beams;
* diverse beam search (`diverse=True`, the paper's choice): voiceplan.asr.diverse_beam driven step by
  step. CTranslate2 exposes no step-wise decoder, but `generate` accepts a forced token prefix after the
  start-of-transcript prompt and returns the logits at every position with `return_logits_vocab=True`;
  one call per time step for all live beams gives the next-token distributions (`step_function`).
  Each call re-reads the encoder output for every beam, so it costs several times beam search
  (python -m voiceplan.bench.asr --diverse). The groups' best hypotheses are ranked together
  with plain beam search's best (one more cheap call): with one beam per group, group 1 is only a
  greedy search, and beam search's 1-best is usually the better first hypothesis.

Hypotheses are normalised for the planner (lower case, no punctuation) and de-duplicated; when fewer
than `num_hypotheses` distinct texts remain, the list is filled by repeating the likeliest one, so
the planner always sees four lines and repeated agreement reads as confidence. Candidates that look
like Whisper's repetition loops (gzip compression ratio above 2.4, Whisper's own threshold) are only
used when nothing else is left, and diverse decoding stops after a number of tokens proportional
to the audio's duration, because greedy groups on noisy audio otherwise loop to the length limit.
"""
from __future__ import annotations

import math
import os
import time
import zlib
from collections.abc import Mapping, Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import TYPE_CHECKING, Literal

import numpy as np

from voiceplan.asr.backend import pin_backend
from voiceplan.asr.diverse_beam import Hypothesis, Prefix, StepFn, diverse_beam_search
from voiceplan.asr.models import ResolvedModel, resolve_model
from voiceplan.asr.speech import MAX_SECONDS, SAMPLE_RATE, SpeechError, first_line, read_audio, too_long
from voiceplan.asr.text import normalize_transcript

if TYPE_CHECKING:
    from voiceplan.arenas.model import Arena

Bias = Literal["none", "hotwords", "prompt"]
BIASES: tuple[str, ...] = ("none", "hotwords", "prompt")

__all__ = ["RecognitionError", "Recognizer", "Transcription", "compression_ratio", "normalize_transcript"]


class RecognitionError(SpeechError):
    """Audio that cannot be transcribed: unreadable, too long, silent (one-line message)."""


@dataclass(frozen=True)
class Transcription:
    """What one recognition produced. `hypotheses` is what the planner gets."""

    hypotheses: list[str]      # normalised, exactly num_hypotheses, likeliest first
    raw: list[str]             # the recogniser's texts behind `hypotheses`
    scores: list[float]        # length-normalised log-probabilities of `hypotheses`
    distinct: int              # how many of `hypotheses` are distinct before filling
    no_speech_prob: float
    seconds: float             # wall time of decoding this audio (features, encoder, search)


def compression_ratio(text: str) -> float:
    """Whisper's repetition detector: bytes of text / bytes of its zlib compression."""
    data = text.encode("utf-8")
    return len(data) / len(zlib.compress(data)) if data else 0.0


def _log_softmax(logits: np.ndarray) -> np.ndarray:
    x = np.where(logits < -1e30, -np.inf, logits.astype(np.float64))  # CTranslate2 masks with -FLT_MAX
    top = x.max(axis=1, keepdims=True)
    return x - top - np.log(np.exp(x - top).sum(axis=1, keepdims=True))


class Recognizer:
    """A Whisper model loaded once, transcribing short commands into `num_hypotheses` hypotheses.

    `model` is a packaged name ("tiny.en", "base"), a local CTranslate2 directory, or a hub id
    (see voiceplan.asr.models.resolve_model). In diverse mode there are `num_hypotheses` groups of
    `beams_per_group` beams and `beam_size` is unused.
    """

    def __init__(
        self,
        model: str | os.PathLike[str] = "tiny.en",
        device: str = "cpu",
        compute_type: str = "float32",
        beam_size: int = 5,
        num_hypotheses: int = 4,
        diverse: bool = False,
        diversity_penalty: float = 1.0,
        beams_per_group: int = 1,
        cpu_threads: int = 2,
        language: str = "en",
        cache_dir: str | os.PathLike[str] | None = None,
        max_new_tokens: int = 128,
        max_tokens_per_second: float = 6.0,
        compression_ratio_threshold: float = 2.4,
        silence_rms: float = 1e-3,
        no_speech_threshold: float = 0.6,
        log_prob_threshold: float = -1.0,
        sampling_temperature: float = 0.0,
        sampling_seed: int = 0,
        bias: Bias = "none",
        prompt_template: str = "{names}; {rooms}; {locations}; {categories}; {objects}.",
        backend_env: Mapping[str, str] | None = None,
    ) -> None:
        if num_hypotheses < 1 or beam_size < 1 or beams_per_group < 1:
            raise ValueError("beam_size, num_hypotheses and beams_per_group must be at least 1")
        if bias not in BIASES:
            raise ValueError(f"bias must be one of {', '.join(BIASES)}, got {bias!r}")
        if bias == "prompt":   # a bad template is an error now, not at the first command
            from voiceplan.asr.arena_words import GROUPS, prompt_text

            prompt_text({group: [] for group in GROUPS}, prompt_template)
        self.backend = pin_backend(backend_env or {})   # before CTranslate2 loads a model: it reads them then
        import ctranslate2
        from faster_whisper import WhisperModel
        from faster_whisper.tokenizer import Tokenizer

        self.resolved: ResolvedModel = resolve_model(model, cache_dir)
        ctranslate2.set_random_seed(sampling_seed)   # read by the model's worker threads when they start
        try:
            self._whisper = WhisperModel(
                str(self.resolved.path), device=device, compute_type=compute_type,
                cpu_threads=cpu_threads, num_workers=1, local_files_only=True,
            )
        except (RuntimeError, ValueError, OSError) as exc:
            raise SpeechError(f"cannot load Whisper model from {self.resolved.path}: {first_line(exc)}") from None
        multilingual = self._whisper.model.is_multilingual
        self._tokenizer = Tokenizer(
            self._whisper.hf_tokenizer, multilingual, task="transcribe", language=language if multilingual else None
        )
        self._prompt = [*self._tokenizer.sot_sequence, self._tokenizer.no_timestamps]
        self.compute_type = compute_type
        self.cpu_threads = cpu_threads
        self.bias = bias
        self.prompt_template = prompt_template
        self._arena_prompts: dict[str, list[int]] = {}
        self.beam_size = max(beam_size, num_hypotheses)
        self.num_hypotheses = num_hypotheses
        self.diverse = diverse
        if sampling_temperature < 0 or (diverse and sampling_temperature > 0):
            raise ValueError("sampling_temperature must be >= 0, and 0 with diverse beam search")
        self.sampling_temperature = sampling_temperature
        self.sampling_seed = sampling_seed
        self.diversity_penalty = diversity_penalty
        self.beams_per_group = beams_per_group
        self.max_new_tokens = max_new_tokens
        self.max_tokens_per_second = max_tokens_per_second
        self.compression_ratio_threshold = compression_ratio_threshold
        self.silence_rms = silence_rms
        self.no_speech_threshold = no_speech_threshold
        self.log_prob_threshold = log_prob_threshold
        self._token_classes: np.ndarray | None = None

    @property
    def model_name(self) -> str:
        return self.resolved.name

    @property
    def decoding(self) -> str:
        if self.diverse:
            return "diverse_beam"
        return "sampling" if self.sampling_temperature > 0 else "beam"

    # -- public API -------------------------------------------------------------------------

    def transcribe(self, wav_path: str | os.PathLike[str], arena: Arena | None = None) -> list[str]:
        """The `num_hypotheses` normalised hypotheses for one audio file, likeliest first."""
        return self.transcribe_file(wav_path, arena).hypotheses

    def transcribe_file(self, wav_path: str | os.PathLike[str], arena: Arena | None = None) -> Transcription:
        try:
            audio = read_audio(wav_path)
        except SpeechError as exc:
            raise RecognitionError(str(exc)) from None
        return self.transcribe_audio(audio, source=Path(wav_path).name, arena=arena)

    def bias_text(self, arena: Arena) -> str | None:
        """The text this recogniser's `bias` puts before the transcript for `arena` (None: no bias)."""
        from voiceplan.asr.arena_words import arena_vocabulary, hotword_text, prompt_text

        if self.bias == "none":
            return None
        vocabulary = arena_vocabulary(arena)
        return hotword_text(vocabulary) if self.bias == "hotwords" else prompt_text(vocabulary, self.prompt_template)

    def prompt_for(self, arena: Arena | None) -> list[int]:
        """The decoder's forced prompt: Whisper's start-of-transcript sequence, after the arena's words in
        the previous-text slot when `bias` asks for them. faster-whisper builds it (`get_prompt`) exactly as its
        own `transcribe` does for `hotwords` and `initial_prompt`, truncation to half the context included."""
        if arena is None or self.bias == "none":
            return self._prompt
        if arena.name not in self._arena_prompts:
            text = self.bias_text(arena) or ""
            if self.bias == "hotwords":
                prompt = self._whisper.get_prompt(self._tokenizer, [], without_timestamps=True, hotwords=text)
            else:
                previous = self._tokenizer.encode(" " + text.strip())
                prompt = self._whisper.get_prompt(self._tokenizer, previous, without_timestamps=True)
            self._arena_prompts[arena.name] = prompt
        return self._arena_prompts[arena.name]

    def transcribe_audio(self, audio: np.ndarray, source: str = "audio", arena: Arena | None = None) -> Transcription:
        """Transcribe 16 kHz mono float audio (as voiceplan.asr.speech produces); `arena` gives the words to
        bias towards (conf/asr `bias`)."""
        from faster_whisper.audio import pad_or_trim

        start = time.perf_counter()
        audio = np.asarray(audio, dtype=np.float32).reshape(-1)
        if audio.size == 0:
            raise RecognitionError(f"{source}: no speech detected (the audio is empty)")
        if not np.all(np.isfinite(audio)):
            raise RecognitionError(f"{source}: the audio contains NaN or infinite samples")
        seconds = audio.size / SAMPLE_RATE
        if seconds > MAX_SECONDS:
            raise RecognitionError(too_long(source, seconds))
        rms = float(np.sqrt(np.mean(audio.astype(np.float64) ** 2)))
        if rms < self.silence_rms:
            raise RecognitionError(f"{source}: no speech detected (RMS {rms:.2g} below {self.silence_rms:g})")
        features = pad_or_trim(self._whisper.feature_extractor(audio))
        encoded = self._whisper.encode(features)
        prompt = self.prompt_for(arena)
        if self.diverse:
            limit = min(self.max_new_tokens, math.ceil(self.max_tokens_per_second * seconds) + 8)
            candidates, no_speech = self._diverse(encoded, limit, prompt)
        elif self.sampling_temperature > 0:
            candidates, no_speech = self._sample(encoded, prompt)
        else:
            candidates, no_speech = self._beam(encoded, prompt)
        result = self._select(candidates, no_speech, time.perf_counter() - start)
        if not result.hypotheses[0]:
            raise RecognitionError(f"{source}: no speech detected (the recogniser heard no words)")
        if no_speech > self.no_speech_threshold and result.scores[0] < self.log_prob_threshold:
            raise RecognitionError(f"{source}: no speech detected (Whisper no-speech probability {no_speech:.2f})")
        return result

    # -- decoding ---------------------------------------------------------------------------

    def _beam(self, encoded: object, prompt: list[int],
              num_hypotheses: int | None = None) -> tuple[list[tuple[str, float]], float]:
        (result,) = self._whisper.model.generate(
            encoded, [prompt], beam_size=self.beam_size, num_hypotheses=num_hypotheses or self.beam_size,
            return_scores=True, return_no_speech_prob=True, max_length=self._whisper.max_length,
        )
        texts = [self._tokenizer.decode(ids) for ids in result.sequences_ids]
        return list(zip(texts, map(float, result.scores))), float(result.no_speech_prob)

    def _sample(self, encoded: object, prompt: list[int]) -> tuple[list[tuple[str, float]], float]:
        """Beam search's best, then temperature samples (twice num_hypotheses, so that de-duplication
        leaves enough), likeliest first. CTranslate2 seeds each worker thread's generator once, when it first
        samples (the seed is set before the model's threads start), so a recogniser's samples are the same
        for the same audio in the same order: the stage's outputs repeat, a command's samples depend on
        the commands transcribed before it."""
        beam_best, no_speech = self._beam(encoded, prompt, num_hypotheses=1)
        (result,) = self._whisper.model.generate(
            encoded, [prompt], beam_size=1, num_hypotheses=2 * self.num_hypotheses, sampling_topk=0,
            sampling_temperature=self.sampling_temperature, return_scores=True, max_length=self._whisper.max_length,
        )
        samples = [(self._tokenizer.decode(ids), float(score))
                   for ids, score in zip(result.sequences_ids, result.scores)]
        return beam_best + sorted(samples, key=lambda c: -c[1]), no_speech

    def step_function(self, encoded: object, prompt: list[int] | None = None) -> StepFn:
        """Next-token log-probabilities for batches of token prefixes, from CTranslate2's decoder.

        `generate` forces a prefix given after the start-of-transcript prompt and, with
        `return_logits_vocab=True`, returns the (suppression-processed) logits at every position:
        row t is the distribution after a t-token prefix. The encoder output is replicated per prefix.
        """
        import ctranslate2

        prompt = prompt or self._prompt
        memory = np.array(encoded)  # [1, frames, d_model]
        replicated: dict[int, ctranslate2.StorageView] = {}

        def step(prefixes: Sequence[Prefix], t: int) -> np.ndarray:
            n = len(prefixes)
            if n not in replicated:
                replicated[n] = ctranslate2.StorageView.from_array(np.ascontiguousarray(np.repeat(memory, n, axis=0)))
            # How max_length counts the prompt and prefix is undocumented and varies with the prompt
            # (measured on ctranslate2 4.9); len(prompt) + 2(t+1) always gave >= t+1 rows, at the
            # price of a greedy step or two more than needed. suppress_blank applies to the first
            # generated position, so only at t == 0 (else end-of-text would be masked at row t).
            results = self._whisper.model.generate(
                replicated[n], [prompt + list(p) for p in prefixes], beam_size=1,
                max_length=min(len(prompt) + 2 * (t + 1), self._whisper.max_length), return_logits_vocab=True,
                suppress_blank=(t == 0),
            )
            rows = []
            for r in results:
                logits = r.logits[0]
                if len(logits) <= t:
                    raise SpeechError("this ctranslate2 version does not return per-step logits; diverse decoding needs 4.x")
                rows.append(np.asarray(logits[t], dtype=np.float32))
            return _log_softmax(np.stack(rows))

        return step

    def _diverse(self, encoded: object, max_new_tokens: int,
                 prompt: list[int]) -> tuple[list[tuple[str, float]], float]:
        groups = diverse_beam_search(
            self.step_function(encoded, prompt), eos_id=self._tokenizer.eot, num_groups=self.num_hypotheses,
            beams_per_group=self.beams_per_group, diversity_penalty=self.diversity_penalty,
            max_new_tokens=max_new_tokens, token_class=self._classes(),
        )
        # Each group's best (the diverse set) and plain beam search's best, likeliest first: with one
        # beam per group, group 1 is greedy search, which beam search usually beats. Then the groups'
        # runners-up as reserves.
        beam_best, no_speech = self._beam(encoded, prompt, num_hypotheses=1)
        bests = sorted([(self._decode(g[0]), g[0].score) for g in groups if g] + beam_best, key=lambda c: -c[1])
        reserves = sorted((h for g in groups for h in g[1:]), key=lambda h: -h.score)
        return bests + [(self._decode(h), h.score) for h in reserves], no_speech

    def _decode(self, hyp: Hypothesis) -> str:
        return self._tokenizer.decode([t for t in hyp.tokens if t < self._tokenizer.eot])

    def _classes(self) -> np.ndarray:
        """Token id -> class of tokens that read the same after normalisation (for the diversity term)."""
        if self._token_classes is None:
            tok = self._whisper.hf_tokenizer
            size = tok.get_vocab_size(with_added_tokens=True)
            eot = self._tokenizer.eot
            texts = tok.decode_batch([[i] for i in range(eot)], skip_special_tokens=False)
            index: dict[str, int] = {"": 0}  # punctuation/whitespace-only tokens share one class
            classes = np.empty(size, dtype=np.int64)
            for i, text in enumerate(texts):
                classes[i] = index.setdefault(normalize_transcript(text), len(index))
            classes[eot:] = np.arange(len(index), len(index) + size - eot)  # special tokens: their own
            # (the model's output layer may be wider than the tokenizer; diverse_beam pads the rest)
            self._token_classes = classes
        return self._token_classes

    def _select(self, candidates: list[tuple[str, float]], no_speech: float, seconds: float) -> Transcription:
        seen: dict[str, tuple[str, float]] = {}
        loops = [c for c in candidates if compression_ratio(c[0]) > self.compression_ratio_threshold]
        fine = [c for c in candidates if c not in loops]
        for raw, score in fine + loops:
            norm = normalize_transcript(raw)
            if norm and norm not in seen:
                seen[norm] = (raw, score)
        picked = list(seen.items())[: self.num_hypotheses]
        if not picked:
            picked = [("", (candidates[0][0] if candidates else "", float("-inf")))]
        distinct = len(picked)
        picked += [picked[0]] * (self.num_hypotheses - distinct)
        return Transcription(
            hypotheses=[norm for norm, _ in picked],
            raw=[raw for _, (raw, _) in picked],
            scores=[score for _, (_, score) in picked],
            distinct=distinct if picked[0][0] else 0,
            no_speech_prob=no_speech,
            seconds=seconds,
        )
