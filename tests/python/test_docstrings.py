"""Docstrings of the public API, and the ``_core`` type stubs.

The rule (numpydoc):

* Every public name in ``antisway.__all__`` that is a class or a callable has a docstring.
  Plain values (``__version__``, ``SMC_SAC_ALIAS``, tuples of names) are documented in their
  module instead and are skipped.
* A callable that takes a parameter (anything but ``self``/``cls``; ``*args``/``**kwargs``
  count) has a ``Parameters`` section; one that returns something other than ``None`` has a
  ``Returns`` (or ``Yields``) section.
* A class whose constructor takes a parameter has a ``Parameters`` or ``Attributes`` section in
  the class docstring. Its public methods follow the callable rule; its properties need a
  docstring (a property is documented by its one-line summary).
* Python functions are annotated (the return annotation tells whether ``Returns`` is needed).
  For the pybind11 ``_core`` the signature line pybind11 puts first in the docstring is used.
* ``_core.pyi`` declares exactly the public names of the runtime ``_core`` module, with every
  member of each class, and its declarations follow the same rule.

Gaps of the C++ bindings that this rule finds are listed in ``CORE_GAPS`` and expected to fail
(strict xfail: fixing one makes its test pass, which fails the suite until it is removed from
the list). They are reported to the owners of bindings/.
"""

from __future__ import annotations

import ast
import enum
import importlib.util
import inspect
import pathlib
import re
from typing import Iterator, List, Optional, Tuple

import pytest

import antisway
import antisway._core as core

STUB = pathlib.Path(antisway.__file__).with_name("_core.pyi")
SECTION = re.compile(r"^\s*(Parameters|Returns|Yields|Attributes|Raises)\s*\n\s*-{3,}\s*$", re.M)
SIG = re.compile(r"^\s*[\w.]+\((?P<args>.*)\)\s*->\s*(?P<ret>.+?)\s*$")


def sections(doc: Optional[str]) -> set:
    return set(SECTION.findall(doc or ""))


def pybind_signature(obj) -> Optional[Tuple[List[str], str]]:
    """(parameter names, return text) from a pybind11 docstring's first line."""
    doc = (getattr(obj, "__doc__", None) or "").strip().splitlines()
    if not doc:
        return None
    m = SIG.match(doc[0])
    if not m:
        return None
    names = []
    depth = 0
    cur = ""
    for ch in m.group("args"):
        if ch in "([{":
            depth += 1
        elif ch in ")]}":
            depth -= 1
        if ch == "," and depth == 0:
            names.append(cur)
            cur = ""
        else:
            cur += ch
    if cur.strip():
        names.append(cur)
    names = [n.split(":")[0].split("=")[0].strip() for n in names]
    return [n for n in names if n not in ("self", "/", "*")], m.group("ret").strip()


def callable_problems(name: str, obj) -> List[str]:
    doc = inspect.getdoc(obj)
    if not doc or not doc.strip():
        return [f"{name}: no docstring"]
    have = sections(doc)
    if inspect.isfunction(obj) or inspect.ismethod(obj):
        sig = inspect.signature(obj)
        params = [p for p in sig.parameters.values() if p.name not in ("self", "cls")]
        ret = sig.return_annotation
        if ret is inspect.Signature.empty:
            return [f"{name}: no return annotation"]
        returns = ret not in (None, "None")
    else:
        parsed = pybind_signature(obj)
        if parsed is None:
            return [f"{name}: no pybind11 signature line"]
        plist, rtext = parsed
        params = plist
        returns = rtext != "None"
    out = []
    if params and "Parameters" not in have:
        out.append(f"{name}: takes parameters but has no Parameters section")
    if returns and not ({"Returns", "Yields"} & have):
        out.append(f"{name}: returns a value but has no Returns section")
    return out


def class_init_takes_parameters(cls) -> bool:
    init = cls.__dict__.get("__init__")
    if init is None:
        for base in cls.__mro__[1:]:
            if "__init__" in base.__dict__ and base is not object:
                init = base.__dict__["__init__"]
                break
    if init is None or init is object.__init__:
        return False
    if inspect.isfunction(init):
        return any(p.name != "self" for p in inspect.signature(init).parameters.values())
    parsed = pybind_signature(init)
    if parsed is None:  # pybind11 class without a constructor
        return False
    return bool(parsed[0])


