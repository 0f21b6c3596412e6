"""The fuzz of tests/test_fuzz_cli.py through the LLM planner (issue 20), on the tiny random model.

Every class of hostile line of issues 11 and 20 (the malformed-map family, 10,000 rooms, 5,000-character
names, empty and blank commands, ...) goes through `voiceplan plan --planner llm` in a real process whose
time and peak memory are measured: one output line per input line with its id, strict JSON, no traceback,
the documented exit status. Then one test per finding of issue 20, each of which failed on the old main:
a malformed map lost the whole batch, huge maps ran for minutes or asked for 139 GB, blank commands got
plans, a truncated adapter was a traceback, planned lines carried a `reason`, hypotheses were cut to 300
characters, `--max-reason-chars` was exceeded, a byte-order mark lost the first line, "at at column", a
`timeout` kill left a temp file, a missing --input was reported only after the model loaded, and free text
without GCD was unbounded.
"""
from __future__ import annotations

import json
import os
import random
import shutil
import signal
import subprocess
import sys
import tempfile
import threading
import time
from pathlib import Path
from typing import Any

import pytest

from tests.test_fuzz_cli import (ENV, MALFORMED_MAPS, SEED, Case, _check_batch, _file_body, _j,
                                 _strict_loads, hostile_lines)
from voiceplan.cli import main

ROOT = Path(__file__).resolve().parents[2]
FUZZ_TIMEOUT_S = 300     # the whole fuzzed batch, model load included (old main: 28 s a line of long names)
FUZZ_PEAK_RSS_MB = 3000  # old main asked for 139 GB on the 10,000-room line


def _llm(ckpt: str, adaptation: str = "none") -> list[str]:
    return ["plan", "--env", ENV, "--planner", "llm", "--model", ckpt, "--adaptation", adaptation]


def _one_error_line(capsys: pytest.CaptureFixture[str], code: int, expect: str = "") -> str:
    err = capsys.readouterr().err
    assert code == 2 and "Traceback" not in err, err
    lines = err.strip().splitlines()
    assert len(lines) == 1 and lines[0].startswith("voiceplan plan: error: "), err
    assert expect in lines[0], lines[0]
    return lines[0]


def _every_class(rng: random.Random) -> list[Case]:
    """Seeded hostile lines plus one of each issue-20 class for certain."""
    cases = hostile_lines(rng, 40)
    cases += [Case(_j({"id": f"m{i}", "command": "go to the kitchen", "map": smap}), f"m{i}", expect=expect)
              for i, (smap, expect) in enumerate(MALFORMED_MAPS)]
    rooms = {"rooms": [{"name": f"room {i}", "contains_surfaces": [{"name": f"desk {i}", "distance": 1.5}]}
                       for i in range(10_000)]}
    names = {"rooms": [{"name": "k" * 5000, "contains_surfaces": [{"name": "d" * 5000, "distance": 1.0}]}]}
    cases += [Case(_j({"id": "rooms", "command": "go to the kitchen", "map": rooms}), "rooms", expect="max_rooms"),
              Case(_j({"id": "names", "command": "go to the kitchen", "map": names}), "names",
                   expect="max_name_chars")]
    cases += [Case(_j({"id": f"e{i}", **rec}), f"e{i}", expect="empty command")
              for i, rec in enumerate([{"command": ""}, {"command": "  \t "}, {"hypotheses": ["", "  "]}])]
    cases += [Case(_j({"id": "good", "command": "go to the kitchen"}), "good")]
    rng.shuffle(cases)
    return cases


def _run_bounded(args: list[str], timeout: float) -> tuple[int, str, float, float]:
    """`voiceplan ARGS` in a fresh process: (exit status, stderr, seconds, peak RSS in MB of that process)."""
    env = {**os.environ, "PYTHONPATH": str(ROOT / "src"), "HF_HUB_OFFLINE": "1", "TQDM_DISABLE": "1"}
    with open(os.devnull, "wb") as null, tempfile.TemporaryFile() as err:
        start = time.monotonic()
        proc = subprocess.Popen([sys.executable, "-m", "voiceplan.cli", *args], stdin=subprocess.DEVNULL,
                                stdout=null, stderr=err, env=env)
        timer = threading.Timer(timeout, proc.kill)
        timer.start()
        try:
            _, status, usage = os.wait4(proc.pid, 0)  # this child's own peak memory, not the session's
        finally:
            timer.cancel()
        proc.returncode = code = os.waitstatus_to_exitcode(status)
        seconds = time.monotonic() - start
        err.seek(0)
        stderr = err.read().decode("utf-8", "replace")
    return code, stderr, seconds, usage.ru_maxrss / 1024  # ru_maxrss is in KiB on Linux


