"""One MLflow run per stage execution, in a sqlite store at the repository root.

Runs are grouped in one experiment per stage kind and tagged with the git revision and the DVC
experiment name, so `make ui` shows which code and which `dvc exp` produced every number.

Kills: a run must not stay RUNNING forever when its stage is killed. While a run is open, SIGTERM and
SIGINT raise `Killed`, which ends the run as KILLED (and lets `finally` blocks, e.g. temp-file cleanup,
run) before the process exits with 128 + signal. SIGKILL runs nothing, so every run is tagged with its
host and pid, and the next `tracked_run` marks RUNNING runs of this host whose process is gone KILLED.
"""
from __future__ import annotations

import os
import signal
import socket
import subprocess
import threading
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


class Killed(BaseException):
    """SIGTERM/SIGINT arrived while a tracked run was open (a BaseException, like KeyboardInterrupt)."""

    def __init__(self, signum: int) -> None:
        super().__init__(f"killed by signal {signal.Signals(signum).name}")
        self.signum = signum


@contextmanager
def signals_raise_killed() -> Iterator[None]:
    """Within the block, SIGTERM and SIGINT raise `Killed` (only possible in the main thread)."""
    if threading.current_thread() is not threading.main_thread():
        yield
        return

    def handler(signum: int, frame: Any) -> None:
        raise Killed(signum)

    previous = {sig: signal.signal(sig, handler) for sig in (signal.SIGTERM, signal.SIGINT)}
    try:
        yield
    finally:
        for sig, old in previous.items():
            signal.signal(sig, old)


def _pid_alive(pid: int) -> bool:
    try:
        os.kill(pid, 0)
    except ProcessLookupError:
        return False
    except PermissionError:
        return True
    return True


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
                and not _pid_alive(int(pid)):
            client.set_terminated(run.info.run_id, status="KILLED")
            marked.append(run.info.run_id)
    return marked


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
    mark_orphaned_runs(prefix)
    tags = {"git_revision": git_revision(), "dvc_experiment": os.environ.get("DVC_EXP_NAME", "workspace"),
            "stage": stage, "voiceplan.host": socket.gethostname(), "voiceplan.pid": str(os.getpid())}
    if cfg and "profile" in cfg:
        tags["profile"] = str(cfg["profile"]["name"])
    log = RunLog()
    with signals_raise_killed():
        mlflow.start_run(run_name=run_name or stage, tags=tags)
        try:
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
        except Killed as exc:
            mlflow.end_run(status="KILLED")
            raise SystemExit(128 + exc.signum) from None
        except BaseException:
            mlflow.end_run(status="FAILED")
            raise
        mlflow.end_run(status="FINISHED")
