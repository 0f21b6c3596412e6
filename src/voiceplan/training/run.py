"""The one training entry point: `run(TrainJob.from_cfg(cfg))` trains the LoRA adapter and says how it went.

Everything a run decides is decided here, once: the compute dtype (llm.numerics, from the CPU's flags) and
with it the autocast that both the loss and the dev evaluation use, the thread count, the run's stamp
(training.fingerprint: settings, data and code) and its work dir, the resume from a committed pack, and the
dev evaluator (plans the dev slice with the planner every stage builds, llm's LLMPlannerSpec, and scores it
in the simulator). The optimisation loop itself is training.sft (trl's SFTTrainer with our loss, batching
and early-stopping callback). The stage (pipeline/train.py) only reads the config and writes the outputs.
"""
from __future__ import annotations

import dataclasses
import logging
from pathlib import Path
from typing import Any

from voiceplan.training.sft import TrainOutcome, TrainSpec

log = logging.getLogger("voiceplan.training")


class TrainingUnavailable(RuntimeError):
    """What the user must fix before training can start (missing data or model, a run of other code):
    one line."""


@dataclasses.dataclass(frozen=True)
class TrainJob:
    """A training run as plain data, read from the pipeline config once (TrainJob.from_cfg)."""

    spec: TrainSpec
    model: dict[str, Any]
    prompt: dict[str, Any]
    data: dict[str, Any]                 # path, dev_per_split, dev_seed, clean_copies, limit, exclude_splits
    fewshot: dict[str, Any] | None       # retrieval-tuned LoRA: each prompt carries the k nearest other commands
    work_dir: Path
    resume_root: Path | None
    seed: int
    settings: dict[str, Any]             # what the stamp hashes (training.fingerprint.training_settings)
    planner: Any                         # voiceplan.planners.llm.spec.LLMPlannerSpec of the dev evaluation
    arenas: dict[str, Any]               # arena key -> its config (the dev commands' worlds)
    dev_arena: dict[str, str]            # split -> arena key (voiceplan.datasets.splits.arena_key)

    @classmethod
    def from_cfg(cls, cfg: Any) -> "TrainJob":
        from voiceplan.config import plain
        from voiceplan.datasets.splits import arena_key
        from voiceplan.planners.llm.spec import LLMPlannerSpec
        from voiceplan.training.checkpoints import file_digest
        from voiceplan.training.fingerprint import training_settings

        train = plain(cfg.train)
        data = {"path": str(train["data"]), "dev_per_split": int(train["dev"]["per_split"]),
                "dev_seed": int(train["dev"]["seed"]), "clean_copies": bool(train.get("clean_copies")),
                "limit": train.get("limit"), "exclude_splits": list(train.get("exclude_splits") or [])}
        try:
            digest = file_digest(data["path"])
        except FileNotFoundError:
            raise TrainingUnavailable(f"no training data at {data['path']}: run `dvc repro inject_noise` first") from None
        splits = [*plain(cfg.data.commands.splits), *plain(cfg.data.operator.eval_splits),
                  str(cfg.data.operator.train.split)]
        return cls(spec=TrainSpec.from_cfg(train), model=plain(cfg.model), prompt=plain(cfg.prompt), data=data,
                   fewshot=plain(train.get("fewshot")) or None, work_dir=Path(str(train["work_dir"])),
                   resume_root=Path(str(train["resume_root"])) if train.get("resume_root") else None,
                   seed=int(cfg.seed),
                   settings=training_settings(train, plain(cfg.model), plain(cfg.prompt), plain(cfg.decoding),
                                              seed=int(cfg.seed), gcd=bool(cfg.adaptation.gcd), data_digest=digest),
                   planner=LLMPlannerSpec.from_cfg(cfg), arenas=plain(cfg.arenas),
                   dev_arena={s: arena_key(cfg, s) for s in splits})


@dataclasses.dataclass
class TrainResult:
    outcome: TrainOutcome
    summary: dict[str, Any]          # what training.json and the metrics report (TrainResult.summary doc)
    resumed_from: int | None


