"""Stage `evaluate`: one evaluation point (planner, adaptation, WER level, split) planned and scored.

dvc.yaml runs it as a `matrix` over WER levels and splits (so `dvc repro` reruns only the points whose
inputs changed); Hydra multirun and queued `dvc exp` grids sweep the same knobs. Each point writes one
metrics file and one plan file, and is a run of the MLflow experiment `voiceplan/evaluation`, nested under
its sweep's parent run (the Hydra multirun's, else one per git revision and DVC experiment).
"""
from __future__ import annotations

from pathlib import Path
from typing import Any

from omegaconf import DictConfig, OmegaConf

from voiceplan.evaluation import EvalPoint, evaluate_planner
from voiceplan.io import write_json, write_jsonl
from voiceplan.datasets.splits import load_examples, sample_examples, split_arena
from voiceplan.runner.stage import StageError
from voiceplan.planners import Planner, get_planner
from voiceplan.tracking import EVALUATION, tracked_run
from voiceplan.tracking.mlflow_run import POINT_PARAMS, provenance
from voiceplan.tracking.sweep import dvc_sweep_parent

REPORTED = ("n", "sr", "gc", "ec", "empty", "sr_or_empty", "action_success", "invalid")


def point_name(planner: str, adaptation: str, split: str, wer: float | None, spoken: bool = False) -> str:
    """`<planner>-<adaptation>/<split>-wer_<level>` (or `-clean`, `-spoken`): the point's files and run name."""
    level = "spoken" if spoken else "clean" if wer is None else f"wer_{float(wer):.1f}"
    return f"{planner}-{adaptation}/{split}-{level}"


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


def build_planner(cfg: DictConfig, split: str, adaptation: DictConfig, planner_name: str | None = None,
                  loaded: Any = None) -> Planner:
    """The rule parser has no adaptation; the LLM planner decodes with or without the grammar on `loaded`
    (default: `load_trained`), built as every LLM stage builds it (pipeline.llm_planning). `planner_name`
    defaults to `eval.planner`."""
    if (planner_name or cfg.eval.planner) == "rule":
        return get_planner("rule", split_arena(cfg, split))
    from voiceplan.pipeline.llm_planning import arena_key, llm_planner, load_trained

    point_cfg = OmegaConf.merge(cfg, {"adaptation": adaptation})
    return llm_planner(point_cfg, arena_key(cfg, split), loaded if loaded is not None else load_trained(cfg, adaptation))


def _numerics(cfg: DictConfig, planner_name: str) -> dict[str, Any]:
    """The number format an LLM point decoded in and why (CPU model, bf16 flags, measured ratio): points
    decoded in bf16 and in fp32 can differ by a command, so every point says which it was."""
    if planner_name == "rule":
        return {}
    from voiceplan.llm.numerics import choose_dtype

    choice = choose_dtype(str(cfg.decoding.dtype))
    return {"compute_dtype": str(choice.dtype).removeprefix("torch."), "dtype_choice": choice.record(measured=False)}


def run(cfg: DictConfig) -> dict[str, Any]:
    planner_name, split = str(cfg.eval.planner), str(cfg.eval.split)
    spoken = bool(cfg.eval.get("spoken", False))
    wer = None if cfg.eval.wer is None or spoken else float(cfg.eval.wer)
    adaptation = adaptation_config(cfg) if planner_name != "rule" else OmegaConf.create({"name": "none"})
    try:
        path = EvalPoint(split, wer, spoken=spoken).path(cfg)
    except ValueError as exc:  # a WER outside [0, 1], an unknown split
        raise StageError(str(exc)) from None
    if not Path(path).exists():
        raise StageError(f"no dataset {path} (stages generate_commands / convert_alfred / inject_noise / spoken make it)")
    examples = load_examples(path)
    if planner_name != "rule" and not spoken:   # an LLM point plans a seeded sample (the profile's size), the
        # rule parser all; the spoken sample is a sample already (noise.spoken.sample_size)
        examples = sample_examples(examples, cfg.eval.get("llm_point_sample"), int(cfg.seed), split)
    name = point_name(planner_name, str(adaptation.name), split, wer, spoken)
    values = ("none" if planner_name == "rule" else str(cfg.model.name), planner_name, str(adaptation.name),
              "spoken" if spoken else "clean" if wer is None else wer, split, len(examples))
    point = dict(zip(POINT_PARAMS, values))
    planner = build_planner(cfg, split, adaptation)
    with tracked_run("evaluate", {**point, **provenance()}, cfg, run_name=name, experiment=EVALUATION,
                     parent_run_id=dvc_sweep_parent("evaluate", cfg)) as run_log:
        records, metrics = evaluate_planner(planner, examples, desc=f"{planner_name} {name}")
        overall = metrics["overall"]
        result = {**point, **{k: overall[k] for k in REPORTED if k in overall},
                  "by_task_type": metrics.get("by_task_type", {}), **_numerics(cfg, planner_name)}
        metrics_file = Path(cfg.eval.out_dir) / f"{name}.json"
        plans_file = Path(cfg.eval.plans_dir) / f"{name}.jsonl"
        write_json(metrics_file, result)
        write_jsonl(plans_file, records)
        run_log.metrics_from({k: v for k, v in result.items() if k in REPORTED})
        run_log.metrics_from(result["by_task_type"], "by_task_type.")
        run_log.artifact(metrics_file)
        run_log.artifact(plans_file)
    return result
