"""The rule-based planner: SR on fresh generated commands of every family, the plan convention (identical
plans), bad input -> empty plan with a reason, hypothesis fallback, map-based incomplete commands, and
that the grammar and lexicon fit together."""
from __future__ import annotations

import random
from functools import lru_cache

import pytest

from voiceplan.arenas.model import load_arena
from voiceplan.arenas.model import Arena
from voiceplan.arenas.semantic_map import arena_semantic_map
from voiceplan.commands.generate import generate_split
from voiceplan.datasets.example import Example
from voiceplan.planners.registry import get_planner
from voiceplan.planners.rule.planner import RulePlanner
from voiceplan.planners.rule.grammar import GrammarError, compile_form
from voiceplan.planners.rule.lexicon import build_lexicon
from voiceplan.planners.rule.mapview import read_map
from voiceplan.planners.rule.normalise import normalise
from voiceplan.planners.rule.parser import default_grammar, grammar_spec
from voiceplan.language.vocabulary import vocabulary
from voiceplan.sim.metrics import score

# (family, arena) of every generated split of the pipeline
FAMILIES = [("gpsr", "gpsr2018"), ("egpsr", "gpsr2018"), ("gpsr2024", "gpsr2018"), ("gpsr2024", "robocup2024")]
SEED = 7  # not the pipeline's seed 0: fresh commands


@lru_cache(maxsize=None)
def arena(name: str) -> Arena:
    return load_arena(name)


@lru_cache(maxsize=None)
def planner(name: str) -> RulePlanner:
    return RulePlanner(arena(name))


@lru_cache(maxsize=None)
def split(family: str, arena_name: str, omit: float) -> list[Example]:
    examples, _ = generate_split(family, arena(arena_name), 100, SEED, "test", omit, progress=False)
    return examples


def plan_of(text: str, arena_name: str = "robocup2024", semantic_map: dict | None = None) -> list[dict]:
    m = semantic_map if semantic_map is not None else arena_semantic_map(arena(arena_name))
    return [a.to_dict() for a in planner(arena_name).plan([text], m).actions]


# --- acceptance: generated commands -------------------------------------------------------------------

@pytest.mark.parametrize("family,arena_name", FAMILIES)
def test_success_rate_on_fresh_commands(family: str, arena_name: str) -> None:
    examples = split(family, arena_name, 0.1)  # the pipeline's map: 10 % of the objects unknown
    scores = [score(planner(arena_name).plan([e.command], e.map).plan, e) for e in examples]
    failed = [(e.command, s.reason) for e, s in zip(examples, scores) if s.sr < 1]
    assert sum(s.sr for s in scores) / len(scores) >= 0.99, failed[:5]


@pytest.mark.parametrize("family,arena_name", FAMILIES)
def test_plans_follow_the_ground_truth_convention(family: str, arena_name: str) -> None:
    """With the whole world in the map, the plan is the ground truth's, action by action."""
    examples = split(family, arena_name, 0.0)
    scores = [score(planner(arena_name).plan([e.command], e.map).plan, e) for e in examples]
    differ = [e.command for e, s in zip(examples, scores) if s.action_success < 1]
    assert sum(s.action_success for s in scores) / len(scores) >= 0.99, differ[:5]
    assert all(s.sr == 1 for s in scores), differ[:5]


def test_every_task_kind_of_every_family_is_planned() -> None:
    for family, arena_name in FAMILIES:
        kinds = {e.task_type for e in split(family, arena_name, 0.0)}
        planned = {e.task_type for e in split(family, arena_name, 0.0)
                   if planner(arena_name).plan([e.command], e.map).actions}
        assert planned == kinds, (family, kinds - planned)


# --- bad input: empty plan with a reason, never an exception ---------------------------------------------

@pytest.mark.parametrize("text,words", [
    ("", "empty"),
    ("   ", "empty"),
    ("asdf qwerty", "asdf"),
    ("bring me the", "incomplete"),
    ("go to the garage", "garage"),
    ("bring me a cola from the garage", "garage"),
    ("take it and bring it to me", "it"),
    ("open the kitchen", "kitchen"),
])
def test_unplannable_text_gives_an_empty_plan_with_a_reason(text: str, words: str) -> None:
    result = planner("robocup2024").plan([text], arena_semantic_map(arena("robocup2024")))
    assert result.actions == []
    assert result.reason and words in result.reason


