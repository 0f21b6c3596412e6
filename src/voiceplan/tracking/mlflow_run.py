"""One MLflow run per stage execution, in a sqlite store at the repository root.

Runs are grouped in one experiment per stage kind and tagged with the git revision and the DVC
experiment name, so `make ui` shows which code and which `dvc exp` produced every number.
"""
from __future__ import annotations

import os
import subprocess
from collections.abc import Iterator, Mapping
from contextlib import contextmanager
from pathlib import Path
from typing import Any

from voiceplan.paths import project_root, tracking_root


def tracking_uri(configured: str | None = None) -> str:
    if configured:
        return configured
    if os.environ.get("MLFLOW_TRACKING_URI"):
        return os.environ["MLFLOW_TRACKING_URI"]
    return f"sqlite:///{tracking_root() / 'mlflow.db'}"


def git_revision() -> str:
    try:
        rev = subprocess.run(["git", "rev-parse", "HEAD"], capture_output=True, text=True,
                             cwd=project_root(), check=True).stdout.strip()
        dirty = subprocess.run(["git", "status", "--porcelain", "--untracked-files=no"], capture_output=True,
                               text=True, cwd=project_root()).stdout.strip()
        return rev + ("-dirty" if dirty else "")
    except (OSError, subprocess.CalledProcessError):
        return "unknown"


def flatten(data: Mapping[str, Any], prefix: str = "") -> dict[str, Any]:
    """Nested config -> dotted keys (lists kept as their string form), as MLflow params want."""
    flat: dict[str, Any] = {}
    for key, value in data.items():
        name = f"{prefix}{key}"
        if isinstance(value, Mapping):
            flat.update(flatten(value, f"{name}."))
        else:
            flat[name] = value
    return flat


class RunLog:
    """What a stage logs while its run is open; metrics are sent in one batch (sqlite is slow per call)."""

    def __init__(self) -> None:
        self.metrics: dict[str, float] = {}
        self.artifacts: list[Path] = []

    def metric(self, name: str, value: float) -> None:
        self.metrics[name] = float(value)

    def metrics_from(self, data: Mapping[str, Any], prefix: str = "") -> None:
        for key, value in flatten(data, prefix).items():
            if isinstance(value, (int, float)) and not isinstance(value, bool):
                self.metric(key.replace("/", "_"), value)

    def artifact(self, path: str | os.PathLike[str]) -> None:
        self.artifacts.append(Path(path))


@contextmanager
def tracked_run(stage: str, params: Mapping[str, Any], cfg: Mapping[str, Any] | None = None,
                run_name: str | None = None) -> Iterator[RunLog]:
    """Open an MLflow run for `stage`, log `params`, and on exit the collected metrics and artifacts."""
    import mlflow

    tracking = (cfg or {}).get("tracking", {}) if cfg else {}
    mlflow.set_tracking_uri(tracking_uri(tracking.get("uri")))
    prefix = tracking.get("experiment_prefix", "voiceplan")
    name = f"{prefix}/{stage}"
    if mlflow.get_experiment_by_name(name) is None:
        # Artifacts beside the store (not in the cwd), so a queued experiment's copy keeps none.
        mlflow.create_experiment(name, artifact_location=(tracking_root() / "mlartifacts").as_uri())
    mlflow.set_experiment(name)
    tags = {"git_revision": git_revision(), "dvc_experiment": os.environ.get("DVC_EXP_NAME", "workspace"),
            "stage": stage}
    if cfg and "profile" in cfg:
        tags["profile"] = str(cfg["profile"]["name"])
    log = RunLog()
    with mlflow.start_run(run_name=run_name or stage, tags=tags):
        flat = {k: str(v)[:6000] for k, v in flatten(params).items()}
        items = list(flat.items())
        for i in range(0, len(items), 100):
            mlflow.log_params(dict(items[i:i + 100]))
        yield log
        if log.metrics:
            mlflow.log_metrics(log.metrics)
        for path in log.artifacts:
            if path.is_dir():
                mlflow.log_artifacts(str(path), artifact_path=path.name)
            elif path.exists():
                mlflow.log_artifact(str(path))
