"""`voiceplan plan --planner rule`: one command prints plan JSON; a JSONL batch keeps going past bad lines."""
from __future__ import annotations

import json
import subprocess
import sys
from pathlib import Path

from voiceplan.cli import main


def test_plan_one_command_prints_plan_json(capsys) -> None:
    code = main(["plan", "--env", "robocup2024", "--planner", "rule", "bring me a cola from the kitchen cabinet"])
    assert code == 0
    out = json.loads(capsys.readouterr().out)
    assert out["actions"] == [
        {"action": "move_to", "destination": "kitchen cabinet"},
        {"action": "find_object", "object": "cola", "output": "obj1"},
        {"action": "pick", "object": "obj1"},
        {"action": "move_to", "destination": "operator"},
        {"action": "give", "object": "obj1", "person": "operator"},
    ]


def test_unplannable_command_prints_an_empty_plan_with_reason(capsys) -> None:
    assert main(["plan", "--env", "robocup2024", "go to the garage"]) == 0
    out = json.loads(capsys.readouterr().out)
    assert out["actions"] == [] and "garage" in out["reason"]


def test_console_script_runs_as_a_process() -> None:
    run = subprocess.run([sys.executable, "-m", "voiceplan.cli", "plan", "--env", "gpsr2018", "--planner", "rule",
                          "follow me to the kitchen"], capture_output=True, text=True, timeout=120)
    assert run.returncode == 0, run.stderr
    assert json.loads(run.stdout)["actions"] == [{"action": "follow", "destination": "kitchen", "person": "operator"}]


def test_batch_with_a_bad_line_goes_on(tmp_path: Path, capsys) -> None:
    lines = [
        json.dumps({"id": "a", "command": "go to the kitchen"}),
        "{not json",
        json.dumps({"id": "c", "hypotheses": ["asdf", "bring me a cola from the desk"]}),
        json.dumps({"id": "d", "command": "asdf qwerty"}),
        json.dumps({"id": "e", "command": 5}),
    ]
    src, dst = tmp_path / "in.jsonl", tmp_path / "out.jsonl"
    src.write_text("\n".join(lines) + "\n", encoding="utf-8")
    # exit 1: some lines were unreadable; they get an entry naming the line, with their own id if readable
    assert main(["plan", "--env", "robocup2024", "--planner", "rule", "--input", str(src), "--output", str(dst)]) == 1
    out = [json.loads(line) for line in dst.read_text(encoding="utf-8").splitlines()]
    assert [r["id"] for r in out] == ["a", None, "c", "d", "e"]
    assert out[0]["actions"] == [{"action": "move_to", "destination": "kitchen"}]
    assert out[1]["actions"] == [] and out[1]["line"] == 2 and out[1]["reason"].startswith("input line 2: not JSON")
    assert out[2]["actions"][0] == {"action": "move_to", "destination": "desk"}
    assert out[3]["actions"] == [] and out[3]["reason"] and "line" not in out[3]
    assert out[4]["actions"] == [] and out[4]["line"] == 5 and "'command'" in out[4]["reason"]
