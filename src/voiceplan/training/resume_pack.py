"""A small, committable copy of an unfinished training run, so it resumes on another machine.

Why: the default adapter takes longer to train than one sitting on a 2-core machine, and `checkpoints/` (the
run's work dir, outside DVC's outputs) is git-ignored: a fresh clone would start from step 0. `pack` copies
what a resume needs from the newest complete checkpoint into `resume/<work dir name>/` (committed while the
run is unfinished, removed once the adapter is final), and stage `train` calls `unpack` before it trains:
when the work dir has no complete checkpoint and the pack carries the run's fingerprint, the pack becomes
the work dir's checkpoint.

What keeps it small (about 10 MB for SmolLM2-135M, LoRA r 16 all-linear, against about 60 MB for the
checkpoint): the LoRA weights in bf16 (the master weights are fp32; bf16 keeps 8 of their 24 mantissa bits,
a relative rounding of at most 0.4 %), and no AdamW moments (`optimizer.pt`, twice the adapter in fp32):
transformers resumes without them, and a resumed run rebuilds them over its first steps, as after warm-up.
So a resume from a pack continues the same data order, schedule, early-stopping state and curve, from
weights rounded to bf16; a resume from the work dir itself is exact.

The schedule needs our help (`restore_schedule`): transformers loads `scheduler.pt` only beside `optimizer.pt`,
so without the moments it restarted the learning-rate schedule at step 0 (found 2026-12-21 in the full run's
log: `learning_rate` 0, 1e-4, 2e-4 ... after the resume at step 1,450). With `constant_with_warmup` that only
repeated the warm-up; a linear or cosine schedule would have climbed back to its peak. The pack's resume now
takes the schedule where it was and, since the AdamW moments start afresh as they did at the run's start,
repeats the run's own warm-up (`train.warmup_steps`) on top of it.
"""
from __future__ import annotations

import argparse
import logging
import shutil
import sys
from pathlib import Path
from typing import Any

from voiceplan.training.callback import STATE_FILE
from voiceplan.training.checkpoints import copy_dir_atomic, last_checkpoint, publish_dir
from voiceplan.training.fingerprint import FINGERPRINT_FILE, CodeChanged, Stamp

log = logging.getLogger(__name__)

WEIGHTS = "adapter_model.safetensors"
BEST = "best"                      # train_adapter keeps the best adapter in <work dir>/best (a symlink)
# what a resume reads, besides the weights (transformers' trainer state, scheduler, RNG; our callback state)
KEPT = ("adapter_config.json", "trainer_state.json", "scheduler.pt", "rng_state.pth", "training_args.bin",
        STATE_FILE)


def _bf16_copy(source: Path, target: Path) -> None:
    import torch
    from safetensors.torch import load_file, save_file

    tensors = {k: v.to(torch.bfloat16) if v.is_floating_point() else v for k, v in load_file(source).items()}
    save_file(tensors, str(target), metadata={"format": "pt"})


def restore_schedule(scheduler: Any, checkpoint: str | Path, warmup_steps: int) -> bool:
    """Put a learning-rate schedule back where a pack's checkpoint left it (see the module doc): its state
    from `scheduler.pt`, the optimizer's rates set from it, and for LambdaLR schedules (transformers' own) its
    factors scaled by k / `warmup_steps` over the first `warmup_steps` steps k after the resume. The scaling
    wraps each factor in a plain function, which the scheduler's state_dict leaves out, so a later checkpoint
    saves the plain schedule and an exact resume from it runs the schedule unscaled. Returns whether there
    was a schedule to restore."""
    import torch

    path = Path(checkpoint) / "scheduler.pt"
    if not path.is_file():
        return False
    scheduler = getattr(scheduler, "scheduler", scheduler)    # accelerate's wrapper, where there is one
    scheduler.load_state_dict(torch.load(path, weights_only=True))
    start, steps = int(scheduler.last_epoch), int(warmup_steps)
    factors = getattr(scheduler, "lr_lambdas", None)
    if factors is not None and steps > 0:
        def rewarmed(factor: Any) -> Any:
            def scaled(step: int) -> float:
                k = step - start
                return factor(step) * (k / steps if 0 <= k < steps else 1.0)
            return scaled

        scheduler.lr_lambdas = [rewarmed(f) for f in factors]
        rates = [base * f(start) for base, f in zip(scheduler.base_lrs, scheduler.lr_lambdas)]
    else:
        rates = list(scheduler.get_last_lr())
    for group, rate in zip(scheduler.optimizer.param_groups, rates):
        group["lr"] = rate
    scheduler._last_lr = rates
    return True


