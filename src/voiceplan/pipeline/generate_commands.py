"""Stage `generate_commands`: every generated split (executability is checked by `check_ground_truth`)."""
from __future__ import annotations

from pathlib import Path
from typing import Any

from omegaconf import DictConfig, OmegaConf

from voiceplan.arenas.model import Arena, load_arena
from voiceplan.commands.generate import generate_split
from voiceplan.commands.map_check import nearest_in_map_check
from voiceplan.datasets.example import Example
from voiceplan.io import write_json, write_jsonl
from voiceplan.tracking.mlflow_run import tracked_run


def generate_examples(family: str, arena: Arena, size: int, seed: int, split: str,
                      map_omit_share: float) -> tuple[list[Example], dict[str, Any]]:
    """One split as the pipeline makes every generated split (also the operator splits' sources)."""
    # Executability is the simulator's verdict, given once by the check_ground_truth stage.
    return generate_split(family, arena, size, seed, split, map_omit_share, check=nearest_in_map_check(arena))


def run(cfg: DictConfig) -> dict[str, Any]:
    spec = cfg.data.commands
    out_dir = Path(spec.out_dir)
    reports: dict[str, Any] = {}
    params = {"seed": cfg.seed, "data.commands": OmegaConf.to_container(spec, resolve=True),
              "arenas": {k: v.name for k, v in cfg.arenas.items()}}
    with tracked_run("generate_commands", params, cfg) as run_log:
        for split, split_spec in spec.splits.items():
            arena = load_arena(cfg.arenas[split_spec.arena])
            examples, report = generate_examples(split_spec.family, arena, int(split_spec.size), int(cfg.seed),
                                                 split, float(spec.map_omit_share))
            path = out_dir / f"{split}.jsonl"
            write_jsonl(path, (e.to_record() for e in examples))
            reports[split] = report
            run_log.metric(f"{split}.kept", report["kept"])
            run_log.metric(f"{split}.dropped", sum(report["dropped"].values()))
            run_log.artifact(path)
        report_path = Path(cfg.paths.reports) / "datasets" / "commands.json"
        write_json(report_path, reports)
        run_log.artifact(report_path)
    return reports
