"""Plan simulator: execute plans in a world state with a coloured Petri net and score them.

    execute(plan, world) -> Execution            run a plan; where and why it stopped; final state
    score(plan_like, example) -> Score           one example's action success, EC, SR, GC, empty, invalid
    evaluate(pairs) -> list[Score]               many (plan, example) pairs, with progress
    aggregate(scores, examples) -> dict          overall / by_split / by_task_type / by_source means
    simulate_files(plans_jsonl, examples_jsonl)  the `voiceplan simulate` command as a function

Action semantics follow docs/actions.md; the net is in `voiceplan.sim.net`.
"""
from voiceplan.sim.compile import CompiledWorld, compile_world
from voiceplan.sim.executor import Execution, Executor, FinalState, Step, execute
from voiceplan.sim.files import simulate_files
from voiceplan.sim.goals import GoalResult, check_goals
from voiceplan.sim.metrics import (
    METRICS,
    Score,
    aggregate,
    evaluate,
    score,
)
from voiceplan.sim.refs import WorldError

# re-exported for callers that score model output; the plan owns them (voiceplan.plans)
from voiceplan.plans.parse import PlanError, parse_plan  # noqa: E402

__all__ = [
    "METRICS", "CompiledWorld", "Execution", "Executor", "FinalState", "GoalResult", "PlanError", "Score", "Step",
    "WorldError", "aggregate", "check_goals", "compile_world", "evaluate", "execute", "parse_plan", "score",
    "simulate_files",
]
