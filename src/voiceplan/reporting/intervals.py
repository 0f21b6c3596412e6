"""How sure a measured rate is: the 95 % Wilson score interval of every rate we report, and what it says about
a claim of the paper.

Why Wilson: our points are often small (8-40 commands before issue 19) and near 0 or 1, where the normal
approximation gives intervals outside [0, 1] and far too narrow; Wilson's stays inside and keeps its coverage
(the interval itself is scipy's `binomtest(...).proportion_ci(method="wilson")`). SR, empty, invalid and
SR-or-empty are shares of commands, so the interval is exact in kind; GC and EC are per-command fractions
averaged over commands, whose variance is at most p(1 - p), so the same interval is a conservative width for
them. A difference of two rates (the seen -> unseen drop) gets Newcombe's hybrid score interval, built from the
two Wilson intervals (Newcombe 1998, method 10).

A claim is *reproduced* when the paper's value lies inside our interval, or below it where higher is better
(we are above it); otherwise *not reproduced*. For a drop, "near zero" or "fails" claim only inside counts
(`direction: equal` in paper_results.yaml).
"""
from __future__ import annotations

import math
from dataclasses import dataclass

CONFIDENCE = 0.95


@dataclass(frozen=True)
class Interval:
    low: float
    high: float

    def contains(self, value: float) -> bool:
        return self.low - 1e-12 <= value <= self.high + 1e-12

    def text(self, scale: float = 1.0, digits: int = 2) -> str:
        return f"[{self.low * scale:.{digits}f}, {self.high * scale:.{digits}f}]"


def wilson(rate: float, n: int, confidence: float = CONFIDENCE) -> Interval:
    """The Wilson score interval of a rate measured on `n` commands (successes = round(rate * n))."""
    from scipy.stats import binomtest

    if n <= 0:
        return Interval(0.0, 1.0)
    successes = min(n, max(0, round(float(rate) * n)))
    ci = binomtest(successes, n).proportion_ci(confidence_level=confidence, method="wilson")
    return Interval(float(ci.low), float(ci.high))


def difference(rate_a: float, n_a: int, rate_b: float, n_b: int, confidence: float = CONFIDENCE) -> Interval:
    """Newcombe's hybrid score interval of rate_a - rate_b (independent samples)."""
    a, b = wilson(rate_a, n_a, confidence), wilson(rate_b, n_b, confidence)
    pa, pb = round(rate_a * n_a) / n_a, round(rate_b * n_b) / n_b
    d = pa - pb
    return Interval(d - math.sqrt((pa - a.low) ** 2 + (b.high - pb) ** 2),
                    d + math.sqrt((a.high - pa) ** 2 + (pb - b.low) ** 2))


def verdict(paper: float, interval: Interval, direction: str = "higher") -> str:
    """`reproduced` (the paper's value inside our interval; with direction `higher` also when we are above
    it: `reproduced (ours higher)`) or `not reproduced`."""
    if interval.contains(paper):
        return "reproduced"
    if direction == "higher" and paper < interval.low:
        return "reproduced (ours higher)"
    if direction not in ("higher", "equal"):
        raise ValueError(f"unknown direction {direction!r}; use higher or equal")
    return "not reproduced"
