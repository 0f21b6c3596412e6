"""Plans a JSONL file of commands one line at a time, so a bad line costs only that line.

Each line is decoded (UTF-8; a byte-order mark opening the file is skipped) and parsed (strict RFC 8259 JSON)
on its own, checked by the input check every planner shares (voiceplan.planners.request) before any planner
code runs, planned in chunks through the planner's batch method (a line that breaks it is replanned alone),
and each output line is encoded on its own. Every non-blank input line gives exactly one output line, in
input order:

- planned:    `{"id", "actions"}`, with `"note"` when the planner remarks on its input (the LLM read only
  the first 4 hypotheses)
- refused:    `{"id", "actions": [], "reason"}`: no plan, an empty command, a map not of the documented
  shape, or the line is over a limit (voiceplan.limits)
- unreadable: `{"id", "actions": [], "reason": "input line N: ...", "line": N}`: not UTF-8, not JSON, no
  command; `id` is the record's own id when it could be read, else null (never a made-up id that could
  clash with a real one).

Every reason and note is cut to `limits.max_reason_chars`.
"""
from __future__ import annotations

import json
import os
from collections.abc import Iterable, Iterator
from dataclasses import dataclass
from typing import Any

from tqdm import tqdm

from voiceplan.io import dumps_strict, is_blank, loads_strict, open_output, read_bytes
from voiceplan.limits import Limits, default_limits, kind_of, truncate
from voiceplan.planners.base import TOO_DEEP, Planner, PlanResult, plan_many
from voiceplan.planners.request import refusal

BOM = b"\xef\xbb\xbf"  # the UTF-8 byte-order mark some editors write at the start of a file


class BadLine(ValueError):
    """An input line that cannot be read as a planning request."""


@dataclass
class BatchSummary:
    """What a batch run wrote: the CLI's exit status and message come from it."""

    lines: int = 0
    planned: int = 0
    refused: int = 0
    unreadable: int = 0


def hypotheses_of(record: dict[str, Any]) -> list[str]:
    """The hypotheses of an input line: `hypotheses` (a list of strings), else `command` (one string) where
    `hypotheses` is missing, null or empty. Any other `hypotheses` is a bad line, never silently ignored."""
    hyps = record.get("hypotheses")
    if hyps is not None and not isinstance(hyps, list):
        raise BadLine(f"'hypotheses' must be a list of strings, got {kind_of(hyps)}")
    if hyps:
        if not all(isinstance(h, str) for h in hyps):
            raise BadLine("'hypotheses' must be a list of strings")
        return list(hyps)
    if isinstance(record.get("command"), str):
        return [record["command"]]
    raise BadLine("line needs 'command' (string) or 'hypotheses' (list of strings)")


def _id_chars(record: Any) -> int | None:
    """The length of the record's id as the output writes it (compact JSON), or None when there is none or it
    cannot be written back as standard JSON."""
    if not isinstance(record, dict) or "id" not in record:
        return None
    try:
        return len(dumps_strict(record["id"]))
    except (ValueError, RecursionError):  # UnicodeEncodeError is a ValueError
        return None


def _readable_id(record: Any, limits: Limits) -> Any:
    """The record's id if it can be written back as standard JSON within max_id_chars, else None."""
    chars = _id_chars(record)
    return record["id"] if chars is not None and chars <= limits.max_id_chars else None


def _check_id(record: dict[str, Any], limits: Limits) -> None:
    """Every output line copies its id back: one over max_id_chars makes the line unreadable (id null)."""
    chars = _id_chars(record)
    if chars is not None and chars > limits.max_id_chars:
        raise BadLine(f"the id has {chars} characters, over the limit of {limits.max_id_chars} "
                      "(max_id_chars in conf/limits)")


def _decode(raw: bytes | str) -> str:
    if isinstance(raw, str):
        return raw
    try:
        return raw.decode("utf-8")
    except UnicodeDecodeError as exc:
        raise BadLine(f"not UTF-8 text (byte 0x{raw[exc.start]:02x} at column {exc.start + 1})") from None


def _parse(text: str) -> dict[str, Any]:
    try:
        record = loads_strict(text)
    except RecursionError:
        raise BadLine(TOO_DEEP) from None
    except json.JSONDecodeError as exc:  # msg may itself end in "at" ("Unterminated string starting at")
        raise BadLine(f"not JSON (column {exc.colno}): {exc.msg}") from None
    except ValueError as exc:  # NaN, Infinity, 1e400, an integer of thousands of digits
        raise BadLine(f"not standard JSON: {exc}") from None
    if not isinstance(record, dict):
        raise BadLine("line is not a JSON object")
    return record


def _check_writable(record: dict[str, Any]) -> None:
    """What we read must be writable back as UTF-8 JSON: no lone surrogates, no nesting that is too deep."""
    try:
        dumps_strict(record)
    except UnicodeEncodeError:
        raise BadLine("text with a lone surrogate (\\ud800-\\udfff), not valid Unicode") from None
    except RecursionError:
        raise BadLine(TOO_DEEP) from None


def _unreadable(number: int | None, reason: str, record: Any = None,
                limits: Limits | None = None) -> dict[str, Any]:
    """The record of a line (None: a request that is no line of a file, voiceplan.serve) that cannot be read."""
    limits = limits or default_limits()
    where = "" if number is None else f"input line {number}: "
    text = truncate(f"{where}{reason}", limits.max_reason_chars)
    out = {"id": _readable_id(record, limits), "actions": [], "reason": text}
    return out if number is None else {**out, "line": number}


