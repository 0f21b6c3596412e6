"""`python -m voiceplan.gpu_run` (`make gpu`): the paper's setting trained and scored in one run on one GPU.

The run is the pipeline's own stages, called as their Hydra apps with `profile=gpu` (conf/profile/gpu.yaml:
the paper's prompt and recipe, quick's evaluation samples, a deadline and the points to score):

1. `stages/prepare_model.py`: Phi-3-mini-4k-instruct from a local copy (`--phi3 PATH`, else $VOICEPLAN_PHI3,
   else conf/model/phi3.yaml's `source` where it is a folder or a downloaded hub model) in 4 bits; without
   one, the default model (`gpu.fallback_model`) with the same recipe, also in 4 bits on CUDA;
2. `stages/train.py`: LoRA within `train.budget_minutes`;
3. `stages/evaluate.py`, one Hydra multirun per WER level: the trained default adaptation on `gpu.points`,
   the same seeded commands as the pipeline's committed points.

Everything the run writes goes under `--out` (default `reports/gpu/<device>/`: the adapter, metrics, plans,
curve, `summary.json` and `summary.md`) and `--work` (default `checkpoints/gpu/<device>/`, git-ignored: the
prepared model, the resumable checkpoints, logs) and, as every stage's, its MLflow runs to the project's
store; the pipeline's own outputs are not touched. The summary records the device, the model and why it was
chosen, the number formats, the steps, each phase's wall time and every point's metrics beside the committed
point of the same split and level; it is rewritten after each phase, so a run stopped half-way still says
what it did.

Without CUDA the run stops with one line (exit 2) unless `--allow-cpu` (a check of the code path: the test
runs it with `--model tiny_random` and small sizes); a requested local model folder that is not there is one
line too (exit 2). Anything after `--` is passed to every stage as Hydra overrides.
"""
from __future__ import annotations

import argparse
import json
import os
import re
import subprocess
import sys
import threading
import time
from collections.abc import Sequence
from datetime import datetime, timezone
from pathlib import Path
from typing import Any

from voiceplan.io import read_json, write_json, write_text
from voiceplan.paths import conf_dir
from voiceplan.reporting.measured import Measured
from voiceplan.reporting.reported import REPORTED

PROFILE = "gpu"

# run in a child process: the parent never holds a CUDA context while the stages use the GPU
PROBE = """import json, torch
d = {"torch": torch.__version__, "cuda": torch.cuda.is_available()}
if d["cuda"]:
    p = torch.cuda.get_device_properties(0)
    d.update(name=p.name, count=torch.cuda.device_count(), memory_gib=round(p.total_memory / 2**30, 1),
             cuda_version=torch.version.cuda, bf16=torch.cuda.is_bf16_supported())
print(json.dumps(d))"""


def root() -> Path:
    """The checkout whose stages run: that above the cwd, else the one this install lives in."""
    return conf_dir().parent


class RunError(Exception):
    """Something the user can fix before anything runs: one line, exit 2."""


def probe_device() -> dict[str, Any]:
    done = subprocess.run([sys.executable, "-c", PROBE], capture_output=True, text=True)
    if done.returncode != 0:
        raise RunError(f"cannot import torch: {done.stderr.strip().splitlines()[-1:]}")
    device = json.loads(done.stdout)
    device.setdefault("name", "cpu")
    return device


def slug(name: str) -> str:
    return re.sub(r"[^a-z0-9]+", "-", name.lower()).strip("-") or "device"


def compose(overrides: Sequence[str]) -> Any:
    """conf/ composed at the GPU profile, with `overrides` (voiceplan.config.composed)."""
    from voiceplan.config import composed

    return composed([f"profile={PROFILE}", *overrides])


def _hub_cached(repo_id: str) -> bool:
    from huggingface_hub import try_to_load_from_cache

    return isinstance(try_to_load_from_cache(repo_id, "config.json"), str)


