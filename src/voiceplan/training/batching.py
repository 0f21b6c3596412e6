"""Micro-batches whose examples share a prompt prefix, so the prefix is computed once per micro-batch.

Every training prompt of one arena (one ALFRED scene) starts with the same system text and semantic map,
about 390 of about 690 tokens with SmolLM2. `PrefixBatchSampler` draws each micro-batch from one such group
(`group_keys`: one key per example, equal keys mean an equal prompt start), so `voiceplan.training.loss` runs
the shared tokens once at batch 1 and only the rows' own tokens at batch size. Within a group the examples
are shuffled, then sorted by length inside windows of `window` micro-batches, which keeps the right padding
of the per-row part small without making the order predictable; the micro-batches of all groups are then
shuffled together. The order is a pure function of (seed, epoch), so a resumed run skips exactly the batches
it had already trained on.
"""
from __future__ import annotations

import random
from collections import defaultdict
from collections.abc import Hashable, Iterator, Sequence


class PrefixBatchSampler:
    """A torch batch sampler: lists of dataset indices, each list from one prefix group (see module doc)."""

    def __init__(self, group_keys: Sequence[Hashable], lengths: Sequence[int], batch_size: int, *, seed: int,
                 window: int = 4) -> None:
        if len(group_keys) != len(lengths):
            raise ValueError(f"{len(group_keys)} group keys for {len(lengths)} examples")
        self.batch_size = int(batch_size)
        self.lengths = list(lengths)
        self.seed = int(seed)
        self.window = max(1, int(window))
        self.epoch = 0
        groups: dict[Hashable, list[int]] = defaultdict(list)
        for index, key in enumerate(group_keys):
            groups[key].append(index)
        self.groups = [groups[k] for k in sorted(groups, key=str)]

    def set_epoch(self, epoch: int) -> None:
        self.epoch = int(epoch)

    def batches(self, epoch: int) -> list[list[int]]:
        rng = random.Random(self.seed * 1_000_003 + epoch)
        out: list[list[int]] = []
        for members in self.groups:
            order = list(members)
            rng.shuffle(order)
            span = self.batch_size * self.window
            for start in range(0, len(order), span):
                window = sorted(order[start:start + span], key=lambda i: self.lengths[i])
                out += [window[k:k + self.batch_size] for k in range(0, len(window), self.batch_size)]
        rng.shuffle(out)
        return out

    def __iter__(self) -> Iterator[list[int]]:
        return iter(self.batches(self.epoch))

    def __len__(self) -> int:
        return sum(-(-len(g) // self.batch_size) for g in self.groups)


def padding_share(batches: Sequence[Sequence[int]], lengths: Sequence[int]) -> float:
    """Pad tokens / all tokens when each batch is right-padded to its longest row."""
    total = padded = 0
    for batch in batches:
        width = max(lengths[i] for i in batch)
        total += width * len(batch)
        padded += sum(width - lengths[i] for i in batch)
    return padded / total if total else 0.0
