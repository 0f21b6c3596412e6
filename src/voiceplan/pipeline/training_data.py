"""Stage `training_data`: the training file of the generalisation recipe (issue 37; conf/training_data).

inject_noise's training set, plus: renamed-arena copies of the training arena's commands (a group of
`renamed.group_size` commands per drawn arena), a share of them re-said as people say them, copies at the
WER levels of `ladder.levels` and the real recogniser output of stage recognise_train. Every record with
hypotheses goes through the "please repeat" rule (voiceplan.augment.repeat_rule); no record holds a name only
the unseen arena has (voiceplan.augment.training_file.unseen_field). `reports/metrics/training_data.json`
counts each part, the phrased share, and the "please repeat" share by source and WER level.
"""
from __future__ import annotations

import random
from collections import Counter
from collections.abc import Iterable, Sequence
from pathlib import Path
from typing import Any

from omegaconf import DictConfig

from voiceplan.config import plain
from voiceplan.datasets.dev_slice import is_catastrophic
from voiceplan.datasets.example import Example
from voiceplan.datasets.splits import dataset_path, load_examples
from voiceplan.io import read_jsonl, write_json, write_jsonl
from voiceplan.runner.stage import StageError
from voiceplan.tracking.mlflow_run import tracked_run

PHRASED = "#phrased"


def _sample(examples: Sequence[Example], n: int, key: str) -> list[Example]:
    """A seeded sample of `n` examples (all when fewer), in input order."""
    keep = set(random.Random(key).sample(range(len(examples)), min(n, len(examples))))
    return [e for i, e in enumerate(examples) if i in keep]


def is_phrased(example: Example) -> bool:
    """Said as people say it: an operator paraphrase, or a command re-said by voiceplan.augment.phrasings."""
    return example.paraphrase is not None or PHRASED in example.id


def phrased_copies(examples: Sequence[Example], share: float, seed: int) -> tuple[list[Example], Counter[str]]:
    """`examples` with a seeded `share` of the generated ones re-said (ids + "#phrased"), and the counts of the
    transformations applied."""
    from voiceplan.augment.phrasings import load_phrasings, rephrase

    phrasings = load_phrasings()
    used: Counter[str] = Counter()
    out = []
    for example in examples:
        rng = random.Random(f"{seed}/phrased/{example.id}")
        if example.paraphrase is None and rng.random() < share:
            text, applied = rephrase(example.command, rng, phrasings)
            if applied:
                used.update(applied)
                example = example.model_copy(update={"id": example.id + PHRASED, "command": text,
                                                     "hypotheses": None, "noise": None})
        out.append(example)
    return out, used


def _with_rule(examples: Iterable[Example], source: str, counts: dict[str, Counter[str]]) -> list[Example]:
    """The repeat rule over `examples`, counted under `source`."""
    from voiceplan.augment.repeat_rule import apply_repeat_rule, is_repeat

    out = []
    tally = counts.setdefault(source, Counter())
    for example in examples:
        if not is_catastrophic(example):
            example = apply_repeat_rule(example)
        tally["records"] += 1
        tally["repeat"] += is_repeat(example)
        out.append(example)
    return out


def run(cfg: DictConfig) -> dict[str, Any]:
    from omegaconf import OmegaConf

    from voiceplan.arenas.model import load_arena
    from voiceplan.asr.noise import NoiseModel
    from voiceplan.asr.voiced import heard_copies
    from voiceplan.augment.arenas import ArenaRenamer
    from voiceplan.augment.pools import load_pools
    from voiceplan.augment.training_file import renamed_copies, unseen_field

    spec, seed = cfg.training_data, int(cfg.seed)
    base_path = Path(spec.base)
    if not base_path.exists():
        raise StageError(f"{base_path} is missing: run `dvc repro -s inject_noise` first")
    noise = NoiseModel(seed=seed, n_hypotheses=int(cfg.noise.n_hypotheses),
                       max_word_chars=int(cfg.limits.max_word_chars), **OmegaConf.to_container(cfg.noise.model, resolve=True))
    seen = load_arena(cfg.arenas.seen)
    pools = load_pools(seen, load_arena(cfg.arenas.unseen), None)
    renamer = ArenaRenamer(seen, pools)
    counts: dict[str, Counter[str]] = {}
    with tracked_run("training_data", {"seed": seed, "training_data": plain(spec)}, cfg) as run_log:
        base = load_examples(base_path)
        sources = [e for e in base if e.split in set(spec.renamed.splits) and not is_catastrophic(e)]
        renamed, report = renamed_copies(sources, renamer, int(spec.renamed.copies), seed, noise,
                                         group_size=int(spec.renamed.group_size))
        phrased, transformations = phrased_copies(renamed, float(spec.phrased.share), seed)
        # a re-said copy hears its new words: hypotheses drawn again at the renamed copies' WER
        redrawn = {e.id: e for e in noise.noisy_copy([e for e in phrased if e.hypotheses is None],
                                                     float(spec.renamed.wer), seed)}
        renamed = [redrawn.get(e.id, e) for e in phrased]
        ladder: list[Example] = []
        for level in spec.ladder.levels:
            chosen = _sample(renamed, int(spec.ladder.per_level), f"{seed}/ladder/{float(level):.1f}")
            copies = noise.noisy_copy([e.model_copy(update={"id": f"{e.id}#wer{float(level):.1f}"}) for e in chosen],
                                      float(level), seed)
            ladder += _with_rule(copies, f"ladder {float(level):.1f}", counts)
        recognised: list[Example] = []
        for split in spec.recognised.splits:
            path = Path(spec.recognised.dir) / f"{split}.jsonl"
            if not path.exists():
                raise StageError(f"{path} is missing: run `dvc repro -s recognise_train` first")
            heard = heard_copies(read_jsonl(path), load_examples(dataset_path(cfg, str(split))))
            recognised += _with_rule(heard, f"recognised {split}", counts)
        # what this stage wrote may not hold a name only the unseen arena has (renamed_copies checked every
        # field of its copies): a re-said command, and hypotheses the noise model or Whisper produced
        kept, leaks = list(_with_rule(base, "base", counts)), Counter()
        for part, fields in ((_with_rule(renamed, "renamed", counts), ("command", "hypotheses")),
                             (ladder, ("hypotheses",)), (recognised, ("hypotheses",))):
            for example in part:
                where = unseen_field(example, renamer, fields)
                if where is None:
                    kept.append(example)
                else:
                    leaks[f"{example.split}: {where}"] += 1
        write_jsonl(Path(spec.out), (e.to_record() for e in kept))
        metrics = {
            "records": len(kept),
            "phrased": sum(is_phrased(e) for e in kept),
            "phrased_share": round(sum(is_phrased(e) for e in kept) / max(len(kept), 1), 4),
            "repeat_share": round(sum(e.plan.actions == [] for e in kept) / max(len(kept), 1), 4),
            "by_part": {k: {"records": v["records"], "repeat": v["repeat"],
                            "repeat_share": round(v["repeat"] / max(v["records"], 1), 4)} for k, v in counts.items()},
            "renaming": report.to_dict(),
            "transformations": dict(transformations.most_common()),
            "dropped_unseen_names": dict(sorted(leaks.items())),
            "by_split": dict(sorted(Counter(e.split for e in kept).items())),
        }
        out = Path(cfg.paths.reports) / "metrics" / "training_data.json"
        write_json(out, metrics)
        run_log.metrics_from({k: v for k, v in metrics.items() if k in ("records", "phrased_share", "repeat_share")})
        run_log.artifact(out)
    return metrics
