"""`voiceplan simulate`: score a plans file against a dataset in the Petri-net simulator."""
from __future__ import annotations

import argparse
import sys
from typing import Any

from rich.console import Console
from rich.table import Table

from voiceplan.metric_table import METRICS


def register(subparsers: argparse._SubParsersAction) -> None:
    p = subparsers.add_parser(
        "simulate", help="execute plans in their world states and report action success, EC, SR, GC",
        description="Execute each example's plan in the Petri-net simulator and aggregate the metrics "
                    "per split and task type.",
        epilog="exit status: 0 scored; 1 scored, but the plans file has no usable line (every example then "
               "scores 'no plan') or some of its lines are unreadable (counted, skipped); 2 an error "
               "(missing or unreadable file, bad examples file): nothing scored.")
    p.add_argument("--plans", required=True, help="planner output, JSONL: {id, actions, reason} or {id, error}")
    p.add_argument("--examples", required=True, help="dataset, JSONL of Example records")
    p.add_argument("--output", help="write the metrics as JSON here (atomically)")
    p.add_argument("--scores", help="also write per-example scores and failure reasons as JSONL")
    p.add_argument("--no-progress", action="store_true", help="hide the progress bar")
    p.set_defaults(func=run)


def metrics_table(result: dict[str, Any]) -> Table:
    """Rows: overall, then each split, then each task type; columns: the metrics as percentages."""
    table = Table(title="Plan simulation")
    table.add_column("group", no_wrap=True)
    table.add_column("n", justify="right")
    for metric in METRICS:
        table.add_column(metric.label, justify="right")

    def row(name: str, m: dict[str, Any], end: bool = False) -> None:
        table.add_row(name, str(m["n"]), *(f"{100 * m[metric.name]:.1f}%" for metric in METRICS),
                      end_section=end)

    row("overall", result["overall"], end=True)
    for key, prefix in (("by_split", "split"), ("by_task_type", "task")):
        groups = result.get(key, {})
        for i, (name, m) in enumerate(groups.items()):
            row(f"{prefix}: {name}", m, end=i == len(groups) - 1)
    return table


def run(args: argparse.Namespace) -> int:
    from voiceplan.evaluation.plan_files import simulate_files

    result = simulate_files(args.plans, args.examples, out_json=args.output, scores_jsonl=args.scores,
                            progress=not args.no_progress)
    console = Console()
    if not console.is_terminal:  # a log or a pipe: no reason to wrap at 80 columns
        console = Console(width=max(console.width, 140))
    console.print(metrics_table(result))
    inputs = result["inputs"]
    notes = [f"{inputs[k]} {k.replace('_', ' ')}" for k in ("unmatched_plans", "unreadable_plan_lines",
                                                            "duplicate_plan_ids") if inputs[k]]
    if notes:
        console.print("[yellow]note:[/yellow] " + ", ".join(notes))
    if args.output:
        console.print(f"metrics written to {args.output}")
    if not inputs["n_plans"]:
        print(f"voiceplan simulate: warning: {args.plans} has no usable plan line: every example scored "
              "'no plan'", file=sys.stderr)
        return 1
    return 1 if inputs["unreadable_plan_lines"] else 0
