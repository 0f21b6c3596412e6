"""The parallel repro (voiceplan.runner.parallel): the group's stages run side by side, each with its share of
the threads, after their upstream stage, and leave the pipeline as `dvc repro` would (nothing stale)."""
import json
import subprocess
import sys
from pathlib import Path

import yaml

from voiceplan.runner.parallel import base_name, main, plan_repro, thread_env

# A group stage `point@a-b`: it writes the thread count it was given, then waits (up to 60 s) until its sibling
# `point@b-a` has started too, which only happens when the two run at the same time.
POINT = """\
import json, os, pathlib, sys, time
pair = sys.argv[1]
me, other = pair.split("-")
pathlib.Path(f"started_{me}").touch()
deadline = time.time() + 60
while not pathlib.Path(f"started_{other}").exists() and time.time() < deadline:
    time.sleep(0.05)
pathlib.Path(f"point_{pair}.json").write_text(json.dumps({
    "threads": os.environ.get("OMP_NUM_THREADS"), "saw_other": pathlib.Path(f"started_{other}").exists(),
    "input": pathlib.Path("data.txt").read_text()}))
"""
WRITE = "python -c \"import pathlib; pathlib.Path('{name}').write_text('{text}')\""


def _run(repo: Path, *args: str) -> str:
    return subprocess.run(list(args), cwd=repo, check=True, capture_output=True, text=True).stdout


def _pipeline(repo: Path) -> None:
    """prepare -> point@a-b, point@b-a (their command marks them as LLM planning) -> report, in a fresh git + DVC
    repository."""
    repo.mkdir()
    _run(repo, "git", "init", "-q")
    _run(repo, sys.executable, "-m", "dvc", "init", "-q")
    (repo / "point.py").write_text(POINT)
    stages = {
        "prepare": {"cmd": WRITE.format(name="data.txt", text="prepared"), "outs": [{"data.txt": {"cache": False}}]},
        "point": {"matrix": {"pair": ["a-b", "b-a"]}, "cmd": "python point.py ${item.pair} eval.planner=llm",
                  "deps": ["data.txt", "point.py"], "outs": [{"point_${item.pair}.json": {"cache": False}}]},
        "report": {"cmd": WRITE.format(name="report.txt", text="done"),
                   "deps": ["point_a-b.json", "point_b-a.json"], "outs": [{"report.txt": {"cache": False}}]},
    }
    (repo / "dvc.yaml").write_text(yaml.safe_dump({"stages": stages}))


def test_base_name_of_a_matrix_item() -> None:
    assert base_name("evaluate_llm_wer@lora_gcd-gpsr2024_seen-0.0") == "evaluate_llm_wer"
    assert base_name("dvc.yaml:train") == "train"


def test_threads_are_shared_out_and_never_zero() -> None:
    assert thread_env(2, cores=2)["OMP_NUM_THREADS"] == "1"
    assert thread_env(2, cores=16)["MKL_NUM_THREADS"] == "8"
    assert thread_env(4, cores=2)["OMP_NUM_THREADS"] == "1"


def test_the_group_runs_side_by_side_after_its_upstream(tmp_path: Path) -> None:
    repo = tmp_path / "repo"
    _pipeline(repo)
    plan = plan_repro(repo, ["point"])
    assert plan.upstream == ["prepare"]
    assert plan.group == ["point@a-b", "point@b-a"]
    assert plan_repro(repo) == plan        # by default the group is what plans with the LLM (the command says so)
    assert plan_repro(repo, ["report"]).group == ["report"]

    assert main(["--root", str(repo), "--jobs", "2"]) == 0
    for pair in ("a-b", "b-a"):
        point = json.loads((repo / f"point_{pair}.json").read_text())
        assert point == {"threads": thread_env(2)["OMP_NUM_THREADS"], "saw_other": True, "input": "prepared"}
    assert (repo / "report.txt").read_text() == "done"
    status = json.loads(_run(repo, sys.executable, "-m", "dvc", "status", "--json"))
    assert status == {}
    lock = yaml.safe_load((repo / "dvc.lock").read_text())["stages"]
    assert {"prepare", "point@a-b", "point@b-a", "report"} <= set(lock)
    assert plan_repro(repo, ["point"]).group == []
