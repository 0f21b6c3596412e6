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

DRIVER = r'''
import dataclasses, json, sys
from voiceplan.llm.models import load_model, pick_dtype
from voiceplan.datasets.splits import load_examples
from voiceplan.training.data import split_training_data, to_records
from voiceplan.training.sft import TrainSpec, train_adapter

args = json.loads(sys.argv[1])
loaded = load_model(args["model"], dtype="fp32")
loaded = dataclasses.replace(loaded, dtype=pick_dtype("auto"))
data = split_training_data(load_examples(args["data"]), dev_per_split=2, seed=0)
records = to_records(data.train, loaded.tokenizer, args["prompt"])
spec = TrainSpec(max_steps=12, eval_every=4, patience=10, grad_accum=1, learning_rate=1e-3)
scores = iter([0.1, 0.2, 0.3, 0.4, 0.5, 0.6])
evaluate = lambda model: {"n": 1, "action_success": next(scores), "sr": 0.0, "gc": 0.0, "ec": 0.0, "empty": 0.0,
                          "invalid": 0.0}
out = train_adapter(loaded, records, spec, work_dir=args["work"], evaluate=evaluate, seed=0)
print("OUTCOME " + json.dumps({"steps": out.steps, "resumed_from": out.resumed_from, "stopped": out.stopped,
                               "losses": [e["step"] for e in out.losses], "curve": [e["step"] for e in out.curve]}))
'''


def test_kill_then_rerun_resumes_from_the_last_checkpoint(tmp_path, tiny_model_cfg, noisy_train, prompt_cfg):
    data = tmp_path / "train.jsonl"
    data.write_text("".join(json.dumps(e.to_record()) + "\n" for e in noisy_train), encoding="utf-8")
    work = tmp_path / "work"
    args = json.dumps({"model": tiny_model_cfg, "data": str(data), "prompt": prompt_cfg, "work": str(work)})
    (tmp_path / "driver.py").write_text(DRIVER, encoding="utf-8")
    cmd = [sys.executable, str(tmp_path / "driver.py"), args]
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
