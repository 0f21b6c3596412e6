"""Plan execution in the Petri-net simulator: every action, its failures, and every goal predicate."""
from __future__ import annotations

import pytest

from voiceplan.plans.schema import Action, Plan, actions
from voiceplan.sim.compile import compile_world
from voiceplan.sim.executor import execute
from voiceplan.sim.goal_check import check_goals
from voiceplan.sim.refs import WorldError
from voiceplan.sim.executor import Executor
from voiceplan.world import goals as g
from voiceplan.world.state import Location, Person, WorldObject, WorldState


def house() -> WorldState:
    """A small home: a kitchen with a closed fridge, a living room with two people, a closed kitchen door."""
    return WorldState(
        arena="test",
        rooms=["corridor", "kitchen", "living room", "bedroom"],
        locations=[
            Location(name="entrance", room="corridor"),
            Location(name="kitchen door", room="corridor", door=True, openable=True, is_open=False),
            Location(name="counter", room="kitchen", placement=True),
            Location(name="fridge", room="kitchen", placement=True, openable=True, is_open=False, appliance="cool"),
            Location(name="microwave", room="kitchen", placement=True, openable=True, is_open=True, appliance="heat"),
            Location(name="sink", room="kitchen", placement=True, appliance="clean"),
            Location(name="table", room="living room", placement=True),
            Location(name="couch", room="living room"),
            Location(name="bookcase", room="living room", placement=True),
            Location(name="bed", room="bedroom"),
        ],
        objects=[
            WorldObject(id="coke_1", name="coke", category="drinks", location="counter", weight_g=350, size_cm=12,
                        color="red"),
            WorldObject(id="juice_1", name="juice", category="drinks", location="counter", weight_g=1050,
                        size_cm=22, color="orange"),
            WorldObject(id="sprite_1", name="sprite", category="drinks", location="table", weight_g=350,
                        color="green"),
            WorldObject(id="apple_1", name="apple", category="fruits", location="fridge"),
            WorldObject(id="lamp_1", name="lamp", category="lamps", location="bookcase", toggleable=True),
            WorldObject(id="sponge_1", name="sponge", category="cleaning supplies", location="sink"),
        ],
        people=[
            Person(id="p1", name="John", location="couch", gender="male", pose="sitting", gesture="waving",
                   color="blue", garment="t shirt"),
            Person(id="p2", name="Mary", location="table", gender="female", pose="standing",
                   gesture="raising their left arm", color="red", garment="sweater"),
            Person(id="p3", name="Robin", location="bed", gender="female", pose="lying"),
        ],
        robot_location="entrance",
        operator_location="entrance",
    )


@pytest.fixture(scope="module")
def world() -> WorldState:
    return house()


def run(world: WorldState, *steps: dict[str, str]):
    return execute(actions(*steps), world)


def ok(world: WorldState, *steps: dict[str, str]):
    result = run(world, *steps)
    assert result.stopped_at is None, result.reason
    assert result.executed == len(steps)
    return result


def fails(world: WorldState, at: int, *steps: dict[str, str]) -> str:
    result = run(world, *steps)
    assert result.stopped_at == at, (result.stopped_at, result.reason)
    assert result.executed == at
    assert result.reason
    return result.reason


def goals_met(result, *goals) -> list[bool]:
    return [r.met for r in check_goals(goals, result)]


M = lambda d: {"action": "move_to", "destination": d}  # noqa: E731


# ---- move_to -----------------------------------------------------------------------------------------
def test_move_to_location_room_and_operator(world):
    r = ok(world, M("table"))
    assert r.state.robot == "table"
    r = ok(world, M("kitchen"))
    assert r.state.robot == "kitchen"
    r = ok(world, M("bed"), M("operator"))
    assert r.state.robot == "entrance"


def test_move_to_unknown_location_stops_with_reason(world):
    reason = fails(world, 1, M("kitchen"), M("attic"), M("table"))
    assert "unknown destination 'attic'" in reason
    assert reason.startswith("move_to(attic)")


def test_names_are_matched_case_insensitively(world):
    assert ok(world, M("Living Room")).state.robot == "living room"


# ---- find_object / pick / place ----------------------------------------------------------------------
def test_find_object_in_room_moves_robot_and_binds_output(world):
    r = ok(world, M("kitchen"), {"action": "find_object", "object": "coke", "output": "c"},
           {"action": "pick", "object": "c"})
    assert r.state.robot == "counter"
    assert r.state.kb["c"] == ("object", "coke_1")
    assert r.state.hand == "coke_1"
    assert ("coke_1", 1) in r.state.facts["found_object"]


