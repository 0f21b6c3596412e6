"""The executor's actions as one coloured Petri net (SNAKES), following docs/actions.md.

The net's structure is the same for every world: a world enters only through the marking (where the robot,
objects and people are, which containers are open, the static facts such as which locations are
placements). So the net is built once per process and a world is "compiled" into an initial marking.

Each action is one transition. Its preconditions are its input arcs (a token must be there: the object on
the robot's location, an empty hand, ...) and its guard; its effects are its output arcs. A step is fired
with an explicit `Substitution` (the executor resolves the references, the net decides whether the step is
enabled). Every precondition is a `Check` carrying the sentence that explains it when it fails.
"""
from __future__ import annotations

import warnings
from collections.abc import Callable, Iterable
from dataclasses import dataclass
from typing import Any

with warnings.catch_warnings():
    warnings.filterwarnings("ignore", message="the imp module is deprecated", category=DeprecationWarning)
    from snakes.nets import (  # noqa: F401 - re-exported
        ArcAnnotation,
        Expression,
        Flush,
        Marking,
        MultiSet,
        PetriNet,
        Place,
        Substitution,
        Test,
        Transition,
        Tuple,
        Value,
        Variable,
    )

from voiceplan.plans.schema import OPERATOR
from voiceplan.sim.refs import ROBOT, here

EMPTY = ""  # the hand token when the robot holds nothing

# Changing state. robot: its location or room. hand: held object id or EMPTY. object_at / person_at:
# (id, where). met: people the robot has found (the operator from the start). is_open: (location, bool)
# for every location (never-closing ones stay True). switch: (object id, is_on) for toggleable objects.
# kb: (variable, value), the executor's knowledge base. carried: (location, where) for every movable
# receptacle, a location named like an object id (ALFRED's mug): it is wherever that object is.
STATE_PLACES = ("robot", "hand", "object_at", "person_at", "met", "is_open", "switch", "kb", "carried")
# Static facts of the world. places: location and room names. scope: (viewpoint, place) pairs, what the
# robot perceives from where. placement / openable: location names. appliance: (location, kind).
STATIC_PLACES = ("places", "scope", "placement", "openable", "appliance")
# Facts the plan produced (monotonic). found_*: (id, step). followed / guided: (person, destination as
# given, place reached). told: (recipients, text, rendered text, ((variable, value), ...)).
# answered: recipients. heated / cooled / cleaned: object id.
FACT_PLACES = ("found_object", "found_person", "followed", "guided", "told", "answered",
               "heated", "cooled", "cleaned")
PLACES = STATE_PLACES + STATIC_PLACES + FACT_PLACES

APPLIANCE_OF = {"heat": "heat", "cool": "cool", "clean": "clean"}  # action -> Location.appliance kind
APPLIANCE_WORD = {"heat": "microwave", "cool": "fridge", "clean": "sink"}


class Read(Test):
    """A read arc: the tokens must be present, none is consumed.

    SNAKES 0.9.33's `Test.check` inherits `ArcAnnotation.check`, which compares `Test.flow(...)` (always
    empty) with the place, so `Transition.enabled(binding)` never looks at test arcs (only `modes()` does).
    This subclass checks the wrapped annotation's tokens instead.
    """

    def check(self, binding, tokens) -> bool:  # noqa: ANN001 - SNAKES signature
        return self._annotation.flow(binding) <= tokens


# ---- guard helpers (world independent: they see only bound variables and tokens) ------------------
def bind(kb: Iterable[tuple], var: str | None, value: tuple) -> list[tuple]:
    """The knowledge base with `var` (re)bound to `value`; unchanged when the action has no `output`."""
    kept = [tok for tok in kb if tok[0] != var]
    return kept + [(var, value)] if var else kept


def audience(person: str | None, robot: str, people: Iterable[tuple], met: Iterable[str]) -> tuple[str, ...]:
    """Who hears the robot: the named person, else every found person where the robot is."""
    if person:
        return (person,)
    found = set(met)
    return tuple(sorted(pid for pid, where in people if where == robot and pid in found))


def with_person(person: str | None, robot: str, people: Iterable[tuple], met: Iterable[str]) -> bool:
    """No person named, or the robot is with that (found) person."""
    return not person or (person in set(met) and (person, robot) in set(people))


