"""Our numbers, read only from the metrics files the pipeline wrote (never typed): the rule-based baseline
(evaluate_baseline), the LLM's per-split results (plan_eval: reports/metrics/llm.json), both planners on the
operator commands (evaluate_operator: reports/metrics/operator.json) and the evaluation
points of the `evaluate` matrix (reports/metrics/eval/<planner>-<adaptation>/<split>-wer_<level>.json).
Files that do not exist yet are simply absent: the report then says so instead of inventing them.
"""
from __future__ import annotations

import json
import re
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

POINT_FILE = re.compile(
    r"(?P<planner>[^/-]+)-(?P<adaptation>[^/]+)/(?P<split>.+)-(?:wer_(?P<wer>[0-9.]+)|clean|(?P<spoken>spoken))\.json$")


def _read(path: Path) -> Any:
    return json.loads(path.read_text(encoding="utf-8")) if path.exists() else None


@dataclass
class Measured:
    rule: dict[str, dict[str, Any]] = field(default_factory=dict)        # split -> metrics (clean)
    rule_wer: dict[str, dict[str, dict[str, Any]]] = field(default_factory=dict)  # split -> "0.1" -> metrics
    rule_spoken: dict[str, dict[str, Any]] = field(default_factory=dict)  # split -> metrics
    asr: dict[str, dict[str, Any]] = field(default_factory=dict)          # split -> recogniser WER
    llm: dict[str, dict[str, Any]] = field(default_factory=dict)          # split -> metrics (plan_eval)
    operator: dict[str, dict[str, Any]] = field(default_factory=dict)     # planner -> split -> metrics
    # (planner, adaptation, split, wer or None) -> metrics of one evaluation point
    points: dict[tuple[str, str, str, float | None], dict[str, Any]] = field(default_factory=dict)
    # (planner, adaptation, split) -> metrics of a point on the spoken sample (synthesised, then recognised)
    spoken_points: dict[tuple[str, str, str], dict[str, Any]] = field(default_factory=dict)
    files: list[str] = field(default_factory=list)                        # what was read, for results.md

    @classmethod
    def load(cls, metrics_dir: str | Path, eval_dir: str | Path | None = None) -> "Measured":
        metrics_dir = Path(metrics_dir)
        eval_dir = Path(eval_dir) if eval_dir else metrics_dir / "eval"
        found = cls()
        for attr, name in (("rule", "baseline.json"), ("rule_wer", "baseline_wer.json"),
                           ("rule_spoken", "baseline_spoken.json"), ("asr", "asr.json"), ("llm", "llm.json"),
                           ("operator", "operator.json")):
            data = _read(metrics_dir / name)
            if data is not None:
                setattr(found, attr, data)
                found.files.append(str(metrics_dir / name))
        for path in sorted(eval_dir.glob("*/*.json")):
            match = POINT_FILE.search(path.relative_to(eval_dir).as_posix())
            if match and match["spoken"]:
                found.spoken_points[(match["planner"], match["adaptation"], match["split"])] = _read(path)
                found.files.append(str(path))
            elif match:
                wer = match["wer"]
                key = (match["planner"], match["adaptation"], match["split"], None if wer is None else float(wer))
                found.points[key] = _read(path)
                found.files.append(str(path))
        return found

    def point(self, planner: str, adaptation: str, split: str, wer: float | None) -> dict[str, Any] | None:
        """One evaluation point; the rule-based planner's WER levels fall back to evaluate_baseline's sweep."""
        key = (planner, adaptation, split, None if wer is None else round(float(wer), 1))
        if key in self.points:
            return self.points[key]
        if planner == "rule" and wer is not None:
            return self.rule_wer.get(split, {}).get(f"{float(wer):.1f}")
        return None

    def spoken(self, planner: str, adaptation: str, split: str) -> dict[str, Any] | None:
        """A planner's point on the spoken sample; the rule-based one falls back to evaluate_baseline's."""
        found = self.spoken_points.get((planner, adaptation, split))
        if found is None and planner == "rule":
            found = self.rule_spoken.get(split)
        return found

    def levels(self, planner: str, adaptation: str, split: str) -> list[float]:
        """The WER levels measured for a planner on a split (sorted)."""
        mine = {w for (p, a, s, w) in self.points if (p, a, s) == (planner, adaptation, split) and w is not None}
        if planner == "rule":
            mine |= {float(w) for w in self.rule_wer.get(split, {})}
        return sorted(mine)

    def clean(self, planner: str, split: str) -> dict[str, Any] | None:
        """Clean-command results per split: the LLM's from plan_eval, the rule parser's from the baseline."""
        return (self.llm if planner == "llm" else self.rule).get(split)

    def adaptations(self) -> list[str]:
        return sorted({a for (p, a, _, _) in self.points if p == "llm"})

    @property
    def has_llm(self) -> bool:
        return bool(self.llm) or any(p == "llm" for (p, _, _, _) in self.points)
