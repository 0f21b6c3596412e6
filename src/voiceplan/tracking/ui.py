"""`make ui`: say where our results are, then serve the MLflow UI.

MLflow 3 opens on its GenAI overview ("send your first trace"), which shows nothing of ours; the view to use
is the runs table of the experiment `voiceplan/evaluation` (every planner's evaluation points side by side;
its Chart view compares them). This prints that URL and the other experiments' before starting the server.
"""
from __future__ import annotations

import argparse
import os
import sys

from voiceplan.tracking.mlflow_run import EVALUATION, experiment_name, tracking_uri, use_experiment


def runs_url(experiment_id: str, host: str = "127.0.0.1", port: int = 5000) -> str:
    return f"http://{host}:{port}/#/experiments/{experiment_id}/runs"


def experiment_urls(uri: str | None = None, host: str = "127.0.0.1", port: int = 5000) -> dict[str, str]:
    """Experiment name -> its runs-table URL; the evaluation experiment first (made empty if missing)."""
    import mlflow

    urls = {experiment_name(EVALUATION): runs_url(use_experiment(experiment_name(EVALUATION), uri), host, port)}
    for exp in mlflow.search_experiments(order_by=["name"]):
        if exp.name.startswith("voiceplan/") and exp.name not in urls:
            urls[exp.name] = runs_url(exp.experiment_id, host, port)
    return urls


def ui_command(uri: str, host: str, port: int) -> list[str]:
    """The MLflow UI as a module of this interpreter (`python -m mlflow ui`), never the `mlflow` script found on
    PATH: run outside `make`, PATH may lack the venv's scripts, while the interpreter always has its packages."""
    return [sys.executable, "-m", "mlflow", "ui", "--backend-store-uri", uri, "--host", host, "--port", str(port),
            "--workers", "1"]


def main(argv: list[str] | None = None) -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--host", default="127.0.0.1")
    parser.add_argument("--port", type=int, default=5000)
    parser.add_argument("--print-only", action="store_true", help="print the URLs, do not start the server")
    args = parser.parse_args(argv)
    uri = tracking_uri()
    urls = experiment_urls(uri, args.host, args.port)
    first, *others = urls.items()
    print(f"Evaluation runs (every planner, adaptation, WER level, split; open Chart to compare):\n  {first[1]}")
    for name, url in others:
        print(f"  {name}: {url}")
    sys.stdout.flush()
    if not args.print_only:
        command = ui_command(uri, args.host, args.port)
        os.execv(command[0], command)


if __name__ == "__main__":
    main()
