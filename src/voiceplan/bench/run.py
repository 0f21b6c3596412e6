"""`make bench` (`python -m voiceplan.bench [name ...]`): speed benchmarks, each written to
reports/bench/<name>.json with the machine it ran on; the benchmark `<name>` is the module
`voiceplan.bench.<name>`.

Speed targets live here, not in unit tests: numbers depend on the machine and its load.
"""
from __future__ import annotations

import argparse
import os
import platform
import time
from collections.abc import Callable
from datetime import datetime, timezone
from pathlib import Path
from typing import Any

from voiceplan.io import write_json


def machine() -> dict[str, Any]:
    """Where a benchmark ran, with the number format `dtype: auto` chooses there and why (CPU model, the bf16
    flags seen, the measured one-thread GEMM ratio): the numbers mean nothing without it."""
    from voiceplan.llm.numerics import choose_dtype

    return {"date": datetime.now(timezone.utc).strftime("%Y-%m-%d"), "platform": platform.platform(),
            "python": platform.python_version(), "cpus": os.cpu_count(),
            "load_average": [round(x, 2) for x in os.getloadavg()], "dtype_auto": choose_dtype("auto").record()}


def _dataset_examples(data_dir: Path) -> list:
    """Every ground-truth example the pipeline produced (the realistic simulator workload)."""
    from voiceplan.datasets.splits import load_examples

    files = sorted((data_dir / "commands").glob("*.jsonl")) + sorted((data_dir / "alfred").glob("*.jsonl"))
    return [e for f in files for e in load_examples(f)]


def bench_simulator_on_datasets(data_dir: Path) -> dict[str, Any]:
    from voiceplan.bench.simulator import bench_simulator

    examples = _dataset_examples(data_dir)
    if not examples:
        return {"skipped": f"no datasets under {data_dir}: run `make repro` first", **bench_simulator(7000)}
    return {"source": str(data_dir), **bench_simulator(len(examples), examples)}


def bench_noise_levels() -> dict[str, Any]:
    from voiceplan.bench.noise import bench_noise

    return bench_noise(3000)


def bench_speech() -> dict[str, Any]:
    from voiceplan.bench.asr import bench_asr

    return bench_asr(20)


def bench_llm_planner(data_dir: Path, n: int, adapter: str | None = None,
                      adaptation: str | None = None) -> dict[str, Any]:
    """The planner benchmark on the pipeline's configuration; `adapter` replaces its trained adapter (e.g. a
    `cpu_full` run's), since plan lengths, and so the times, depend on how well the model has learnt."""
    from voiceplan.bench.planner import bench_planner
    from voiceplan.config import pipeline_config

    cfg = pipeline_config()
    if adapter is not None:
        if not (Path(adapter) / "adapter_config.json").is_file():
            raise SystemExit(f"error: no trained adapter in {adapter} (stage train writes one)")
        cfg.train.out_dir = str(adapter)
    if adaptation is not None:   # e.g. lora_fewshot_gcd for an adapter trained on prompts with retrieved plans
        from omegaconf import OmegaConf

        from voiceplan.config import conf_group

        cfg.adaptation = OmegaConf.create(conf_group("adaptation", adaptation))
    return bench_planner(data_dir, n=n, cfg=cfg)


def bench_robot_on(data_dir: Path, adapter: str | None = None, adaptation: str | None = None) -> dict[str, Any]:
    """The robot benchmark on robot.yaml's settings, with `--adapter` and `--adaptation` over them when given."""
    import dataclasses

    from voiceplan.bench.robot import bench_robot, robot_settings

    settings = robot_settings()
    changes = {k: v for k, v in (("adapter", adapter), ("adaptation", adaptation)) if v is not None}
    return bench_robot(data_dir, dataclasses.replace(settings, **changes))


def bench_train() -> dict[str, Any]:
    from voiceplan.bench.train import bench_training

    return bench_training()


def bench_grammar_backends() -> dict[str, Any]:
    from voiceplan.bench.grammar import bench_grammar

    return bench_grammar()


BENCHMARKS: dict[str, Callable[..., dict[str, Any]]] = {
    "simulator": lambda args: bench_simulator_on_datasets(Path(args.data)),
    "noise": lambda args: bench_noise_levels(),
    "asr": lambda args: bench_speech(),
    "planner": lambda args: bench_llm_planner(Path(args.data), args.plans, args.adapter, args.adaptation),
    "grammar": lambda args: bench_grammar_backends(),
    "train": lambda args: bench_train(),
    "robot": lambda args: bench_robot_on(Path(args.data), args.adapter, args.adaptation),
}


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(prog="python -m voiceplan.bench", description=__doc__)
    parser.add_argument("names", nargs="*", help=f"which of {', '.join(BENCHMARKS)} (default: all)")
    parser.add_argument("--data", default="data", help="datasets to benchmark the simulator (and draw the "
                                                          "planner and robot benchmarks' commands) on")
    parser.add_argument("--out", default="reports/bench", help="where the JSON results go")
    parser.add_argument("--plans", type=int, default=64, help="commands the planner benchmark plans")
    parser.add_argument("--adaptation", default=None,
                        help="the planner and robot benchmarks' adaptation (default: the pipeline's), "
                             "e.g. lora_fewshot_gcd")
    parser.add_argument("--adapter", default=None,
                        help="the planner and robot benchmarks' LoRA adapter (default: the pipeline's, "
                             "train.out_dir)")
    args = parser.parse_args(argv)
    unknown = set(args.names) - set(BENCHMARKS)
    if unknown:
        parser.error(f"unknown benchmark(s): {', '.join(sorted(unknown))}")
    for name in args.names or list(BENCHMARKS):
        start = time.perf_counter()
        result = BENCHMARKS[name](args)
        result = {"benchmark": name, "machine": machine(), "wall_s": round(time.perf_counter() - start, 2), **result}
        write_json(Path(args.out) / f"{name}.json", result)
        print(f"{name}: written to {args.out}/{name}.json in {result['wall_s']} s")
    return 0
