"""Kills (issue 11): a stage killed mid-write must leave a state DVC reports and repairs, no temp files
that block `dvc checkout`, and no MLflow run stuck at RUNNING."""
from __future__ import annotations

import hashlib
import os
import signal
import subprocess
import sys
import textwrap
import time
from pathlib import Path

import pytest
from omegaconf import OmegaConf
from repo_copy import copy_checkout

from voiceplan.io import atomic_path, remove_stale_temps
from voiceplan.runner.stage import clean_stale_outputs

pytestmark = pytest.mark.xdist_group("kill")  # its own group, apart from the smoke repro
OUTS = ("data/commands", "reports/datasets/commands.json")


def _env(repo: Path) -> dict[str, str]:
    env = dict(os.environ)
    env["PATH"] = f"{Path(sys.executable).parent}{os.pathsep}{env['PATH']}"
    env["MLFLOW_TRACKING_URI"] = f"sqlite:///{repo / 'mlflow.db'}"
    env["PYTHONPATH"] = str(repo / "src")
    env.pop("DVC_ROOT", None)
    return env


def _run(args: list[str], repo: Path, env: dict[str, str], ok: bool = True) -> subprocess.CompletedProcess[str]:
    out = subprocess.run(args, cwd=repo, env=env, capture_output=True, text=True, timeout=120)
    if ok:
        assert out.returncode == 0, f"{' '.join(args)} failed:\n{out.stdout[-2000:]}\n{out.stderr[-2000:]}"
    return out


def _hashes(repo: Path) -> dict[str, str]:
    """sha256 of every output file (hidden temp files excluded: DVC ignores them, see .dvcignore)."""
    files = [p for out in OUTS for p in sorted((repo / out).rglob("*") if (repo / out).is_dir() else [repo / out])]
    return {str(p.relative_to(repo)): hashlib.sha256(p.read_bytes()).hexdigest() for p in files
            if p.is_file() and not p.name.endswith(".tmp")}


def _temps(repo: Path) -> list[Path]:
    """Hidden temp files under data/ and reports/; a folder DVC removes mid-walk (it deletes a stage's outputs
    before running it) counts as holding none at this poll (CI on a slow host failed in the walk)."""
    found: list[Path] = []
    for folder in ("data", "reports"):
        try:
            found += (repo / folder).rglob(".*.tmp")
        except FileNotFoundError:
            continue
    return found


def _statuses(env: dict[str, str], stage: str) -> list[str]:
    import mlflow

    client = mlflow.MlflowClient(tracking_uri=env["MLFLOW_TRACKING_URI"])
    exp = client.get_experiment_by_name(f"voiceplan/{stage}")
    return sorted(r.info.status for r in client.search_runs([exp.experiment_id]))


@pytest.fixture(scope="module")
def repo(tmp_path_factory: pytest.TempPathFactory, root: Path) -> Path:
    repo = tmp_path_factory.mktemp("kill") / "repo"
    repo.mkdir()
    copy_checkout(root, repo)
    return repo