def test_first_clean_hypothesis_gives_the_plan() -> None:
    m = arena_semantic_map(arena("robocup2024"))
    result = planner("robocup2024").plan(["brink me a colla frum", "bring me a cola from the kitchen cabinet"], m)
    assert [a.action for a in result.actions] == ["move_to", "find_object", "pick", "move_to", "give"]
    assert result.actions[0].destination == "kitchen cabinet"
    # the likeliest hypothesis wins when it parses
    first = planner("robocup2024").plan(["go to the kitchen", "go to the office"], m)
    assert [a.destination for a in first.actions] == ["kitchen"]


def test_no_hypothesis_parses_gives_every_reason() -> None:
    result = planner("robocup2024").plan(["asdf", "go to the garage"], arena_semantic_map(arena("robocup2024")))
    assert result.actions == [] and "hypothesis 1" in result.reason and "garage" in result.reason


@pytest.mark.parametrize("hypotheses,semantic_map", [
    ([], None),
    (["go to the kitchen"], {"rooms": 3}),
    (["go to the kitchen"], {"rooms": [{"contains_surfaces": []}]}),
    (["bring me a cola"], {"rooms": [{"name": "kitchen", "contains_surfaces": [{"name": "x", "distance": "far"}]}]}),
    ([None, 3], None),
])
def test_malformed_input_gives_a_reason(hypotheses: list, semantic_map: dict | None) -> None:
    result = planner("robocup2024").plan(hypotheses, semantic_map)
    assert result.actions == [] and result.reason


def test_word_salad_never_raises() -> None:
    words = ("go to the kitchen and then find take it bring me a cola person waving in office tell how many "
             "them her there drinks from on desk follow guide open door count people wearing blue").split()
    rng = random.Random(3)
    p, m = planner("robocup2024"), arena_semantic_map(arena("robocup2024"))
    for _ in range(300):
        text = " ".join(rng.choice(words) for _ in range(rng.randint(1, 30)))
        result = p.plan([text], m)
        assert result.actions or result.reason


def test_too_many_steps_is_reported() -> None:
    result = planner("robocup2024").plan(["go to the kitchen and " * 15 + "find the cola"],
                                         arena_semantic_map(arena("robocup2024")))
    assert result.actions == [] and "steps" in result.reason


# --- parsing -----------------------------------------------------------------------------------------

def test_normaliser() -> None:
    assert normalise("  Bring me AN apple, then: the T-shirt!") == "bring me a apple then the t shirt"
    assert normalise("your team's name") == "your teams name"
    assert normalise("Gabriëlle") == "gabrielle"


def test_longest_match_and_canonical_names() -> None:
    assert plan_of("go to the kitchen cabinet") == [{"action": "move_to", "destination": "kitchen cabinet"}]
    assert plan_of("go to the kitchen") == [{"action": "move_to", "destination": "kitchen"}]
    assert plan_of("go to the tv table") == [{"action": "move_to", "destination": "TV table"}]
    assert plan_of("meet gabrielle in the office")[1] == {"action": "find_person", "person": "Gabriëlle",
                                                          "output": "person1"}
    assert plan_of("bring me the orange juice from the counter", "gpsr2018")[1]["object"] == "orange juice"


def test_chained_clauses_share_places_and_pronouns() -> None:
    assert plan_of("go to the living room then find the person waving and tell them the time") == [
        {"action": "move_to", "destination": "living room"},
        {"action": "find_person", "person": "person", "person_info": "waving", "output": "person1"},
        {"action": "say", "person": "person1", "text": "the time"},
    ]
    assert plan_of("find the cola in the kitchen then take it and put it on the desk") == [
        {"action": "move_to", "destination": "kitchen"},
        {"action": "find_object", "object": "cola", "output": "obj1"},
        {"action": "pick", "object": "obj1"},
        {"action": "move_to", "destination": "desk"},
        {"action": "place", "destination": "desk", "object": "obj1"},
    ]


def test_frame_is_exposed_for_inspection() -> None:
    frame = planner("robocup2024").frame("go to the desk then count the drinks there are", None)
    assert frame is None  # "count the X there are" is not a form of the language
    frame = planner("robocup2024").frame("go to the desk then tell me how many drinks there are")
    assert frame["task"] == "go+count_objects" and frame["clauses"][1]["what"] == "drinks"


# --- incomplete commands resolve from the map ---------------------------------------------------------

def _map(*surfaces: tuple[str, str, float, list[str]]) -> dict:
    rooms: dict[str, list[dict]] = {}
    for name, room, distance, objects in surfaces:
        rooms.setdefault(room, []).append({"name": name, "distance": distance, "contains_objects": objects})
    return {"rooms": [{"name": r, "contains_surfaces": s} for r, s in rooms.items()]}


