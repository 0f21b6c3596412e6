"""ASR error simulator: calibrated WER, N-best diversity, catastrophic regimes, determinism, exposure."""
from __future__ import annotations

import json
import os
import random
import subprocess
import sys
from collections import Counter

import jiwer
import pytest

from voiceplan.arenas.model import load_arena
from voiceplan.bench.noise import SWEEP, sample_commands
from voiceplan.asr.noise import NoiseModel, catastrophic, catastrophic_examples, corrupt, hypotheses, noisy_copy
from voiceplan.asr.wer import measure_wer, noise_summary, normalise_words, word_error_rate
from voiceplan.datasets.example import Example
from voiceplan.plans.schema import actions
from voiceplan.world.goals import RobotAt
from voiceplan.world.state import Location, WorldState

OOV_ARENA_WORDS = ("dubbelfris", "hagelslag", "stroopwafel", "mayonaise")


def make_example(i: int, command: str) -> Example:
    world = WorldState(arena="robocup2024", rooms=["kitchen"], locations=[Location(name="kitchen", room="kitchen")],
                       robot_location="kitchen", operator_location="kitchen")
    return Example(id=f"test/{i:04d}", source="gpsr", split="test", task_type="bring", command=command,
                   frame={"task": "bring"}, plan=actions({"action": "move_to", "destination": "kitchen"}),
                   goals=[RobotAt(location="kitchen")], world=world, map={"rooms": []})


@pytest.fixture(scope="module")
def commands() -> list[str]:
    return sample_commands(n=300, seed=7)


@pytest.fixture(scope="module")
def examples(commands: list[str]) -> list[Example]:
    return [make_example(i, c) for i, c in enumerate(commands)]


@pytest.fixture(scope="module")
def sweep(examples: list[Example]) -> dict[float, list[Example]]:
    return {wer: noisy_copy(examples, wer, seed=0, progress=False) for wer in SWEEP}


@pytest.mark.parametrize("wer", SWEEP)
def test_realised_wer_matches_target(sweep: dict[float, list[Example]], examples: list[Example], wer: float) -> None:
    noisy = sweep[wer]
    # jiwer directly, on its own lowercase + punctuation transform, over all four hypotheses
    transform = jiwer.Compose([jiwer.ToLowerCase(), jiwer.RemovePunctuation(), jiwer.RemoveMultipleSpaces(),
                               jiwer.Strip(), jiwer.ReduceToListOfListOfWords()])
    refs = [ex.command for ex in noisy for _ in range(4)]
    hyps = [h for ex in noisy for h in ex.hypotheses]
    realised = jiwer.wer(refs, hyps, reference_transform=transform, hypothesis_transform=transform)
    assert abs(realised - wer) <= 0.01, (wer, realised)
    assert measure_wer(noisy) == pytest.approx(realised)
    assert all(len(ex.hypotheses) == 4 for ex in noisy)
    assert all(ex.command == orig.command for ex, orig in zip(noisy, examples))  # the reference stays clean
    summary = noise_summary(noisy)
    assert summary["wer_target"] == wer and summary["n"] == len(examples)
    assert summary["wer_realised"] == pytest.approx(realised, abs=1e-6)
    assert summary["wer_first"] <= summary["wer_realised"] + 1e-9
    per_example = sum(ex.noise["wer_example"] * len(normalise_words(ex.command)) for ex in noisy)
    assert per_example / sum(len(normalise_words(ex.command)) for ex in noisy) == pytest.approx(realised, abs=1e-4)


def test_regimes_and_catastrophic_level_expects_empty_plan(sweep: dict[float, list[Example]]) -> None:
    assert {ex.noise["regime"] for ex in sweep[0.0]} == {"clean"}
    assert all(ex.hypotheses == [ex.command] * 4 for ex in sweep[0.0])
    for wer in (0.1, 0.3, 0.7):
        assert {ex.noise["regime"] for ex in sweep[wer]} == {"simple"}
        assert all(ex.plan.actions for ex in sweep[wer])
    for ex in sweep[1.0]:
        assert ex.noise["regime"] == "catastrophic" and ex.noise["kind"] == "garble"
        assert ex.plan.actions == [] and ex.goals == []
        assert ex.noise["clean_plan"] == {"actions": [{"action": "move_to", "destination": "kitchen"}]}
        assert ex.noise["clean_goals"] == [{"pred": "robot_at", "location": "kitchen"}]
        json.dumps(ex.to_record())  # serialisable as a dataset line


