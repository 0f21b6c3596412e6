"""Which training commands are held out as the early-stopping dev slice, and the partition by command.

It sits here, below the LLM code, because two consumers must agree on it: training (voiceplan.training.data:
the dev slice leaves the training set) and the retrieval few-shot planner (voiceplan.llm.fewshot: its pool is
the training set, so a dev command is never its own example). The choice is a fixed, seeded share of the
training *commands*; every copy of a dev command (noisy, catastrophic, clean) goes with it.
"""
from __future__ import annotations

import random
from collections import defaultdict
from collections.abc import Sequence

from voiceplan.datasets.example import Example

CATASTROPHIC_SUFFIX = "#catastrophic"


def base_id(example_id: str) -> str:
    """The id of the command an example was made from (a catastrophic copy names its source)."""
    return example_id.split("#", 1)[0]


def is_catastrophic(example: Example) -> bool:
    """A catastrophic copy: garbled hypotheses whose target is the empty plan."""
    return example.id.endswith(CATASTROPHIC_SUFFIX)


def choose_dev_ids(examples: Sequence[Example], per_split: int, seed: int) -> list[str]:
    """`per_split` command ids from each training split, drawn with `seed` (sorted, so the choice is stable).

    Only commands with a non-catastrophic copy are candidates; their catastrophic copies come along. Candidates
    are commands (`base_id`), so a training file with several copies of a command (renamed arenas, phrasings,
    recognised speech: stage training_data) draws among its commands, and all of a command's copies go together.
    """
    by_split: dict[str, list[str]] = defaultdict(list)
    for example in examples:
        if not is_catastrophic(example):
            by_split[example.split].append(base_id(example.id))
    rng = random.Random(seed)
    chosen: list[str] = []
    for split in sorted(by_split):
        ids = sorted(set(by_split[split]))
        chosen.extend(rng.sample(ids, min(per_split, len(ids))))
    return sorted(chosen)


def partition(examples: Sequence[Example], dev_ids: Sequence[str]) -> tuple[list[Example], list[Example]]:
    """(training examples, dev examples), in file order: an example is dev when its command is."""
    held = set(dev_ids)
    train = [e for e in examples if base_id(e.id) not in held]
    dev = [e for e in examples if base_id(e.id) in held]
    return train, dev
