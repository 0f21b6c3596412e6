"""The robot's latency (issue 36; `python -m voiceplan.bench robot` -> reports/bench/robot.json), in processes
started for it, as a robot starts them:

1. from a WAV to a plan: a seeded sample of an eval split is spoken by espeak-ng first (untimed), then a fresh
   process loads the recogniser and each planner once and times recognition and planning of every WAV apart
   (voiceplan.bench.robot_process): p50/p90 of each and of their sum, the load times, the first command;
2. the service: `voiceplan serve` (its real command line) on a free port of 127.0.0.1, sent the same commands as
   text by 1 and by 8 concurrent clients under bounds that stop the test whatever the server does
   (voiceplan.bench.service_load): p50/p90/max and throughput per level, and whether SIGTERM stopped it (exit 0).

The knobs are robot.yaml beside this module. Only the benchmark's own process reads the data; the processes it
times load what a robot's would.
"""
from __future__ import annotations

import dataclasses
import os
import sys
import tempfile
import time
from dataclasses import dataclass
from importlib import resources
from pathlib import Path
from typing import Any

import yaml

import voiceplan
from voiceplan.bench.quantiles import latency
from voiceplan.bench.robot_process import fresh_process_times
from voiceplan.bench.service_load import LoadBounds, load_test


@dataclass(frozen=True)
class RobotBench:
    """robot.yaml, typed once (each value's meaning is there)."""

    split: str
    planners: tuple[str, ...]
    commands: int
    seed: int
    model: str | None
    adapter: str | None
    adaptation: str | None
    asr: str
    voice: str
    rate_wpm: int
    wav_time_limit_s: float
    service: LoadBounds

    def __post_init__(self) -> None:
        if self.commands < 1 or not self.planners or self.wav_time_limit_s <= 0:
            raise ValueError("robot.yaml: commands must be at least 1, planners not empty, time_limit_s over 0")


def robot_settings(path: str | os.PathLike[str] | None = None) -> RobotBench:
    """robot.yaml beside this module (or `path`); a key it does not know, or one missing, is a ValueError."""
    if path is None:
        text = resources.files("voiceplan.bench").joinpath("robot.yaml").read_text(encoding="utf-8")
    else:
        text = Path(path).read_text(encoding="utf-8")
    values = yaml.safe_load(text)
    try:
        service, wav_to_plan = values.pop("service"), values.pop("wav_to_plan")
        return RobotBench(**{**values, "planners": tuple(values["planners"])},
                          wav_time_limit_s=wav_to_plan["time_limit_s"],
                          service=LoadBounds(**{**service, "clients": tuple(service["clients"])}))
    except (TypeError, KeyError) as exc:
        raise ValueError(f"{path or 'voiceplan/bench/robot.yaml'}: {exc}") from None


def child_env() -> dict[str, str]:
    """This environment, with the voiceplan this process imported first on PYTHONPATH: the processes timed run
    the code being benchmarked, not another install's."""
    src = str(Path(voiceplan.__file__).resolve().parents[1])
    return {**os.environ, "PYTHONPATH": os.pathsep.join(p for p in (src, os.environ.get("PYTHONPATH")) if p)}


def planner_args(name: str, settings: RobotBench) -> list[str]:
    """The `voiceplan plan`/`serve` options that choose planner `name` (the LLM's only for a planner with one)."""
    from voiceplan.planners.registry import planner_entry

    args = ["--planner", name]
    if planner_entry(name).adapted:
        for option in ("model", "adapter", "adaptation"):
            if getattr(settings, option) is not None:
                args += [f"--{option}", str(getattr(settings, option))]
    return args


def planner_used(name: str, settings: RobotBench, cfg: Any) -> dict[str, Any]:
    """What planner `name` plans with: its adaptation, adapter and decoding as the CLI resolves them (the model
    the processes loaded is in their own records, `model`)."""
    from voiceplan.config import conf_group, option_values, plain
    from voiceplan.planners.llm.factory import adapter_dir
    from voiceplan.planners.registry import planner_entry

    if not planner_entry(name).adapted:
        return {"adaptation": None, "adapter": None, "decoding": None}
    adaptation = conf_group("adaptation", settings.adaptation) if settings.adaptation else plain(cfg.adaptation)
    model_name = Path(settings.model).name if settings.model else str(cfg.model.name)
    adapter = settings.adapter or adapter_dir(cfg, adaptation, model_name)
    return {"adaptation": settings.adaptation or str(cfg.adaptation.name),
            "adapter": str(adapter) if adapter is not None else None,
            "decoding": {**plain(cfg.decoding), **option_values("decoding", "robot")}}


