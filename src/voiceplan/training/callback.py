"""Early stopping on the dev slice's action success rate (the paper's training metric).

Every `eval_every` optimizer steps the callback plans the dev slice greedily with the same batched
`LLMPlanner` (and GCD setting) that evaluation uses, on the model being trained, scores the plans in the
simulator, logs the numbers, keeps the best adapter and stops after `patience` evaluations without gain or
when the wall-clock budget is spent. Its own state (best score, the curve, time spent) is written into
every trainer checkpoint, so a resumed run continues the same early-stopping decision and budget.
"""
from __future__ import annotations

import json
import logging
import time
from collections.abc import Callable, Mapping, Sequence
from dataclasses import asdict, dataclass, field
from pathlib import Path
from typing import Any

from transformers import TrainerCallback, TrainerControl, TrainerState, TrainingArguments

from voiceplan.datasets.example import Example
from voiceplan.io import write_json
from voiceplan.training.checkpoints import publish_dir

log = logging.getLogger("voiceplan.training")

STATE_FILE = "callback_state.json"     # written last into a checkpoint: its presence marks the checkpoint whole
DEV_METRICS = ("action_success", "sr", "gc", "ec", "empty", "invalid")


class DevEvaluator:
    """Plans the dev slice with the model in training and scores it (one planner per arena). With
    `planning_copy` it plans with what that returns for the model (voiceplan.llm.models.planning_copy: merged
    and cast as the deployed planner loads it), made once per evaluation.

    `planner_for(key, model)` builds an `LLMPlanner` for an arena key (the split's arena; ALFRED: None).
    The planners are built afresh at every evaluation: a planner keeps the KV cache of the shared prompt
    prefix, which is stale once the weights have moved (the grammars are cached by voiceplan.llm itself).
    """

    def __init__(self, dev: Sequence[Example], arena_key: Callable[[Example], str],
                 planner_for: Callable[[str, Any], Any], autocast: Callable[[], Any] | None = None,
                 planning_copy: Callable[[Any], Any] | None = None) -> None:
        self.groups: dict[str, list[Example]] = {}
        for example in dev:
            self.groups.setdefault(arena_key(example), []).append(example)
        self.planner_for = planner_for
        self.autocast = autocast
        self.planning_copy = planning_copy   # model in training -> the model the planner plans with

    def __call__(self, model: Any) -> dict[str, float]:
        import contextlib

        import torch

        from voiceplan.evaluation.run import evaluate_planner

        was_training = model.training
        model.eval()
        totals: dict[str, float] = {m: 0.0 for m in DEV_METRICS}
        n = 0
        try:
            with torch.no_grad(), (self.autocast() if self.autocast else contextlib.nullcontext()):
                planning = self.planning_copy(model) if self.planning_copy else model
                for key, examples in sorted(self.groups.items()):
                    _, metrics = evaluate_planner(self.planner_for(key, planning), examples, desc=f"dev {key}")
                    overall = metrics["overall"]
                    for m in DEV_METRICS:
                        totals[m] += float(overall[m]) * overall["n"]
                    n += overall["n"]
        finally:
            if was_training:
                model.train()
        return {"n": n, **{m: round(v / n, 6) if n else 0.0 for m, v in totals.items()}}


@dataclass
class EarlyStoppingState:
    """What a resumed run needs to continue the same decision: JSON, stored in each checkpoint."""

    best: float = -1.0
    best_step: int = 0
    bad_evals: int = 0
    elapsed_s: float = 0.0          # wall time spent training (evaluations included), over all resumes
    curve: list[dict[str, Any]] = field(default_factory=list)   # one entry per evaluation
    losses: list[dict[str, Any]] = field(default_factory=list)  # one entry per logged step
    stopped: str | None = None      # why training stopped: patience | budget | max_steps

    @classmethod
    def load(cls, checkpoint: str | Path) -> "EarlyStoppingState":
        return cls(**json.loads((Path(checkpoint) / STATE_FILE).read_text(encoding="utf-8")))


