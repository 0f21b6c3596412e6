"""Latency quantiles, computed one way for every benchmark: the median, and p90 as the nearest rank (with a
few dozen commands an interpolated p90 would report a time no command took)."""
from __future__ import annotations

import statistics
from collections.abc import Sequence


def p90(values: Sequence[float]) -> float:
    """The nearest-rank 90th percentile of `values` (not empty)."""
    ordered = sorted(values)
    return ordered[min(len(ordered) - 1, int(round(0.9 * (len(ordered) - 1))))]


def latency(values: Sequence[float], digits: int = 3) -> dict[str, float | None]:
    """{"p50_s", "p90_s", "max_s"} of `values` in seconds, rounded to `digits`; None for each without values
    (a load level whose every request timed out still writes its fields)."""
    if not values:
        return {"p50_s": None, "p90_s": None, "max_s": None}
    return {"p50_s": round(statistics.median(values), digits), "p90_s": round(p90(values), digits),
            "max_s": round(max(values), digits)}
