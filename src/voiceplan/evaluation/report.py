"""The files an evaluation writes under reports/: metrics (clean, WER sweep, spoken), the WER plot data,
the per-task-type table, a markdown summary and the metric-versus-WER figure.

Named by a `stem` (`baseline` -> metrics/baseline.json, metrics/baseline_wer.json, ...), so every
planner's evaluation stage writes the same shape of report and `dvc metrics diff` compares them.
"""
from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from voiceplan.evaluation.sweep import REPORTED, PointResult
from voiceplan.io import write_json
from voiceplan.reporting.curves import wer_curves
from voiceplan.reporting.tables import markdown_table, write_markdown


@dataclass
class Report:
    """What was written, as nested dicts (split -> metrics; split -> WER level -> metrics)."""

    clean: dict[str, dict[str, Any]]
    sweep: dict[str, dict[str, dict[str, Any]]]
    spoken: dict[str, dict[str, Any]]
    figure: Path

    def clean_summaries(self) -> dict[str, dict[str, Any]]:
        """The clean metrics without the per-task-type breakdown."""
        return {s: {k: v for k, v in m.items() if k != "by_task_type"} for s, m in self.clean.items()}


def write_reports(results: Sequence[PointResult], reports: str | Path, stem: str, title: str) -> Report:
    """Write the report files of one planner's evaluation; `title` heads the table and the figure."""
    reports = Path(reports)
    clean = {r.point.split: {**r.summary, "by_task_type": r.metrics.get("by_task_type", {})}
             for r in results if r.point.kind == "clean"}
    sweep: dict[str, dict[str, dict[str, Any]]] = {}
    for r in results:
        if r.point.kind == "wer":
            sweep.setdefault(r.point.split, {})[f"{r.point.wer:.1f}"] = r.summary
    rows = [r.row for r in results if r.point.kind == "wer"]
    spoken = {r.point.split: r.summary for r in results if r.point.kind == "spoken"}
    report = Report(clean, sweep, spoken, reports / "figures" / f"{stem}_wer.png")

    write_json(reports / "metrics" / f"{stem}_spoken.json", spoken)
    write_json(reports / "metrics" / f"{stem}.json", report.clean_summaries())
    write_json(reports / "metrics" / f"{stem}_wer.json", sweep)
    write_json(reports / "plots" / f"{stem}_wer.json", rows)
    write_json(reports / "tables" / f"{stem}_by_task_type.json", {s: m["by_task_type"] for s, m in clean.items()})
    columns = [c for c in REPORTED if c != "invalid"]
    write_markdown(reports / "tables" / f"{stem}.md", title, [
        ("Clean commands", markdown_table(clean, columns)),
        *((f"{split} under simulated ASR errors", markdown_table(levels, columns, first="WER"))
          for split, levels in sweep.items()),
        ("Spoken sample (espeak-ng + Whisper)", markdown_table(spoken, columns)),
        *((f"{split} by task type", markdown_table(m["by_task_type"], columns, first="task type"))
          for split, m in clean.items() if not split.startswith("alfred")),
    ])
    wer_curves(rows, report.figure, title=f"{title} under simulated ASR errors",
               note="At WER 1.0 every transcript is garbled and the expected plan is empty: "
                    "SR there counts correct refusals.")
    return report
