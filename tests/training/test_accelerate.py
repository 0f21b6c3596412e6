"""Multi-GPU training goes through `accelerate launch` with the same training code (docs/training.md); here the
single-process path of that launcher, on the CPU: it trains, evaluates and keeps the best adapter as a plain
run does, with the evaluation and the kept adapter on the main process only."""
from __future__ import annotations

import json
import os
import shutil
import subprocess
import sys
from pathlib import Path

import pytest

DRIVER = Path(__file__).with_name("train_driver.py")


def test_accelerate_launch_single_process(tmp_path, tiny_model_cfg, noisy_train, prompt_cfg):
    launcher = shutil.which("accelerate", path=str(Path(sys.executable).parent)) or shutil.which("accelerate")
    if launcher is None:
        pytest.skip("accelerate's launcher is not installed")
    data = tmp_path / "train.jsonl"
    data.write_text("".join(json.dumps(e.to_record()) + "\n" for e in noisy_train), encoding="utf-8")
    work = tmp_path / "work"
    args = json.dumps({"model": tiny_model_cfg, "data": str(data), "prompt": prompt_cfg, "work": str(work),
                       "max_steps": 4})
    cmd = [launcher, "launch", "--cpu", "--num_processes", "1", "--num_machines", "1", "--mixed_precision", "no",
           "--dynamo_backend", "no", str(DRIVER), args]
    out = subprocess.run(cmd, capture_output=True, text=True, timeout=600,
                         env={**os.environ, "PYTHONUNBUFFERED": "1", "ACCELERATE_CONFIG_FILE": str(tmp_path / "none.yaml")})
    assert out.returncode == 0, out.stdout[-2000:] + out.stderr[-2000:]
    line = next(ln for ln in out.stdout.splitlines() if ln.startswith("OUTCOME "))
    outcome = json.loads(line.removeprefix("OUTCOME "))
    assert outcome["steps"] == 4 and outcome["curve"] == [4] and outcome["losses"] == [1, 2, 3, 4]
    assert (work / "best").resolve().is_dir()
