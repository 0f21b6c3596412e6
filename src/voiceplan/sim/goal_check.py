"""Goal checking on a run's final state and facts (docs/actions.md, "Goal conditions").

A goal names people by id (or `operator`) and objects by id, name or category; places by location or room
name (being at a location in a room counts as being in the room). `about` compares knowledge by meaning:
a count by the set of entities counted, not by the number's wording.
"""
from __future__ import annotations

from collections.abc import Callable, Iterable
from dataclasses import dataclass
from typing import Any

from voiceplan.plans.schema import OPERATOR
from voiceplan.sim.executor import Execution, FinalState
from voiceplan.sim.refs import ROBOT, WorldIndex, chain
from voiceplan.sim.vocabulary import norm, norm_text, vocabulary
from voiceplan.world import goals as g


@dataclass(frozen=True)
class GoalResult:
    goal: Any  # one of voiceplan.world.goals' models
    met: bool

    def describe(self) -> str:
        fields = self.goal.model_dump(exclude_none=True)
        pred = fields.pop("pred")
        return f"{pred}({', '.join(f'{k}={v!r}' for k, v in fields.items())})"


def people_of(ref: str, idx: WorldIndex) -> set[str]:
    """Person ids a goal's `person` means: `operator`, an id, or (leniently) a name."""
    if norm(ref) == OPERATOR:
        return {OPERATOR}
    if ref in idx.people:
        return {ref}
    return set(idx.people_matching(ref, None))


def objects_of(ref: str, idx: WorldIndex) -> set[str]:
    if ref in idx.objects:
        return {ref}
    return set(idx.objects_matching(ref))


def _at(place: str | None, target: str, state: FinalState, idx: WorldIndex) -> bool:
    if norm(target) == OPERATOR:
        return place is not None and place == state.person_at.get(OPERATOR)
    return idx.satisfies(place, target)


def _object_on(where: str | None, target: str, state: FinalState, idx: WorldIndex) -> bool:
    """An object is on `target`: a location (or room), or held by the person / operator / robot named;
    an object inside a movable receptacle is also wherever the receptacle is."""
    if where is None:
        return False
    for place in chain(where, state.carried):
        if place == ROBOT or place in idx.people:
            if place in people_of(target, idx) or (norm(target) == ROBOT and place == ROBOT):
                return True
        elif idx.satisfies(place, target):
            return True
    return False


def _holds(where: str | None, person: str, state: FinalState, idx: WorldIndex) -> bool:
    """Held by `person` (`operator`, a person id, or `robot`), directly or inside what they hold."""
    holders = {ROBOT} if norm(person) == ROBOT else people_of(person, idx)
    return where is not None and any(p in holders for p in chain(where, state.carried))


def about_matches(about: dict[str, Any], value: tuple, idx: WorldIndex) -> bool:
    """Whether a knowledge-base value is the knowledge `about` describes."""
    if "count" in about:
        ref, info, scope = about["count"], about.get("info"), about.get("in")
        kind = "person" if idx.is_person_ref(ref) else "object"
        where = idx.initial_person_where if kind == "person" else idx.initial_object_where
        viewpoint = (idx.place(scope) or scope) if scope else None
        expected = idx.count_set(kind, ref, info, viewpoint, where)
        return value[0] == "count" and value[1] == kind and set(value[2]) == set(expected)
    if "attribute" in about:
        attr = vocabulary().person_attributes.get(norm(about["attribute"]), norm(about["attribute"]))
        pids = people_of(about.get("person", ""), idx)
        return value[0] == "attribute" and value[2] == "person" and value[3] in pids and value[1] in (attr, "all")
    if "object" in about:
        oids = objects_of(about["object"], idx)
        return ((value[0] == "object" and value[1] in oids)
                or (value[0] == "attribute" and value[2] == "object" and value[3] in oids))
    return False


def _facts(state: FinalState, name: str) -> Iterable[tuple]:
    return state.facts.get(name, ())


def _recipients_met(goal: g.Told | g.Answered, recipients: tuple[str, ...], idx: WorldIndex) -> bool:
    return bool(people_of(goal.person, idx) & set(recipients))


def _told(goal: g.Told, s: FinalState, idx: WorldIndex) -> bool:
    for recipients, text, rendered, values in _facts(s, "told"):
        if not _recipients_met(goal, recipients, idx):
            continue
        if goal.text is None and goal.about is None:
            return True
        if goal.text is not None and norm_text(goal.text) in (norm_text(text), norm_text(rendered)):
            return True
        if goal.about is not None and any(about_matches(goal.about, v, idx) for _, v in values):
            return True
    return False


def _escorted(fact: str) -> Callable[[Any, FinalState, WorldIndex], bool]:
    def check(goal: g.Followed | g.Guided, s: FinalState, idx: WorldIndex) -> bool:
        who = people_of(goal.person, idx)
        return any(p in who and (goal.location is None or idx.satisfies(reached, goal.location)
                                 or (dest is not None and norm(dest) == norm(goal.location)))
                   for p, dest, reached in _facts(s, fact))
    return check


def _treated(fact: str) -> Callable[[Any, FinalState, WorldIndex], bool]:
    return lambda goal, s, idx: bool(objects_of(goal.object, idx) & set(_facts(s, fact)))


def _door(open_: bool) -> Callable[[Any, FinalState, WorldIndex], bool]:
    def check(goal: g.IsOpen | g.IsClosed, s: FinalState, idx: WorldIndex) -> bool:
        loc = idx.locations.get(idx.place(goal.location) or goal.location)
        return loc is not None and loc.openable and s.is_open.get(loc.name) is open_
    return check


CHECKS: dict[str, Callable[[Any, FinalState, WorldIndex], bool]] = {
    "robot_at": lambda goal, s, idx: _at(s.robot, goal.location, s, idx),
    "object_at": lambda goal, s, idx: sum(
        1 for o in objects_of(goal.object, idx) if _object_on(s.object_at.get(o), goal.location, s, idx)
    ) >= goal.count,
    "holding": lambda goal, s, idx: any(_holds(s.object_at.get(o), goal.person, s, idx)
                                        for o in objects_of(goal.object, idx)),
    "person_at": lambda goal, s, idx: any(_at(s.person_at.get(p), goal.location, s, idx)
                                          for p in people_of(goal.person, idx)),
    "found_person": lambda goal, s, idx: bool(people_of(goal.person, idx) & {p for p, _ in _facts(s, "found_person")}),
    "found_object": lambda goal, s, idx: bool(objects_of(goal.object, idx) & {o for o, _ in _facts(s, "found_object")}),
    "followed": _escorted("followed"),
    "guided": _escorted("guided"),
    "told": _told,
    "answered": lambda goal, s, idx: any(_recipients_met(goal, r, idx) for r in _facts(s, "answered")),
    "is_open": _door(True),
    "is_closed": _door(False),
    "is_on": lambda goal, s, idx: any(s.switch.get(o) is True for o in objects_of(goal.object, idx)),
    "heated": _treated("heated"),
    "cooled": _treated("cooled"),
    "cleaned": _treated("cleaned"),
}


def check_goals(goals: Iterable[Any], execution: Execution) -> list[GoalResult]:
    """Each goal of an example, met or not, on the state the run reached (also when it stopped early)."""
    return [GoalResult(goal, bool(CHECKS[goal.pred](goal, execution.state, execution.index))) for goal in goals]
