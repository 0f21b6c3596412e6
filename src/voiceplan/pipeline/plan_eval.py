"""Stage `plan_eval`: the trained default model (with its adaptation: LoRA adapter, GCD) plans every eval
split's clean commands and the simulator scores them.

Outputs: `reports/metrics/llm.json` (per split: n, SR, GC, EC, action success, empty, invalid, SR-or-empty,
and by task type) and the plans under `data/plans/<split>.jsonl` (`voiceplan plan` format). Each split is
sampled (seeded) to the profile's size, so `quick` fits its time budget.
"""
from __future__ import annotations

from pathlib import Path
from typing import Any

from omegaconf import DictConfig

from voiceplan.io import write_json, write_jsonl
from voiceplan.datasets.splits import dataset_path, load_examples, sample_examples
from voiceplan.runner.stage import StageError
from voiceplan.pipeline.llm_planning import arena_key, llm_planner, load_trained, plain
from voiceplan.tracking import tracked_run

REPORTED = ("n", "sr", "gc", "ec", "action_success", "empty", "invalid", "sr_or_empty")


def run(cfg: DictConfig) -> dict[str, Any]:
    from voiceplan.evaluation import evaluate_planner

    spec = cfg.eval.llm
    adapter = Path(cfg.train.out_dir) if cfg.adaptation.lora else None
    if adapter is not None and not (adapter / "adapter_config.json").exists():
        raise StageError(f"no trained adapter in {adapter}: run `dvc repro train` first")
    params = {"model": plain(cfg.model), "adaptation": plain(cfg.adaptation), "eval.llm": plain(spec),
              "prompt": plain(cfg.prompt), "decoding": plain(cfg.decoding),
              "eval.splits": list(cfg.eval.splits), "adapter": str(adapter) if adapter else None}
    results: dict[str, Any] = {}
    with tracked_run("plan_eval", params, cfg) as run_log:
        loaded = load_trained(cfg, cfg.adaptation)
        planners: dict[str, Any] = {}
        sizes = plain(spec.sample) or {}
        for split in cfg.eval.splits:
            examples = sample_examples(load_examples(dataset_path(cfg, split)), sizes.get(split), int(cfg.seed), split)
            key = arena_key(cfg, split)
            if key not in planners:
                planners[key] = llm_planner(cfg, key, loaded)
            records, metrics = evaluate_planner(planners[key], examples, desc=f"llm {split}")
            write_jsonl(Path(spec.plans_dir) / f"{split}.jsonl", records)
            overall = metrics["overall"]
            results[split] = {**{k: overall[k] for k in REPORTED}, "by_task_type": {
                task: {k: m[k] for k in REPORTED} for task, m in metrics.get("by_task_type", {}).items()}}
        out = Path(cfg.paths.reports) / "metrics" / "llm.json"
        write_json(out, results)
        run_log.metrics_from({s: {k: v for k, v in m.items() if k != "by_task_type"} for s, m in results.items()})
        run_log.artifact(out)
    return results