def test_find_object_superlative_and_colour(world):
    r = ok(world, M("counter"), {"action": "find_object", "object": "drinks", "object_info": "heaviest", "output": "h"})
    assert r.state.kb["h"] == ("object", "juice_1")
    r = ok(world, M("counter"), {"action": "find_object", "object": "drink", "object_info": "lightest", "output": "h"})
    assert r.state.kb["h"] == ("object", "coke_1")
    r = ok(world, M("counter"), {"action": "find_object", "object": "object", "object_info": "orange", "output": "x"})
    assert r.state.kb["x"] == ("object", "juice_1")
    reason = fails(world, 1, M("counter"), {"action": "find_object", "object": "drink", "object_info": "purple"})
    assert "no purple drink" in reason


def test_find_object_out_of_scope_fails(world):
    reason = fails(world, 1, M("living room"), {"action": "find_object", "object": "coke"})
    assert "no coke in scope in room 'living room'" in reason and "'counter'" in reason


def test_pick_after_find_takes_the_found_instance(world):
    # the heaviest drink is found; `pick(drink)` then means that instance, not the first drink on the counter
    r = ok(world, M("counter"), {"action": "find_object", "object": "drinks", "object_info": "heaviest"},
           {"action": "pick", "object": "drink"})
    assert r.state.hand == "juice_1"


def test_pick_requires_robot_at_the_objects_location(world):
    reason = fails(world, 1, M("kitchen"), {"action": "pick", "object": "coke"})
    assert reason == "pick(coke): robot in room 'kitchen', coke is on 'counter'"
    reason = fails(world, 1, M("table"), {"action": "pick", "object": "coke"})
    assert reason == "pick(coke): robot at 'table', coke is on 'counter'"


def test_pick_needs_a_free_hand(world):
    reason = fails(world, 2, M("counter"), {"action": "pick", "object": "coke"}, {"action": "pick", "object": "juice"})
    assert "hand not empty (holding coke)" in reason


def test_pick_from_closed_container_needs_open(world):
    reason = fails(world, 1, M("fridge"), {"action": "pick", "object": "apple"})
    assert "'fridge' is closed" in reason
    r = ok(world, M("fridge"), {"action": "open", "destination": "fridge"}, {"action": "pick", "object": "apple"})
    assert r.state.hand == "apple_1" and r.state.is_open["fridge"] is True


def test_place_on_a_placement_at_the_robots_location(world):
    r = ok(world, M("counter"), {"action": "pick", "object": "coke"}, M("table"),
           {"action": "place", "object": "coke", "destination": "table"})
    assert r.state.object_at["coke_1"] == "table" and r.state.hand is None
    assert goals_met(r, g.ObjectAt(object="coke", location="table"),
                     g.ObjectAt(object="drinks", location="table", count=2),
                     g.ObjectAt(object="drinks", location="table", count=3),
                     g.ObjectAt(object="coke", location="living room")) == [True, True, False, True]


def test_place_failures(world):
    grab = (M("counter"), {"action": "pick", "object": "coke"})
    assert "robot at 'counter', not at 'table'" in fails(world, 2, *grab, {"action": "place", "destination": "table"})
    assert "'couch' is not a placement location" in fails(world, 3, *grab, M("couch"),
                                                           {"action": "place", "destination": "couch"})
    assert "unknown location 'shelf'" in fails(world, 2, *grab, {"action": "place", "destination": "shelf"})
    assert "robot holds nothing" in fails(world, 1, M("table"), {"action": "place", "destination": "table"})
    assert "robot holds coke, not sprite" in fails(world, 3, *grab, M("table"),
                                                   {"action": "place", "object": "sprite", "destination": "table"})
    assert "'fridge' is closed" in fails(world, 3, *grab, M("fridge"), {"action": "place", "destination": "fridge"})


# ---- people ------------------------------------------------------------------------------------------
def test_give_to_operator_when_back(world):
    r = ok(world, M("counter"), {"action": "pick", "object": "coke"}, M("operator"),
           {"action": "give", "person": "operator"})
    assert r.state.object_at["coke_1"] == "operator"
    assert goals_met(r, g.Holding(person="operator", object="coke"),
                     g.Holding(person="p1", object="coke")) == [True, False]


