"""ASR benchmark for `make bench`: WER and seconds per command of the packaged Whisper models.

Commands are GPSR-style templates (asr_commands.yaml) filled with one arena's words, spoken by
espeak-ng and transcribed. Run: python -m voiceplan.bench.asr [--n 20] [--diverse] [--out FILE]
"""
from __future__ import annotations

import argparse
import json
import random
import sys
import tempfile
from collections.abc import Sequence
from functools import lru_cache
from importlib import resources
from typing import Any

import yaml

from voiceplan.arenas.model import load_arena
from voiceplan.asr.recognize import Recognizer
from voiceplan.asr.spoken import speak_and_transcribe, summarize
from voiceplan.io import write_json


@lru_cache(maxsize=1)
def _templates() -> list[str]:
    with resources.files("voiceplan.bench").joinpath("asr_commands.yaml").open(encoding="utf-8") as fh:
        return list(yaml.safe_load(fh)["templates"])


def bench_commands(n: int, seed: int = 0, arena: str = "gpsr2018") -> list[str]:
    """`n` seeded commands: templates cycled in order, slots filled with the arena's words."""
    world = load_arena(arena)
    words = {
        "object": [o.name for o in world.objects],
        "placement": [loc.name for loc in world.placements],
        "room": list(world.rooms),
        "name": [p.name for p in world.names],
        "gesture": list(world.gestures),
    }
    rng = random.Random(seed)
    templates = _templates()
    return [
        templates[i % len(templates)].format(**{slot: rng.choice(choices) for slot, choices in words.items()})
        for i in range(n)
    ]


def bench_asr(
    n: int = 20,
    *,
    models: Sequence[str] = ("tiny.en", "base"),
    seed: int = 0,
    arena: str = "gpsr2018",
    diverse: bool = False,
    cache_dir: str | None = None,
    cpu_threads: int = 2,
) -> dict[str, Any]:
    """{model name: metrics} for `n` synthesised commands (see voiceplan.asr.spoken.summarize)."""
    commands = bench_commands(n, seed, arena)
    report: dict[str, Any] = {"n": n, "seed": seed, "arena": arena}
    with tempfile.TemporaryDirectory(prefix="voiceplan-bench-asr-") as tmp:
        for model in models:
            recognizer = Recognizer(model, diverse=diverse, cpu_threads=cpu_threads, cache_dir=cache_dir)
            recognizer.transcribe_audio(_warmup_audio())  # first call pays one-off allocation costs
            results = speak_and_transcribe(
                commands, [f"{i:03d}" for i in range(n)], tmp, recognizer, seed=seed, desc=f"bench {model}"
            )
            report[model] = summarize(results, recognizer)
    return report


def _warmup_audio() -> Any:
    from voiceplan.asr.speech import synthesize

    return synthesize("hello robot")


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--n", type=int, default=20)
    parser.add_argument("--seed", type=int, default=0)
    parser.add_argument("--arena", default="gpsr2018")
    parser.add_argument("--models", nargs="+", default=["tiny.en", "base"])
    parser.add_argument("--diverse", action="store_true")
    parser.add_argument("--out", help="also write the report to this JSON file")
    args = parser.parse_args(argv)
    report = bench_asr(args.n, models=args.models, seed=args.seed, arena=args.arena, diverse=args.diverse)
    if args.out:
        write_json(args.out, report)
    json.dump(report, sys.stdout, indent=2)
    print()
    return 0


if __name__ == "__main__":
    sys.exit(main())
