"""Log the committed metrics of stages DVC skipped, so `make ui` shows every stage's results.

On a fresh clone `dvc repro` runs only the stages whose outputs are missing; the others are up to date
(their metrics files are committed) and never open an MLflow run. `make repro` ends with
`python -m voiceplan.tracking.backfill`: for every stage of dvc.yaml (matrix items included) whose metrics
files (or JSON reports kept in git) exist and which has no run for this git revision in the store (runs carry the `dvc_stage` tag DVC's
DVC_STAGE gives them), it logs one run from those files, tagged `backfilled=true`. Running it twice logs
nothing new.
"""
from __future__ import annotations

import json
import sys
from pathlib import Path
from typing import Any

from voiceplan.paths import project_root
from voiceplan.tracking.mlflow_run import (is_evaluation_stage, POINT_PARAMS, RunLog, _log_collected, _log_params,
                                           experiment_name, git_revision, provenance, use_experiment)


def stage_metrics(root: Path) -> dict[str, list[Path]]:
    """DVC stage name (`evaluate@...` for matrix items) -> its metrics files as dvc.yaml declares them (and
    the JSON reports it keeps in git, such as reports/datasets/*.json of the data stages)."""
    from dvc.repo import Repo

    def reported(out: Any) -> bool:
        return bool(out.metric) or (not out.use_cache and str(out.fs_path).endswith(".json")
                                    and not out.plot and "/plots/" not in str(out.fs_path))

    with Repo(str(root)) as repo:
        found = {stage.addressing: [Path(out.fs_path) for out in stage.outs if reported(out)]
                 for stage in repo.index.stages}
    return {name: files for name, files in found.items() if files}


def already_logged(client: Any, experiment_id: str, dvc_stage: str, revision: str) -> bool:
    query = (f"tags.dvc_stage = '{dvc_stage}' and tags.git_revision = '{revision}'"
             " and attributes.status = 'FINISHED'")
    return bool(client.search_runs([experiment_id], query, max_results=1))


def backfill(root: Path | None = None, uri: str | None = None) -> list[str]:
    """Log a run for each stage with committed metrics and no run at this revision; returns their names."""
    import mlflow
    from mlflow.tracking import MlflowClient

    from voiceplan.tracking.sweep import dvc_sweep_parent

    root = root or project_root()
    revision = git_revision()
    logged = []
    for dvc_stage, files in stage_metrics(root).items():
        present = [f for f in files if f.exists()]
        if not present:
            continue
        stage = dvc_stage.split("@")[0]
        experiment = "evaluation" if is_evaluation_stage(stage) else stage
        exp_id = use_experiment(experiment_name(experiment), uri)
        if already_logged(MlflowClient(), exp_id, dvc_stage, revision):
            continue
        log, params = RunLog(), {}
        for path in present:
            data = json.loads(path.read_text(encoding="utf-8"))
            if is_evaluation_stage(stage):
                params.update({k: data[k] for k in POINT_PARAMS if k in data})
                data = {k: v for k, v in data.items() if k not in POINT_PARAMS}
            log.metrics_from(data, "" if len(present) == 1 else f"{path.stem}.")
            log.artifact(path)
        parent = dvc_sweep_parent("evaluate") if is_evaluation_stage(stage) else None   # one sweep, as live runs
        tags = {**provenance(), "stage": stage, "dvc_stage": dvc_stage, "backfilled": "true"}
        with mlflow.start_run(run_name=dvc_stage, tags=tags, parent_run_id=parent, nested=parent is not None):
            _log_params({**params, **provenance()} if params else {})
            _log_collected(log)
        logged.append(dvc_stage)
    return logged


def register_shipped_adapter(root: Path | None = None, uri: str | None = None) -> str | None:
    """Register the committed adapter (`train.out_dir`) when no model version carries its weights (a fresh
    clone evaluates it without training), and tag its version with the evaluation points of the trained
    default adaptation; returns the version (None: no adapter)."""
    import mlflow
    from omegaconf import OmegaConf

    from voiceplan.tracking.registry import WEIGHTS, find_version, register_adapter, registered_name, tag_evaluation
    from voiceplan.tracking.registry import weights_digest

    root = root or project_root()
    params = OmegaConf.load(root / "params.yaml")   # the repository backfilled, which need not be the cwd's
    adapter = root / str(params.train.out_dir)
    if not (adapter / WEIGHTS).is_file():
        return None
    name = registered_name(str(params.model.name))
    use_experiment(experiment_name("train"), uri)
    if find_version(mlflow.tracking.MlflowClient(), name, weights_digest(adapter)) is None:
        record_file = adapter / "training.json"
        record = json.loads(record_file.read_text(encoding="utf-8")) if record_file.is_file() else {}
        tags = {**provenance(), "stage": "train", "dvc_stage": "train", "backfilled": "true"}
        with mlflow.start_run(run_name="train (shipped adapter)", tags=tags):
            register_adapter(adapter, record, name=name, tags={"registered_by": "backfill"})
    points = {}
    for path in sorted((root / str(params.eval.out_dir) / f"llm-{params.adaptation.name}").glob("*.json")):
        data = json.loads(path.read_text(encoding="utf-8"))
        if isinstance(data, dict):
            points[path.stem] = data
    return tag_evaluation(name, adapter, points)


def main() -> None:
    names = backfill()
    print(f"backfilled {len(names)} stage run(s) from committed metrics"
          + (f": {', '.join(names)}" if names else " (every stage already logged for this revision)"))
    version = register_shipped_adapter()
    if version is not None:
        print(f"the shipped adapter is model version {version} (MLflow Models view)")


if __name__ == "__main__":
    sys.exit(main())
