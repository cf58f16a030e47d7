"""``antisway compare``: a crafted ``metrics.json`` or result file is one line on stderr and exit
status 2, found before anything is printed."""

from __future__ import annotations

import io
import json
import zipfile

import numpy as np
import pytest

from antisway.cli import main


@pytest.fixture(scope="module")
def run_dirs(tmp_path_factory):
    base = tmp_path_factory.mktemp("cmp")
    sc = base / "short.toml"
    sc.write_text('base = "scenario1"\nname = "short"\nduration = 1.0\n')
    for d in ("one", "two"):
        assert main(["run", str(sc), "--controllers", "tde_lqr", "--out", str(base / d), "--save", "--no-figures",
                     "--quiet"]) == 0
    return base


def _npy(a):
    buf = io.BytesIO()
    np.lib.format.write_array(buf, np.asanyarray(a))
    return buf.getvalue()


def _with_entries(src, dst, **entries):
    with zipfile.ZipFile(src) as zf:
        e = {n: zf.read(n) for n in zf.namelist()}
    for k, v in entries.items():
        if v is None:
            e.pop(k, None)
        else:
            e[k] = v
    with zipfile.ZipFile(dst, "w") as zf:
        for n, data in e.items():
            zf.writestr(n, data)


def _meta(src, **changes):
    with zipfile.ZipFile(src) as zf:
        meta = json.loads(str(np.load(io.BytesIO(zf.read("meta.npy")))[()]))
    meta.update(changes)
    return _npy(np.array(json.dumps(meta)))


def _copy_run(run_dirs, tmp_path):
    import shutil
    shutil.copytree(run_dirs / "two", tmp_path / "two")
    return tmp_path / "two"


CRAFTED = {
    "meta.controller a list": lambda src: {"meta.npy": _meta(src, controller=["x"])},
    "a 0-d array": lambda src: {"arrays/q.npy": _npy(np.float64(0.0))},
    "no arrays/q": lambda src: {"arrays/q.npy": None},
    "1e11 elements": lambda src: {"arrays/t.npy": _huge_header()},
    "nested meta": lambda src: {"meta.npy": _npy(np.array("[" * 50_000 + "]" * 50_000))},
}


def _huge_header():
    head = io.BytesIO()
    np.lib.format.write_array_header_2_0(head, {"descr": "<f8", "fortran_order": False, "shape": (10**11,)})
    return head.getvalue()


@pytest.mark.parametrize("case", sorted(CRAFTED))
def test_a_crafted_result_file_is_one_line_and_2(run_dirs, tmp_path, capsys, case):
    two = _copy_run(run_dirs, tmp_path)
    src = run_dirs / "two" / "tde_lqr.npz"
    _with_entries(src, two / "tde_lqr.npz", **CRAFTED[case](src))
    capsys.readouterr()
    assert main(["compare", str(run_dirs / "one"), str(two), "--quiet"]) == 2
    cap = capsys.readouterr()
    assert cap.out == ""  # refused before the table is printed
    assert len(cap.err.strip().splitlines()) == 1 and "tde_lqr.npz" in cap.err and "Traceback" not in cap.err


def test_a_plain_npy_as_the_result_file_is_one_line_and_2(run_dirs, tmp_path, capsys):
    two = _copy_run(run_dirs, tmp_path)
    np.save(tmp_path / "x.npy", np.arange(3.0))
    (two / "tde_lqr.npz").write_bytes((tmp_path / "x.npy").read_bytes())
    assert main(["compare", str(run_dirs / "one"), str(two), "--quiet"]) == 2
    assert len(capsys.readouterr().err.strip().splitlines()) == 1


@pytest.mark.parametrize("doc", [
    {"controllers": {"tde_lqr": json.loads("[" * 30 + "]" * 30)}},        # an entry that is a list
    {"controllers": {"tde_lqr": {"a": json.loads("[" * 30 + "]" * 30)}}},  # nested beyond any metric
    {"controllers": {"tde_lqr": {"a": ["x", "y"]}}},                        # text where numbers go
    {"controllers": {"tde_lqr": 3}},
])
def test_a_crafted_metrics_json_is_one_line_and_2(run_dirs, tmp_path, capsys, doc):
    two = _copy_run(run_dirs, tmp_path)
    (two / "metrics.json").write_text(json.dumps(doc))
    assert main(["compare", str(run_dirs / "one"), str(two), "--quiet"]) == 2
    cap = capsys.readouterr()
    assert cap.out == "" and len(cap.err.strip().splitlines()) == 1 and "metrics.json" in cap.err


def test_a_metrics_json_nested_too_deeply_for_the_parser_is_one_line_and_2(run_dirs, tmp_path, capsys):
    two = _copy_run(run_dirs, tmp_path)
    (two / "metrics.json").write_text('{"controllers": {"tde_lqr": ' + "[" * 100_000 + "]" * 100_000 + "}}")
    assert main(["compare", str(run_dirs / "one"), str(two), "--quiet"]) == 2
    assert len(capsys.readouterr().err.strip().splitlines()) == 1


def test_an_overlay_folder_that_cannot_be_written_is_refused_before_the_table(run_dirs, tmp_path, capsys):
    (tmp_path / "blocker").write_text("a file")
    assert main(["compare", str(run_dirs / "one"), str(run_dirs / "two"), "--out", str(tmp_path / "blocker"),
                 "--quiet"]) == 2
    cap = capsys.readouterr()
    assert cap.out == "" and len(cap.err.strip().splitlines()) == 1 and "blocker" in cap.err


def test_a_controller_that_only_one_folder_holds_is_named_with_that_folder(run_dirs, tmp_path, capsys):
    other = tmp_path / "other"
    assert main(["run", str(run_dirs / "short.toml"), "--controllers", "asmc_tde", "--out", str(other),
                 "--no-figures", "--quiet"]) == 0
    capsys.readouterr()
    assert main(["compare", str(run_dirs / "one"), str(other), "--out", str(tmp_path / "cmp"), "--quiet"]) == 0
    lines = capsys.readouterr().out.splitlines()
    assert f"tde_lqr: only in {run_dirs / 'one'}" in lines and f"asmc_tde: only in {other}" in lines


def test_overlays_that_fail_when_written_are_one_line_naming_the_command_and_2(run_dirs, tmp_path, monkeypatch, capsys):
    import antisway.cli.compare as verb

    def full_disk(first, second, out, pairs):
        raise OSError(28, "No space left on device")

    monkeypatch.setattr(verb, "write_overlays", full_disk)
    capsys.readouterr()
    assert main(["compare", str(run_dirs / "one"), str(run_dirs / "two"), "--out", str(tmp_path / "cmp"),
                 "--quiet"]) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and err[0].startswith("antisway compare: ") and "No space left on device" in err[0]
