"""Stage `evaluate`: one evaluation point (planner, adaptation, split, clean / WER level / spoken) planned and
scored; the only stage that plans and scores.

dvc.yaml runs it as matrices (the rule baseline's and the LLM's clean splits, operator splits, WER sweep and
spoken sample; `dvc repro` reruns only the points whose inputs changed); Hydra multirun and queued `dvc exp`
grids sweep the same knobs. Each point writes one metrics file, whose fields say which point it is (planner,
adaptation, split, `wer`, sample size: readers never parse the file name), and one plan file, and is a run of
the MLflow experiment `voiceplan/evaluation`, nested under its sweep's parent run (the Hydra multirun's, else
one per git revision and DVC experiment).
"""
from __future__ import annotations

from pathlib import Path
from typing import Any

from omegaconf import DictConfig, OmegaConf

from voiceplan.config import conf_group
from voiceplan.datasets.example import Example
from voiceplan.datasets.splits import load_examples, sample_examples, split_arena
from voiceplan.evaluation.points import EvalPoint
from voiceplan.evaluation.run import evaluate_planner
from voiceplan.io import write_json, write_jsonl
from voiceplan.planners.base import Planner, describe, model_name
from voiceplan.planners.registry import PlannerEntry, get_planner, planner_entry
from voiceplan.reporting.reported import REPORTED, summary
from voiceplan.runner.stage import StageError
from voiceplan.tracking.mlflow_run import EVALUATION, tracked_run
from voiceplan.tracking.mlflow_run import POINT_PARAMS, provenance
from voiceplan.tracking.sweep import dvc_sweep_parent


def adaptation_config(cfg: DictConfig) -> DictConfig:
    """The adaptation named by `eval.adaptation`: the composed group when it matches, else its conf file
    (so a dvc.yaml matrix, which can only override values in params.yaml, can choose it by name)."""
    name = str(cfg.eval.adaptation)
    if "adaptation" in cfg and cfg.adaptation.name == name:
        return cfg.adaptation
    try:
        return OmegaConf.create(conf_group("adaptation", name))
    except ValueError as exc:
        raise StageError(str(exc)) from None


def build_planner(cfg: DictConfig, split: str, adaptation: DictConfig) -> Planner:
    """The point's planner, from the registry by `eval.planner`, for the split's arena; a planner with an
    adaptation (the LLM) plans with the point's (on the trained model for a LoRA one)."""
    point_cfg = OmegaConf.merge(cfg, {"adaptation": adaptation})
    try:
        return get_planner(str(cfg.eval.planner), split_arena(cfg, split), cfg=point_cfg)
    except ValueError as exc:   # an unknown planner, no training file for the retriever, bad settings
        raise StageError(str(exc)) from None
    except FileNotFoundError as exc:
        raise StageError(str(exc)) from None


def _family_task_types(examples: list[Example]) -> list[Example]:
    """Task types named `family/task`, so EGPSR's and GPSR-2024's `count_objects` in one operator split are
    reported apart (the planner never sees the task type)."""
    return [e.model_copy(update={"task_type": f"{e.source}/{e.task_type}"}) for e in examples]


def _point(cfg: DictConfig) -> EvalPoint:
    spoken = bool(cfg.eval.get("spoken", False))
    wer = None if cfg.eval.wer is None or spoken else float(cfg.eval.wer)
    try:
        return EvalPoint(str(cfg.eval.split), wer, spoken=spoken)
    except ValueError as exc:  # a WER outside [0, 1]
        raise StageError(str(exc)) from None


def _examples(cfg: DictConfig, point: EvalPoint, entry: PlannerEntry) -> list[Example]:
    """The point's dataset; a planner with an adaptation (the LLM) plans a seeded sample of it
    (`EvalPoint.llm_sample`), the others all."""
    try:
        path = point.path(cfg)
    except ValueError as exc:  # an unknown split
        raise StageError(str(exc)) from None
    if not Path(path).exists():
        raise StageError(f"no dataset {path} (stages generate_commands / convert_alfred / make_operator / "
                         "inject_noise / spoken make it)")
    examples = load_examples(path)
    if entry.adapted:
        examples = sample_examples(examples, point.llm_sample(cfg), int(cfg.seed), point.split)
    if point.split in cfg.eval.family_task_types:
        examples = _family_task_types(examples)
    return examples


def run(cfg: DictConfig) -> dict[str, Any]:
    planner_name = str(cfg.eval.planner)
    try:
        entry = planner_entry(planner_name)
    except ValueError as exc:
        raise StageError(str(exc)) from None
    adaptation = adaptation_config(cfg) if entry.adapted else OmegaConf.create({"name": "none"})
    point = _point(cfg)
    examples = _examples(cfg, point, entry)
    name = point.name(planner_name, str(adaptation.name))
    planner = build_planner(cfg, point.split, adaptation)
    values = (model_name(planner), planner_name, str(adaptation.name), point.level,
              point.split, len(examples))
    identity = dict(zip(POINT_PARAMS, values))
    with tracked_run("evaluate", {**identity, **provenance()}, cfg, run_name=name, experiment=EVALUATION,
                     parent_run_id=dvc_sweep_parent("evaluate", cfg)) as run_log:
        records, metrics = evaluate_planner(planner, examples, desc=f"{planner_name} {name}")
        result = {**identity, **summary(metrics["overall"]), "by_task_type": metrics.get("by_task_type", {}),
                  "by_source": metrics.get("by_source", {}), **describe(planner)}
        metrics_file = Path(cfg.eval.out_dir) / f"{name}.json"
        plans_file = Path(cfg.eval.plans_dir) / f"{name}.jsonl"
        write_json(metrics_file, result)
        write_jsonl(plans_file, records)
        run_log.metrics_from({k: v for k, v in result.items() if k in REPORTED})
        run_log.metrics_from(result["by_task_type"], "by_task_type.")
        run_log.artifact(metrics_file)
        run_log.artifact(plans_file)
    return result
