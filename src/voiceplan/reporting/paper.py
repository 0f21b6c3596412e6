"""The paper's reported numbers (paper_results.yaml, typed once with citations) and ours beside them."""
from __future__ import annotations

import dataclasses
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import yaml

from voiceplan.reporting.intervals import Interval, difference, verdict, wilson
from voiceplan.reporting.measured import Measured

PAPER_RESULTS = Path(__file__).with_name("paper_results.yaml")
TARGETS = Path(__file__).with_name("targets.yaml")     # the project's bar (issue 19), in the same form


def load_paper(path: str | Path = PAPER_RESULTS) -> dict[str, Any]:
    return yaml.safe_load(Path(path).read_text(encoding="utf-8"))


def target_status(c: "Comparison") -> str | None:
    """A target's verdict: `met` (ours at or above it), `within the interval` (below it, the target inside our
    95 % interval: the sample cannot tell) or `missed`; None while ours is not produced."""
    if c.ours is None or c.interval is None:
        return None
    if c.ours >= c.paper:
        return "met"
    return "within the interval" if c.interval.high >= c.paper else "missed"


@dataclass
class Comparison:
    name: str
    label: str
    paper: float
    approx: bool
    cite: str
    ours: float | None          # None: the metrics files it needs are not produced yet
    n: list[int]                # sample sizes behind ours (one per split)
    missing: str | None = None  # what is missing when ours is None
    unit: str = "%"             # "%" (a rate) or "points" (a difference of rates)
    interval: Interval | None = None   # our 95 % interval (Wilson; Newcombe for a drop)
    verdict: str | None = None         # reproduced / reproduced (ours higher) / not reproduced


TRAINED = "trained"    # a claim's `adaptation: trained`: the trained default (conf `adaptation`), whichever it is


def _split_values(spec: dict[str, Any], measured: Measured) -> tuple[list[float], list[int], str | None]:
    metric, source = spec["metric"], spec["source"]
    if spec.get("adaptation") == TRAINED:
        spec = {**spec, "adaptation": str(measured.trained)}
    values, sizes = [], []
    for split in spec["splits"]:
        if source in ("llm", "rule"):
            found = [measured.clean(source, split)]
            need = (f"reports/metrics/eval/llm-{measured.trained}/{split}-clean.json (stage evaluate_llm_clean)"
                    if source == "llm" else f"reports/metrics/eval/rule-none/{split}-clean.json (stage evaluate_rule_clean)")
        elif spec.get("reduce") == "min":
            levels = measured.levels(spec["planner"], spec["adaptation"], split)
            found = [measured.point(spec["planner"], spec["adaptation"], split, w) for w in levels] or [None]
            need = f"reports/metrics/eval/{spec['planner']}-{spec['adaptation']}/ (stage evaluate)"
        else:
            found = [measured.point(spec["planner"], spec["adaptation"], split, spec.get("wer"))]
            need = f"reports/metrics/eval/{spec['planner']}-{spec['adaptation']}/{split}-wer_{spec.get('wer')} (stage evaluate)"
        if any(metrics is None or metric not in metrics for metrics in found):
            return [], [], need
        values += [float(metrics[metric]) for metrics in found]
        sizes.append(int(found[0]["n"]))  # one per split
    return values, sizes, None


def compare(claim_name: str, claim: dict[str, Any], measured: Measured) -> Comparison:
    spec = claim["ours"]
    values, sizes, missing = _split_values(spec, measured)
    ours: float | None = None
    interval: Interval | None = None
    if not missing:
        reduce = spec.get("reduce", "mean")
        if reduce == "mean":
            ours = sum(values) / len(values)
            interval = wilson(ours, sum(sizes))          # the splits' commands taken together
        elif reduce == "drop":
            ours = values[0] - values[1]
            interval = difference(values[0], sizes[0], values[1], sizes[1])
        elif reduce == "min":
            ours = min(values)
            interval = wilson(ours, min(sizes))
        else:
            raise ValueError(f"paper_results.yaml: claim {claim_name}: unknown reduce {reduce!r}")
    paper = float(claim["value"])
    return Comparison(claim_name, claim["label"], paper, bool(claim.get("approx")), claim.get("cite", ""),
                      ours, sizes, missing, claim.get("unit", "%"), interval,
                      verdict(paper, interval, claim.get("direction", "higher")) if interval else None)


def comparisons(measured: Measured, paper: dict[str, Any] | None = None) -> list[Comparison]:
    paper = paper or load_paper()
    return [compare(name, claim, measured) for name, claim in paper["claims"].items()]


def targets(measured: Measured, spec: dict[str, Any] | None = None) -> list[Comparison]:
    """Our values against the project's targets (targets.yaml); `verdict` holds target_status."""
    spec = spec or load_paper(TARGETS)
    return [dataclasses.replace(c, verdict=target_status(c))
            for c in (compare(name, claim, measured) for name, claim in spec["claims"].items())]
