"""The layers declared in pyproject.toml ([tool.importlinter]) hold, and no import cycle exists anywhere
in src/voiceplan (module level, and between the top-level packages)."""
from __future__ import annotations

import os
import shutil
import subprocess
import sys
from collections.abc import Iterable
from pathlib import Path

import grimp
import pytest

ROOT = Path(__file__).resolve().parents[1]


def _env() -> dict[str, str]:
    # the worktree's src first, whichever checkout the venv's editable install points at
    return {**os.environ, "PYTHONPATH": os.pathsep.join([str(ROOT / "src"), os.environ.get("PYTHONPATH", "")])}


def strongly_connected(nodes: Iterable[str], edges) -> list[set[str]]:
    """Tarjan's algorithm, iterative: the groups of nodes that reach each other (cycles), size > 1."""
    index: dict[str, int] = {}
    low: dict[str, int] = {}
    stack: list[str] = []
    on_stack: set[str] = set()
    groups: list[set[str]] = []
    counter = 0
    for root in sorted(nodes):
        if root in index:
            continue
        work = [(root, iter(sorted(edges(root))))]
        index[root] = low[root] = counter
        counter += 1
        stack.append(root)
        on_stack.add(root)
        while work:
            node, children = work[-1]
            for child in children:
                if child not in index:
                    index[child] = low[child] = counter
                    counter += 1
                    stack.append(child)
                    on_stack.add(child)
                    work.append((child, iter(sorted(edges(child)))))
                    break
                if child in on_stack:
                    low[node] = min(low[node], index[child])
            else:
                work.pop()
                if work:
                    low[work[-1][0]] = min(low[work[-1][0]], low[node])
                if low[node] == index[node]:
                    group = set()
                    while True:
                        member = stack.pop()
                        on_stack.discard(member)
                        group.add(member)
                        if member == node:
                            break
                    if len(group) > 1:
                        groups.append(group)
    return groups


@pytest.fixture(scope="module")
def graph() -> grimp.ImportGraph:
    sys.path.insert(0, str(ROOT / "src"))
    try:
        return grimp.build_graph("voiceplan", cache_dir=None)
    finally:
        sys.path.remove(str(ROOT / "src"))


def test_import_contracts_hold() -> None:
    exe = shutil.which("lint-imports", path=str(Path(sys.executable).parent)) or shutil.which("lint-imports")
    assert exe, "import-linter is not installed (pip install -e '.[dev]')"
    done = subprocess.run([exe, "--no-cache"], cwd=ROOT, env=_env(), capture_output=True, text=True)
    assert done.returncode == 0, done.stdout[-4000:] + done.stderr[-2000:]


def test_graph_is_this_checkout(graph: grimp.ImportGraph) -> None:
    assert "voiceplan.paths" in graph.modules and "voiceplan.evaluation.points" in graph.modules


def test_no_module_import_cycles(graph: grimp.ImportGraph) -> None:
    cycles = strongly_connected(graph.modules, graph.find_modules_directly_imported_by)
    assert cycles == [], f"import cycles: {[sorted(c) for c in cycles]}"


def test_no_cycles_between_top_level_packages(graph: grimp.ImportGraph) -> None:
    def top(module: str) -> str:
        return ".".join(module.split(".")[:2])

    packages = {top(m) for m in graph.modules if m != "voiceplan"}

    def edges(package: str) -> set[str]:
        return {top(i) for m in graph.modules if top(m) == package
                for i in graph.find_modules_directly_imported_by(m) if i != "voiceplan" and top(i) != package}

    cycles = strongly_connected(packages, edges)
    assert cycles == [], f"packages that import each other: {[sorted(c) for c in cycles]}"


def test_cycle_finder_finds_cycles() -> None:
    toy = {"a": {"b"}, "b": {"c"}, "c": {"a"}, "d": {"a"}, "e": {"e"}}
    assert strongly_connected(toy, toy.__getitem__) == [{"a", "b", "c"}]
