"""Scene building on small hand-written trajectories in ALFRED's format (no ALFRED data needed)."""
import pytest

from voiceplan.alfred.convert import convert_trajectory
from voiceplan.alfred.layouts import Receptacle, SceneLayout
from voiceplan.alfred.scene import START, Unconvertible, build_scene
from voiceplan.alfred.trajectory import TrajectoryError, parse_trajectory


def _oid(cls, x, y, z, sub=None):
    return f"{cls}|{x:+06.2f}|{y:+06.2f}|{z:+06.2f}" + (f"|{sub}" if sub else "")


def _coord(cls, x, y, z):
    return [cls, [4 * x, 4 * x, 4 * z, 4 * z, 4 * y, 4 * y]]


def goto(name, x, z):
    return {"discrete_action": {"action": "GotoLocation", "args": [name]},
            "planner_action": {"action": "GotoLocation", "location": f"loc|{round(x * 4)}|{round(z * 4)}|0|30"}}


def pick(name, oid, rec=None):
    pa = {"action": "PickupObject", "objectId": oid}
    if rec:
        pa["coordinateReceptacleObjectId"] = rec
    return {"discrete_action": {"action": "PickupObject", "args": [name]}, "planner_action": pa}


def put(name, dest, oid, rec_oid):
    return {"discrete_action": {"action": "PutObject", "args": [name, dest]},
            "planner_action": {"action": "PutObject", "objectId": oid, "receptacleObjectId": rec_oid}}


def act(action, args, **planner):
    return {"discrete_action": {"action": action, "args": args}, "planner_action": {"action": action, **planner}}


NOOP = act("NoOp", [])


def traj(task_type, params, steps, poses, floor_plan="FloorPlan5", toggles=(), descs=("Do it.",)):
    pddl = {"mrecep_target": "", "object_sliced": False, "object_target": "", "parent_target": "",
            "toggle_target": ""}
    pddl.update(params)
    return parse_trajectory({
        "task_type": task_type, "pddl_params": pddl, "task_id": "t",
        "plan": {"high_pddl": steps},
        "scene": {"floor_plan": floor_plan, "init_action": {"x": 0.0, "y": 0.9, "z": 0.0},
                  "object_poses": [{"objectName": f"{c}_{i}", "position": {"x": x, "y": y, "z": z}}
                                   for i, (c, x, y, z) in enumerate(poses)],
                  "object_toggles": [{"objectType": t, "isOn": False} for t in toggles]},
        "turk_annotations": {"anns": [{"task_desc": d} for d in descs]},
    }, "valid_seen", task_type, "trial_T1")


APPLE, PLATE = ("Apple", 1.0, 1.0, 1.0), ("Plate", 2.0, 0.9, 0.0)
APPLE_ID = _oid(*APPLE)
MICROWAVE = _oid("Microwave", 1.0, 0.9, 1.0)


def plate_trajectory():
    """ALFRED's movable-receptacle pattern 'go to the plate, put the apple on it, carry the plate'."""
    steps = [goto("microwave", 1.0, 0.5), pick("apple", APPLE_ID, _coord("Microwave", 1.0, 0.9, 1.0)),
             goto("plate", 2.0, 0.5), put("apple", "plate", APPLE_ID, _oid("Plate", *PLATE[1:])),
             pick("plate", _oid("Plate", *PLATE[1:]), _coord("CounterTop", 2.0, 0.8, 0.0)),
             goto("microwave", 1.0, 0.5), put("plate", "microwave", _oid("Plate", *PLATE[1:]), MICROWAVE), NOOP]
    return traj("pick_and_place_with_movable_recep",
                {"object_target": "Apple", "mrecep_target": "Plate", "parent_target": "Microwave"},
                steps, [APPLE, PLATE, ("Plate", -2.0, 0.9, 0.0)])


