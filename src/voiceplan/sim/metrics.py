"""Per-example metrics (the paper's action success, EC, SR, GC, empty plans) and their aggregation.

- action_success: the plan equals the ground truth action by action (the training metric).
- ec: fraction of the plan's actions executed; an empty plan scores 0 unless the ground truth is empty.
- sr: every action executed and every goal met. gc: fraction of the goals met (on the state reached).
- empty: the plan is empty ("please repeat"). sr_or_empty: SR, or an empty plan (robustness to ASR noise).
- invalid: the model's output is not JSON or not a plan; ec = sr = gc = 0 and the reason is kept.
A catastrophic-ASR example has an empty ground truth: only an empty plan succeeds (sr = gc = ec = 1);
any other plan scores 0 everywhere.
"""
from __future__ import annotations

from collections import defaultdict
from collections.abc import Iterable
from dataclasses import asdict, dataclass, field
from typing import Any

from voiceplan.datasets.example import Example
from voiceplan.metric_table import NAMES
from voiceplan.plans.parse import PlanError, PlanLike, parse_plan
from voiceplan.sim.executor import Executor, default_executor
from voiceplan.sim.goal_check import GoalResult, check_goals
from voiceplan.sim.refs import WorldError

@dataclass
class Score:
    """One example's metrics and what explains them."""

    id: str
    split: str
    task_type: str
    source: str
    catastrophic: bool
    invalid: bool
    empty: bool
    action_success: float
    ec: float
    sr: float
    gc: float
    sr_or_empty: float
    n_actions: int = 0
    executed: int = 0
    stopped_at: int | None = None
    reason: str | None = None            # why execution stopped, or why the plan is invalid
    goals_met: int = 0
    goals_total: int = 0
    failed_goals: list[str] = field(default_factory=list)

    def to_dict(self) -> dict[str, Any]:
        return asdict(self)


def _base(example: Example) -> dict[str, Any]:
    return {"id": example.id, "split": example.split, "task_type": example.task_type, "source": example.source,
            "catastrophic": example.plan.is_empty}


def score(plan_like: PlanLike, example: Example, executor: Executor | None = None,
          error: str | None = None) -> Score:
    """Score a plan (Plan, dict or raw JSON text) against one example; never raises for a bad plan.

    `error` marks the plan as invalid up front (e.g. the planner reported a failure for this input).
    """
    base = _base(example)
    zero = dict(action_success=0.0, ec=0.0, sr=0.0, gc=0.0, sr_or_empty=0.0)
    try:
        if error is not None:
            raise PlanError(error)
        plan = parse_plan(plan_like)
    except PlanError as exc:
        return Score(**base, invalid=True, empty=False, **zero, reason=str(exc), goals_total=len(example.goals))
    actions = [a.to_dict() for a in plan.actions]
    same = float(actions == [a.to_dict() for a in example.plan.actions])
    n = len(actions)
    if base["catastrophic"]:
        ok = float(n == 0)
        return Score(**base, invalid=False, empty=n == 0, action_success=same, ec=ok, sr=ok, gc=ok, sr_or_empty=ok,
                     n_actions=n, reason=None if ok else "the command was garbled: the plan should be empty",
                     goals_met=len(example.goals) if ok else 0, goals_total=len(example.goals))
    if n == 0:
        return Score(**base, invalid=False, empty=True, action_success=same, ec=0.0, sr=0.0, gc=0.0,
                     sr_or_empty=1.0, reason="empty plan", goals_total=len(example.goals),
                     failed_goals=[GoalResult(goal, False).describe() for goal in example.goals])
    try:
        run = (executor or default_executor()).run(plan, example.world)
    except WorldError as exc:
        raise WorldError(f"example {example.id!r}: {exc}") from None
    results = check_goals(example.goals, run)
    met = sum(r.met for r in results)
    total = len(results)
    gc = met / total if total else float(run.complete)
    sr = float(run.complete and met == total)
    return Score(**base, invalid=False, empty=False, action_success=same, ec=run.executed / n, sr=sr, gc=gc,
                 sr_or_empty=sr, n_actions=n, executed=run.executed, stopped_at=run.stopped_at, reason=run.reason,
                 goals_met=met, goals_total=total, failed_goals=[r.describe() for r in results if not r.met])


def _summary(scores: list[Score]) -> dict[str, Any]:
    n = len(scores)
    out: dict[str, Any] = {"n": n}
    for m in NAMES:
        out[m] = round(sum(float(getattr(s, m)) for s in scores) / n, 6) if n else 0.0
    out["n_invalid"] = sum(s.invalid for s in scores)
    out["n_empty"] = sum(s.empty for s in scores)
    out["n_catastrophic"] = sum(s.catastrophic for s in scores)
    return out


def aggregate(scores: Iterable[Score], examples: Iterable[Example] | None = None) -> dict[str, Any]:
    """Means and counts overall and per split / task type / source (JSON-ready, keys sorted)."""
    scores = list(scores)
    meta = {e.id: (e.split, e.task_type, e.source) for e in examples} if examples is not None else {}
    keys = ("by_split", "by_task_type", "by_source")
    groups: dict[str, dict[str, list[Score]]] = {k: defaultdict(list) for k in keys}
    for s in scores:
        split, task, source = meta.get(s.id, (s.split, s.task_type, s.source))
        groups["by_split"][split].append(s)
        groups["by_task_type"][task].append(s)
        groups["by_source"][source].append(s)
    result: dict[str, Any] = {"overall": _summary(scores)}
    for key, by in groups.items():
        result[key] = {name: _summary(by[name]) for name in sorted(by)}
    return result
