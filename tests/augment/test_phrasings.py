"""Training-only phrasings of generated commands (issue 37): each transformation, names kept, the held-out
evaluation templates not used."""
from __future__ import annotations

import dataclasses
import json
import random
import re
from pathlib import Path

import pytest

from voiceplan.augment.phrasings import (
    Frame, PhrasingError, Phrasings, VerbGroup, Wrapper, default_phrasings_path, load_phrasings,
    phrase_example, rephrase,
)
from voiceplan.datasets.example import Example
from voiceplan.operator.paraphrase import load_templates

TRAINING_FILES = ("gpsr_train.jsonl", "egpsr_train.jsonl")
PRONOUNS = ("it", "them", "him", "her", "they", "their")
OFF = {"there": 0.0, "reorder": 0.0, "front": 0.0, "verb": 0.0, "article": 0.0, "wrap": 0.0, "filler": 0.0}


@pytest.fixture(scope="module")
def phrasings() -> Phrasings:
    return load_phrasings()


@pytest.fixture(scope="module")
def training(root: Path) -> list[Example]:
    folder = root / "data" / "commands"
    missing = [n for n in TRAINING_FILES if not (folder / n).is_file()]
    if missing:
        pytest.skip(f"data/commands/{', '.join(missing)} not present (run `dvc pull` or the generate stage)")
    examples = []
    for name in TRAINING_FILES:
        with (folder / name).open(encoding="utf-8") as fh:
            examples += [Example.model_validate(json.loads(line)) for line in fh if line.strip()]
    return examples


def only(ph: Phrasings, **p: float) -> Phrasings:
    """`ph` with every transformation off except those given."""
    return dataclasses.replace(ph, p={**OFF, **p})


def say(command: str, ph: Phrasings, seed: int = 0) -> tuple[str, list[str]]:
    return rephrase(command, random.Random(seed), ph)


def names_in(example: Example) -> list[str]:
    """The example's arena names (rooms, locations, objects, categories, people) its command says."""
    w = example.world
    names = {*w.rooms, *(loc.name for loc in w.locations), *(o.name for o in w.objects),
             *(o.category for o in w.objects), *(p.name for p in w.people if p.name)}
    return sorted(n for n in names if _said(n, example.command))


def _said(name: str, text: str) -> bool:
    return re.search(rf"(?<![\w']){re.escape(name)}(?![\w'])", text, re.IGNORECASE) is not None


# --- determinism and the transformations -------------------------------------------------------------------

COMMANDS = [
    "reach the cupboard and tell me the name of the person there",
    "take a fruit and bring it to Alex at the bed",
    "retrieve the knife from the storage table, set it on the side table, and give me the sausages from the cupboard",
    "retrieve the sausages from the kitchen and deliver it to the person waving in the kitchen",
    "leave the cloth on the desk",
]


def test_the_same_seed_gives_the_same_text(phrasings):
    for seed in range(20):
        first = [say(c, phrasings, seed) for c in COMMANDS]
        assert first == [say(c, phrasings, seed) for c in COMMANDS]
    assert len({say(COMMANDS[2], phrasings, s)[0] for s in range(20)}) > 5


def test_reorder(phrasings):
    ph = dataclasses.replace(only(phrasings, reorder=1.0), frames=(Frame("after you {first}, {rest}"),),
                             rest_joiners=(", then ",))
    assert say(COMMANDS[0], ph) == ("after you reach the cupboard, tell me the name of the person there", ["reorder"])
    assert say(COMMANDS[2], ph)[0] == ("after you retrieve the knife from the storage table, set it on the side "
                                       "table, then give me the sausages from the cupboard")
    # only at joiners followed by a verb phrase: "and the sprite" is no clause
    assert say("place the bag and the sprite from the end table on the cupboard", ph) == (
        "place the bag and the sprite from the end table on the cupboard", [])
    # 4 clauses are left alone
    four = "go to the desk, find the cup, take it, and give it to me"
    assert say(four, ph) == (four, [])
    # "count" starts a clause too, so no frame swallows "reach the cupboard, count the food"
    assert say("reach the cupboard, count the food, and tell me how many there are", ph)[0] == (
        "after you reach the cupboard, count the food, then tell me how many there are")


def test_a_frame_saying_rest_first_needs_rest_without_pronoun(phrasings):
    first = Frame("{rest}, but first {first}", rest_without_pronoun=True)
    ph = dataclasses.replace(only(phrasings, reorder=1.0), frames=(first,))
    assert say("navigate to the living room and pinpoint the bag", ph)[0] == (
        "pinpoint the bag, but first navigate to the living room")
    pronoun = "take a fruit and bring it to Alex at the bed"
    assert say(pronoun, ph) == (pronoun, [])
    ph = dataclasses.replace(ph, frames=(first, Frame("once you {first}, {rest}")))
    for seed in range(50):
        assert say("take a fruit and bring it to Alex at the bed", ph, seed)[0] == (
            "once you take a fruit, bring it to Alex at the bed")


