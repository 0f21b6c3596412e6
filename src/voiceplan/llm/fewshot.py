"""Retrieval few-shot examples: the k training commands most like the one to plan, with their plans.

The adaptations `fewshot` and `fewshot_gcd` prompt the *untrained* model with in-context examples chosen per
command, as LLM-Planner (Song et al., 2023) does with its kNN retriever over the training instructions: the
baseline that shows what fine-tuning buys over examples in the prompt. Similarity is scikit-learn's TF-IDF
(settings from `adaptation.fewshot`) and cosine similarity; nothing is learned beyond the vocabulary.

The pool is the training set only (`train.data` minus the early-stopping dev slice, voiceplan.datasets.dev_slice),
one shot per distinct command (its clean text and its plan; catastrophic copies, whose plan is empty, are not
examples), so no evaluation command is ever shown and one command is never shown twice.
"""
from __future__ import annotations

import functools
import re
from collections.abc import Mapping, Sequence
from pathlib import Path
from typing import Any, NamedTuple

from voiceplan.datasets.dev_slice import choose_dev_ids, is_catastrophic, partition
from voiceplan.datasets.example import Example
from voiceplan.plans.schema import Plan

_SPACE = re.compile(r"\s+")
# the knobs of `adaptation.fewshot` besides k, as TfidfVectorizer names them
VECTORIZER_KEYS = ("ngram_range", "sublinear_tf", "lowercase", "min_df", "analyzer")


class Shot(NamedTuple):
    """One in-context example: a training command and its plan (voiceplan.llm.prompt renders it)."""

    command: str
    plan: Plan


def command_key(command: str) -> str:
    """What makes two commands the same one (spacing and case aside)."""
    return _SPACE.sub(" ", command).strip().casefold()


class Retriever:
    """TF-IDF nearest neighbours over a pool of shots; `nearest` is deterministic (ties: pool order)."""

    def __init__(self, shots: Sequence[Shot], **vectorizer: Any) -> None:
        from sklearn.feature_extraction.text import TfidfVectorizer

        unknown = set(vectorizer) - set(VECTORIZER_KEYS)
        if unknown:
            raise ValueError(f"unknown few-shot retriever settings {sorted(unknown)}; known: k, "
                             f"{', '.join(VECTORIZER_KEYS)}")
        if "ngram_range" in vectorizer:
            vectorizer["ngram_range"] = tuple(int(n) for n in vectorizer["ngram_range"])
        seen: set[str] = set()
        self.shots: list[Shot] = []
        for shot in shots:           # one shot per command (the first in pool order): never the same one twice
            key = command_key(shot.command)
            if key and key not in seen:
                seen.add(key)
                self.shots.append(shot)
        if not self.shots:
            raise ValueError("the few-shot pool is empty: no training command with a plan")
        self.vectorizer = TfidfVectorizer(**vectorizer)
        try:
            self.matrix = self.vectorizer.fit_transform([s.command for s in self.shots])
        except ValueError as exc:    # e.g. "empty vocabulary": no word in any command
            raise ValueError(f"cannot index the few-shot pool: {exc}") from None

    def __len__(self) -> int:
        return len(self.shots)

    def scores(self, query: str) -> Any:
        """Cosine similarity of `query` to every shot (a numpy vector in pool order; zeros when no word is known)."""
        from sklearn.metrics.pairwise import cosine_similarity

        return cosine_similarity(self.vectorizer.transform([str(query or "")]), self.matrix).ravel()

    def nearest(self, query: str, k: int) -> list[Shot]:
        """The `k` most similar shots, most similar first. A query with no known word (empty, garbled) scores
        0 everywhere and still gets `k` shots, the first of the pool: the untrained model then at least sees
        the answer format, as it would with fixed examples."""
        import numpy as np

        if k <= 0:
            return []
        order = np.argsort(-self.scores(query), kind="stable")[:k]
        return [self.shots[int(i)] for i in order]


def shots_from_examples(examples: Sequence[Example]) -> list[Shot]:
    """Shots from training examples, in file order: the clean command and its plan; catastrophic copies and
    empty plans are left out (they teach refusal of garbled speech, not a plan for a command)."""
    return [Shot(e.command, e.plan) for e in examples if not is_catastrophic(e) and not e.plan.is_empty]


def training_shots(path: str | Path, *, dev_per_split: int, seed: int) -> list[Shot]:
    """The pool: the training file (stage inject_noise) without the dev slice training holds out (the same
    choice as voiceplan.training.data.load_training_data); a missing file names its stage."""
    from voiceplan.datasets.splits import load_examples

    if not Path(path).exists():
        raise FileNotFoundError(f"{path} is missing: run `dvc repro inject_noise` first (the few-shot pool)")
    examples = load_examples(path)
    train, _ = partition(examples, choose_dev_ids(examples, dev_per_split, seed))
    return shots_from_examples(train)


def fewshot_k(fewshot_cfg: Mapping[str, Any] | None) -> int:
    """How many shots per prompt (0 when the adaptation has no `fewshot` block)."""
    return int(fewshot_cfg.get("k", 3)) if fewshot_cfg else 0


def retriever_for(fewshot_cfg: Mapping[str, Any], train_cfg: Mapping[str, Any]) -> Retriever:
    """The retriever an adaptation's `fewshot` block asks for, over the pool of `train_cfg` (its `data` file and
    `dev` slice). Built once per process for the same file and settings (an evaluation builds a planner per arena)."""
    settings = tuple(sorted((k, tuple(v) if isinstance(v, list) else v)
                            for k, v in fewshot_cfg.items() if k != "k"))
    path = Path(str(train_cfg["data"]))
    stamp = (path.stat().st_mtime_ns, path.stat().st_size) if path.exists() else None
    return _cached_retriever(str(path.resolve()), stamp, int(train_cfg["dev"]["per_split"]),
                             int(train_cfg["dev"]["seed"]), settings)


@functools.lru_cache(maxsize=4)
def _cached_retriever(path: str, stamp: tuple[int, int] | None, dev_per_split: int, seed: int,
                      settings: tuple[tuple[str, Any], ...]) -> Retriever:
    shots = training_shots(path, dev_per_split=dev_per_split, seed=seed)
    return Retriever(shots, **{k: list(v) if isinstance(v, tuple) else v for k, v in settings})
