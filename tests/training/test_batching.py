"""Prefix-grouped micro-batches: each from one group, every example once an epoch, a reproducible order."""
from __future__ import annotations

import pytest

from voiceplan.training.batching import PrefixBatchSampler, padding_share


def make(seed: int = 0, batch: int = 4) -> tuple[PrefixBatchSampler, list[str]]:
    keys = ["kitchen"] * 13 + ["office"] * 7 + ["alfred-1"] * 2
    lengths = [10 + (i * 7) % 23 for i in range(len(keys))]
    return PrefixBatchSampler(keys, lengths, batch, seed=seed), keys


def test_each_batch_is_one_group_and_each_example_appears_once():
    sampler, keys = make()
    batches = list(sampler)
    assert len(batches) == len(sampler) == 4 + 2 + 1
    assert all(len({keys[i] for i in b}) == 1 and 1 <= len(b) <= 4 for b in batches)
    assert sorted(i for b in batches for i in b) == list(range(len(keys)))


def test_the_order_is_a_function_of_seed_and_epoch():
    a, _ = make(seed=3)
    b, _ = make(seed=3)
    assert list(a) == list(b)
    a.set_epoch(1)
    assert list(a) != list(b)
    assert list(make(seed=4)[0]) != list(b)


def test_without_length_windows_the_composition_changes_too():
    keys = ["kitchen"] * 40
    sampler = PrefixBatchSampler(keys, [10] * 40, 4, seed=0, window=1)
    assert sorted(map(sorted, sampler.batches(0))) != sorted(map(sorted, sampler.batches(1)))


def test_length_windows_cut_padding():
    sampler, keys = make(batch=2)
    lengths = sampler.lengths
    grouped = padding_share(sampler.batches(0), lengths)
    plain = padding_share([list(range(i, min(i + 2, len(keys)))) for i in range(0, len(keys), 2)], lengths)
    assert 0.0 <= grouped < plain


def test_mismatched_inputs_are_refused():
    with pytest.raises(ValueError, match="group keys"):
        PrefixBatchSampler(["a"], [1, 2], 2, seed=0)
