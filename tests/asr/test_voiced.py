"""Training commands in several voices and rates (voiceplan.asr.voiced, stage recognise_train)."""
from __future__ import annotations

from collections import Counter

import pytest

from speech_marks import needs_espeak, needs_tiny, spoken_example
from voiceplan.asr.voiced import heard_copies, transcribe_voiced, voice_plan

COMMANDS = ["go to the kitchen", "bring me a coke from the kitchen counter", "find Robin in the bedroom"]


_example = spoken_example


def test_every_voice_and_rate_speaks_an_equal_share():
    plan = voice_plan(12, ["en-us", "en-gb", "en-029"], [135, 185])
    assert Counter(plan) == {(v, r): 2 for v in ("en-us", "en-gb", "en-029") for r in (135, 185)}
    assert voice_plan(2, ["en-us"], [160]) == [("en-us", 160)] * 2
    with pytest.raises(ValueError, match="at least one voice"):
        voice_plan(3, [], [160])


def test_heard_copies_put_the_hypotheses_back_on_their_commands():
    examples = [_example(i, c) for i, c in enumerate(COMMANDS)]
    records = [{"id": "test/1#spoken", "source_id": "test/1", "split": "test", "hypotheses": ["bring me a cook"],
                "noise": {"regime": "spoken", "voice": "en-gb"}}]
    (copy,) = heard_copies(records, examples)
    assert copy.id == "test/1#spoken" and copy.command == COMMANDS[1] and copy.hypotheses == ["bring me a cook"]
    assert examples[1].hypotheses is None
    with pytest.raises(ValueError, match="no command test/9"):
        heard_copies([{**records[0], "source_id": "test/9"}], examples)


@needs_espeak
@needs_tiny
def test_transcribe_voiced(tmp_path):
    from voiceplan.asr.recognize import Recognizer

    examples = [_example(i, c) for i, c in enumerate(COMMANDS)]
    rec = Recognizer("tiny.en")
    records, metrics = transcribe_voiced(examples, ["en-us", "en-gb"], [140], 0, tmp_path, rec)
    assert [r["source_id"] for r in records] == [e.id for e in examples]
    assert [r["noise"]["voice"] for r in records] == ["en-us", "en-gb", "en-us"]
    assert all(len(r["hypotheses"]) == 4 and r["noise"]["rate_wpm"] == 140 for r in records)
    assert metrics["n"] == 3 and set(metrics["by_voice"]) == {"en-us 140", "en-gb 140"}
