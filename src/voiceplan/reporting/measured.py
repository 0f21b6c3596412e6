"""Our numbers, read only from the files the pipeline wrote (never typed): the evaluation points of the
`evaluate` stage's matrices (reports/metrics/eval/<planner>-<adaptation>/<split>-<level>.json: every planner on
clean, operator, noisy and spoken commands) and the recogniser's measured WER (reports/metrics/asr.json).

A point is known by the identity its file records (planner, adaptation, split, `wer`: a level, `clean` or
`spoken`), never by its file name. Files that do not exist yet are simply absent: the report then says so
instead of inventing them.
"""
from __future__ import annotations

import json
from collections.abc import Sequence
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

from voiceplan.reporting.reported import CLEAN, SPOKEN

# (planner, adaptation, split, level): level is a WER (rounded to 0.1), CLEAN or SPOKEN
PointKey = tuple[str, str, str, float | str]
IDENTITY = ("planner", "adaptation", "split", "wer")


def _read(path: Path) -> Any:
    return json.loads(path.read_text(encoding="utf-8")) if path.exists() else None


def point_key(record: dict[str, Any], path: Path | str = "") -> PointKey:
    """A point file's identity, from its own fields; a file without them is not a point file."""
    missing = [k for k in IDENTITY if k not in record]
    if missing:
        raise ValueError(f"{path}: not an evaluation point file (no {', '.join(missing)})")
    level = record["wer"]
    if level not in (CLEAN, SPOKEN):
        level = round(float(level), 1)
    return str(record["planner"]), str(record["adaptation"]), str(record["split"]), level


@dataclass
class Measured:
    points: dict[PointKey, dict[str, Any]] = field(default_factory=dict)
    asr: dict[str, dict[str, Any]] = field(default_factory=dict)          # split -> recogniser WER
    trained: str | None = None      # the adaptation whose clean points are "the LLM's" (conf `adaptation`)
    files: list[str] = field(default_factory=list)                        # what was read, for results.md

    @classmethod
    def load(cls, metrics_dir: str | Path, eval_dir: str | Path | None = None,
             trained: str | None = None, since: float = 0.0) -> "Measured":
        """The points under `eval_dir` (default `<metrics_dir>/eval`) and the recogniser's WER. `since` (a
        `time.time()`) leaves out point files written before it: a run reading back its own points (the GPU
        run, `voiceplan.gpu_run`) never takes an earlier run's for them."""
        metrics_dir = Path(metrics_dir)
        eval_dir = Path(eval_dir) if eval_dir else metrics_dir / "eval"
        found = cls(trained=trained)
        asr = _read(metrics_dir / "asr.json")
        if asr is not None:
            found.asr = asr
            found.files.append(str(metrics_dir / "asr.json"))
        for path in sorted(eval_dir.glob("*/*.json")):
            if path.stat().st_mtime < since:
                continue
            record = _read(path)
            found.points[point_key(record, path)] = record
            found.files.append(str(path))
        return found

    def point(self, planner: str, adaptation: str, split: str, wer: float | None) -> dict[str, Any] | None:
        """One point at a simulated WER level (`wer` None: the clean split)."""
        level = CLEAN if wer is None else round(float(wer), 1)
        return self.points.get((planner, adaptation, split, level))

    def spoken(self, planner: str, adaptation: str, split: str) -> dict[str, Any] | None:
        """A planner's point on the spoken sample (synthesised, then recognised)."""
        return self.points.get((planner, adaptation, split, SPOKEN))

    def levels(self, planner: str, adaptation: str, split: str) -> list[float]:
        """The WER levels measured for a planner on a split (sorted)."""
        return sorted(w for (p, a, s, w) in self.points
                      if (p, a, s) == (planner, adaptation, split) and not isinstance(w, str))

    def clean(self, planner: str, split: str) -> dict[str, Any] | None:
        """A split's clean commands: the rule parser's, or the LLM's with the trained default adaptation."""
        adaptation = "none" if planner == "rule" else self.trained
        return self.points.get((planner, str(adaptation), split, CLEAN))

    def by_planner(self, splits: Sequence[str]) -> dict[str, dict[str, dict[str, Any]]]:
        """planner -> split -> clean metrics, for the splits measured (the rule parser first, then the LLM)."""
        found = {planner: {s: m for s in splits if (m := self.clean(planner, s)) is not None}
                 for planner in ("rule", "llm")}
        return {planner: by_split for planner, by_split in found.items() if by_split}

    def adaptations(self) -> list[str]:
        return sorted({a for (p, a, _, _) in self.points if p == "llm"})

    @property
    def has_llm(self) -> bool:
        return any(p == "llm" for (p, _, _, _) in self.points)