def test_give_needs_the_person_found_and_reached(world):
    grab = (M("counter"), {"action": "pick", "object": "coke"})
    assert "John has not been found" in fails(world, 3, *grab, M("couch"), {"action": "give", "person": "John"})
    assert "robot at 'counter', operator is at 'entrance'" in fails(world, 2, *grab,
                                                                  {"action": "give", "person": "operator"})
    r = ok(world, *grab, M("living room"), {"action": "find_person", "person": "John", "output": "j"},
           {"action": "give", "object": "coke", "person": "j"})
    assert r.state.object_at["coke_1"] == "p1"


def test_give_with_empty_hands_fails(world):
    reason = fails(world, 1, M("operator"), {"action": "give", "person": "operator"})
    assert reason == "give(operator): robot holds nothing"


@pytest.mark.parametrize("info, expected", [
    ("waving", "p1"), ("sitting", "p1"), ("man", "p1"), ("blue t shirt", "p1"), ("t-shirt", "p1"),
    ("woman", "p2"), ("female", "p2"), ("standing", "p2"), ("raising their left arm", "p2"), ("raising left arm", "p2"),
    ("red sweater", "p2"), ("sweater", "p2"),
])
def test_find_person_by_description(world, info, expected):
    r = ok(world, M("living room"), {"action": "find_person", "person": "person", "person_info": info, "output": "x"})
    assert r.state.kb["x"] == ("person", expected)
    assert r.state.robot == world.people[int(expected[1]) - 1].location


def test_find_person_failures(world):
    assert "nobody matching 'John' in scope in room 'kitchen'" in fails(world, 1, M("kitchen"),
                                                                       {"action": "find_person", "person": "John"})
    assert "nobody matches 'person lying'" not in fails(world, 1, M("kitchen"),
                                                        {"action": "find_person", "person_info": "lying"})
    assert "nobody matches 'person jumping'" in fails(world, 1, M("living room"),
                                                      {"action": "find_person", "person_info": "jumping"})
    assert "'Zorro' is not a person" in fails(world, 0, {"action": "find_person", "person": "Zorro"})


def test_operator_is_not_anyone(world):
    # "find a person at the entrance": the operator standing there is not who is meant
    assert "nobody matching 'person'" in fails(world, 0, {"action": "find_person"})
    r = ok(world, {"action": "find_person", "person": "operator", "output": "op"})
    assert r.state.kb["op"] == ("person", "operator")


def test_follow_and_guide(world):
    r = ok(world, M("living room"), {"action": "find_person", "person": "John", "output": "j"},
           {"action": "follow", "person": "j", "destination": "kitchen"})
    assert r.state.robot == "kitchen" and r.state.person_at["p1"] == "kitchen"
    assert goals_met(r, g.Followed(person="p1"), g.Followed(person="p1", location="kitchen"),
                     g.Followed(person="p1", location="bedroom"), g.PersonAt(person="p1", location="kitchen")) \
        == [True, True, False, True]
    r = ok(world, M("living room"), {"action": "find_person", "person": "Mary"}, {"action": "follow", "person": "Mary"})
    assert r.state.person_at["p2"] == "table"
    assert goals_met(r, g.Followed(person="p2"), g.Followed(person="p2", location="kitchen")) == [True, False]
    r = ok(world, M("table"), {"action": "find_person", "person": "Mary", "output": "m"},
           {"action": "guide", "person": "m", "destination": "bed"})
    assert r.state.robot == "bed" and r.state.person_at["p2"] == "bed"
    assert goals_met(r, g.Guided(person="p2", location="bed"), g.Guided(person="p2", location="bedroom"),
                     g.Guided(person="p1", location="bed"), g.PersonAt(person="p2", location="bedroom"),
                     g.PersonAt(person="p2", location="table")) == [True, True, False, True, False]


def test_follow_needs_found_person(world):
    assert "John has not been found" in fails(world, 1, M("couch"), {"action": "follow", "person": "John"})
    reason = fails(world, 2, M("living room"), {"action": "find_person", "person": "John"},
                   {"action": "guide", "person": "John", "destination": "moon"})
    assert "unknown destination 'moon'" in reason


