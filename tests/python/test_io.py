"""``antisway.io``: atomic writes give a new file the mode the umask allows and keep an existing
file's own mode; a link at the path is replaced, never written through."""

from __future__ import annotations

import json
import os
import stat

import pytest

from antisway import io as aio
from antisway.io import atomic_write_text


@pytest.mark.parametrize("mask", [0o022, 0o077, 0o002, 0o000])
def test_a_new_file_gets_the_mode_the_umask_allows(tmp_path, mask):
    old = os.umask(mask)
    try:
        atomic_write_text(tmp_path / "f.txt", "x")
    finally:
        os.umask(old)
    assert stat.S_IMODE((tmp_path / "f.txt").stat().st_mode) == 0o666 & ~mask


@pytest.mark.parametrize("mode", [0o644, 0o600, 0o640])
def test_an_existing_file_keeps_its_mode(tmp_path, mode):
    f = tmp_path / "f.txt"
    f.write_text("old")
    os.chmod(f, mode)
    old = os.umask(0o002)
    try:
        atomic_write_text(f, "new")
    finally:
        os.umask(old)
    assert stat.S_IMODE(f.stat().st_mode) == mode and f.read_text() == "new"


def test_a_link_at_the_path_is_replaced_and_its_target_left_alone(tmp_path):
    target = tmp_path / "target.txt"
    target.write_text("theirs")
    os.symlink(target, tmp_path / "link.txt")
    atomic_write_text(tmp_path / "link.txt", "ours")
    assert not os.path.islink(tmp_path / "link.txt") and (tmp_path / "link.txt").read_text() == "ours"
    assert target.read_text() == "theirs"


def test_atomic_write_leaves_the_old_file_when_interrupted(tmp_path, monkeypatch):
    target = tmp_path / "metrics.json"
    aio.write_json(target, {"scenario": "old"})

    def boom(src, dst):
        raise KeyboardInterrupt  # the run is interrupted between write and rename

    monkeypatch.setattr(os, "replace", boom)
    with pytest.raises(KeyboardInterrupt):
        aio.write_json(target, {"scenario": "new", "controllers": {}})
    monkeypatch.undo()
    assert json.loads(target.read_text()) == {"scenario": "old"}
    assert [p.name for p in tmp_path.iterdir()] == ["metrics.json"], "no temporary file is left behind"


def test_dumps_toml_writes_the_comments_first_and_reads_back_equal():
    from types import MappingProxyType

    doc = {"T": 0.002, "name": "x", "plant": {"m2": 5.0, "l1": 1.0}, "gains": {"tde_lqr": {"Q": [1.0, 2.0]}}}
    text = aio.dumps_toml(MappingProxyType(doc), comments=("made by a test", "second line"))
    assert text.startswith("# made by a test\n# second line\n")
    assert aio.parse_toml(text) == doc
    assert aio.dumps_toml(doc) == aio.dumps_toml(doc, comments=())  # no header without comments


@pytest.mark.parametrize("comment", ["a\n[plant]\nm1 = 1", "a\r\nb = 2", "nul\x00 and del\x7f", "form\x0cfeed\x1b[31m"])
def test_a_comment_with_line_breaks_or_controls_stays_one_comment(comment):
    doc = {"T": 0.002, "plant": {"m1": 5.0}}
    text = aio.dumps_toml(doc, comments=(comment, "tab\tkept"))
    assert aio.parse_toml(text) == doc
    head = text.splitlines()[:2]
    assert all(line.startswith("# ") for line in head) and head[1] == "# tab\tkept"
    assert "\\x" in head[0]
