"""Score a planner's output file against a dataset file (what `voiceplan simulate` runs).

Plans file: one JSON object per line, `{"id": ..., "actions": [...], "reason": "..."}` (what
`voiceplan plan --input` writes; an input line it could not read also has `"line"`), or the older
`{"id": ..., "error": "..."}`. Lines are read one at a time: a line that is not UTF-8, not standard JSON,
nested too deeply or without a string `id` is counted as unreadable and skipped, never fatal. Examples file: one
`voiceplan.datasets.Example` per line. Every example is scored; an id with no plan line counts as invalid
("no plan"), so a planner that skips hard inputs cannot look better than one that answers them.
"""
from __future__ import annotations

import os
from typing import Any

from pydantic import ValidationError
from tqdm import tqdm

from voiceplan.datasets.example import Example
from voiceplan.io import is_blank, loads_strict, read_bytes, write_json, write_jsonl
from voiceplan.plans.parse import PlanError, parse_plan_entry
from voiceplan.sim.executor import Executor, default_executor
from voiceplan.sim.metrics import Score, aggregate, score


def read_examples(path: str | os.PathLike[str]) -> list[Example]:
    """Examples from JSONL; a broken line is a clear error naming the file and line."""
    examples: list[Example] = []
    seen: set[str] = set()
    for lineno, raw in enumerate(read_bytes(path).split(b"\n"), 1):
        if is_blank(raw):
            continue
        try:  # standard JSON first: pydantic's own parser takes NaN and Infinity for numbers
            loads_strict(raw.decode("utf-8"))
            ex = Example.model_validate_json(raw)
        except ValidationError as exc:
            err = exc.errors()[0]
            where = ".".join(str(p) for p in err["loc"])
            raise ValueError(f"{path}:{lineno}: not an example record: {where + ': ' if where else ''}"
                             f"{err['msg']}") from None
        except UnicodeDecodeError:
            raise ValueError(f"{path}:{lineno}: not an example record: not UTF-8 text") from None
        except RecursionError:
            raise ValueError(f"{path}:{lineno}: not an example record: nested too deeply") from None
        except ValueError as exc:  # not JSON, NaN, Infinity, an integer too long to read
            raise ValueError(f"{path}:{lineno}: not an example record: not standard JSON: {exc}") from None
        if ex.id in seen:
            raise ValueError(f"{path}:{lineno}: duplicate example id {ex.id!r}")
        seen.add(ex.id)
        examples.append(ex)
    if not examples:  # scoring nothing would print a table of zeros and exit 0
        raise ValueError(f"{path}: no example to score (the file has no non-blank line)")
    return examples


def read_plans(path: str | os.PathLike[str]) -> tuple[dict[str, dict[str, Any]], dict[str, int]]:
    """Plan entries by id (first one wins) and counts of lines that could not be used."""
    plans: dict[str, dict[str, Any]] = {}
    counts = {"unreadable_plan_lines": 0, "duplicate_plan_ids": 0}
    for raw in read_bytes(path).split(b"\n"):
        if is_blank(raw):
            continue
        try:
            entry = loads_strict(raw.decode("utf-8"))
        except (ValueError, RecursionError):  # not UTF-8, not JSON, NaN/Infinity, too deep
            counts["unreadable_plan_lines"] += 1
            continue
        if not isinstance(entry, dict) or not isinstance(entry.get("id"), str):
            counts["unreadable_plan_lines"] += 1
            continue
        if entry["id"] in plans:
            counts["duplicate_plan_ids"] += 1
            continue
        plans[entry["id"]] = entry
    return plans, counts


def score_entry(entry: dict[str, Any] | None, example: Example, executor: Executor) -> Score:
    """Score one plans-file entry: a missing entry, an `error` entry or any bad value is invalid, never an
    exception (voiceplan.plans.parse.parse_plan_entry reads it)."""
    if entry is None:
        return score(None, example, executor, error="no plan")
    try:
        plan = parse_plan_entry(entry)
    except PlanError as exc:
        return score(None, example, executor, error=str(exc))
    return score(plan, example, executor)


def simulate_files(plans_jsonl: str | os.PathLike[str], examples_jsonl: str | os.PathLike[str],
                   out_json: str | os.PathLike[str] | None = None,
                   scores_jsonl: str | os.PathLike[str] | None = None,
                   executor: Executor | None = None, progress: bool = True) -> dict[str, Any]:
    """Score every example against its plan; returns (and optionally writes) the aggregated metrics.

    `scores_jsonl` additionally writes one line of per-example metrics and failure reasons.
    """
    ex = executor or default_executor()
    examples = read_examples(examples_jsonl)
    plans, counts = read_plans(plans_jsonl)
    ids = {e.id for e in examples}
    scores = [score_entry(plans.get(e.id), e, ex)
              for e in tqdm(examples, desc="simulate", unit="plan", disable=not progress)]
    result = aggregate(scores, examples)
    result["inputs"] = {"n_examples": len(examples), "n_plans": len(plans),
                        "unmatched_plans": sum(1 for pid in plans if pid not in ids), **counts}
    if out_json is not None:
        write_json(out_json, result)
    if scores_jsonl is not None:
        write_jsonl(scores_jsonl, (s.to_dict() for s in scores))
    return result