class ActionSuccessCallback(TrainerCallback):
    """Evaluate, keep the best adapter, stop on patience or budget (see the module docstring)."""

    def __init__(self, evaluate: Callable[[Any], Mapping[str, float]], *, eval_every: int, patience: int,
                 best_dir: str | Path, budget_s: float | None = None, min_delta: float = 0.0,
                 state: EarlyStoppingState | None = None,
                 log_metrics: Callable[[Mapping[str, float], int], None] | None = None) -> None:
        if eval_every < 1 or patience < 1:
            raise ValueError("eval_every and patience must be at least 1")
        self.evaluate = evaluate
        self.eval_every = eval_every
        self.patience = patience
        self.best_dir = Path(best_dir)
        self.budget_s = budget_s
        self.min_delta = min_delta
        self.state = state or EarlyStoppingState()
        self.log_metrics = log_metrics
        self._since: float | None = None

    # -- time ---------------------------------------------------------------------------------------------
    def _tick(self) -> float:
        now = time.monotonic()
        if self._since is not None:
            self.state.elapsed_s += now - self._since
        self._since = now
        return self.state.elapsed_s

    def on_train_begin(self, args: TrainingArguments, state: TrainerState, control: TrainerControl, **kwargs: Any):
        self._since = time.monotonic()
        if args.save_strategy == "steps" and args.save_steps >= 1:
            # transformers restores a resumed run's save interval with its state; `save_every` says where a run
            # may stop, not what it learns, so the current setting wins (the evaluations still save too)
            state.save_steps = int(args.save_steps)
        if self.budget_s is not None and self.state.elapsed_s >= self.budget_s:
            control.should_training_stop = True     # resumed after the budget was already spent
            self.state.stopped = self.state.stopped or "budget"
        return control

    # -- logging ------------------------------------------------------------------------------------------
    def on_log(self, args: TrainingArguments, state: TrainerState, control: TrainerControl,
               logs: Mapping[str, Any] | None = None, **kwargs: Any):
        if logs and "loss" in logs:
            entry = {"step": state.global_step, "loss": float(logs["loss"]),
                     "learning_rate": float(logs.get("learning_rate", 0.0)), "elapsed_s": round(self._tick(), 2)}
            self.state.losses.append(entry)
            if self.log_metrics:
                self.log_metrics({"loss": entry["loss"], "learning_rate": entry["learning_rate"]}, state.global_step)
        return control

    # -- evaluation ---------------------------------------------------------------------------------------
    def on_step_end(self, args: TrainingArguments, state: TrainerState, control: TrainerControl, **kwargs: Any):
        step = state.global_step
        elapsed = self._tick()
        # under `accelerate launch` every process must stop at the same step: the main process's clock decides
        over_budget = _from_main(self.budget_s is not None and elapsed >= self.budget_s)
        last = state.max_steps > 0 and step >= state.max_steps
        if step % self.eval_every == 0 or over_budget or last:
            self._evaluate(kwargs["model"], step, main=state.is_world_process_zero)
            control.should_save = True      # a checkpoint at every evaluation: a kill loses one interval at most
            if self.state.bad_evals >= self.patience:
                self.state.stopped = "patience"
            elif over_budget:
                self.state.stopped = "budget"
            elif last:
                self.state.stopped = "max_steps"
            if self.state.stopped:
                control.should_training_stop = True
        return control

    def _evaluate(self, model: Any, step: int, main: bool = True) -> None:
        """The main process plans and scores the dev slice; the others receive its metrics, so all processes
        take the same early-stopping decisions. Only the main process writes the kept adapter."""
        started = time.monotonic()
        metrics = _from_main(dict(self.evaluate(model)) if main else None)
        seconds = time.monotonic() - started
        score = float(metrics["action_success"])
        improved = score > self.state.best + self.min_delta
        if improved:
            self.state.best, self.state.best_step, self.state.bad_evals = score, step, 0
            if main:
                self._keep(model, step)
        else:
            self.state.bad_evals += 1
        loss = self.state.losses[-1]["loss"] if self.state.losses else None
        entry = {"step": step, **{f"dev_{k}": v for k, v in metrics.items()}, "loss": loss,
                 "eval_s": round(seconds, 2), "elapsed_s": round(self._tick(), 2), "best": improved}
        self.state.curve.append(entry)
        log.info("step %d: dev action success %.3f (best %.3f at step %d), %.0f s", step, score, self.state.best,
                 self.state.best_step, seconds)
        if self.log_metrics:
            self.log_metrics({f"dev_{k}": float(v) for k, v in metrics.items()} | {"dev_eval_s": seconds}, step)

    def _keep(self, model: Any, step: int) -> None:
        """The best adapter so far, replaced atomically (a kill mid-write leaves the previous best)."""
        publish_dir(self.best_dir, lambda tmp: model.save_pretrained(tmp))
        write_json(self.best_dir.parent / f"{self.best_dir.name}.json", {"step": step, "action_success": self.state.best})

    # -- checkpoints --------------------------------------------------------------------------------------
    def on_save(self, args: TrainingArguments, state: TrainerState, control: TrainerControl, **kwargs: Any):
        checkpoint = Path(args.output_dir) / f"checkpoint-{state.global_step}"
        if checkpoint.is_dir() and state.is_world_process_zero:
            self._tick()
            write_json(checkpoint / STATE_FILE, asdict(self.state))
        return control


def _from_main(value: Any) -> Any:
    """`value` as the main process has it, in every process of a distributed run (`accelerate launch`); in a
    single process, `value` itself."""
    import torch.distributed as dist

    if dist.is_available() and dist.is_initialized() and dist.get_world_size() > 1:
        box = [value]
        dist.broadcast_object_list(box, src=0)
        return box[0]
    return value
