"""The held-out and training template sets: disjoint, well-formed, and able to say every task type."""
from __future__ import annotations

import random

import pytest

from voiceplan.arenas.model import load_arena
from voiceplan.commands.registry import task_kinds
from voiceplan.operator.paraphrase import paraphrase
from voiceplan.operator.paraphrase import load_templates, normalise_command
from voiceplan.operator.paraphrase import applicable
from voiceplan.pipeline.generate_commands import generate_examples

# (family, arena) pairs the operator eval splits draw from; training paraphrases only the older families
EVAL_SOURCES = [("gpsr", "gpsr2018"), ("egpsr", "gpsr2018"), ("gpsr2024", "gpsr2018"), ("gpsr2024", "robocup2024")]
TRAIN_SOURCES = [("gpsr", "gpsr2018"), ("egpsr", "gpsr2018")]


def test_eval_and_train_templates_are_disjoint():
    ev, tr = load_templates("eval"), load_templates("train")
    assert ev.texts() and tr.texts()
    assert not ev.texts() & tr.texts()
    assert not {normalise_command(t) for t in ev.texts()} & {normalise_command(t) for t in tr.texts()}
    assert not set(ev.prefixes) & set(tr.prefixes)
    assert not set(ev.restarts) & set(tr.restarts)


@pytest.mark.parametrize("name", ["eval", "train"])
def test_templates_name_known_realisations(name):
    t = load_templates(name)
    for kind in ("anyone", "gender", "pose", "gesture", "clothing"):
        assert t.persons[kind] and t.people[kind], kind
    for kind in ("named", "category", "any", "any_noun", "any_plural"):
        assert t.objects[kind], kind
    assert all("{core}" in w for w in t.wrappers)


@pytest.mark.parametrize(("family", "arena", "templates"),
                         [(f, a, "eval") for f, a in EVAL_SOURCES] + [(f, a, "train") for f, a in TRAIN_SOURCES])
def test_every_task_type_can_be_said(family, arena, templates):
    world = load_arena(arena)
    kinds = task_kinds(family)
    examples, _ = generate_examples(family, world, 3 * len(kinds), 7, f"test_{family}", 0.0)
    said = {e.task_type for e in examples if applicable(load_templates(templates), e)}
    assert said == set(kinds), f"no {templates} template says {sorted(set(kinds) - said)}"


def test_paraphrase_is_deterministic_and_differs_from_the_source():
    world = load_arena("gpsr2018")
    examples, _ = generate_examples("egpsr", world, 17, 3, "test_det", 0.0)
    t = load_templates("eval")
    first = [paraphrase(e, t, world, random.Random(e.id)) for e in examples]
    again = [paraphrase(e, t, world, random.Random(e.id)) for e in examples]
    assert first == again
    assert all(normalise_command(p.command) != normalise_command(e.command) for p, e in zip(first, examples))


def test_normalise_command_drops_case_punctuation_and_fillers():
    assert normalise_command("Could you, uh, grab the Cola?") == "could you grab the cola"
    assert normalise_command("bring me, I mean, bring me the cola") == "bring me bring me the cola"


def test_greeting_slot_is_said_by_the_signature():
    """canonical_slots drops gpsr2024's `greeting` because the signature already tells "hello" (greet) from
    the introduce-yourself line (tell); if a greeting ever stopped being a `say` of its text, this fails."""
    from voiceplan.language.vocabulary import vocabulary
    from voiceplan.operator.frames import canonical_slots, signature

    examples, _ = generate_examples("gpsr2024", load_arena("robocup2024"), 6 * len(task_kinds("gpsr2024")), 5,
                                    "test_greeting", 0.0)
    greets = [e for e in examples if e.task_type == "greet_person"]
    assert {e.frame["slots"]["greeting"] == "hello" for e in greets} == {True, False}
    for e in greets:
        said = signature(e.plan.to_dict()["actions"]).split()[1]
        assert said == ("greet" if e.frame["slots"]["greeting"] == "hello" else "tell"), e.command
        assert "greeting" not in canonical_slots(e.frame, vocabulary())
