"""sim/field_rules.yaml: the executor's field rules are data, checked against the plan schema on load."""
from __future__ import annotations

import pytest

from voiceplan.plans.schema import ACTION_NAMES, actions
from voiceplan.sim.executor import Blocked, check_fields, fields_of
from voiceplan.sim.field_rules import EITHER_OBJECT_OR_PERSON, FIELD_RULES, _RULES, check_rules


def test_every_action_has_rules() -> None:
    assert set(FIELD_RULES) == set(ACTION_NAMES)
    assert EITHER_OBJECT_OR_PERSON == {"count", "describe"}
    assert FIELD_RULES["guide"] == ({"person", "destination"}, set())


@pytest.mark.parametrize("edit, message", [
    (lambda r: r.pop("pick"), "missing \\['pick'\\]"),
    (lambda r: r.update(fly={"required": ["destination"]}), "unknown \\['fly'\\]"),
    (lambda r: r.update(pick={"required": ["colour"]}), "fields \\['colour'\\]"),
    (lambda r: r.update(pick={"needed": ["object"]}), "keys \\['needed'\\]"),
    (lambda r: r.update(pick={"required": ["object"], "optional": ["object"]}), "both required and optional"),
])
def test_bad_rules_are_refused(edit, message) -> None:
    rules = {k: dict(v) for k, v in _RULES.items()}
    edit(rules)
    with pytest.raises(ValueError, match=message):
        check_rules(rules)


def test_the_executor_applies_them() -> None:
    say, pick, count = actions({"action": "say", "text": "hi", "object": "cola"},
                               {"action": "pick"}, {"action": "count", "output": "n"}).actions
    with pytest.raises(Blocked, match="not allowed"):
        check_fields(say, fields_of(say))
    with pytest.raises(Blocked, match="missing field"):
        check_fields(pick, fields_of(pick))
    with pytest.raises(Blocked, match="exactly one of object or person"):
        check_fields(count, fields_of(count))
