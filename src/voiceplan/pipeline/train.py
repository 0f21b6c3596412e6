"""Stage `train`: read the config, train through voiceplan.training.run, write the outputs.

Outputs: `models/<model>-lora/` (the kept adapter in bf16 + training.json, committed in git: the default adapter
ships with the code), `reports/metrics/train.json`,
`reports/plots/train_curve.json` and `reports/figures/train_curve.png`. Adaptations without LoRA (`none`,
`gcd`, `fewshot*`) train nothing (the outputs say so). What a run decides (dtype, threads, its stamp of
settings, data and code, the dev evaluation) is voiceplan.training.run's; checkpoints live in
`train.work_dir`, outside the outputs, so a killed run resumes.
"""
from __future__ import annotations

import os
from collections.abc import Mapping
from pathlib import Path
from typing import Any

from omegaconf import DictConfig, OmegaConf

from voiceplan.io import write_json
from voiceplan.runner.stage import StageError
from voiceplan.tracking.mlflow_run import git_revision, tracked_run

TRAINING_FILE = "training.json"


def run(cfg: DictConfig) -> dict[str, Any]:
    reports = Path(cfg.paths.reports)
    out_dir = Path(cfg.train.out_dir)
    params = {k: OmegaConf.to_container(cfg[k], resolve=True)
              for k in ("model", "adaptation", "train", "prompt", "decoding")} | {"seed": int(cfg.seed)}
    with tracked_run("train", params, cfg) as run_log:
        if not cfg.adaptation.lora:
            summary = {"trained": False, "adaptation": str(cfg.adaptation.name),
                       "reason": f"adaptation {cfg.adaptation.name} has no adapter to train"}
            _write_outputs(cfg, out_dir, reports, summary, curve=[], losses=[], adapter=None)
            return summary
        from voiceplan.training.run import TrainingUnavailable, TrainJob
        from voiceplan.training.run import run as train

        try:
            result = train(TrainJob.from_cfg(cfg))
        except TrainingUnavailable as exc:
            raise StageError(str(exc)) from None
        outcome, summary = result.outcome, result.summary
        _write_outputs(cfg, out_dir, reports, summary, outcome.curve, outcome.losses, adapter=outcome.best_adapter)
        if outcome.trainable_params:     # trained in this process (not a finished run republished)
            from voiceplan.tracking.registry import register_adapter, registered_name

            register_adapter(out_dir, summary, name=registered_name(str(cfg.model.name)))
        run_log.metrics_from({k: v for k, v in summary.items() if k not in ("data", "code_accepted")})
        run_log.artifact(reports / "figures" / "train_curve.png")
    return summary


def _write_outputs(cfg: DictConfig, out_dir: Path, reports: Path, summary: Mapping[str, Any],
                   curve: list[dict[str, Any]], losses: list[dict[str, Any]], adapter: Path | None) -> None:
    from voiceplan.io import atomic_dir
    from voiceplan.reporting.train_curve import train_curve

    record = {**summary, **_provenance(cfg, summary), "curve": curve}
    if adapter is not None and not adapter.exists():
        raise StageError(f"training produced no adapter in {adapter} (no evaluation ran)")
    with atomic_dir(out_dir) as tmp:      # adapter and record replace the old ones together, or not at all
        if adapter is not None:
            publish_adapter(adapter, tmp)
            record["adapter_dtype"] = "bfloat16"
        write_json(tmp / TRAINING_FILE, record)
    # committed metrics hold no timings (they would differ on every run); training.json keeps them
    write_json(reports / "metrics" / "train.json",
               {k: v for k, v in summary.items() if k not in ("seconds", "data", "code_accepted")})
    write_json(reports / "plots" / "train_curve.json",
               [{"step": e["step"], "dev_action_success": e["dev_action_success"], "dev_sr": e["dev_sr"],
                 "loss": e["loss"]} for e in curve])
    train_curve(curve, losses, reports / "figures" / "train_curve.png",
                title=f"{cfg.model.name} LoRA: dev action success and loss",
                note=None if curve else str(summary.get("reason", "")))


def publish_adapter(checkpoint: Path, target: Path) -> None:
    """Write the kept checkpoint's adapter into `target` as it ships: its config, and its weights in bf16
    (the weights train in fp32; the planner merges them into bf16 weights, or upcasts them on an fp32 CPU, so
    bf16 halves the committed file and changes no plan beyond rounding). Nothing else of the checkpoint: the
    tokenizer is the base model's, peft's README a generated card; about 10 MB for SmolLM2-135M at r 16."""
    import shutil

    import torch
    from safetensors.torch import load_file, save_file

    shutil.copyfile(checkpoint / "adapter_config.json", target / "adapter_config.json")
    weights = load_file(str(checkpoint / "adapter_model.safetensors"))
    save_file({name: t.to(torch.bfloat16) if t.is_floating_point() else t for name, t in sorted(weights.items())},
              str(target / "adapter_model.safetensors"), metadata={"format": "pt"})


def _provenance(cfg: DictConfig, summary: Mapping[str, Any]) -> dict[str, Any]:
    """What a reader of training.json needs to trust the shipped adapter: how far it trained (epochs), on what
    data (its sha256), with which code (the revision that wrote it), on what machine."""
    if not summary.get("trained"):
        return {}
    from voiceplan.llm.numerics import cpu_model
    from voiceplan.training.checkpoints import file_digest

    data = Path(cfg.train.data)
    seen, examples = summary.get("examples_seen"), summary.get("train_examples")
    return {"epochs": round(seen / examples, 4) if seen and examples else None,
            "train_data": str(data), "train_data_sha256": file_digest(data) if data.is_file() else None,
            "git_revision": git_revision(),
            "machine": {"cpu_model": cpu_model(), "cpus": os.cpu_count()}}