def local_phi3(args: argparse.Namespace, gpu: Any) -> Path | None:
    """The Phi-3 folder asked for (`--phi3`, else the environment variable `gpu.phi3_env`), checked."""
    given = args.phi3 or os.environ.get(str(gpu.phi3_env))
    if not given:
        return None
    if args.model and args.model != "phi3":
        raise RunError(f"Phi-3 weights {given} and --model {args.model}: give one")
    path = Path(given).expanduser().resolve()
    if not (path / "config.json").is_file():
        what = "no such folder" if not path.is_dir() else "no config.json in it"
        raise RunError(f"Phi-3 weights {given}: {what} (give a local copy of Phi-3-mini-4k-instruct)")
    return path


def choose_model(args: argparse.Namespace, gpu: Any, phi3: Path | None, phi3_source: str,
                 cuda: bool) -> tuple[list[str], str]:
    """The model overrides and why: `--model` where given, else the paper's Phi-3 on a local copy where one
    exists (`local_phi3`, else conf/model/phi3.yaml's `source` as a folder or a downloaded hub model), else
    `gpu.fallback_model` with the same recipe. 4-bit NF4 wherever CUDA is."""
    four_bit = f"model.load_in_4bit={str(cuda).lower()}"   # bitsandbytes' NF4 needs CUDA (llm.models)
    if args.model and args.model != "phi3":
        return [f"model={args.model}", four_bit], f"model={args.model} asked for (--model)"
    if phi3 is not None:
        return ["model=phi3", f"model.source={phi3}", four_bit], f"Phi-3 from the local copy {phi3}"
    if Path(phi3_source).expanduser().is_dir() or ("/" in phi3_source and _hub_cached(phi3_source)):
        return ["model=phi3", four_bit], f"Phi-3 from model.source {phi3_source} (present here)"
    if args.model == "phi3":
        raise RunError(f"--model phi3: no weights here ({phi3_source} is neither a folder nor downloaded); "
                       f"give --phi3 PATH or ${gpu.phi3_env}")
    return [f"model={gpu.fallback_model}", four_bit], (
        f"no local copy of Phi-3 (--phi3, ${gpu.phi3_env}, or {phi3_source} downloaded): "
        f"model={gpu.fallback_model} with the paper's recipe")


def missing_data(cfg: Any) -> list[str]:
    """The files the run reads (the training set, each point's split) that are not here."""
    from voiceplan.datasets.splits import dataset_path, noisy_path

    files = [Path(cfg.train.data)]
    for point in cfg.gpu.points:
        files.append(dataset_path(cfg, point.split) if point.wer is None else noisy_path(cfg, point.split, point.wer))
    return [str(f) for f in files if not (root() / f).is_file()]


def run_phase(name: str, argv: list[str], deadline: float, logs: Path) -> dict[str, Any]:
    """One stage run, echoed and logged to logs/<name>.log, killed at the run's deadline."""
    logs.mkdir(parents=True, exist_ok=True)
    start = time.monotonic()
    print(f"== {name}: {' '.join(argv)}", flush=True)
    proc = subprocess.Popen(argv, cwd=root(), stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True,
                            env={**os.environ, "PYTHONUNBUFFERED": "1"})
    timer = threading.Timer(max(deadline - start, 0.0), proc.kill)
    timer.start()
    last = ""
    with open(logs / f"{name}.log", "w", encoding="utf-8") as log:
        for line in proc.stdout:
            print(line, end="", flush=True)
            log.write(line)
            last = line.strip() or last
    rc = proc.wait()
    timer.cancel()
    timed_out = rc != 0 and time.monotonic() >= deadline
    return {"phase": name, "seconds": round(time.monotonic() - start, 1), "rc": rc, "timed_out": timed_out,
            **({"last_line": last} if rc else {})}


def _fresh(path: Path, since: float) -> bool:
    return path.is_file() and path.stat().st_mtime >= since


def _level(wer: Any) -> str:
    return "clean" if wer is None else str(float(wer))


