"""A throwaway copy of the checkout (tracked and untracked-not-ignored files, a fresh git repo) for tests
that run DVC stages without touching the real work tree."""
from __future__ import annotations

import shutil
import subprocess
from pathlib import Path


def copy_checkout(root: Path, dest: Path) -> None:
    listed = subprocess.run(["git", "ls-files", "--cached", "--others", "--exclude-standard", "-z"],
                            cwd=root, capture_output=True, text=True, check=True).stdout
    for rel in filter(None, listed.split("\0")):
        src = root / rel
        if src.is_file():
            (dest / rel).parent.mkdir(parents=True, exist_ok=True)
            shutil.copy2(src, dest / rel)
    subprocess.run(["git", "init", "-q"], cwd=dest, check=True)