def test_incomplete_command_goes_to_the_nearest_place_the_map_lists() -> None:
    m = _map(("desk", "office", 5.0, ["cola"]), ("shelf", "office", 2.0, ["apple"]),
             ("kitchen cabinet", "kitchen", 3.0, ["water"]))
    assert plan_of("bring me a drink", semantic_map=m)[0] == {"action": "move_to", "destination": "kitchen cabinet"}
    assert plan_of("bring me the cola", semantic_map=m)[0] == {"action": "move_to", "destination": "desk"}
    assert plan_of("find an object", semantic_map=m)[0] == {"action": "move_to", "destination": "shelf"}
    # a tie goes to the first in map order
    tie = _map(("desk", "office", 3.0, ["cola"]), ("kitchen cabinet", "kitchen", 3.0, ["water"]))
    assert plan_of("bring me a drink", semantic_map=tie)[0]["destination"] == "desk"


def test_incomplete_command_without_a_known_place_falls_back_or_explains() -> None:
    # nothing in the map: the category's usual place in the arena
    assert plan_of("bring me a drink", semantic_map={"rooms": []})[0]["destination"] == "kitchen cabinet"
    no_arena = RulePlanner(None).plan(["bring me the mug"], _map(("counter", "kitchen", 1.0, ["cup"])))
    assert no_arena.actions == [] and no_arena.reason


def test_without_an_arena_the_map_names_are_the_words() -> None:
    m = _map(("countertop", "kitchen", 1.5, ["mug", "apple"]), ("sidetable", "living room", 3.0, ["box"]))
    p = get_planner("rule", None)
    result = p.plan(["take the mug from the countertop and put it on the sidetable"], m)
    assert [a.to_dict() for a in result.actions] == [
        {"action": "move_to", "destination": "countertop"},
        {"action": "find_object", "object": "mug", "output": "obj1"},
        {"action": "pick", "object": "obj1"},
        {"action": "move_to", "destination": "sidetable"},
        {"action": "place", "destination": "sidetable", "object": "obj1"},
    ]
    assert p.plan(["bring me the box"], m).actions[0].destination == "sidetable"


# --- the grammar and lexicon fit together ---------------------------------------------------------------

@pytest.mark.parametrize("arena_name", ["gpsr2018", "robocup2024"])
def test_every_grammar_type_is_in_the_lexicon(arena_name: str) -> None:
    a = arena(arena_name)
    lexicon = build_lexicon(a, read_map(arena_semantic_map(a)), vocabulary(), grammar_spec()["lexicon"])
    assert default_grammar().entity_types() <= lexicon.types


@pytest.mark.parametrize("form", ["take [the", "go to (the | a", "x= ", "<rule"])
def test_malformed_grammar_forms_are_rejected(form: str) -> None:
    with pytest.raises(GrammarError):
        compile_form(form)


def test_planning_is_deterministic() -> None:
    examples = split("egpsr", "gpsr2018", 0.1)[:30]
    first = [planner("gpsr2018").plan([e.command], e.map).plan.to_json() for e in examples]
    again = [RulePlanner(arena("gpsr2018")).plan([e.command], e.map).plan.to_json() for e in examples]
    assert first == again


def test_unknown_option_is_an_error() -> None:
    with pytest.raises(ValueError):
        RulePlanner(arena("robocup2024"), beam=3)


def test_planning_loads_neither_the_generators_nor_the_simulator() -> None:
    """The parser reads the command language (voiceplan.language), not the generators' templates or
    records, and plans without the simulator that judges it: in a fresh interpreter, importing the rule
    planner, building one and planning a command loads no `voiceplan.commands*` or `voiceplan.sim*` module."""
    import subprocess
    import sys

    code = ("import sys; from voiceplan.arenas.model import load_arena; "
            "from voiceplan.arenas.semantic_map import arena_semantic_map; "
            "from voiceplan.planners.rule.planner import RulePlanner; arena = load_arena('gpsr2018'); "
            "result = RulePlanner(arena).plan(['bring me a coke from the counter'], arena_semantic_map(arena)); "
            "assert result.actions, result.reason; "
            "print(sorted(m for m in sys.modules if m.startswith(('voiceplan.commands', 'voiceplan.sim'))))")
    run = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, timeout=120)
    assert run.returncode == 0, run.stderr
    assert eval(run.stdout) == []
