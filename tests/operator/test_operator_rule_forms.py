"""Which everyday forms of each task type the rule planner accepts (issue 10), as a table that fails both ways:
a form listed as not yet accepted is xfail(strict=True), so accepting it later fails the test until the table
is updated, and a form that regresses fails outright.

Each row takes one generated command per task type and says it another way; the planner's plan must
succeed in the simulator against that example's ground truth (SR 1), not merely be non-empty.
"""
from __future__ import annotations

import re
from functools import lru_cache

import pytest

from voiceplan.arenas.model import load_arena
from voiceplan.commands.registry import task_kinds
from voiceplan.pipeline.generate_commands import generate_examples

FAMILIES = {"gpsr": "gpsr2018", "egpsr": "gpsr2018", "gpsr2024": "robocup2024"}

# the generated command (a full command in the generators' words) said with politeness, address, fillers or a restart
FORMS = {
    "please": lambda c: f"please {c}",
    "could_you": lambda c: f"Could you {c}?",
    "address_thanks": lambda c: f"robot, {c}, thanks",
    "filler": lambda c: re.sub(r"^(\S+) ", r"\1, uh, ", c),
    "restart": lambda c: " ".join(c.split()[:2]) + ", um, " + c,
    "i_mean_restart": lambda c: " ".join(c.split()[:2]) + ", I mean, " + c,
}
# the command's first verb said with an everyday synonym (longest first)
SYNONYMS = [("get acquainted with", "meet"), ("get to know", "meet"), ("bring me", "hand me"), ("give me", "hand me"), ("look for", "search for"), ("pick up", "grab"),
            ("say hello to", "say hi to"), ("follow", "go after"), ("locate", "track down"), ("find", "track down"),
            ("grasp", "grab"), ("take", "grab"), ("get", "grab"), ("fetch", "grab"), ("guide", "walk"),
            ("escort", "walk"), ("lead", "walk"), ("accompany", "walk"), ("greet", "say hi to"),
            ("salute", "say hi to"), ("close", "shut"), ("put", "set"), ("place", "set"), ("deliver", "hand")]
# "tell me ..." said as a question, "bring me X" as a need
QUESTIONS = [
    (r"^tell me how many (.+?) there are (.+)$", r"how many \1 are there \2?"),
    (r"^tell me how many (people .+)$", r"how many \1?"),
    (r"^tell me (?:which|what) is the (.+)$", r"what's the \1?"),
    (r"^tell me (?:what is )?the (name|pose|gesture|gender) of (.+)$", r"what is the \1 of \2?"),
    (r"^(?:bring|give) me (.+)$", r"I need \1, please"),
]


LOOSE_PLACES = {"bookcase": "book case", "dishwasher": "dish washer", "cupboard": "cup board", "trashcan": "trash can",
                "kitchen cabinet": "cabinet in the kitchen", "kitchen counter": "counter in the kitchen",
                "coathanger": "coat hanger", "bedroom": "bed room"}
COMPOUND = (r"^(?:take|get|grasp|fetch|pick up) (.+?) from the (.+?) and (?:bring|give|deliver) it to me$",
            r"pick up and bring me \1 from the \2")


def dropped_article(command: str) -> str | None:
    """The first "the" after the verb left out: "go to kitchen"."""
    said = re.sub(r"^(\S+(?: \S+)*?) the ", r"\1 ", command, count=1)
    return said if said != command else None


def loose_place(command: str) -> str | None:
    for name, loose in LOOSE_PLACES.items():
        if re.search(rf"\b{name}\b", command):
            return re.sub(rf"\b{name}\b", loose, command, count=1)
    return None


def compound(command: str) -> str | None:
    return re.sub(COMPOUND[0], COMPOUND[1], command) if re.match(COMPOUND[0], command) else None


# a person or object named once and referred back to by a pronoun
PRONOUNS = [
    (r"^(?:bring|give) me (.+?) from the (.+)$", r"\1 from the \2, bring it to me"),
    (r"^(follow|guide|escort|lead|accompany) (.+?) from the (.+?) to the (.+)$", r"find \2 at the \3 and \1 them to the \4"),
    (r"^(?:take|get|grasp|fetch|pick up) (.+?) from the (.+?) and (put|place) it on the (.+)$",
     r"find \1 at the \2, pick it up and \3 it on the \4"),
    (r"^(greet|salute|say hello to) (.+)$", r"find \2 and \1 them"),
]


def pronoun(command: str) -> str | None:
    for pattern, repl in PRONOUNS:
        if re.match(pattern, command):
            return re.sub(pattern, repl, command)
    return None


def synonym(command: str) -> str | None:
    for verb, other in SYNONYMS:
        if re.match(rf"^{verb}\b", command):
            return other + command[len(verb):]
    return None


@lru_cache(maxsize=None)
def samples(family: str):
    arena = load_arena(FAMILIES[family])
    examples, _ = generate_examples(family, arena, 4 * len(task_kinds(family)), 11, f"forms_{family}", 0.0)
    first = {}
    for e in examples:
        first.setdefault(e.task_type, e)
    return arena, first


def question(command: str) -> str | None:
    for pattern, repl in QUESTIONS:
        if re.match(pattern, command):
            return re.sub(pattern, repl, command)
    return None


# forms that apply to some commands only (None: this command has no such form)
REWRITES = {"question": question, "pronoun": pronoun, "synonym": synonym, "dropped_article": dropped_article,
            "loose_place": loose_place, "compound": compound}

# (family, task type, form) the rule planner does not accept yet, and why (the samples are seed 11's)
LOOSE = "the lexicon knows a place only by its arena name ('book case', 'cabinet in the kitchen' are unknown)"
DROPPED = "the grammar wants the article before a place or a person description ('in kitchen', 'find man')"
SYNONYM = ("this verb is not in the grammar: only the issue's own examples (grab, go after, i need) were added, "
           "so the held-out operator templates' verbs stay unseen by the rule planner")
