"""The run's stamp covers settings, data and code: another run's leftovers are removed, a run made by other
code is neither resumed nor republished until someone accepts the change, and the acceptance is recorded."""
from __future__ import annotations

import json
import shutil
import subprocess
import sys
from pathlib import Path

import pytest

from voiceplan.runner.closure import package_dir
from voiceplan.training.fingerprint import CodeChanged, Stamp, accept, open_work_dir, training_code

SRC = package_dir().parent


@pytest.fixture
def scratch(tmp_path: Path) -> Path:
    """A scratch copy of the package (the real tree is never edited)."""
    root = tmp_path / "src"
    shutil.copytree(SRC / "voiceplan", root / "voiceplan", ignore=shutil.ignore_patterns("__pycache__"))
    return root


def edit(root: Path, rel: str) -> None:
    path = root / "voiceplan" / rel
    path.write_text(path.read_text(encoding="utf-8") + "\n# an edit\n", encoding="utf-8")


def test_another_runs_leftovers_are_removed(tmp_path):
    work = open_work_dir(tmp_path / "w", Stamp.current({"lr": 1}))
    (work / "checkpoint-4").mkdir()
    assert open_work_dir(tmp_path / "w", Stamp.current({"lr": 1})) == work and (work / "checkpoint-4").exists()
    open_work_dir(tmp_path / "w", Stamp.current({"lr": 2}))
    assert not (work / "checkpoint-4").exists()
    assert Stamp.read(work) == Stamp.current({"lr": 2})


def test_the_code_is_the_training_closure(scratch):
    files = training_code(scratch)
    assert {"voiceplan/training/loss.py", "voiceplan/training/run.py", "voiceplan/llm/prompt.py",
            "voiceplan/planners/llm/planner.py", "voiceplan/sim/executor.py"} <= set(files)
    # the stage's output writing, tracking, figures, the rule planner and the generators do not train
    assert not {f for f in files if f.startswith(("voiceplan/pipeline/", "voiceplan/tracking/", "voiceplan/commands/",
                                                  "voiceplan/planners/rule/", "voiceplan/reporting/"))}
    edit(scratch, "reporting/paper_figures.py")
    edit(scratch, "planners/rule/planner.py")
    assert training_code(scratch) == files


def test_an_edited_training_module_is_neither_resumed_nor_republished(tmp_path, scratch):
    settings = {"lr": 1}
    before = Stamp.current(settings, scratch)
    work = open_work_dir(tmp_path / "w", before)
    (work / "checkpoint-8").mkdir()                # a finished run's checkpoint
    edit(scratch, "training/loss.py")
    after = Stamp.current(settings, scratch)
    assert after.settings == before.settings and after.code != before.code
    with pytest.raises(CodeChanged) as err:
        open_work_dir(work, after)
    assert err.value.changed == ["voiceplan/training/loss.py"]
    assert "voiceplan/training/loss.py" in str(err.value) and "voiceplan.training.accept" in str(err.value)
    assert (work / "checkpoint-8").exists()        # refused, not deleted: hours of training are not thrown away

    stamp = accept(work, "a comment only", "2026-12-20", root=scratch)
    assert stamp.code == after.code and open_work_dir(work, after) == work
    assert stamp.accepted == [{"from": before.code, "to": after.code, "reason": "a comment only",
                               "date": "2026-12-20", "changed": ["voiceplan/training/loss.py"]}]
    # the acceptance stays with the run: a later stamp of the same code finds it
    assert Stamp.read(work).accepted == stamp.accepted


def test_a_stamp_from_before_code_fingerprints_is_refused(tmp_path):
    work = tmp_path / "w"
    work.mkdir()
    (work / "fingerprint.json").write_text(json.dumps({"fingerprint": Stamp.current({"a": 1}).settings}))
    with pytest.raises(CodeChanged, match="predates code fingerprints"):
        open_work_dir(work, Stamp.current({"a": 1}))


def test_the_accept_command(tmp_path):
    work = tmp_path / "w"
    work.mkdir()
    (work / "fingerprint.json").write_text(json.dumps({"fingerprint": "abcd"}))
    cmd = [sys.executable, "-m", "voiceplan.training.accept", str(work)]
    missing = subprocess.run(cmd, capture_output=True, text=True)
    assert missing.returncode == 2 and "--reason" in missing.stderr
    done = subprocess.run([*cmd, "--reason", "moved the loop"], capture_output=True, text=True)
    assert done.returncode == 0, done.stderr
    stamp = Stamp.read(work)
    assert stamp.code == Stamp.current({}).code and stamp.accepted[0]["reason"] == "moved the loop"
    assert stamp.accepted[0]["changed"].startswith("unknown")
    assert subprocess.run(cmd + ["--reason", "x"], capture_output=True, text=True).stdout.count("nothing to accept") == 1
    none = subprocess.run([sys.executable, "-m", "voiceplan.training.accept", str(tmp_path / "none"), "--reason", "x"],
                          capture_output=True, text=True)
    assert none.returncode == 2 and "no training stamp" in none.stderr and "Traceback" not in none.stderr
