"""Two stages that start together (`make repro` runs the LLM's points two at a time, voiceplan.runner.parallel)
share one experiment and one sweep parent, whoever of them made it first."""
from __future__ import annotations

from pathlib import Path

import pytest


@pytest.fixture()
def store(monkeypatch: pytest.MonkeyPatch, tmp_path: Path) -> str:
    monkeypatch.setenv("DVC_ROOT", str(tmp_path))   # artifacts beside this store, not in the checkout
    uri = f"sqlite:///{tmp_path / 'mlflow.db'}"
    monkeypatch.setenv("MLFLOW_TRACKING_URI", uri)
    return uri


def test_an_experiment_made_by_the_other_stage_meanwhile_is_used(store: str, monkeypatch: pytest.MonkeyPatch) -> None:
    import mlflow

    from voiceplan.tracking.mlflow_run import use_experiment

    mlflow.set_tracking_uri(store)
    theirs = mlflow.create_experiment("voiceplan/evaluation")
    looked = mlflow.get_experiment_by_name
    calls = []

    def stale_look(name: str):   # our first look happened before the other stage created it
        calls.append(name)
        return None if len(calls) == 1 else looked(name)

    monkeypatch.setattr(mlflow, "get_experiment_by_name", stale_look)
    assert use_experiment("voiceplan/evaluation", store) == theirs


def test_two_parents_made_at_once_become_the_oldest(store: str, monkeypatch: pytest.MonkeyPatch) -> None:
    from mlflow.tracking import MlflowClient

    from voiceplan.tracking import sweep

    monkeypatch.delenv(sweep.SWEEP_ENV, raising=False)
    first = sweep.dvc_sweep_parent("evaluate_llm_wer")
    assert sweep.dvc_sweep_parent("evaluate_llm_wer") == first        # found, not made again

    # the other stage's search found nothing either, so it made its own after ours: it must end on ours
    real_search = MlflowClient.search_runs
    searches = []

    def first_search_finds_nothing(self, *args, **kwargs):
        searches.append(args)
        return [] if len(searches) == 1 else real_search(self, *args, **kwargs)

    monkeypatch.setattr(MlflowClient, "search_runs", first_search_finds_nothing)
    assert sweep.dvc_sweep_parent("evaluate_llm_wer") == first
    monkeypatch.setattr(MlflowClient, "search_runs", real_search)
    client = MlflowClient()
    exp = client.get_experiment_by_name("voiceplan/evaluation")
    live = client.search_runs([exp.experiment_id], "tags.sweep = 'dvc'")
    assert [r.info.run_id for r in live] == [first]                  # the duplicate is deleted