def test_say_to_operator_and_person(world):
    r = ok(world, {"action": "say", "text": "Hello!"})
    assert goals_met(r, g.Told(person="operator", text="hello"), g.Told(person="p1", text="hello")) == [True, False]
    r = ok(world, M("couch"), {"action": "find_person", "person": "John", "output": "j"},
           {"action": "say", "person": "j", "text": "the time is noon"})
    assert goals_met(r, g.Told(person="p1", text="The time is noon."),
                     g.Told(person="operator", text="the time is noon")) == [True, False]
    # without `person`, everyone found where the robot is hears it
    r = ok(world, M("couch"), {"action": "find_person", "person": "John"}, {"action": "say", "text": "hi"})
    assert goals_met(r, g.Told(person="p1", text="hi")) == [True]


def test_say_failures(world):
    assert "unbound variable(s) 'n'" in fails(world, 0, {"action": "say", "text": "there are {n} drinks"})
    assert "John has not been found" in fails(world, 1, M("couch"), {"action": "say", "person": "John", "text": "hi"})


def test_answer_question(world):
    r = ok(world, M("table"), {"action": "find_person", "person": "person", "output": "q"},
           {"action": "answer_question", "person": "q"})
    assert goals_met(r, g.Answered(person="p2"), g.Answered(person="p1")) == [True, False]
    r = ok(world, M("table"), {"action": "find_person"}, {"action": "answer_question"})
    assert goals_met(r, g.Answered(person="p2")) == [True]
    assert "Mary has not been found" in fails(world, 1, M("table"), {"action": "answer_question", "person": "Mary"})


def test_ask_name_and_tell_it(world):
    r = ok(world, M("couch"), {"action": "find_person", "person": "person", "person_info": "waving", "output": "w"},
           {"action": "ask", "person": "w", "text": "What is your name?", "output": "name"},
           M("operator"), {"action": "say", "text": "the waving person is {name}"})
    assert r.state.kb["name"] == ("attribute", "name", "person", "p1")
    assert goals_met(r, g.Told(person="operator", about={"attribute": "name", "person": "p1"}),
                     g.Told(person="operator", text="the waving person is John"),
                     g.Told(person="operator", about={"attribute": "pose", "person": "p1"})) == [True, True, False]
    assert "robot at 'entrance', John is at 'couch'" in fails(
        world, 3, M("couch"), {"action": "find_person", "person": "John"}, M("operator"),
        {"action": "ask", "person": "John", "text": "name?"})


def test_count_objects_and_people(world):
    r = ok(world, M("kitchen"), {"action": "count", "object": "drinks", "output": "n"},
           {"action": "count", "person": "person", "output": "k"}, M("living room"),
           {"action": "count", "person": "person", "person_info": "woman", "output": "w"},
           {"action": "count", "object": "drinks", "object_info": "red", "output": "r"})
    assert r.state.kb["n"] == ("count", "object", ("coke_1", "juice_1"))
    assert r.state.kb["k"] == ("count", "person", ())  # zero is a valid count
    assert r.state.kb["w"] == ("count", "person", ("p2",))
    assert r.state.kb["r"] == ("count", "object", ())
    assert "missing field(s) output" in fails(world, 0, {"action": "count", "object": "drinks"})


def test_describe_person_and_object(world):
    r = ok(world, M("couch"), {"action": "find_person", "person": "John", "output": "j"},
           {"action": "describe", "person": "j", "person_info": "clothing", "output": "c"},
           M("operator"), {"action": "say", "text": "he wears a {c}"})
    assert r.state.kb["c"] == ("attribute", "clothing", "person", "p1")
    assert goals_met(r, g.Told(person="operator", text="he wears a blue t shirt"),
                     g.Told(person="operator", about={"attribute": "clothing", "person": "p1"})) == [True, True]
    assert "unknown attribute 'waving'" in fails(world, 2, M("couch"), {"action": "find_person", "person": "John"},
                                                 {"action": "describe", "person": "John", "person_info": "waving"})
    assert "John has not been found" in fails(world, 1, M("couch"), {"action": "describe", "person": "John"})
    r = ok(world, M("counter"), {"action": "describe", "object": "drink", "object_info": "heaviest", "output": "d"})
    assert r.state.kb["d"] == ("attribute", "all", "object", "juice_1")
    assert "robot at 'table', coke is on 'counter'" in fails(world, 1, M("table"),
                                                            {"action": "describe", "object": "coke"})


