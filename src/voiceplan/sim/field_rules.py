"""The executor's field rules (which fields each action requires or allows), loaded from
`field_rules.yaml` beside the simulator: data a reader checks against docs/actions.md, not code."""
from __future__ import annotations

from collections.abc import Mapping
from importlib import resources
from typing import Any

import yaml

from voiceplan.plans.schema import ACTION_NAMES, FIELDS

_KEYS = {"required", "optional", "object_or_person"}


def check_rules(rules: Mapping[str, Mapping[str, Any]]) -> Mapping[str, Mapping[str, Any]]:
    """`rules` if they name exactly the schema's actions, with known keys and fields; else ValueError."""
    if set(rules) != set(ACTION_NAMES):
        raise ValueError(f"field rules must list exactly the schema's actions; missing "
                         f"{sorted(set(ACTION_NAMES) - set(rules))}, unknown {sorted(set(rules) - set(ACTION_NAMES))}")
    for action, rule in rules.items():
        unknown = set(rule) - _KEYS
        fields = {*rule.get("required", ()), *rule.get("optional", ())}
        if unknown or not fields <= set(FIELDS):
            raise ValueError(f"field rules of {action}: unknown keys {sorted(unknown)} "
                             f"or fields {sorted(fields - set(FIELDS))}")
        if set(rule.get("required", ())) & set(rule.get("optional", ())):
            raise ValueError(f"field rules of {action}: a field is both required and optional")
    return rules


def _load() -> Mapping[str, Mapping[str, Any]]:
    with resources.files("voiceplan.sim").joinpath("field_rules.yaml").open(encoding="utf-8") as fh:
        return check_rules(yaml.safe_load(fh))


_RULES = _load()

# action -> (required fields, optional fields)
FIELD_RULES: dict[str, tuple[frozenset[str], frozenset[str]]] = {
    action: (frozenset(rule.get("required", ())), frozenset(rule.get("optional", ())))
    for action, rule in _RULES.items()
}
# actions that take exactly one of object / person
EITHER_OBJECT_OR_PERSON: frozenset[str] = frozenset(a for a, rule in _RULES.items() if rule.get("object_or_person"))
