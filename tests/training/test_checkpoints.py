"""Where resumable state lives: atomic publishing of the kept adapter, complete checkpoints; and stage train
with an adaptation that has nothing to train (the run's stamp: test_fingerprint.py)."""
from __future__ import annotations

import json

import pytest

from voiceplan.training.callback import STATE_FILE
from voiceplan.training.checkpoints import last_checkpoint, publish_dir


def test_publish_dir_swaps_whole_directories(tmp_path):
    target = tmp_path / "best"
    publish_dir(target, lambda d: (d / "a.txt").write_text("one"))
    publish_dir(target, lambda d: (d / "a.txt").write_text("two"))
    assert target.is_symlink() and (target / "a.txt").read_text() == "two"
    with pytest.raises(RuntimeError):
        publish_dir(target, lambda d: (_ for _ in ()).throw(RuntimeError("killed mid-write")))
    assert (target / "a.txt").read_text() == "two"                 # a failed write leaves the previous one
    assert sorted(p.name for p in tmp_path.iterdir()) == ["best", "best.2"]


def test_only_complete_checkpoints_count(tmp_path):
    for step, complete in ((2, True), (4, True), (6, False)):
        ckpt = tmp_path / f"checkpoint-{step}"
        ckpt.mkdir()
        (ckpt / "trainer_state.json").write_text("{}")
        if complete:
            (ckpt / STATE_FILE).write_text("{}")
    assert last_checkpoint(tmp_path, STATE_FILE).name == "checkpoint-4"   # 6 was cut off mid-save
    assert last_checkpoint(tmp_path / "none", STATE_FILE) is None


def test_stage_train_without_lora_trains_nothing_and_says_so(tmp_path, root, monkeypatch):
    from hydra import compose, initialize_config_dir
    from hydra.core.global_hydra import GlobalHydra

    from voiceplan.pipeline import train

    monkeypatch.setenv("MLFLOW_TRACKING_URI", f"sqlite:///{tmp_path / 'mlflow.db'}")
    GlobalHydra.instance().clear()
    with initialize_config_dir(config_dir=str(root / "conf"), version_base=None):
        cfg = compose("config", overrides=["profile=smoke", "adaptation=gcd", f"paths.reports={tmp_path}/reports",
                                           f"train.out_dir={tmp_path}/models/x-lora"])
    GlobalHydra.instance().clear()
    summary = train.run(cfg)
    assert summary["trained"] is False and "gcd" in summary["reason"]
    record = json.loads((tmp_path / "models/x-lora/training.json").read_text())
    assert record["trained"] is False and record["curve"] == []
    assert not (tmp_path / "models/x-lora/adapter_config.json").exists()
    assert (tmp_path / "reports/figures/train_curve.png").stat().st_size > 0
