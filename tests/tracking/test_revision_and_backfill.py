"""Tracking: clean checkouts are not tagged dirty, and `make repro`'s backfill logs the stages DVC skipped."""
import json
import os
import subprocess
import sys
from pathlib import Path

import pytest
import yaml

SRC = str(Path(__file__).resolve().parents[2] / "src")

# A stage that records the revision the tracking code sees while it runs, and rewrites its git-tracked output.
PROBE = ("from voiceplan.tracking.mlflow_run import git_revision; import json, pathlib; "
         "rev = git_revision(); pathlib.Path('out.json').write_text(json.dumps({'rev': rev}))")


def _git(repo: Path, *args: str) -> str:
    env = {**os.environ, "GIT_AUTHOR_NAME": "t", "GIT_AUTHOR_EMAIL": "t@t", "GIT_COMMITTER_NAME": "t",
           "GIT_COMMITTER_EMAIL": "t@t"}
    return subprocess.run(["git", *args], cwd=repo, env=env, check=True, capture_output=True, text=True).stdout


def _dvc_repo(repo: Path, stages: dict, files: dict[str, str]) -> None:
    repo.mkdir()
    _git(repo, "init", "-q")
    subprocess.run([sys.executable, "-m", "dvc", "init", "-q"], cwd=repo, check=True)
    (repo / "conf").mkdir()
    (repo / "dvc.yaml").write_text(yaml.safe_dump({"stages": stages}))
    for name, text in files.items():
        (repo / name).parent.mkdir(parents=True, exist_ok=True)
        (repo / name).write_text(text)
    _git(repo, "add", "-A")
    _git(repo, "commit", "-qm", "init")


@pytest.mark.parametrize("edit_code", [False, True])
def test_a_clean_checkouts_stage_runs_are_not_dirty(tmp_path, edit_code):
    """DVC deletes a stage's outputs before running it; a git-tracked one (cache: false) then reads as
    deleted, which made every run look dirty. The pipeline's outputs no longer count; code changes do."""
    repo = tmp_path / "repo"
    _dvc_repo(repo, {"probe": {"cmd": f'{sys.executable} -c "{PROBE}"', "deps": ["code.py"],
                               "outs": [{"out.json": {"cache": False}}]}},
              {"out.json": '{"rev": "committed"}', "code.py": "x = 1\n"})
    if edit_code:
        (repo / "code.py").write_text("x = 2\n")
    env = {**os.environ, "PYTHONPATH": SRC}
    subprocess.run([sys.executable, "-m", "dvc", "repro", "-f", "probe"], cwd=repo, env=env, check=True,
                   capture_output=True)
    rev = json.loads((repo / "out.json").read_text())["rev"]
    head = _git(repo, "rev-parse", "HEAD").strip()
    assert rev == (f"{head}-dirty" if edit_code else head)


def test_later_stages_of_a_repro_are_not_dirty_from_dvc_lock(tmp_path):
    """`dvc repro` rewrites dvc.lock after each stage it reruns; the next stage must still read clean."""
    repo = tmp_path / "repo"
    stages = {"one": {"cmd": f"{sys.executable} -c \"import shutil; shutil.copy('dep.txt', 'a.txt')\"",
                      "deps": ["dep.txt"], "outs": ["a.txt"]},
              "two": {"cmd": f'{sys.executable} -c "{PROBE}"', "deps": ["a.txt"],
                      "outs": [{"out.json": {"cache": False}}]}}
    _dvc_repo(repo, stages, {"dep.txt": "1", "out.json": "{}"})
    env = {**os.environ, "PYTHONPATH": SRC}
    repro = [sys.executable, "-m", "dvc", "repro"]
    subprocess.run(repro, cwd=repo, env=env, check=True, capture_output=True)
    _git(repo, "add", "-A")
    _git(repo, "commit", "-qm", "lock")
    (repo / "dep.txt").write_text("2")
    _git(repo, "commit", "-qam", "new input")  # clean tree, stale lock: both stages rerun
    subprocess.run(repro, cwd=repo, env=env, check=True, capture_output=True)
    assert json.loads((repo / "out.json").read_text())["rev"] == _git(repo, "rev-parse", "HEAD").strip()
    assert "dvc.lock" in _git(repo, "status", "--porcelain")  # it was rewritten


