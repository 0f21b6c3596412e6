"""Every stage's `deps` in dvc.yaml cover the voiceplan code it runs, so editing a module (a figure
function, a split loader) reruns exactly the stages whose outputs it can change.

A stage's code is the import closure (grimp, static, including imports inside functions) of the
voiceplan modules its `stages/<stage>.py` imports, plus every package those modules are loaded through,
plus the package data files (`*.yaml`) a module names.
"""
from __future__ import annotations

import ast
import re
import sys
from pathlib import Path

import grimp
import pytest
import yaml

ROOT = Path(__file__).resolve().parents[1]
SRC = ROOT / "src"
STAGES = yaml.safe_load((ROOT / "dvc.yaml").read_text(encoding="utf-8"))["stages"]
_DATA_FILE = re.compile(r"""["']([\w.-]+\.ya?ml)["']""")


@pytest.fixture(scope="module")
def graph() -> grimp.ImportGraph:
    sys.path.insert(0, str(SRC))
    try:
        return grimp.build_graph("voiceplan", cache_dir=None)
    finally:
        sys.path.remove(str(SRC))


def module_file(module: str) -> Path:
    base = SRC.joinpath(*module.split("."))
    return base / "__init__.py" if base.is_dir() else base.with_suffix(".py")


def script_imports(script: Path) -> set[str]:
    tree = ast.parse(script.read_text(encoding="utf-8"))
    found = set()
    for node in ast.walk(tree):
        if isinstance(node, ast.ImportFrom) and node.module and node.module.split(".")[0] == "voiceplan":
            found.add(node.module)
            found.update(f"{node.module}.{a.name}" for a in node.names)  # `from pkg import module`
        elif isinstance(node, ast.Import):
            found.update(a.name for a in node.names if a.name.split(".")[0] == "voiceplan")
    return found


def dynamic_imports() -> dict[str, set[str]]:
    """Modules loaded with importlib from registries grimp cannot read: importer -> what it loads."""
    from voiceplan.cli import SUBCOMMAND_MODULES
    from voiceplan.planners.base import PLANNERS

    return {
        "voiceplan.planners.base": {spec.split(":")[0] for spec in PLANNERS.values()},
        "voiceplan.commands.registry": {f"voiceplan.commands.{m}" for m in ("gpsr", "egpsr", "gpsr2024")},
        "voiceplan.cli": set(SUBCOMMAND_MODULES),
    }


def closure(graph: grimp.ImportGraph, roots: set[str]) -> set[str]:
    """The modules loading `roots` executes: their imports, transitively, and each one's parent packages."""
    dynamic = dynamic_imports()
    done: set[str] = set()
    todo = [m for m in roots if m in graph.modules]
    while todo:
        module = todo.pop()
        if module in done:
            continue
        done.add(module)
        parts = module.split(".")
        todo.extend(".".join(parts[:i]) for i in range(1, len(parts)))
        todo.extend(graph.find_modules_directly_imported_by(module))
        todo.extend(dynamic.get(module, ()))
    return done


def stage_code(graph: grimp.ImportGraph, stage: str) -> set[Path]:
    """The source and data files under src/voiceplan that running `stage` reads."""
    script = ROOT / STAGES[stage]["cmd"].split()[1]
    files = set()
    for module in closure(graph, script_imports(script)):
        path = module_file(module)
        files.add(path)
        files.update(path.parent / name for name in _DATA_FILE.findall(path.read_text(encoding="utf-8"))
                     if (path.parent / name).exists())
    # the root package holds only the version string (test_root_package_is_inert): no stage lists it
    files.discard(SRC / "voiceplan" / "__init__.py")
    return files


def covered(path: Path, deps: list[Path]) -> bool:
    return any(path == d or d in path.parents for d in deps)


def listed(stage: str) -> list[Path]:
    return [ROOT / (d if isinstance(d, str) else next(iter(d))) for d in STAGES[stage].get("deps", [])]


@pytest.mark.parametrize("stage", sorted(STAGES))
def test_deps_cover_the_stage_code(graph: grimp.ImportGraph, stage: str) -> None:
    script = ROOT / STAGES[stage]["cmd"].split()[1]
    deps = listed(stage)
    assert script in deps, f"{stage}: dvc.yaml does not list its script {script.relative_to(ROOT)}"
    code = stage_code(graph, stage)
    assert code, f"{stage}: no voiceplan module found behind {script.relative_to(ROOT)}"
    missing = sorted(str(p.relative_to(ROOT)) for p in code if not covered(p, deps))
    assert not missing, f"{stage}: dvc.yaml deps miss code the stage runs: {missing}"


@pytest.mark.parametrize("stage", sorted(STAGES))
def test_deps_list_no_code_the_stage_does_not_run(graph: grimp.ImportGraph, stage: str) -> None:
    code = stage_code(graph, stage)
    stale = [str(d.relative_to(ROOT)) for d in listed(stage)
             if SRC in d.parents and not any(p == d or d in p.parents for p in code)]
    assert not stale, f"{stage}: dvc.yaml lists code the stage never imports: {stale}"


def test_root_package_is_inert() -> None:
    tree = ast.parse((SRC / "voiceplan" / "__init__.py").read_text(encoding="utf-8"))
    assert not [n for n in ast.walk(tree) if isinstance(n, (ast.Import, ast.ImportFrom))]


def test_closure_follows_parent_packages_and_function_imports(graph: grimp.ImportGraph) -> None:
    mods = closure(graph, {"voiceplan.pipeline.check_ground_truth"})
    # `from voiceplan.sim import score` sits inside a function; voiceplan.sim's __init__ loads the executor
    assert {"voiceplan.sim", "voiceplan.sim.executor", "voiceplan.pipeline"} <= mods


def test_every_importlib_registry_is_declared(graph: grimp.ImportGraph) -> None:
    dynamic = dynamic_imports()
    users = {m for m in graph.modules if "import_module(" in module_file(m).read_text(encoding="utf-8")}
    assert users <= set(dynamic), f"declare what these load in dynamic_imports(): {sorted(users - set(dynamic))}"
    assert all(m in graph.modules for loaded in dynamic.values() for m in loaded)
