"""Replay a plan in a world by firing the executor net, one explicit binding per action.

For each action the executor (1) checks the fields the action may carry, (2) resolves its references
against the current marking into a binding (which instance `drink` means here, where `operator` stands),
and (3) fires the action's transition with that binding. The net decides whether the step is enabled;
when it is not, execution stops there and the failed precondition is explained in words.
"""
from __future__ import annotations

import re
from collections.abc import Callable
from dataclasses import dataclass, field
from functools import cached_property
from typing import Any

from voiceplan.plans.parse import parse_plan
from voiceplan.plans.schema import EITHER_OBJECT_OR_PERSON, FIELD_RULES, FIELDS, OPERATOR, Action, Plan
from voiceplan.sim.compile import CompiledWorld, WorldCache
from voiceplan.sim.field_rules import EITHER_OBJECT_OR_PERSON, FIELD_RULES
from voiceplan.sim.net import EMPTY, FACT_PLACES, PLACES, ActionNet, MultiSet, Substitution, build_action_net
from voiceplan.sim.refs import ROBOT, WorldIndex, here
from voiceplan.sim.vocabulary import norm, norm_text, vocabulary
from voiceplan.world.state import WorldState

_VAR = re.compile(r"\{\s*([^{}\s]+)\s*\}")


class Blocked(Exception):
    """The step cannot be bound (an unknown name, a missing field): execution stops with this reason."""


def fields_of(action: Action) -> dict[str, str]:
    """The set fields; an empty string counts as unset, like an unset field of a ROS message."""
    values = vars(action)
    return {name: values[name].strip() for name in FIELDS if values[name] is not None and values[name].strip()}


def label(action: Action) -> str:
    """`pick(cola)`, `say('hello', John)`: how a step is named in a reason."""
    parts = []
    for name, value in fields_of(action).items():
        if name == "output":
            continue
        parts.append(repr(value if len(value) <= 40 else value[:37] + "...") if name == "text" else value)
    return f"{action.action}({', '.join(parts)})"


def check_fields(action: Action, f: dict[str, str]) -> None:
    required, optional = FIELD_RULES[action.action]
    missing = sorted(required - f.keys())
    if missing:
        raise Blocked(f"missing field(s) {', '.join(missing)}")
    extra = sorted(f.keys() - required - optional)
    if extra:
        raise Blocked(f"field(s) {', '.join(extra)} not allowed for {action.action}")
    if action.action in EITHER_OBJECT_OR_PERSON:
        if ("object" in f) == ("person" in f):
            raise Blocked("needs exactly one of object or person")
        if "object" in f and "person_info" in f or "person" in f and "object_info" in f:
            raise Blocked("object_info goes with object, person_info with person")


class MarkingView:
    """Read-only views of the current marking, built lazily for one step."""

    def __init__(self, anet: ActionNet, index: WorldIndex) -> None:
        self.anet = anet
        self.idx = index

    def _tokens(self, place: str) -> list[Any]:
        return list(self.anet.tokens(place))

    @cached_property
    def robot(self) -> str:
        return self._tokens("robot")[0]

    @cached_property
    def hand(self) -> str:
        return self._tokens("hand")[0]

    @cached_property
    def object_where(self) -> dict[str, str]:
        return dict(self._tokens("object_at"))

    @cached_property
    def person_where(self) -> dict[str, str]:
        return dict(self._tokens("person_at"))

    @cached_property
    def met(self) -> frozenset[str]:
        return frozenset(self._tokens("met"))

    @cached_property
    def kb(self) -> dict[str, tuple]:
        return dict(self._tokens("kb"))

    @cached_property
    def carried(self) -> tuple[tuple[str, str], ...]:
        return tuple(sorted(self._tokens("carried")))

    @cached_property
    def object_place(self) -> dict[str, str]:
        """Where each object really is (an object in a movable receptacle is where the receptacle is)."""
        if not self.carried:
            return self.object_where
        return {o: here(w, self.carried) for o, w in self.object_where.items()}

    @cached_property
    def switch(self) -> dict[str, bool]:
        return dict(self._tokens("switch"))

    @cached_property
    def is_open(self) -> dict[str, bool]:
        return dict(self._tokens("is_open"))

    def _last_steps(self, place: str) -> dict[str, int]:
        out: dict[str, int] = {}
        for eid, step in self._tokens(place):
            out[eid] = max(step, out.get(eid, -1))
        return out

    @cached_property
    def found_objects(self) -> dict[str, int]:
        return self._last_steps("found_object")

    @cached_property
    def found_people(self) -> dict[str, int]:
        return self._last_steps("found_person")

    def multiset(self, place: str):  # noqa: ANN201 - a SNAKES MultiSet copy, bound to a flush arc
        return self.anet.tokens(place).copy()

    def facts(self, place: str) -> tuple:
        return tuple(sorted(self._tokens(place), key=repr))