def test_no_pronoun_frame_with_a_pronoun_in_rest_on_the_training_files(phrasings, training):
    ph = only(phrasings, reorder=1.0, verb=0.5, there=0.6, article=0.15)
    frames = [f for f in phrasings.frames if f.rest_without_pronoun]
    assert frames, "phrasings.yaml marks no frame as needing a pronoun-free rest"
    patterns = [re.compile(re.escape(f.text).replace(r"\{rest\}", "(?P<rest>.+)").replace(r"\{first\}", ".+"))
                for f in frames]
    rng, used = random.Random(0), 0
    for example in training:
        text, _ = rephrase(example.command, rng, ph)
        for pattern in patterns:
            if m := pattern.fullmatch(text):
                used += 1
                said = re.findall(r"[\w']+", m.group("rest").lower())
                assert not set(said) & set(PRONOUNS), (example.command, text)
    assert used > 20


def test_front(phrasings):
    ph = only(phrasings, front=1.0)
    assert say("leave the cloth on the desk", ph) == ("on the desk, leave the cloth", ["front"])
    assert say("navigate to the kitchen and put the cup on the dining table", ph)[0] == (
        "navigate to the kitchen, and on the dining table, put the cup")
    pronoun = "retrieve the cereal and leave it on the dining table"  # not "..., and on the dining table, leave it"
    assert say(pronoun, ph) == (pronoun, [])
    assert say("put away the cup in the cupboard", ph) == ("put away the cup in the cupboard", [])
    # not a middle clause
    assert say(COMMANDS[2], ph) == (COMMANDS[2], [])


def test_verb(phrasings):
    ph = dataclasses.replace(only(phrasings, verb=1.0), verbs=(
        VerbGroup(("go to", "navigate to", "reach"), ("proceed to",)), VerbGroup(("pick up", "grasp"), ("get hold of",)),
        VerbGroup(("tell me",), ("fill me in on",)), VerbGroup(("tell me how many",), ("fill me in on how many",)),
        VerbGroup(("put",), ("lay",))))
    assert say("navigate to the couch and pick up the cup", ph) == (
        "proceed to the couch and get hold of the cup", ["verb"])
    assert say("reach the cupboard and tell me the name of the person there", ph)[0] == (
        "proceed to the cupboard and fill me in on the name of the person there")
    assert say("tell me how many people there are", ph)[0] == "fill me in on how many people there are"
    assert say("put away the cup in the cupboard", ph)[0] == "put away the cup in the cupboard"  # not "lay away"
    assert say("take the apple and put it on the desk", ph)[0] == "take the apple and lay it on the desk"
    # the packaged file never replaces "take" (take-object, bring and guide all say it)
    assert not any("take" in group.said for group in phrasings.verbs)


def test_wrap(phrasings):
    kindly = Wrapper("could you kindly {core}?", verb_start=True)
    ph = dataclasses.replace(only(phrasings, wrap=1.0), wrappers=(kindly,))
    assert say("find the apple", ph) == ("could you kindly find the apple?", ["wrap"])
    ph = dataclasses.replace(only(phrasings, wrap=1.0, front=1.0), wrappers=(kindly,))
    assert say("leave the cloth on the desk", ph) == ("on the desk, leave the cloth", ["front"])
    ph = dataclasses.replace(only(phrasings, wrap=1.0), wrappers=(Wrapper("{core} for me", no_me=True),))
    assert say("bring it to me", ph) == ("bring it to me", [])
    assert say("find the apple", ph)[0] == "find the apple for me"


def test_filler_only_where_a_clause_starts(phrasings):
    ph = dataclasses.replace(only(phrasings, filler=1.0), fillers=("uh",))
    assert say("find the apple", ph) == ("uh, find the apple", ["filler"])
    command = "take a fruit and bring it to Alex at the bed"
    said = {say(command, ph, seed)[0] for seed in range(30)}
    assert said == {"uh, take a fruit and bring it to Alex at the bed",
                    "take a fruit and, uh, bring it to Alex at the bed"}


def test_there(phrasings):
    ph = only(phrasings, there=1.0)
    assert say(COMMANDS[3], ph) == (
        "retrieve the sausages from the kitchen and deliver it to the person waving there", ["there"])
    assert say("give the sprite from the counter to Charlie at the counter", ph)[0] == (
        "give the sprite from the counter to Charlie there")
    for unchanged in (
        "take the apple from the kitchen, reach the couch, and give it to the person in the kitchen",  # couch between
        "take the apple from the kitchen counter and give it to the person in the kitchen",            # another place
        "take the apple from the kitchen and give it to the person in the kitchen counter",
    ):
        assert say(unchanged, ph) == (unchanged, [])


