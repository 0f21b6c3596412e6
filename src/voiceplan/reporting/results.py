"""reports/results.md: our numbers beside the paper's, with model, profile, sample sizes, date and machine."""
from __future__ import annotations

import os
import platform
from collections.abc import Mapping, Sequence
from datetime import datetime, timezone
from pathlib import Path
from typing import Any

from voiceplan.io import write_text
from voiceplan.reporting.intervals import wilson
from voiceplan.reporting.measured import Measured
from voiceplan.reporting.paper import Comparison
from voiceplan.reporting.tables import markdown_table


def machine() -> str:
    """Where the numbers were measured: OS, CPU architecture and count (and the GPU when nvidia-smi says)."""
    import shutil
    import subprocess

    gpu = ""
    if shutil.which("nvidia-smi"):
        out = subprocess.run(["nvidia-smi", "--query-gpu=name", "--format=csv,noheader"], capture_output=True,
                             text=True)
        gpu = f", GPU {out.stdout.strip().splitlines()[0]}" if out.returncode == 0 and out.stdout.strip() else ""
    return f"{platform.system()} {platform.machine()}, {os.cpu_count()} CPUs{gpu}"


def _pct(value: float | None, unit: str = "%") -> str:
    if value is None:
        return "-"
    return f"{100 * value:.1f} %" if unit == "%" else f"{100 * value:.1f} points"


def _sources(files: Sequence[str]) -> str:
    """The files read, relative to the cwd, the eval points collapsed to their folders."""
    shown: dict[str, int] = {}
    for name in files:
        path = Path(name)
        rel = path.relative_to(Path.cwd()) if path.is_absolute() and path.is_relative_to(Path.cwd()) else path
        key = f"{rel.parent.as_posix()}/*.json" if rel.parent.parent.name == "eval" else rel.as_posix()
        shown[key] = shown.get(key, 0) + 1
    return ", ".join(f"`{k}`" + (f" ({n} points)" if n > 1 else "") for k, n in shown.items())


def _comparison_table(rows: Sequence[Comparison], reference: str = "paper", statement: bool = True) -> str:
    head = f"| result | {reference} | ours [95 % interval] | n (per split) | verdict |" + (" paper's statement |" if statement else "")
    lines = [head, "|---|---|---|---|---|" + ("---|" if statement else "")]
    for c in rows:
        paper = ("≈ " if c.approx else "") + _pct(c.paper, c.unit)
        if c.ours is None:
            ours, verdict = f"not yet produced (needs {c.missing})", "-"
        else:
            ours = _pct(c.ours, c.unit) + (f" {c.interval.text(100, 1)}" if c.interval else "")
            verdict = c.verdict or "-"
        lines.append(f"| {c.label} | {paper} | {ours} | {' / '.join(map(str, c.n)) or '-'} | {verdict} |"
                     + (f" {c.cite} |" if statement else ""))
    return "\n".join(lines) + "\n"


def with_intervals(rows: Mapping[str, Mapping[str, Any]], rates: Sequence[str]) -> dict[str, dict[str, Any]]:
    """Each rate cell as `0.250 [0.07, 0.59]`: the value and its 95 % Wilson interval on the row's n."""
    out: dict[str, dict[str, Any]] = {}
    for name, row in rows.items():
        cells = dict(row)
        for rate in rates:
            if isinstance(row.get(rate), (int, float)) and row.get("n"):
                cells[rate] = f"{float(row[rate]):.3f} {wilson(float(row[rate]), int(row['n'])).text()}"
        out[name] = cells
    return out


def write_results(path: str | Path, comparisons: Sequence[Comparison], measured: Measured,
                  figures: Mapping[str, Sequence[Mapping[str, Any]]], *, model: str, profile: str,
                  paper_model: str, figure_paths: Mapping[str, Path], clean_splits: Sequence[str],
                  operator_splits: Sequence[str], targets: Sequence[Comparison] = (),
                  targets_source: str = "") -> Path:
    """Every number here comes from `measured` (files the pipeline wrote) or the paper's data file; the
    splits give the order of the sample sizes and the operator rows."""
    # the day only: a rerun on the same machine and day writes the same bytes (DVC sees no change)
    now = datetime.now(timezone.utc).strftime("%Y-%m-%d")
    # the LLM's sample size where it planned a split, else the rule parser's (it plans every command)
    sizes = {split: int(m["n"]) for by_split in measured.by_planner(clean_splits).values()
             for split, m in by_split.items()}
    parts = [
        "# Results: ours beside the paper's\n",
        f"- Model: ours `{model}` (LLM rows), the paper's {paper_model}; profile `{profile}`.",
        f"- Measured {now} on {machine()}.",
        "- Sample sizes (clean splits): " + ", ".join(f"{s} {n}" for s, n in sizes.items()) + ".",
        "- Sources: " + _sources(measured.files) + "; the paper's numbers:"
        " `src/voiceplan/reporting/paper_results.yaml` (cited there).",
    ]
    if not measured.has_llm:
        parts.append("- **The LLM rows are not yet produced**: `reports/metrics/eval/llm-*` (stages "
                     "`evaluate_llm_untrained`, `evaluate_llm_*`) do not exist yet; the figures show the rule-based "
                     "baseline only.")
    parts += ["\n## The paper's stated results\n",
              "Each rate carries its 95 % Wilson interval (a drop: Newcombe's interval of a difference); a claim is "
              "reproduced when the paper's value lies inside our interval or, where higher is better, below it "
              "(`voiceplan.reporting.intervals`).\n", _comparison_table(comparisons)]
    if targets:
        parts += ["\n## Our targets for the shipped planner\n",
                  f"From {targets_source} (`src/voiceplan/reporting/targets.yaml`): *met* when ours is at or above "
                  "the target, *within the interval* when below it but the target lies inside our 95 % interval "
                  "(the sample cannot tell), else *missed*.\n",
                  _comparison_table(targets, reference="target", statement=False)]
    columns = {"fig3": ["n", "sr", "gc", "ec"], "fig4": ["n", "sr", "ec", "empty", "sr_or_empty"],
               "fig5": ["n", "sr", "ec", "invalid"]}
    titles = {"fig3": "Fig. 3: seen vs unseen", "fig4": "Fig. 4: under simulated ASR errors",
              "fig5": "Fig. 5: adaptation ablation"}
    keys = {"fig3": lambda r: f"{r['planner']} {r['split']}",
            "fig4": lambda r: (f"{r['planner']} {r['split']} spoken (measured WER {r['wer']:.3f})" if r.get("spoken")
                               else f"{r['planner']} {r['split']} WER {r['wer']:.1f}"),
            "fig5": lambda r: f"{r['planner']} {r['adaptation']}"}
    operator = measured.by_planner(operator_splits)
    if operator:
        parts.append("\n## Commands as people say them (held-out operator splits, `reports/metrics/eval/*/operator_*`)\n")
        columns_op = ["n", "sr", "action_success", "empty", "sr_or_empty"]
        parts.append(markdown_table(with_intervals({f"{planner} {split}": m for planner, by_split in operator.items()
                                                    for split, m in by_split.items()}, columns_op[1:]),
                                    columns_op, first="planner, split"))
    for name, rows in figures.items():
        parts.append(f"\n## {titles[name]} (`{figure_paths[name].name}`)\n")
        parts.append(markdown_table(with_intervals({keys[name](r): r for r in rows}, columns[name][1:]), columns[name],
                                    first="point") if rows else "No results yet.\n")
    write_text(path, "\n".join(parts) + "\n")
    return Path(path)
