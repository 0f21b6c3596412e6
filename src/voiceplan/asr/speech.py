"""Speech audio for the spoken-command path: synthesis with espeak-ng, noise, reading and resampling.

Everything here works on 16 kHz mono float32 arrays, the rate Whisper's feature extractor expects.
espeak-ng is an external program (Debian package `espeak-ng`); it writes 22,050 Hz audio that stops
right at the last phoneme, so we resample and pad silence on both sides (recognisers clip the first and
last words otherwise). Noise is seeded, so the same text, settings and seed give byte-identical WAVs.
"""
from __future__ import annotations

import io
import math
import os
import shutil
import subprocess
import tempfile
from collections.abc import Sequence
from pathlib import Path
from typing import Literal

import numpy as np
import soundfile as sf

from voiceplan.io import atomic_path

SAMPLE_RATE = 16_000
MAX_SECONDS = 30.0  # one Whisper window; voice commands are far shorter
ESPEAK = "espeak-ng"
NoiseKind = Literal["white", "pink"]


class SpeechError(ValueError):
    """Bad audio, text or tooling in the speech front end; the message is one line for the user."""


def first_line(error: BaseException | str) -> str:
    """The first line of an error message (our errors are one line), or the error's type name."""
    text = str(error).strip()
    return text.splitlines()[0] if text else type(error).__name__


def espeak_available() -> bool:
    return shutil.which(ESPEAK) is not None


