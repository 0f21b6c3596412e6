import jsonschema
import pytest
from pydantic import ValidationError

from voiceplan.plans.schema import ACTION_NAMES, Action, Plan, plan_json_schema


def test_nineteen_actions():
    assert len(ACTION_NAMES) == 19 and "answer_question" in ACTION_NAMES


def test_plan_roundtrip_omits_unset_fields():
    plan = Plan(actions=[Action(action="move_to", destination="kitchen")])
    assert plan.to_dict() == {"actions": [{"action": "move_to", "destination": "kitchen"}]}
    assert Plan.model_validate_json(plan.to_json()) == plan


def test_unknown_action_and_field_rejected():
    with pytest.raises(ValidationError):
        Action(action="teleport")
    with pytest.raises(ValidationError):
        Action(action="pick", colour="red")


def test_json_schema_narrows_locations():
    schema = plan_json_schema(locations=["kitchen", "sink"])
    ok = {"actions": [{"action": "move_to", "destination": "operator"}]}
    jsonschema.validate(ok, schema)
    with pytest.raises(jsonschema.ValidationError):
        jsonschema.validate({"actions": [{"action": "move_to", "destination": "garage"}]}, schema)
    with pytest.raises(jsonschema.ValidationError):
        jsonschema.validate({"actions": [{"action": "move_to", "speed": "fast"}]}, schema)


def _deep(n: int) -> list:
    value: list = []
    for _ in range(n):
        value = [value]
    return value


@pytest.mark.parametrize("actions, expect", [
    ("1" * 5000, "a number of 5000 digits, too long to read"),  # issue 35, finding 2: aborted `simulate`
    ('{"actions": [{"action": "say", "text": ' + "9" * 5000 + "}]}", "5000 digits"),
    ("[" * 100_000, "nested too deeply"), (_deep(5000), "actions.0"),
    ("not json", "not JSON"), (5, "valid list"), (None, "valid list"), ("NaN", "expected an object"),
    ([{"action": "say", "text": 1}], "actions.0.text"), ({"a": 1}, "valid list"),
])
def test_any_bad_plan_line_is_a_plan_error(actions: object, expect: str) -> None:
    """Issue 35, finding 2: one plans-file line whose `actions` was 5,000 digits raised a ValueError that
    aborted `simulate` with nothing scored; every bad value is now a PlanError (an invalid plan)."""
    from voiceplan.plans.parse import PlanError, parse_plan_entry

    with pytest.raises(PlanError, match=expect) as exc:
        parse_plan_entry({"id": "x", "actions": actions})
    assert "sys." not in str(exc.value)  # no interpreter settings in a reason


def test_plan_entry_forms() -> None:
    from voiceplan.plans.parse import PlanError, parse_plan_entry

    say = [{"action": "say", "text": "hi"}]
    assert parse_plan_entry({"actions": say}) == parse_plan_entry({"actions": '{"actions": [{"action": "say", '
                                                                             '"text": "hi"}]}'})
    with pytest.raises(PlanError, match="planner error: boom"):
        parse_plan_entry({"id": "x", "error": "boom"})
    with pytest.raises(PlanError, match="no 'actions' field"):
        parse_plan_entry({"id": "x"})