def test_movable_receptacle_is_an_object_and_a_placement_location():
    scene = build_scene(plate_trajectory())
    world = scene.world
    plate_loc = world.location("plate")
    assert plate_loc is not None and plate_loc.placement and (plate_loc.x, plate_loc.y) == (2.0, 0.0)
    objects = {o.id: o for o in world.objects}
    assert objects["plate"].location == "countertop", "the receptacle instance: id == its location's name"
    assert objects["plate_1"].location != "plate", "the other plate is an ordinary object"
    assert objects["apple_1"].location == "microwave"
    assert [a.to_dict() for a in scene.plan.actions] == [
        {"action": "move_to", "destination": "microwave"}, {"action": "pick", "object": "apple"},
        {"action": "move_to", "destination": "plate"}, {"action": "place", "destination": "plate", "object": "apple"},
        {"action": "pick", "object": "plate"}, {"action": "move_to", "destination": "microwave"},
        {"action": "place", "destination": "microwave", "object": "plate"}]
    assert [g.model_dump() for g in scene.goals] == [
        {"pred": "object_at", "object": "apple", "location": "plate", "count": 1},
        {"pred": "object_at", "object": "plate", "location": "microwave", "count": 1}]
    assert world.location("microwave").appliance == "heat"
    assert all(loc.is_open for loc in world.locations)
    assert world.robot_location == world.operator_location == START and world.robot_xy == (0.0, 0.0)
    assert world.rooms == ["kitchen"] and {loc.room for loc in world.locations} == {"kitchen"}


def lamp_trajectory():
    clock, lamp = _oid("AlarmClock", 1.5, 0.6, 2.6), _oid("DeskLamp", 1.8, 0.6, 2.4)
    steps = [goto("desklamp", 1.5, 1.5), act("ToggleObject", ["desklamp"], objectId=lamp),
             pick("alarmclock", clock, _coord("SideTable", 1.6, 0.5, 2.5)), NOOP]
    return traj("look_at_obj_in_light", {"object_target": "AlarmClock", "toggle_target": "DeskLamp"}, steps,
                [("AlarmClock", 1.5, 0.6, 2.6), ("AlarmClock", -3.0, 0.6, 0.0)], floor_plan="FloorPlan301",
                toggles=("DeskLamp",))


def test_object_goto_target_becomes_a_non_placement_location():
    scene = build_scene(lamp_trajectory())
    world = scene.world
    assert world.rooms == ["bedroom"]
    lamp_loc = world.location("desklamp")
    assert lamp_loc is not None and not lamp_loc.placement and (lamp_loc.x, lamp_loc.y) == (1.8, 2.4)
    lamp = next(o for o in world.objects if o.name == "desklamp")
    assert lamp.location == "desklamp" and lamp.toggleable and not lamp.is_on
    clock = next(o for o in world.objects if o.name == "alarmclock" and o.location == "desklamp")
    assert clock.id.startswith("alarmclock_"), "picked from where the robot stood"
    assert [g.model_dump() for g in scene.goals] == [
        {"pred": "holding", "person": "robot", "object": "alarmclock"}, {"pred": "is_on", "object": "desklamp"}]


def test_plan_that_needs_an_unvisited_appliance_is_dropped():
    steps = [goto("countertop", 1.0, 0.5), pick("apple", APPLE_ID, _coord("CounterTop", 1.0, 0.9, 1.0)),
             act("HeatObject", [""], objectId=MICROWAVE), NOOP]
    t = traj("pick_heat_then_place_in_recep", {"object_target": "Apple", "parent_target": "CounterTop"}, steps, [APPLE])
    with pytest.raises(Unconvertible) as err:
        build_scene(t)
    assert err.value.reason == "appliance_not_at_robot: HeatObject"


def test_process_without_argument_uses_the_held_object():
    steps = [goto("countertop", 1.0, 0.5), pick("apple", APPLE_ID, _coord("CounterTop", 1.0, 0.9, 1.0)),
             goto("microwave", 1.0, 0.5), act("HeatObject", [""], objectId=MICROWAVE),
             goto("countertop", 1.0, 0.5), put("apple", "countertop", APPLE_ID, _oid("CounterTop", 1, 0.9, 1)),
             NOOP]
    t = traj("pick_heat_then_place_in_recep", {"object_target": "Apple", "parent_target": "CounterTop"}, steps, [APPLE])
    scene = build_scene(t)
    assert {"action": "heat", "object": "apple"} in scene.plan.to_dict()["actions"]
    assert [g.pred for g in scene.goals] == ["heated", "object_at"]


