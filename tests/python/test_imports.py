"""The import graph of the package: acyclic, and layered (library < experiments < cli).

Every module is parsed with ``ast``; every ``import`` and ``from ... import`` counts, at module
level and inside functions, ``if TYPE_CHECKING:`` blocks included (relative imports resolved).
``from antisway.x import y`` depends on ``antisway.x`` (or on ``antisway.x.y`` when that is a
module); ``import antisway.x`` on ``antisway.x``; importing a package depends on its
``__init__``. The implicit import of a parent package is not an edge (every module would then
depend on ``antisway/__init__.py``).
"""

from __future__ import annotations

import ast
import pathlib
from typing import Dict, List, Optional, Set

import antisway

ROOT = pathlib.Path(antisway.__file__).parent
#: Function-local imports are allowed only for these optional or heavy third-party packages (the
#: animation encoders, Parquet and python-control are optional features).
LAZY_OK = {"matplotlib", "pandas", "dask", "cmaes", "PIL", "imageio_ffmpeg", "pyarrow", "control", "scipy"}


def module_name(path: pathlib.Path) -> str:
    rel = path.relative_to(ROOT.parent).with_suffix("")
    parts = list(rel.parts)
    if parts[-1] == "__init__":
        parts = parts[:-1]
    return ".".join(parts)


def modules() -> Dict[str, pathlib.Path]:
    found = {module_name(p): p for p in sorted(ROOT.rglob("*.py"))}
    # Extension modules (antisway._core) are nodes too, read from their stubs (.pyi).
    for p in sorted(ROOT.rglob("*.pyi")):
        found.setdefault(module_name(p), p)
    return found


MODULES = modules()


def is_package(name: str) -> bool:
    return MODULES[name].name == "__init__.py"


def resolve(name: str, node: ast.ImportFrom) -> str:
    """The absolute module a ``from`` import names (relative ones resolved)."""
    if not node.level:
        return node.module or ""
    base = name.split(".") if is_package(name) else name.split(".")[:-1]
    base = base[: len(base) - (node.level - 1)]
    return ".".join(base + ([node.module] if node.module else []))


def imports(name: str) -> List[tuple]:
    """(target module, line, local) for every import in module ``name``; local = inside a def."""
    tree = ast.parse(MODULES[name].read_text(encoding="utf-8"))
    out: List[tuple] = []

    def visit(node: ast.AST, local: bool) -> None:
        for child in ast.iter_child_nodes(node):
            inner = local or isinstance(child, (ast.FunctionDef, ast.AsyncFunctionDef, ast.Lambda))
            if isinstance(child, ast.Import):
                out.extend((a.name, child.lineno, local) for a in child.names)
            elif isinstance(child, ast.ImportFrom):
                mod = resolve(name, child)
                for a in child.names:
                    sub = f"{mod}.{a.name}"
                    out.append((sub if sub in MODULES else mod, child.lineno, local))
            visit(child, inner)

    visit(tree, False)
    return out


def internal(target: str) -> Optional[str]:
    """The package module an import target is (or is inside), else None (third party)."""
    parts = target.split(".")
    for k in range(len(parts), 0, -1):
        cand = ".".join(parts[:k])
        if cand in MODULES:
            return cand
    return None


def graph() -> Dict[str, Set[str]]:
    g: Dict[str, Set[str]] = {m: set() for m in MODULES}
    for m in MODULES:
        for target, _, _ in imports(m):
            t = internal(target)
            if t is not None and t != m:
                g[m].add(t)
    return g


def find_cycle(g: Dict[str, Set[str]]) -> Optional[List[str]]:
    WHITE, GREY, BLACK = 0, 1, 2
    colour = {m: WHITE for m in g}
    stack: List[str] = []

    def dfs(m: str) -> Optional[List[str]]:
        colour[m] = GREY
        stack.append(m)
        for t in sorted(g[m]):
            if colour[t] == GREY:
                return stack[stack.index(t):] + [t]
            if colour[t] == WHITE:
                found = dfs(t)
                if found:
                    return found
        stack.pop()
        colour[m] = BLACK
        return None

    for m in sorted(g):
        if colour[m] == WHITE:
            found = dfs(m)
            if found:
                return found
    return None