def run(job: TrainJob) -> TrainResult:
    """Train (or resume, or report an already finished run of the same stamp); see the module doc."""
    import mlflow
    import torch

    from voiceplan.llm.models import ModelUnavailable, load_model, planning_copy
    from voiceplan.llm.numerics import autocast, choose_dtype
    from voiceplan.training.callback import DevEvaluator
    from voiceplan.training.data import load_training_data, retrieved_shots, to_records
    from voiceplan.training.fingerprint import CodeChanged, Stamp, open_work_dir
    from voiceplan.training.resume_pack import unpack
    from voiceplan.training.sft import drop_long, train_adapter

    spec = job.spec
    if spec.threads:
        torch.set_num_threads(int(spec.threads))
    choice = choose_dtype(spec.dtype)            # once: the loss and the dev evaluation share it
    compute_dtype = torch.bfloat16 if choice.dtype == torch.bfloat16 else None
    try:
        data = load_training_data(job.data["path"], dev_per_split=job.data["dev_per_split"],
                                  seed=job.data["dev_seed"], clean_copies=job.data["clean_copies"],
                                  limit=job.data["limit"], exclude_splits=job.data["exclude_splits"])
    except FileNotFoundError as exc:
        raise TrainingUnavailable(str(exc)) from None
    stamp = Stamp.current(job.settings)
    try:
        work_dir = open_work_dir(job.work_dir, stamp)
        if job.resume_root is not None:   # a fresh clone continues the committed unfinished run (resume_pack)
            unpack(job.resume_root / work_dir.name, work_dir, stamp)
    except CodeChanged as exc:
        raise TrainingUnavailable(str(exc)) from None
    try:
        # fp32 master weights (4-bit stays 4-bit); the compute dtype is the autocast chosen above
        loaded = load_model(job.model, dtype="float32")
    except ModelUnavailable as exc:
        raise TrainingUnavailable(str(exc)) from None
    loaded = dataclasses.replace(loaded, dtype=choice.dtype)      # what the dev planners decode in
    # retrieval-tuned LoRA: each prompt carries the k nearest other training commands, as the planner
    # retrieves them at inference, so the model learns to adapt the nearest plans
    shots = retrieved_shots(data.train, data.train, job.fewshot, job.prompt) if job.fewshot else None
    records, dropped = drop_long(to_records(data.train, loaded.tokenizer, job.prompt, shots=shots),
                                 loaded.tokenizer, spec.max_length)
    # the dev slice is planned as the evaluation stages plan: LoRA merged, in the compute dtype (on a CPU
    # planning under autocast with the LoRA branches beside each layer took 1.75x as long)
    evaluator = DevEvaluator(data.dev, lambda e: job.dev_arena.get(e.split, "alfred"),
                             _dev_planners(job, loaded), autocast=lambda: autocast(compute_dtype),
                             planning_copy=lambda model: planning_copy(model, compute_dtype or torch.float32))
    with mlflow.start_run(run_name="training", nested=True):
        outcome = train_adapter(loaded, records, spec, work_dir=work_dir, evaluate=evaluator, seed=job.seed,
                                compute_dtype=compute_dtype,
                                log_metrics=lambda metrics, step: mlflow.log_metrics(dict(metrics), step=step))
        if outcome.resumed_from is not None:
            mlflow.set_tag("resumed_from", str(outcome.resumed_from))
        if outcome.trainable_params:      # 0 when a finished run was only republished
            mlflow.log_param("trainable_params", outcome.trainable_params)
    if outcome.resumed_from is not None:
        # console and MLflow only: training.json stays byte-identical whether or not a run was resumed
        log.info("resumed from checkpoint-%d", outcome.resumed_from)
    kept = Stamp.read(work_dir) or stamp
    summary = {
        "trained": True, "adaptation": "lora", "model": str(job.model["name"]), "steps": outcome.steps,
        "seconds": outcome.seconds, "best_step": outcome.best_step,
        "best_dev_action_success": outcome.best_action_success,
        "best_dev_sr": next((e["dev_sr"] for e in outcome.curve if e["step"] == outcome.best_step), None),
        "stopped": outcome.stopped, "evaluations": len(outcome.curve),
        "examples_seen": outcome.steps * spec.batch_size * spec.grad_accum, "train_examples": len(records),
        "dropped_too_long": dropped, "dev_examples": len(data.dev),
        "compute_dtype": str(choice.dtype).removeprefix("torch."),
        "dtype_choice": choice.record(measured=False), "fewshot_k": int(job.fewshot["k"]) if job.fewshot else 0,
        "fingerprint": kept.settings, "code": kept.code, "code_accepted": kept.accepted,
        "data": data.summary,
    }
    return TrainResult(outcome=outcome, summary=summary, resumed_from=outcome.resumed_from)


def _dev_planners(job: TrainJob, loaded: Any) -> Any:
    """planner_for(arena key, model in training) -> the LLMPlanner the evaluation stages would build."""
    from voiceplan.arenas.model import load_arena

    arenas: dict[str, Any] = {}

    def planner_for(key: str, model: Any) -> Any:
        if key != "alfred" and key not in arenas:
            arenas[key] = load_arena(job.arenas[key])
        return job.planner.build(arenas.get(key), dataclasses.replace(loaded, model=model))

    return planner_for