def pack(work_dir: str | Path, pack_dir: str | Path) -> Path | None:
    """Write the pack of the newest complete checkpoint in `work_dir` to `pack_dir` (replacing an older
    pack atomically); None when there is no complete checkpoint yet."""
    work_dir, pack_dir = Path(work_dir), Path(pack_dir)
    checkpoint = last_checkpoint(work_dir, STATE_FILE)
    if checkpoint is None or Stamp.read(work_dir) is None:
        return None
    staging = pack_dir.parent / f".{pack_dir.name}.staging"
    shutil.rmtree(staging, ignore_errors=True)
    target = staging / checkpoint.name
    target.mkdir(parents=True)
    for name in KEPT:
        if (checkpoint / name).is_file():
            shutil.copy2(checkpoint / name, target / name)
    _bf16_copy(checkpoint / WEIGHTS, target / WEIGHTS)
    best = work_dir / BEST
    if (best / WEIGHTS).is_file() and (work_dir / f"{BEST}.json").is_file():
        # the kept adapter the run would publish if it never beats it again (the same bytes as the
        # checkpoint's when that is the best one: git stores them once)
        (staging / BEST).mkdir()
        for name in ("adapter_config.json",):
            shutil.copy2(best / name, staging / BEST / name)
        _bf16_copy(best / WEIGHTS, staging / BEST / WEIGHTS)
        shutil.copy2(work_dir / f"{BEST}.json", staging / f"{BEST}.json")
    shutil.copy2(work_dir / FINGERPRINT_FILE, staging / FINGERPRINT_FILE)
    copy_dir_atomic(staging, pack_dir)
    shutil.rmtree(staging, ignore_errors=True)
    return pack_dir / checkpoint.name


def unpack(pack_dir: str | Path, work_dir: str | Path, stamp: Stamp) -> Path | None:
    """Seed `work_dir` (already opened for the run `stamp`) from the pack when the work dir has no complete
    checkpoint of its own and the pack is of the same run; returns the checkpoint it made. A pack of the same
    settings made by other code raises CodeChanged (voiceplan.training.fingerprint)."""
    pack_dir, work_dir = Path(pack_dir), Path(work_dir)
    if not pack_dir.is_dir() or last_checkpoint(work_dir, STATE_FILE) is not None:
        return None
    found = Stamp.read(pack_dir)
    if found is None or found.settings != stamp.settings:
        log.warning("resume pack %s is of another run (fingerprint %s, this run %s): not used",
                    pack_dir, found.settings if found else None, stamp.settings)
        return None
    if found.code != stamp.code:
        raise CodeChanged(pack_dir, found, stamp)
    packed = last_checkpoint(pack_dir, STATE_FILE)
    if packed is None:
        return None
    if (pack_dir / BEST / WEIGHTS).is_file() and (pack_dir / f"{BEST}.json").is_file():
        publish_dir(work_dir / BEST, lambda tmp: shutil.copytree(pack_dir / BEST, tmp, dirs_exist_ok=True))
        shutil.copy2(pack_dir / f"{BEST}.json", work_dir / f"{BEST}.json")
    found.write(work_dir)                       # the stamp travels with its acceptances
    target = copy_dir_atomic(packed, work_dir / packed.name)   # last: its presence makes the resume
    log.info("resuming from the committed pack %s (step %s)", packed, packed.name.removeprefix("checkpoint-"))
    return target


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(prog="python -m voiceplan.training.resume_pack", description=__doc__.split("\n")[0])
    parser.add_argument("work_dir", help="the run's work dir (train.work_dir), e.g. checkpoints/smollm2-135m-lora-full")
    parser.add_argument("pack_dir", nargs="?", help="where the pack goes (default: resume/<work dir name>)")
    args = parser.parse_args(argv)
    out = pack(args.work_dir, args.pack_dir or Path("resume") / Path(args.work_dir).name)
    if out is None:
        print(f"error: no complete checkpoint in {args.work_dir}", file=sys.stderr)
        return 2
    size = sum(p.stat().st_size for p in out.parent.rglob("*") if p.is_file())
    print(f"packed {out} ({size / 1e6:.1f} MB)")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