@pytest.mark.parametrize("wer", [0.1, 0.3, 0.5])
def test_hypotheses_are_diverse_and_likeliest_first(sweep: dict[float, list[Example]], wer: float) -> None:
    for ex in sweep[wer]:
        ref = normalise_words(ex.command)
        norm = [tuple(normalise_words(h)) for h in ex.hypotheses]
        assert len(set(norm)) == 4, ex.hypotheses
        errors = [jiwer.process_words(" ".join(ref), " ".join(h)).wer for h in norm]
        assert errors[0] == min(errors)
        assert sum(e == 0 for e in errors) <= 1


def test_same_seed_same_bytes_other_seed_differs(examples: list[Example], sweep: dict[float, list[Example]]) -> None:
    again = noisy_copy(examples, 0.3, seed=0, progress=False)
    dump = lambda exs: "\n".join(json.dumps(ex.to_record(), ensure_ascii=False) for ex in exs)  # noqa: E731
    assert dump(again) == dump(sweep[0.3])
    other = noisy_copy(examples, 0.3, seed=1, progress=False)
    assert [ex.hypotheses for ex in other] != [ex.hypotheses for ex in sweep[0.3]]
    assert hypotheses("bring me the drink from the kitchen", 0.3, seed=5) == \
        hypotheses("bring me the drink from the kitchen", 0.3, seed=5)


def test_output_does_not_depend_on_hash_seed() -> None:
    script = ("from voiceplan.asr.noise import NoiseModel; from voiceplan.bench.noise import sample_commands; "
              "import json, random; m = NoiseModel(seed=3); t = sample_commands(n=40, seed=2); "
              "print(json.dumps([nb.hypotheses for nb in m.noisy_nbest(t, 0.3)] + "
              "[m.catastrophic(c, random.Random(1)) for c in t[:5]]))")
    runs = [subprocess.Popen([sys.executable, "-c", script], stdout=subprocess.PIPE, text=True,
                             env={**os.environ, "PYTHONHASHSEED": hash_seed}) for hash_seed in ("1", "2")]
    outputs = [run.communicate(timeout=120)[0] for run in runs]
    assert [run.returncode for run in runs] == [0, 0]
    assert outputs[0] == outputs[1] and outputs[0].startswith("[[")


def test_catastrophic_examples_carry_empty_plans(examples: list[Example]) -> None:
    sources = examples[:30]
    cats = catastrophic_examples(sources, 40, seed=0)  # more than the sources: some are reused
    assert len(cats) == 40 and len({ex.id for ex in cats}) == 40
    assert all(ex.plan.actions == [] and ex.plan.is_empty and ex.goals == [] for ex in cats)
    assert all(ex.task_type == "catastrophic" and ex.noise["regime"] == "catastrophic" for ex in cats)
    assert all("#catastrophic" in ex.id and ex.id.startswith(ex.noise["source_id"]) for ex in cats)
    kinds = Counter(ex.noise["kind"] for ex in cats)
    assert kinds["garble"] > 5 and kinds["cutoff"] > 5
    for ex in cats:
        assert len(ex.hypotheses) == 4 and ex.command in {s.command for s in sources}
        ref = normalise_words(ex.command)
        assert all(normalise_words(h) != ref for h in ex.hypotheses)
        if ex.noise["kind"] == "cutoff":
            assert all(len(normalise_words(h)) < len(ref) for h in ex.hypotheses)
            assert ex.noise["wer_example"] > 0.3
        else:
            assert ex.noise["wer_example"] == pytest.approx(1.0, abs=0.15)
    assert catastrophic_examples(sources, 40, seed=0) == cats
    assert catastrophic_examples([], 0, seed=0) == []
    with pytest.raises(ValueError):
        catastrophic_examples([], 3, seed=0)