def bound_all(kb: Iterable[tuple], names: Iterable[str]) -> bool:
    bound = {tok[0] for tok in kb}
    return all(n in bound for n in names)


def mentioned(kb: Iterable[tuple], names: Iterable[str]) -> tuple[tuple[str, Any], ...]:
    values = {tok[0]: tok[1] for tok in kb}
    return tuple((n, values[n]) for n in names if n in values)


def describable(kind: str, entity: str, robot: str, objects: Iterable[tuple], people: Iterable[tuple],
                met: Iterable[str], carried: Iterable[tuple]) -> bool:
    """An object on the robot's location, or a found person the robot is with."""
    if kind == "object":
        return any(o == entity and here(where, carried) == robot for o, where in objects)
    return entity in set(met) and (entity, robot) in set(people)


def carry(carried: Iterable[tuple], obj: str, where: str) -> list[tuple]:
    """Movable receptacles after `obj` moved to `where` (unchanged unless `obj` is one)."""
    return [(loc, where if loc == obj else at) for loc, at in carried]


NET_GLOBALS: dict[str, Any] = {
    "EMPTY": EMPTY, "ROBOT": ROBOT, "OPERATOR": OPERATOR, "bind": bind, "audience": audience,
    "with_person": with_person, "bound_all": bound_all, "mentioned": mentioned, "describable": describable,
    "here": here, "carry": carry,
}


# ---- transition specifications ---------------------------------------------------------------------
Why = Callable[[Any, dict[str, Any]], str]  # (Explain, binding) -> sentence


@dataclass(frozen=True)
class Check:
    """One precondition: an input arc (`place` + `label`) or a guard conjunct (`guard`), and why it failed."""

    why: Why
    place: str | None = None
    label: ArcAnnotation | None = None
    take: bool = True          # consume the tokens (False: read arc)
    guard: str | None = None


@dataclass(frozen=True)
class Effect:
    place: str
    label: ArcAnnotation


@dataclass(frozen=True)
class ActionSpec:
    name: str
    checks: tuple[Check, ...]
    effects: tuple[Effect, ...]

    @property
    def guard(self) -> str:
        parts = [c.guard for c in self.checks if c.guard]
        return " and ".join(f"({p})" for p in parts) if parts else "True"


def _V(name: str) -> Variable:
    return Variable(name)


def _T(*parts: ArcAnnotation) -> Tuple:
    return Tuple(parts)


def arc(place: str, label: ArcAnnotation, why: Why, take: bool = True) -> Check:
    return Check(why=why, place=place, label=label if take else Read(label), take=take)


def read(place: str, label: ArcAnnotation, why: Why) -> Check:
    return arc(place, label, why, take=False)


def guard(expr: str, why: Why) -> Check:
    return Check(why=why, guard=expr)


def put(place: str, label: ArcAnnotation) -> Effect:
    return Effect(place, label)


def _consistent(e, b) -> str:  # a token the executor bound from the marking itself went missing
    return "internal state mismatch"


def _robot_is(place: str = "r") -> Check:
    return read("robot", _V(place), _consistent)


def _kb_take() -> Check:
    return arc("kb", Flush("kb"), _consistent)


def _kb_put(value_expr: str) -> Effect:
    return put("kb", Flush(f"bind(kb, out, {value_expr})"))


def _holds(e, b) -> str:
    wanted = e.obj(b["o"])
    return f"robot holds {e.held()}, not {wanted}" if e.held_id() else f"robot holds nothing (needs {wanted})"


def _unknown_or(what: str) -> Why:
    def why(e, b) -> str:
        d = b["d"]
        return f"unknown location {d!r}" if not e.idx.place(d) else f"{d!r} {what}"
    return why


def _not_with(e, b, key: str = "p") -> str:
    p = b[key]
    if not e.is_met(p):
        return f"{e.person(p)} has not been found"
    return f"robot {e.robot()}, {e.person(p)} is {e.person_where(p)}"


def _away(e, b) -> str:
    return f"robot {e.robot()}, {e.obj(b['o'])} is {e.obj_where(b['o'])}"


def _not_at_destination(e, b) -> str:
    d = b["d"]
    if d in e.idx.carriers:
        return f"robot {e.robot()}, {e.obj(d)} is {e.obj_where(d)}"
    return f"robot {e.robot()}, not at {d!r}"


