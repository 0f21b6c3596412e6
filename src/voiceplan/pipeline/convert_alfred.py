"""Stage `convert_alfred`: real ALFRED trajectories -> examples (executability: `check_ground_truth`)."""
from __future__ import annotations

from pathlib import Path
from typing import Any

from omegaconf import DictConfig, OmegaConf

from voiceplan.alfred.convert import convert_split, dataset_split
from voiceplan.alfred.source import AlfredSourceError, locate_alfred, locate_layouts
from voiceplan.io import write_json, write_jsonl
from voiceplan.runner.stage import StageError
from voiceplan.tracking.mlflow_run import tracked_run


def run(cfg: DictConfig) -> dict[str, Any]:
    spec = cfg.data.alfred
    try:
        root = locate_alfred(spec.root, spec.raw_dir, spec.url)
        layouts = locate_layouts(spec.layouts)
    except AlfredSourceError as exc:
        raise StageError(str(exc)) from None
    reports: dict[str, Any] = {}
    params = {"seed": cfg.seed, "data.alfred": OmegaConf.to_container(spec, resolve=True),
              "alfred_root": str(root), "layouts": str(layouts)}
    with tracked_run("convert_alfred", params, cfg) as run_log:
        for split in spec.splits:
            examples, report = convert_split(root, split, layouts, spec.annotations, float(spec.map_omit_share),
                                             int(cfg.seed), limit=spec.max_per_split)
            name = dataset_split(split)
            write_jsonl(Path(spec.out_dir) / f"{name}.jsonl", (e.to_record() for e in examples))
            reports[name] = report
            run_log.metric(f"{name}.kept", report["kept"])
            run_log.metric(f"{name}.dropped", sum(report["dropped"].values()))
        report_path = Path(cfg.paths.reports) / "datasets" / "alfred.json"
        write_json(report_path, reports)
        run_log.artifact(report_path)
    return reports