def test_catastrophic_regimes_on_one_text() -> None:
    text = "take the dubbelfris from the dishwasher and give it to Sophie in the kitchen"
    rng = random.Random(0)
    outcomes = [catastrophic(text, rng) for _ in range(20)]
    lengths = {len(h[0].split()) for h in outcomes}
    assert min(lengths) < len(text.split()) * 0.7  # some cut off
    for hyps in outcomes:
        assert len(hyps) == 4 and text not in hyps


def test_garble_wer_one_and_insertions_beyond(commands: list[str]) -> None:
    model = NoiseModel(seed=0)
    texts = commands[:120]
    for wer in (1.0, 1.3):
        nbests = model.noisy_nbest(texts, wer, seed=0)
        realised = word_error_rate([t for t, nb in zip(texts, nbests) for _ in nb.hypotheses],
                                   [h for nb in nbests for h in nb.hypotheses])
        assert abs(realised - wer) <= 0.01


def test_arena_words_exposed_like_other_words(sweep: dict[float, list[Example]]) -> None:
    arena_words: set[str] = set()
    for name in ("robocup2024", "gpsr2018"):
        arena = load_arena(name)
        for phrase in [o.name for o in arena.objects] + [loc.name for loc in arena.locations] + \
                [p.name for p in arena.names] + list(arena.rooms):
            arena_words.update(normalise_words(phrase))
    wrong, total = Counter(), Counter()
    oov_wrong, oov_total = 0, 0
    noisy = sweep[0.3]
    refs = [" ".join(normalise_words(ex.command)) for ex in noisy for _ in ex.hypotheses]
    hyps = [" ".join(normalise_words(h)) for ex in noisy for h in ex.hypotheses]
    out = jiwer.process_words(refs, hyps)
    for ref, alignment in zip(out.references, out.alignments):
        correct = [False] * len(ref)
        for chunk in alignment:
            if chunk.type == "equal":
                correct[chunk.ref_start_idx:chunk.ref_end_idx] = [True] * (chunk.ref_end_idx - chunk.ref_start_idx)
        for word, ok in zip(ref, correct):
            group = "arena" if word in arena_words else "other"
            total[group] += 1
            wrong[group] += not ok
            if word in OOV_ARENA_WORDS:
                oov_total += 1
                oov_wrong += not ok
    arena_rate, other_rate = wrong["arena"] / total["arena"], wrong["other"] / total["other"]
    assert 0.7 <= arena_rate / other_rate <= 1.4, (arena_rate, other_rate)
    assert oov_total > 20 and oov_wrong / oov_total > 0.15  # words cmudict lacks are corrupted too


def test_corrupt_rates_and_surface() -> None:
    rng = random.Random(0)
    text = "Find John at the side table."
    assert corrupt(text, 0.0, rng) == text
    garbled = [corrupt(text, 1.0, rng) for _ in range(20)]
    assert all(word_error_rate([text], [g]) >= 0.8 for g in garbled)
    assert len(set(garbled)) > 10
    # a swapped word wears the case and punctuation of the word it replaces
    swaps_only = NoiseModel(seed=0, sub_weight=1.0, del_weight=0.0, ins_weight=0.0, merge_weight=0.0)
    hyps = swaps_only.hypotheses(text, 1.0, seed=4)
    assert all(h.endswith(".") and h[0].isupper() for h in hyps), hyps
    assert all(h.split()[1][0].isupper() for h in hyps), hyps  # "John" -> a capitalised word


def test_bad_input_gives_clear_errors(examples: list[Example]) -> None:
    with pytest.raises(ValueError, match="empty transcript"):
        hypotheses("", 0.3)
    with pytest.raises(ValueError, match="empty transcript"):
        hypotheses(" ?! ", 0.3)
    with pytest.raises(ValueError, match="WER"):
        hypotheses("go to the kitchen", -0.1)
    with pytest.raises(ValueError, match="WER"):
        hypotheses("go to the kitchen", float("nan"))
    bad = examples[0].model_copy(update={"command": "   "})
    with pytest.raises(ValueError, match="test/0000"):
        noisy_copy([bad], 0.3, seed=0, progress=False)
    with pytest.raises(ValueError, match="no hypotheses"):
        measure_wer(examples[:2])
    with pytest.raises(ValueError):
        NoiseModel(sub_weight=-1)