def _read_line(raw: bytes | str, number: int | None,
               limits: Limits) -> tuple[str, dict[str, Any] | None, dict[str, Any] | None, list[str]]:
    """(kind, output record or None when it still needs planning, the input record, its hypotheses)."""
    record: Any = None
    try:
        record = _parse(_decode(raw))
        _check_writable(record)
        _check_id(record, limits)
        hyps = hypotheses_of(record)
    except BadLine as exc:
        return "unreadable", _unreadable(number, str(exc), record, limits), None, []
    why = refusal(hyps, record.get("map"), limits)  # before any planner or model code runs
    if why is not None:
        reason = truncate(why, limits.max_reason_chars)
        return "refused", {"id": record.get("id"), "actions": [], "reason": reason}, record, hyps
    return "plan", None, record, hyps


def _plan_output(result: PlanResult, record: dict[str, Any], number: int | None,
                 limits: Limits) -> tuple[str, dict[str, Any]]:
    out = result.to_record(record.get("id"))
    for key in ("reason", "note"):
        if key in out:
            out[key] = truncate(out[key], limits.max_reason_chars)
    try:
        dumps_strict(out)
    except (ValueError, RecursionError):  # e.g. a lone surrogate in a map name that the plan repeats
        return "unreadable", _unreadable(number, "the plan repeats text that is not valid Unicode", record, limits)
    return ("planned" if out["actions"] else "refused"), out


def plan_records(planner: Planner, lines: Iterable[bytes | str], progress: bool = True,
                 limits: Limits | None = None, summary: BatchSummary | None = None,
                 chunk: int = 64) -> Iterator[dict[str, Any]]:
    """One output record per non-blank line of `lines` (numbered from 1), in input order, counted into
    `summary`; readable lines go to the planner's batch method `chunk` at a time (the LLM batches them)."""
    limits = limits or default_limits()
    summary = summary if summary is not None else BatchSummary()
    numbered = [(number, _skip_bom(raw) if number == 1 else raw) for number, raw in enumerate(lines, 1)]
    numbered = [(number, raw) for number, raw in numbered if not is_blank(raw)]
    with tqdm(total=len(numbered), desc=f"planning ({planner.name})", disable=not progress) as bar:
        for start in range(0, len(numbered), chunk):
            read = [(number, *_read_line(raw, number, limits)) for number, raw in numbered[start:start + chunk]]
            todo = [(hyps, record.get("map")) for _, _, out, record, hyps in read if out is None]
            results = iter(plan_many(planner, todo))
            for number, kind, out, record, _ in read:
                if out is None:
                    result = next(results)
                    if result is None:
                        kind, out = "unreadable", _unreadable(number, TOO_DEEP, record, limits)
                    else:
                        kind, out = _plan_output(result, record, number, limits)
                summary.lines += 1
                setattr(summary, kind, getattr(summary, kind) + 1)
                yield out
            bar.update(len(read))


def read_request(raw: bytes | str, limits: Limits) -> tuple[str, dict[str, Any] | None, dict[str, Any] | None,
                                                         list[str]]:
    """One request that is no line of a file (an HTTP body, voiceplan.serve), read, checked and refused exactly
    as a line is, its reason without a line number: (kind, output record or None when it still needs planning,
    the input record, its hypotheses)."""
    return _read_line(_skip_bom(raw), None, limits)


def request_output(result: PlanResult | None, record: dict[str, Any], limits: Limits) -> tuple[str, dict[str, Any]]:
    """(kind, output record) of a request `read_request` passed, from its `plan_many` result (None: nested too
    deeply for the planner), as a planned line's."""
    if result is None:
        return "unreadable", _unreadable(None, TOO_DEEP, record, limits)
    return _plan_output(result, record, None, limits)


def _skip_bom(raw: bytes | str) -> bytes | str:
    """The first line without a byte-order mark: it says the file is UTF-8, which is what we read anyway."""
    return raw.removeprefix(BOM) if isinstance(raw, bytes) else raw.removeprefix("\ufeff")


def read_lines(input_path: str | os.PathLike[str]) -> list[bytes]:
    """The lines of `input_path` (`-`: stdin) as bytes, each decoded later on its own. Read before the
    planner is built, so a missing file is reported before a model spends seconds loading."""
    return read_bytes(input_path).split(b"\n")


def write_plans(planner: Planner, lines: list[bytes], output_path: str | os.PathLike[str],
                progress: bool = True, limits: Limits | None = None) -> BatchSummary:
    """Plan `lines` (from read_lines) into `output_path` (`-`: stdout, else atomically)."""
    summary = BatchSummary()
    with open_output(output_path) as fh:
        for rec in plan_records(planner, lines, progress, limits, summary):
            fh.write(dumps_strict(rec) + "\n")
    return summary


def plan_file(planner: Planner, input_path: str | os.PathLike[str], output_path: str | os.PathLike[str],
              progress: bool = True, limits: Limits | None = None) -> BatchSummary:
    """Plan every line of `input_path` (`-`: stdin) into `output_path` (`-`: stdout, else atomically)."""
    return write_plans(planner, read_lines(input_path), output_path, progress, limits)


__all__ = ["BOM", "BadLine", "BatchSummary", "hypotheses_of", "plan_file", "plan_records", "read_lines",
           "read_request", "request_output", "write_plans"]