@pytest.mark.slow
def test_sigkill_mid_write_is_reported_and_repaired(repo: Path, monkeypatch: pytest.MonkeyPatch) -> None:
    env = _env(repo)
    _run([sys.executable, "-m", "voiceplan.runner.params", "profile=smoke"], repo, env)
    _run(["dvc", "repro", "generate_commands"], repo, env)
    before = _hashes(repo)
    assert len(before) == 5

    # kill the whole process group (dvc and the stage) as soon as a temp file shows the stage writing; on a
    # loaded machine the poll can miss the short-lived temp files, so a run that finished unseen is retried,
    # and so is one whose kill landed only after the stage had written everything (dvc still hashing)
    seen: list = []
    stray = set(_temps(repo))       # temp files the copied checkout brought along are not this run's
    for _attempt in range(5):
        proc = subprocess.Popen(["dvc", "repro", "--force", "generate_commands"], cwd=repo, env=env,
                                stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL, start_new_session=True)
        deadline = time.monotonic() + 60
        while time.monotonic() < deadline and proc.poll() is None and not seen:
            seen = [p for p in _temps(repo) if p not in stray]
            time.sleep(0.005)
        killed = False
        if proc.poll() is None:
            try:
                os.killpg(proc.pid, signal.SIGKILL)
                killed = True
            except ProcessLookupError:      # it ended between the poll and the kill
                pass
        proc.wait(timeout=30)
        if seen and killed and _hashes(repo) != before:
            break
        seen = []
    assert seen, "the stage finished its writes before it could be killed mid-write (five tries)"
    assert _hashes(repo) != before
    assert "RUNNING" in _statuses(env, "generate_commands")

    status = _run(["dvc", "status", "generate_commands"], repo, env).stdout
    assert "generate_commands" in status and "changed outs" in status, status

    _run(["dvc", "repro", "generate_commands"], repo, env)
    assert _hashes(repo) == before, "dvc repro must restore byte-identical outputs"
    assert not _temps(repo)
    assert "RUNNING" not in _statuses(env, "generate_commands")  # the killed run was marked KILLED
    assert "KILLED" in _statuses(env, "generate_commands")

    # a temp file a kill left in a directory output does not make `dvc checkout` refuse (.dvcignore)
    (repo / "data/commands/gpsr_train.jsonl").unlink()
    (repo / "data/commands/.gpsr_train.jsonl.vp999999.abcdefgh.tmp").write_text("partial", encoding="utf-8")
    _run(["dvc", "checkout", "generate_commands"], repo, env)
    assert _hashes(repo) == before
    assert _temps(repo)  # still there, ignored by DVC; the stage runner removes it when a stage starts:
    monkeypatch.chdir(repo)
    clean_stale_outputs(OmegaConf.create({"paths": {"data": "data", "reports": "reports"}}))
    assert not _temps(repo)


def test_stale_temp_files_go_live_ones_stay(tmp_path: Path) -> None:
    out = tmp_path / "out"
    out.mkdir()
    dead = subprocess.Popen([sys.executable, "-c", "pass"])
    dead.wait()
    stale = out / f".a.jsonl.vp{dead.pid}.abcdefgh.tmp"
    legacy = out / ".b.jsonl.k2j3h4g5.tmp"
    other = out / ".notes.tmp"  # not ours: no random part
    for path in (stale, legacy, other):
        path.write_text("x", encoding="utf-8")
    with atomic_path(out / "c.jsonl") as live:
        live.write_text("y", encoding="utf-8")
        assert sorted(remove_stale_temps(tmp_path)) == sorted([stale, legacy])
        assert live.exists() and other.exists()
    assert (out / "c.jsonl").read_text(encoding="utf-8") == "y"


def _tracked_sleeper(tmp_path: Path, repo: Path) -> tuple[subprocess.Popen[str], dict[str, str]]:
    """A process inside tracked_run writing an output atomically, that says `ready` and waits.

    It logs to the copy's store (a fresh sqlite store costs seconds of migrations)."""
    env = dict(os.environ, MLFLOW_TRACKING_URI=f"sqlite:///{repo / 'mlflow.db'}")
    script = textwrap.dedent(f"""
        import sys, time
        from voiceplan.io import atomic_path
        from voiceplan.tracking.mlflow_run import tracked_run
        with tracked_run("killtest", {{"a": 1}}) as log, atomic_path({str(tmp_path / 'out.txt')!r}) as tmp:
            tmp.write_text("partial")
            print("ready", flush=True)
            time.sleep(60)
    """)
    proc = subprocess.Popen([sys.executable, "-c", script], env=env, cwd=tmp_path, stdout=subprocess.PIPE,
                            stderr=subprocess.PIPE, text=True)
    assert proc.stdout is not None and proc.stdout.readline().strip() == "ready", proc.stderr.read()
    return proc, env


def test_sigterm_ends_the_run_killed_and_cleans_up(tmp_path: Path, repo: Path) -> None:
    proc, env = _tracked_sleeper(tmp_path, repo)
    proc.send_signal(signal.SIGTERM)
    assert proc.wait(timeout=60) == 128 + signal.SIGTERM
    assert _statuses(env, "killtest") == ["KILLED"]
    assert not list(tmp_path.glob(".*.tmp")) and not (tmp_path / "out.txt").exists()