def class_problems(name: str, cls) -> List[str]:
    doc = inspect.getdoc(cls)
    if not doc or not doc.strip() or doc.startswith("Initialize self"):
        return [f"{name}: no class docstring"]
    if issubclass(cls, enum.Enum) or hasattr(cls, "__members__"):
        return []  # enums: the summary is enough
    out = []
    if class_init_takes_parameters(cls) and not ({"Parameters", "Attributes"} & sections(doc)):
        out.append(f"{name}: constructor takes parameters but the class has no Parameters/Attributes section")
    for attr, val in vars(cls).items():
        if attr.startswith("_"):
            continue
        full = f"{name}.{attr}"
        if isinstance(val, property):
            if not (val.__doc__ or "").strip():
                out.append(f"{full}: property without docstring")
        elif isinstance(val, (staticmethod, classmethod)):
            out += callable_problems(full, getattr(cls, attr))
        elif inspect.isfunction(val) or type(val).__name__ in ("instancemethod", "builtin_function_or_method"):
            out += callable_problems(full, getattr(cls, attr))
        elif type(val).__name__ == "property" or hasattr(val, "fget"):
            if not (getattr(val, "__doc__", "") or "").strip():
                out.append(f"{full}: property without docstring")
    return out


def public_objects() -> Iterator[Tuple[str, object]]:
    for name in antisway.__all__:
        obj = getattr(antisway, name)
        if inspect.isclass(obj) or callable(obj):
            yield name, obj


def is_core(obj) -> bool:
    return getattr(obj, "__module__", "") == "antisway._core"


# Problems of the pybind11 docstrings (bindings/*.cpp), reported to their owners. Empty: every
# name is checked.
CORE_GAPS: set = set()

NAMES = [n for n, _ in public_objects()]


def test_all_is_complete_and_importable():
    assert len(set(antisway.__all__)) == len(antisway.__all__)
    for name in antisway.__all__:
        assert hasattr(antisway, name), name
    # the plant API the package always exported is still there
    for name in ("CraneParams", "DynamicsStatus", "Plant", "__version__", "coriolis", "forward_dynamics", "gravity",
                 "mass_matrix", "minimum_potential_energy", "potential_energy", "resistance", "total_energy"):
        assert name in antisway.__all__


@pytest.mark.parametrize("name", NAMES)
def test_public_docstrings_follow_the_rule(name, request):
    obj = getattr(antisway, name)
    if is_core(obj) and name in CORE_GAPS:
        request.applymarker(pytest.mark.xfail(strict=True, reason="pybind11 docstring lacks numpydoc sections"))
    problems = class_problems(name, obj) if inspect.isclass(obj) else callable_problems(name, obj)
    assert not problems, "\n".join(problems)


CORE_NAMES = sorted(n for n in dir(antisway._core) if not n.startswith("_")
                    and (inspect.isclass(getattr(antisway._core, n)) or callable(getattr(antisway._core, n))))


@pytest.mark.parametrize("name", CORE_NAMES)
def test_every_core_name_follows_the_rule(name):
    """Also the names antisway.__all__ does not re-export (e.g. pendulum_axis_model)."""
    obj = getattr(antisway._core, name)
    problems = class_problems(name, obj) if inspect.isclass(obj) else callable_problems(name, obj)
    assert not problems, "\n".join(problems)


def test_core_gaps_only_name_core_objects():
    for name in CORE_GAPS:
        assert is_core(getattr(antisway, name)), name


def python_modules() -> List[str]:
    """Every Python module of the package (the library, experiments and cli), found on disk."""
    import pkgutil

    found = [m.name for m in pkgutil.walk_packages(antisway.__path__, "antisway.")]
    return sorted({"antisway", *found} - {"antisway._core", "antisway.cli.__main__"})


PY_MODULES = python_modules()