class Explain:
    """Words for the current marking, used by the net's failure sentences."""

    def __init__(self, view: MarkingView) -> None:
        self.view = view
        self.idx = view.idx

    def _place(self, where: str) -> str:
        return f"in room {where!r}" if self.idx.is_room(where) else f"at {where!r}"

    def robot(self) -> str:
        return self._place(self.view.robot)

    def held_id(self) -> str:
        return self.view.hand

    def held(self) -> str:
        return self.obj(self.view.hand) if self.view.hand != EMPTY else "nothing"

    def obj(self, oid: str) -> str:
        return self.idx.object_name(oid)

    def obj_where(self, oid: str) -> str:
        where = self.view.object_where.get(oid)
        if where is None:
            return "nowhere"
        if where == ROBOT:
            return "held by the robot"
        if where in self.idx.people:
            return f"held by {self.person(where)}"
        if where in self.idx.carriers:
            return f"in {where!r} ({self.obj_where(where)})"
        return f"on {where!r}" if where in self.idx.locations else f"in room {where!r}"

    def person(self, pid: str) -> str:
        return self.idx.person_name(pid)

    def person_where(self, pid: str) -> str:
        where = self.view.person_where.get(pid)
        return self._place(where) if where else "nowhere"

    def is_met(self, pid: str) -> bool:
        return pid in self.view.met

    def is_bound(self, var: str) -> bool:
        return var in self.view.kb


# ---- reference resolution against the marking ------------------------------------------------------
def _kind_word(value: tuple) -> str:
    return {"object": "an object", "person": "a person", "count": "a count", "attribute": "a description",
            "answer": "an answer"}.get(value[0], "a value")


def resolve_objects(ref: str, view: MarkingView) -> list[str]:
    """Instances an object reference may denote: a bound variable's object, else name/category matches."""
    value = view.kb.get(ref)
    if value is not None:
        if value[0] != "object":
            raise Blocked(f"variable {ref!r} holds {_kind_word(value)}, not an object")
        return [value[1]]
    ids = view.idx.objects_matching(ref)
    if not ids:
        raise Blocked(f"{ref!r} is not an object, a category or a bound variable")
    return list(ids)


def resolve_people(ref: str | None, info: str | None, view: MarkingView) -> list[str]:
    if ref:
        value = view.kb.get(ref)
        if value is not None:
            if value[0] != "person":
                raise Blocked(f"variable {ref!r} holds {_kind_word(value)}, not a person")
            pid = value[1]
            if info and not view.idx.person_info_matches(pid, info):
                raise Blocked(f"{view.idx.person_name(pid)} is not {info!r}")
            return [pid]
    ids = view.idx.people_matching(ref, info)
    if not ids:
        desc = " ".join(x for x in (ref or "person", info) if x)
        if ref and norm(ref) not in vocabulary().anyone_words and norm(ref) != OPERATOR \
                and not view.idx.people_matching(ref, None):
            raise Blocked(f"{ref!r} is not a person, operator or a bound variable")
        raise Blocked(f"nobody matches {desc!r}")
    return list(ids)


