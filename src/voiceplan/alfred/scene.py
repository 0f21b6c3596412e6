"""World state and ground-truth plan of one ALFRED trajectory.

ALFRED's high-level plans name classes (`countertop`, `apple`) and let the agent reach everything visible
from where it stands; voiceplan's executor (docs/actions.md) needs a world in which every step's
preconditions hold literally. So the plan is replayed here while the world is built:

- one room per scene; one placement location per static receptacle class (all instances of a class are one
  location, named as the plan names it), at the instance the plan uses (else the one nearest the robot);
- a GotoLocation target that is an object (`desklamp`, `apple`) becomes a non-placement location at that
  object's position;
- an object the plan picks up starts where the robot stands when it picks it (ALFRED's "reachable from
  here"); every other object starts on its nearest receptacle instance;
- a movable receptacle the task puts things into (`bowl`, `plate`, ...) is both an object and a placement
  location of the same name (object id == location name): it is wherever that object is, so `move_to` it
  means going to where it lies, `place` into it needs it at the robot's location, and what is in it
  travels with it (the semantics the simulator must give such a location; see docs/actions.md).

A trajectory whose plan cannot be replayed under these rules raises Unconvertible with a short reason.
"""
from __future__ import annotations

import math
from dataclasses import dataclass, field

from voiceplan.alfred.facts import AlfredFacts, facts, name_of
from voiceplan.alfred.task_goals import ROBOT, alfred_goals
from voiceplan.alfred.layouts import Receptacle, SceneLayout
from voiceplan.alfred.trajectory import Ref, Step, Trajectory, Xyz
from voiceplan.plans.schema import Action, Plan
from voiceplan.world.goals import Goal
from voiceplan.world.state import Location, WorldObject, WorldState

START = "start"              # the generic location where the robot (and the operator) starts
MATCH_TOLERANCE_M = 0.15     # an objectId's position vs the same instance's pose / layout entry
PROCESS = {"HeatObject": "heat", "CoolObject": "cool", "CleanObject": "clean"}
DIGITS = 3


class Unconvertible(ValueError):
    """The trajectory cannot become an executable example; `reason` is its drop-count key."""

    def __init__(self, reason: str) -> None:
        super().__init__(reason)
        self.reason = reason


@dataclass
class _Instance:
    name: str
    key: str
    xyz: Xyz
    toggleable: bool = False
    is_on: bool = False
    initially_on: bool = False
    initial: str | None = None
    current: str | None = None
    id: str = ""


@dataclass
class _Replay:
    """Executor state while the ALFRED plan is replayed."""

    robot: str = START
    held: _Instance | None = None
    processed: dict[str, set[str]] = field(default_factory=lambda: {"heat": set(), "cool": set(), "clean": set()})
    actions: list[Action] = field(default_factory=list)


@dataclass(frozen=True)
class SceneExample:
    world: WorldState
    plan: Plan
    goals: list[Goal]


def _dist(a: tuple[float, ...], b: tuple[float, ...]) -> float:
    return math.dist(a, b)


def _xz(xyz: Xyz) -> tuple[float, float]:
    return xyz[0], xyz[2]


