"""Stage `evaluate_operator`: each planner in `eval.operator_planners` on the held-out operator splits.

reports/metrics/operator.json is {planner: {split: {n, sr, gc, ec, empty, sr_or_empty, action_success,
by_task_type: {...}, by_source: {...}}}}: the rule parser on every command, the LLM planner (the trained default:
model, adapter, GCD) on a seeded sample per split (`eval.operator_llm_sample`), the same commands each run.
"""
from __future__ import annotations

from pathlib import Path
from typing import Any

from omegaconf import DictConfig

from voiceplan.datasets.example import Example
from voiceplan.evaluation import REPORTED, evaluate_planner
from voiceplan.io import write_json
from voiceplan.datasets.splits import dataset_path, load_examples, sample_examples, split_arena
from voiceplan.pipeline.evaluate import build_planner
from voiceplan.pipeline.llm_planning import load_trained
from voiceplan.planners import get_planner
from voiceplan.reporting.tables import markdown_table, write_markdown
from voiceplan.runner.stage import StageError
from voiceplan.tracking import tracked_run


def _summary(metrics: dict[str, Any]) -> dict[str, Any]:
    return {k: metrics[k] for k in REPORTED if k in metrics}


def _family_task_types(examples: list[Example]) -> list[Example]:
    """Task types named `family/task`, so EGPSR's and GPSR-2024's `count_objects` are reported apart (the
    planner never sees the task type)."""
    return [e.model_copy(update={"task_type": f"{e.source}/{e.task_type}"}) for e in examples]


def run(cfg: DictConfig) -> dict[str, Any]:
    try:
        return _run(cfg)
    except FileNotFoundError as exc:
        raise StageError(f"{exc} (run the stages that make it first: dvc repro evaluate_operator)") from None


def _run(cfg: DictConfig) -> dict[str, Any]:
    reports = Path(cfg.paths.reports)
    splits, planners = list(cfg.eval.operator_splits), list(cfg.eval.operator_planners)
    results: dict[str, Any] = {}
    with tracked_run("evaluate_operator", {"eval.operator_splits": splits, "eval.operator_planners": planners},
                     cfg) as run_log:
        for name in planners:
            results[name] = {}
            loaded = load_trained(cfg, cfg.adaptation) if name != "rule" else None   # once, not per split
            for split in splits:
                examples = load_examples(dataset_path(cfg, split))
                if name == "rule":
                    planner = get_planner(name, split_arena(cfg, split))
                else:   # the trained default (model + adaptation), built as every LLM stage builds it
                    planner = build_planner(cfg, split, cfg.adaptation, planner_name=name, loaded=loaded)
                    examples = sample_examples(examples, cfg.eval.get("operator_llm_sample"), int(cfg.seed), split)
                _, metrics = evaluate_planner(planner, _family_task_types(examples), desc=f"{name} {split}")
                results[name][split] = {
                    **_summary(metrics["overall"]),
                    "by_task_type": {t: _summary(m) for t, m in metrics["by_task_type"].items()},
                    "by_source": {s: _summary(m) for s, m in metrics["by_source"].items()},
                }
            run_log.metrics_from({s: {k: v for k, v in m.items() if not k.startswith("by_")}
                                  for s, m in results[name].items()}, f"{name}.")
        write_json(reports / "metrics" / "operator.json", results)
        columns = [c for c in REPORTED if c != "invalid"]
        write_markdown(reports / "tables" / "operator.md", "Planners on the held-out operator commands", [
            *((f"{name}", markdown_table({s: {k: v for k, v in m.items() if not k.startswith("by_")}
                                          for s, m in by_split.items()}, columns))
              for name, by_split in results.items()),
            *((f"{name}, {split} by task type", markdown_table(m["by_task_type"], columns, first="task type"))
              for name, by_split in results.items() for split, m in by_split.items()),
        ])
    return results