def best_object(cands: list[str], view: MarkingView, *prefer: Callable[[str], bool]) -> str:
    """The instance to use: satisfying the `prefer` tests in order, then the most recently found, then world order."""
    order = view.idx.order
    found = view.found_objects
    return min(cands, key=lambda o: (*(not p(o) for p in prefer), -found.get(o, -1), order.get(o, 0)))


def best_person(cands: list[str], view: MarkingView, *prefer: Callable[[str], bool]) -> str:
    order = view.idx.order
    found = view.found_people
    return min(cands, key=lambda p: (*(not t(p) for t in prefer), -found.get(p, -1), order.get(p, 0)))


def _with(view: MarkingView) -> Callable[[str], bool]:
    return lambda p: p in view.met and view.person_where.get(p) == view.robot


def _destination(dest: str, view: MarkingView) -> str:
    """The place a destination means now: the operator's place, where a movable receptacle is, a location."""
    if norm(dest) == OPERATOR:
        return view.person_where[OPERATOR]
    place = view.idx.place(dest) or dest
    if place in view.idx.carriers:
        where = here(place, view.carried)
        if where == ROBOT or where in view.idx.people:
            raise Blocked(f"{view.idx.object_name(place)} is {Explain(view).obj_where(place)}")
        return where
    return place


Binding = tuple[dict[str, Any], dict[str, Any]]  # (net variables, words for explanations)


def _held_or(ref: str | None, view: MarkingView) -> str:
    """The object an action on the held object means: the held one when it matches `ref`."""
    held = view.hand
    if ref is None:
        return held
    cands = resolve_objects(ref, view)
    return held if held in cands else best_object(cands, view)


def bind_move_to(a: dict[str, str], view: MarkingView, step: int) -> Binding:
    return {"r": view.robot, "d": _destination(a["destination"], view)}, {}


def bind_find_object(a: dict[str, str], view: MarkingView, step: int) -> Binding:
    ref, info, r = a["object"], a.get("object_info"), view.robot
    cands = resolve_objects(ref, view)
    where = view.object_place
    visible = [o for o in cands if o in where and view.idx.in_scope(where[o], r)]
    chosen = view.idx.select_by_info(visible, info) if visible else []
    if not chosen:
        chosen = view.idx.select_by_info(cands, info)
    desc = f"{info} {ref}" if info else ref
    if not chosen:
        raise Blocked(f"no {desc} in the world")
    o = best_object(chosen, view, lambda x: x in visible, lambda x: x not in view.found_objects)
    return ({"r": r, "o": o, "ol": view.object_where[o], "olp": where[o], "carried": view.multiset("carried"),
             "kb": view.multiset("kb"), "out": a.get("output"), "step": step}, {"ref": desc})


def bind_pick(a: dict[str, str], view: MarkingView, step: int) -> Binding:
    r = view.robot
    cands = resolve_objects(a["object"], view)
    o = best_object(cands, view, lambda x: view.object_place.get(x) == r,
                    lambda x: view.is_open.get(view.object_where.get(x, ""), True))
    return {"r": r, "o": o, "ol": view.object_where[o], "carried": view.multiset("carried")}, {}


def bind_place(a: dict[str, str], view: MarkingView, step: int) -> Binding:
    return {"r": view.robot, "o": _held_or(a.get("object"), view),
            "d": view.idx.place(a["destination"]) or a["destination"], "carried": view.multiset("carried")}, {}


def bind_give(a: dict[str, str], view: MarkingView, step: int) -> Binding:
    o = _held_or(a.get("object"), view)
    p = best_person(resolve_people(a["person"], None, view), view, _with(view), lambda x: x in view.met)
    return {"r": view.robot, "o": o, "p": p, "carried": view.multiset("carried")}, {}


