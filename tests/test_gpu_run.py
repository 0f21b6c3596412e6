"""The GPU path (`python -m voiceplan.gpu_run`, conf/profile/gpu.yaml): its one-line refusals, its recipe and
samples, and one run end to end on the CPU with the tiny random model (`--allow-cpu`), every output under
tmp_path."""
from __future__ import annotations

import json
import os
import shutil
import subprocess
import sys
import time
from pathlib import Path

import pytest
import yaml

ROOT = Path(__file__).resolve().parents[1]


def _gpu_run(*args: str, timeout: int = 60) -> subprocess.CompletedProcess:
    env = {**os.environ, "PYTHONPATH": str(ROOT / "src")}
    env.pop("VOICEPLAN_PHI3", None)
    return subprocess.run([sys.executable, "-m", "voiceplan.gpu_run", *args], cwd=ROOT, env=env,
                          capture_output=True, text=True, timeout=timeout)


def _compose(*overrides: str):
    from hydra import compose, initialize_config_dir
    from hydra.core.global_hydra import GlobalHydra

    GlobalHydra.instance().clear()
    with initialize_config_dir(str(ROOT / "conf"), version_base=None):
        cfg = compose("config", overrides=list(overrides))
    GlobalHydra.instance().clear()
    return cfg


def test_profile_is_the_papers_recipe_on_quicks_samples():
    """profile=gpu trains with conf/train/default.yaml's recipe (what quick changed for the CPU put back) and
    the paper's prompt, and plans the same seeded commands as quick's (the committed) points."""
    gpu, quick = _compose("profile=gpu"), _compose("profile=quick")
    paper = yaml.safe_load((ROOT / "conf/train/default.yaml").read_text())
    for key in ("learning_rate", "lr_scheduler", "warmup_steps", "batch_size", "grad_accum", "lora_r",
                "lora_alpha", "target_modules", "eval_every", "patience"):
        assert gpu.train[key] == paper[key], key
    assert gpu.prompt.name == "paper" and gpu.seed == quick.seed
    assert gpu.eval.llm_sample == quick.eval.llm_sample
    assert gpu.train.budget_minutes < gpu.gpu.minutes <= 15


def test_a_missing_local_model_is_one_line_exit_2(tmp_path):
    done = _gpu_run("--phi3", str(tmp_path / "nowhere"), "--allow-cpu")
    assert done.returncode == 2
    assert done.stderr.strip().splitlines() == [
        f"error: Phi-3 weights {tmp_path / 'nowhere'}: no such folder (give a local copy of Phi-3-mini-4k-instruct)"]


def test_without_cuda_it_refuses_unless_allowed():
    import torch

    if torch.cuda.is_available():
        pytest.skip("this machine has CUDA")
    done = _gpu_run()
    assert done.returncode == 2 and done.stderr.startswith("error: no CUDA device")
    assert "--allow-cpu" in done.stderr and len(done.stderr.strip().splitlines()) == 1


def test_dry_run_writes_only_under_out_and_work(tiny_data, tmp_path):
    done = _gpu_run("--allow-cpu", "--dry-run", "--out", str(tmp_path / "out"), "--work", str(tmp_path / "work"),
                    "--", f"paths.data={tiny_data}", *points_here(tiny_data))
    assert done.returncode == 0, done.stderr
    commands = done.stdout.strip().splitlines()
    assert [c.split()[1] for c in commands] == ["stages/prepare_model.py", "stages/train.py", "stages/evaluate.py",
                                               "stages/evaluate.py"]
    for command in commands:
        assert "profile=gpu" in command and "model=smollm2" in command   # no Phi-3 here: the fallback
        assert f"paths.reports={tmp_path / 'out'}" in command and f"train.work_dir={tmp_path / 'work'}/train" in command
    assert "eval.wer=null" in commands[2] and "eval.wer=0.3" in commands[3]
    assert not (tmp_path / "out").exists()