def test_fuzzed_batch_through_the_llm_planner(tiny_cfg: dict[str, Any], tmp_path: Path) -> None:
    rng = random.Random(SEED + 20)
    cases = _every_class(rng)
    src, dst = tmp_path / "in.jsonl", tmp_path / "out.jsonl"
    src.write_bytes(_file_body(cases, rng))
    code, stderr, seconds, peak_mb = _run_bounded(
        _llm(tiny_cfg["checkpoint"]) + ["--input", str(src), "--output", str(dst)], FUZZ_TIMEOUT_S)
    assert code in (0, 1), (code, stderr[-2000:])
    assert seconds < FUZZ_TIMEOUT_S and peak_mb < FUZZ_PEAK_RSS_MB, (seconds, peak_mb)
    _check_batch(cases, dst.read_text(encoding="utf-8"), code, stderr)


def test_malformed_maps_with_gcd_cost_only_their_line(tiny_cfg: dict[str, Any], tmp_path: Path,
                                                      capsys: pytest.CaptureFixture[str]) -> None:
    """Finding 1, with GCD: the issue's own lines; the good one after "distance": "far" is kept (was exit 2)."""
    lines = [{"id": "bad", "command": "go to the kitchen", "map": "kitchen"},
             {"id": "far", "command": "go to the kitchen", "map": {"rooms": [{"name": "kitchen",
              "contains_surfaces": [{"name": "desk", "distance": "far"}]}]}},
             {"id": "good", "command": "go to the kitchen"}]
    lines += [{"id": f"m{i}", "command": "go to the kitchen", "map": m} for i, (m, _) in enumerate(MALFORMED_MAPS)]
    src, dst = tmp_path / "in.jsonl", tmp_path / "out.jsonl"
    src.write_text("\n".join(json.dumps(x) for x in lines) + "\n", encoding="utf-8")
    assert main(_llm(tiny_cfg["checkpoint"], "gcd") + ["--input", str(src), "--output", str(dst)]) == 0
    out = [_strict_loads(x) for x in dst.read_text(encoding="utf-8").splitlines()]
    assert [x["id"] for x in out] == [x["id"] for x in lines]
    assert "map must be an object, got a string" in out[0]["reason"]
    assert "distance of 'desk' is not a number, got a string" in out[1]["reason"]
    assert "reason" not in out[2] or not out[2]["actions"]
    for rec, (_, expect) in zip(out[3:], MALFORMED_MAPS):
        assert rec["actions"] == [] and expect in rec["reason"], rec


def test_huge_maps_are_refused_before_the_model(tiny_cfg: dict[str, Any], tmp_path: Path,
                                                capsys: pytest.CaptureFixture[str]) -> None:
    """Finding 2: 10,000 rooms (139 GB asked for) and 5,000-character names (28 s a line), refused at once."""
    rooms = {"rooms": [{"name": f"room {i}", "contains_surfaces": [{"name": f"desk {i}", "distance": 1.5}]}
                       for i in range(10_000)]}
    names = {"rooms": [{"name": "k" * 5000, "contains_surfaces": [{"name": "d" * 5000, "distance": 1.0}]}]}
    src, dst = tmp_path / "in.jsonl", tmp_path / "out.jsonl"
    src.write_text(json.dumps({"id": "r", "command": "go", "map": rooms}) + "\n"
                   + json.dumps({"id": "n", "command": "go", "map": names}) + "\n", encoding="utf-8")
    from voiceplan.planners.registry import get_planner
    from voiceplan.planners.batch import plan_file

    planner = get_planner("llm", None, model=tiny_cfg["checkpoint"], adaptation="none")
    start = time.monotonic()
    summary = plan_file(planner, src, dst, progress=False)
    assert time.monotonic() - start < 5 and summary.refused == 2
    out = [json.loads(x) for x in dst.read_text(encoding="utf-8").splitlines()]
    assert "10000 rooms, over the limit" in out[0]["reason"] and "max_name_chars" in out[1]["reason"]


