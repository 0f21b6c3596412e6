"""Generates a split of commands with ground truth: the `generate_commands` stage's library half."""
from __future__ import annotations

import random
from collections import Counter
from collections.abc import Callable
from typing import Any

from tqdm import tqdm

from voiceplan.arenas.model import Arena
from voiceplan.arenas.semantic_map import semantic_map
from voiceplan.commands.builder import NotExecutable, WorldBuilder
from voiceplan.commands.registry import REGISTRY, TaskContext, task_kinds
from voiceplan.datasets.example import Example

# A check returns None when the example is acceptable, else the reason to drop it.
Check = Callable[[Example], str | None]


def generate_split(family: str, arena: Arena, n: int, seed: int, split: str,
                   map_omit_share: float = 0.0, check: Check | None = None,
                   max_attempts: int | None = None, progress: bool = True) -> tuple[list[Example], dict[str, Any]]:
    """`n` examples of `family` in `arena`, task kinds in round-robin so every kind is covered.

    Each attempt gets its own RNG derived from (seed, family, split, attempt), so an example does not
    change when another kind's generator changes. Commands that cannot be made executable (the task
    raises NotExecutable, or `check` rejects the example) and duplicates are dropped and counted.
    """
    kinds = task_kinds(family)
    examples: list[Example] = []
    dropped: Counter[str] = Counter()
    seen_commands: set[str] = set()
    max_attempts = max_attempts or 5 * n + 20
    attempt = 0
    bar = tqdm(total=n, desc=f"{split}", disable=not progress, leave=False)
    while len(examples) < n and attempt < max_attempts:
        kind = kinds[attempt % len(kinds)]
        rng = random.Random(f"{seed}/{family}/{split}/{attempt}")
        attempt += 1
        ctx = TaskContext(arena=arena, rng=rng, builder=WorldBuilder(arena, rng))
        try:
            sample = REGISTRY[family][kind](ctx)
        except NotExecutable as exc:
            dropped[f"not executable: {exc}"] += 1
            continue
        if sample.command in seen_commands:
            dropped["duplicate command"] += 1
            continue
        example = Example(
            id=f"{split}/{len(examples):04d}", source=family, split=split, task_type=kind,
            command=sample.command, frame=sample.frame, plan=sample.plan, goals=sample.goals,
            world=sample.world, map=semantic_map(sample.world, map_omit_share, rng),
        )
        reason = check(example) if check else None
        if reason:
            dropped[f"rejected: {reason}"] += 1
            continue
        seen_commands.add(sample.command)
        examples.append(example)
        bar.update(1)
    bar.close()
    report = {"family": family, "split": split, "arena": arena.name, "kept": len(examples),
              "attempts": attempt, "dropped": dict(sorted(dropped.items())),
              "by_task_type": dict(sorted(Counter(e.task_type for e in examples).items()))}
    return examples, report