def _carried_take() -> Check:
    return arc("carried", Flush("carried"), _consistent)


def _carry(where: str) -> Effect:
    """Update the movable receptacles: if the moved object `o` is one, its location goes with it."""
    target = repr(where) if where == ROBOT else where
    return put("carried", Flush(f"carry(carried, o, {target})"))


def _specs() -> tuple[ActionSpec, ...]:
    specs = [
        ActionSpec("move_to", (
            arc("robot", _V("r"), _consistent),
            read("places", _V("d"),
                 lambda e, b: f"unknown destination {b['d']!r} (not a location, a room or operator)"),
        ), (put("robot", _V("d")),)),

        ActionSpec("find_object", (
            arc("robot", _V("r"), _consistent),
            read("object_at", _T(_V("o"), _V("ol")), _consistent),
            read("carried", Flush("carried"), _consistent),
            guard("here(ol, carried) == olp", _consistent),
            read("scope", _T(_V("r"), _V("olp")),
                 lambda e, b: f"no {b['ref']} in scope {e.robot()} ({e.obj(b['o'])} is {e.obj_where(b['o'])})"),
            _kb_take(),
        ), (put("robot", _V("olp")), put("found_object", _T(_V("o"), _V("step"))), _kb_put("('object', o)"))),

        ActionSpec("pick", (
            _robot_is(),
            arc("hand", Value(EMPTY), lambda e, b: f"hand not empty (holding {e.held()})"),
            arc("object_at", _T(_V("o"), _V("ol")), _consistent),
            _carried_take(),
            guard("here(ol, carried) == r", _away),
            read("is_open", _T(_V("ol"), Value(True)), lambda e, b: f"{b['ol']!r} is closed"),
        ), (put("hand", _V("o")), put("object_at", _T(_V("o"), Value(ROBOT))), _carry(ROBOT))),

        ActionSpec("place", (
            guard("o != EMPTY", lambda e, b: "robot holds nothing"),
            _robot_is(),
            arc("hand", _V("o"), _holds),
            arc("object_at", _T(_V("o"), Value(ROBOT)), _consistent),
            read("placement", _V("d"), _unknown_or("is not a placement location")),
            guard("o != d", lambda e, b: f"cannot put {e.obj(b['o'])} into itself"),
            _carried_take(),
            guard("here(d, carried) == r", _not_at_destination),
            read("is_open", _T(_V("d"), Value(True)), lambda e, b: f"{b['d']!r} is closed"),
        ), (put("hand", Value(EMPTY)), put("object_at", _T(_V("o"), _V("d"))), _carry("d"))),

        ActionSpec("give", (
            guard("o != EMPTY", lambda e, b: "robot holds nothing"),
            _robot_is(),
            arc("hand", _V("o"), _holds),
            arc("object_at", _T(_V("o"), Value(ROBOT)), _consistent),
            read("met", _V("p"), _not_with),
            read("person_at", _T(_V("p"), _V("r")), _not_with),
            _carried_take(),
        ), (put("hand", Value(EMPTY)), put("object_at", _T(_V("o"), _V("p"))), _carry("p"))),

        ActionSpec("find_person", (
            arc("robot", _V("r"), _consistent),
            read("person_at", _T(_V("p"), _V("pl")), _consistent),
            read("scope", _T(_V("r"), _V("pl")),
                 lambda e, b: f"nobody matching {b['ref']} in scope {e.robot()}"
                              + (f" ({e.person(b['p'])} is {e.person_where(b['p'])})" if b["p"] != OPERATOR else "")),
            _kb_take(),
        ), (put("robot", _V("pl")), put("met", _V("p")), put("found_person", _T(_V("p"), _V("step"))),
            _kb_put("('person', p)"))),
    ]
    for name, fact in (("follow", "followed"), ("guide", "guided")):
        specs.append(ActionSpec(name, (
            read("met", _V("p"), _not_with),
            arc("person_at", _T(_V("p"), _V("r")), _not_with),
            read("places", _V("d"), lambda e, b: f"unknown destination {b['d']!r}"),
            arc("robot", _V("r"), _consistent),
        ), (put("robot", _V("d")), put("person_at", _T(_V("p"), _V("d"))),
            put(fact, _T(_V("p"), _V("dest"), _V("d"))))))
    company = (read("met", Flush("met"), _consistent), read("person_at", Flush("people"), _consistent),
               guard("with_person(p, r, people, met)", _not_with))
    specs += [
        ActionSpec("say", (
            _robot_is(), *company,
            read("kb", Flush("kb"), _consistent),
            guard("bound_all(kb, mentions)", lambda e, b: "unbound variable(s) "
                  + ", ".join(repr(n) for n in b["mentions"] if not e.is_bound(n))),
        ), (put("told", _T(Expression("audience(p, r, people, met)"), _V("text"), _V("rendered"),
                           Expression("mentioned(kb, mentions)"))),)),

        ActionSpec("answer_question", (_robot_is(), *company),
                   (put("answered", Expression("audience(p, r, people, met)")),)),

        ActionSpec("ask", (
            _robot_is(),
            read("met", _V("p"), _not_with),
            read("person_at", _T(_V("p"), _V("r")), _not_with),
            _kb_take(),
        ), (_kb_put("answer"),)),

        ActionSpec("count", (_robot_is(), _kb_take()), (_kb_put("('count', kind, matched)"),)),

        ActionSpec("describe", (
            _robot_is(),
            read("object_at", Flush("objects"), _consistent),
            read("person_at", Flush("people"), _consistent),
            read("met", Flush("met"), _consistent),
            read("carried", Flush("carried"), _consistent),
            guard("describable(kind, e, r, objects, people, met, carried)",
                  lambda e, b: (f"robot {e.robot()}, {e.obj(b['e'])} is {e.obj_where(b['e'])}" if b["kind"] == "object"
                                else _not_with(e, b, "e"))),
            _kb_take(),
        ), (_kb_put("('attribute', attr, kind, e)"),)),
    ]
    for name, before, after in (("open", False, True), ("close", True, False)):
        state = "closed" if before else "open"  # what it already is when the step is blocked
        specs.append(ActionSpec(name, (
            _robot_is(),
            read("openable", _V("d"), _unknown_or("cannot be opened or closed")),
            guard("d == r", lambda e, b: f"robot {e.robot()}, not at {b['d']!r}"),
            arc("is_open", _T(_V("d"), Value(before)), lambda e, b, s=state: f"{b['d']!r} is already {s}"),
        ), (put("is_open", _T(_V("d"), Value(after))),)))
    specs.append(ActionSpec("toggle", (
        _robot_is(),
        arc("switch", _T(_V("o"), _V("s")), lambda e, b: f"{e.obj(b['o'])} cannot be switched on or off"),
        read("object_at", _T(_V("o"), _V("ol")), _consistent),
        read("carried", Flush("carried"), _consistent),
        guard("here(ol, carried) == r", _away),
    ), (put("switch", _T(_V("o"), Expression("not s"))),)))
    for name, fact in (("heat", "heated"), ("cool", "cooled"), ("clean", "cleaned")):
        specs.append(ActionSpec(name, (
            _robot_is(),
            read("hand", _V("o"), _holds),
            read("appliance", _T(_V("r"), Value(APPLIANCE_OF[name])),
                 lambda e, b, n=name: f"robot {e.robot()}, not at a {APPLIANCE_WORD[n]} "
                                      f"(a {APPLIANCE_OF[n]} appliance)"),
        ), (put(fact, _V("o")),)))
    return tuple(specs)


@dataclass
class ActionNet:
    """The built net plus, per action, its specification (for explaining a blocked step)."""

    net: PetriNet
    specs: dict[str, ActionSpec]

    def transition(self, action: str) -> Transition:
        return self.net.transition(action)

    def tokens(self, place: str) -> MultiSet:
        return self.net.place(place).tokens


def build_action_net(name: str = "voiceplan-executor") -> ActionNet:
    """Build the executor net: every place of PLACES, one transition per action of the vocabulary."""
    net = PetriNet(name)
    for key, value in NET_GLOBALS.items():
        net.globals[key] = value
    for place in PLACES:
        net.add_place(Place(place, []))
    specs = _specs()
    for spec in specs:
        net.add_transition(Transition(spec.name, Expression(spec.guard)))
        for check in spec.checks:
            if check.place is not None:
                net.add_input(check.place, spec.name, check.label)
        for eff in spec.effects:
            net.add_output(eff.place, spec.name, eff.label)
    return ActionNet(net=net, specs={s.name: s for s in specs})
