"""A WAV upload as the recogniser's input, checked before any decoding: a WAV header, a length the recogniser
accepts (voiceplan.asr.speech.MAX_SECONDS, one Whisper window), then decoded and resampled as
`voiceplan plan --audio` reads a file (voiceplan.asr.speech)."""
from __future__ import annotations

import numpy as np

from voiceplan.asr.speech import MAX_SECONDS, SpeechError, audio_seconds, decode_audio, too_long


class NotWav(ValueError):
    """The upload is not a WAV file (no RIFF/WAVE header)."""


def wav_audio(data: bytes) -> np.ndarray:
    """The upload's audio, 16 kHz mono float32. NotWav without a WAV header; SpeechError (one line) for a WAV
    that cannot be read or is longer than the recogniser takes, found from its header before decoding."""
    if len(data) < 12 or data[:4] not in (b"RIFF", b"RF64") or data[8:12] != b"WAVE":
        raise NotWav("the upload is not a WAV file (no RIFF/WAVE header)")
    seconds = audio_seconds(data)
    if seconds > MAX_SECONDS:
        raise SpeechError(too_long("the upload", seconds))
    return decode_audio(data)


__all__ = ["NotWav", "wav_audio"]
