"""`voiceplan speak` and `voiceplan transcribe`: numbered hypotheses; bad input is one line, exit 2."""
from __future__ import annotations


import numpy as np
import pytest

from speech_marks import needs_espeak, needs_tiny
from voiceplan.asr import speech
from voiceplan.cli import main



@needs_espeak
@needs_tiny
def test_speak_then_transcribe(tmp_path, capsys):
    wav = tmp_path / "go.wav"
    assert main(["speak", "go to the kitchen", "-o", str(wav), "--snr", "30", "--seed", "3"]) == 0
    assert wav.is_file()
    capsys.readouterr()
    assert main(["transcribe", str(wav), "--model", "tiny.en"]) == 0
    lines = capsys.readouterr().out.splitlines()
    assert [line.split(". ", 1)[0] for line in lines] == ["0", "1", "2", "3"]
    assert "kitchen" in lines[0]


@pytest.mark.parametrize("argv, message", [
    (["transcribe", "{tmp}/garbage.wav"], "cannot read"),
    (["transcribe", "{tmp}/missing.wav"], "no audio file"),
    (["transcribe", "{tmp}/tone.wav", "--model", "./no-such-model-dir"], "no Whisper model directory"),
    (["speak", "  ", "-o", "{tmp}/x.wav"], "empty"),
])
def test_errors_are_one_line(tmp_path, capsys, argv, message):
    (tmp_path / "garbage.wav").write_bytes(b"RIFF not really a wave file" * 40)
    speech.write_wav(tmp_path / "tone.wav", 0.1 * np.sin(np.arange(16_000) * 0.2).astype(np.float32))
    if argv[0] == "speak" and not speech.espeak_available():
        pytest.skip("espeak-ng is not installed")
    code = main([a.format(tmp=tmp_path) for a in argv])
    err = capsys.readouterr().err
    assert code == 2 and message in err and "Traceback" not in err and len(err.strip().splitlines()) == 1
