"""95 % Wilson intervals of the reported rates, Newcombe's for a drop, and the verdict rule of issue 19."""
from __future__ import annotations

import pytest

from voiceplan.reporting.intervals import Interval, difference, verdict, wilson
from voiceplan.reporting.results import with_intervals


def test_wilson_matches_the_textbook_values():
    # 2 of 8 (Newcombe 1998, Table I style): 0.0715 - 0.5907; 0 of 8 stays inside [0, 1]
    assert wilson(0.25, 8).low == pytest.approx(0.0715, abs=1e-4)
    assert wilson(0.25, 8).high == pytest.approx(0.5907, abs=1e-4)
    assert wilson(0.0, 8) == Interval(0.0, pytest.approx(0.3244, abs=1e-4))
    assert wilson(1.0, 200).high == 1.0 and wilson(1.0, 200).low > 0.98
    assert wilson(0.7, 200).low > 0.63                       # more commands, a narrower interval
    assert wilson(0.5, 0) == Interval(0.0, 1.0)              # nothing measured: nothing known


def test_a_difference():
    drop = difference(0.2, 100, 0.2, 100)
    assert drop.low < 0 < drop.high and drop.low == pytest.approx(-drop.high)
    assert difference(0.9, 200, 0.1, 200).low > 0.7


def test_reproduced_means_inside_or_above_where_higher_is_better():
    ours = wilson(0.6, 200)                                   # about [0.53, 0.66]
    assert verdict(0.62, ours) == "reproduced"
    assert verdict(0.50, ours) == "reproduced (ours higher)"
    assert verdict(0.70, ours) == "not reproduced"
    assert verdict(0.50, ours, "equal") == "not reproduced"   # a drop or "near zero": only inside counts
    with pytest.raises(ValueError):
        verdict(0.5, ours, "sideways")


def test_table_cells_carry_the_interval_on_the_rows_n():
    cells = with_intervals({"llm x": {"n": 8, "sr": 0.25, "ec": 0.9}}, ["sr"])
    assert cells["llm x"]["sr"] == "0.250 [0.07, 0.59]" and cells["llm x"]["ec"] == 0.9
