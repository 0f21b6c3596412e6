"""Give the C heap's freed pages back to the system at each checkpoint, so a long run's memory stays flat.

Why: every micro-batch has its own width, so its activations have sizes the allocator has not seen; glibc keeps
the freed blocks in its heap for reuse, fragmented, and the process's resident memory climbs. Measured in the
full run (2-core, 24 GB machine, 2026-12-21): the stage's RSS went from 20.9 GB to 23.6 GB in 130 steps and
had to be restarted before the kernel's OOM killer took it; one `malloc_trim(0)` called into the running stage
at step 950 took its RSS from 14.9 GB to 8.4 GB. Trimming returns only memory nobody holds, so the weights,
the optimizer and every number trained stay as they are.

Elsewhere than Linux with glibc there is no `malloc_trim`, and this does nothing.
"""
from __future__ import annotations

import ctypes
import ctypes.util
import logging
from pathlib import Path
from typing import Any

from transformers import TrainerCallback

log = logging.getLogger(__name__)


def resident_bytes() -> int | None:
    """This process's resident memory (Linux: /proc/self/status), or None where it cannot be read."""
    try:
        for line in Path("/proc/self/status").read_text(encoding="ascii").splitlines():
            if line.startswith("VmRSS:"):
                return int(line.split()[1]) * 1024
    except (OSError, ValueError, IndexError):
        return None
    return None


def _libc_trim() -> Any:
    name = ctypes.util.find_library("c")
    if name is None:
        return None
    try:
        return getattr(ctypes.CDLL(name), "malloc_trim", None)
    except OSError:
        return None


def release_freed_memory() -> bool:
    """Return the heap's free pages to the system (glibc `malloc_trim(0)`); False where there is none."""
    trim = _libc_trim()
    if trim is None:
        return False
    trim.argtypes, trim.restype = [ctypes.c_size_t], ctypes.c_int
    before = resident_bytes()
    trim(0)
    after = resident_bytes()
    if before is not None and after is not None:
        log.info("freed heap returned: RSS %.1f -> %.1f GB", before / 2**30, after / 2**30)
    return True


class ReleaseMemoryCallback(TrainerCallback):
    """Calls `release_freed_memory` after each checkpoint (`train.save_every` steps, and every evaluation)."""

    def on_save(self, args: Any, state: Any, control: Any, **kwargs: Any) -> None:
        release_freed_memory()
