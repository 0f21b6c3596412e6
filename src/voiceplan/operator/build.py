"""Build operator splits: re-say source examples with a template set, keep their ground truth, and keep the
held-out commands out of everything a planner is trained on."""
from __future__ import annotations

import random
from collections import Counter
from collections.abc import Iterable
from typing import Any

from voiceplan.arenas.model import Arena
from voiceplan.datasets.example import Example
from voiceplan.operator.paraphrase import TemplateSet, normalise_command, paraphrase


def resay(sources: Iterable[Example], templates: TemplateSet, arena: Arena, split: str, seed: int,
          forbidden: set[str] | None = None, max_tries: int = 5) -> tuple[list[Example], dict[str, Any]]:
    """Each source example said once in `templates`' style, as split `split`.

    The plan, goals, world and map are the source's, so the ground truth still simulates. A rendering whose
    normalised command is in `forbidden` (training commands, for the held-out splits) or already in this
    split is drawn again, up to `max_tries` times; examples no core can say, or still colliding, are
    dropped and counted. Every draw comes from an RNG seeded by (seed, template set, source id).
    """
    forbidden = forbidden or set()
    said: set[str] = set()
    out: list[Example] = []
    dropped: Counter[str] = Counter()
    phenomena: Counter[str] = Counter()
    redrawn = 0
    for source in sources:
        rng = random.Random(f"{seed}/{templates.name}/{split}/{source.id}")
        for attempt in range(max_tries):
            result = paraphrase(source, templates, arena, rng)
            if result is None:
                dropped[f"no {templates.name} template: {source.source}/{source.task_type}"] += 1
                break
            key = normalise_command(result.command)
            if key in forbidden or key in said:
                redrawn += 1
                continue
            said.add(key)
            phenomena.update(result.phenomena)
            out.append(source.model_copy(update={
                "id": f"{split}/{len(out):04d}", "split": split, "command": result.command,
                "paraphrase": {"of": source.id, "original": source.command, "templates": templates.name,
                               "core": result.core, "phenomena": list(result.phenomena)},
            }))
            break
        else:
            dropped["same as a training or earlier command"] += 1
    report = {"split": split, "templates": templates.name, "arena": arena.name, "kept": len(out),
              "sources": len(out) + sum(dropped.values()), "redrawn": redrawn,
              "dropped": dict(sorted(dropped.items())), "phenomena": dict(sorted(phenomena.items())),
              "by_task_type": dict(sorted(Counter(f"{e.source}/{e.task_type}" for e in out).items()))}
    return out, report


def normalised_commands(examples: Iterable[Example]) -> set[str]:
    """Commands as the leak check compares them (also each ASR hypothesis, if any)."""
    keys = set()
    for example in examples:
        keys.add(normalise_command(example.command))
        keys.update(normalise_command(h) for h in example.hypotheses or [])
    return keys
