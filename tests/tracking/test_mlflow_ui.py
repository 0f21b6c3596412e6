"""The MLflow UI in a real headless browser (Debian's chromium driven by playwright) shows our runs.

Bounded: the server gets 40 s to answer and each page 15 s to show what is expected (about 20 s in all
on an idle 2-core machine; slower when the machine is shared).
"""
import pytest

from voiceplan.tracking.screenshot import find_browser

BROWSER = find_browser()
pytestmark = pytest.mark.skipif(BROWSER is None,
                                reason="no chromium installed (make system-deps: apt-get install chromium)")


def test_ui_lists_our_experiments_and_a_runs_metrics(tmp_path, monkeypatch):
    pytest.importorskip("playwright.sync_api", reason="playwright not installed (pip install -e '.[dev]')")
    import mlflow

    from voiceplan.tracking.mlflow_run import EVALUATION, tracked_run
    from voiceplan.tracking.screenshot import browser_page, mlflow_server, show

    uri = f"sqlite:///{tmp_path / 'mlflow.db'}"
    monkeypatch.setenv("MLFLOW_TRACKING_URI", uri)
    cfg = {"tracking": {"uri": uri, "experiment_prefix": "voiceplan"}}
    for wer, sr in ((0.1, 0.825), (0.3, 0.11)):
        with tracked_run("evaluate", {"planner": "rule", "wer": wer, "split": "gpsr2024_seen"}, cfg,
                         run_name=f"rule-none/gpsr2024_seen-wer_{wer}", experiment=EVALUATION) as log:
            log.metric("sr", sr)
    with tracked_run("summarize_datasets", {"profile": "smoke"}, cfg) as log:
        log.metric("examples.gpsr2024_seen", 15)
    mlflow.set_tracking_uri(uri)
    exp = mlflow.get_experiment_by_name("voiceplan/evaluation")
    run = mlflow.search_runs([exp.experiment_id], "params.wer = '0.1'", output_format="list")[0]

    with mlflow_server(uri) as base, browser_page(BROWSER) as page:
        listing = show(page, f"{base}/#/experiments", ["voiceplan/evaluation", "voiceplan/summarize_datasets"])
        assert "voiceplan/evaluation" in listing
        show(page, f"{base}/#/experiments/{exp.experiment_id}/runs", ["rule-none/gpsr2024_seen-wer_0.1"])
        page.screenshot(path=str(tmp_path / "runs.png"))
        details = show(page, f"{base}/#/experiments/{exp.experiment_id}/runs/{run.info.run_id}", ["0.825"])
        assert "sr" in details and "0.825" in details
        page.screenshot(path=str(tmp_path / "run.png"))
    assert (tmp_path / "runs.png").stat().st_size > 10_000