def test_a_word_over_the_limit_is_refused_before_any_phonetic_work(examples: list[Example]) -> None:
    """Issue 35, finding 1: one 4,000-character word ran `noise` for minutes (the neighbour search is about
    quadratic in a word's length, and no bound applied to a word). Every entry, `noise`'s and stage
    `inject_noise`'s (noisy_copy, catastrophic_examples), refuses a word over max_word_chars (conf/limits)
    before the lexicon is even built; so the work per word is bounded and a corpus's is linear in its words."""
    from voiceplan.limits import default_limits

    bound = default_limits().max_word_chars
    long_word = "ab" * 150  # old code: 0.1 s and four hypotheses; 4,000 characters: minutes
    model = NoiseModel(seed=0)
    bad = examples[0].model_copy(update={"command": f"go to the {long_word} now"})
    calls = [lambda: model.hypotheses(bad.command, 0.1), lambda: model.corrupt(bad.command, 0.3, random.Random(0)),
             lambda: model.catastrophic(bad.command, random.Random(0)),
             lambda: model.noisy_copy([bad, examples[1]], 0.3, progress=False),
             lambda: model.catastrophic_examples([bad], 1)]
    for call in calls:
        with pytest.raises(ValueError, match=f"a word of 300 characters, over the limit of {bound} "
                                             r"\(max_word_chars in conf/limits\)"):
            call()
    assert not model._lexicon  # refused before any phonetic work
    with pytest.raises(ValueError, match="test/0000"):  # the stage names the example
        model.noisy_copy([bad], 0.3, progress=False)
    assert len(set(model.hypotheses("go to the " + "ab" * (bound // 2), 0.5))) == 4  # at the bound: corrupted
    assert NoiseModel(max_word_chars=5).hypotheses("go to the tower", 0.0) == ["go to the tower"] * 4
    with pytest.raises(ValueError, match="max_word_chars"):
        NoiseModel(max_word_chars=0)


def test_single_sentence_hypotheses_hit_target_to_nearest_error() -> None:
    text = "bring me the drink from the kitchen"  # 7 words x 4 hypotheses
    for wer in (0.1, 0.3, 0.5):
        hyps = hypotheses(text, wer, seed=0)
        assert len(hyps) == 4 and len({tuple(normalise_words(h)) for h in hyps}) == 4
        errors = round(word_error_rate([text] * 4, hyps) * 28)
        assert errors == round(wer * 28)
    assert hypotheses(text, 0.3, n=2, seed=0) != [] and len(hypotheses(text, 0.3, n=2, seed=0)) == 2


def test_very_short_commands_still_meet_the_target() -> None:
    # Four distinct hypotheses of "wait" need three errors (WER 0.75): the corpus target wins over diversity.
    texts = ["stop here", "go home", "follow me", "wait", "come back"] * 20
    model = NoiseModel(seed=0)
    for wer in (0.1, 1.0):
        nbests = model.noisy_nbest(texts, wer)
        realised = word_error_rate([t for t, nb in zip(texts, nbests) for _ in nb.hypotheses],
                                   [h for nb in nbests for h in nb.hypotheses])
        assert abs(realised - wer) <= 0.01
    assert all(len(set(nb.hypotheses)) == 4 for nb in model.noisy_nbest(texts, 1.0))  # garbles differ


def test_first_hypothesis_at_target_option(commands: list[str]) -> None:
    model = NoiseModel(seed=0, first_at_target=True)
    for wer in (0.1, 0.3):
        nbests = model.noisy_nbest(commands, wer)
        first = word_error_rate(commands, [nb.hypotheses[0] for nb in nbests])
        overall = word_error_rate([t for t, nb in zip(commands, nbests) for _ in nb.hypotheses],
                                  [h for nb in nbests for h in nb.hypotheses])
        assert abs(first - wer) <= 0.01 and abs(overall - wer) <= 0.01
        assert all(nb.errors[1:] == sorted(nb.errors[1:]) and len(set(nb.hypotheses)) == 4 for nb in nbests)
    fewest_first = [nb.hypotheses[0] for nb in NoiseModel(seed=0).noisy_nbest(commands, 0.3)]
    default_first = word_error_rate(commands, fewest_first)
    assert default_first < 0.25  # by default the first hypothesis is the one with the fewest errors