class _SceneBuilder:
    def __init__(self, traj: Trajectory, layout: SceneLayout | None) -> None:
        self.traj = traj
        self.fx: AlfredFacts = facts()
        self.room = self.fx.room_of(traj.floor_plan)
        self.instances = sorted(
            (_Instance(p.name, f"{p.object_name}@{p.xyz}", p.xyz) for p in traj.poses),
            key=lambda i: (i.name, i.key))
        self.static = self._static_receptacles(layout)
        self._static_by_id = sorted(self.static, key=lambda r: r.object_id)
        self.mreceps = self._movable_receptacles()
        self.mrecep_instance: dict[str, _Instance] = {}
        self.loc_xz: dict[str, tuple[float, float]] = {START: traj.start_xz}
        self.placement: dict[str, bool] = {START: False}
        # locations the plan opens or closes start in the state their first open / close needs
        self.initially_open: dict[str, bool] = {}
        for step in traj.steps:
            if step.action in ("OpenObject", "CloseObject") and step.args:
                self.initially_open.setdefault(step.args[0], step.action == "CloseObject")
        self.is_open = dict(self.initially_open)

    # ---- instances ---------------------------------------------------------------------------
    def _resolve(self, ref: Ref | None, name: str | None = None) -> _Instance | None:
        """The instance an objectId names (same class, position within tolerance)."""
        if ref is None or ref.xyz is None:
            return None
        name = name or ref.name
        best = min((i for i in self.instances if i.name == name), key=lambda i: _dist(i.xyz, ref.xyz),
                   default=None)
        return best if best is not None and _dist(best.xyz, ref.xyz) <= MATCH_TOLERANCE_M else None

    def _nearest_unplaced(self, name: str, near: tuple[float, float]) -> _Instance | None:
        free = [i for i in self.instances if i.name == name and i.initial is None]
        return min(free, key=lambda i: (_dist(_xz(i.xyz), near), i.key), default=None)

    def _fixture(self, ref: Ref | None, name: str) -> _Instance:
        """A toggled object (desk lamp, floor lamp): not in object_poses, known from the plan."""
        found = self._resolve(ref, name)
        if found is not None:
            return found
        xyz = ref.xyz if ref is not None and ref.xyz is not None else None
        if xyz is None:
            x, z = self.loc_xz.get(self.state.robot, self.traj.start_xz)
            xyz = (x, 0.0, z)
        inst = _Instance(name, f"{ref.object_id if ref else name}@{xyz}", xyz)
        self.instances.append(inst)
        return inst

    # ---- receptacles -------------------------------------------------------------------------
    def _static_receptacles(self, layout: SceneLayout | None) -> list[Receptacle]:
        """Static receptacle instances: the layout's, plus those the plan touches (without a layout, or
        classes ALFRED's layouts omit such as stove burners)."""
        found = [r for r in (layout.receptacles if layout else ()) if self.fx.is_static_receptacle(r.name)]
        self.first_use: dict[str, Receptacle] = {}
        for step in self.traj.steps:
            for ref in (step.receptacle, step.target):
                if ref is None or ref.xyz is None or not self.fx.is_static_receptacle(ref.name):
                    continue
                match = min((r for r in found if r.name == ref.name), key=lambda r: _dist(r.xyz, ref.xyz),
                            default=None)
                if match is None or _dist(match.xyz, ref.xyz) > MATCH_TOLERANCE_M:
                    match = Receptacle(ref.name, ref.object_id or f"{ref.name}@{ref.xyz}", ref.xyz)
                    found.append(match)
                self.first_use.setdefault(ref.name, match)
        return found

    def _movable_receptacles(self) -> set[str]:
        """Movable receptacles used as receptacles: put destinations, and the task's mrecep_target."""
        names = {s.args[1] for s in self.traj.steps
                 if s.action == "PutObject" and len(s.args) == 2 and s.args[1] in self.fx.movable_receptacles}
        if self.traj.task_type == "pick_and_place_with_movable_recep":
            mrecep = self._param("mrecep_target")
            if mrecep:
                names.add(mrecep)
        return names

    def _param(self, key: str) -> str:
        """A pddl_params class name as the plan names it ("" when unset)."""
        return name_of(str(self.traj.pddl_params.get(key) or ""))

    def _gotos(self) -> list[tuple[int, Step]]:
        return [(n, s) for n, s in enumerate(self.traj.steps) if s.action == "GotoLocation"]

    def _goto_target(self, index: int, name: str) -> Xyz | None:
        """Where the object of class `name` acted on after the GotoLocation at `index` (before the next
        one) is: its pose, or the position its objectId records (fixtures such as lamps have no pose)."""
        for step in self.traj.steps[index + 1:]:
            if step.action == "GotoLocation":
                break
            for ref in (step.target, step.receptacle):
                if ref is not None and ref.name == name and ref.xyz is not None:
                    inst = self._resolve(ref)
                    return inst.xyz if inst is not None else ref.xyz
        return None

    def _locations(self) -> None:
        """Every location's position and whether it holds objects."""
        start = self.traj.start_xz
        goto_xz: dict[str, tuple[float, float]] = {}
        for _, step in self._gotos():
            if step.args and step.agent_xz is not None:
                goto_xz.setdefault(step.args[0], step.agent_xz)
        statics = {r.name for r in self.static}
        statics |= {s.args[0] for _, s in self._gotos() if s.args and self.fx.is_static_receptacle(s.args[0])}
        for name in sorted(statics):
            if name in self.first_use:
                xz = _xz(self.first_use[name].xyz)
            else:
                near = goto_xz.get(name, start)
                inst = min((r for r in self.static if r.name == name),
                           key=lambda r: (_dist(_xz(r.xyz), near), r.object_id), default=None)
                xz = _xz(inst.xyz) if inst is not None else near
            self.loc_xz[name], self.placement[name] = xz, True
        for name in sorted(self.mreceps):
            self.placement[name] = True
        for index, step in self._gotos():
            if not step.args:
                raise Unconvertible("malformed_step: GotoLocation")
            name = step.args[0]
            if name in self.placement:
                continue
            xyz = self._goto_target(index, name)
            if xyz is None:
                near = step.agent_xz or start
                inst = min((i for i in self.instances if i.name == name),
                           key=lambda i: (_dist(_xz(i.xyz), near), i.key), default=None)
                xyz = inst.xyz if inst is not None else None
            self.loc_xz[name] = _xz(xyz) if xyz is not None else (step.agent_xz or start)
            self.placement[name] = False

    def _mrecep(self, name: str, place_at: str | None = None) -> _Instance:
        """The instance of movable receptacle `name` the plan uses. Not yet placed, it starts at
        `place_at` (the robot's location when the plan first reaches it there), else on the receptacle
        it is picked up from, else on its nearest static receptacle."""
        inst = self.mrecep_instance.get(name)
        if inst is None:
            refs = [r for s in self.traj.steps for r in (s.target, s.receptacle) if r is not None and r.name == name]
            inst = next((i for i in map(self._resolve, refs) if i is not None), None)
            if inst is None:
                inst = self._nearest_unplaced(name, self.traj.start_xz)
            if inst is None:
                raise Unconvertible(f"missing_object: {name}")
            self.loc_xz[name] = _xz(inst.xyz)
            self.mrecep_instance[name] = inst
        if inst.initial is None:
            inst.initial = inst.current = place_at or self._picked_from(inst) or self._nearest_static(inst.xyz)
        return inst

    def _picked_from(self, inst: _Instance) -> str | None:
        for step in self.traj.steps:
            if step.action == "PickupObject" and self._resolve(step.target) is inst and step.receptacle is not None:
                name = step.receptacle.name
                return name if self.placement.get(name) and name not in self.mreceps else None
        return None

    def _nearest_static(self, xyz: Xyz) -> str:
        """The class of the static receptacle instance an object most likely lies on (ties: objectId)."""
        score = self.fx.receptacle_score
        best: tuple[float, str, str] | None = None
        for r in self._static_by_id:
            candidate = (score(xyz, r.name, r.xyz), r.object_id, r.name)
            if best is None or candidate < best:
                best = candidate
        return best[2] if best is not None else START

    # ---- replay ------------------------------------------------------------------------------
    def _at_robot(self, inst: _Instance) -> bool:
        return inst.current == self.state.robot

    def _replay(self) -> None:
        st = self.state = _Replay()
        for step in self.traj.steps:
            a, args = step.action, step.args
            if a == "NoOp":
                continue
            if a == "GotoLocation":
                dest = args[0]
                if dest in self.mreceps:
                    where = self._mrecep(dest).current
                    if where is None or where == ROBOT:
                        raise Unconvertible("move_to_held_receptacle")
                    st.robot = where
                else:
                    st.robot = dest
                st.actions.append(Action(action="move_to", destination=dest))
            elif a == "PickupObject":
                self._pick(step)
            elif a == "PutObject":
                self._put(step)
            elif a in PROCESS:
                self._process(step, PROCESS[a])
            elif a == "ToggleObject":
                self._toggle(step)
            elif a in ("OpenObject", "CloseObject"):
                self._open_close(step, a == "OpenObject")
            else:
                raise Unconvertible(f"unmappable_action: {a}")

    def _open_close(self, step: Step, opening: bool) -> None:
        """ALFRED's high-level plans never open or close (GotoLocation/PickupObject do it below the
        plan), so every location starts open; a plan that does is honoured (see `initially_open`)."""
        st, verb = self.state, "open" if opening else "close"
        if len(step.args) != 1:
            raise Unconvertible(f"malformed_step: {step.action}")
        dest = step.args[0]
        if dest != st.robot:
            raise Unconvertible(f"{verb}_not_at_robot")
        if self.is_open[dest] == opening:
            raise Unconvertible(f"{verb}_of_{'open' if opening else 'closed'}_location")
        self.is_open[dest] = opening
        st.actions.append(Action(action=verb, destination=dest))

    def _require_open(self, where: str) -> None:
        if not self.is_open.get(where, True):
            raise Unconvertible("closed_location")

    def _pick(self, step: Step) -> None:
        st = self.state
        if len(step.args) != 1:
            raise Unconvertible("malformed_step: PickupObject")
        name = step.args[0]
        if st.held is not None:
            raise Unconvertible("pick_while_holding")
        inst = self._mrecep(name, place_at=st.robot) if name in self.mreceps else self._resolve(step.target, name)
        if inst is None:
            inst = self._nearest_unplaced(name, self.loc_xz.get(st.robot, self.traj.start_xz))
        if inst is None:
            raise Unconvertible(f"missing_object: {name}")
        if inst.initial is None:
            inst.initial = inst.current = st.robot
        if not self._at_robot(inst):
            raise Unconvertible("pick_not_at_robot")
        self._require_open(st.robot)
        inst.current, st.held = ROBOT, inst
        st.actions.append(Action(action="pick", object=name))

    def _put(self, step: Step) -> None:
        st = self.state
        if len(step.args) != 2:
            raise Unconvertible("malformed_step: PutObject")
        obj, dest = step.args
        if st.held is None or st.held.name != obj:
            raise Unconvertible("put_object_not_held")
        if not self.placement.get(dest, False):
            raise Unconvertible("put_on_non_receptacle")
        reachable = dest == st.robot or (
            dest in self.mreceps and self._mrecep(dest, place_at=st.robot).current == st.robot)
        if not reachable:
            raise Unconvertible("put_destination_not_at_robot")
        self._require_open(dest)
        st.held.current, st.held = dest, None
        st.actions.append(Action(action="place", object=obj, destination=dest))

    def _process(self, step: Step, kind: str) -> None:
        st = self.state
        if st.held is None:
            raise Unconvertible(f"{kind}_without_object")
        name = step.args[0] if step.args and step.args[0] else st.held.name
        if name != st.held.name:
            raise Unconvertible(f"{kind}_object_not_held")
        if self.fx.appliances.get(st.robot) != kind:
            raise Unconvertible(f"appliance_not_at_robot: {step.action}")
        st.processed[kind].add(name)
        st.actions.append(Action(action=kind, object=name))

    def _toggle(self, step: Step) -> None:
        st = self.state
        if len(step.args) != 1:
            raise Unconvertible("malformed_step: ToggleObject")
        name = step.args[0]
        inst = self._fixture(step.target, name)
        inst.toggleable = True
        if inst.initial is None:
            inst.initial = inst.current = st.robot
            inst.is_on = inst.initially_on = self.traj.toggles_on.get(name, False)
        if not self._at_robot(inst):
            raise Unconvertible("toggle_not_at_robot")
        inst.is_on = not inst.is_on
        st.actions.append(Action(action="toggle", object=name))

    # ---- placing the rest ---------------------------------------------------------------------
    def _place_rest(self) -> None:
        if self.traj.task_type == "pick_and_place_with_movable_recep":
            obj, mrecep = self._param("object_target"), self._param("mrecep_target")
            if obj and mrecep and not any(i.name == obj and i.initial is not None for i in self.instances):
                # the object is in the movable receptacle from the start (the plan only moves the receptacle)
                holder = self._mrecep(mrecep)
                inst = self._nearest_unplaced(obj, _xz(holder.xyz))
                if inst is None:
                    raise Unconvertible(f"missing_object: {obj}")
                inst.initial = inst.current = mrecep
        for name in sorted(self.mreceps):
            self._mrecep(name)
        for inst in self.instances:
            if inst.initial is None:
                inst.initial = inst.current = self._nearest_static(inst.xyz)

    # ---- goals --------------------------------------------------------------------------------
    def _met(self, goal: Goal) -> bool:
        st, pred = self.state, goal.pred
        if pred == "object_at":
            return sum(1 for i in self.instances if i.name == goal.object and i.current == goal.location) >= goal.count
        if pred == "holding":
            return goal.person == ROBOT and st.held is not None and st.held.name == goal.object
        if pred == "is_on":
            return any(i.name == goal.object and i.toggleable and i.is_on for i in self.instances)
        if pred in ("heated", "cooled", "cleaned"):
            return goal.object in st.processed[{"heated": "heat", "cooled": "cool", "cleaned": "clean"}[pred]]
        return False

    # ---- output -------------------------------------------------------------------------------
    def _assign_ids(self) -> None:
        counters: dict[str, int] = {}
        movable = {id(inst): name for name, inst in self.mrecep_instance.items()}
        for inst in sorted(self.instances, key=lambda i: (i.name, i.key)):
            if id(inst) in movable:
                inst.id = movable[id(inst)]
                continue
            counters[inst.name] = counters.get(inst.name, 0) + 1
            inst.id = f"{inst.name}_{counters[inst.name]}"

    def _world(self) -> WorldState:
        def loc(name: str) -> Location:
            x, z = self.loc_xz.get(name, self.traj.start_xz)
            return Location(name=name, room=self.room, placement=self.placement[name], x=round(x, DIGITS),
                            y=round(z, DIGITS), openable=name in self.initially_open,
                            is_open=self.initially_open.get(name, True),
                            appliance=self.fx.appliances.get(name) if name not in self.mreceps else None)

        names = [START] + sorted(n for n in self.placement if n != START)
        objects = [WorldObject(id=i.id, name=i.name, category=i.name, location=i.initial or START,
                               toggleable=i.toggleable, is_on=i.initially_on)
                   for i in sorted(self.instances, key=lambda i: i.id)]
        sx, sz = self.traj.start_xz
        return WorldState(arena=f"alfred/{self.traj.floor_plan}", rooms=[self.room],
                          locations=[loc(n) for n in names], objects=objects, robot_location=START,
                          operator_location=START, robot_xy=(round(sx, DIGITS), round(sz, DIGITS)))

    def build(self) -> SceneExample:
        try:
            goals = alfred_goals(self.traj.task_type, self.traj.pddl_params)
        except ValueError as exc:
            raise Unconvertible(getattr(exc, "reason", f"bad_pddl_params: {exc}")) from exc
        self._locations()
        self._replay()
        self._place_rest()
        for goal in goals:
            if not self._met(goal):
                raise Unconvertible(f"goal_unmet: {goal.pred}")
        self._assign_ids()
        return SceneExample(self._world(), Plan(actions=self.state.actions), goals)


def build_scene(traj: Trajectory, layout: SceneLayout | None = None) -> SceneExample:
    """World state, ground-truth plan and goals of one (non-slicing) trajectory; raises Unconvertible."""
    try:
        builder = _SceneBuilder(traj, layout)
    except ValueError as exc:  # a floor plan outside ALFRED's numbering
        raise Unconvertible(f"unknown_floor_plan: {traj.floor_plan}") from exc
    return builder.build()
