"""`make bench`'s planner benchmark writes every field issue 17 asks for, on the tiny model (the numbers are
the real benchmark's business; here the path and the record's shape)."""
from __future__ import annotations

from pathlib import Path
from typing import Any

import pytest
from omegaconf import OmegaConf

SPLIT = "gpsr2024_unseen"


@pytest.fixture(scope="module")
def bench_data(tmp_path_factory) -> Path:
    from voiceplan.arenas.model import load_arena
    from voiceplan.commands.generate import generate_split
    from voiceplan.io import write_jsonl

    data = tmp_path_factory.mktemp("bench_data")
    examples, _ = generate_split("gpsr2024", load_arena("robocup2024"), 4, 0, SPLIT, progress=False)
    write_jsonl(data / "commands" / f"{SPLIT}.jsonl", [e.model_dump(mode="json") for e in examples])
    return data


@pytest.mark.slow
def test_every_field_is_written(tiny_cfg: dict[str, Any], bench_data: Path, tmp_path: Path) -> None:
    from voiceplan.bench.planner import bench_planner
    from voiceplan.config import conf_group, pipeline_config

    cfg = pipeline_config()
    cfg.model = OmegaConf.create(tiny_cfg)
    cfg.adaptation = OmegaConf.create(conf_group("adaptation", "gcd"))
    cfg.train.out_dir = str(tmp_path / "no-adapter")
    cfg.decoding.max_new_tokens = 12
    cfg.decoding.batch_size = 2
    result = bench_planner(bench_data, n=4, split=SPLIT, cfg=cfg, sizes=(2, 4))
    assert "skipped" not in result, result
    for path in ("naive_fp32_one_at_a_time", "batched", "batched_gcd", "batched_gcd_no_prefix_cache",
                 "deployed_batch1_gcd_latency", "deployed_batch1_gcd_fast_forward_latency",
                 "deployed_batch1_gcd_lookup_latency", "deployed_batch1_gcd_robot_latency"):
        assert path in result, path
    assert set(result["batched_gcd_by_batch_size"]) == {"2", "4"}
    for row in result["batched_gcd_by_batch_size"].values():
        assert {"plans_per_s", "median_s_per_plan", "p90_s_per_plan", "speedup_vs_naive_fp32"} <= set(row)
    assert {"p50_s", "p90_s"} <= set(result["deployed_batch1_gcd_fast_forward_latency"])
    robot = result["deployed_batch1_gcd_robot_latency"]
    assert {"p50_s", "p90_s", "passes"} <= set(robot) and robot["decoding"]["draft_tokens"] > 0
    assert robot["decoding"]["draft_plan"] == "rule"   # the robot's decoding checks the rule parser's plan too
    assert {"passes_per_command_median", "commands_without_a_pass"} <= set(robot)
    # every pass makes at least the one choice a pass without drafts makes
    for drafting in (robot, result["deployed_batch1_gcd_lookup_latency"]):
        assert drafting["passes"] <= result["deployed_batch1_gcd_fast_forward_latency"]["passes"]
    assert {"dtype", "reason", "cpu_model", "flags_seen"} <= set(result["dtype_choice"])
    agreement = result["agreement_with_naive"]
    assert "batched_fp32_vs_naive_fp32" in agreement and "batched_gcd_vs_naive_fp32" in agreement
    assert agreement["batched_fp32_vs_naive_fp32"] == 1.0   # batching alone changes no answer in fp32
    assert result["determinism"]["rerun_changed_lines"] == 0
    assert result["speedup_best_batch_size"]["batch_size"] in (2, 4)
