"""Diverse beam search (Vijayakumar et al. 2016, "Diverse Beam Search", arXiv:1610.02424).

The beams are split into G groups decoded in lock-step. At each time step the groups choose their
tokens one after the other; group g ranks its candidates by

    log p(y_1..t)  -  lambda * (number of times earlier groups chose the same token at step t)

(the paper's Hamming diversity term), while the score it carries forward stays the true log-probability.
Each group keeps its best finished hypothesis, so the search returns up to G alternatives that differ
by construction rather than near-copies of one beam.

The search is model-agnostic: `step` maps a batch of token prefixes to next-token log-probabilities.
voiceplan.asr.recognize supplies one backed by CTranslate2's Whisper decoder. An optional `token_class`
array makes the penalty count equivalence classes instead of raw ids, e.g. " Coat", "coat" and " coat"
as one word, so the diversity is not spent on casing and spacing that normalisation removes anyway.

Deviations from the paper, both following common implementations: an end-of-sequence choice is never
penalised and does not penalise later groups; a group stops once it has `beams_per_group` finished
hypotheses (patience 1, as in CTranslate2's beam search).
"""
from __future__ import annotations

from collections.abc import Callable, Sequence
from dataclasses import dataclass, field

import numpy as np

Prefix = tuple[int, ...]
StepFn = Callable[[Sequence[Prefix], int], np.ndarray]


@dataclass(frozen=True)
class Hypothesis:
    """A finished (or length-capped) token sequence with its log-probability."""

    tokens: Prefix
    logprob: float
    group: int
    length_penalty: float = 1.0

    @property
    def score(self) -> float:
        """Length-normalised log-probability, as CTranslate2 ranks beams: the sum includes the
        end-of-sequence token's log-probability, the length does not count it."""
        length = max(1, len(self.tokens))
        return self.logprob / length**self.length_penalty


@dataclass
class _Group:
    index: int
    beams: list[tuple[Prefix, float]] = field(default_factory=lambda: [((), 0.0)])
    finished: list[Hypothesis] = field(default_factory=list)
    done: bool = False


def diverse_beam_search(
    step: StepFn,
    *,
    eos_id: int,
    num_groups: int = 4,
    beams_per_group: int = 1,
    diversity_penalty: float = 1.0,
    max_new_tokens: int = 128,
    length_penalty: float = 1.0,
    token_class: np.ndarray | None = None,
) -> list[list[Hypothesis]]:
    """Run diverse beam search; returns each group's hypotheses, best (by `score`) first.

    `step(prefixes, t)` must return an array [len(prefixes), vocab] of log-probabilities for the token
    after each prefix (-inf for forbidden tokens); `t` is the prefix length. Prefixes shared by several
    beams are sent once.
    """
    if num_groups < 1 or beams_per_group < 1:
        raise ValueError("diverse beam search needs at least one group of at least one beam")
    groups = [_Group(g) for g in range(num_groups)]
    for t in range(max_new_tokens):
        active = [g for g in groups if not g.done]
        if not active:
            break
        prefixes = sorted({prefix for g in active for prefix, _ in g.beams})
        logprobs = np.asarray(step(prefixes, t), dtype=np.float64)
        row_of = {prefix: i for i, prefix in enumerate(prefixes)}
        vocab = logprobs.shape[1]
        classes = _classes_for(token_class, vocab)
        n_classes = int(classes.max()) + 1
        chosen = np.zeros(n_classes, dtype=np.float64)  # class -> times chosen by earlier groups at step t
        for group in active:
            rows = np.stack([logprobs[row_of[prefix]] for prefix, _ in group.beams])
            cum = np.array([lp for _, lp in group.beams])[:, None] + rows
            penalty = diversity_penalty * chosen[classes]
            penalty[eos_id] = 0.0
            ranked = cum - penalty[None, :]
            order = np.argsort(-ranked, axis=None, kind="stable")[: 2 * beams_per_group]
            next_beams: list[tuple[Prefix, float]] = []
            for rank, flat in enumerate(order):
                b, token = divmod(int(flat), vocab)
                logprob = float(cum[b, token])
                if not np.isfinite(logprob):
                    break
                prefix = group.beams[b][0]
                if token == eos_id:
                    if rank < beams_per_group:
                        group.finished.append(Hypothesis(prefix, logprob, group.index, length_penalty))
                    continue
                next_beams.append((prefix + (token,), logprob))
                if len(next_beams) == beams_per_group:
                    break
            for prefix, _ in next_beams:
                chosen[classes[prefix[-1]]] += 1.0
            group.beams = next_beams
            group.done = len(group.finished) >= beams_per_group or not next_beams
    for group in groups:  # length cap reached: unfinished beams count as they stand
        if not group.finished:
            group.finished = [Hypothesis(p, lp, group.index, length_penalty) for p, lp in group.beams]
        group.finished.sort(key=lambda h: -h.score)
    return [g.finished for g in groups]


def _classes_for(token_class: np.ndarray | None, vocab: int) -> np.ndarray:
    """`token_class` covering the whole vocabulary; ids beyond it (padding rows) get classes of their own."""
    if token_class is None:
        return np.arange(vocab)
    if token_class.size >= vocab:
        return token_class[:vocab]
    start = int(token_class.max()) + 1
    return np.concatenate([token_class, np.arange(start, start + vocab - token_class.size)])
