"""The `spoken` regime: a seeded sample of examples spoken and transcribed (voiceplan.asr.spoken)."""
from __future__ import annotations


import pytest

from speech_marks import needs_espeak, needs_tiny, spoken_example
from voiceplan.asr.spoken import sample_indices, transcribe_sample

COMMANDS = ["go to the kitchen", "bring me a coke from the kitchen counter", "find Robin in the bedroom"]


_example = spoken_example


def test_sample_is_seeded_sorted_and_bounded():
    assert sample_indices(10, 3, seed=1) == sample_indices(10, 3, seed=1)
    assert sample_indices(10, 3, seed=1) == sorted(sample_indices(10, 3, seed=1))
    assert sample_indices(10, 3, seed=1) != sample_indices(10, 3, seed=2)
    assert sample_indices(2, 5, seed=0) == [0, 1]
    with pytest.raises(ValueError, match="at least 1"):
        sample_indices(10, 0, seed=0)



@needs_espeak
@needs_tiny
def test_transcribe_sample(tmp_path):
    from voiceplan.asr.recognize import Recognizer

    examples = [_example(i, c) for i, c in enumerate(COMMANDS)]
    rec = Recognizer("tiny.en")
    spoken, metrics = transcribe_sample(examples, n=2, seed=4, workdir=tmp_path / "a", recognizer=rec)
    chosen = [examples[i].id for i in sample_indices(3, 2, seed=4)]
    assert [ex.id for ex in spoken] == chosen
    assert all(examples[int(ex.id.split("/")[1])].hypotheses is None for ex in spoken)  # copies
    for ex in spoken:
        assert len(ex.hypotheses) == 4
        assert ex.noise["regime"] == "spoken" and ex.noise["asr_model"] == "tiny.en"
        assert 0.0 <= ex.noise["wer"] <= 1.0 and ex.noise["decoding"] == "beam"
    assert metrics["n"] == 2 and metrics["regime"] == "spoken" and metrics["wer"] < 0.5
    assert metrics["oracle_wer"] <= metrics["wer"] and metrics["seconds_per_command"] > 0
    assert len(list((tmp_path / "a").glob("*.wav"))) == 2
    again, _ = transcribe_sample(examples, n=2, seed=4, workdir=tmp_path / "b", recognizer=rec)
    assert [ex.hypotheses for ex in again] == [ex.hypotheses for ex in spoken]
    with pytest.raises(ValueError, match="no examples"):
        transcribe_sample([], n=2, seed=4, workdir=tmp_path, recognizer=rec)
