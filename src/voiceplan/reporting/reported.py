"""The metrics an evaluation point reports, named once, and how a point says which copy of its split it scored.

The point stage writes these names into every metrics file, MLflow logs them, and every table, figure and
results.md reads them, in this order: the point's size, then each metric of `voiceplan.metric_table` at its
`reported_at` place. `invalid` stays in the files and in Fig. 5; the markdown tables leave it out
(`TABLE_COLUMNS`).
"""
from __future__ import annotations

from collections.abc import Mapping
from typing import Any

from voiceplan.metric_table import METRICS

REPORTED: tuple[str, ...] = ("n", *(m.name for m in sorted(METRICS, key=lambda m: m.reported_at)))
TABLE_COLUMNS: tuple[str, ...] = tuple(m for m in REPORTED if m != "invalid")

# A point file's `wer` field: the simulated WER level (a number), or which other copy of the split it read.
CLEAN, SPOKEN = "clean", "spoken"


def summary(metrics: Mapping[str, Any]) -> dict[str, Any]:
    """The reported metrics of one aggregate (`voiceplan.sim.aggregate`'s `overall` or one group), in order;
    those it lacks are left out."""
    return {k: metrics[k] for k in REPORTED if k in metrics}
