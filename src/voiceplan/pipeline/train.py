"""Stage `train`: read the config, train through voiceplan.training.run, write the outputs.

Outputs: `models/<model>-lora/` (the kept adapter + training.json), `reports/metrics/train.json`,
`reports/plots/train_curve.json` and `reports/figures/train_curve.png`. Adaptations without LoRA (`none`,
`gcd`, `fewshot*`) train nothing (the outputs say so). What a run decides (dtype, threads, its stamp of
settings, data and code, the dev evaluation) is voiceplan.training.run's; checkpoints live in
`train.work_dir`, outside the outputs, so a killed run resumes.
"""
from __future__ import annotations

from collections.abc import Mapping
from pathlib import Path
from typing import Any

from omegaconf import DictConfig, OmegaConf

from voiceplan.io import write_json
from voiceplan.runner.stage import StageError
from voiceplan.tracking.mlflow_run import tracked_run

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
            from voiceplan.tracking.models import register_adapter, registered_name

            register_adapter(out_dir, summary, name=registered_name(str(cfg.model.name)))
        run_log.metrics_from({k: v for k, v in summary.items() if k not in ("data", "code_accepted")})
        run_log.artifact(reports / "figures" / "train_curve.png")
    return summary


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
               {k: v for k, v in summary.items() if k not in ("seconds", "data", "code_accepted")})
    write_json(reports / "plots" / "train_curve.json",
               [{"step": e["step"], "dev_action_success": e["dev_action_success"], "dev_sr": e["dev_sr"],
                 "loss": e["loss"]} for e in curve])
    train_curve(curve, losses, reports / "figures" / "train_curve.png",
                title=f"{cfg.model.name} LoRA: dev action success and loss",
                note=None if curve else str(summary.get("reason", "")))
