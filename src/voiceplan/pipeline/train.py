"""Stage `train`: fine-tune the default model's LoRA adapter with early stopping on dev action success.

Outputs: `models/<model>-lora/` (the kept adapter + training.json), `reports/metrics/train.json`,
`reports/plots/train_curve.json` and `reports/figures/train_curve.png`. Adaptations `none` and `gcd` train
nothing (the outputs say so); `lora` and `lora_gcd` share one adapter, since GCD only acts at inference.
Checkpoints live in `train.work_dir`, outside the outputs, so a killed run resumes (voiceplan.training).
"""
from __future__ import annotations

import dataclasses
import logging
from collections.abc import Mapping
from pathlib import Path
from typing import Any

from omegaconf import DictConfig

from voiceplan.io import write_json
from voiceplan.pipeline.llm_planning import arena_key, llm_planner, plain
from voiceplan.runner.stage import StageError
from voiceplan.tracking import tracked_run

log = logging.getLogger("voiceplan")

TRAINING_FILE = "training.json"


# settings that change only where or how fast a run goes, never the weights or the dev metric it stops on:
# a checkpoint resumes across them (another machine's thread count, a larger dev-decoding batch)
SPEED_ONLY_TRAIN = ("work_dir", "out_dir", "budget_minutes", "threads", "save_total_limit", "resume_root")
SPEED_ONLY_DECODING = ("threads", "batch_size", "prefix_cache", "fast_forward")
UNREAD_PROMPT = ("max_hypothesis_chars",)   # replaced by limits.max_chars, which refuses instead of cutting


def training_settings(cfg: DictConfig, data_digest: str) -> dict[str, Any]:
    """Everything that shapes the run (a checkpoint made under other settings is not resumed)."""
    train = {k: v for k, v in plain(cfg.train).items() if k not in SPEED_ONLY_TRAIN}
    decoding = {k: v for k, v in plain(cfg.decoding).items() if k not in SPEED_ONLY_DECODING}
    prompt = {k: v for k, v in plain(cfg.prompt).items() if k not in UNREAD_PROMPT}
    return {"train": train, "model": plain(cfg.model), "prompt": prompt, "seed": int(cfg.seed),
            "gcd": bool(cfg.adaptation.gcd), "decoding": decoding, "data": data_digest}


def run(cfg: DictConfig) -> dict[str, Any]:
    reports = Path(cfg.paths.reports)
    out_dir = Path(cfg.train.out_dir)
    params = {"model": plain(cfg.model), "adaptation": plain(cfg.adaptation), "train": plain(cfg.train),
              "prompt": plain(cfg.prompt), "decoding": plain(cfg.decoding), "seed": int(cfg.seed)}
    with tracked_run("train", params, cfg) as run_log:
        if not cfg.adaptation.lora:
            summary = {"trained": False, "adaptation": str(cfg.adaptation.name),
                       "reason": f"adaptation {cfg.adaptation.name} has no adapter to train"}
            _write_outputs(cfg, out_dir, reports, summary, curve=[], losses=[], adapter=None)
            return summary
        outcome, summary = _train(cfg, out_dir)
        _write_outputs(cfg, out_dir, reports, summary, outcome.curve, outcome.losses, adapter=outcome.best_adapter)
        run_log.metrics_from({k: v for k, v in summary.items() if k != "data"})
        run_log.artifact(reports / "figures" / "train_curve.png")
    return summary