def test_article(phrasings):
    ph = only(phrasings, article=1.0)
    assert say("take the apple from the kitchen", ph) == ("take apple from kitchen", ["article"])
    # command-language phrases keep theirs
    assert say("tell the person pointing to the left the time", ph)[0] == "tell person pointing to the left the time"


def test_nothing_applied_gives_the_command_back(phrasings):
    assert say(COMMANDS[2], only(phrasings)) == (COMMANDS[2], [])


# --- the training files ----------------------------------------------------------------------------------


def test_names_are_kept_on_the_training_files(phrasings, training):
    for name in TRAINING_FILES:
        rng = random.Random(0)
        for example in (e for e in training if e.split == name.removesuffix(".jsonl")):
            text, _ = rephrase(example.command, rng, phrasings)
            lost = [n for n in names_in(example) if not _said(n, text)]
            assert not lost, (example.id, example.command, text, lost)
        rng = random.Random(0)
        for example in (e for e in training if e.split == name.removesuffix(".jsonl")):
            phrased = phrase_example(example, rng, phrasings)
            if phrased is not None:
                lost = [n for n in names_in(example) if not _said(n, phrased.command)]
                assert not lost, (example.id, example.command, phrased.command, lost)


def test_most_training_commands_change(phrasings, training):
    rng = random.Random(0)
    changed = sum(rephrase(e.command, rng, phrasings)[0] != e.command for e in training)
    assert changed / len(training) >= 0.8, changed / len(training)


def test_phrase_example(phrasings, training):
    example = training[0].model_copy(update={"id": training[0].id + "#catastrophic", "hypotheses": ["a", "b"],
                                             "noise": {"regime": "x"}})
    phrased = next(p for s in range(20) if (p := phrase_example(example, random.Random(s), phrasings)) is not None)
    assert phrased.id == training[0].id + "#phrased"
    assert phrased.command != example.command
    assert phrased.hypotheses is None and phrased.noise is None
    for key in ("plan", "goals", "world", "map", "frame", "split", "task_type", "source"):
        assert getattr(phrased, key) == getattr(example, key), key
    assert phrase_example(example, random.Random(0), only(phrasings)) is None


# --- held out: the evaluation templates ------------------------------------------------------------------


def _pieces(text: str) -> list[str]:
    return [" ".join(p.split()) for p in re.split(r"\{\w*\}", text) if p.strip(" ,?")]


def _shape(text: str) -> str:
    return " ".join(re.sub(r"\{[\w|]*\}", "{}", text.lower()).split())


def test_disjoint_from_the_evaluation_templates(phrasings):
    evaluation = load_templates("eval")
    texts = [*evaluation.texts(), *evaluation.prefixes]
    lowered = [t.lower() for t in texts]
    for text in phrasings.texts():
        for piece in _pieces(text):
            piece = piece.strip(" ,?").lower()
            if len(piece.split()) < 3:
                continue
            pattern = rf"(?<![\w']){re.escape(piece)}(?![\w'])"
            hits = [t for t in lowered if re.search(pattern, t)]
            assert not hits, f"{piece!r} of {text!r} is in the evaluation templates: {hits}"
    shapes = {_shape(t.lstrip("!")) for t in texts}
    for text in (*(f.text for f in phrasings.frames), *(w.text for w in phrasings.wrappers)):
        assert _shape(text) not in shapes, text


# --- loading ---------------------------------------------------------------------------------------------


def test_the_packaged_file_is_the_default(phrasings):
    assert load_phrasings(default_phrasings_path()) == phrasings
    assert set(phrasings.p) == set(OFF)


@pytest.mark.parametrize("change, message", [
    (lambda raw: raw.replace("reorder: 0.45", "reorder: 1.5"), "p.reorder"),
    (lambda raw: raw.replace("fillers:", "filers:"), "missing keys ['fillers']"),
    (lambda raw: raw.replace('"after you {first}, {rest}"', '"after you {first}"'), "{first} and {rest}"),
    (lambda raw: raw.replace('"{core}, if that\'s okay"', '"{core}, {core}"'), "{core} once"),
    (lambda raw: raw + "\nverbs: [oops", "not valid YAML"),
    (lambda raw: "- just a list\n", "expected a mapping"),
])
def test_a_malformed_file_is_refused(tmp_path, change, message):
    raw = default_phrasings_path().read_text(encoding="utf-8")
    bad = tmp_path / "phrasings.yaml"
    bad.write_text(change(raw), encoding="utf-8")
    assert change(raw) != raw
    with pytest.raises(PhrasingError, match=re.escape(message)):
        load_phrasings(bad)
    assert issubclass(PhrasingError, ValueError)
