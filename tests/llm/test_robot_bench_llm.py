"""The robot benchmark (issue 36 item 7) on the tiny random LLM: a planner with a model records the model its
processes loaded, its adaptation and the robot's decoding, and both parts time it (the rule parser's run, the
hang and the skips: tests/bench/test_robot_bench.py)."""
from __future__ import annotations

import os
import sys
from pathlib import Path
from typing import Any

sys.path.insert(0, str(Path(__file__).resolve().parents[1] / "bench"))
from test_planner_bench import bench_data  # noqa: E402,F401  (the planner benchmark's split of 4 commands)
from test_robot_bench import needs_espeak, needs_tiny, small, within_guard  # noqa: E402  (the same helpers)


@needs_espeak
@needs_tiny
def test_the_llm_is_timed_with_its_model_and_the_robots_decoding(tiny_cfg: dict[str, Any], bench_data: Path) -> None:
    from voiceplan.bench.robot import bench_robot

    settings = small(planners=("llm",), model=tiny_cfg["checkpoint"], adaptation="gcd")
    report = within_guard(lambda: bench_robot(bench_data, settings))
    llm = report["planners"]["llm"]
    assert llm["planner_args"] == ["--planner", "llm", "--model", tiny_cfg["checkpoint"], "--adaptation", "gcd"]
    assert llm["adaptation"] == "gcd" and llm["adapter"] is None   # gcd: no LoRA, so no adapter
    assert llm["decoding"]["draft_plan"] == "rule" and llm["decoding"]["fast_forward"] is True
    assert llm["decoding"]["draft_tokens"] > 0
    wav = llm["wav_to_plan"]
    assert "skipped" not in wav and "failed" not in wav, wav
    assert wav["pid"] != os.getpid() and wav["planner"] == "llm" and wav["model"] == tiny_cfg["name"]
    assert wav["torch_threads"] >= 1 and wav["planner_record"]["compute_dtype"] in ("float32", "bfloat16")
    assert wav["commands"] == 2 and wav["planning"]["p50_s"] is not None
    service = llm["service"]
    assert service["health"]["model"] == tiny_cfg["name"] and service["health"]["model_loaded"]
    assert all(level["answered"] == level["requests"] for level in service["clients"].values()), service
    assert service["exit_code"] == 0 and service["stopped_cleanly"]
