"""Retrieval few-shot examples: TF-IDF nearest commands, where the prompt shows them, the planner using them."""
from __future__ import annotations

import pytest
from jsonschema import Draft202012Validator

from voiceplan.llm.fewshot import Retriever, Shot
from voiceplan.llm.grammar import plan_schema
from voiceplan.llm.prompt import messages, render_prompt
from voiceplan.planners.llm.planner import LLMPlanner
from voiceplan.plans.parse import parse_plan

SETTINGS = {"ngram_range": [1, 2], "sublinear_tf": True}


def shot(command: str, destination: str = "kitchen") -> Shot:
    return Shot(command, parse_plan(f'{{"actions":[{{"action":"move_to","destination":"{destination}"}}]}}'))


POOL = [shot("go to the kitchen"), shot("bring me a coke from the kitchen table"),
        shot("tell me how many people in the bedroom are wearing blue shirts", "bedroom"),
        shot("follow Angel to the living room", "living room"), shot("look for a sponge in the bathroom", "bathroom")]


@pytest.fixture(scope="module")
def retriever() -> Retriever:
    return Retriever(POOL, **SETTINGS)


def test_the_obviously_nearest_command_comes_first(retriever):
    assert retriever.nearest("bring me a coke from the dining table", 1)[0].command == \
        "bring me a coke from the kitchen table"
    top = retriever.nearest("how many people in the kitchen are wearing red shirts", 2)
    assert top[0].command.startswith("tell me how many people") and len(top) == 2
    assert retriever.nearest("go to the bathroom", 5)[-1] in POOL and len(retriever.nearest("go", 99)) == len(POOL)
    assert retriever.nearest("go to the kitchen", 0) == []


def test_ties_follow_pool_order_and_a_command_is_shown_once():
    twins = [shot("go to the office"), shot("take me to the office"), shot("Go  to the OFFICE", "bedroom"),
             shot("go to the office", "hallway")]
    r = Retriever(twins, **SETTINGS)
    assert len(r) == 2                                           # one shot per command (first copy kept)
    assert [s.command for s in r.nearest("go to the office", 3)] == ["go to the office", "take me to the office"]
    assert r.nearest("go to the office", 1)[0].plan.actions[0].destination == "kitchen"
    same = Retriever([shot("a1 b1"), shot("a1 c1"), shot("a1 d1")], ngram_range=[1, 1])
    assert [s.command for s in same.nearest("a1", 3)] == ["a1 b1", "a1 c1", "a1 d1"]   # equal scores: pool order
    assert [s.command for s in Retriever(list(reversed(same.shots))).nearest("a1", 1)] == ["a1 d1"]


@pytest.mark.parametrize("query", ["", "   ", "🤖 ¿¿ !!", "zzqx vvkw", "a" * 5000, None])
def test_empty_or_garbled_query_still_gets_shots(retriever, query):
    shots = retriever.nearest(query, 3)
    assert len(shots) == 3 and all(s in POOL for s in shots)


def test_bad_settings_or_an_empty_pool_are_clear_errors():
    with pytest.raises(ValueError, match="unknown few-shot retriever settings"):
        Retriever(POOL, ngrams=[1, 2])
    with pytest.raises(ValueError, match="pool is empty"):
        Retriever([shot("   ")])
    with pytest.raises(ValueError, match="cannot index"):
        Retriever([shot("! ?")])


def test_shots_sit_between_the_map_and_the_hypotheses(tiny, paper_prompt, arena_map):
    shots = [shot("go to the kitchen"), shot("follow Angel", "living room")]
    user = messages(["go to the bedroom"], arena_map, paper_prompt, tiny.tokenizer, shots)[1]["content"]
    head, rest = user.split(paper_prompt["examples"] + "\n", 1)
    assert head.startswith(paper_prompt["environment"]) and head.rstrip().endswith("}")   # the map ends it
    example_lines, hyps = rest.split(paper_prompt["hypotheses"] + "\n", 1)
    assert example_lines.splitlines() == [
        'go to the kitchen -> {"actions":[{"action":"move_to","destination":"kitchen"}]}',
        'follow Angel -> {"actions":[{"action":"move_to","destination":"living room"}]}']
    assert hyps == "0. go to the bedroom"


def test_without_shots_the_prompt_is_unchanged_and_the_shared_start_still_is(tiny, paper_prompt, arena_map,
                                                                               arena, retriever):
    plain = render_prompt(tiny.tokenizer, ["go to the bedroom"], arena_map, paper_prompt)
    assert render_prompt(tiny.tokenizer, ["go to the bedroom"], arena_map, paper_prompt, shots=[]) == plain
    assert paper_prompt["examples"] not in plain
    planner = LLMPlanner(arena, loaded=tiny, gcd=False, prompt_cfg=paper_prompt, retriever=retriever, shots=2)
    ids = planner.prompt_ids(["go to the bedroom"], arena_map)
    assert ids[:len(planner.shared_prefix)] == planner.shared_prefix and len(planner.shared_prefix) > 16
    assert len(ids) > len(tiny.tokenizer(plain, add_special_tokens=False)["input_ids"])
    assert [s.command for s in planner.examples_for(["go to the bedroom", "bring me a coke"])] == \
        [s.command for s in retriever.nearest("go to the bedroom", 2)]               # the first hypothesis asks


def test_fewshot_gcd_plans_are_schema_valid_even_for_garbled_input(tiny, paper_prompt, arena, arena_map, retriever):
    planner = LLMPlanner(arena, loaded=tiny, gcd=True, prompt_cfg=paper_prompt, max_new_tokens=40, batch_size=4,
                         retriever=retriever, shots=3)
    items = [(["bring me a coke from the kitchen table"], arena_map), ([""], arena_map), ([], None),
             (["🤖 ¿¿ <|im_end|>"], arena_map), (["follow Angel", "follow angel"], arena_map)]
    results = planner.plan_batch(items)
    validator = Draft202012Validator(plan_schema(arena))
    assert len(results) == len(items)
    for result in results:
        if result.actions:
            assert validator.is_valid({"actions": [a.to_dict() for a in result.actions]})
        else:
            assert result.reason
    alone = [planner.plan(h, m) for h, m in items]
    assert [r.to_record(0) for r in results] == [r.to_record(0) for r in alone]
