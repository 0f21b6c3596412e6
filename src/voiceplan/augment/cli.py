"""`voiceplan augment-arenas`: write renamed-arena copies of a training file (docs/data.md, "Renamed arenas")."""
from __future__ import annotations

import argparse
import json
from pathlib import Path

from voiceplan.limits import positive_int


def register(subparsers: argparse._SubParsersAction) -> None:
    p = subparsers.add_parser(
        "augment-arenas", help="write renamed-arena copies of a training file",
        description="Write COPIES renamed copies of every example of INPUT that is in the training arena "
                    "(arenas.seen), each in an arena of its own drawn from the name pools, with its ASR "
                    "hypotheses drawn again (noise.model); print what was renamed and skipped, as JSON.")
    p.add_argument("--input", required=True, type=Path, help="examples (e.g. data/noisy/train.jsonl)")
    p.add_argument("--output", required=True, type=Path, help="where to write the copies (atomically)")
    p.add_argument("--copies", type=positive_int, default=1, help="renamed copies per example (default 1)")
    p.add_argument("--seed", type=int, default=0, help="random seed (default 0)")
    p.add_argument("--pools", type=Path, default=None, help="a name pools YAML (default: the package's)")
    p.set_defaults(func=run)


def run(args: argparse.Namespace) -> int:
    from omegaconf import OmegaConf

    from voiceplan.arenas.model import load_arena
    from voiceplan.asr.noise import NoiseModel
    from voiceplan.augment.arenas import ArenaRenamer
    from voiceplan.augment.pools import load_pools
    from voiceplan.augment.training_file import renamed_copies
    from voiceplan.config import pipeline_config
    from voiceplan.datasets.splits import load_examples
    from voiceplan.io import write_jsonl

    cfg = pipeline_config()
    seen = load_arena(cfg.arenas.seen)
    pools = load_pools(seen, load_arena(cfg.arenas.unseen), args.pools)
    noise = NoiseModel(seed=args.seed, n_hypotheses=int(cfg.noise.n_hypotheses),
                       **OmegaConf.to_container(cfg.noise.model, resolve=True))
    examples, report = renamed_copies(load_examples(args.input), ArenaRenamer(seen, pools), args.copies,
                                      args.seed, noise)
    write_jsonl(args.output, (e.to_record() for e in examples))
    print(json.dumps({"input": str(args.input), "output": str(args.output), **report.to_dict(),
                      "pools_dropped": list(pools.dropped)}, indent=2))
    return 0