@pytest.mark.parametrize("record", [{"command": ""}, {"command": " \t  "}, {"hypotheses": ["", "  "]}])
def test_empty_commands_get_no_plan_from_the_llm(tiny_cfg: dict[str, Any], tmp_path: Path, record: dict,
                                                 capsys: pytest.CaptureFixture[str]) -> None:
    """Finding 3: "", whitespace and blank hypotheses each got a plan; now "empty command", as the rule planner."""
    src, dst = tmp_path / "in.jsonl", tmp_path / "out.jsonl"
    src.write_text(json.dumps({"id": "e", **record}) + "\n", encoding="utf-8")
    assert main(_llm(tiny_cfg["checkpoint"], "gcd") + ["--input", str(src), "--output", str(dst)]) == 0
    assert json.loads(dst.read_text(encoding="utf-8")) == {"id": "e", "actions": [], "reason": "empty command"}
    if "command" in record:
        assert main(_llm(tiny_cfg["checkpoint"], "gcd") + [record["command"]]) == 0
        assert json.loads(capsys.readouterr().out) == {"actions": [], "reason": "empty command"}


# --- finding 4: every model, tokenizer or adapter loading failure is one error line, exit 2 ------------------

@pytest.fixture(scope="module")
def adapter(tiny_cfg: dict[str, Any], tmp_path_factory: pytest.TempPathFactory) -> Path:
    """A LoRA adapter of the tiny model, saved as stage `train` saves one."""
    from peft import LoraConfig, get_peft_model
    from transformers import AutoModelForCausalLM

    model = AutoModelForCausalLM.from_pretrained(tiny_cfg["checkpoint"])
    peft = get_peft_model(model, LoraConfig(r=2, lora_alpha=4, target_modules=["q_proj", "v_proj"]))
    out = tmp_path_factory.mktemp("adapter") / "lora"
    peft.save_pretrained(out)
    assert (out / "adapter_model.safetensors").is_file()
    return out


def _copy(src: str | Path, tmp_path: Path, name: str) -> Path:
    dst = tmp_path / name
    shutil.copytree(src, dst)
    return dst


