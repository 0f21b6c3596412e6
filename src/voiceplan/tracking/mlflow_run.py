"""One MLflow run per stage execution, in a sqlite store at the repository root.

Runs are grouped in one experiment per stage kind and tagged with the git revision and the DVC
experiment name, so `make ui` shows which code and which `dvc exp` produced every number. Evaluation
points of every planner are the exception: they share the experiment `EVALUATION` (a parent run per
stage run, a nested run per point), so its runs table compares them side by side.

Kills: a run must not stay RUNNING forever when its stage is killed. While a run is open, SIGTERM and
SIGINT raise `Killed`, which ends the run as KILLED (and lets `finally` blocks, e.g. temp-file cleanup,
run) before the process exits with 128 + signal. SIGKILL runs nothing, so every run is tagged with its
host and pid, and the next `tracked_run` marks RUNNING runs of this host whose process is gone KILLED.
"""
from __future__ import annotations

import functools
import os
import re
import signal
import socket
import subprocess
from collections.abc import Iterator, Mapping
from contextlib import contextmanager
from pathlib import Path
from typing import Any

from voiceplan.io import pid_alive, signals_call
from voiceplan.paths import project_root, tracking_root

# The one experiment holding every planner's evaluation points (rule and LLM, each adaptation, WER, split).
EVALUATION = "evaluation"
# What identifies an evaluation point (its params; also fields of its metrics file).
POINT_PARAMS = ("model", "planner", "adaptation", "wer", "split", "sample_size")
# The stages whose runs are evaluation points (the rest keep one experiment per stage): dvc.yaml's matrices of
# stages/evaluate.py, one point per item, named `evaluate_<planner>_<points>` (a new planner's too); the runs
# themselves are labelled with the script's name, `evaluate`.
EVALUATION_STAGE = "evaluate"


def is_evaluation_stage(stage: str) -> bool:
    """Whether a dvc.yaml stage (or matrix item, `evaluate_llm_wer@...`) runs evaluation points."""
    name = stage.split("@")[0]
    return name == EVALUATION_STAGE or name.startswith(f"{EVALUATION_STAGE}_")

# Set while a Hydra multirun is open: the run id of the sweep's parent run.
SWEEP_ENV = "VOICEPLAN_SWEEP_RUN_ID"


def tracking_uri(configured: str | None = None) -> str:
    if configured:
        return configured
    if os.environ.get("MLFLOW_TRACKING_URI"):
        return os.environ["MLFLOW_TRACKING_URI"]
    return f"sqlite:///{tracking_root() / 'mlflow.db'}"


def artifact_root(uri: str) -> Path:
    """`mlartifacts/` beside a sqlite store's file (a temp store keeps its artifacts), else at the root."""
    if uri.startswith("sqlite:///"):
        return Path(uri[len("sqlite:///"):]).resolve().parent / "mlartifacts"
    return tracking_root() / "mlartifacts"


def dvc_owned(root: Path) -> list[str]:
    """Git pathspecs excluding what DVC writes: dvc.lock and every stage output of dvc.yaml (matrix
    templates such as `${item.wer}` become globs)."""
    import yaml

    specs = [":(exclude)dvc.lock"]
    path = root / "dvc.yaml"
    stages = (yaml.safe_load(path.read_text(encoding="utf-8")) or {}).get("stages", {}) if path.exists() else {}
    for stage in stages.values():
        for key in ("outs", "metrics", "plots"):
            for entry in stage.get(key) or []:
                out = re.sub(r"\$\{[^}]*\}", "*", str(next(iter(entry)) if isinstance(entry, dict) else entry))
                specs += [f":(exclude,glob){out}", f":(exclude,glob){out}/**"]
    return specs


@functools.lru_cache(maxsize=1)
def git_revision() -> str:
    """HEAD, `-dirty` when tracked files other than the pipeline's own outputs differ from it.

    DVC deletes a stage's outputs before running it and rewrites dvc.lock after every stage it reruns; the
    git-tracked ones (metrics, figures, cache: false) then read as deleted or modified, so every run of a
    clean checkout's `dvc repro` was tagged `<rev>-dirty`. They are results, not inputs: the revision says
    which code and config ran, so only those count. Cached: asked once per process."""
    root = project_root()
    try:
        rev = subprocess.run(["git", "rev-parse", "HEAD"], capture_output=True, text=True, cwd=root,
                             check=True).stdout.strip()
        dirty = subprocess.run(["git", "status", "--porcelain", "--untracked-files=no", "--", ".", *dvc_owned(root)],
                               capture_output=True, text=True, cwd=root).stdout.strip()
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
        # MLflow names allow alphanumerics and _-. :/ only (report keys may be free text)
        self.metrics[re.sub(r"[^\w\-. :/]", "_", name)] = float(value)

    def metrics_from(self, data: Mapping[str, Any], prefix: str = "") -> None:
        for key, value in flatten(data, prefix).items():
            if isinstance(value, (int, float)) and not isinstance(value, bool):
                self.metric(key.replace("/", "_"), value)

    def artifact(self, path: str | os.PathLike[str]) -> None:
        self.artifacts.append(Path(path))


def experiment_name(kind: str, cfg: Mapping[str, Any] | None = None) -> str:
    tracking = (cfg or {}).get("tracking", {}) if cfg else {}
    return f"{tracking.get('experiment_prefix', 'voiceplan')}/{kind}"


