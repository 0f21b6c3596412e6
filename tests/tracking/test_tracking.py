"""voiceplan.tracking against a temporary sqlite store: one MLflow run per stage run, params flattened,
metrics sent in one batch, tags naming the code and the profile, artifacts beside the store."""
from __future__ import annotations

from pathlib import Path

import pytest

from voiceplan.tracking.mlflow_run import RunLog, flatten, tracked_run, tracking_uri


def test_flatten_dots_nested_keys() -> None:
    assert flatten({"a": {"b": 1, "c": {"d": [1, 2]}}, "e": "x"}) == {"a.b": 1, "a.c.d": [1, 2], "e": "x"}
    assert flatten({"a": 1}, "p.") == {"p.a": 1}


def test_run_log_keeps_numbers_only() -> None:
    log = RunLog()
    log.metrics_from({"seen": {"sr": 0.5, "n": 3, "ok": True, "why": "x"}, "a/b": 1}, "wer.")
    assert log.metrics == {"wer.seen.sr": 0.5, "wer.seen.n": 3.0, "wer.a_b": 1.0}


def test_tracking_uri_precedence(monkeypatch: pytest.MonkeyPatch, tmp_path: Path) -> None:
    monkeypatch.setenv("MLFLOW_TRACKING_URI", "sqlite:///env.db")
    assert tracking_uri("sqlite:///given.db") == "sqlite:///given.db"
    assert tracking_uri(None) == "sqlite:///env.db"
    monkeypatch.delenv("MLFLOW_TRACKING_URI")
    monkeypatch.setenv("DVC_ROOT", str(tmp_path))  # a queued experiment logs to the parent repository
    assert tracking_uri(None) == f"sqlite:///{tmp_path.resolve() / 'mlflow.db'}"


def test_tracked_run_logs_to_a_sqlite_store(monkeypatch: pytest.MonkeyPatch, tmp_path: Path) -> None:
    import mlflow

    monkeypatch.setenv("DVC_ROOT", str(tmp_path))  # artifacts land beside this store, not in the checkout
    uri = f"sqlite:///{tmp_path / 'mlflow.db'}"
    cfg = {"tracking": {"uri": uri, "experiment_prefix": "test"}, "profile": {"name": "smoke"}}
    artifact = tmp_path / "out.json"
    artifact.write_text("{}\n", encoding="utf-8")
    with tracked_run("some_stage", {"seed": 0, "noise": {"wer_levels": [0.1, 0.2]}}, cfg) as log:
        log.metric("n", 3)
        log.metrics_from({"seen": {"sr": 0.5}})
        log.artifact(artifact)
    client = mlflow.MlflowClient(tracking_uri=uri)
    experiment = client.get_experiment_by_name("test/some_stage")
    assert experiment is not None and experiment.artifact_location == (tmp_path / "mlartifacts").as_uri()
    (run,) = client.search_runs([experiment.experiment_id])
    assert run.data.params == {"seed": "0", "noise.wer_levels": "[0.1, 0.2]"}
    assert run.data.metrics == {"n": 3.0, "seen.sr": 0.5}
    assert run.data.tags["stage"] == "some_stage" and run.data.tags["profile"] == "smoke"
    assert run.data.tags["git_revision"] and run.info.status == "FINISHED"
    assert [a.path for a in client.list_artifacts(run.info.run_id)] == ["out.json"]


def test_a_failing_stage_marks_its_run_failed(monkeypatch: pytest.MonkeyPatch, tmp_path: Path) -> None:
    import mlflow

    monkeypatch.setenv("DVC_ROOT", str(tmp_path))
    uri = f"sqlite:///{tmp_path / 'mlflow.db'}"
    with pytest.raises(RuntimeError), tracked_run("broken", {}, {"tracking": {"uri": uri}}):
        raise RuntimeError("stage failed")
    client = mlflow.MlflowClient(tracking_uri=uri)
    (run,) = client.search_runs([client.get_experiment_by_name("voiceplan/broken").experiment_id])
    assert run.info.status == "FAILED"