def test_open_close(world):
    r = ok(world, M("kitchen door"), {"action": "open", "destination": "kitchen door"})
    assert goals_met(r, g.IsOpen(location="kitchen door"), g.IsClosed(location="kitchen door")) == [True, False]
    r = ok(world, M("kitchen door"), {"action": "open", "destination": "kitchen door"},
           {"action": "close", "destination": "kitchen door"})
    assert goals_met(r, g.IsOpen(location="kitchen door"), g.IsClosed(location="kitchen door"),
                     g.IsOpen(location="table")) == [False, True, False]
    assert "'kitchen door' is already closed" in fails(world, 1, M("kitchen door"),
                                                       {"action": "close", "destination": "kitchen door"})
    assert "not at 'fridge'" in fails(world, 0, {"action": "open", "destination": "fridge"})
    assert "'table' cannot be opened or closed" in fails(world, 1, M("table"),
                                                         {"action": "open", "destination": "table"})


def test_toggle(world):
    r = ok(world, M("bookcase"), {"action": "toggle", "object": "lamp"})
    assert goals_met(r, g.IsOn(object="lamp"), g.IsOn(object="lamp_1")) == [True, True]
    r = ok(world, M("bookcase"), {"action": "toggle", "object": "lamp"}, {"action": "toggle", "object": "lamp"})
    assert goals_met(r, g.IsOn(object="lamp")) == [False]
    assert "coke cannot be switched on or off" in fails(world, 1, M("counter"), {"action": "toggle", "object": "coke"})
    assert "robot at 'table', lamp is on 'bookcase'" in fails(world, 1, M("table"),
                                                             {"action": "toggle", "object": "lamp"})


@pytest.mark.parametrize("verb, appliance, pred", [("heat", "microwave", g.Heated), ("cool", "fridge", g.Cooled),
                                                   ("clean", "sink", g.Cleaned)])
def test_appliances(world, verb, appliance, pred):
    grab = (M("counter"), {"action": "pick", "object": "coke"}, M(appliance))
    r = ok(world, *grab, {"action": verb, "object": "coke"})
    assert goals_met(r, pred(object="coke"), pred(object="drinks"), pred(object="juice")) == [True, True, False]
    wrong = "counter"
    assert "not at a" in fails(world, 2, *grab[:2], {"action": verb, "object": "coke"})
    assert "robot holds nothing" in fails(world, 1, M(wrong), {"action": verb, "object": "coke"})


def test_found_goals(world):
    r = ok(world, M("living room"), {"action": "find_person", "person": "Mary"}, M("kitchen"),
           {"action": "find_object", "object": "drink"})
    assert goals_met(r, g.FoundPerson(person="p2"), g.FoundPerson(person="p1"), g.FoundObject(object="drinks"),
                     g.FoundObject(object="coke_1"), g.FoundObject(object="apple"), g.RobotAt(location="counter"),
                     g.RobotAt(location="kitchen"), g.RobotAt(location="living room")) \
        == [True, False, True, True, False, True, True, False]


def test_told_about_count_compares_the_set_counted(world):
    plan = (M("kitchen"), {"action": "count", "object": "drinks", "output": "n"}, M("operator"),
            {"action": "say", "text": "I counted {n} drinks"})
    r = ok(world, *plan)
    about = lambda scope, info=None: g.Told(person="operator", about={"count": "drinks", "info": info, "in": scope})  # noqa: E731
    assert goals_met(r, about("kitchen"), about("counter"), about("living room"), about("kitchen", "red")) \
        == [True, True, False, False]
    r = ok(world, M("living room"), {"action": "count", "person": "person", "person_info": "woman", "output": "w"},
           M("operator"), {"action": "say", "text": "{w}"})
    assert goals_met(r, g.Told(person="operator", about={"count": "person", "info": "woman", "in": "living room"}),
                     g.Told(person="operator", about={"count": "person", "info": None, "in": "living room"})) \
        == [True, False]


def test_told_about_object(world):
    r = ok(world, M("counter"), {"action": "find_object", "object": "drink", "object_info": "heaviest", "output": "h"},
           M("operator"), {"action": "say", "text": "the heaviest drink is the {h}"})
    assert goals_met(r, g.Told(person="operator", about={"object": "juice_1"}),
                     g.Told(person="operator", about={"object": "coke_1"}),
                     g.Told(person="operator", text="the heaviest drink is the juice")) == [True, False, True]


