"""The robot's planner process, timed (voiceplan.bench.robot, part 1): a fresh interpreter loads the recogniser
and the planner once, as a robot's process does when it starts, then turns each WAV into a plan, timing
recognition and planning apart.

Why a fresh process: in the benchmark's own process the imports, the allocator and the model would be warm from
what ran before, so neither the load time nor the first commands would be a robot's. The planner is built from
the `voiceplan plan` options (voiceplan.planners.cli: `add_planner_options`, `make_planner`: the robot's decoding
for a lone command) and the recogniser from conf/asr (voiceplan.asr.settings), as `voiceplan plan --audio` builds
them.

`fresh_process_times(job, ...)` runs `python -m voiceplan.bench.robot_process JOB.json OUT.json`; the job is
{"env": an arena, "planner_args": the plan CLI's planner options, "asr": a conf/asr name, "wavs": paths}.
"""
from __future__ import annotations

import json
import os
import subprocess
import sys
import tempfile
import time
from collections.abc import Mapping, Sequence
from pathlib import Path
from typing import Any

def fresh_process_times(job: Mapping[str, Any], *, env: Mapping[str, str], time_limit_s: float) -> dict[str, Any]:
    """What the worker measured for `job` in a new interpreter (`env` its environment), with `spawn_to_ready_s`:
    from the spawn until the recogniser and the planner were loaded (interpreter start and imports included).
    A worker past `time_limit_s` is killed; it and a crashed worker are {"failed": why}."""
    with tempfile.TemporaryDirectory(prefix="voiceplan-bench-robot-") as tmp:
        job_file, out_file = Path(tmp) / "job.json", Path(tmp) / "out.json"
        job_file.write_text(json.dumps(dict(job)), encoding="utf-8")
        spawned_at = time.time()
        try:
            done = subprocess.run([sys.executable, "-m", "voiceplan.bench.robot_process", str(job_file), str(out_file)],
                                  env=dict(env), stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True,
                                  timeout=time_limit_s)
        except subprocess.TimeoutExpired:
            return {"failed": f"the fresh process ran past wav_to_plan.time_limit_s ({time_limit_s:g} s): killed"}
        if done.returncode != 0 or not out_file.is_file():
            tail = " | ".join(done.stderr.strip().splitlines()[-3:])
            return {"failed": f"the fresh process exited with {done.returncode}: {tail}"}
        result = json.loads(out_file.read_text(encoding="utf-8"))
    if "ready_at" in result:
        result["spawn_to_ready_s"] = round(result.pop("ready_at") - spawned_at, 3)
    return result


def run_job(job: Mapping[str, Any]) -> dict[str, Any]:
    """Load once, then every WAV of the job: the first once more before them, untimed in the quantiles (a
    robot's first command pays one-off allocations; it is reported as `first_command`). A recogniser or
    planner that cannot be loaded is {"skipped": its one line}."""
    import argparse

    from voiceplan.arenas.model import load_arena
    from voiceplan.arenas.semantic_map import arena_semantic_map
    from voiceplan.asr.settings import asr_settings, recognizer
    from voiceplan.asr.speech import SpeechError
    from voiceplan.planners.base import describe, model_name
    from voiceplan.planners.cli import PlannerUnavailable, add_planner_options, limits_of, make_planner

    parser = argparse.ArgumentParser(prog="robot_process")
    add_planner_options(parser)
    args = parser.parse_args(list(job["planner_args"]))
    args.limits, args.input = limits_of(args), None   # no --input: one command at a time, the robot's decoding
    arena = load_arena(job["env"])
    start = time.perf_counter()
    try:
        asr = recognizer(asr_settings(str(job["asr"])))
    except SpeechError as exc:
        return {"skipped": f"the recogniser: {exc}"}
    asr_loaded = time.perf_counter()
    try:
        planner = make_planner(args, arena)
    except PlannerUnavailable as exc:
        return {"skipped": str(exc)}
    planner_loaded = time.perf_counter()
    ready_at = time.time()
    semantic_map = arena_semantic_map(arena)
    wavs = list(job["wavs"])
    first = _wav_to_plan(asr, planner, wavs[0], semantic_map, arena)
    rows = [_wav_to_plan(asr, planner, wav, semantic_map, arena) for wav in wavs]
    torch = sys.modules.get("torch")   # loaded by a planner with a model only
    return {"pid": os.getpid(), "ready_at": ready_at,
            "load_s": {"recogniser": round(asr_loaded - start, 3), "planner": round(planner_loaded - asr_loaded, 3)},
            "asr_model": asr.model_name, "asr_decoding": asr.decoding, "planner": planner.name,
            "model": model_name(planner), "planner_record": describe(planner),
            "torch_threads": torch.get_num_threads() if torch else None,
            "first_command": first, "rows": rows}


def _wav_to_plan(asr: Any, planner: Any, wav: str, semantic_map: Mapping[str, Any], arena: Any = None) -> dict[str, Any]:
    """One WAV read, recognised, then planned on the arena's map, each timed (seconds, 3 decimals); audio the
    recogniser hears nothing in is a row with its `error` and no planning."""
    from voiceplan.asr.recognize import RecognitionError

    start = time.perf_counter()
    try:
        hypotheses = asr.transcribe_file(wav, arena).hypotheses
    except RecognitionError as exc:
        return {"recognition_s": round(time.perf_counter() - start, 3), "error": str(exc)}
    heard = time.perf_counter()
    result = planner.plan(hypotheses, semantic_map)
    planned = time.perf_counter()
    return {"recognition_s": round(heard - start, 3), "planning_s": round(planned - heard, 3),
            "total_s": round(planned - start, 3), "heard": hypotheses[0], "actions": len(result.actions)}


def main(argv: Sequence[str] | None = None) -> int:
    from voiceplan.io import write_json

    job_file, out_file = argv if argv is not None else sys.argv[1:]
    write_json(Path(out_file), run_job(json.loads(Path(job_file).read_text(encoding="utf-8"))))
    return 0


if __name__ == "__main__":
    sys.exit(main())
