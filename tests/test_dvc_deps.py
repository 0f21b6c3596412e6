"""Every stage's `deps` in dvc.yaml are exactly the voiceplan code it runs, so editing a module (a figure
function, a split loader) reruns exactly the stages whose outputs it can change, and no others.

A stage's code is the import closure (static, including imports inside functions) of the voiceplan
modules its `stages/<stage>.py` imports, plus every package those modules are loaded through, plus the
package data files (`*.yaml`) a module names: voiceplan.runner.closure, the reader the train stage's
checkpoint stamp uses too, checked here against grimp's import graph. A directory dep is allowed only when
every file under it is in the closure; otherwise the files are listed.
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


_PLANNER_ARG = re.compile(r"\beval\.planner=(\w+)")


def stage_planner(stage: str) -> str | None:
    """The planner an evaluation stage's command names (`eval.planner=rule`), None for other stages."""
    found = _PLANNER_ARG.findall(STAGES[stage]["cmd"])
    assert len(set(found)) <= 1, f"{stage}: its command names several planners: {found}"
    return found[0] if found else None


PARAMS = yaml.safe_load((ROOT / "params.yaml").read_text(encoding="utf-8"))


def stage_planners(stage: str) -> list[str] | None:
    """The planners a stage builds by name: an evaluation stage's one (`eval.planner=`), or the `planners` list
    of a params group the stage reads (stage asr_study: `asr_study.planners`); None: it names none."""
    one = stage_planner(stage)
    if one:
        return [one]
    for param in STAGES[stage].get("params", []):
        group = PARAMS.get(param) if isinstance(param, str) else None
        if isinstance(group, dict) and isinstance(group.get("planners"), list):
            return [str(p) for p in group["planners"]]
    return None


def dynamic_imports(planner: str | list[str] | None = None) -> dict[str, set[str]]:
    """Modules loaded with importlib from registries grimp cannot read: importer -> what it loads. With
    `planner` (a name or several), the planner registry loads only those families and those their entries
    `use` (the cascade builds the rule parser and the LLM by name): what a stage planning with them runs."""
    from voiceplan.cli import SUBCOMMAND_MODULES
    from voiceplan.commands.registry import FAMILY_MODULES
    from voiceplan.planners.registry import planner_entry, planner_names, used_families

    names = [planner] if isinstance(planner, str) else planner
    families = sorted({f for name in names for f in used_families(name)}) if names else planner_names()
    return {
        "voiceplan.planners.registry": {planner_entry(name).module for name in families},
        "voiceplan.commands.registry": {f"voiceplan.commands.{m}" for m in FAMILY_MODULES},
        "voiceplan.cli": set(SUBCOMMAND_MODULES),
    }


def grimp_closure(graph: grimp.ImportGraph, roots: set[str]) -> set[str]:
    """The same closure with grimp's import graph as the source of direct imports (a check of our reader)."""
    from voiceplan.runner.closure import closure

    return closure(roots, dynamic_imports(), root=SRC, direct=graph.find_modules_directly_imported_by)


def stage_code(graph: grimp.ImportGraph, stage: str) -> set[Path]:
    """The source and data files under src/voiceplan that running `stage` reads."""
    from voiceplan.runner.closure import closure_files

    script = ROOT / STAGES[stage]["cmd"].split()[1]
    return closure_files(script_imports(script), dynamic_imports(stage_planners(stage)), root=SRC)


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


def test_package_inits_import_nothing() -> None:
    """Importing one module never drags in its siblings (issue 18): a package `__init__` holds its docstring."""
    heavy = {}
    for init in sorted(SRC.joinpath("voiceplan").rglob("__init__.py")):
        tree = ast.parse(init.read_text(encoding="utf-8"))
        found = [n.lineno for n in ast.walk(tree) if isinstance(n, (ast.Import, ast.ImportFrom))
                 and not (isinstance(n, ast.ImportFrom) and n.module == "__future__")]
        if found:
            heavy[str(init.relative_to(SRC))] = found
    assert not heavy, f"package __init__ files that import (line numbers): {heavy}"


@pytest.mark.parametrize("stage", sorted(STAGES))
def test_the_closure_reader_agrees_with_grimp(graph: grimp.ImportGraph, stage: str) -> None:
    from voiceplan.runner.closure import closure

    roots = script_imports(ROOT / STAGES[stage]["cmd"].split()[1])
    dynamic = dynamic_imports(stage_planners(stage))
    assert closure(roots, dynamic, root=SRC) == closure(roots, dynamic, root=SRC,
                                                        direct=graph.find_modules_directly_imported_by)


