"""The arena's words (voiceplan.asr.arena_words): the recogniser's bias and the entity error rate."""
from __future__ import annotations

import pytest

from speech_marks import has_tiny, needs_espeak, needs_tiny
from voiceplan.arenas.model import load_arena
from voiceplan.asr import speech
from voiceplan.asr.arena_words import (
    GROUPS, EntityCounts, PhraseMatcher, arena_vocabulary, entity_counts, hotword_text, prompt_text,
)
from voiceplan.asr.text import normalize_transcript


@pytest.mark.parametrize("name", ["gpsr2018", "robocup2024"])
def test_the_bias_is_built_from_the_arena(name):
    arena = load_arena(name)
    text = normalize_transcript(hotword_text(arena_vocabulary(arena)))
    padded = f" {text} "
    wanted = ([n.name for n in arena.names] + list(arena.rooms) + [loc.name for loc in arena.locations]
              + [o.name for o in arena.objects] + [c.name for c in arena.categories])
    for phrase in wanted:
        assert f" {normalize_transcript(phrase.replace('_', ' '))} " in padded, phrase
    other = load_arena("robocup2024" if name == "gpsr2018" else "gpsr2018")
    only_other = {n.name for n in other.names} - {n.name for n in arena.names}
    assert not any(f" {normalize_transcript(n)} " in padded for n in only_other)   # this arena's, no other's


def test_vocabulary_lists_each_phrase_once_in_group_order():
    vocabulary = arena_vocabulary(load_arena("robocup2024"))
    assert list(vocabulary) == list(GROUPS)
    flat = [normalize_transcript(p) for g in GROUPS for p in vocabulary[g]]
    assert len(flat) == len(set(flat))
    assert prompt_text(vocabulary, "{names}.").startswith(vocabulary["names"][0])
    with pytest.raises(ValueError, match="asr.prompt_template"):
        prompt_text(vocabulary, "{people}")


def test_phrases_are_found_longest_first_without_overlap():
    matcher = PhraseMatcher(["table", "dining table", "Sophie", "living room"])
    assert matcher.find("Put it on the dining table, Sophie!") == {"dining table": 1, "sophie": 1}
    assert matcher.find("the table and the table") == {"table": 2}
    assert matcher.find("nothing here") == {}


def test_entity_errors_count_what_the_hypotheses_lost():
    matcher = PhraseMatcher(["apple", "side tables", "Sophie"])
    ref = "bring the apple from the side tables to Sophie"
    assert entity_counts(matcher, ref, [ref] * 4) == EntityCounts(3, 0, 0)
    counts = entity_counts(matcher, ref, ["bring the apple from the sight tables to sofie",
                                           "bring the apple from the side tables to sofie"])
    assert counts == EntityCounts(3, 2, 1)        # first lost two; sophie is in none
    assert entity_counts(matcher, "go to the exit", ["go"]) == EntityCounts()   # no arena phrase: not counted
    assert (counts + counts).rates() == {"entity_error_first": round(2 / 3, 6),
                                         "entity_error_all": round(1 / 3, 6), "entities": 6}
    assert EntityCounts().rates()["entity_error_first"] is None


@needs_tiny
def test_the_recogniser_puts_the_arena_words_in_the_previous_text_slot():
    from voiceplan.asr.recognize import Recognizer

    arena = load_arena("robocup2024")
    plain = Recognizer("tiny.en")
    assert plain.prompt_for(arena) == plain.prompt_for(None)      # bias none: Whisper's own prompt
    biased = Recognizer("tiny.en", bias="hotwords")
    prompt = biased.prompt_for(arena)
    tokenizer = biased._tokenizer
    assert prompt[0] == tokenizer.sot_prev and prompt[-len(plain.prompt_for(None)):] == plain.prompt_for(None)
    words = tokenizer.decode(prompt[1:-len(plain.prompt_for(None))])
    assert words.strip().startswith(arena.names[0].name) and "kitchen" in words
    assert Recognizer("tiny.en", bias="prompt").bias_text(arena) != biased.bias_text(arena)
    with pytest.raises(ValueError, match="bias"):
        Recognizer("tiny.en", bias="loud")


@needs_tiny
@needs_espeak
def test_biased_and_sampled_recognition_are_deterministic(tmp_path):
    from voiceplan.asr.recognize import Recognizer

    if not has_tiny():
        pytest.skip("no tiny.en")
    arena = load_arena("robocup2024")
    wav = speech.speak_to_wav("bring the apple to Sophie in the living room", tmp_path / "c.wav")
    for options in ({"bias": "hotwords"}, {"sampling_temperature": 0.7}):
        runs = [[rec.transcribe_file(wav, arena).hypotheses for _ in range(2)]
                for rec in (Recognizer("tiny.en", **options), Recognizer("tiny.en", **options))]
        assert runs[0] == runs[1] and len(runs[0][0]) == 4   # a new recogniser repeats the same sequence