def bind_find_person(a: dict[str, str], view: MarkingView, step: int) -> Binding:
    ref, info, r = a.get("person"), a.get("person_info"), view.robot
    cands = resolve_people(ref, info, view)
    where = view.person_where
    p = best_person(cands, view, lambda x: view.idx.in_scope(where[x], r), lambda x: x not in view.met)
    desc = " ".join(x for x in (ref or "person", info) if x)
    return ({"r": r, "p": p, "pl": where[p], "kb": view.multiset("kb"), "out": a.get("output"), "step": step},
            {"ref": repr(desc)})


def _bind_escort(a: dict[str, str], view: MarkingView, step: int) -> Binding:
    p = best_person(resolve_people(a["person"], None, view), view, _with(view), lambda x: x in view.met)
    dest = a.get("destination")
    d = _destination(dest, view) if dest else view.robot
    return {"r": view.robot, "p": p, "d": d, "dest": dest}, {}


def _optional_person(a: dict[str, str], view: MarkingView) -> str | None:
    if "person" not in a:
        return None
    return best_person(resolve_people(a["person"], None, view), view, _with(view), lambda x: x in view.met)


def bind_say(a: dict[str, str], view: MarkingView, step: int) -> Binding:
    text = a["text"]
    mentions = tuple(dict.fromkeys(_VAR.findall(text)))
    kb = view.kb
    rendered = _VAR.sub(lambda m: view.idx.render(kb[m.group(1)]) if m.group(1) in kb else m.group(0), text)
    return ({"r": view.robot, "p": _optional_person(a, view), "met": view.multiset("met"),
             "people": view.multiset("person_at"), "kb": view.multiset("kb"), "text": text,
             "mentions": mentions, "rendered": rendered}, {})


def bind_answer_question(a: dict[str, str], view: MarkingView, step: int) -> Binding:
    return ({"r": view.robot, "p": _optional_person(a, view), "met": view.multiset("met"),
             "people": view.multiset("person_at")}, {})


def bind_ask(a: dict[str, str], view: MarkingView, step: int) -> Binding:
    p = best_person(resolve_people(a["person"], None, view), view, _with(view), lambda x: x in view.met)
    text = norm_text(a["text"])
    answer = ("attribute", "name", "person", p) if "name" in text.split() else ("answer", p, text)
    return {"r": view.robot, "p": p, "kb": view.multiset("kb"), "out": a.get("output"), "answer": answer}, {}


def bind_count(a: dict[str, str], view: MarkingView, step: int) -> Binding:
    if "person" in a:
        kind, ref, info, where = "person", a["person"], a.get("person_info"), view.person_where
    else:
        kind, ref, info, where = "object", a["object"], a.get("object_info"), view.object_place
    matched = view.idx.count_set(kind, ref, info, view.robot, where)
    return {"r": view.robot, "kb": view.multiset("kb"), "out": a["output"], "kind": kind, "matched": matched}, {}


def bind_describe(a: dict[str, str], view: MarkingView, step: int) -> Binding:
    v, r = vocabulary(), view.robot
    if "person" in a:
        kind, info = "person", a.get("person_info")
        attr = v.person_attributes.get(norm(info)) if info else "all"
        if attr is None:
            raise Blocked(f"unknown attribute {info!r} (name, pose, gesture, clothing or gender)")
        e = best_person(resolve_people(a["person"], None, view), view, _with(view), lambda x: x in view.met)
    else:
        kind, info = "object", a.get("object_info")
        attr = v.object_attributes.get(norm(info), "all") if info else "all"
        cands = resolve_objects(a["object"], view)
        if info and norm(info) not in v.object_attributes:  # a selector such as "heaviest"
            at_robot = [o for o in cands if view.object_place.get(o) == r]
            cands = view.idx.select_by_info(at_robot or cands, info)
            if not cands:
                raise Blocked(f"no {info} {a['object']} in the world")
        e = best_object(cands, view, lambda x: view.object_place.get(x) == r)
    return ({"r": r, "objects": view.multiset("object_at"), "people": view.multiset("person_at"),
             "met": view.multiset("met"), "carried": view.multiset("carried"), "kind": kind, "e": e, "attr": attr,
             "kb": view.multiset("kb"), "out": a.get("output")}, {})


