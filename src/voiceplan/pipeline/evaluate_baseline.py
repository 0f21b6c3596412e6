"""Stage `evaluate_baseline`: the rule-based planner on every split, on every simulated WER level, and on
the spoken sample (real synthesis + recognition)."""
from __future__ import annotations

from pathlib import Path
from typing import Any

from omegaconf import DictConfig

from voiceplan.evaluation import evaluate_planner
from voiceplan.io import write_json
from voiceplan.datasets.splits import dataset_path, load_examples, noisy_path, split_arena
from voiceplan.planners import Planner, get_planner
from voiceplan.reporting.curves import wer_curves
from voiceplan.reporting.tables import markdown_table, write_markdown
from voiceplan.tracking import tracked_run

REPORTED = ("n", "sr", "gc", "ec", "empty", "sr_or_empty", "action_success", "invalid")


def _summary(metrics: dict[str, Any]) -> dict[str, Any]:
    overall = metrics["overall"]
    return {k: overall[k] for k in REPORTED if k in overall}


def run(cfg: DictConfig) -> dict[str, Any]:
    reports = Path(cfg.paths.reports)
    clean: dict[str, Any] = {}
    sweep: dict[str, Any] = {}
    rows: list[dict[str, Any]] = []
    params = {"planner": "rule", "eval.splits": list(cfg.eval.splits), "noise.wer_levels": list(cfg.noise.wer_levels),
              "noise.eval_splits": list(cfg.noise.eval_splits)}
    planners: dict[str, Planner] = {}

    def planner_for(split: str) -> Planner:
        # one planner per split: its arena is loaded and its lexicon cache warmed once
        if split not in planners:
            planners[split] = get_planner("rule", split_arena(cfg, split))
        return planners[split]

    with tracked_run("evaluate_baseline", params, cfg) as run_log:
        for split in cfg.eval.splits:
            planner = planner_for(split)
            _, metrics = evaluate_planner(planner, load_examples(dataset_path(cfg, split)), desc=f"rule {split}")
            clean[split] = {**_summary(metrics), "by_task_type": metrics.get("by_task_type", {})}
        for split in cfg.noise.eval_splits:
            planner = planner_for(split)
            sweep[split] = {}
            for level in cfg.noise.wer_levels:
                examples = load_examples(noisy_path(cfg, split, float(level)))
                _, metrics = evaluate_planner(planner, examples, desc=f"rule {split} WER {float(level):.1f}")
                sweep[split][f"{float(level):.1f}"] = _summary(metrics)
                rows.append({"split": split, "wer": float(level), **_summary(metrics)})
        spoken: dict[str, Any] = {}
        for split in cfg.noise.spoken.splits:
            planner = planner_for(split)
            examples = load_examples(Path(cfg.noise.spoken.out_dir) / f"{split}.jsonl")
            _, metrics = evaluate_planner(planner, examples, desc=f"rule {split} spoken")
            spoken[split] = _summary(metrics)
        write_json(reports / "metrics" / "baseline_spoken.json", spoken)
        run_log.metrics_from(spoken, "spoken.")
        write_json(reports / "metrics" / "baseline.json", {s: {k: v for k, v in m.items() if k != "by_task_type"}
                                                           for s, m in clean.items()})
        write_json(reports / "metrics" / "baseline_wer.json", sweep)
        write_json(reports / "plots" / "baseline_wer.json", rows)
        write_json(reports / "tables" / "baseline_by_task_type.json", {s: m["by_task_type"] for s, m in clean.items()})
        columns = [c for c in REPORTED if c != "invalid"]
        write_markdown(reports / "tables" / "baseline.md", "Rule-based baseline", [
            ("Clean commands", markdown_table(clean, columns)),
            *((f"{split} under simulated ASR errors", markdown_table(levels, columns, first="WER"))
              for split, levels in sweep.items()),
            ("Spoken sample (espeak-ng + Whisper)", markdown_table(spoken, columns)),
            *((f"{split} by task type", markdown_table(m["by_task_type"], columns, first="task type"))
              for split, m in clean.items() if not split.startswith("alfred")),
        ])
        figure = wer_curves(rows, reports / "figures" / "baseline_wer.png",
                            title="Rule-based baseline under simulated ASR errors",
                            note="At WER 1.0 every transcript is garbled and the expected plan is empty: "
                                 "SR there counts correct refusals.")
        run_log.metrics_from({s: {k: v for k, v in m.items() if k != "by_task_type"} for s, m in clean.items()})
        run_log.metrics_from(sweep, "wer.")
        run_log.artifact(figure)
    return {"clean": clean, "sweep": sweep, "spoken": spoken}