def summarize_wav_to_plan(measured: dict[str, Any], commands: list[str]) -> dict[str, Any]:
    """The fresh process's record with its rows as quantiles: recognition, planning and their sum (seconds),
    the recogniser's WER on the sample and how many plans came back empty."""
    from voiceplan.asr.wer import word_error_rate

    if "rows" not in measured:   # skipped or failed
        return measured
    rows = measured.pop("rows")
    heard = [(command, row) for command, row in zip(commands, rows, strict=True) if "error" not in row]
    return {**measured, "commands": len(rows), "not_recognised": len(rows) - len(heard),
            **{part: latency([row[f"{part}_s"] for _, row in heard]) for part in ("recognition", "planning", "total")},
            "wer": round(word_error_rate([c for c, _ in heard], [r["heard"] for _, r in heard]), 4) if heard else None,
            "empty_plans": sum(row["actions"] == 0 for _, row in heard)}


def bench_robot(data_dir: Path, settings: RobotBench | None = None) -> dict[str, Any]:
    """See the module doc. Missing data, espeak-ng, a model or a recogniser is {"skipped": why}, for the whole
    benchmark or for one planner's part."""
    from voiceplan.asr.settings import asr_settings
    from voiceplan.asr.speech import espeak_available, speak_to_wav
    from voiceplan.config import pipeline_config
    from voiceplan.datasets.splits import load_examples, sample_examples, split_arena

    settings = settings or robot_settings()
    path = data_dir / "commands" / f"{settings.split}.jsonl"
    if not path.is_file():
        return {"skipped": f"no {settings.split} commands under {data_dir}: run `make repro` first"}
    if not espeak_available():
        return {"skipped": "espeak-ng is not installed (apt-get install espeak-ng): no WAVs to recognise"}
    cfg = pipeline_config()
    arena = split_arena(cfg, settings.split)
    if arena is None:
        return {"skipped": f"{settings.split} has no arena of its own (ALFRED): a robot's arena is needed"}
    sample = sample_examples(load_examples(path), settings.commands, settings.seed, settings.split)
    commands = [e.command for e in sample]
    env = child_env()
    result: dict[str, Any] = {"split": settings.split, "seed": settings.seed, "commands": len(commands),
                              "arena": arena.name, "asr": {"name": settings.asr, **asr_settings(settings.asr)},
                              "voice": settings.voice, "rate_wpm": settings.rate_wpm,
                              "service_load": dataclasses.asdict(settings.service), "planners": {}}
    with tempfile.TemporaryDirectory(prefix="voiceplan-bench-robot-wavs-") as tmp:
        start = time.perf_counter()
        wavs = [str(speak_to_wav(command, Path(tmp) / f"{i:04d}.wav", voice=settings.voice,
                                 rate_wpm=settings.rate_wpm)) for i, command in enumerate(commands)]
        result["synthesis_s"] = round(time.perf_counter() - start, 3)
        for name in settings.planners:
            args = planner_args(name, settings)
            job = {"env": arena.name, "planner_args": args, "asr": settings.asr, "wavs": wavs}
            measured = fresh_process_times(job, env=env, time_limit_s=settings.wav_time_limit_s)
            serve = [sys.executable, "-m", "voiceplan.cli", "serve", "--env", arena.name, "--host", "127.0.0.1",
                     "--port", "0", *args]
            result["planners"][name] = {"planner_args": args, **planner_used(name, settings, cfg),
                                        "wav_to_plan": summarize_wav_to_plan(measured, commands),
                                        "service": load_test(serve, env, commands, settings.service)}
    reasons = [part["skipped"] for parts in result["planners"].values()
               for part in (parts["wav_to_plan"], parts["service"]) if "skipped" in part]
    if len(reasons) == 2 * len(result["planners"]):   # nothing was timed: skipped, like the other benchmarks
        result = {"skipped": reasons[0], **result}
    return result
