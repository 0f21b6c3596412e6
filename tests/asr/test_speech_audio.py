"""Speech synthesis, noise and audio reading (voiceplan.asr.speech)."""
from __future__ import annotations

import sys

import numpy as np
import pytest

from voiceplan.asr import speech
from voiceplan.asr.speech import SAMPLE_RATE, SpeechError

needs_espeak = pytest.mark.skipif(not speech.espeak_available(), reason="espeak-ng is not installed (apt-get install espeak-ng)")
TEXT = "bring me a coke from the kitchen counter"


@needs_espeak
def test_synthesis_is_16k_padded_and_deterministic(tmp_path):
    clean = speech.synthesize(TEXT, lead_s=0.3, trail_s=0.5)
    assert clean.dtype == np.float32 and clean.ndim == 1
    lead, trail = int(0.3 * SAMPLE_RATE), int(0.5 * SAMPLE_RATE)
    assert not np.any(clean[:lead]) and not np.any(clean[-trail:])
    assert np.sqrt(np.mean(clean**2)) > 0.01
    a, b, c = tmp_path / "a.wav", tmp_path / "b.wav", tmp_path / "c.wav"
    speech.speak_to_wav(TEXT, a, snr_db=10, seed=7)
    speech.speak_to_wav(TEXT, b, snr_db=10, seed=7)
    speech.speak_to_wav(TEXT, c, snr_db=10, seed=8)
    assert a.read_bytes() == b.read_bytes()
    assert a.read_bytes() != c.read_bytes()
    assert speech.read_audio(a).size == clean.size
    assert not list(tmp_path.glob(".*.tmp"))  # atomic writes leave no temporaries


@needs_espeak
@pytest.mark.parametrize("kind", ["white", "pink"])
def test_noise_reaches_the_requested_snr(kind):
    clean = speech.synthesize(TEXT, lead_s=0.0, trail_s=0.0)
    noisy = speech.synthesize(TEXT, lead_s=0.0, trail_s=0.0, snr_db=5.0, noise=kind, seed=1)
    snr = 10 * np.log10(np.mean(clean.astype(np.float64) ** 2) / np.mean((noisy - clean).astype(np.float64) ** 2))
    assert snr == pytest.approx(5.0, abs=0.3)


def test_pink_noise_falls_with_frequency():
    noise = speech.make_noise(1 << 16, "pink", np.random.default_rng(0))
    power = np.abs(np.fft.rfft(noise)) ** 2
    low, high = power[10:100].mean(), power[10_000:11_000].mean()
    assert noise.std() == pytest.approx(1.0, rel=1e-3)
    assert low > 50 * high  # 1/f: a 100x higher band has about 1/100 of the power


def test_resampling_with_and_without_scipy(monkeypatch):
    t = np.arange(22_050) / 22_050
    tone = np.sin(2 * np.pi * 440 * t).astype(np.float32)
    with_scipy = speech.resample(tone, 22_050)
    monkeypatch.setitem(sys.modules, "scipy.signal", None)  # import fails -> numpy FFT path
    without = speech.resample(tone, 22_050)
    expected = np.sin(2 * np.pi * 440 * np.arange(16_000) / 16_000)
    assert with_scipy.shape == without.shape == (16_000,)
    assert np.abs(with_scipy - expected)[200:-200].max() < 0.01
    assert np.abs(without - expected)[200:-200].max() < 0.01


def test_unreadable_audio_is_a_clear_error(tmp_path):
    junk = tmp_path / "junk.wav"
    junk.write_bytes(np.random.default_rng(0).bytes(4000))
    with pytest.raises(SpeechError, match="cannot read .*junk.wav as audio"):
        speech.read_audio(junk)
    with pytest.raises(SpeechError, match="no audio file"):
        speech.read_audio(tmp_path / "missing.wav")


def test_stereo_and_other_rates_are_mixed_down_and_resampled(tmp_path):
    import soundfile as sf

    stereo = np.stack([np.full(8000, 0.5), np.full(8000, -0.1)], axis=1)
    sf.write(tmp_path / "s.wav", stereo, 8000)
    audio = speech.read_audio(tmp_path / "s.wav")
    assert audio.shape == (16_000,)
    assert np.median(audio) == pytest.approx(0.2, abs=1e-3)


@needs_espeak
def test_bad_text_and_voice_are_clear_errors():
    with pytest.raises(SpeechError, match="empty"):
        speech.synthesize("   ")
    with pytest.raises(SpeechError, match="voice 'xx-yy'"):
        speech.synthesize("hello", voice="xx-yy")


def test_missing_espeak_is_a_clear_error(monkeypatch):
    monkeypatch.setattr(speech, "ESPEAK", "espeak-ng-not-installed-here")
    with pytest.raises(SpeechError, match="espeak-ng is not installed"):
        speech.synthesize("hello")


def test_overlong_audio_is_refused_from_its_header(tmp_path, monkeypatch, capsys):
    """Issue 35, finding 6: a 1-hour WAV was decoded whole (5 s, 1.0 GB) before its length was checked. The
    header gives the length: the file is refused with no sample decoded, and `transcribe` says so in one line."""
    import soundfile as sf

    from voiceplan.cli import main

    path = tmp_path / "long.wav"
    sf.write(path, np.zeros(8000 * 61, dtype=np.float32), 8000, subtype="PCM_U8")  # 61 s, 0.5 MB
    decoded: list[object] = []
    real_read = sf.read
    monkeypatch.setattr(sf, "read", lambda *a, **k: decoded.append(a) or real_read(*a, **k))
    with pytest.raises(SpeechError, match=r"long.wav: 61.0 s of audio; voice commands must be under 30 s"):
        speech.read_audio(path)
    assert main(["transcribe", str(path)]) == 2
    err = capsys.readouterr().err
    assert "61.0 s of audio" in err and "Traceback" not in err
    assert not decoded
    short = tmp_path / "short.wav"
    sf.write(short, np.zeros(8000, dtype=np.float32), 8000)
    assert speech.read_audio(short).size == SAMPLE_RATE and len(decoded) == 1
    assert speech.read_audio(path, max_seconds=None).size == 61 * SAMPLE_RATE
