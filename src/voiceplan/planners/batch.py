"""Plans a JSONL file of commands; a bad line gets an error entry and the run goes on."""
from __future__ import annotations

import json
from collections.abc import Iterator
from pathlib import Path
from typing import Any

from tqdm import tqdm

from voiceplan.io import write_jsonl
from voiceplan.planners.base import Planner, plan_many


def hypotheses_of(record: dict[str, Any]) -> list[str]:
    """The hypotheses of an input line: `hypotheses` (list) or `command` (one string)."""
    if isinstance(record.get("hypotheses"), list) and record["hypotheses"]:
        if not all(isinstance(h, str) for h in record["hypotheses"]):
            raise ValueError("'hypotheses' must be a list of strings")
        return list(record["hypotheses"])
    if isinstance(record.get("command"), str):
        return [record["command"]]
    raise ValueError("line needs 'command' (string) or 'hypotheses' (list of strings)")


def plan_records(planner: Planner, lines: list[str], progress: bool = True,
                 chunk: int = 64) -> Iterator[dict[str, Any]]:
    """Plan records in input order; good lines go to the planner's batch method `chunk` at a time."""
    parsed: list[tuple[int, dict[str, Any] | None, list[str] | str]] = []
    for number, line in enumerate(lines, 1):
        if not line.strip():
            continue
        try:
            record = json.loads(line)
            if not isinstance(record, dict):
                raise ValueError("line is not a JSON object")
            parsed.append((number, record, hypotheses_of(record)))
        except (json.JSONDecodeError, ValueError) as exc:
            parsed.append((number, None, f"bad input line {number}: {exc}"))
    with tqdm(total=len(parsed), desc=f"planning ({planner.name})", disable=not progress) as bar:
        for start in range(0, len(parsed), chunk):
            part = parsed[start:start + chunk]
            good = [(hyps, rec.get("map")) for _, rec, hyps in part if rec is not None]
            results = iter(plan_many(planner, good))
            for number, record, hyps in part:
                if record is None:
                    yield {"id": f"line {number}", "actions": [], "error": hyps}
                else:
                    yield next(results).to_record(record.get("id", f"line {number}"))
            bar.update(len(part))


def plan_file(planner: Planner, input_path: str | Path, output_path: str | Path, progress: bool = True) -> int:
    with open(input_path, encoding="utf-8") as fh:
        lines = fh.readlines()
    return write_jsonl(output_path, plan_records(planner, lines, progress))