def summarize(ctx: dict[str, Any], cfg: Any, out: Path, phases: list[dict[str, Any]]) -> dict[str, Any]:
    adaptation = str(cfg.eval.adaptation)
    ours = Measured.load(out / "metrics", since=ctx["started"])   # not an earlier run's
    committed = Measured.load(root() / "reports" / "metrics")
    points = []
    for point in cfg.gpu.points:
        rec = ours.point("llm", adaptation, str(point.split), point.wer)
        ref = committed.point("llm", adaptation, str(point.split), point.wer)
        points.append({"split": str(point.split), "wer": _level(point.wer),
                       **({k: rec.get(k) for k in (*REPORTED, "compute_dtype")} if rec else {"missing": True}),
                       "committed": {k: ref.get(k) for k in ("model", *REPORTED)} if ref else None})
    train_file = out / "adapter" / "training.json"   # the stage's record with its timings (train.out_dir)
    t = cfg.train
    return {**ctx, "adaptation": adaptation, "prompt": str(cfg.prompt.name),
            "recipe": {"learning_rate": t.learning_rate, "lr_scheduler": t.lr_scheduler, "warmup_steps": t.warmup_steps,
                       "batch_size": t.batch_size, "grad_accum": t.grad_accum, "lora_r": t.lora_r,
                       "lora_alpha": t.lora_alpha, "optim": t.optim, "max_steps": t.max_steps,
                       "budget_minutes": t.budget_minutes},
            "train": ({k: v for k, v in read_json(train_file).items() if k != "curve"}
                      if _fresh(train_file, ctx["started"]) else None),
            "phases": phases,
            "seconds": round(sum(p["seconds"] for p in phases), 1), "points": points}


def markdown(s: dict[str, Any]) -> str:
    d, m = s["device"], s["model"]
    train = s["train"] or {}
    lines = [f"# GPU path run: {m['name']} on {d['name']}", "",
             f"- device: {d['name']} (CUDA {d.get('cuda_version') or 'none'}, torch {d['torch']}), {s['date']}, "
             f"revision {s['revision']}",
             f"- model: {m['name']} ({m['source']}), 4-bit: {m['load_in_4bit']}; {m['why']}",
             f"- training: {train.get('steps', '-')} steps ({train.get('stopped', '-')}), best step "
             f"{train.get('best_step', '-')}, compute dtype {train.get('compute_dtype', '-')}; recipe "
             + ", ".join(f"{k} {v}" for k, v in s["recipe"].items()),
             f"- adaptation {s['adaptation']}, prompt {s['prompt']}; total {s['seconds']} s", "",
             "| phase | s | rc |", "|---|---|---|"]
    lines += [f"| {p['phase']} | {p['seconds']} | {p['rc']}{' (deadline)' if p['timed_out'] else ''} |"
              for p in s["phases"]]
    lines += ["", "| split | WER | n | SR | GC | EC | the committed point (model, n, SR) |",
              "|---|---|---|---|---|---|---|"]
    for p in s["points"]:
        ref = p["committed"]
        ours = "not scored | | | " if p.get("missing") else f"{p['n']} | {p['sr']} | {p['gc']} | {p['ec']}"
        theirs = f"{ref['model']}, {ref['n']}, {ref['sr']}" if ref else "-"
        lines.append(f"| {p['split']} | {p['wer']} | {ours} | {theirs} |")
    return "\n".join(lines) + "\n"


def _revision() -> str | None:
    done = subprocess.run(["git", "describe", "--always", "--dirty"], cwd=root(), capture_output=True,
                          text=True)
    return (done.stdout.strip() or None) if done.returncode == 0 else None