def test_python_modules_are_all_listed():
    # the enumeration above finds the layout's modules (so a new module is checked too)
    for name in ("antisway.scenario", "antisway.simulation", "antisway.result", "antisway.metrics",
                 "antisway.experiments.report", "antisway.experiments.campaign", "antisway.cli.run"):
        assert name in PY_MODULES, name


@pytest.mark.parametrize("modname", PY_MODULES)
def test_python_modules_follow_the_rule(modname):
    import importlib

    mod = importlib.import_module(modname)
    assert (mod.__doc__ or "").strip(), f"{modname}: no module docstring"
    names = getattr(mod, "__all__", None) or [n for n, v in vars(mod).items()
                                              if not n.startswith("_") and getattr(v, "__module__", "") == modname
                                              and (inspect.isfunction(v) or inspect.isclass(v))]
    problems = []
    for n in names:
        v = getattr(mod, n)
        if getattr(v, "__module__", modname) != modname:
            continue
        if inspect.isclass(v):
            problems += class_problems(f"{modname}.{n}", v)
        elif inspect.isfunction(v):
            problems += callable_problems(f"{modname}.{n}", v)
    assert not problems, "\n".join(problems)


# -- the stubs --------------------------------------------------------------------------------

def stub_tree() -> ast.Module:
    return ast.parse(STUB.read_text(encoding="utf-8"))


def stub_top_names(tree: ast.Module) -> set:
    names = set()
    for node in tree.body:
        if isinstance(node, (ast.FunctionDef, ast.ClassDef)):
            names.add(node.name)
        elif isinstance(node, ast.AnnAssign) and isinstance(node.target, ast.Name):
            names.add(node.target.id)
    return names - {"ArrayLike", "FloatArray", "__all__"}  # stubgen writes __all__


def runtime_core_names() -> set:
    return {n for n in dir(core) if not n.startswith("__")} | {"__version__"}


def test_stub_files_are_shipped():
    assert STUB.is_file()
    assert STUB.with_name("py.typed").is_file()


def test_stub_declares_exactly_the_runtime_module():
    declared = stub_top_names(stub_tree())
    runtime = runtime_core_names()
    assert sorted(runtime - declared) == [], "public _core names missing from _core.pyi"
    assert sorted(declared - runtime) == [], "_core.pyi declares names _core does not have"


def _runtime_members(cls) -> set:
    out = set()
    for k, v in vars(cls).items():
        if k.startswith("_"):
            continue
        if hasattr(cls, "__members__") and k in cls.__members__:
            continue
        out.add(k)
    if hasattr(cls, "__members__"):
        out -= {"name", "value"}
    return out


def test_stub_classes_declare_every_member():
    tree = stub_tree()
    classes = {n.name: n for n in tree.body if isinstance(n, ast.ClassDef)}
    missing = []
    for name, node in classes.items():
        declared = {b.name for b in node.body if isinstance(b, ast.FunctionDef)}
        declared |= {b.target.id for b in node.body if isinstance(b, (ast.AnnAssign,)) and isinstance(b.target, ast.Name)}
        declared |= {t.id for b in node.body if isinstance(b, ast.Assign) for t in b.targets if isinstance(t, ast.Name)}
        for m in _runtime_members(getattr(core, name)):
            if m not in declared:
                missing.append(f"{name}.{m}")
    assert not missing, missing


def _stub_def_problems(qual: str, fn: ast.FunctionDef, is_method: bool) -> List[str]:
    decorators = {d.id if isinstance(d, ast.Name) else getattr(d, "attr", "") for d in fn.decorator_list}
    doc = ast.get_docstring(fn)
    if fn.name == "__init__" or (fn.name.startswith("__") and fn.name.endswith("__")):
        return []
    if not doc:
        return [f"{qual}: no docstring in the stub"]
    if "property" in decorators:
        return []
    args = [a.arg for a in fn.args.args + fn.args.kwonlyargs]
    if is_method and "staticmethod" not in decorators and args and args[0] in ("self", "cls"):
        args = args[1:]
    if fn.args.vararg:
        args.append(fn.args.vararg.arg)
    if fn.args.kwarg:
        args.append(fn.args.kwarg.arg)
    have = sections(doc)
    out = []
    if args and "Parameters" not in have:
        out.append(f"{qual}: parameters but no Parameters section")
    returns = fn.returns is not None and not (isinstance(fn.returns, ast.Constant) and fn.returns.value is None)
    if returns and not ({"Returns", "Yields"} & have):
        out.append(f"{qual}: returns but no Returns section")
    return out