def _train(cfg: DictConfig, out_dir: Path) -> tuple[Any, dict[str, Any]]:
    import mlflow
    import torch

    from voiceplan.llm.models import ModelUnavailable, load_model, pick_dtype
    from voiceplan.llm.numerics import choose_dtype
    from voiceplan.training.callback import DevEvaluator
    from voiceplan.training.checkpoints import file_digest, fingerprint, prepare_work_dir
    from voiceplan.training.data import load_training_data, retrieved_shots, to_records
    from voiceplan.training.resume_pack import unpack
    from voiceplan.training.sft import TrainSpec, drop_long, train_adapter

    spec = TrainSpec.from_cfg(plain(cfg.train))
    try:
        data = load_training_data(cfg.train.data, dev_per_split=int(cfg.train.dev.per_split),
                                  seed=int(cfg.train.dev.seed), clean_copies=bool(cfg.train.clean_copies),
                                  limit=cfg.train.limit, exclude_splits=list(cfg.train.get("exclude_splits") or []))
    except FileNotFoundError as exc:
        raise StageError(str(exc)) from None
    try:
        # fp32 master weights (4-bit stays 4-bit); the compute dtype is an autocast, chosen here once from the
        # CPU's flags (llm.numerics); train_adapter sets the thread count
        loaded = load_model(plain(cfg.model), dtype="float32")
    except ModelUnavailable as exc:
        raise StageError(str(exc)) from None
    loaded = dataclasses.replace(loaded, dtype=pick_dtype(spec.dtype))
    fewshot = plain(cfg.train.get("fewshot"))
    # retrieval-tuned LoRA (lora_fewshot*): each prompt carries the k nearest other training commands, as the
    # planner retrieves them at inference, so the model learns to adapt the nearest plans
    shots = retrieved_shots(data.train, data.train, fewshot, plain(cfg.prompt)) if fewshot else None
    records, dropped = drop_long(to_records(data.train, loaded.tokenizer, plain(cfg.prompt), shots=shots),
                                 loaded.tokenizer, spec.max_length)
    stamp = fingerprint(training_settings(cfg, file_digest(cfg.train.data)))
    work_dir = prepare_work_dir(cfg.train.work_dir, stamp)
    if cfg.train.get("resume_root"):   # a fresh clone continues the committed unfinished run (resume_pack)
        unpack(Path(str(cfg.train.resume_root)) / work_dir.name, work_dir, stamp)
    device = "cuda" if torch.cuda.is_available() else "cpu"
    bf16 = loaded.dtype == torch.bfloat16

    def autocast() -> Any:
        return torch.autocast(device_type=device, dtype=torch.bfloat16, enabled=bf16)

    def planner_for(key: str, model: Any) -> Any:
        return llm_planner(cfg, key, dataclasses.replace(loaded, model=model))

    evaluator = DevEvaluator(data.dev, lambda e: arena_key(cfg, e.split), planner_for, autocast=autocast)
    with mlflow.start_run(run_name="training", nested=True):
        outcome = train_adapter(loaded, records, spec, work_dir=work_dir, evaluate=evaluator, seed=int(cfg.seed),
                                log_metrics=lambda metrics, step: mlflow.log_metrics(dict(metrics), step=step))
    if outcome.resumed_from is not None:
        # console and MLflow only: training.json stays byte-identical whether or not a run was resumed
        log.info("resumed from checkpoint-%d", outcome.resumed_from)
        mlflow.set_tag("resumed_from", str(outcome.resumed_from))
    if outcome.trainable_params:      # 0 when a finished run was only republished
        mlflow.log_param("trainable_params", outcome.trainable_params)
    summary = {
        "trained": True, "adaptation": "lora", "model": str(cfg.model.name), "steps": outcome.steps,
        "seconds": outcome.seconds, "best_step": outcome.best_step,
        "best_dev_action_success": outcome.best_action_success,
        "best_dev_sr": next((e["dev_sr"] for e in outcome.curve if e["step"] == outcome.best_step), None),
        "stopped": outcome.stopped, "evaluations": len(outcome.curve),
        "examples_seen": outcome.steps * spec.batch_size * spec.grad_accum, "train_examples": len(records),
        "dropped_too_long": dropped, "dev_examples": len(data.dev),
        "compute_dtype": str(loaded.dtype).removeprefix("torch."),
        "dtype_choice": choose_dtype(spec.dtype).record(measured=False), "fewshot_k": int(fewshot["k"]) if fewshot else 0,
        "data": data.summary,
    }
    return outcome, summary


def _write_outputs(cfg: DictConfig, out_dir: Path, reports: Path, summary: Mapping[str, Any],
                   curve: list[dict[str, Any]], losses: list[dict[str, Any]], adapter: Path | None) -> None:
    from voiceplan.reporting.train_curve import train_curve
    from voiceplan.training.checkpoints import copy_dir_atomic

    record = {**summary, "curve": curve}
    if adapter is not None:
        if not adapter.exists():
            raise StageError(f"training produced no adapter in {adapter} (no evaluation ran)")
        copy_dir_atomic(adapter, out_dir)
    else:
        from voiceplan.io import atomic_dir

        with atomic_dir(out_dir):
            pass
    write_json(out_dir / TRAINING_FILE, record)
    # committed metrics hold no timings (they would differ on every run); training.json keeps them
    write_json(reports / "metrics" / "train.json",
               {k: v for k, v in summary.items() if k not in ("seconds", "data")})
    write_json(reports / "plots" / "train_curve.json",
               [{"step": e["step"], "dev_action_success": e["dev_action_success"], "dev_sr": e["dev_sr"],
                 "loss": e["loss"]} for e in curve])
    train_curve(curve, losses, reports / "figures" / "train_curve.png",
                title=f"{cfg.model.name} LoRA: dev action success and loss",
                note=None if curve else str(summary.get("reason", "")))
