"""One planner's report files and the operator table, drawn from evaluation points (never re-planned).

`write_planner_report` writes what the old `evaluate_baseline` stage planned for itself: its clean, WER and
spoken tables (tables/<stem>.md), the per-task-type breakdown (tables/<stem>_by_task_type.json), the WER plot
data (plots/<stem>_wer.json) and figure (figures/<stem>_wer.png). `write_operator_table` is tables/operator.md:
each planner on the held-out operator splits.
"""
from __future__ import annotations

from collections.abc import Sequence
from pathlib import Path
from typing import Any

from voiceplan.io import write_json
from voiceplan.reporting.curves import wer_curves
from voiceplan.reporting.measured import Measured
from voiceplan.reporting.reported import TABLE_COLUMNS, summary
from voiceplan.reporting.tables import markdown_table, write_markdown


def wer_rows(measured: Measured, planner: str, adaptation: str, splits: Sequence[str]) -> list[dict[str, Any]]:
    """A flat plot row per WER point (split, wer, the reported metrics), split by split, levels ascending."""
    return [{"split": split, "wer": wer, **summary(measured.point(planner, adaptation, split, wer))}
            for split in splits for wer in measured.levels(planner, adaptation, split)]


def write_planner_report(measured: Measured, planner: str, adaptation: str, *, clean_splits: Sequence[str],
                         wer_splits: Sequence[str], spoken_splits: Sequence[str], reports: str | Path, stem: str,
                         title: str) -> Path:
    """The planner's tables, plot data and WER figure under `reports`; returns the figure. `title` heads the
    table and the figure; the splits give the order, a split without a point is left out."""
    reports = Path(reports)
    clean = {s: m for s in clean_splits if (m := measured.point(planner, adaptation, s, None)) is not None}
    rows = wer_rows(measured, planner, adaptation, wer_splits)
    sweep: dict[str, dict[str, dict[str, Any]]] = {}
    for row in rows:
        sweep.setdefault(row["split"], {})[f"{row['wer']:.1f}"] = row
    spoken = {s: summary(m) for s in spoken_splits if (m := measured.spoken(planner, adaptation, s)) is not None}
    columns = list(TABLE_COLUMNS)
    write_json(reports / "plots" / f"{stem}_wer.json", rows)
    write_json(reports / "tables" / f"{stem}_by_task_type.json", {s: m.get("by_task_type", {}) for s, m in clean.items()})
    write_markdown(reports / "tables" / f"{stem}.md", title, [
        ("Clean commands", markdown_table(clean, columns)),
        *((f"{split} under simulated ASR errors", markdown_table(levels, columns, first="WER"))
          for split, levels in sweep.items()),
        ("Spoken sample (espeak-ng + Whisper)", markdown_table(spoken, columns)),
        *((f"{split} by task type", markdown_table(m.get("by_task_type", {}), columns, first="task type"))
          for split, m in clean.items() if not split.startswith("alfred")),
    ])
    return wer_curves(rows, reports / "figures" / f"{stem}_wer.png", title=f"{title} under simulated ASR errors",
                      note="At WER 1.0 every transcript is garbled and the expected plan is empty: "
                           "SR there counts correct refusals.")


def write_operator_table(measured: Measured, splits: Sequence[str], path: str | Path) -> Path:
    """tables/operator.md: each planner (the rule parser; the LLM with the trained default adaptation) on the
    held-out operator splits, then each split by `family/task` type."""
    found = measured.by_planner(splits)
    columns = list(TABLE_COLUMNS)
    return write_markdown(path, "Planners on the held-out operator commands", [
        *((name, markdown_table(by_split, columns)) for name, by_split in found.items()),
        *((f"{name}, {split} by task type", markdown_table(m.get("by_task_type", {}), columns, first="task type"))
          for name, by_split in found.items() for split, m in by_split.items()),
    ])
