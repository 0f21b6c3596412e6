"""An unfinished run packed small (bf16 LoRA weights, no AdamW moments) resumes in another work dir, as on a
fresh clone: same step count, curve and early-stopping state; a pack of another run is ignored."""
from __future__ import annotations

import json
import shutil

import pytest
import torch
from safetensors.torch import load_file

from tests.training.test_sft import Scripted, records  # noqa: F401  (records: a fixture)
from voiceplan.training.callback import STATE_FILE
from voiceplan.training.fingerprint import Stamp, open_work_dir
from voiceplan.training.resume_pack import main, pack, unpack
from voiceplan.training.sft import TrainSpec, train_adapter


def test_a_pack_resumes_on_another_machine(tiny, records, tmp_path):  # noqa: F811
    spec = TrainSpec(max_steps=8, eval_every=4, patience=5, grad_accum=1, learning_rate=1e-3)
    run_a, run_b = Stamp.current({"run": "a"}), Stamp.current({"run": "b"})
    first = open_work_dir(tmp_path / "first", run_a)
    train_adapter(tiny, records, spec, work_dir=first, evaluate=Scripted([0.5, 0.25]), seed=0)
    shutil.rmtree(first / "checkpoint-8")          # as if the sitting ended after the first evaluation
    packed = pack(first, tmp_path / "resume" / "first")
    assert packed is not None and packed.name == "checkpoint-4"
    assert not (packed / "optimizer.pt").exists() and (packed / STATE_FILE).is_file()
    weights = load_file(packed / "adapter_model.safetensors")
    assert weights and all(t.dtype == torch.bfloat16 for t in weights.values())
    assert json.loads((packed.parent / "best.json").read_text())["step"] == 4

    assert unpack(packed.parent, open_work_dir(tmp_path / "other", run_b), run_b) is None  # another run
    fresh = open_work_dir(tmp_path / "fresh", run_a)
    assert unpack(packed.parent, fresh, run_a) == fresh / "checkpoint-4"
    assert unpack(packed.parent, fresh, run_a) is None     # it has a checkpoint of its own now
    out = train_adapter(tiny, records, spec, work_dir=fresh, evaluate=Scripted([0.25]), seed=0)
    assert out.resumed_from == 4 and out.steps == 8
    assert [entry["step"] for entry in out.curve] == [4, 8]  # the first sitting's evaluation survived
    assert out.best_step == 4 and (fresh / "best" / "adapter_model.safetensors").is_file()


def test_the_command_says_when_there_is_nothing_to_pack(tmp_path, capsys):
    assert main([str(tmp_path / "none")]) == 2
    assert "no complete checkpoint" in capsys.readouterr().err


def test_a_pack_resumes_the_schedule_where_it_was(tiny, records, tmp_path):  # noqa: F811
    """transformers restores the learning-rate schedule only beside the AdamW moments, which a pack leaves out:
    it used to restart the schedule at step 0. Now the pack's resume follows the uninterrupted run's linear
    decay, after repeating the run's warm-up for the fresh moments."""
    spec = TrainSpec(max_steps=8, eval_every=4, patience=5, grad_accum=1, learning_rate=1e-3,
                     lr_scheduler="linear", warmup_steps=2)
    stamp = Stamp.current({"run": "schedule"})
    whole = open_work_dir(tmp_path / "whole", stamp)
    uninterrupted = train_adapter(tiny, records, spec, work_dir=whole, evaluate=Scripted([0.5, 0.25]), seed=0)
    rate = {entry["step"]: entry["learning_rate"] for entry in uninterrupted.losses}
    shutil.rmtree(whole / "checkpoint-8")
    packed = pack(whole, tmp_path / "resume" / "whole")
    fresh = open_work_dir(tmp_path / "fresh", stamp)
    assert unpack(packed.parent, fresh, stamp) == fresh / "checkpoint-4"
    resumed = train_adapter(tiny, records, spec, work_dir=fresh, evaluate=Scripted([0.25]), seed=0)
    again = {entry["step"]: entry["learning_rate"] for entry in resumed.losses if entry["step"] > 4}
    assert sorted(again) == [5, 6, 7, 8]
    assert again[5] < again[6] <= rate[6] and again[5] < rate[5]          # the warm-up, repeated
    assert again[7] == pytest.approx(rate[7]) and again[8] == pytest.approx(rate[8])   # then the run's decay
    assert rate[8] < rate[7] < rate[5]
