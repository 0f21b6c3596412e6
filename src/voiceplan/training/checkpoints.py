"""Where training keeps its resumable state, and replacing a directory atomically.

The trainer's checkpoints (adapter, optimizer, scheduler, RNG, trainer state, the early-stopping state) live
in a work directory *outside* the stage's DVC outputs (`train.work_dir`, default `checkpoints/`): DVC deletes
a stage's `outs` before running it, which would throw away what a killed run left to resume from. The work
directory is stamped with what makes the run (voiceplan.training.fingerprint: settings, data, code), so a
run is never resumed from, or republished as, another run's checkpoints.
"""
from __future__ import annotations

import hashlib
import os
import re
import shutil
import tempfile
from collections.abc import Callable
from pathlib import Path
from typing import Any

def publish_dir(target: str | Path, write: Callable[[Path], Any]) -> Path:
    """Fill a fresh temporary directory with `write(tmp)`, then swap it in for `target`.

    `target` is a symlink to a versioned sibling (`<name>.<n>`); replacing the symlink is one atomic
    rename, so a reader (or a kill) only ever sees the old complete directory or the new one.
    """
    target = Path(target)
    target.parent.mkdir(parents=True, exist_ok=True)
    tmp = Path(tempfile.mkdtemp(prefix=f".{target.name}.", suffix=".tmp", dir=target.parent))
    umask = os.umask(0)
    os.umask(umask)
    os.chmod(tmp, 0o777 & ~umask)   # mkdtemp makes 0700; the kept adapter gets the usual permissions
    try:
        write(tmp)
        previous = target.resolve() if target.is_symlink() else None
        n = 1 + max((int(m.group(1)) for p in target.parent.iterdir()
                     if (m := re.fullmatch(re.escape(target.name) + r"\.(\d+)", p.name))), default=0)
        final = target.parent / f"{target.name}.{n}"
        os.replace(tmp, final)
        link = target.parent / f".{target.name}.link.tmp"
        if link.is_symlink() or link.exists():
            link.unlink()
        link.symlink_to(final.name)
        if target.exists() and not target.is_symlink():
            shutil.rmtree(target)       # a plain directory left by an older layout
        os.replace(link, target)
        if previous is not None and previous != final and previous.exists():
            shutil.rmtree(previous)
        return final
    finally:
        if tmp.exists():
            shutil.rmtree(tmp)


def copy_dir_atomic(source: str | Path, target: str | Path) -> Path:
    """Copy a directory's files to `target` (a plain directory, e.g. a DVC output), replacing it whole."""
    from voiceplan.io import atomic_dir

    with atomic_dir(target) as tmp:
        shutil.copytree(Path(source).resolve(), tmp, dirs_exist_ok=True)
    return Path(target)


def file_digest(path: str | Path) -> str:
    digest = hashlib.sha256()
    with open(path, "rb") as fh:
        for block in iter(lambda: fh.read(1 << 20), b""):
            digest.update(block)
    return digest.hexdigest()


def last_checkpoint(work_dir: str | Path, state_file: str) -> Path | None:
    """The newest `checkpoint-N` that is complete (its early-stopping state, written last, is there)."""
    found = []
    for path in Path(work_dir).glob("checkpoint-*"):
        m = re.fullmatch(r"checkpoint-(\d+)", path.name)
        if m and (path / state_file).exists() and (path / "trainer_state.json").exists():
            found.append((int(m.group(1)), path))
    return max(found)[1] if found else None
