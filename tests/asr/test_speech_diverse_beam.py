"""Diverse beam search on a toy language model (voiceplan.asr.diverse_beam)."""
from __future__ import annotations

import math

import numpy as np
import pytest

from voiceplan.asr.diverse_beam import diverse_beam_search

EOS = 0
# A toy model over tokens {0: eos, 1: a, 2: b, 3: c, 4: A (reads like a)}: after max_len tokens eos
# is certain; before, the preferences are a > A > b > c.
PREFS = np.log(np.array([1e-9, 0.5, 0.15, 0.1, 0.25]))


def toy_step(max_len: int = 2):
    calls = []

    def step(prefixes, t):
        calls.append(list(prefixes))
        rows = []
        for p in prefixes:
            assert len(p) == t
            if len(p) >= max_len:
                row = np.full(5, -np.inf)
                row[EOS] = 0.0
            else:
                row = PREFS.copy()
            rows.append(row)
        return np.stack(rows)

    return step, calls


def test_without_penalty_every_group_is_the_same_beam_search():
    step, _ = toy_step()
    groups = diverse_beam_search(step, eos_id=EOS, num_groups=3, beams_per_group=1, diversity_penalty=0.0)
    assert [g[0].tokens for g in groups] == [(1, 1)] * 3
    assert groups[0][0].logprob == pytest.approx(2 * math.log(0.5))


def test_hamming_penalty_makes_later_groups_choose_other_tokens():
    step, calls = toy_step()
    groups = diverse_beam_search(step, eos_id=EOS, num_groups=3, beams_per_group=1, diversity_penalty=10.0)
    assert [g[0].tokens for g in groups] == [(1, 1), (4, 4), (2, 2)]
    # scores stay true log-probabilities (the penalty only ranks candidates)
    assert groups[1][0].logprob == pytest.approx(2 * math.log(0.25))
    assert all(len(c) == len(set(c)) for c in calls)  # shared prefixes are scored once


def test_token_classes_share_the_penalty():
    step, _ = toy_step()
    classes = np.array([0, 1, 2, 3, 1])  # "A" reads like "a"
    groups = diverse_beam_search(step, eos_id=EOS, num_groups=3, beams_per_group=1, diversity_penalty=10.0,
                                 token_class=classes)
    assert [g[0].tokens for g in groups] == [(1, 1), (2, 2), (3, 3)]


def test_small_penalty_only_moves_close_calls():
    step, _ = toy_step()
    # log(0.5) - log(0.15) = 1.2: a penalty of 0.5 is not enough to leave "a" for "b"
    groups = diverse_beam_search(step, eos_id=EOS, num_groups=2, beams_per_group=1, diversity_penalty=0.5,
                                 token_class=np.array([0, 1, 2, 3, 1]))
    assert groups[1][0].tokens == (1, 1)


def test_groups_of_two_beams_return_their_hypotheses_best_first():
    step, _ = toy_step()
    groups = diverse_beam_search(step, eos_id=EOS, num_groups=2, beams_per_group=2, diversity_penalty=10.0)
    assert len(groups) == 2 and all(len(g) == 2 for g in groups)
    for g in groups:
        assert g[0].score >= g[1].score
    # step 0: group 1 keeps a and A, so the penalised group 2 keeps b and c (and never meets group 1)
    assert groups[0][0].tokens == (1, 1)
    assert {h.tokens[0] for h in groups[1]} <= {2, 3}
    assert not {h.tokens for h in groups[0]} & {h.tokens for h in groups[1]}


def test_length_cap_keeps_unfinished_beams():
    step, _ = toy_step(max_len=100)
    groups = diverse_beam_search(step, eos_id=EOS, num_groups=2, beams_per_group=1, max_new_tokens=3)
    assert [len(g[0].tokens) for g in groups] == [3, 3]


def test_rejects_empty_search():
    step, _ = toy_step()
    with pytest.raises(ValueError):
        diverse_beam_search(step, eos_id=EOS, num_groups=0)
