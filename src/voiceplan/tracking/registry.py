"""The trained adapter as an MLflow registered model version, so the UI's Models view shows what was trained
and how well it plans.

Stage `train` registers the adapter it trained (`register_adapter`: the adapter's files logged to the stage's
run, a version of `voiceplan-<model>-lora` pointing at them, tagged with the run's record: steps, examples
seen, best dev scores, dtype, the git revision). A fresh clone evaluates the shipped adapter without training
it, so `make repro`'s last step (tracking.backfill) registers it there when no version carries its weights'
hash, and tags that version with the evaluation points of the trained default adaptation
(`tag_evaluation`). A version is identified by the sha256 of its weights: registering the same adapter twice
makes no second version.
"""
from __future__ import annotations

import hashlib
from collections.abc import Mapping
from pathlib import Path
from typing import Any

WEIGHTS = "adapter_model.safetensors"
# what of training.json a version's tags carry (the Models view lists tags, not the run's metrics)
RECORD_TAGS = ("steps", "examples_seen", "epochs", "best_step", "best_dev_action_success", "best_dev_sr",
               "stopped", "compute_dtype", "train_examples", "dev_examples", "fingerprint", "code")


def registered_name(model_name: str) -> str:
    return f"voiceplan-{model_name}-lora"


def weights_digest(adapter_dir: str | Path) -> str:
    return hashlib.sha256((Path(adapter_dir) / WEIGHTS).read_bytes()).hexdigest()[:16]


def find_version(client: Any, name: str, digest: str) -> Any | None:
    """The version of `name` whose weights hash is `digest` (None: not registered yet)."""
    for version in client.search_model_versions(f"name = '{name}'"):
        if version.tags.get("adapter_sha256") == digest:
            return version
    return None


def register_adapter(adapter_dir: str | Path, record: Mapping[str, Any], *, name: str,
                     tags: Mapping[str, str] | None = None) -> str:
    """Register the adapter in `adapter_dir` as a version of `name` from the active MLflow run (its files are
    logged to that run under `adapter/`); returns the version number (an existing one for the same weights)."""
    import mlflow
    from mlflow.exceptions import MlflowException
    from mlflow.tracking import MlflowClient

    client = MlflowClient()
    digest = weights_digest(adapter_dir)
    found = find_version(client, name, digest)
    if found is not None:
        return str(found.version)
    run = mlflow.active_run()
    if run is None:
        raise RuntimeError("register_adapter needs an active MLflow run to log the adapter to")
    mlflow.log_artifacts(str(adapter_dir), artifact_path="adapter")
    try:
        client.create_registered_model(name, description="LoRA adapter of the voiceplan LLM planner (stage train):"
                                       " voice-command hypotheses + semantic map -> action plan")
    except MlflowException:
        pass                                    # it exists
    version_tags = {"adapter_sha256": digest, **{k: str(record[k]) for k in RECORD_TAGS if k in record},
                    **dict(tags or {})}
    version = client.create_model_version(
        name, source=f"{run.info.artifact_uri}/adapter", run_id=run.info.run_id, tags=version_tags,
        description=f"{record.get('steps')} steps, best dev action success {record.get('best_dev_action_success')}"
                    f" at step {record.get('best_step')} ({record.get('stopped') or 'unfinished'})")
    return str(version.version)


def tag_evaluation(name: str, adapter_dir: str | Path, points: Mapping[str, Mapping[str, Any]],
                   metrics: tuple[str, ...] = ("sr", "sr_or_empty", "n")) -> str | None:
    """Tag the version holding these weights with evaluation results: `points` maps a point's name
    (`gpsr2024_seen-clean`) to its metrics; returns the version, None when these weights are not registered."""
    from mlflow.tracking import MlflowClient

    client = MlflowClient()
    found = find_version(client, name, weights_digest(adapter_dir))
    if found is None:
        return None
    for point, values in sorted(points.items()):
        for metric in metrics:
            if metric in values and values[metric] is not None:
                client.set_model_version_tag(name, found.version, f"eval.{point}.{metric}", str(values[metric]))
    return str(found.version)
