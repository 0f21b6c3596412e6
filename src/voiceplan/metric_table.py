"""The metrics a plan is scored on, each named and labelled once.

The simulator computes them (`sim.metrics`), every evaluation point file and MLflow run records them
(`reporting.reported`), and the tables, figures, `voiceplan simulate` and the GPU run's summary show them:
all of them derive their lists and labels from `METRICS`, so a metric is added, renamed or relabelled here
alone. The module imports nothing, so every layer can read it.

Two orders are kept, because committed files are written in both: the table's own order is the
simulator's (the keys of its aggregates, `voiceplan simulate`'s columns); `reported_at` is a metric's place
in a point file, its tables and MLflow (`reporting.reported.REPORTED`: n, then the paper's SR, GC, EC, ...).
"""
from __future__ import annotations

from dataclasses import dataclass


@dataclass(frozen=True)
class Metric:
    """One metric: its key in every file, its label in titles, legends and table headers, and its name
    spelled out where a figure shows it without the other metrics' context (a WER curve's legend)."""

    name: str
    label: str
    spelled: str
    reported_at: int


METRICS: tuple[Metric, ...] = (
    Metric("action_success", "action success", "action success", 6),
    Metric("ec", "EC", "execution rate (EC)", 3),
    Metric("sr", "SR", "success rate (SR)", 1),
    Metric("gc", "GC", "goal condition success (GC)", 2),
    Metric("empty", "empty plans", "empty plans", 4),
    Metric("invalid", "invalid (unparseable)", "invalid (unparseable)", 7),
    Metric("sr_or_empty", "SR or empty", "SR or empty", 5),
)

NAMES: tuple[str, ...] = tuple(m.name for m in METRICS)
LABELS: dict[str, str] = {m.name: m.label for m in METRICS}
SPELLED: dict[str, str] = {m.name: m.spelled for m in METRICS}
