"""Bounds on the work one input can cause in the command-line tools and planners, from conf/limits/default.yaml.

Why: a command-line tool reads whatever a user or a script hands it; without bounds a 10,000-hypothesis
line, a 20,000-word command or a map of 10,000 rooms costs minutes, gigabytes and megabytes of reason text.
The defaults live in conf/ (the Hydra `limits` group) so they are configured like every other knob; the
first four are also CLI options. voiceplan.planners.request applies the planner ones.
"""
from __future__ import annotations

import argparse
from dataclasses import dataclass, fields
from functools import lru_cache
from typing import Any

import yaml


@dataclass(frozen=True)
class Limits:
    max_chars: int = 10000
    max_hypotheses: int = 16
    max_words: int = 500
    max_word_chars: int = 64
    max_reason_chars: int = 1000
    max_rooms: int = 64
    max_names_per_room: int = 512
    max_name_chars: int = 100
    max_input_chars: int = 12000
    max_prompt_tokens: int = 4096
    max_id_chars: int = 1000


@lru_cache(maxsize=1)
def default_limits() -> Limits:
    """conf/limits/default.yaml when the conf/ folder is found, else the built-in values above."""
    from voiceplan.paths import conf_dir

    try:
        path = conf_dir() / "limits" / "default.yaml"
        with open(path, encoding="utf-8") as fh:
            data = yaml.safe_load(fh) or {}
    except (OSError, yaml.YAMLError):
        return Limits()
    known = {f.name for f in fields(Limits)}
    return Limits(**{k: int(v) for k, v in data.items() if k in known})


def kind_of(value: Any) -> str:
    """What a JSON or YAML value is, in the words a reason uses ("a number", "a list", "an empty string")."""
    if isinstance(value, str) and not value.strip():
        return "an empty string" if not value else "a string of only whitespace"
    return {type(None): "null", bool: "a boolean", int: "a number", float: "a number", str: "a string",
            list: "a list"}.get(type(value), "an object")


def name_problem(value: Any, limits: Limits | None = None) -> str | None:
    """Why `value` cannot be a name (of a room, a place, an object, a person), or None: the one rule a map's
    names (voiceplan.planners.request) and an arena's (voiceplan.arenas.model) follow. A name is a string with
    a non-blank character, of valid Unicode (a lone surrogate cannot be written as UTF-8: the plan or the
    grammar that repeats it would fail later), within `max_name_chars` (None: no length bound)."""
    if not isinstance(value, str) or not value.strip():
        return f"must be a non-empty string, got {kind_of(value)}"
    if limits is not None and len(value) > limits.max_name_chars:
        return (f"has {len(value)} characters, over the limit of {limits.max_name_chars} "
                "(max_name_chars in conf/limits)")
    try:
        value.encode("utf-8")
    except UnicodeEncodeError:
        return "holds a lone surrogate (\\ud800-\\udfff), not valid Unicode"
    return None


def truncate(text: str, limit: int) -> str:
    """`text` cut to at most `limit` characters, saying so, so echoed input cannot grow a reason without bound.

    The middle goes: a reason's start says where parsing stopped and its end what went wrong there. The
    marker counts against the limit (`--max-reason-chars 40` means 40); a limit too small for the marker
    and some text keeps just the start.
    """
    if len(text) <= limit:
        return text
    marker = f" ... ({len(text)} characters truncated) ... "  # an upper bound on the marker's own length
    room = limit - len(marker)
    if room < 12:
        return text[:limit]
    head, tail = (2 * room) // 3, room // 3
    cut = len(text) - head - tail
    return f"{text[:head]} ... ({cut} characters truncated) ... {text[len(text) - tail:] if tail else ''}"


def positive_int(value: str) -> int:
    """argparse type: an integer >= 1."""
    try:
        n = int(value)
    except ValueError:
        raise argparse.ArgumentTypeError(f"not an integer: {value!r}") from None
    if n < 1:
        raise argparse.ArgumentTypeError(f"must be >= 1, got {n}")
    return n
