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

from voiceplan.datasets.example import Example
from voiceplan.datasets.splits import load_examples, sample_examples, split_arena
from voiceplan.evaluation.points import EvalPoint
from voiceplan.evaluation.run import evaluate_planner
from voiceplan.io import write_json, write_jsonl
from voiceplan.planners.base import Planner
from voiceplan.reporting.reported import REPORTED, summary
from voiceplan.runner.stage import StageError
from voiceplan.tracking.mlflow_run import EVALUATION, tracked_run
from voiceplan.tracking.mlflow_run import POINT_PARAMS, provenance
from voiceplan.tracking.sweep import dvc_sweep_parent


def adaptation_config(cfg: DictConfig) -> DictConfig:
    """The adaptation named by `eval.adaptation`: the composed group when it matches, else its conf file
    (so a dvc.yaml matrix, which can only override values in params.yaml, can choose it by name)."""
    from voiceplan.planners.llm import conf_group

    name = str(cfg.eval.adaptation)
    if "adaptation" in cfg and cfg.adaptation.name == name:
        return cfg.adaptation
    try:
        return OmegaConf.create(conf_group("adaptation", name))
    except ValueError as exc:
        raise StageError(str(exc)) from None


def build_planner(cfg: DictConfig, split: str, adaptation: DictConfig) -> Planner:
    """The rule parser has no adaptation; the LLM planner decodes with or without the grammar on the trained
    model (`load_trained`), built as every LLM planner is (pipeline.llm_planning)."""
    if cfg.eval.planner == "rule":
        from voiceplan.planners.rule.planner import RulePlanner

        return RulePlanner(split_arena(cfg, split))
    if cfg.eval.planner != "llm":
        raise StageError(f"eval.planner={cfg.eval.planner}: the evaluate stage plans with rule or llm")
    from voiceplan.pipeline.llm_planning import arena_key, llm_planner, load_trained

    point_cfg = OmegaConf.merge(cfg, {"adaptation": adaptation})
    return llm_planner(point_cfg, arena_key(cfg, split), load_trained(cfg, adaptation))


def _numerics(cfg: DictConfig) -> dict[str, Any]:
    """The number format an LLM point decoded in and why (CPU model, bf16 flags): points decoded in bf16 and
    in fp32 can differ by a command, so every point says which it was."""
    if cfg.eval.planner == "rule":
        return {}
    from voiceplan.llm.numerics import choose_dtype

    choice = choose_dtype(str(cfg.decoding.dtype))
    return {"compute_dtype": str(choice.dtype).removeprefix("torch."), "dtype_choice": choice.record(measured=False)}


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


def _examples(cfg: DictConfig, point: EvalPoint) -> list[Example]:
    """The point's dataset; an LLM plans a seeded sample of it (`EvalPoint.llm_sample`), the rule parser all."""
    try:
        path = point.path(cfg)
    except ValueError as exc:  # an unknown split
        raise StageError(str(exc)) from None
    if not Path(path).exists():
        raise StageError(f"no dataset {path} (stages generate_commands / convert_alfred / make_operator / "
                         "inject_noise / spoken make it)")
    examples = load_examples(path)
    if cfg.eval.planner != "rule":
        examples = sample_examples(examples, point.llm_sample(cfg), int(cfg.seed), point.split)
    if point.split in cfg.eval.family_task_types:
        examples = _family_task_types(examples)
    return examples


def run(cfg: DictConfig) -> dict[str, Any]:
    planner_name = str(cfg.eval.planner)
    adaptation = adaptation_config(cfg) if planner_name != "rule" else OmegaConf.create({"name": "none"})
    point = _point(cfg)
    examples = _examples(cfg, point)
    name = point.name(planner_name, str(adaptation.name))
    values = ("none" if planner_name == "rule" else str(cfg.model.name), planner_name, str(adaptation.name),
              point.level, point.split, len(examples))
    identity = dict(zip(POINT_PARAMS, values))
    planner = build_planner(cfg, point.split, adaptation)
    with tracked_run("evaluate", {**identity, **provenance()}, cfg, run_name=name, experiment=EVALUATION,
                     parent_run_id=dvc_sweep_parent("evaluate", cfg)) as run_log:
        records, metrics = evaluate_planner(planner, examples, desc=f"{planner_name} {name}")
        result = {**identity, **summary(metrics["overall"]), "by_task_type": metrics.get("by_task_type", {}),
                  "by_source": metrics.get("by_source", {}), **_numerics(cfg)}
        metrics_file = Path(cfg.eval.out_dir) / f"{name}.json"
        plans_file = Path(cfg.eval.plans_dir) / f"{name}.jsonl"
        write_json(metrics_file, result)
        write_jsonl(plans_file, records)
        run_log.metrics_from({k: v for k, v in result.items() if k in REPORTED})
        run_log.metrics_from(result["by_task_type"], "by_task_type.")
        run_log.artifact(metrics_file)
        run_log.artifact(plans_file)
    return result
