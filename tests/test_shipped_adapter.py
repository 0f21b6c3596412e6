"""The default adapter ships with the code (issue 19): stage `train`'s output is committed in git, and a fresh
clone's `dvc status` shows `train` up to date once the pipeline has made the data it reads (the data stages are
deterministic, tests/pipeline), so `make repro` evaluates the shipped adapter instead of retraining for hours."""
from __future__ import annotations

import json
import subprocess
import sys
from pathlib import Path

import pytest
import yaml

SHIPPED = {"adapter_config.json", "adapter_model.safetensors", "training.json"}


def _tracked(root: Path) -> list[str]:
    out_dir = yaml.safe_load((root / "params.yaml").read_text(encoding="utf-8"))["train"]["out_dir"]
    return subprocess.run(["git", "ls-files", out_dir], cwd=root, capture_output=True, text=True,
                          check=True).stdout.split()


@pytest.fixture(autouse=True)
def _adapter_committed(root: Path) -> None:
    """Until the full run's adapter is final and committed (issue 19: the run is resumed across sittings), the
    default profile is quick, which trains its adapter on make repro; from that commit on these tests hold."""
    if not _tracked(root):
        pytest.skip("no trained adapter committed yet (issue 19)")


def _dvc(root: Path, *args: str) -> str:
    dvc = Path(sys.executable).with_name("dvc")
    done = subprocess.run([str(dvc), *args], cwd=root, capture_output=True, text=True, timeout=300)
    assert done.returncode == 0, done.stderr
    return done.stdout


def _made_by_a_stage(root: Path, path: str) -> bool:
    """Whether `path` is (inside) another stage's output, i.e. `dvc repro` makes it before `train` runs."""
    for name, stage in yaml.safe_load((root / "dvc.lock").read_text(encoding="utf-8"))["stages"].items():
        if name == "train":
            continue
        for out in stage.get("outs", []):
            if path == out["path"] or path.startswith(out["path"].rstrip("/") + "/"):
                return True
    return False


def test_the_shipped_adapter_is_in_git(root: Path) -> None:
    out_dir = yaml.safe_load((root / "params.yaml").read_text(encoding="utf-8"))["train"]["out_dir"]
    assert {Path(p).name for p in _tracked(root)} == SHIPPED
    record = json.loads((root / out_dir / "training.json").read_text(encoding="utf-8"))
    assert record["trained"] and record["adapter_dtype"] == "bfloat16" and record["stopped"]
    assert (root / out_dir / "adapter_model.safetensors").stat().st_size < 16 * 2**20   # about 10 MB in bf16


def test_train_is_up_to_date_given_the_committed_adapter_and_data(root: Path) -> None:
    """`dvc status train` reports nothing but deps that another stage makes and this checkout has not made
    yet (a fresh clone before `dvc repro`): no changed code, params or outputs, no dep that is here and differs."""
    status = json.loads(_dvc(root, "status", "train", "--json") or "{}")
    problems = []
    for change in status.get("train", []):
        if isinstance(change, dict) and set(change) == {"changed deps"}:
            for path, what in change["changed deps"].items():
                if not (what == "deleted" and not (root / path).exists() and _made_by_a_stage(root, path)):
                    problems.append(f"dep {path}: {what}")
        else:
            problems.append(str(change))
    assert not problems, ("stage train is not up to date with the shipped adapter (an edit that does not change "
                          f"training is accepted with `dvc commit train`, README): {problems}")