# ---- fields and variables ----------------------------------------------------------------------------
def test_field_rules(world):
    assert "field(s) object not allowed for move_to" in fails(world, 0, {"action": "move_to", "destination": "table",
                                                                         "object": "coke"})
    assert "missing field(s) destination" in fails(world, 0, {"action": "move_to"})
    assert "exactly one of object or person" in fails(world, 0, {"action": "count", "output": "n"})
    # an empty string is an unset field, as in a ROS message
    ok(world, {"action": "move_to", "destination": "table", "object": "", "person": " "})


def test_variables_of_the_wrong_kind_or_unbound(world):
    assert "'x' is not an object, a category or a bound variable" in fails(world, 1, M("counter"),
                                                                            {"action": "pick", "object": "x"})
    assert "variable 'j' holds a person, not an object" in fails(
        world, 2, M("couch"), {"action": "find_person", "person": "John", "output": "j"},
        {"action": "pick", "object": "j"})
    assert "variable 'c' holds an object, not a person" in fails(
        world, 2, M("counter"), {"action": "find_object", "object": "coke", "output": "c"},
        {"action": "give", "person": "c"})


# ---- mutations of a ground-truth plan ----------------------------------------------------------------
GT = (M("counter"), {"action": "pick", "object": "coke"}, M("table"), {"action": "place", "destination": "table"},
      M("living room"), {"action": "find_person", "person": "John", "output": "j"},
      {"action": "say", "person": "j", "text": "the coke is on the table"})
GT_GOALS = (g.ObjectAt(object="coke", location="table"), g.Told(person="p1", text="the coke is on the table"))


def test_ground_truth_succeeds(world):
    r = ok(world, *GT)
    assert goals_met(r, *GT_GOALS) == [True, True]


@pytest.mark.parametrize("name, plan, stop, contains", [
    ("drop pick", GT[:1] + GT[2:], 2, "robot holds nothing"),
    ("wrong place", GT[:2] + (M("bookcase"),) + GT[3:], 3, "not at 'table'"),
    ("swap steps", (GT[1], GT[0]) + GT[2:], 0, "robot at 'entrance', coke is on 'counter'"),
    ("unknown location", GT[:2] + (M("garage"),) + GT[3:], 2, "unknown destination 'garage'"),
    ("unbound variable", GT[:6] + ({"action": "say", "person": "k", "text": "hi"},), 6, "'k' is not a person"),
])
def test_mutations_fail(world, name, plan, stop, contains):
    reason = fails(world, stop, *plan)
    assert contains in reason, reason


def test_partial_run_keeps_state_reached(world):
    r = run(world, *(GT[:4] + (M("garage"),) + GT[5:]))
    assert r.stopped_at == 4
    assert goals_met(r, *GT_GOALS) == [True, False]


# ---- the net and the compiled world -----------------------------------------------------------------
def test_compiled_world_is_reused_and_runs_are_independent(world):
    ex = Executor()
    cw = compile_world(world)
    first = ex.run(actions(*GT), cw)
    again = ex.run(actions(*GT), cw)
    assert first.state == again.state
    fresh = ex.run(Plan(), world)
    assert fresh.state.object_at["coke_1"] == "counter" and fresh.state.robot == "entrance"
    ex.run(Plan(), world)
    assert ex.cache.hits >= 1


def test_marking_is_the_state(world):
    ex = Executor()
    ex.run(actions(M("counter"), {"action": "pick", "object": "coke"}), world)
    marking = ex.anet.net.get_marking()
    assert set(marking["robot"]) == {"counter"}
    assert set(marking["hand"]) == {"coke_1"}
    assert ("coke_1", "robot") in marking["object_at"]


def test_broken_world_is_a_clear_error():
    w = house()
    w.objects[0].location = "garage"
    with pytest.raises(WorldError, match="object 'coke_1' is at unknown place 'garage'"):
        compile_world(w)


def test_read_arc_checks_its_tokens_under_an_explicit_binding():
    from voiceplan.sim.net import PetriNet, Place, Read, Substitution, Transition, Variable

    net = PetriNet("read")
    net.add_place(Place("p", ["here"]))
    net.add_transition(Transition("t"))
    net.add_input("p", "t", Read(Variable("x")))
    t = net.transition("t")
    assert t.enabled(Substitution(x="here")) and not t.enabled(Substitution(x="elsewhere"))
    t.fire(Substitution(x="here"))
    assert list(net.place("p").tokens) == ["here"]  # read, not consumed


