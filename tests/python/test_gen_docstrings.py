"""tools/gen_docstrings.py: the binding's docstrings from the headers' ``///`` comments.

The generator is deterministic (the same bytes whatever order the file system lists the headers
in), keeps numpydoc's layout line for line, scopes a name by its classes and namespaces, and
refuses what it cannot attach (a block before no declaration, a name documented twice).
"""

from __future__ import annotations

import importlib.util
import pathlib
import shutil
import subprocess
import sys

import pytest

ROOT = pathlib.Path(__file__).resolve().parents[2]
INCLUDE = ROOT / "cpp" / "include"
SCRIPT = ROOT / "tools" / "gen_docstrings.py"


def _generator():
    spec = importlib.util.spec_from_file_location("gen_docstrings", SCRIPT)
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


def _run(include: pathlib.Path, out: pathlib.Path) -> subprocess.CompletedProcess:
    return subprocess.run([sys.executable, str(SCRIPT), "--include", str(include), "--out", str(out)],
                          capture_output=True, text=True, timeout=60)


def test_the_generator_writes_the_same_bytes_on_every_run(tmp_path):
    first, second = tmp_path / "a.hpp", tmp_path / "b.hpp"
    assert _run(INCLUDE, first).returncode == 0
    assert _run(INCLUDE, second).returncode == 0
    assert first.read_bytes() == second.read_bytes()
    assert b"inline constexpr const char* OnlineReference_set_goal" in first.read_bytes()


def test_the_output_does_not_depend_on_the_order_the_headers_are_found_in(tmp_path):
    # A copy made in reverse order lists its directory entries in another order on most file systems.
    copy = tmp_path / "include"
    for path in sorted(INCLUDE.rglob("*.hpp"), reverse=True):
        target = copy / path.relative_to(INCLUDE)
        target.parent.mkdir(parents=True, exist_ok=True)
        shutil.copyfile(path, target)
    assert _run(INCLUDE, tmp_path / "a.hpp").returncode == 0
    assert _run(copy, tmp_path / "b.hpp").returncode == 0
    assert (tmp_path / "a.hpp").read_bytes() == (tmp_path / "b.hpp").read_bytes()


def _header(tmp_path: pathlib.Path, text: str) -> pathlib.Path:
    include = tmp_path / "include"
    (include / "antisway").mkdir(parents=True)
    (include / "antisway" / "x.hpp").write_text(text, encoding="utf-8")
    return include


def test_numpydoc_sections_and_indentation_are_kept_line_for_line(tmp_path):
    include = _header(tmp_path, "namespace antisway {\nclass A {\n public:\n"
                                "  /// Return what an axis is doing.\n  ///\n  /// Parameters\n  /// ----------\n"
                                "  /// axis : int\n  ///     0 (x) or 1 (y).\n  int mode(int axis) const noexcept;\n};\n}\n")
    docs = _generator().collect(include)
    assert docs == {"A_mode": ("antisway/x.hpp", "Return what an axis is doing.\n\nParameters\n----------\n"
                                                 "axis : int\n    0 (x) or 1 (y).")}


def test_a_name_is_scoped_by_its_namespace_and_class(tmp_path):
    include = _header(tmp_path, "namespace antisway {\nnamespace hoist {\n/// The hoist's M(q).\n"
                                "Mat7 mass_matrix(const P& p);\n}  // namespace hoist\n/// The plant's M(q).\n"
                                "Mat6 mass_matrix(const P& p);\nstruct ANTISWAY_API B : public C {\n"
                                "  /// A member.\n  double gain = 1.0;\n};\n/// After the class.\nint after();\n}\n")
    assert sorted(_generator().collect(include)) == ["B_gain", "after", "hoist_mass_matrix", "mass_matrix"]


@pytest.mark.parametrize("text, message", [
    ("namespace antisway {\n/// Documents nothing.\n}\n", "must precede a declaration"),
    ("/// At the end.\n", "documents nothing"),
    ("/// One.\nint f();\n/// Two.\nint f(int);\n", "documented twice"),
])
def test_a_block_it_cannot_attach_is_refused_with_the_file_and_the_reason(tmp_path, text, message):
    include = _header(tmp_path, text)
    run = _run(include, tmp_path / "out.hpp")
    assert run.returncode == 1
    assert "antisway/x.hpp" in run.stderr and message in run.stderr
    assert not (tmp_path / "out.hpp").exists()
