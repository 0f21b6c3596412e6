"""Stage `make_operator`: the held-out operator eval splits and the operator_train augmentation set.

Eval splits: fresh generated examples (their own seed, `data.operator.source_seed`) in each split's arena,
re-said with templates_eval.yaml and checked against every training command. operator_train: the training
splits re-said with the disjoint templates_train.yaml. Ground truth is the source examples', so
check_ground_truth covers the eval splits like any other.
"""
from __future__ import annotations

from pathlib import Path
from typing import Any

from omegaconf import DictConfig, OmegaConf

from voiceplan.arenas.model import load_arena
from voiceplan.io import write_json, write_jsonl
from voiceplan.operator.build import normalised_commands, resay
from voiceplan.operator.paraphrase import load_templates
from voiceplan.datasets.splits import dataset_path, load_examples
from voiceplan.pipeline.generate_commands import generate_examples
from voiceplan.runner.stage import StageError
from voiceplan.tracking.mlflow_run import tracked_run


def run(cfg: DictConfig) -> dict[str, Any]:
    try:
        return _run(cfg)
    except FileNotFoundError as exc:
        raise StageError(f"{exc} (run the stages that make it first: dvc repro make_operator)") from None


def _run(cfg: DictConfig) -> dict[str, Any]:
    spec = cfg.data.operator
    out_dir = Path(spec.out_dir)
    seed, tries = int(spec.source_seed), int(spec.max_tries)
    params = {"seed": cfg.seed, "data.operator": OmegaConf.to_container(spec, resolve=True)}
    reports: dict[str, Any] = {}
    with tracked_run("make_operator", params, cfg) as run_log:
        train = spec.train
        train_examples: list = []
        train_reports: dict[str, Any] = {}
        arena = load_arena(cfg.arenas[train.arena])
        for source_split in train.sources:
            examples, train_reports[source_split] = resay(load_examples(dataset_path(cfg, source_split)), load_templates("train"), arena,
                                f"{train.split}_{source_split}", int(cfg.seed), max_tries=tries)
            train_examples += examples
        train_examples = [e.model_copy(update={"id": f"{train.split}/{i:04d}", "split": train.split})
                          for i, e in enumerate(train_examples)]
        reports[train.split] = {"kept": len(train_examples), "templates": "train", "by_source": train_reports}
        forbidden = normalised_commands(train_examples)
        for split in spec.leak_check:
            forbidden |= normalised_commands(load_examples(dataset_path(cfg, split)))
        outputs = {train.split: train_examples}
        for split, split_spec in spec.eval_splits.items():
            arena = load_arena(cfg.arenas[split_spec.arena])
            sources: list = []
            for family, size in split_spec.families.items():
                examples, _ = generate_examples(family, arena, int(size), seed, f"{split}_{family}",
                                                float(cfg.data.commands.map_omit_share))
                sources += examples
            outputs[split], reports[split] = resay(sources, load_templates("eval"), arena, split, seed,
                                                   forbidden=forbidden, max_tries=tries)
        for split, examples in outputs.items():
            path = out_dir / f"{split}.jsonl"
            write_jsonl(path, (e.to_record() for e in examples))
            run_log.metric(f"{split}.kept", len(examples))
        report_path = Path(cfg.paths.reports) / "datasets" / "operator.json"
        write_json(report_path, reports)
        run_log.artifact(report_path)
    return reports
