"""Stage `report`: from the evaluation points, the paper's Fig. 3-5, their `dvc plots` data and
reports/results.md (ours beside the paper's), the baseline's tables and WER figure, and the operator table.
Nothing is planned or typed here: numbers come from the points' files."""
from __future__ import annotations

from pathlib import Path
from typing import Any

from omegaconf import DictConfig

from voiceplan.io import write_json
from voiceplan.reporting.measured import Measured
from voiceplan.reporting.paper import TARGETS, comparisons, load_paper, targets
from voiceplan.reporting.paper_figures import ablation, generalization, wer_sweep
from voiceplan.reporting.planner_tables import write_operator_table, write_planner_report
from voiceplan.reporting.results import write_results
from voiceplan.tracking.mlflow_run import tracked_run


def build(cfg: DictConfig) -> dict[str, Any]:
    """Figures, plot data, tables and results.md under cfg.paths.reports; returns the comparisons."""
    reports = Path(cfg.paths.reports)
    spec = cfg.report
    measured = Measured.load(reports / "metrics", cfg.eval.out_dir, trained=str(cfg.adaptation.name))
    model, profile = str(cfg.model.name), str(cfg.profile.name)
    figures_dir, plots_dir = reports / "figures", reports / "plots"
    drawn = {
        "fig3": generalization(measured, [list(g) for g in spec.generalization], figures_dir / "fig3_generalization.png",
                               model, profile),
        "fig4": wer_sweep(measured, list(cfg.noise.eval_splits), figures_dir / "fig4_wer.png",
                          str(cfg.adaptation.name), model, profile),
        "fig5": ablation(measured, list(spec.adaptations), list(cfg.noise.eval_splits),
                         figures_dir / "fig5_ablation.png", model, profile),
    }
    names = {"fig3": "fig3_generalization", "fig4": "fig4_wer", "fig5": "fig5_ablation"}
    for key, (_, rows) in drawn.items():
        write_json(plots_dir / f"{names[key]}.json", rows)
    baseline = spec.baseline
    baseline_figure = write_planner_report(
        measured, str(baseline.planner), str(baseline.adaptation), clean_splits=list(cfg.eval.splits),
        wer_splits=list(cfg.noise.eval_splits), spoken_splits=list(cfg.noise.spoken.splits), reports=reports,
        stem=str(baseline.stem), title=str(baseline.title))
    write_operator_table(measured, list(cfg.eval.operator_splits), reports / "tables" / "operator.md")
    paper = load_paper()
    compared = comparisons(measured, paper)
    bar = load_paper(TARGETS)
    ours_against_targets = targets(measured, bar)
    # ours beside the paper's as a metrics file (`dvc metrics show`, MLflow backfill); None: not produced yet
    write_json(reports / "metrics" / "paper_comparison.json",
               {c.name: {"paper": c.paper, "ours": c.ours, "n": sum(c.n),
                         "ci95": [round(c.interval.low, 4), round(c.interval.high, 4)] if c.interval else None,
                         "verdict": c.verdict} for c in compared}
               | {"targets": {c.name: {"target": c.paper, "ours": c.ours, "n": sum(c.n), "status": c.verdict}
                              for c in ours_against_targets}})
    results = write_results(reports / "results.md", compared, measured, {k: rows for k, (_, rows) in drawn.items()},
                            model=model, profile=profile, paper_model=paper["model"],
                            figure_paths={k: png for k, (png, _) in drawn.items()},
                            clean_splits=list(cfg.eval.splits), operator_splits=list(cfg.eval.operator_splits),
                            targets=ours_against_targets, targets_source=bar["source"])
    return {"comparisons": compared, "figures": [*(png for png, _ in drawn.values()), baseline_figure],
            "results": results}


def run(cfg: DictConfig) -> dict[str, Any]:
    from mlflow.tracking import MlflowClient

    from voiceplan.tracking.sweep import dvc_sweep_parent

    with tracked_run("report", {"model": cfg.model.name, "profile": cfg.profile.name}, cfg) as run_log:
        built = build(cfg)
        run_log.metrics_from({c.name: c.ours for c in built["comparisons"] if c.ours is not None}, "ours.")
        for path in [*built["figures"], built["results"]]:
            run_log.artifact(path)
    # the figures also go to this revision's evaluation sweep, beside the points they draw
    parent = dvc_sweep_parent("evaluate", cfg)
    for path in built["figures"]:
        MlflowClient().log_artifact(parent, str(path), artifact_path="figures")
    return {c.name: c.ours for c in built["comparisons"]}