@pytest.fixture(scope="module")
def tiny_data(tmp_path_factory):
    """The files the run reads, small, made by the project's generators and noise model (smoke sizes); the
    ALFRED points read the first commands of the checkout's converted splits where it has them."""
    from omegaconf import OmegaConf

    from voiceplan.asr.noise import NoiseModel
    from voiceplan.datasets.splits import dataset_path, load_examples, noisy_path
    from voiceplan.io import write_jsonl
    from voiceplan.pipeline import generate_commands

    base = tmp_path_factory.mktemp("gpudata")
    cfg = _compose("profile=smoke", f"paths.data={base}", f"paths.reports={base}/reports",
                   f"tracking.uri=sqlite:///{base}/generate.db")
    generate_commands.run(cfg)
    model = NoiseModel(seed=0, n_hypotheses=4, **OmegaConf.to_container(cfg.noise.model, resolve=True))
    for split in ("gpsr2024_seen", "gpsr2024_unseen"):
        clean = load_examples(dataset_path(cfg, split))
        write_jsonl(noisy_path(cfg, split, 0.3), (e.to_record() for e in model.noisy_copy(clean, 0.3, 0)))
    train = [e for split in ("gpsr_train", "egpsr_train") for e in load_examples(dataset_path(cfg, split))]
    write_jsonl(base / "noisy" / "train.jsonl",
                (e.to_record() for e in [*model.noisy_copy(train, 0.1, 0), *model.catastrophic_examples(train, 4, 0)]))
    alfred = [ROOT / "data" / "alfred" / f"{split}.jsonl" for split in ("alfred_valid_seen", "alfred_valid_unseen")]
    if all(path.is_file() for path in alfred):
        (base / "alfred").mkdir()
        for path in alfred:
            with path.open(encoding="utf-8") as fh:
                (base / "alfred" / path.name).write_text("".join(next(fh) for _ in range(3)), encoding="utf-8")
    return base


def points_here(tiny_data: Path) -> list[str]:
    """No converted ALFRED in this checkout (a clean clone, CI): the gpsr2024 points only."""
    return [] if (tiny_data / "alfred").is_dir() else [
        "gpu.points=[{split: gpsr2024_seen, wer: null}, {split: gpsr2024_unseen, wer: null}, "
        "{split: gpsr2024_seen, wer: 0.3}, {split: gpsr2024_unseen, wer: 0.3}]"]


def test_cpu_run_end_to_end(tiny_data, tmp_path):
    """The whole run on the CPU with the tiny random Llama: prepare, train 2 steps, score every point (2
    commands each), summary.json and summary.md beside the adapter, nothing outside --out and --work."""
    out, work = tmp_path / "out", tmp_path / "work"
    points = points_here(tiny_data)
    before = {p: p.exists() for p in (ROOT / "reports" / "gpu", ROOT / "checkpoints" / "gpu")}
    start = time.monotonic()
    done = _gpu_run("--allow-cpu", "--model", "tiny_random", "--out", str(out), "--work", str(work), "--",
                    f"paths.data={tiny_data}", f"tracking.uri=sqlite:///{tmp_path / 'mlflow.db'}",
                    "train.max_steps=2", "train.eval_every=2", "train.grad_accum=1", "train.limit=16",
                    "train.dev.per_split=1", "train.threads=1", "decoding.threads=1", "decoding.max_new_tokens=16",
                    "eval.llm_sample.clean=2", "eval.llm_sample.wer=2", *points, timeout=600)
    seconds = time.monotonic() - start
    assert done.returncode == 0, done.stdout[-3000:] + done.stderr[-3000:]
    summary = json.loads((out / "summary.json").read_text())
    assert summary["device"]["cuda"] is False and summary["device"]["name"] == "cpu"
    assert summary["model"]["name"] == "tiny-random-llama" and summary["model"]["load_in_4bit"] is False
    assert [p["phase"] for p in summary["phases"]] == ["prepare_model", "train", "evaluate_clean", "evaluate_0_3"]
    assert all(p["rc"] == 0 and p["seconds"] > 0 for p in summary["phases"])
    assert summary["train"]["steps"] == 2 and summary["recipe"]["learning_rate"] == 2e-4
    assert summary["prompt"] == "paper" and summary["adaptation"] == "lora_gcd"
    assert len(summary["points"]) == (4 if points else 6)
    for point in summary["points"]:
        assert point["n"] == 2 and 0.0 <= point["sr"] <= 1.0, point
        assert point["compute_dtype"] in ("bfloat16", "float32")
    assert (out / "adapter" / "adapter_config.json").is_file()
    assert "| gpsr2024_seen | clean | 2 |" in (out / "summary.md").read_text()
    assert (work / "logs" / "train.log").is_file()
    assert {p: p.exists() for p in before} == before
    print(f"gpu_run on the CPU (tiny_random): {seconds:.0f} s; phases "
          + ", ".join(f"{p['phase']} {p['seconds']} s" for p in summary["phases"]))
    shutil.rmtree(work / "models", ignore_errors=True)


