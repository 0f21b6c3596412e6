"""Rewrite the code deps of every dvc.yaml stage to exactly the voiceplan code it runs.

`python tools/dvc_deps.py` prints the stages whose listed code differs from their import closure;
`--write` replaces each stage's `src/voiceplan/...` deps in place (comments, order of the other deps and
everything else kept), a whole folder where the stage runs every file in it, else the files. The closure is
the one tests/test_dvc_deps.py checks (voiceplan.runner.closure, the registry narrowed to the planner an
evaluation stage names), so after a move or a split of modules this makes that test pass without hand edits.
"""
from __future__ import annotations

import argparse
import re
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
SRC = ROOT / "src"
sys.path[:0] = [str(SRC), str(ROOT / "tests")]

from test_dvc_deps import STAGES, stage_code  # noqa: E402  (the test's own reader, not a copy)

CODE_SUFFIXES = (".py", ".yaml")


def code_files(folder: Path) -> set[Path]:
    return {f for f in folder.rglob("*") if f.is_file() and f.suffix in CODE_SUFFIXES and "__pycache__" not in f.parts}


def minimal_deps(files: set[Path]) -> list[str]:
    """The fewest paths covering `files` and nothing else: the highest folders all of whose code is in it."""
    package = SRC / "voiceplan"
    chosen: list[Path] = []
    for path in sorted(files):
        if any(c in path.parents for c in chosen):
            continue
        top = path
        for parent in path.parents:
            if parent == package or not code_files(parent) <= files:
                break
            top = parent
        chosen.append(top)
    return sorted(str(p.relative_to(ROOT)) for p in chosen)


def stage_block(text: str, stage: str) -> tuple[int, int]:
    start = re.search(rf"^  {re.escape(stage)}:\n", text, flags=re.M)
    assert start, stage
    end = re.search(r"^  \S", text[start.end():], flags=re.M)
    return start.start(), start.end() + (end.start() if end else len(text) - start.end())


def rewrite(text: str, stage: str, deps: list[str]) -> str:
    a, b = stage_block(text, stage)
    block = text[a:b]
    lines = block.split("\n")
    src = [i for i, line in enumerate(lines) if re.match(r"^      - src/voiceplan/", line)]
    if not src:
        script = next(i for i, line in enumerate(lines) if re.match(r"^      - stages/", line))
        src = [script + 1]
        insert_at, remove = script + 1, []
    else:
        insert_at, remove = src[0], src
    kept = [line for i, line in enumerate(lines) if i not in set(remove)]
    offset = sum(1 for i in remove if i < insert_at)
    kept[insert_at - offset:insert_at - offset] = [f"      - {d}" for d in deps]
    return text[:a] + "\n".join(kept) + text[b:]


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--write", action="store_true", help="rewrite dvc.yaml in place")
    args = parser.parse_args()
    path = ROOT / "dvc.yaml"
    text = path.read_text(encoding="utf-8")
    changed = []
    for stage, body in STAGES.items():
        listed = [d for d in body.get("deps", []) if isinstance(d, str) and d.startswith("src/voiceplan/")]
        wanted = minimal_deps(stage_code(None, stage))
        if listed != wanted:
            changed.append(stage)
            text = rewrite(text, stage, wanted)
    print("\n".join(f"{s}: code deps differ" for s in changed) or "every stage lists exactly its code")
    if args.write and changed:
        path.write_text(text, encoding="utf-8")
    return 1 if changed and not args.write else 0


if __name__ == "__main__":
    raise SystemExit(main())
