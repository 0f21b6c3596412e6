"""Plans a JSONL file of commands; a bad line gets an error entry and the run goes on."""
from __future__ import annotations

import json
from collections.abc import Iterator
from pathlib import Path
from typing import Any

from tqdm import tqdm

from voiceplan.io import write_jsonl
from voiceplan.planners.base import Planner


def hypotheses_of(record: dict[str, Any]) -> list[str]:
    """The hypotheses of an input line: `hypotheses` (list) or `command` (one string)."""
    if isinstance(record.get("hypotheses"), list) and record["hypotheses"]:
        if not all(isinstance(h, str) for h in record["hypotheses"]):
            raise ValueError("'hypotheses' must be a list of strings")
        return list(record["hypotheses"])
    if isinstance(record.get("command"), str):
        return [record["command"]]
    raise ValueError("line needs 'command' (string) or 'hypotheses' (list of strings)")


def plan_records(planner: Planner, lines: list[str], progress: bool = True) -> Iterator[dict[str, Any]]:
    for number, line in enumerate(tqdm(lines, desc=f"planning ({planner.name})", disable=not progress), 1):
        if not line.strip():
            continue
        try:
            record = json.loads(line)
            if not isinstance(record, dict):
                raise ValueError("line is not a JSON object")
            hyps = hypotheses_of(record)
        except (json.JSONDecodeError, ValueError) as exc:
            yield {"id": f"line {number}", "actions": [], "error": f"bad input line {number}: {exc}"}
            continue
        result = planner.plan(hyps, record.get("map"))
        yield result.to_record(record.get("id", f"line {number}"))


def plan_file(planner: Planner, input_path: str | Path, output_path: str | Path, progress: bool = True) -> int:
    with open(input_path, encoding="utf-8") as fh:
        lines = fh.readlines()
    return write_jsonl(output_path, plan_records(planner, lines, progress))