def test_slicing_and_unknown_actions_are_dropped_with_reasons():
    sliced = traj("pick_and_place_simple", {"object_target": "Apple", "parent_target": "Fridge", "object_sliced": True},
                  [goto("countertop", 1, 1), act("SliceObject", ["apple"], objectId=APPLE_ID)], [APPLE])
    with pytest.raises(Unconvertible, match="slices"):
        convert_trajectory(sliced)
    odd = traj("pick_and_place_simple", {"object_target": "Apple", "parent_target": "Fridge"},
               [goto("countertop", 1, 1), act("DanceObject", ["apple"])], [APPLE])
    with pytest.raises(Unconvertible, match="unmappable_action: DanceObject"):
        build_scene(odd)


def test_layout_adds_receptacles_and_objects_go_to_the_nearest():
    layout = SceneLayout("FloorPlan5", (
        Receptacle("countertop", _oid("CounterTop", 2.0, 0.9, 0.1), (2.0, 0.9, 0.1)),
        Receptacle("drawer", _oid("Drawer", -2.0, 0.8, 0.0), (-2.0, 0.8, 0.0)),
        Receptacle("cabinet", _oid("Cabinet", 5.0, 0.5, 5.0), (5.0, 0.5, 5.0))))
    world = build_scene(plate_trajectory(), layout).world
    assert {"countertop", "drawer", "cabinet", "microwave", "plate", START} == {loc.name for loc in world.locations}
    other_plate = next(o for o in world.objects if o.id == "plate_1")
    assert other_plate.location == "drawer", "on top of the drawer's reference point: penalised, but nothing nearer"


def test_instruction_normalised_and_all_annotations():
    steps = [goto("desklamp", 1.5, 1.5), act("ToggleObject", ["desklamp"], objectId=_oid("DeskLamp", 1.8, 0.6, 2.4)),
             pick("alarmclock", _oid("AlarmClock", 1.5, 0.6, 2.6))]
    t = traj("look_at_obj_in_light", {"object_target": "AlarmClock", "toggle_target": "DeskLamp"}, steps,
             [("AlarmClock", 1.5, 0.6, 2.6)], floor_plan="FloorPlan301",
             descs=("  Look at\n the clock  ", "Turn on the lamp."))
    first = convert_trajectory(t)
    both = convert_trajectory(t, annotations="all")
    assert [e.command for e in first] == ["Look at the clock"]
    assert [e.id for e in both] == ["alfred/valid_seen/look_at_obj_in_light/trial_T1/0",
                                    "alfred/valid_seen/look_at_obj_in_light/trial_T1/1"]
    assert both[0].split == "alfred_valid_seen" and both[0].source == "alfred"
    assert both[0].frame == {"task": "look_at_obj_in_light", "object_target": "AlarmClock", "toggle_target": "DeskLamp"}


def test_malformed_trajectory_is_a_clear_error():
    with pytest.raises(TrajectoryError) as err:
        parse_trajectory({"task_type": "x"}, "train", "task", "trial")
    assert err.value.reason == "malformed_trajectory"


def test_open_and_close_steps_map_to_open_and_close():
    apple = APPLE_ID
    fridge = _oid("Fridge", 1.0, 0.0, 1.0)
    steps = [goto("countertop", 1.0, 0.5), pick("apple", apple, _coord("CounterTop", 1.0, 0.9, 1.0)),
             goto("fridge", 1.0, 0.5), act("OpenObject", ["fridge"], objectId=fridge),
             put("apple", "fridge", apple, fridge), act("CloseObject", ["fridge"], objectId=fridge), NOOP]
    params = {"object_target": "Apple", "parent_target": "Fridge"}
    scene = build_scene(traj("pick_and_place_simple", params, steps, [APPLE]))
    assert [a.action for a in scene.plan.actions] == ["move_to", "pick", "move_to", "open", "place", "close"]
    fridge_loc = scene.world.location("fridge")
    assert fridge_loc.openable and not fridge_loc.is_open
    assert all(loc.is_open for loc in scene.world.locations if loc.name != "fridge")
    put_first = steps[:3] + [put("apple", "fridge", apple, fridge), act("OpenObject", ["fridge"], objectId=fridge)]
    with pytest.raises(Unconvertible, match="closed_location"):
        build_scene(traj("pick_and_place_simple", params, put_first, [APPLE]))
