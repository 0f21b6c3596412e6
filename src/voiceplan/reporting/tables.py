"""Markdown tables for reports/tables (readable on GitHub and in a terminal)."""
from __future__ import annotations

from collections.abc import Mapping, Sequence
from pathlib import Path
from typing import Any

from voiceplan.io import write_text


def _cell(value: Any) -> str:
    if isinstance(value, float):
        return f"{value:.3f}"
    return "" if value is None else str(value)


def markdown_table(rows: Mapping[str, Mapping[str, Any]], columns: Sequence[str], first: str = "split") -> str:
    lines = ["| " + " | ".join([first, *columns]) + " |", "|" + "---|" * (len(columns) + 1)]
    for name, row in rows.items():
        lines.append("| " + " | ".join([name, *(_cell(row.get(c)) for c in columns)]) + " |")
    return "\n".join(lines) + "\n"


def write_markdown(path: str | Path, title: str, sections: Sequence[tuple[str, str]]) -> Path:
    """A titled markdown file of (heading, table) sections, written atomically."""
    parts = [f"# {title}\n"]
    for heading, table in sections:
        parts.append(f"\n## {heading}\n\n{table}")
    write_text(path, "".join(parts))
    return Path(path)