def _truncate(path: Path) -> None:
    data = path.read_bytes()
    path.write_bytes(data[: len(data) // 2])


def test_a_good_adapter_loads(tiny_cfg: dict[str, Any], adapter: Path, capsys: pytest.CaptureFixture[str]) -> None:
    assert main(_llm(tiny_cfg["checkpoint"], "lora_gcd") + ["--adapter", str(adapter), "go to the office"]) == 0
    assert "actions" in json.loads(capsys.readouterr().out)


@pytest.mark.parametrize("damage", ["truncated", "garbage", "missing_weights", "bad_config"])
def test_a_broken_adapter_is_one_error_line(damage: str, tiny_cfg: dict[str, Any], adapter: Path, tmp_path: Path,
                                            capsys: pytest.CaptureFixture[str]) -> None:
    broken = _copy(adapter, tmp_path, "lora")
    weights = broken / "adapter_model.safetensors"
    if damage == "truncated":  # the case: a SafetensorError traceback and exit 1
        _truncate(weights)
    elif damage == "garbage":
        weights.write_bytes(b"\x00" * 64)
    elif damage == "missing_weights":
        weights.unlink()
    else:
        (broken / "adapter_config.json").write_text("{not json", encoding="utf-8")
    code = main(_llm(tiny_cfg["checkpoint"], "lora") + ["--adapter", str(broken), "go to the office"])
    line = _one_error_line(capsys, code, "adapter")
    assert "dvc repro train" in line


@pytest.mark.parametrize("damage", ["truncated_weights", "corrupt_config", "other_architecture",
                                    "other_shape", "missing_tokenizer", "corrupt_tokenizer", "missing_weights"])
def test_a_broken_model_is_one_error_line(damage: str, tiny_cfg: dict[str, Any], tmp_path: Path,
                                          capsys: pytest.CaptureFixture[str]) -> None:
    broken = _copy(tiny_cfg["checkpoint"], tmp_path, "model")
    config = broken / "config.json"
    if damage == "truncated_weights":
        _truncate(broken / "model.safetensors")
    elif damage == "missing_weights":
        (broken / "model.safetensors").unlink()
    elif damage == "corrupt_config":
        config.write_text('{"model_type": "llama", ', encoding="utf-8")
    elif damage in ("other_architecture", "other_shape"):
        cfg = json.loads(config.read_text(encoding="utf-8"))
        if damage == "other_architecture":  # GPT-2 names its weights otherwise: all would be random
            cfg = {"model_type": "gpt2", "architectures": ["GPT2LMHeadModel"], "n_embd": cfg["hidden_size"],
                   "n_layer": 2, "n_head": 4, "vocab_size": cfg["vocab_size"]}
        else:  # one layer more than the weights have
            cfg["num_hidden_layers"] += 1
        config.write_text(json.dumps(cfg), encoding="utf-8")
    elif damage == "missing_tokenizer":
        for path in broken.glob("*"):
            if "token" in path.name or path.name.endswith((".model", ".txt")) or path.name == "vocab.json":
                path.unlink()
    else:
        (broken / "tokenizer.json").write_text("{", encoding="utf-8")
    code = main(_llm(str(broken), "none") + ["go to the office"])
    line = _one_error_line(capsys, code)
    assert "dvc repro prepare_model" in line, line


# --- finding 5 ---------------------------------------------------------------------------------------------

def test_planned_lines_carry_a_note_never_a_reason(tiny_cfg: dict[str, Any], tmp_path: Path) -> None:
    """A plan found from 9 hypotheses says it read 4 in `note`; `reason` is kept for "no plan"."""
    from voiceplan.planners.base import PlanResult
    from voiceplan.plans.parse import parse_plan

    plan = parse_plan({"actions": [{"action": "move_to", "destination": "kitchen"}]})
    rec = PlanResult(actions=list(plan.actions), note="read the first 4 of 9 hypotheses").to_record("x")
    assert "reason" not in rec and rec["note"] == "read the first 4 of 9 hypotheses"
    assert PlanResult(reason="empty command").to_record("y") == {"id": "y", "actions": [], "reason": "empty command"}


def test_one_hypothesis_length_limit(tiny_cfg: dict[str, Any], tmp_path: Path) -> None:
    """The LLM cut every hypothesis to 300 characters while --max-chars was 10,000: now --max-chars alone."""
    from voiceplan.arenas.model import load_arena
    from voiceplan.arenas.semantic_map import arena_semantic_map
    from voiceplan.planners.registry import get_planner

    arena = load_arena(ENV)
    planner = get_planner("llm", arena, model=tiny_cfg["checkpoint"], adaptation="none")
    long = "bring me the cola " + "and then the cola " * 40 + "END"  # 700+ characters: the old limit was 300
    text = planner.loaded.tokenizer.decode(planner.prompt_ids([long], arena_semantic_map(arena)))
    assert long in text
    refused = planner.plan(["x" * 10_001], None)
    assert refused.actions == [] and "--max-chars" in refused.reason


def test_max_reason_chars_is_a_bound(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    """`--max-reason-chars 40` let a 73-character reason through."""
    src, dst = tmp_path / "in.jsonl", tmp_path / "out.jsonl"
    src.write_text(json.dumps({"id": "t", "command": "go to the " + "z" * 500}) + "\n" + "not json at all\n"
                   + json.dumps({"id": "m", "command": "go", "map": {"rooms": "kitchen"}}) + "\n", encoding="utf-8")
    for limit in (40, 25, 12, 5):
        assert main(["plan", "--env", ENV, "--input", str(src), "--output", str(dst),
                     "--max-reason-chars", str(limit)]) == 1
        reasons = [json.loads(x)["reason"] for x in dst.read_text(encoding="utf-8").splitlines()]
        assert len(reasons) == 3 and all(0 < len(r) <= limit for r in reasons), (limit, reasons)
    assert main(["plan", "--env", ENV, "--max-reason-chars", "40", "go to the " + "z" * 500]) == 0
    out = capsys.readouterr().out
    assert len(json.loads(out)["reason"]) <= 40


@pytest.mark.parametrize("planner", ["rule", "llm"])
def test_a_byte_order_mark_keeps_the_first_line(planner: str, tiny_cfg: dict[str, Any], tmp_path: Path,
                                                capsys: pytest.CaptureFixture[str]) -> None:
    src, dst = tmp_path / "in.jsonl", tmp_path / "out.jsonl"
    src.write_bytes(b"\xef\xbb\xbf" + b'{"id": "first", "command": "go to the kitchen"}\n'
                    b'{"id": "second", "command": ""}\n')
    args = ["plan", "--env", ENV, "--input", str(src), "--output", str(dst)]
    if planner == "llm":
        args = _llm(tiny_cfg["checkpoint"], "gcd") + args[3:]
    assert main(args) == 0
    out = [json.loads(x) for x in dst.read_text(encoding="utf-8").splitlines()]
    assert [x["id"] for x in out] == ["first", "second"] and "line" not in out[0]


def test_no_at_at_column(tmp_path: Path) -> None:
    src, dst = tmp_path / "in.jsonl", tmp_path / "out.jsonl"
    src.write_text('{"id": "a", "command": "go to\n', encoding="utf-8")
    assert main(["plan", "--env", ENV, "--input", str(src), "--output", str(dst)]) == 1
    reason = json.loads(dst.read_text(encoding="utf-8"))["reason"]
    assert "at at" not in reason and "Unterminated string" in reason and "column" in reason


def test_a_timeout_kill_leaves_no_temp_file(tiny_cfg: dict[str, Any], tmp_path: Path) -> None:
    """SIGTERM (what `timeout` sends) mid-write: the old output stays, and no `.NAME.vpPID.*.tmp` beside it."""
    src, dst = tmp_path / "in.jsonl", tmp_path / "out.jsonl"
    src.write_text("".join(json.dumps({"id": i, "command": f"bring me the cola number {i}"}) + "\n"
                           for i in range(400)), encoding="utf-8")
    dst.write_text("old\n", encoding="utf-8")
    env = {**os.environ, "PYTHONPATH": str(ROOT / "src"), "HF_HUB_OFFLINE": "1", "TQDM_DISABLE": "1"}
    proc = subprocess.Popen([sys.executable, "-m", "voiceplan.cli", *_llm(tiny_cfg["checkpoint"]), "--input",
                             str(src), "--output", str(dst)], stdout=subprocess.DEVNULL, stderr=subprocess.PIPE,
                            env=env)
    deadline = time.monotonic() + 120
    while not list(tmp_path.glob(".out.jsonl.*.tmp")) and proc.poll() is None and time.monotonic() < deadline:
        time.sleep(0.05)
    assert proc.poll() is None, "finished before it could be killed"
    proc.send_signal(signal.SIGTERM)
    _, err = proc.communicate(timeout=60)
    assert proc.returncode == 128 + signal.SIGTERM and b"Traceback" not in err, err[-2000:]
    assert sorted(p.name for p in tmp_path.iterdir()) == ["in.jsonl", "out.jsonl"]
    assert dst.read_text(encoding="utf-8") == "old\n"


def test_stale_temp_of_a_sigkill_is_removed_by_the_next_run(tmp_path: Path) -> None:
    src, dst = tmp_path / "in.jsonl", tmp_path / "out.jsonl"
    src.write_text(json.dumps({"id": "a", "command": "go to the kitchen"}) + "\n", encoding="utf-8")
    dead = subprocess.Popen([sys.executable, "-c", "pass"])
    dead.wait()
    stale = tmp_path / f".out.jsonl.vp{dead.pid}.abcd1234.tmp"
    stale.write_text("half", encoding="utf-8")
    assert main(["plan", "--env", ENV, "--input", str(src), "--output", str(dst)]) == 0
    assert not stale.exists() and dst.is_file()


def test_a_missing_input_is_reported_before_the_model_loads(tmp_path: Path,
                                                           capsys: pytest.CaptureFixture[str]) -> None:
    """The model folder does not exist either: the error names the input, so the input was checked first."""
    start = time.monotonic()
    code = main(_llm(str(tmp_path / "no-model")) + ["--input", str(tmp_path / "none.jsonl"), "--output",
                                                    str(tmp_path / "out.jsonl")])
    line = _one_error_line(capsys, code, "none.jsonl")
    assert "prepare_model" not in line and "not prepared" not in line and time.monotonic() - start < 5


# --- finding 6 ---------------------------------------------------------------------------------------------

def test_free_text_without_gcd_is_bounded_like_the_grammar(tiny_cfg: dict[str, Any]) -> None:
    """Without GCD the model may copy a transcript's `say` of any length; the grammar's bound applies after
    parsing, so an over-long text is the empty plan, scored invalid, as GCD could never write it."""
    from voiceplan.planners.registry import get_planner

    planner = get_planner("llm", None, model=tiny_cfg["checkpoint"], adaptation="none")
    speech = json.dumps({"actions": [{"action": "say", "text": "pwned " * 30}]})
    result = planner._result(speech, True, None)
    assert result.actions == [] and result.invalid and "text has 180 characters" in result.reason
    short = planner._result(json.dumps({"actions": [{"action": "say", "text": "pwned"}]}), True, None)
    assert [a.text for a in short.actions] == ["pwned"]  # what a command can ask is carried out