def resample(audio: np.ndarray, orig_sr: int, target_sr: int = SAMPLE_RATE) -> np.ndarray:
    """Band-limited resampling: scipy's polyphase filter when scipy is installed, else an FFT resample."""
    if orig_sr == target_sr or audio.size == 0:
        return audio.astype(np.float32, copy=False)
    try:
        from scipy.signal import resample_poly
    except ImportError:
        n_out = int(round(audio.size * target_sr / orig_sr))
        spectrum = np.fft.rfft(audio.astype(np.float64))
        keep = n_out // 2 + 1
        out_spec = np.zeros(keep, dtype=np.complex128)
        n = min(keep, spectrum.size)
        out_spec[:n] = spectrum[:n]
        return (np.fft.irfft(out_spec, n_out) * (n_out / audio.size)).astype(np.float32)
    g = math.gcd(orig_sr, target_sr)
    return resample_poly(audio.astype(np.float64), target_sr // g, orig_sr // g).astype(np.float32)


def pad_silence(audio: np.ndarray, lead_s: float, trail_s: float, sample_rate: int = SAMPLE_RATE) -> np.ndarray:
    lead = np.zeros(int(round(lead_s * sample_rate)), dtype=np.float32)
    trail = np.zeros(int(round(trail_s * sample_rate)), dtype=np.float32)
    return np.concatenate([lead, audio.astype(np.float32), trail])


def make_noise(n: int, kind: NoiseKind, rng: np.random.Generator) -> np.ndarray:
    """Unit-variance noise: white (flat spectrum) or pink (power falling as 1/f, like room noise)."""
    white = rng.standard_normal(n)
    if kind == "white":
        noise = white
    elif kind == "pink":
        spectrum = np.fft.rfft(white)
        freqs = np.arange(spectrum.size, dtype=np.float64)
        freqs[0] = 1.0
        spectrum /= np.sqrt(freqs)
        spectrum[0] = 0.0
        noise = np.fft.irfft(spectrum, n)
    else:
        raise SpeechError(f"unknown noise kind {kind!r} (white or pink)")
    std = noise.std()
    return (noise / std if std > 0 else noise).astype(np.float32)


def add_noise(audio: np.ndarray, snr_db: float, kind: NoiseKind, rng: np.random.Generator,
              reference_power: float | None = None) -> np.ndarray:
    """Add noise so that signal power / noise power = `snr_db`.

    The signal power is `reference_power` when given (the synthesiser passes the power of the
    unpadded utterance, so padding silence does not change the SNR), else the power of `audio`.
    """
    power = float(np.mean(audio.astype(np.float64) ** 2)) if reference_power is None else reference_power
    if power <= 0:
        raise SpeechError("cannot set an SNR on silent audio")
    noise_std = math.sqrt(power / (10.0 ** (snr_db / 10.0)))
    return (audio + noise_std * make_noise(audio.size, kind, rng)).astype(np.float32)


def _espeak(text: str, voice: str, rate_wpm: int) -> tuple[np.ndarray, int]:
    if not espeak_available():
        raise SpeechError(
            "espeak-ng is not installed (Debian/Ubuntu: apt-get install espeak-ng; `make setup` does it as root)"
        )
    with tempfile.TemporaryDirectory(prefix="voiceplan-espeak-") as tmp:
        wav = Path(tmp) / "speech.wav"
        # Text goes in on stdin so that text starting with "-" is never read as an option.
        proc = subprocess.run(
            [ESPEAK, "-v", voice, "-s", str(rate_wpm), "-w", str(wav), "--stdin"],
            input=text.encode("utf-8"), capture_output=True, check=False,
        )
        err = proc.stderr.decode("utf-8", "replace").strip()
        if proc.returncode != 0 or not wav.is_file() or err:
            reason = first_line(err) if err else f"exit code {proc.returncode}"
            raise SpeechError(f"espeak-ng failed for voice {voice!r}: {reason}")
        audio, sr = sf.read(wav, dtype="float32", always_2d=True)
    return audio.mean(axis=1), sr


def synthesize(
    text: str,
    *,
    voice: str = "en-us",
    rate_wpm: int = 160,
    lead_s: float = 0.3,
    trail_s: float = 0.5,
    snr_db: float | None = None,
    noise: NoiseKind = "white",
    seed: int | Sequence[int] = 0,
) -> np.ndarray:
    """Speak `text` with espeak-ng: 16 kHz mono float32, padded, optionally noisy at `snr_db`.

    `seed` (an int or a tuple such as (run seed, item index)) seeds the noise generator.
    """
    words = " ".join(text.split())
    if not words:
        raise SpeechError("nothing to say: the text is empty")
    raw, sr = _espeak(words, voice, rate_wpm)
    speech = resample(raw, sr, SAMPLE_RATE)
    if speech.size == 0 or not np.any(speech):
        raise SpeechError(f"espeak-ng produced no audio for {words!r}")
    audio = pad_silence(speech, lead_s, trail_s)
    if snr_db is not None:
        rng = np.random.default_rng(seed)
        audio = add_noise(audio, snr_db, noise, rng, reference_power=float(np.mean(speech.astype(np.float64) ** 2)))
    peak = float(np.max(np.abs(audio)))
    if peak > 0.99:  # scale the whole signal (speech and noise alike, so the SNR holds) instead of clipping
        audio = audio * (0.99 / peak)
    return audio.astype(np.float32)


def write_wav(path: str | os.PathLike[str], audio: np.ndarray, sample_rate: int = SAMPLE_RATE) -> Path:
    """Write 16-bit PCM WAV atomically (a killed run never leaves a truncated file)."""
    target = Path(path)
    with atomic_path(target) as tmp:
        sf.write(tmp, audio, sample_rate, subtype="PCM_16", format="WAV")
    return target


def speak_to_wav(text: str, path: str | os.PathLike[str], **options: object) -> Path:
    """synthesize(text, **options) written to `path`."""
    return write_wav(path, synthesize(text, **options))  # type: ignore[arg-type]


def too_long(source: str, seconds: float, max_seconds: float = MAX_SECONDS) -> str:
    """The one reason audio over `max_seconds` is refused (from the file's header or from the samples)."""
    return f"{source}: {seconds:.1f} s of audio; voice commands must be under {max_seconds:.0f} s"


def read_audio(path: str | os.PathLike[str], max_seconds: float | None = MAX_SECONDS) -> np.ndarray:
    """Read any file libsndfile understands (WAV, FLAC, OGG) as 16 kHz mono float32.

    Audio longer than `max_seconds` (None: no bound) is refused from the length its header gives, before any
    sample is decoded, and at most that much is ever read: a 1-hour WAV took 5 s and 1 GB to refuse."""
    source = Path(path)
    if not source.is_file():
        raise SpeechError(f"no audio file at {source}")
    return _decode(source, source.name, max_seconds)


def decode_audio(data: bytes, source: str = "the upload", max_seconds: float | None = MAX_SECONDS) -> np.ndarray:
    """`read_audio` of audio bytes already in memory (an HTTP upload, voiceplan.serve)."""
    return _decode(io.BytesIO(data), source, max_seconds)


def audio_seconds(data: bytes, source: str = "the upload") -> float:
    """How long the audio `data` lasts, from its header alone: bounds the work before anything is decoded."""
    try:
        info = sf.info(io.BytesIO(data))
    except (sf.LibsndfileError, RuntimeError) as exc:
        raise SpeechError(f"cannot read {source} as audio (not a WAV/FLAC/OGG file, or corrupt): "
                          f"{first_line(exc)}") from None
    return info.frames / info.samplerate if info.samplerate > 0 else math.inf


def _decode(source: Path | io.BytesIO, name: str, max_seconds: float | None) -> np.ndarray:
    try:
        info = sf.info(source)
        if isinstance(source, io.BytesIO):
            source.seek(0)   # the header was read from the same buffer
        frames = -1
        if max_seconds is not None and info.samplerate > 0:
            if info.frames / info.samplerate > max_seconds:
                raise SpeechError(too_long(name, info.frames / info.samplerate, max_seconds))
            frames = math.ceil(max_seconds * info.samplerate) + 1  # a header that understates cannot cost more
        audio, sr = sf.read(source, frames=frames, dtype="float32", always_2d=True)
    except (sf.LibsndfileError, RuntimeError) as exc:
        raise SpeechError(
            f"cannot read {name} as audio (not a WAV/FLAC/OGG file, or corrupt): {first_line(exc)}"
        ) from None
    return resample(audio.mean(axis=1), sr, SAMPLE_RATE)
