"""`--planner cascade` with its real parts, built through the registry: the rule parser and the tiny random LLM
(tests/planners/test_cascade_planner.py checks the cascade itself with a counting fake)."""
from __future__ import annotations

import json

import pytest

from voiceplan.planners.registry import get_planner

PARSED = "go to the office"
UNPARSED = "please do the thing with the stuff over there"


@pytest.fixture(scope="module")
def cascade(tiny_cfg, arena):
    return get_planner("cascade", arena, model=tiny_cfg["checkpoint"], adaptation="gcd")


def _llm_calls(planner, monkeypatch) -> list[int]:
    """Counts the rows the LLM part is asked to plan (its plan_batch), still planning them."""
    calls: list[int] = []
    real = planner.fallback.plan_batch

    def counting(items):
        calls.append(len(items))
        return real(items)

    monkeypatch.setattr(planner.fallback, "plan_batch", counting)
    return calls


def test_built_of_the_rule_parser_and_the_llm_by_name(cascade) -> None:
    assert (cascade.name, cascade.first.name, cascade.fallback.name) == ("cascade", "rule", "llm")
    assert cascade.fallback.grammar is not None and cascade.model_name == cascade.fallback.model_name
    assert cascade.first.limits == cascade.fallback.limits == cascade.limits


def test_the_llm_plans_only_what_the_rule_parser_refuses(cascade, arena_map, monkeypatch) -> None:
    calls = _llm_calls(cascade, monkeypatch)
    parsed = cascade.plan([PARSED], arena_map)
    assert calls == [] and parsed.actions and parsed.note is None
    items = [([UNPARSED], arena_map), (["  "], arena_map), ([PARSED], arena_map), ([UNPARSED + " please"], arena_map)]
    results = cascade.plan_batch(items)
    assert calls == [2]   # one batch: the two the parser refused; the blank command is refused by the check
    assert results[1].reason == "empty command" and results[2].to_record(0) == parsed.to_record(0)
    for result in (results[0], results[3]):   # the untrained model's answers: a plan, or why not, naming both
        assert result.note.startswith("planned by the llm planner") if result.actions \
            else result.reason.startswith("rule: ") and "; llm: " in result.reason
    assert cascade.describe()["answered_by"]["none"] >= 1 and "compute_dtype" in cascade.describe()


def test_the_robot_path_drops_the_rule_drafter(tiny_cfg, arena) -> None:
    """On the single-command path the CLI hands the LLM a rule-parser drafter; the cascade's LLM only sees
    what the parser refused, so that guess is always empty and the cascade leaves it out."""
    from voiceplan.config import option_values
    from voiceplan.planners.registry import draft_planner

    decoding = option_values("decoding", "robot")
    drafter = draft_planner(decoding.pop("draft_plan"), arena)
    planner = get_planner("cascade", arena, model=tiny_cfg["checkpoint"], adaptation="gcd", drafter=drafter,
                          **decoding)
    assert planner.fallback.drafter is None and planner.fallback.decoder.fast_forward


def test_cli_plans_with_the_cascade(tiny_cfg, capsys, monkeypatch) -> None:
    from voiceplan.cli import main
    import voiceplan.planners.cli as plan_cli

    seen: list[dict] = []
    real = plan_cli.get_planner

    def recording(name, arena, **options):
        seen.append({"name": name, **options})
        return real(name, arena, **options)

    monkeypatch.setattr(plan_cli, "get_planner", recording)
    base = ["plan", "--env", "robocup2024", "--planner", "cascade", "--model", tiny_cfg["checkpoint"],
            "--adaptation", "gcd"]
    assert main(base + [PARSED]) == 0
    out = json.loads(capsys.readouterr().out)
    assert out == {"actions": [{"action": "move_to", "destination": "office"}]}
    cascade = [s for s in seen if s["name"] == "cascade"]
    assert cascade and cascade[0]["fast_forward"] is True and cascade[0]["model"] == tiny_cfg["checkpoint"]
    assert main(base + [UNPARSED]) == 0
    out = json.loads(capsys.readouterr().out)
    assert out.get("note", "").startswith("planned by the llm planner") or out["reason"].startswith("rule: ")


def test_llm_options_need_a_planner_with_a_model(capsys) -> None:
    from voiceplan.cli import main

    assert main(["plan", "--env", "robocup2024", "--planner", "rule", "--adaptation", "gcd", PARSED]) == 2
    assert "only applies to --planner cascade or llm" in capsys.readouterr().err
