"""`dvc repro`, with one group of independent stages run side by side, each on its share of the cores.

Why: `dvc repro` runs one stage at a time, and the LLM's evaluation points (hours of planning at the full
sizes) are independent of each other. On a 2-core machine two one-thread planners plan 1.21x the commands
of one two-thread planner (README, "Threads"), and a one-thread process does not stall in a thread barrier
when something else holds a core. DVC supports this itself: it releases the repository lock while a stage's
command runs (dvc.stage.run.unlocked_repo) and guards each stage's deps and outs with its read/write lock,
so `dvc repro --single-item STAGE` may run for independent stages at once; every run records its own
entry in dvc.lock, as a sequential `dvc repro` would.

The three phases:
1. `dvc repro` of what the group's stale stages depend on (training, data), one at a time as usual;
2. the group's stale stages, `jobs` at a time, each with `cores // jobs` threads (OMP_NUM_THREADS and
   friends; a stage whose config leaves `threads` unset takes torch's default, which follows them);
3. `dvc repro` of everything, which finds the group up to date and runs the rest (the report).

A stage's result does not depend on its thread count (decoding.threads is a speed-only setting: the
planning determinism test plans with 1 and 2 threads). The group is, by default, every stage that plans
with the LLM (its command sets `eval.planner=llm`: the evaluate_llm_untrained / evaluate_llm_* / evaluate_llm_spoken
matrices), or the dvc.yaml names given with `--group`. Usage: `python -m voiceplan.runner.parallel --jobs 2`
(what `make repro` runs), `--dry` to list what would run side by side.
"""
from __future__ import annotations

import argparse
import contextlib
import os
import subprocess
import sys
from collections.abc import Collection, Iterable, Sequence
from concurrent.futures import ThreadPoolExecutor
from dataclasses import dataclass
from pathlib import Path
from typing import Any

THREAD_VARIABLES = ("OMP_NUM_THREADS", "MKL_NUM_THREADS", "OPENBLAS_NUM_THREADS")
# What marks a stage that plans with the LLM: its command (dvc.yaml's evaluation matrices) sets the planner.
LLM_PLANNING = "eval.planner=llm"


@dataclass(frozen=True)
class ReproPlan:
    """What the three phases run: the group's upstream stages (phase 1) and its stale stages (phase 2)."""

    upstream: list[str]
    group: list[str]


def base_name(address: str) -> str:
    """A stage's dvc.yaml name: `evaluate_llm_wer` for the matrix item `evaluate_llm_wer@lora-gpsr2024_seen-0.0`."""
    return address.split(":")[-1].split("@")[0]


def in_group(stage: Any, group: Collection[str] | None) -> bool:
    """Whether a DVC stage belongs to the group: its dvc.yaml name is in `group`, or (None) it plans with the LLM."""
    if group is None:
        return LLM_PLANNING in str(getattr(stage, "cmd", "") or "")
    return base_name(stage.addressing) in group


def plan_repro(root: Path, group: Iterable[str] | None = None) -> ReproPlan:
    """The stale stages of the group (`in_group`; matrix items count by their stage's name) and the stages
    outside it that they depend on, read from DVC's own status and stage graph."""
    import networkx as nx
    from dvc.repo import Repo

    names = None if group is None else set(group)
    with contextlib.chdir(root), Repo() as repo:   # stages are addressed relative to the working directory
        stale = set(repo.status())
        graph = repo.index.graph
        members = {stage for stage in graph if in_group(stage, names)}
        stale_members = sorted(stage.addressing for stage in members if stage.addressing in stale)
        upstream = {dep.addressing for stage in members if stage.addressing in stale
                    for dep in nx.descendants(graph, stage) if dep not in members}
    return ReproPlan(upstream=sorted(upstream), group=stale_members)


def thread_env(jobs: int, cores: int | None = None) -> dict[str, str]:
    """The environment of one of `jobs` side-by-side stages: the machine's cores shared out, at least one."""
    threads = max(1, (cores or os.cpu_count() or 1) // jobs)
    return {**os.environ, **{name: str(threads) for name in THREAD_VARIABLES}}


def dvc(args: Sequence[str], root: Path, env: dict[str, str] | None = None) -> int:
    """One `dvc` command in `root` with this interpreter's DVC; its exit status."""
    return subprocess.call([sys.executable, "-m", "dvc", *args], cwd=root, env=env)


def run_side_by_side(stages: Sequence[str], root: Path, jobs: int) -> list[str]:
    """`dvc repro --single-item` for each stage, `jobs` at a time; the stages that failed."""
    env = thread_env(jobs)

    def one(stage: str) -> tuple[str, int]:
        return stage, dvc(["--wait-for-lock", "repro", "--single-item", stage], root, env)

    with ThreadPoolExecutor(max_workers=jobs) as pool:
        return [stage for stage, status in pool.map(one, stages) if status != 0]


def repro(root: Path, group: Sequence[str] | None, jobs: int, dry: bool = False) -> int:
    """The three phases (module docstring); an exit status, non-zero as soon as a phase fails."""
    plan = plan_repro(root, group)
    what = ", ".join(group) if group else f"the stages planning with the LLM ({LLM_PLANNING})"
    print(f"parallel repro: {len(plan.group)} stale stage(s) of {what} to run {jobs} at a time"
          f" after {len(plan.upstream)} upstream stage(s)", flush=True)
    if dry:
        for stage in plan.group:
            print(f"  {stage}")
        return 0
    if plan.upstream:
        if (status := dvc(["repro", *plan.upstream], root)) != 0:
            return status
        plan = plan_repro(root, group)   # what phase 1 ran may have left group stages up to date (or not)
    failed = run_side_by_side(plan.group, root, jobs)
    if failed:
        print(f"parallel repro: {len(failed)} stage(s) failed: {', '.join(failed)}", file=sys.stderr)
        return 1
    return dvc(["repro"], root)


def main(argv: Sequence[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--jobs", type=int, default=2, help="stages of the group at once (default 2)")
    parser.add_argument("--group", nargs="+", help="dvc.yaml stage names run side by side (default: the stages"
                        f" whose command sets {LLM_PLANNING})")
    parser.add_argument("--root", type=Path, default=Path.cwd(), help="the repository (default: here)")
    parser.add_argument("--dry", action="store_true", help="list the group's stale stages; run nothing")
    args = parser.parse_args(argv)
    if args.jobs < 1:
        parser.error("--jobs must be at least 1")
    return repro(args.root, args.group, args.jobs, args.dry)


if __name__ == "__main__":
    raise SystemExit(main())