def test_stub_docstrings_follow_the_rule():
    tree = stub_tree()
    problems = []
    for node in tree.body:
        if isinstance(node, ast.FunctionDef):
            problems += _stub_def_problems(node.name, node, False)
        elif isinstance(node, ast.ClassDef):
            doc = ast.get_docstring(node)
            if not doc:
                problems.append(f"{node.name}: no class docstring in the stub")
                continue
            init = next((b for b in node.body if isinstance(b, ast.FunctionDef) and b.name == "__init__"), None)
            if init is not None:
                a = init.args
                takes = len(a.args) > 1 or a.kwonlyargs or a.vararg or a.kwarg
                if takes and not ({"Parameters", "Attributes"} & sections(doc)):
                    problems.append(f"{node.name}: constructor parameters but no Parameters section")
            for b in node.body:
                if isinstance(b, ast.FunctionDef):
                    problems += _stub_def_problems(f"{node.name}.{b.name}", b, True)
    assert not problems, "\n".join(problems)


def test_stub_signatures_match_runtime_parameter_names():
    tree = stub_tree()
    mismatches = []
    for node in tree.body:
        if isinstance(node, ast.FunctionDef) and hasattr(core, node.name):
            parsed = pybind_signature(getattr(core, node.name))
            if parsed is None:
                continue
            declared = [a.arg for a in node.args.args]
            if declared != parsed[0]:
                mismatches.append(f"{node.name}: stub {declared} vs runtime {parsed[0]}")
    assert not mismatches, mismatches


# ---- One source: the headers' /// comments are the docstrings ----------------------------------

def _header_docs() -> dict:
    """Key -> text of every /// block of cpp/include (tools/gen_docstrings.py, as the build runs it)."""
    root = pathlib.Path(__file__).resolve().parents[2]
    spec = importlib.util.spec_from_file_location("gen_docstrings", root / "tools" / "gen_docstrings.py")
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return {key: text for key, (_, text) in module.collect(root / "cpp" / "include").items()}


# C++ free functions that Python binds as static methods of their configuration.
STATIC_METHODS = {"asmc_tde_defaults": "SlidingModeConfig", "smc_sac_defaults": "SlidingModeConfig"}


def _bound_object(key: str):
    """The _core object a key names: a module-level name, or Class.member (call is __call__)."""
    if key in STATIC_METHODS:
        return getattr(getattr(core, STATIC_METHODS[key]), key)
    if hasattr(core, key):
        return getattr(core, key)
    owner, _, member = key.partition("_")
    while member:
        cls = getattr(core, owner, None)
        if inspect.isclass(cls):
            if issubclass(cls, enum.Enum) and re.fullmatch(r"k[A-Z]\w*", member):  # kNoAngles: NO_ANGLES
                member = re.sub(r"(?<=[a-z0-9])(?=[A-Z])", "_", member[1:]).upper()
            return getattr(cls, "__call__" if member == "call" else member, None)
        head, _, member = member.partition("_")
        owner += "_" + head
    return None


def test_every_header_doc_comment_is_the_docstring_of_a_bound_name():
    docs = _header_docs()
    assert len(docs) >= 90
    problems = []
    for key, text in sorted(docs.items()):
        obj = _bound_object(key)
        if obj is None:
            problems.append(f"{key}: no bound name")
            continue
        if key == "Controller_update":  # its {s}, {e}, {f_hat} take each controller's meanings
            obj, text = core.AsmcTde.update, text.split("{s}")[0]
        if text not in (getattr(obj, "__doc__", None) or ""):
            problems.append(f"{key}: the docstring is not the header's text")
    assert not problems, "\n".join(problems)
