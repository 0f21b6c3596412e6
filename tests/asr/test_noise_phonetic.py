"""Phonetic neighbours: realistic swaps, splits and merges; words cmudict lacks still get neighbours."""
from __future__ import annotations

from voiceplan.asr.phonetic import PhoneticLexicon, default_lexicon, letter_to_sound, lookup_key


def test_neighbours_sound_alike_nearest_first() -> None:
    lex = default_lexicon()
    side = lex.neighbours("side")
    assert len(side) == lex.n_neighbours
    assert "site" in [c.words[0] for c in side]
    assert [c.distance for c in side] == sorted(c.distance for c in side)
    assert all(c.words != ("side",) for c in side)
    assert "pair" in [c.words[0] for c in lex.neighbours("pear")]       # homophone, distance 0
    assert lex.neighbours("pear")[0].distance == 0
    assert lex.neighbours("Side") == side                               # case does not matter


def test_splits_and_merges() -> None:
    lex = default_lexicon()
    assert ("dish", "washer") in [c.words for c in lex.splits("dishwasher")]
    assert ("web", "site") in [c.words for c in lex.splits("website")]
    assert ("dishwasher",) in [c.words for c in lex.merges("dish", "washer")]
    assert ("into",) in [c.words for c in lex.merges("in", "to")]
    assert lex.splits("the") == ()  # too short to split
    assert set(lex.substitutes("bookcase")) >= set(lex.splits("bookcase"))


def test_words_cmudict_lacks_get_pronunciations_and_neighbours() -> None:
    lex = default_lexicon()
    for word in ("dubbelfris", "stroopwafel", "hagelslag", "mayonaise", "tictac", "Harrie"):
        assert lex.pronounce(word), word
        assert len(lex.neighbours(word)) == lex.n_neighbours, word
    assert lex.pronounce("trashcan") == lex.pronounce("trash") + lex.pronounce("can")  # a compound
    assert lex.pronounce("Gabriëlle") == lex.pronounce("gabrielle")
    assert lookup_key("Gabriëlle,") == "gabrielle"
    assert letter_to_sound("hagelslag")[:2] == ("HH", "AE")
    assert lex.pronounce("42") == lex.pronounce("four") + lex.pronounce("two")
    assert lex.neighbours("?!") == () and lex.splits("?!") == ()  # nothing to sound like


def test_vocabulary_is_bounded_frequent_and_deterministic() -> None:
    small = PhoneticLexicon(vocabulary_size=3000, extra_vocabulary=("stroopwafel",))
    assert len(small.vocabulary) == 3001 and small.vocabulary[0] == "the"
    assert "stroopwafel" in small.vocabulary
    again = PhoneticLexicon(vocabulary_size=3000, extra_vocabulary=("stroopwafel",))
    for word in ("kitchen", "drink", "hagelslag", "side"):
        assert small.neighbours(word) == again.neighbours(word)
        assert small.splits(word) == again.splits(word)
