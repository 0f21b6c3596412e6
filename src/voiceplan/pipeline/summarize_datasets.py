"""Stage `summarize_datasets`: one metrics file and one figure for every dataset split (Table I)."""
from __future__ import annotations

from pathlib import Path
from typing import Any

from omegaconf import DictConfig

from voiceplan.io import read_json, write_json
from voiceplan.reporting.figures import bar_chart
from voiceplan.reporting.tables import markdown_table, write_markdown
from voiceplan.tracking.mlflow_run import tracked_run


def run(cfg: DictConfig) -> dict[str, Any]:
    reports = Path(cfg.paths.reports)
    commands = read_json(reports / "datasets" / "commands.json")
    alfred = read_json(reports / "datasets" / "alfred.json")
    counts = {**{s: r["kept"] for s, r in commands.items()}, **{s: r["kept"] for s, r in alfred.items()}}
    counts = {s: counts[s] for s in cfg.splits.all if s in counts}  # Table I's row order
    with tracked_run("summarize_datasets", {"profile": cfg.profile.name, "splits.all": list(cfg.splits.all)}, cfg) as run_log:
        write_json(reports / "metrics" / "datasets.json", counts)
        write_json(reports / "plots" / "datasets.json",
                   [{"split": s, "examples": n} for s, n in counts.items()])
        figure = bar_chart(counts, reports / "figures" / "datasets.png",
                           title=f"Examples per split (profile {cfg.profile.name})", xlabel="examples")
        kinds = {f"{split}: {kind}": {"examples": n} for split, r in commands.items()
                 for kind, n in r["by_task_type"].items()}
        dropped = {f"{split}: {why}": {"dropped": n} for split, r in {**commands, **alfred}.items()
                   for why, n in r["dropped"].items()}
        write_markdown(reports / "tables" / "datasets.md", f"Datasets (profile {cfg.profile.name})", [
            ("Examples per split", markdown_table({s: {"examples": n} for s, n in counts.items()}, ["examples"])),
            ("Generated commands per task type", markdown_table(kinds, ["examples"], first="split: task type")),
            ("Dropped while generating / converting", markdown_table(dropped, ["dropped"], first="split: reason")),
        ])
        run_log.metrics_from(counts, "examples.")
        run_log.artifact(figure)
    return counts