def layer(m: str) -> str:
    if m == "antisway":
        return "facade"
    if m == "antisway.cli" or m.startswith("antisway.cli."):
        return "cli"
    if m == "antisway.experiments" or m.startswith("antisway.experiments."):
        return "experiments"
    return "library"


def test_the_walk_sees_the_layout():
    for m in ("antisway", "antisway._core", "antisway.scenario", "antisway.simulation", "antisway.result", "antisway.io",
              "antisway.experiments", "antisway.experiments.report", "antisway.cli", "antisway.cli.run"):
        assert m in MODULES, m
    g = graph()
    assert "antisway.scenario" in g["antisway.simulation"]  # a from-import is an edge
    assert "antisway.cli.run" in g["antisway.cli"]  # "from antisway.cli import run" names the submodule


def test_resolve_relative_imports():
    node = ast.parse("from ..io import x").body[0]
    assert resolve("antisway.experiments.report", node) == "antisway.io"
    node = ast.parse("from . import run").body[0]
    assert resolve("antisway.cli", node) == "antisway.cli"


def test_find_cycle_reports_one():
    assert find_cycle({"a": {"b"}, "b": {"c"}, "c": {"a"}}) == ["a", "b", "c", "a"]
    assert find_cycle({"a": {"b"}, "b": set()}) is None


def test_import_graph_is_acyclic():
    cycle = find_cycle(graph())
    assert cycle is None, "import cycle: " + " -> ".join(cycle or [])


def test_layers():
    bad = []
    for m, targets in graph().items():
        for t in targets:
            if layer(m) == "library" and layer(t) != "library":
                bad.append(f"library module {m} imports {t}")
            if layer(m) == "facade" and layer(t) != "library":
                bad.append(f"the facade antisway/__init__.py imports {t} (serve it lazily through _LAZY)")
            if layer(m) == "experiments" and layer(t) in ("cli", "facade"):
                bad.append(f"experiments module {m} imports {t}")
            if layer(m) != "facade" and t == "antisway":
                bad.append(f"{m} imports the facade antisway/__init__.py (import the module instead)")
    assert not bad, "\n".join(sorted(bad))


def test_function_local_imports_are_only_for_heavy_optional_packages():
    bad = []
    for m in MODULES:
        for target, line, local in imports(m):
            if local and target.split(".")[0] not in LAZY_OK:
                bad.append(f"{m}:{line}: function-local import of {target}")
    assert not bad, "\n".join(bad)


def test_importing_antisway_is_light():
    import subprocess
    import sys

    code = "import sys, antisway, antisway.cli; print(sorted({'matplotlib', 'pandas', 'dask', 'cmaes'} & set(sys.modules)))"
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True)
    assert out.stdout.strip() == "[]"


def test_importing_antisway_loads_neither_experiments_nor_cli():
    import subprocess
    import sys

    code = ("import sys, antisway; print(sorted(m for m in sys.modules "
            "if m.split('.')[:2] in (['antisway', 'experiments'], ['antisway', 'cli'])))")
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True)
    assert out.stdout.strip() == "[]"


def test_the_lazy_names_of_the_facade_resolve():
    # every name served by antisway.__getattr__ is exported, lives in experiments, and is the object
    # its module defines; the packages themselves resolve as attributes too
    import importlib

    for name, module in antisway._LAZY.items():
        assert name in antisway.__all__ and name in dir(antisway), name
        assert layer(module) == "experiments", module
        assert getattr(antisway, name) is getattr(importlib.import_module(module), name)
    assert antisway.experiments is importlib.import_module("antisway.experiments")
    assert antisway.cli is importlib.import_module("antisway.cli")