def test_every_action_has_a_transition():
    from voiceplan.plans.schema import ACTION_NAMES

    ex = Executor()
    assert {t.name for t in ex.anet.net.transition()} == set(ACTION_NAMES)


def test_plan_with_action_model(world):
    plan = Plan(actions=[Action(action="move_to", destination="kitchen")])
    assert execute(plan, world).complete


def test_gender_word_as_person_reference(world):
    r = ok(world, M("living room"), {"action": "find_person", "person": "woman", "output": "w"},
           {"action": "count", "person": "women", "output": "n"})
    assert r.state.kb["w"] == ("person", "p2")
    r = ok(world, M("living room"), {"action": "count", "person": "person", "person_info": "woman", "output": "n"},
           M("operator"), {"action": "say", "text": "{n}"})
    women = g.Told(person="operator", about={"count": "women", "info": None, "in": "living room"})
    assert goals_met(r, women) == [True]


def test_execute_accepts_plan_json(world):
    from voiceplan.plans.parse import PlanError

    assert execute('{"actions": [{"action": "move_to", "destination": "table"}]}', world).state.robot == "table"
    with pytest.raises(PlanError, match="not JSON"):
        execute("{", world)
    r = execute(actions(M("table")), world)
    assert r.final["robot"] == "table" and r.to_dict()["executed"] == 1


# ---- movable receptacles (ALFRED's mug, bowl, pot: a location named like an object id) ----------------
@pytest.fixture(scope="module")
def kitchen() -> WorldState:
    return WorldState(
        arena="alfred-like", rooms=["kitchen"], robot_location="start", operator_location="start",
        locations=[Location(name="start", room="kitchen"), Location(name="table", room="kitchen", placement=True),
                   Location(name="desk", room="kitchen", placement=True),
                   Location(name="fridge", room="kitchen", placement=True, openable=True, is_open=True),
                   Location(name="mug", room="kitchen", placement=True)],
        objects=[WorldObject(id="mug", name="mug", category="mugs", location="table"),
                 WorldObject(id="pen_1", name="pen", category="pens", location="desk")])


PEN_IN_MUG = (M("desk"), {"action": "pick", "object": "pen"}, M("mug"), {"action": "place", "destination": "mug"})


def test_movable_receptacle_is_where_its_object_is(kitchen):
    r = ok(kitchen, *PEN_IN_MUG)
    assert r.state.robot == "table"  # move_to(mug) went to where the mug lies
    assert r.state.object_at["pen_1"] == "mug"
    r = ok(kitchen, *PEN_IN_MUG, {"action": "pick", "object": "mug"}, M("fridge"),
           {"action": "place", "destination": "fridge"})
    assert goals_met(r, g.ObjectAt(object="pen", location="mug"), g.ObjectAt(object="mug", location="fridge"),
                     g.ObjectAt(object="pen", location="fridge"), g.ObjectAt(object="pen", location="table")) \
        == [True, True, True, False]


def test_contents_travel_with_the_receptacle(kitchen):
    r = ok(kitchen, *PEN_IN_MUG, {"action": "pick", "object": "mug"})
    assert goals_met(r, g.Holding(person="robot", object="pen"),
                     g.Holding(person="robot", object="mug")) == [True, True]
    r = ok(kitchen, *PEN_IN_MUG, {"action": "pick", "object": "mug"}, M("fridge"),
           {"action": "place", "destination": "fridge"}, {"action": "find_object", "object": "pen", "output": "p"},
           {"action": "pick", "object": "p"})
    assert r.state.robot == "fridge" and r.state.hand == "pen_1"


def test_movable_receptacle_failures(kitchen):
    assert "robot at 'desk', mug is on 'table'" in fails(kitchen, 2, M("desk"), {"action": "pick", "object": "pen"},
                                                         {"action": "place", "destination": "mug"})
    assert "mug is held by the robot" in fails(kitchen, 2, M("table"), {"action": "pick", "object": "mug"}, M("mug"))
    assert "cannot put mug into itself" in fails(kitchen, 2, M("table"), {"action": "pick", "object": "mug"},
                                                 {"action": "place", "destination": "mug"})
    reason = fails(kitchen, 5, *PEN_IN_MUG, {"action": "pick", "object": "mug"}, {"action": "pick", "object": "pen"})
    assert "hand not empty (holding mug)" in reason
