"""Renamed copies of a training file, each copy of each example in an arena of its own
(`voiceplan augment-arenas`; docs/data.md, "Renamed arenas").

Why a file and not a stage: which training run consumes it is decided later (a training-data change without
its retrained adapter would make `make repro` retrain), so nothing in dvc.yaml reads it yet.

Each example of the input (`data/noisy/train.jsonl`, or any clean split) gets `copies` renamed copies
(`voiceplan.augment.arenas`), ids `<command id>#arena<k>` (`datasets.dev_slice.base_id` still names the
command, so a dev command's copies go with it). ASR hypotheses are drawn again from each renamed command
with the pipeline's noise model (`noise.model`), as `inject_noise` drew the originals: copies of noisy
examples together at their `wer_target` (the corpus WER calibrated as there), catastrophic copies
(`#catastrophic`) garbled or cut off again from their renamed source; examples without hypotheses stay
without. A copy in which a name of the unseen arena turns up (the noise model can hear any English word,
"shelf" for "self") is dropped and counted, so the output never has one.
"""
from __future__ import annotations

import random
from collections import Counter, defaultdict
from collections.abc import Sequence
from dataclasses import dataclass, field
from typing import Any

from tqdm import tqdm

from voiceplan.asr.noise import NoiseModel
from voiceplan.augment.arenas import ArenaRenamer, Unrenamable
from voiceplan.datasets.dev_slice import CATASTROPHIC_SUFFIX, base_id, is_catastrophic
from voiceplan.datasets.example import Example
from voiceplan.plans.schema import Plan
from voiceplan.world.goals import GOALS

# what the leak check reads of an output example
CHECKED_FIELDS = ("command", "hypotheses", "frame", "plan", "goals", "world", "map", "paraphrase")


@dataclass
class AugmentReport:
    """What `renamed_copies` did: the counts the CLI prints and docs/data.md quotes."""

    examples: int = 0
    copies: int = 0
    seed: int = 0
    renamed: int = 0                                       # input examples with renamed copies
    written: int = 0                                       # output examples
    skipped: Counter[str] = field(default_factory=Counter)  # input examples, by reason
    dropped_copies: Counter[str] = field(default_factory=Counter)  # copies, by reason
    by_source: Counter[str] = field(default_factory=Counter)       # renamed input examples, by split

    def to_dict(self) -> dict[str, Any]:
        skipped = sum(self.skipped.values())
        return {"examples": self.examples, "copies": self.copies, "seed": self.seed, "renamed": self.renamed,
                "written": self.written, "skipped": skipped,
                "skipped_share": round(skipped / self.examples, 4) if self.examples else 0.0,
                "skipped_by_reason": dict(self.skipped.most_common()),
                "dropped_copies": dict(self.dropped_copies.most_common()),
                "renamed_by_split": dict(sorted(self.by_source.items()))}


def copy_id(command_id: str, k: int) -> str:
    """The id of the k-th renamed copy (1-based) of a command: `gpsr_train/0007#arena2`."""
    return f"{base_id(command_id)}#arena{k}"


def clean_source(example: Example) -> Example:
    """The example a catastrophic copy was made from (its plan and goals are in `noise`); others as they are."""
    if not is_catastrophic(example) or not example.noise:
        return example
    noise = example.noise
    return example.model_copy(update={
        "id": str(noise.get("source_id") or base_id(example.id)), "plan": Plan.model_validate(noise["clean_plan"]),
        "goals": GOALS.validate_python(noise["clean_goals"]), "hypotheses": None, "noise": None})


def _redraw_hypotheses(pairs: Sequence[tuple[Example, Example]], model: NoiseModel, seed: int) -> list[Example]:
    """Hypotheses for the renamed copies (paired with their inputs) as inject_noise made the inputs'."""
    simple: dict[float, list[Example]] = defaultdict(list)
    catastrophic: list[Example] = []
    out: dict[str, Example] = {}
    for original, renamed in pairs:
        if original.hypotheses is None or original.noise is None:
            out[renamed.id] = renamed
        elif is_catastrophic(original):
            catastrophic.append(renamed)
        else:
            simple[float(original.noise["wer_target"])].append(renamed)
    for wer, group in sorted(simple.items()):
        out.update((e.id, e) for e in model.noisy_copy(group, wer, seed, progress=True))
    for e in model.catastrophic_examples(catastrophic, len(catastrophic), seed):  # each source once
        out[e.id.removesuffix(CATASTROPHIC_SUFFIX)] = e
    return [out[renamed.id] for _, renamed in pairs]


def unseen_field(example: Example, renamer: ArenaRenamer, fields: Sequence[str] = CHECKED_FIELDS) -> str | None:
    """The first of `fields` of `example` that holds a name only the unseen arena has, if any."""
    record = example.to_record()
    for name in fields:
        if name in record and renamer.pools.unseen.find(str(record[name])):
            return name
    return None


def arena_keys(examples: Sequence[Example], group_size: int, seed: int) -> list[str]:
    """Which drawn arena each example's copies share: its own (`group_size` 1: the example's id), or that of
    a seeded group of `group_size` examples, so a micro-batch that shares its prompt prefix (one arena's map,
    voiceplan.training.batching) can be drawn from renamed copies too."""
    if group_size < 1:
        raise ValueError(f"group_size must be >= 1, got {group_size}")
    if group_size == 1:
        return [e.id for e in examples]
    order = list(range(len(examples)))
    random.Random(f"{seed}/arena-groups").shuffle(order)
    keys = [""] * len(examples)
    for rank, index in enumerate(order):
        keys[index] = f"group{rank // group_size}"
    return keys


def renamed_copies(examples: Sequence[Example], renamer: ArenaRenamer, copies: int, seed: int,
                   noise: NoiseModel, progress: bool = True,
                   group_size: int = 1) -> tuple[list[Example], AugmentReport]:
    """`copies` renamed copies of every example `renamer` can rename, in input order, and what happened.

    Copy k of example e is drawn with `random.Random(f"{seed}/arenas/{key}/{k}")`, `key` from `arena_keys`
    (e's id by default, so a copy does not depend on the other examples; with `group_size` > 1 the examples
    of a group get the same arena). An example that cannot be renamed is skipped and counted by its reason
    (the reasons do not depend on the draw, so its other copies are not tried)."""
    if copies < 1:
        raise ValueError(f"copies must be >= 1, got {copies}")
    report = AugmentReport(examples=len(examples), copies=copies, seed=seed)
    pairs: list[tuple[Example, Example]] = []
    keys = arena_keys(examples, group_size, seed)
    for example, key in tqdm(list(zip(examples, keys)), desc="renaming arenas", unit="ex", disable=not progress):
        source = clean_source(example)
        try:
            renamed = [renamer.rename(source, random.Random(f"{seed}/arenas/{key}/{k}"))
                       .model_copy(update={"id": copy_id(source.id, k)}) for k in range(1, copies + 1)]
        except Unrenamable as exc:
            report.skipped[exc.reason] += 1
            continue
        pairs.extend((example, r) for r in renamed)
        report.renamed += 1
        report.by_source[example.split] += 1
    out = []
    for example in _redraw_hypotheses(pairs, noise, seed):
        where = unseen_field(example, renamer)
        if where is not None:
            report.dropped_copies[f"a name of the unseen arena in {where}"] += 1
            continue
        out.append(example)
    report.written = len(out)
    return out, report
