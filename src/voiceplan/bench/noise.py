"""Benchmark of the ASR noise simulator (`make bench`): commands noised per second at each sweep level.

`sample_commands` makes simple GPSR-style commands from an arena's own names (objects, locations,
rooms, people), so the benchmark and the noise tests need no generated dataset.
"""
from __future__ import annotations

import json
import random
import sys
import time
from typing import Any

from voiceplan.arenas.model import Arena, load_arena

# A few command shapes of the GPSR command language (enough to exercise every kind of word).
TEMPLATES: tuple[str, ...] = (
    "bring me the {object} from the {placement}",
    "go to the {room} and find {name}",
    "put the {object} on the {placement}",
    "take the {object} from the {placement} and give it to {name} in the {room}",
    "find the {category} in the {room}",
    "guide {name} from the {location} to the {room}",
    "look for a {object} on the {placement} and bring it to me",
    "tell {name} at the {location} what day it is",
    "navigate to the {location}, grasp the {object} and place it on the {placement}",
    "follow {name} from the {location} to the {room}",
)

SWEEP: tuple[float, ...] = (0.0, 0.1, 0.2, 0.3, 0.5, 0.7, 1.0)


def sample_commands(arenas: tuple[str | Arena, ...] = ("robocup2024", "gpsr2018"), n: int = 300,
                    seed: int = 0) -> list[str]:
    """`n` commands filled from the arenas' names, drawn with `random.Random(seed)`."""
    rng = random.Random(seed)
    loaded = [a if isinstance(a, Arena) else load_arena(a) for a in arenas]
    out: list[str] = []
    for i in range(n):
        arena = loaded[i % len(loaded)]
        slots = {
            "object": rng.choice(arena.objects).name,
            "placement": rng.choice(arena.placements).name,
            "location": rng.choice(arena.locations).name,
            "room": rng.choice(arena.rooms),
            "name": rng.choice(arena.names).name,
            "category": rng.choice(arena.categories).singular,
        }
        out.append(rng.choice(TEMPLATES).format(**slots))
    return out


def bench_noise(n: int = 3000, seed: int = 0, levels: tuple[float, ...] = SWEEP) -> dict[str, Any]:
    """Commands/s of `NoiseModel.noisy_nbest` at each WER level (after a warm-up that loads the
    lexicon, timed separately as `cold_start_s`), and the realised WER of each level."""
    from voiceplan.asr.noise import NoiseModel
    from voiceplan.asr.wer import word_error_rate

    texts = sample_commands(n=n, seed=seed)
    model = NoiseModel(seed=seed)
    start = time.perf_counter()
    model.noisy_nbest(texts[:50], 0.3, seed)
    cold = time.perf_counter() - start
    result: dict[str, Any] = {"n": n, "cold_start_s": round(cold, 3), "levels": {}}
    for wer in levels:
        start = time.perf_counter()
        nbests = model.noisy_nbest(texts, wer, seed)
        elapsed = time.perf_counter() - start
        realised = word_error_rate([t for t, nb in zip(texts, nbests) for _ in nb.hypotheses],
                                   [h for nb in nbests for h in nb.hypotheses])
        result["levels"][f"{wer:g}"] = {"seconds": round(elapsed, 3), "commands_per_s": round(n / elapsed, 1),
                                        "wer_realised": round(realised, 4)}
    return result


if __name__ == "__main__":
    print(json.dumps(bench_noise(int(sys.argv[1]) if len(sys.argv) > 1 else 3000), indent=2))
