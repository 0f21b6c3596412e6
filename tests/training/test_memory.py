"""Freed heap pages go back to the system at a checkpoint, and the call is harmless where glibc is absent."""
from __future__ import annotations

import sys

import pytest

from voiceplan.training import memory


@pytest.mark.skipif(not sys.platform.startswith("linux"), reason="glibc's malloc_trim and /proc are Linux's")
def test_trim_returns_freed_heap_pages():
    if memory._libc_trim() is None:
        pytest.skip("no glibc malloc_trim here")
    # 256 MB in 64 KB blocks (below glibc's mmap threshold, so in the heap), then all but every 64th freed:
    # the survivors pin the heap, so free() alone cannot give the pages back
    blocks = [bytearray(64 * 1024) for _ in range(4096)]
    for b in blocks:
        b[::4096] = b"\x01" * len(b[::4096])          # touch every page
    kept = blocks[::64]
    del blocks
    before = memory.resident_bytes()
    assert memory.release_freed_memory()
    after = memory.resident_bytes()
    assert before is not None and after is not None
    assert before - after > 100 * 2**20, (before, after)
    assert all(b[0] == 1 for b in kept)               # what is still held is untouched


def test_without_malloc_trim_nothing_happens(monkeypatch):
    monkeypatch.setattr(memory, "_libc_trim", lambda: None)
    assert memory.release_freed_memory() is False
    memory.ReleaseMemoryCallback().on_save(None, None, None)   # no error either way