@pytest.mark.parametrize("stage", sorted(STAGES))
def test_directory_deps_hold_only_code_the_stage_runs(graph: grimp.ImportGraph, stage: str) -> None:
    code = stage_code(graph, stage)
    loose = {str(d.relative_to(ROOT)): sorted(str(f.relative_to(d)) for f in d.rglob("*")
                                              if f.is_file() and f.suffix in (".py", ".yaml") and f not in code)
             for d in listed(stage) if SRC in d.parents and d.is_dir()}
    loose = {d: files for d, files in loose.items() if files}
    assert not loose, f"{stage}: directory deps hold files the stage never runs (list the files instead): {loose}"


FAMILY_CODE = {"rule": ("voiceplan/planners/rule",),
               "llm": ("voiceplan/planners/llm", "voiceplan/llm"),
               "cascade": ("voiceplan/planners/cascade.py",)}


@pytest.mark.parametrize("stage", sorted(s for s in STAGES if stage_planner(s)))
def test_each_evaluation_stage_depends_on_its_own_planner_only(graph: grimp.ImportGraph, stage: str) -> None:
    """An LLM edit never makes the rule baseline stale, nor a rule edit the LLM's points (issue 34): no rule
    stage lists LLM code and no LLM stage the rule parser, in dvc.yaml and in the code the stage runs."""
    from voiceplan.planners.registry import used_families

    own = stage_planner(stage)
    assert stage.startswith(f"evaluate_{own}_"), f"{stage}: an evaluation stage is named after its planner"
    assert ROOT / "conf" / "planner" / f"{own}.yaml" in listed(stage), \
        f"{stage}: dvc.yaml does not list its planner's entry conf/planner/{own}.yaml"
    mine = used_families(own)   # the cascade's points run the families it uses too
    foreign = [d for family, dirs in FAMILY_CODE.items() if family not in mine for d in dirs]
    foreign += [f"conf/planner/{family}.yaml" for family in FAMILY_CODE if family not in mine]
    deps = [str(d.relative_to(ROOT)) for d in listed(stage)]
    runs = [str(p.relative_to(SRC)) for p in stage_code(graph, stage)]
    for where, paths in (("dvc.yaml lists", deps), ("the stage runs", runs)):
        bad = [p for p in paths if any(f in p for f in foreign)]
        assert not bad, f"{stage} ({own}): {where} another planner's code: {bad}"


def test_a_cascade_point_runs_both_families_it_uses() -> None:
    """The cascade builds the rule parser and the LLM by name (conf/planner/cascade.yaml `uses`), so the
    closure of the registry narrowed to it holds both families' code, and a future evaluate_cascade_* stage's
    deps are complete; narrowed to the rule parser it holds neither the cascade nor the LLM."""
    from voiceplan.runner.closure import closure

    cascade = closure({"voiceplan.planners.registry"}, dynamic_imports("cascade"), root=SRC)
    assert {"voiceplan.planners.cascade", "voiceplan.planners.rule.planner", "voiceplan.planners.llm.factory",
            "voiceplan.llm.decoding"} <= cascade
    rule = closure({"voiceplan.planners.registry"}, dynamic_imports("rule"), root=SRC)
    assert "voiceplan.planners.rule.planner" in rule
    assert not {m for m in rule if m.startswith(("voiceplan.planners.cascade", "voiceplan.planners.llm",
                                                 "voiceplan.llm"))}


def test_closure_follows_parent_packages_and_function_imports(graph: grimp.ImportGraph) -> None:
    mods = grimp_closure(graph, {"voiceplan.pipeline.check_ground_truth"})
    # `from voiceplan.sim.metrics import score` sits inside a function; importing it runs voiceplan.sim's __init__
    assert {"voiceplan.sim", "voiceplan.sim.metrics", "voiceplan.pipeline"} <= mods


def test_every_importlib_registry_is_declared(graph: grimp.ImportGraph) -> None:
    dynamic = dynamic_imports()
    from voiceplan.runner.closure import loads_by_name

    users = {m for m in graph.modules if loads_by_name(m, SRC)}
    assert users <= set(dynamic), f"declare what these load in dynamic_imports(): {sorted(users - set(dynamic))}"
    assert all(m in graph.modules for loaded in dynamic.values() for m in loaded)