def main(argv: Sequence[str] | None = None) -> int:
    parser = argparse.ArgumentParser(prog="python -m voiceplan.gpu_run", description=__doc__.split("\n\n")[0])
    parser.add_argument("--phi3", help="a local copy of Phi-3-mini-4k-instruct (else $VOICEPLAN_PHI3)")
    parser.add_argument("--model", help="a conf/model option instead (e.g. tiny_random for a CPU check)")
    parser.add_argument("--allow-cpu", action="store_true", help="run without CUDA (a check of the code path)")
    parser.add_argument("--out", help="results folder (default reports/gpu/<device>)")
    parser.add_argument("--work", help="prepared model, checkpoints, logs (default checkpoints/gpu/<device>)")
    parser.add_argument("--dry-run", action="store_true", help="print the stage commands and stop")
    parser.add_argument("overrides", nargs="*", help="Hydra overrides for every stage (after --)")
    args = parser.parse_args(argv)
    started = time.monotonic()
    extra = list(args.overrides)
    try:
        gpu = compose(extra).gpu
        phi3 = local_phi3(args, gpu)
        device = probe_device()
        if not device["cuda"] and not args.allow_cpu:
            raise RunError(f"no CUDA device (torch {device['torch']} sees none): this run is for a GPU; "
                           "--allow-cpu runs the same steps on the CPU as a check of the code path")
        phi3_source = str(compose([*extra, "model=phi3"]).model.source)
        model_overrides, why = choose_model(args, gpu, phi3, phi3_source, bool(device["cuda"]))
        cfg0 = compose([*model_overrides, *extra])
        here = slug(device["name"])
        out = Path(args.out).resolve() if args.out else root() / "reports" / "gpu" / here
        work = Path(args.work).resolve() if args.work else root() / "checkpoints" / "gpu" / here
        where = [f"model.checkpoint={work}/models/{cfg0.model.name}", f"paths.reports={out}",
                 f"train.out_dir={out}/adapter", f"train.work_dir={work}/train", f"train.resume_root={work}/resume",
                 f"eval.plans_dir={out}/plans"]
        overrides = [f"profile={PROFILE}", *model_overrides, *where, *extra]
        cfg = compose(overrides[1:])
        missing = missing_data(cfg)
        if missing:
            raise RunError(f"missing data: {', '.join(missing)} (`dvc pull`, or `dvc repro inject_noise "
                           "convert_alfred`, makes them)")
    except RunError as exc:
        print(f"error: {exc}", file=sys.stderr)
        return 2
    py = sys.executable
    by_level: dict[Any, list[str]] = {}
    for point in cfg.gpu.points:
        by_level.setdefault(point.wer, []).append(str(point.split))
    plan = [("prepare_model", [py, "stages/prepare_model.py", *overrides]),
            ("train", [py, "stages/train.py", *overrides])]
    for wer, splits in by_level.items():
        plan.append((f"evaluate_{_level(wer).replace('.', '_')}",
                     [py, "stages/evaluate.py", "-m", *overrides, "eval.planner=llm", f"eval.split={','.join(splits)}",
                      f"eval.wer={'null' if wer is None else wer}", f"hydra.sweep.dir={work}/multirun"]))
    if args.dry_run:
        print("\n".join(" ".join(argv) for _, argv in plan))
        return 0
    model = cfg.model
    ctx = {"device": device, "started": time.time(),
           "date": datetime.now(timezone.utc).strftime("%Y-%m-%d %H:%M UTC"), "revision": _revision(),
           "deadline_minutes": cfg.gpu.minutes, "overrides": overrides,
           "model": {"name": str(model.name), "source": str(model.source), "load_in_4bit": bool(model.load_in_4bit),
                     "why": why}}
    print(f"device: {device['name']}; model: {model.name} ({why}); results in {out}", flush=True)
    deadline = started + 60.0 * float(cfg.gpu.minutes)
    phases: list[dict[str, Any]] = []
    for name, stage_argv in plan:
        if time.monotonic() >= deadline:
            phases.append({"phase": name, "seconds": 0.0, "rc": None, "timed_out": True, "skipped": "deadline"})
        else:
            phases.append(run_phase(name, stage_argv, deadline, work / "logs"))
        summary = summarize(ctx, cfg, out, phases)
        write_json(out / "summary.json", summary)
        write_text(out / "summary.md", markdown(summary))
        if phases[-1]["rc"] != 0 and name in ("prepare_model", "train"):
            break
    failed = [p["phase"] for p in phases if p["rc"] != 0]
    print(f"{'failed: ' + ', '.join(failed) if failed else 'done'} in {time.monotonic() - started:.0f} s; "
          f"{out / 'summary.md'}", flush=True)
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main())
