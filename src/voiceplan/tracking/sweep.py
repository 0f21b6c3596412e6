"""Parent runs for sweeps, so a sweep's points sit under one expandable row of the MLflow runs table.

- Hydra multirun (`python stages/X.py -m ...`, any launcher): `SweepRun`, a Hydra callback the stage runner
  adds, opens the parent before the launcher starts the jobs and passes its id on in SWEEP_ENV (the
  joblib and submitit workers inherit the environment); every job's stage run nests under it.
- `dvc repro` / `dvc exp run` of a `matrix` stage: `dvc_sweep_parent` finds or makes one parent per
  stage, git revision and DVC experiment, and each matrix point nests under it.
"""
from __future__ import annotations

import os
from collections.abc import Mapping
from typing import Any

from hydra.experimental.callback import Callback

from voiceplan.tracking.mlflow_run import (EVALUATION, is_evaluation_stage, SWEEP_ENV, experiment_name,
                                           run_tags, use_experiment)


def stage_experiment(stage: str) -> str:
    return EVALUATION if is_evaluation_stage(stage) else stage


def dvc_sweep_parent(stage: str, cfg: Mapping[str, Any] | None = None) -> str:
    """The parent run of this revision's and DVC experiment's points of `stage` (made on first use)."""
    from mlflow.tracking import MlflowClient

    if os.environ.get(SWEEP_ENV):
        return os.environ[SWEEP_ENV]
    tracking = (cfg or {}).get("tracking", {}) if cfg else {}
    exp_id = use_experiment(experiment_name(stage_experiment(stage), cfg), tracking.get("uri"))
    tags = {k: v for k, v in run_tags(stage, cfg).items() if k != "dvc_stage"} | {"sweep": "dvc"}
    client = MlflowClient()
    query = " and ".join(f"tags.{k} = '{v}'" for k, v in tags.items() if k != "profile")
    oldest = ["attributes.start_time ASC", "attributes.run_id ASC"]
    found = client.search_runs([exp_id], query, max_results=1, order_by=oldest)
    if found:
        return found[0].info.run_id
    run = client.create_run(exp_id, run_name=f"{stage} sweep ({tags['dvc_experiment']}, {tags['git_revision'][:12]})",
                            tags=tags)
    client.set_terminated(run.info.run_id)
    # Stages that start together (`make repro` runs two at once) may each have made one: all keep the oldest.
    first = client.search_runs([exp_id], query, max_results=1, order_by=oldest)[0].info.run_id
    if first != run.info.run_id:
        client.delete_run(run.info.run_id)
    return first


class SweepRun(Callback):
    """Hydra callback: one MLflow parent run per multirun (whatever the launcher)."""

    def __init__(self) -> None:
        self.run_id: str | None = None

    def on_multirun_start(self, config: Any, **kwargs: Any) -> None:
        from mlflow.tracking import MlflowClient

        stage = str(config.hydra.job.name)
        tracking = config.get("tracking", {}) or {}
        exp_id = use_experiment(experiment_name(stage_experiment(stage), config), tracking.get("uri"))
        tags = {**run_tags(stage, config), "sweep": "hydra", "sweep_dir": str(config.hydra.sweep.dir),
                "launcher": str(config.hydra.launcher.get("_target_", "")).rsplit(".", 1)[-1]}
        overrides = " ".join(config.hydra.overrides.task)
        run = MlflowClient().create_run(exp_id, run_name=f"{stage} sweep: {overrides}"[:250], tags=tags)
        self.run_id = run.info.run_id
        os.environ[SWEEP_ENV] = self.run_id

    def on_multirun_end(self, config: Any, **kwargs: Any) -> None:
        from mlflow.tracking import MlflowClient

        if self.run_id:
            MlflowClient().set_terminated(self.run_id)
            os.environ.pop(SWEEP_ENV, None)
