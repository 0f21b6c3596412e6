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
