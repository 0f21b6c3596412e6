"""The voiceplan code a module runs: its static import closure, read from the source (no import executed).

Why here and not only in a test: the `train` stage's checkpoint fingerprint covers the code that trains
(voiceplan.training.fingerprint), so a run made by other code is never resumed or republished; which code
that is must be computed the same way at run time as the dependency test computes `dvc.yaml` deps. The test
(tests/test_dvc_deps.py) checks this reader against grimp's import graph.

A module's imports are every `import voiceplan...` / `from voiceplan... import ...` / relative import in its
file, at any depth (imports inside functions count: they run when the function does), its parent packages
(importing `a.b.c` executes `a/__init__` and `a/b/__init__`), and the package data files (`*.yaml`) it
names. Modules loaded by name (`importlib.import_module`) are invisible to a reader: a module that does so
must be declared in `dynamic`, or `closure` refuses, so no loaded code goes uncounted.
"""
from __future__ import annotations

import ast
import re
from collections.abc import Callable, Iterable, Mapping
from pathlib import Path

PACKAGE = "voiceplan"
_DATA_FILE = re.compile(r"""["']([\w.-]+\.ya?ml)["']""")


class UndeclaredDynamicImport(ValueError):
    """A module in the closure loads modules by name and nobody said which."""


def package_dir() -> Path:
    """The `voiceplan` package folder this code runs from (src/voiceplan in a checkout)."""
    return Path(__file__).resolve().parents[1]


def module_file(module: str, root: Path | None = None) -> Path:
    """The source file of a dotted module name under the package folder's parent."""
    base = (root or package_dir().parent).joinpath(*module.split("."))
    return base / "__init__.py" if base.is_dir() else base.with_suffix(".py")


def _exists(module: str, root: Path) -> bool:
    return module_file(module, root).is_file()


def direct_imports(module: str, root: Path | None = None) -> set[str]:
    """The voiceplan modules `module`'s source imports anywhere in its body (`from pkg import name` adds
    `pkg.name` when that is a module)."""
    root = root or package_dir().parent
    path = module_file(module, root)
    tree = ast.parse(path.read_text(encoding="utf-8"), filename=str(path))
    is_package = path.name == "__init__.py"
    found: set[str] = set()
    for node in ast.walk(tree):
        if isinstance(node, ast.Import):
            found.update(a.name for a in node.names if a.name.split(".")[0] == PACKAGE)
        elif isinstance(node, ast.ImportFrom):
            if node.level:   # relative: resolved against the importing module's package
                parts = module.split(".") if is_package else module.split(".")[:-1]
                parts = parts[:len(parts) - (node.level - 1)]
                base = ".".join(parts + ([node.module] if node.module else []))
            else:
                base = node.module or ""
            if base.split(".")[0] != PACKAGE:
                continue
            found.add(base)
            found.update(f"{base}.{a.name}" for a in node.names if _exists(f"{base}.{a.name}", root))
    return {m for m in found if _exists(m, root)}


def loads_by_name(module: str, root: Path | None = None) -> bool:
    """Whether the module calls `importlib.import_module` (or `__import__`) anywhere."""
    path = module_file(module, root or package_dir().parent)
    for node in ast.walk(ast.parse(path.read_text(encoding="utf-8"), filename=str(path))):
        if isinstance(node, ast.Call):
            name = node.func.attr if isinstance(node.func, ast.Attribute) else getattr(node.func, "id", "")
            if name in ("import_module", "__import__"):
                return True
    return False


def closure(roots: Iterable[str], dynamic: Mapping[str, Iterable[str]] | None = None,
            root: Path | None = None, direct: Callable[[str], Iterable[str]] | None = None) -> set[str]:
    """The modules loading `roots` executes: their imports, transitively, and each one's parent packages.

    `dynamic`: importer -> the modules it loads by name. A module that loads modules by name and is not a
    key of `dynamic` raises UndeclaredDynamicImport. `direct(module)`: its direct imports (default: read
    from the source, `direct_imports`; the dependency test passes grimp's graph to check this reader).
    """
    root = root or package_dir().parent
    if direct is None:
        def direct(module: str) -> set[str]:
            return direct_imports(module, root)
    dynamic = {k: set(v) for k, v in (dynamic or {}).items()}
    done: set[str] = set()
    todo = [m for m in roots if _exists(m, root)]
    while todo:
        module = todo.pop()
        if module in done:
            continue
        done.add(module)
        parts = module.split(".")
        todo.extend(".".join(parts[:i]) for i in range(1, len(parts)))
        todo.extend(direct(module))
        if module in dynamic:
            todo.extend(dynamic[module])
        elif loads_by_name(module, root):
            raise UndeclaredDynamicImport(f"{module} loads modules by name; declare which (closure(dynamic=...))")
    return done


def closure_files(roots: Iterable[str], dynamic: Mapping[str, Iterable[str]] | None = None,
                  root: Path | None = None) -> set[Path]:
    """The source and package data files running `roots` reads (the inert root `voiceplan/__init__.py`, which
    holds only the version, left out)."""
    root = root or package_dir().parent
    files: set[Path] = set()
    for module in closure(roots, dynamic, root):
        path = module_file(module, root)
        files.add(path)
        files.update(path.parent / name for name in _DATA_FILE.findall(path.read_text(encoding="utf-8"))
                     if (path.parent / name).is_file())
    files.discard(root / PACKAGE / "__init__.py")
    return files
