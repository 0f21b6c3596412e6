"""Our command families against the official RoboCup@Home generators (commands/official.yaml): every
official task type has templates of ours that say it, every official verb synonym is in our vocabulary
(or is named as left out, with the reason), and the rule planner reads a command in the official
phrasing of every official task type to the plan it means."""
from __future__ import annotations

from functools import lru_cache
from importlib import resources
from typing import Any

import pytest
import yaml

from voiceplan.arenas.model import load_arena
from voiceplan.arenas.semantic_map import arena_semantic_map
from voiceplan.commands import egpsr, followups, gpsr, gpsr2024
from voiceplan.planners.rule.planner import RulePlanner
from voiceplan.language.vocabulary import vocabulary

TABLES: dict[str, dict[str, dict[str, list[str]]]] = {
    "gpsr": gpsr.TEMPLATES,
    "egpsr": egpsr.TEMPLATES,
    "gpsr2024": gpsr2024.TEMPLATES,
    "followup.person": {k: {"": v} for k, v in followups.PERSON_FOLLOWUPS.items()},
    "followup.object": {k: {"": v} for k, v in followups.OBJECT_FOLLOWUPS.items()},
}


@lru_cache(maxsize=1)
def _table() -> dict[str, Any]:
    with resources.files("voiceplan.commands").joinpath("official.yaml").open(encoding="utf-8") as fh:
        return yaml.safe_load(fh)


def official() -> dict[str, Any]:
    return _table()["generators"]


def examples() -> list[tuple[str, str, dict[str, Any]]]:
    return [(gen, spec["arena"], row) for gen, spec in _table()["examples"].items() for row in spec["commands"]]


@lru_cache(maxsize=None)
def planner(arena: str) -> tuple[RulePlanner, dict]:
    a = load_arena(arena)
    return RulePlanner(a), arena_semantic_map(a)


def _rows(section: str) -> list[tuple[str, str, Any]]:
    return [(gen, name, row) for gen, spec in official().items() for name, row in spec[section].items()]


def resolve(ref: str, family: str) -> str:
    """The template a reference `[family:]kind/variant/index` names (variant `-`: the empty one);
    `followup.person/kind/index` and `followup.object/kind/index` name a gpsr2024 follow-up."""
    if ref.startswith("followup."):
        table, kind, index = ref.split("/")
        return TABLES[table][kind][""][int(index)]
    if ":" in ref:
        family, ref = ref.split(":", 1)
    kind, variant, index = ref.split("/")
    return TABLES[family][kind]["" if variant == "-" else variant][int(index)]


def test_the_table_names_the_three_generators() -> None:
    assert {spec["family"] for spec in official().values()} == {"gpsr", "egpsr", "gpsr2024"}
    assert len(official()["robocup2024"]["tasks"]) >= 23 + 13  # 23 task types and 13 follow-ups


@pytest.mark.parametrize("gen,task,row", _rows("tasks"), ids=lambda v: v if isinstance(v, str) else "")
def test_every_official_task_type_has_our_templates(gen: str, task: str, row: dict[str, Any]) -> None:
    assert row["ours"], f"{gen} {task!r}: no template of ours covers it"
    family = official()[gen]["family"]
    for ref in row["ours"]:
        try:
            template = resolve(ref, family)
        except (KeyError, IndexError, ValueError) as err:
            pytest.fail(f"{gen} {task!r}: {ref!r} names no template ({err!r})")
        assert template.strip()


@pytest.mark.parametrize("gen,verb,row", _rows("verbs"), ids=lambda v: v if isinstance(v, str) else "")
def test_every_official_verb_synonym_is_in_our_vocabulary(gen: str, verb: str, row: dict[str, Any]) -> None:
    groups = vocabulary()["verbs"]
    unknown = [g for g in row["ours"] if g not in groups]
    assert not unknown, f"{gen} {verb}: no verb groups {unknown} in vocabulary.yaml"
    ours = {phrase for g in row["ours"] for phrase in groups[g]}
    left_out = row.get("not_ours", {})
    missing = [s for s in row["official"] if s not in ours and s not in left_out]
    assert not missing, f"{gen} {verb}: official synonyms {missing} are in none of {row['ours']}"
    for phrase, why in left_out.items():
        assert phrase in row["official"], f"{gen} {verb}: {phrase!r} is not an official synonym"
        assert phrase not in ours, f"{gen} {verb}: {phrase!r} is ours now: drop it from not_ours"
        assert why and why.strip(), f"{gen} {verb}: say why {phrase!r} is left out"


def test_what_we_do_not_cover_says_why() -> None:
    for gen, spec in official().items():
        for row in spec["not_covered"]:
            assert row["official"].strip() and row["why"].strip(), (gen, row)
            assert row["official"] not in spec["tasks"], f"{gen}: {row['official']!r} is covered and not"


def test_resolve_rejects_a_template_that_does_not_exist() -> None:
    with pytest.raises((KeyError, IndexError)):
        resolve("go_find/object/9", "gpsr2024")
    with pytest.raises(KeyError):
        resolve("no_such_kind/-/0", "gpsr")


@pytest.mark.parametrize("gen", list(official()))
def test_every_official_task_type_has_an_example(gen: str) -> None:
    said = {t for g, _, row in examples() if g == gen for t in row["tasks"]}
    assert set(official()[gen]["tasks"]) <= said, set(official()[gen]["tasks"]) - said


@pytest.mark.parametrize("gen,arena,row", examples(), ids=lambda v: v["say"] if isinstance(v, dict) else v)
def test_rule_planner_reads_the_official_phrasing(gen: str, arena: str, row: dict[str, Any]) -> None:
    unknown = [t for t in row["tasks"] if t not in official()[gen]["tasks"]]
    assert not unknown, f"{gen}: example names unknown task types {unknown}"
    rule, semantic_map = planner(arena)
    result = rule.plan([row["say"]], semantic_map)
    assert [a.action for a in result.actions] == row["actions"], (row["say"], result)