def test_past_the_deadline_phases_are_skipped_and_said_so(tiny_data, tmp_path):
    """gpu.minutes bounds the whole run: a phase not begun by then is skipped, the summary says so (no
    point scored, nothing from an earlier run taken for this one's), exit 1."""
    out = tmp_path / "out"
    stale = out / "metrics" / "eval" / "llm-lora_gcd" / "gpsr2024_seen-clean.json"
    stale.parent.mkdir(parents=True)
    stale.write_text(json.dumps({"planner": "llm", "adaptation": "lora_gcd", "split": "gpsr2024_seen",
                                 "wer": "clean", "n": 9, "sr": 1.0}))
    os.utime(stale, (0, 0))
    done = _gpu_run("--allow-cpu", "--model", "tiny_random", "--out", str(out), "--work", str(tmp_path / "work"),
                    "--", f"paths.data={tiny_data}", "gpu.minutes=0", *points_here(tiny_data))
    assert done.returncode == 1, done.stderr
    summary = json.loads((out / "summary.json").read_text())
    assert [p.get("skipped") for p in summary["phases"]] == ["deadline"]   # prepare_model not begun: stop there
    assert all(p["missing"] for p in summary["points"]) and summary["train"] is None
    assert "| gpsr2024_seen | clean | not scored |" in (out / "summary.md").read_text()


def test_the_summary_reads_points_by_identity_with_every_reported_metric(tmp_path):
    """summarize reads this run's points and the committed ones through reporting.measured (the identity each
    file records, an earlier run's file left out) and copies every reported metric, sr_or_empty included."""
    from omegaconf import OmegaConf

    from voiceplan.gpu_run import summarize
    from voiceplan.reporting.reported import REPORTED

    folder = tmp_path / "out" / "metrics" / "eval" / "any-name"
    folder.mkdir(parents=True)
    metrics = dict.fromkeys(REPORTED[1:], 0.5)
    ours = {"planner": "llm", "adaptation": "lora_gcd", "split": "gpsr2024_seen", "n": 2, **metrics}
    (folder / "a.json").write_text(json.dumps({**ours, "wer": "clean", "compute_dtype": "float32"}))
    (folder / "b.json").write_text(json.dumps({**ours, "wer": 0.3}))
    os.utime(folder / "b.json", (0, 0))   # an earlier run's
    cfg = OmegaConf.create({
        "eval": {"adaptation": "lora_gcd"}, "prompt": {"name": "paper"},
        "gpu": {"points": [{"split": "gpsr2024_seen", "wer": None}, {"split": "gpsr2024_seen", "wer": 0.3}]},
        "train": dict.fromkeys(("learning_rate", "lr_scheduler", "warmup_steps", "batch_size", "grad_accum",
                                "lora_r", "lora_alpha", "optim", "max_steps", "budget_minutes"), 1)})
    summary = summarize({"started": time.time() - 60}, cfg, tmp_path / "out", [])
    clean, noisy = summary["points"]
    assert (clean["split"], clean["wer"], clean["compute_dtype"]) == ("gpsr2024_seen", "clean", "float32")
    assert all(clean[k] == ours[k] for k in REPORTED) and "sr_or_empty" in clean
    assert noisy["wer"] == "0.3" and noisy["missing"] is True
