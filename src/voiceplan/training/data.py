"""Training records for the LLM planner: examples -> prompt/completion pairs, and the early-stopping dev slice.

The training set is the paper's: the training splits (`noise.train_splits`) at 10 % WER with four hypotheses
plus the catastrophic examples whose plan is empty, both in `data/noisy/train.jsonl` (stage inject_noise),
and beyond the paper the operator paraphrases of the training commands (`noise.augment_splits`, same noise);
optionally also the clean commands as a single hypothesis (`train.clean_copies`), which is what the clean
evaluation splits look like.

The dev slice that early stopping watches is a fixed, seeded share of the training *commands*: every copy of
a dev command (noisy, catastrophic, clean) leaves the training set, so the model is never scored on a command
it was trained on, and no evaluation split is ever touched (voiceplan.datasets.dev_slice, which the
retrieval few-shot planner shares).
"""
from __future__ import annotations

import random
from collections import defaultdict
from collections.abc import Mapping, Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from voiceplan.datasets.dev_slice import CATASTROPHIC_SUFFIX, base_id, choose_dev_ids, partition
from voiceplan.datasets.example import Example

__all__ = ["CATASTROPHIC_SUFFIX", "TrainingData", "base_id", "choose_dev_ids", "clean_copy", "hypotheses_for",
           "load_training_data", "prefix_group", "retrieved_shots", "split_training_data", "to_records"]


@dataclass
class TrainingData:
    """What the trainer needs: training examples, the dev examples, and how they were chosen."""

    train: list[Example]
    dev: list[Example]
    dev_ids: list[str]            # base ids of the dev commands (sorted)
    summary: dict[str, Any]


def hypotheses_for(example: Example) -> list[str]:
    """What the planner sees for an example: its hypotheses, or the clean command as the only one."""
    return list(example.hypotheses) if example.hypotheses else [example.command]


def clean_copy(example: Example) -> Example:
    """The clean command as one hypothesis (drops the noise fields)."""
    return example.model_copy(update={"hypotheses": None, "noise": None, "id": f"{example.id}#clean"})


def split_training_data(examples: Sequence[Example], *, dev_per_split: int, seed: int,
                        clean_copies: bool = False, limit: int | None = None,
                        exclude_splits: Sequence[str] = ()) -> TrainingData:
    """Partition `examples` (the noisy training file) into training and dev examples.

    `limit` keeps a seeded sample of that many training examples (tests and tiny profiles); the dev slice is
    chosen first, so it does not depend on `limit`. `exclude_splits` drops those splits' examples before
    anything else (a model trained without, say, the operator paraphrases).
    """
    excluded = set(exclude_splits)
    examples = [e for e in examples if e.split not in excluded]
    dev_ids = choose_dev_ids(examples, dev_per_split, seed)
    train, dev = partition(examples, dev_ids)
    if clean_copies:
        train += [clean_copy(e) for e in train if not e.id.endswith(CATASTROPHIC_SUFFIX)]
    if limit is not None and len(train) > limit:
        train = random.Random(seed + 1).sample(train, limit)
    summary = {
        "train": len(train), "dev": len(dev), "dev_commands": len(dev_ids),
        "train_catastrophic": sum(e.id.endswith(CATASTROPHIC_SUFFIX) for e in train),
        "dev_catastrophic": sum(e.id.endswith(CATASTROPHIC_SUFFIX) for e in dev),
        "train_by_split": _count(train), "dev_by_split": _count(dev),
    }
    return TrainingData(train=train, dev=dev, dev_ids=dev_ids, summary=summary)


def _count(examples: Sequence[Example]) -> dict[str, int]:
    counts: dict[str, int] = defaultdict(int)
    for e in examples:
        counts[e.split] += 1
    return dict(sorted(counts.items()))


def prefix_group(example: Example) -> str:
    """The example's arena, as its map's room names in order: every prompt shares the system text (about
    390 SmolLM2 tokens), and those of one arena also the start of its map, so a micro-batch of one group
    computes that longer prefix once (voiceplan.training.batching). Each command's map differs after that
    (its own world state), so grouping by the whole map would leave groups of one."""
    rooms = (example.map or {}).get("rooms", []) if isinstance(example.map, dict) else []
    return "|".join(str(r.get("name", "")) for r in rooms if isinstance(r, dict))


def retrieved_shots(examples: Sequence[Example], pool: Sequence[Example], fewshot_cfg: Mapping[str, Any],
                    prompt_cfg: Mapping[str, Any]) -> list[list[Any]]:
    """For each example, the k pool commands nearest its first hypothesis (as the planner retrieves them at
    inference, voiceplan.llm.fewshot), never its own command: the model learns to adapt the nearest plans
    rather than write one from nothing (retrieval-tuned LoRA, the `lora_fewshot*` adaptations)."""
    from voiceplan.llm.fewshot import Retriever, command_key, fewshot_k, shots_from_examples
    from voiceplan.llm.prompt import bound_hypotheses

    k = fewshot_k(fewshot_cfg)
    retriever = Retriever(shots_from_examples(pool), **{n: v for n, v in fewshot_cfg.items() if n != "k"})
    out = []
    for e in examples:
        hyps = bound_hypotheses(hypotheses_for(e), prompt_cfg).hypotheses
        own = command_key(e.command)
        near = retriever.nearest(hyps[0] if hyps else "", k + 1)
        out.append([s for s in near if command_key(s.command) != own][:k])
    return out


def to_records(examples: Sequence[Example], tokenizer: Any, prompt_cfg: Mapping[str, Any],
               shots: Sequence[Sequence[Any]] | None = None) -> list[dict[str, str]]:
    """trl's prompt/completion records: the chat-templated prompt (what inference renders, to the token) and
    the plan JSON with the template's end of turn; the loss is taken on the completion only. `group` is the
    prompt-prefix group (prefix_group); `shots`, one list per example, go into the prompts (retrieved_shots)."""
    from voiceplan.llm.prompt import end_of_turn, plan_text, render_prompt

    # render_completion's text, with the end of turn rendered once: it is two chat-template renders, which
    # were two thirds of building the 40,000 records of stage training_data's file (py-spy, 2026-12-25)
    end = end_of_turn(tokenizer)
    return [{"prompt": render_prompt(tokenizer, hypotheses_for(e), e.map, prompt_cfg,
                                     shots=shots[i] if shots is not None else None),
             "completion": plan_text(e.plan) + end, "group": prefix_group(e)}
            for i, e in enumerate(examples)]


def load_training_data(path: str | Path, *, dev_per_split: int, seed: int, clean_copies: bool = False,
                       limit: int | None = None, exclude_splits: Sequence[str] = ()) -> TrainingData:
    """Read `data/noisy/train.jsonl` (stage inject_noise) and split it; a missing file names its stage."""
    from voiceplan.datasets.splits import load_examples

    if not Path(path).exists():
        raise FileNotFoundError(f"{path} is missing: run `dvc repro inject_noise` first")
    return split_training_data(load_examples(path), dev_per_split=dev_per_split, seed=seed,
                               clean_copies=clean_copies, limit=limit, exclude_splits=exclude_splits)
