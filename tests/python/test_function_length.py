"""The function-length check of make test (.ci/check_function_length.py, docs/function_length.md)."""

from __future__ import annotations

import importlib.util
import pathlib

import pytest

SCRIPT = pathlib.Path(__file__).resolve().parents[2] / ".ci" / "check_function_length.py"


@pytest.fixture(scope="module")
def check():
    pytest.importorskip("lizard")
    spec = importlib.util.spec_from_file_location("check_function_length", SCRIPT)
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


def test_an_unlisted_offender_fails(check):
    problems = check.compare({"a.py:f": 61}, {})
    assert problems == ["a.py:f is 61 lines (at most 60): shorten it"]


def test_a_listed_entry_that_is_no_longer_an_offender_fails(check):
    problems = check.compare({}, {"a.py:f": 70})
    assert len(problems) == 1 and problems[0].startswith("a.py:f is listed (70 lines) but is no longer over 60")


def test_a_listed_offender_that_grew_fails(check):
    assert check.compare({"a.py:f": 71}, {"a.py:f": 70}) == ["a.py:f grew to 71 lines (listed at 70): shorten it"]


def test_a_listed_offender_that_shrank_but_is_still_long_passes(check):
    assert check.compare({"a.py:f": 65}, {"a.py:f": 70}) == []


def test_the_list_is_read_with_comments(check, tmp_path):
    path = tmp_path / "list.txt"
    path.write_text("# header\n\ncpp/src/x.cpp:antisway::f 72  # note\n", encoding="utf-8")
    assert check.read_list(path) == {"cpp/src/x.cpp:antisway::f": 72}


def test_a_function_over_the_limit_is_found(check, tmp_path, monkeypatch):
    (tmp_path / "python" / "antisway").mkdir(parents=True)
    body = "\n".join(f"    x{i} = {i}" for i in range(61))
    (tmp_path / "python" / "antisway" / "m.py").write_text(f"def long():\n{body}\n\ndef short():\n    return 1\n")
    monkeypatch.setattr(check, "ROOT", tmp_path)
    assert check.offenders() == {"python/antisway/m.py:long": 62}