def bind_open_close(a: dict[str, str], view: MarkingView, step: int) -> Binding:
    return {"r": view.robot, "d": view.idx.place(a["destination"]) or a["destination"]}, {}


def bind_toggle(a: dict[str, str], view: MarkingView, step: int) -> Binding:
    r = view.robot
    o = best_object(resolve_objects(a["object"], view), view, lambda x: x in view.switch,
                    lambda x: view.object_place.get(x) == r)
    return {"r": r, "o": o, "s": view.switch.get(o, False), "ol": view.object_where[o],
            "carried": view.multiset("carried")}, {}


def bind_appliance(a: dict[str, str], view: MarkingView, step: int) -> Binding:
    return {"r": view.robot, "o": _held_or(a["object"], view)}, {}


BINDERS: dict[str, Callable[[dict[str, str], MarkingView, int], Binding]] = {
    "move_to": bind_move_to, "find_object": bind_find_object, "pick": bind_pick, "place": bind_place,
    "give": bind_give, "find_person": bind_find_person, "follow": _bind_escort, "guide": _bind_escort,
    "say": bind_say, "answer_question": bind_answer_question, "ask": bind_ask, "count": bind_count,
    "describe": bind_describe, "open": bind_open_close, "close": bind_open_close, "toggle": bind_toggle,
    "heat": bind_appliance, "cool": bind_appliance, "clean": bind_appliance,
}


# ---- execution results -------------------------------------------------------------------------------
@dataclass(frozen=True)
class FinalState:
    """The marking after the last executed step, as plain Python values (what goals are checked on)."""

    robot: str
    hand: str | None
    object_at: dict[str, str]
    person_at: dict[str, str]
    met: frozenset[str]
    is_open: dict[str, bool]
    switch: dict[str, bool]
    kb: dict[str, tuple]
    facts: dict[str, tuple]
    carried: tuple[tuple[str, str], ...] = ()

    @classmethod
    def read(cls, view: MarkingView) -> FinalState:
        return cls(robot=view.robot, hand=view.hand or None, object_at=view.object_where,
                   person_at=view.person_where, met=view.met, is_open=view.is_open, switch=view.switch,
                   kb=view.kb, facts={p: view.facts(p) for p in FACT_PLACES}, carried=view.carried)


@dataclass(frozen=True)
class Step:
    index: int
    action: dict[str, str]
    ok: bool
    reason: str | None = None


@dataclass
class Execution:
    """What happened when a plan ran: the steps that fired, where and why it stopped, the final state."""

    plan: Plan
    steps: list[Step]
    stopped_at: int | None
    reason: str | None
    state: FinalState
    index: WorldIndex = field(repr=False)

    @property
    def executed(self) -> int:
        return sum(1 for s in self.steps if s.ok)

    @property
    def complete(self) -> bool:
        return self.stopped_at is None

    @property
    def facts(self) -> dict[str, list]:
        return {name: [list(t) if isinstance(t, tuple) else t for t in toks]
                for name, toks in self.state.facts.items() if toks}

    def summary(self) -> dict[str, Any]:
        """Final state in words: where the robot is, what it holds, what moved, what is known."""
        w, s, idx = self.index.world, self.state, self.index
        return {
            "robot": s.robot,
            "holding": s.hand,
            "moved_objects": {o.id: s.object_at.get(o.id) for o in w.objects if s.object_at.get(o.id) != o.location},
            "moved_people": {p.id: s.person_at.get(p.id) for p in w.people if s.person_at.get(p.id) != p.location},
            "found_people": sorted(s.met - {OPERATOR}),
            "open": {loc.name: s.is_open.get(loc.name) for loc in w.locations
                     if loc.openable and s.is_open.get(loc.name) != loc.is_open},
            "switched": {o.id: s.switch.get(o.id) for o in w.objects if o.toggleable and s.switch.get(o.id) != o.is_on},
            "knowledge": {var: idx.render(value) for var, value in sorted(s.kb.items())},
        }

    @property
    def final(self) -> dict[str, Any]:
        return self.summary()

    def to_dict(self) -> dict[str, Any]:
        return {"executed": self.executed, "n_actions": len(self.plan.actions), "stopped_at": self.stopped_at,
                "reason": self.reason, "steps": [s.__dict__ for s in self.steps], "facts": self.facts,
                "final": self.summary()}