FRONTED = "a command may not start with its object ('the cola from the shelf, bring it to me')"
NOT_YET: dict[tuple[str, str, str], str] = {
    # Accepted since the official phrasings (issue 10), so no longer listed here: "set ... on the dining table"
    # (gpsr complex_manipulation) and "hand me ..." (gpsr deliver, gpsr2024 bring_me) are official EGPSR
    # synonyms ($vbplace: leave, set; $vbdeliver: hand; language/vocabulary.yaml place and bring, bring_me),
    # not read off the operator templates. gpsr incomplete ("set a drink on the counter") and gpsr2024
    # greet_person ("introduce yourself to ...") now sample commands whose verb has no synonym here (skipped).
    **{(f, k, "synonym"): SYNONYM for f, k in [
        ("gpsr", "find_people"), ("egpsr", "describe_person"), ("egpsr", "doors"), ("egpsr", "greet"),
        ("gpsr2024", "guide_person"),
    ]},
    ("gpsr", "deliver", "pronoun"): FRONTED,
    ("gpsr2024", "bring_me", "pronoun"): FRONTED,
    **{(f, k, "loose_place"): LOOSE for f, k in [
        ("egpsr", "bring_by_description"), ("egpsr", "bring_to_person"), ("egpsr", "doors"),
    ("egpsr", "meet_and_greet"), ("egpsr", "offer_to_all"), ("egpsr", "store"), ("gpsr", "deliver"),
    ("gpsr", "follow_out_and_back"), ("gpsr", "party_host"), ("gpsr2024", "bring_me"),
    ("gpsr2024", "count_objects"), ("gpsr2024", "follow_gesture"), ("gpsr2024", "meet_then_find"),
    ("gpsr2024", "take_object"),
    ]},
    **{(f, k, "dropped_article"): DROPPED for f, k in [
    ("egpsr", "count_objects"), ("egpsr", "count_people"), ("egpsr", "describe_objects"),
    ("egpsr", "describe_person"), ("egpsr", "doors"), ("egpsr", "follow_guide"), ("egpsr", "greet"),
    ("egpsr", "meet_and_greet"), ("egpsr", "offer_to_all"), ("egpsr", "pour"), ("egpsr", "serve"),
    ("gpsr", "find_objects"), ("gpsr", "find_people"), ("gpsr", "follow"), ("gpsr", "follow_out_and_back"), ("gpsr", "incomplete"),
    ("gpsr", "party_host"), ("gpsr2024", "answer_question"), ("gpsr2024", "bring_me"),
    ("gpsr2024", "count_clothing"), ("gpsr2024", "count_objects"), ("gpsr2024", "count_people"),
    ("gpsr2024", "follow_gesture"), ("gpsr2024", "follow_named"),
    ("gpsr2024", "greet_person"), ("gpsr2024", "guide_person"), ("gpsr2024", "relay_person_info"),
    ("gpsr2024", "tell_object_property"), ("gpsr2024", "tell_person_info"), ("gpsr2024", "tell_topic"),
    ]},
}


def _rows():
    rows = []
    for family in FAMILIES:
        for kind in task_kinds(family):
            for form in (*FORMS, *REWRITES):
                rows.append((family, kind, form))
    return rows


def _param(row):
    reason = NOT_YET.get(row)
    marks = [pytest.mark.xfail(strict=True, reason=reason)] if reason else []
    return pytest.param(*row, marks=marks, id="-".join(row))


@pytest.mark.parametrize(("family", "kind", "form"), [_param(r) for r in _rows()])
def test_rule_planner_accepts(family, kind, form):
    from voiceplan.planners.registry import get_planner
    from voiceplan.sim.metrics import score

    arena, first = samples(family)
    example = first[kind]
    said = (FORMS.get(form) or REWRITES[form])(example.command)
    if said is None:
        pytest.skip(f"{kind}'s command has no {form} form: {example.command!r}")
    result = get_planner("rule", arena).plan([said], example.map)
    assert score(result.plan, example).sr == 1, f"{said!r} -> {result.reason or result.plan.to_dict()}"


# Commands of the issue as a new user said them (robocup2024 arena): accepted, and read as the right actions.
ISSUE_EXAMPLES = [
    ("could you grab a cola from the kitchen for me", ["move_to", "find_object", "pick", "move_to", "give"]),
    ("what's the heaviest thing on the shelf?", ["move_to", "find_object", "move_to", "say"]),
    ("who is sitting in the office?", ["move_to", "find_person", "describe", "move_to", "say"]),
    ("look for the person waving in the office and go after them", ["move_to", "find_person", "follow"]),
    ("how many drinks are there on the shelf, please?", ["move_to", "count", "move_to", "say"]),
    ("um, i need the cola from the kitchen cabinet", ["move_to", "find_object", "pick", "move_to", "give"]),
]


@pytest.mark.parametrize(("command", "actions"), ISSUE_EXAMPLES)
def test_issue_examples(command, actions):
    from voiceplan.planners.registry import get_planner

    result = get_planner("rule", load_arena("robocup2024")).plan([command], None)
    assert [a["action"] for a in result.plan.to_dict()["actions"]] == actions, result.reason


@pytest.mark.parametrize("command", ["the cola i mean the sprite", "uh um", "please please", "could you",
                                     "robot, the the kitchen", "bring me the cola, I mean the sprite"])
def test_garbage_still_gets_the_empty_plan_with_a_reason(command):
    from voiceplan.planners.registry import get_planner

    result = get_planner("rule", load_arena("robocup2024")).plan([command], None)
    assert not result.plan.actions and result.reason
