"""Deterministic planning (issue 17): the same model, inputs and settings give byte-identical plan files.

Reruns of the same evaluation used to differ by a command on 5 of 28 points. The decoder itself is a pure
function of its inputs at a fixed number format, thread count and batch composition (greedy argmax, batches
formed by a stable sort of prompt lengths, the prefix cache copied, never mutated). What changed between
reruns was the number format: `dtype: auto` rested on a 20 ms two-thread timing that a busy core tipped
either way, so one process decoded in bf16 and the next in fp32. `voiceplan.llm.numerics` now decides from
the CPU's flags. These tests plan a sample twice with fresh planners, in one process and in two, in the
format `auto` picks on this machine, with batches small enough that rows of different lengths leave a batch
at different steps.
"""
from __future__ import annotations

import os
import subprocess
import sys
from pathlib import Path
from typing import Any

from tests.test_fuzz_cli import ENV

ROOT = Path(__file__).resolve().parents[2]
COMMANDS = ["go to the kitchen", "bring me a cola from the desk", "find a person in the office and greet them",
            "tell me how many cups are on the kitchen table", "navigate to the bedroom then pick up the apple",
            "follow the person at the entrance", "put the sponge in the dishwasher",
            "say hello", "look for a bowl in the living room and bring it to the sink",
            "guide the person in the hallway to the exit", "what is the heaviest object on the shelf",
            "take the cereal box to the dining table"]


def _plans(tiny_cfg: dict[str, Any], batch_size: int) -> list[dict[str, Any]]:
    from voiceplan.arenas.model import load_arena
    from voiceplan.planners.registry import get_planner

    planner = get_planner("llm", load_arena(ENV), model=tiny_cfg["checkpoint"], adaptation="gcd",
                          batch_size=batch_size)
    return [r.to_record(i) for i, r in enumerate(planner.plan_batch([([c], None) for c in COMMANDS]))]


def test_two_fresh_planners_give_the_same_plans(tiny_cfg: dict[str, Any]) -> None:
    first = _plans(tiny_cfg, batch_size=4)
    assert first == _plans(tiny_cfg, batch_size=4)
    assert any(r["actions"] for r in first)  # the comparison is over plans, not over refusals


def _plan_in_process(tiny_cfg: dict[str, Any], tmp_path: Path, run: str, threads: str | None) -> bytes:
    """The plan file `voiceplan plan` writes for COMMANDS in a fresh process, with `threads` torch threads."""
    src = tmp_path / "in.jsonl"
    src.write_text("".join(f'{{"id": {i}, "command": "{c}"}}\n' for i, c in enumerate(COMMANDS)), encoding="utf-8")
    env = {**os.environ, "PYTHONPATH": str(ROOT / "src"), "HF_HUB_OFFLINE": "1", "TQDM_DISABLE": "1"}
    if threads:
        env["OMP_NUM_THREADS"] = threads
    dst = tmp_path / f"{run}.jsonl"
    subprocess.run([sys.executable, "-m", "voiceplan.cli", "plan", "--env", ENV, "--planner", "llm", "--model",
                    tiny_cfg["checkpoint"], "--adaptation", "gcd", "--input", str(src), "--output", str(dst)],
                   check=True, env=env, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL, timeout=300)
    return dst.read_bytes()


def test_two_processes_write_byte_identical_files(tiny_cfg: dict[str, Any], tmp_path: Path) -> None:
    outputs = [_plan_in_process(tiny_cfg, tmp_path, run, None) for run in ("a", "b")]
    assert outputs[0] == outputs[1] and outputs[0].count(b"\n") == len(COMMANDS)


def test_the_thread_count_does_not_change_the_plans(tiny_cfg: dict[str, Any], tmp_path: Path) -> None:
    """The parallel repro (voiceplan.runner.parallel) plans two points at once with one thread each, where a
    plain `dvc repro` gives a point every core: both must write the same plan file."""
    one, two = (_plan_in_process(tiny_cfg, tmp_path, f"threads_{n}", n) for n in ("1", "2"))
    assert one == two and one.count(b"\n") == len(COMMANDS)


def test_the_rule_parsers_plan_as_a_guess_changes_no_plan(tiny_cfg: dict[str, Any]) -> None:
    """The robot's decoding checks the rule parser's plan as a guess (`draft_plan: rule`); the plans are the
    model's own: the same as with prompt lookup alone (fp32, where passes of any length round alike)."""
    from voiceplan.arenas.model import load_arena
    from voiceplan.config import option_values
    from voiceplan.planners.registry import draft_planner, get_planner

    arena = load_arena(ENV)
    robot = option_values("decoding", "robot")
    name = robot.pop("draft_plan")
    options = {"model": tiny_cfg["checkpoint"], "adaptation": "gcd", "dtype": "fp32", **robot}
    lookup = get_planner("llm", arena, **options)
    guessed = get_planner("llm", arena, drafter=draft_planner(name, arena), **options)
    hints = [guessed.hint_ids([c], None) for c in COMMANDS]
    assert sum(h is not None for h in hints) >= len(COMMANDS) // 2   # the rule parser planned most of them
    for command in COMMANDS:
        assert guessed.plan([command]).to_record(0) == lookup.plan([command]).to_record(0)


def test_a_guess_that_fails_costs_only_the_guess(tiny_cfg: dict[str, Any]) -> None:
    """A drafter that raises gives no hint; the command is planned as without one."""
    from voiceplan.arenas.model import load_arena
    from voiceplan.planners.registry import get_planner

    class Broken:
        name = "broken"

        def plan(self, hypotheses: list[str], semantic_map: Any = None) -> Any:
            raise RuntimeError("the guessing planner broke")

    arena = load_arena(ENV)
    options = {"model": tiny_cfg["checkpoint"], "adaptation": "gcd", "dtype": "fp32", "fast_forward": True,
               "draft_tokens": 6}
    broken = get_planner("llm", arena, drafter=Broken(), **options)
    assert broken.hint_ids([COMMANDS[1]], None) is None
    assert broken.plan([COMMANDS[1]]).to_record(0) == get_planner("llm", arena, **options).plan([COMMANDS[1]]).to_record(0)