def use_experiment(name: str, configured_uri: str | None = None) -> str:
    """Point MLflow at our store and experiment `name` (created with artifacts beside the store, not in
    the cwd, so a queued experiment's temporary copy keeps none); returns the experiment id."""
    import mlflow
    from mlflow.exceptions import MlflowException

    uri = tracking_uri(configured_uri)
    mlflow.set_tracking_uri(uri)
    if mlflow.get_experiment_by_name(name) is None:
        try:
            mlflow.create_experiment(name, artifact_location=artifact_root(uri).as_uri())
        except MlflowException:   # another stage made it since we looked (`make repro` runs two at once)
            if mlflow.get_experiment_by_name(name) is None:
                raise
    return mlflow.set_experiment(name).experiment_id


def provenance() -> dict[str, str]:
    """Which code and which `dvc exp` made a run (tags of every run, params of evaluation points)."""
    return {"git_revision": git_revision(), "dvc_experiment": os.environ.get("DVC_EXP_NAME", "workspace")}


def run_tags(stage: str, cfg: Mapping[str, Any] | None = None) -> dict[str, str]:
    tags = {**provenance(), "stage": stage}
    if os.environ.get("DVC_STAGE"):  # set by DVC for every stage command: which (matrix) stage logged this
        tags["dvc_stage"] = os.environ["DVC_STAGE"]
    if cfg and "profile" in cfg:
        tags["profile"] = str(cfg["profile"]["name"])
    return tags


def _log_params(params: Mapping[str, Any]) -> None:
    import mlflow

    items = [(k, str(v)[:6000]) for k, v in flatten(params).items()]
    for i in range(0, len(items), 100):
        mlflow.log_params(dict(items[i:i + 100]))


def _log_collected(log: RunLog) -> None:
    import mlflow

    if log.metrics:
        mlflow.log_metrics(log.metrics)
    for path in log.artifacts:
        if path.is_dir():
            mlflow.log_artifacts(str(path), artifact_path=path.name)
        elif path.exists():
            mlflow.log_artifact(str(path))


class Killed(BaseException):
    """SIGTERM/SIGINT arrived while a tracked run was open (a BaseException, like KeyboardInterrupt)."""

    def __init__(self, signum: int) -> None:
        super().__init__(f"killed by signal {signal.Signals(signum).name}")
        self.signum = signum


@contextmanager
def signals_raise_killed() -> Iterator[None]:
    """Within the block, SIGTERM and SIGINT raise `Killed` (only possible in the main thread)."""
    def handler(signum: int, frame: Any) -> None:
        raise Killed(signum)

    with signals_call(handler, (signal.SIGTERM, signal.SIGINT)):
        yield


def mark_orphaned_runs(prefix: str = "voiceplan") -> list[str]:
    """Mark KILLED the RUNNING runs (experiments `<prefix>/...`) of this host whose process is gone.

    Returns their run ids. Runs without the host/pid tags (older ones, other tools) are left alone.
    """
    from mlflow import MlflowClient

    client = MlflowClient()
    host = socket.gethostname()
    experiments = [e.experiment_id for e in client.search_experiments(filter_string=f"name LIKE '{prefix}/%'")]
    if not experiments:
        return []
    marked = []
    for run in client.search_runs(experiments, filter_string="attributes.status = 'RUNNING'", max_results=5000):
        tags = run.data.tags
        pid = tags.get("voiceplan.pid", "")
        if tags.get("voiceplan.host") == host and pid.isdigit() and int(pid) != os.getpid() \
                and not pid_alive(int(pid)):
            client.set_terminated(run.info.run_id, status="KILLED")
            marked.append(run.info.run_id)
    return marked


@contextmanager
def tracked_run(stage: str, params: Mapping[str, Any], cfg: Mapping[str, Any] | None = None,
                run_name: str | None = None, experiment: str | None = None,
                parent_run_id: str | None = None) -> Iterator[RunLog]:
    """Open an MLflow run for `stage` (in experiment `experiment`, default the stage's own), log
    `params`, and on exit the collected metrics and artifacts. Inside a Hydra multirun the run is
    nested under the sweep's parent run (SWEEP_ENV, set by voiceplan.tracking.sweep.SweepRun)."""
    import mlflow

    tracking = (cfg or {}).get("tracking", {}) if cfg else {}
    use_experiment(experiment_name(experiment or stage, cfg), tracking.get("uri"))
    mark_orphaned_runs(tracking.get("experiment_prefix", "voiceplan"))
    tags = {**run_tags(stage, cfg), "voiceplan.host": socket.gethostname(), "voiceplan.pid": str(os.getpid())}
    parent = parent_run_id or os.environ.get(SWEEP_ENV) or None
    log = RunLog()
    with signals_raise_killed():
        mlflow.start_run(run_name=run_name or stage, tags=tags, parent_run_id=parent, nested=parent is not None)
        try:
            _log_params(params)
            yield log
            _log_collected(log)
        except Killed as exc:
            mlflow.end_run(status="KILLED")
            raise SystemExit(128 + exc.signum) from None
        except BaseException:
            mlflow.end_run(status="FAILED")
            raise
        mlflow.end_run(status="FINISHED")


@contextmanager
def tracked_point(name: str, params: Mapping[str, Any], tags: Mapping[str, str] | None = None) -> Iterator[RunLog]:
    """A nested run (one evaluation point) inside the open run; same params/metrics/artifacts logging."""
    import mlflow

    parent = mlflow.active_run()
    if parent is None:
        raise RuntimeError("tracked_point needs an open tracked_run (its parent)")
    inherited = {k: v for k, v in parent.data.tags.items() if not k.startswith("mlflow.")}
    log = RunLog()
    with mlflow.start_run(run_name=name, nested=True, tags={**inherited, **(tags or {})}):
        _log_params(params)
        yield log
        _log_collected(log)
