"""A SIGKILL mid-training loses at most one evaluation interval: the rerun resumes from the last complete
checkpoint (adapter, optimizer, scheduler, RNG and the early-stopping state) and finishes the run."""
from __future__ import annotations

import json
import os
import signal
import subprocess
import sys
import time
from pathlib import Path

from voiceplan.training.callback import STATE_FILE

DRIVER = Path(__file__).with_name("train_driver.py")


def test_kill_then_rerun_resumes_from_the_last_checkpoint(tmp_path, tiny_model_cfg, noisy_train, prompt_cfg):
    data = tmp_path / "train.jsonl"
    data.write_text("".join(json.dumps(e.to_record()) + "\n" for e in noisy_train), encoding="utf-8")
    work = tmp_path / "work"
    args = json.dumps({"model": tiny_model_cfg, "data": str(data), "prompt": prompt_cfg, "work": str(work)})
    cmd = [sys.executable, str(DRIVER), args]
    env = {**os.environ, "PYTHONUNBUFFERED": "1"}

    proc = subprocess.Popen(cmd, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True, env=env)
    marker = work / "checkpoint-4" / STATE_FILE
    deadline = time.monotonic() + 600
    while not marker.exists() and proc.poll() is None and time.monotonic() < deadline:
        time.sleep(0.05)
    assert marker.exists(), f"no checkpoint before the kill: {proc.stdout.read()[-2000:] if proc.poll() is not None else ''}"
    proc.send_signal(signal.SIGKILL)
    proc.wait()
    assert proc.returncode == -signal.SIGKILL
    assert not (work / "checkpoint-12").exists()     # it died mid-run

    rerun = subprocess.run(cmd, capture_output=True, text=True, env=env, timeout=600)
    assert rerun.returncode == 0, rerun.stdout[-2000:] + rerun.stderr[-2000:]
    line = next(ln for ln in rerun.stdout.splitlines() if ln.startswith("OUTCOME "))
    outcome = json.loads(line.removeprefix("OUTCOME "))
    assert outcome["resumed_from"] in (4, 8)          # the newest complete checkpoint, never from scratch
    assert outcome["steps"] == 12 and outcome["stopped"] == "max_steps"
    assert outcome["curve"] == [4, 8, 12]               # the early-stopping history survived the kill
    assert outcome["losses"] == list(range(1, 13))      # each step logged once: nothing redone before the checkpoint
    assert (work / "best").resolve().exists()