class Executor:
    """Holds the executor net (built once) and a cache of compiled worlds. Not thread-safe: one net, one marking."""

    def __init__(self, cache_size: int = 4096) -> None:
        self.anet = build_action_net()
        self.cache = WorldCache(cache_size)
        self.firings = 0

    def compiled(self, world: WorldState | CompiledWorld) -> CompiledWorld:
        return world if isinstance(world, CompiledWorld) else self.cache.get(world)

    def run(self, plan: Plan, world: WorldState | CompiledWorld) -> Execution:
        cw = self.compiled(world)
        self.load(cw)
        steps: list[Step] = []
        stopped_at = reason = None
        for i, action in enumerate(plan.actions):
            view = MarkingView(self.anet, cw.index)
            why = self._fire(action, view, i)
            steps.append(Step(i, action.to_dict(), why is None, why))
            if why is not None:
                stopped_at, reason = i, why
                break
        state = FinalState.read(MarkingView(self.anet, cw.index))
        return Execution(plan, steps, stopped_at, reason, state, cw.index)

    def load(self, cw: CompiledWorld) -> None:
        """Put the world's initial marking on the net (what `PetriNet.set_marking` does, with fast copies)."""
        for name in PLACES:
            place = self.anet.net.place(name)
            tokens = cw.initial.get(name)
            place.tokens = tokens.copy() if tokens is not None else MultiSet()

    def _fire(self, action: Action, view: MarkingView, step: int) -> str | None:
        """Fire one step; None when it fired, else the reason it could not."""
        f = fields_of(action)
        try:
            check_fields(action, f)
            binding, words = BINDERS[action.action](f, view, step)
        except Blocked as exc:
            return f"{label(action)}: {exc}"
        sub = Substitution(binding)
        transition = self.anet.transition(action.action)
        try:
            transition.fire(sub)
        except ValueError as exc:
            if not str(exc).startswith("transition not enabled"):
                raise
            return f"{label(action)}: {self.explain(action.action, sub, view, {**binding, **words})}"
        self.firings += 1
        return None

    def explain(self, action: str, sub: Substitution, view: MarkingView, words: dict[str, Any]) -> str:
        """The first precondition of `action` that `sub` does not meet, in words."""
        net = self.anet.net
        for check in self.anet.specs[action].checks:
            if check.guard is not None:
                ok = bool(net.globals(check.guard, sub.dict()))
            else:
                ok = check.label.check(sub, net.place(check.place).tokens)
            if not ok:
                return check.why(Explain(view), words)
        return "not enabled"


_DEFAULT: Executor | None = None


def default_executor() -> Executor:
    global _DEFAULT
    if _DEFAULT is None:
        _DEFAULT = Executor()
    return _DEFAULT


def execute(plan: Plan | dict[str, Any] | str, world: WorldState | CompiledWorld,
            executor: Executor | None = None) -> Execution:
    """Run `plan` (a Plan, or its dict / JSON text) in `world`; execution stops at the first step not enabled.

    Raises `voiceplan.plans.PlanError` when `plan` is not a plan (use `score` to get that as a metric).
    """
    if not isinstance(plan, Plan):
        plan = parse_plan(plan)
    return (executor or default_executor()).run(plan, world)
