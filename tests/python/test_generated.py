"""The generated files are in sync with the binding: ``python/antisway/_core.pyi`` (pybind11-stubgen,
``make stubs``) and ``docs/configuration.md`` (docs/gen_configuration.py, ``make docs-config``).

Both are regenerated here from the ``antisway._core`` that is imported and compared with the
committed files; a difference fails with a unified diff. When a test fails, run the make target
and commit the result (a stale module fails too: rebuild it first).
"""

from __future__ import annotations

import difflib
import importlib.util
import os
import pathlib
import subprocess
import sys

import pytest

import antisway._core as core

ROOT = pathlib.Path(__file__).resolve().parents[2]
STUB = ROOT / "python" / "antisway" / "_core.pyi"
CONFIG_DOC = ROOT / "docs" / "configuration.md"


def _diff(committed: str, generated: str, name: str) -> str:
    lines = difflib.unified_diff(committed.splitlines(keepends=True), generated.splitlines(keepends=True),
                                 fromfile=f"{name} (committed)", tofile=f"{name} (generated)", n=2)
    text = "".join(lines)
    return text if len(text) < 20000 else text[:20000] + "\n... (diff truncated)\n"


def test_stub_is_generated_from_the_module(tmp_path):
    pytest.importorskip("pybind11_stubgen")
    # The package directory that holds the imported _core: stubgen must describe that module.
    package_root = pathlib.Path(core.__file__).resolve().parents[1]
    env = dict(os.environ, PYTHONPATH=os.pathsep.join([str(package_root), os.environ.get("PYTHONPATH", "")]))
    run = subprocess.run([sys.executable, "-m", "pybind11_stubgen", "antisway._core", "--exit-code", "-o", str(tmp_path)],
                         env=env, capture_output=True, text=True, timeout=300)
    assert run.returncode == 0, run.stdout + run.stderr
    generated = (tmp_path / "antisway" / "_core.pyi").read_text(encoding="utf-8")
    committed = STUB.read_text(encoding="utf-8")
    assert committed == generated, "python/antisway/_core.pyi is stale; run `make stubs`:\n" + _diff(
        committed, generated, "_core.pyi")


def test_configuration_doc_is_generated_from_the_tables():
    spec = importlib.util.spec_from_file_location("gen_configuration", ROOT / "docs" / "gen_configuration.py")
    gen = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(gen)
    generated = gen.generate(core)
    committed = CONFIG_DOC.read_text(encoding="utf-8")
    assert committed == generated, "docs/configuration.md is stale; run `make docs-config`:\n" + _diff(
        committed, generated, "configuration.md")


def test_configuration_doc_covers_every_field():
    text = CONFIG_DOC.read_text(encoding="utf-8")
    spec = importlib.util.spec_from_file_location("gen_configuration", ROOT / "docs" / "gen_configuration.py")
    gen = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(gen)
    classes = gen.configuration_classes(core)
    assert {c.__name__ for c in classes} >= {"CraneParams", "FaultPolicy", "ActuatorLimit", "SlidingModeConfig",
                                             "TdeLqrConfig", "ReferenceLimits", "SimulationConfig", "Move",
                                             "RealtimeLoopConfig"}
    for cls in classes:
        assert f"## {cls.__name__}" in text
        for f in cls.fields():
            assert f"`{f['name']}" in text, f"{cls.__name__}.{f['name']}"
