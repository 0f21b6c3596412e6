"""The trained adapter is a registered MLflow model version, tagged with its training record and evaluation
points; the same weights never make a second version."""
from __future__ import annotations

import mlflow
import pytest
import torch
from mlflow.tracking import MlflowClient
from safetensors.torch import save_file

from voiceplan.tracking.registry import find_version, register_adapter, registered_name, tag_evaluation, weights_digest


@pytest.fixture
def store(tmp_path, monkeypatch):
    uri = f"sqlite:///{tmp_path / 'mlflow.db'}"
    monkeypatch.setenv("MLFLOW_TRACKING_URI", uri)
    mlflow.set_tracking_uri(uri)
    mlflow.set_experiment("voiceplan/train")
    return MlflowClient(uri)


def adapter(folder, value: float):
    folder.mkdir(parents=True, exist_ok=True)
    save_file({"w": torch.full((2, 2), value)}, str(folder / "adapter_model.safetensors"))
    (folder / "adapter_config.json").write_text("{}")
    return folder


def test_an_adapter_is_registered_once_with_its_record(tmp_path, store):
    name = registered_name("smollm2-135m")
    record = {"steps": 300, "best_step": 200, "best_dev_action_success": 0.41, "best_dev_sr": 0.43,
              "compute_dtype": "bfloat16", "curve": [{"step": 100}]}
    first = adapter(tmp_path / "a", 1.0)
    with mlflow.start_run():
        version = register_adapter(first, record, name=name)
    with mlflow.start_run():
        assert register_adapter(first, record, name=name) == version        # same weights: same version
    found = find_version(store, name, weights_digest(first))
    assert found.tags["steps"] == "300" and found.tags["best_dev_sr"] == "0.43" and "curve" not in found.tags
    assert store.list_artifacts(found.run_id, "adapter")                      # the files travel with the run
    with mlflow.start_run():
        assert register_adapter(adapter(tmp_path / "b", 2.0), record, name=name) != version
    assert len(store.search_model_versions(f"name = '{name}'")) == 2


def test_evaluation_points_tag_the_version_of_those_weights(tmp_path, store):
    name = registered_name("m")
    weights = adapter(tmp_path / "a", 1.0)
    assert tag_evaluation(name, weights, {"x-clean": {"sr": 0.5}}) is None   # not registered: nothing to tag
    with mlflow.start_run():
        version = register_adapter(weights, {"steps": 1}, name=name)
    assert tag_evaluation(name, weights, {"gpsr2024_seen-clean": {"sr": 0.7, "n": 200, "sr_or_empty": None}}) == version
    tags = store.get_model_version(name, version).tags
    assert tags["eval.gpsr2024_seen-clean.sr"] == "0.7" and tags["eval.gpsr2024_seen-clean.n"] == "200"
    assert "eval.gpsr2024_seen-clean.sr_or_empty" not in tags


def test_registering_needs_a_run(tmp_path, store):
    with pytest.raises(RuntimeError, match="active MLflow run"):
        register_adapter(adapter(tmp_path / "a", 3.0), {}, name="x")


def test_a_fresh_clone_registers_the_shipped_adapter_with_its_evaluation(tmp_path, store):
    """make repro's last step: the committed adapter, evaluated but not trained here, becomes a model version
    tagged with the trained default adaptation's points; a second pass adds no version."""
    import json

    import yaml

    from voiceplan.tracking.backfill import register_shipped_adapter

    (tmp_path / "params.yaml").write_text(yaml.safe_dump({
        "train": {"out_dir": "models/m-lora"}, "model": {"name": "m"}, "adaptation": {"name": "lora_gcd"},
        "eval": {"out_dir": "reports/metrics/eval"}}))
    weights = adapter(tmp_path / "models/m-lora", 5.0)
    (weights / "training.json").write_text(json.dumps({"steps": 700, "best_dev_sr": 0.6}))
    points = tmp_path / "reports/metrics/eval/llm-lora_gcd"
    points.mkdir(parents=True)
    (points / "gpsr2024_seen-clean.json").write_text(json.dumps({"sr": 0.71, "n": 200, "split": "gpsr2024_seen"}))
    uri = f"sqlite:///{tmp_path / 'mlflow.db'}"
    version = register_shipped_adapter(tmp_path, uri)
    assert register_shipped_adapter(tmp_path, uri) == version
    name = registered_name("m")
    assert len(store.search_model_versions(f"name = '{name}'")) == 1
    tags = store.get_model_version(name, version).tags
    assert tags["steps"] == "700" and tags["registered_by"] == "backfill"
    assert tags["eval.gpsr2024_seen-clean.sr"] == "0.71" and tags["eval.gpsr2024_seen-clean.n"] == "200"