def _runs(uri: str) -> list:
    import mlflow

    mlflow.set_tracking_uri(uri)
    return mlflow.search_runs(search_all_experiments=True, output_format="list")


def test_backfill_logs_committed_metrics_of_skipped_stages_once(tmp_path, monkeypatch):
    from voiceplan.tracking import backfill as bf
    from voiceplan.tracking.mlflow_run import git_revision

    repo = tmp_path / "repo"
    point = {"model": "none", "planner": "rule", "adaptation": "none", "wer": 0.1, "split": "s1",
             "sample_size": 20, "sr": 0.75, "by_task_type": {"bring me": {"sr": 0.5}}}
    stages = {
        "summary": {"cmd": "true", "metrics": [{"m/summary.json": {"cache": False}}]},
        "evaluate": {"matrix": {"wer": ["0.1", "0.3"]}, "cmd": "true",
                     "metrics": [{"m/eval/wer_${item.wer}.json": {"cache": False}}]},
    }
    _dvc_repo(repo, stages, {"m/summary.json": json.dumps({"a": {"sr": 1.0}, "n": 3}),
                             "m/eval/wer_0.1.json": json.dumps(point)})  # wer_0.3 not produced yet
    monkeypatch.chdir(repo)
    monkeypatch.delenv("DVC_STAGE", raising=False)
    git_revision.cache_clear()
    uri = f"sqlite:///{tmp_path / 'mlflow.db'}"
    monkeypatch.setenv("MLFLOW_TRACKING_URI", uri)
    try:
        assert sorted(bf.backfill(repo, uri)) == ["evaluate@0.1", "summary"]
        runs = {r.info.run_name: r for r in _runs(uri)}
        head = _git(repo, "rev-parse", "HEAD").strip()
        summary, evaluated = runs["summary"], runs["evaluate@0.1"]
        assert summary.data.tags["backfilled"] == "true" and summary.data.tags["git_revision"] == head
        assert summary.data.metrics == {"a.sr": 1.0, "n": 3.0}
        assert evaluated.data.params["planner"] == "rule" and evaluated.data.params["wer"] == "0.1"
        assert evaluated.data.metrics["sr"] == 0.75 and evaluated.data.metrics["by_task_type.bring me.sr"] == 0.5
        parent = runs[next(n for n in runs if n.startswith("evaluate sweep"))]
        assert evaluated.data.tags["mlflow.parentRunId"] == parent.info.run_id
        assert bf.backfill(repo, uri) == []          # nothing twice for one revision
        (repo / "m/eval/wer_0.3.json").write_text(json.dumps({**point, "wer": 0.3}))
        assert bf.backfill(repo, uri) == ["evaluate@0.3"]  # a new point: only it
    finally:
        git_revision.cache_clear()


def test_ui_prints_the_evaluation_runs_table(tmp_path, monkeypatch):
    from voiceplan.tracking import ui

    uri = f"sqlite:///{tmp_path / 'mlflow.db'}"
    monkeypatch.setenv("MLFLOW_TRACKING_URI", uri)
    urls = ui.experiment_urls(uri)
    import mlflow

    exp = mlflow.get_experiment_by_name("voiceplan/evaluation")
    assert list(urls.values())[0] == f"http://127.0.0.1:5000/#/experiments/{exp.experiment_id}/runs"


def test_ui_serves_with_a_path_lacking_the_venv(tmp_path):
    """`python -m voiceplan.tracking.ui` outside `make` (PATH without the venv's `mlflow` script) starts the UI
    with its own interpreter's MLflow: it answers /health on a free port, then is stopped."""
    from voiceplan.tracking.screenshot import free_port, serving
    from voiceplan.tracking.ui import ui_command

    assert ui_command("sqlite:///x.db", "127.0.0.1", 5000)[:3] == [sys.executable, "-m", "mlflow"]
    port = free_port()
    src = str(Path(__file__).resolve().parents[2] / "src")
    env = {**os.environ, "PATH": "/usr/bin:/bin", "PYTHONPATH": src,
           "MLFLOW_TRACKING_URI": f"sqlite:///{tmp_path / 'mlflow.db'}"}
    with serving([sys.executable, "-m", "voiceplan.tracking.ui", "--host", "127.0.0.1", "--port", str(port)],
                 port, timeout_s=90, env=env) as base:
        assert base == f"http://127.0.0.1:{port}"
