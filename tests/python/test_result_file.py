"""Result files read by ``load_result``: every malformed one is a ``ResultFileError``, found from
the ``.npy`` headers and the zip directory before any signal is read (sizes, element counts,
names, shapes, dtypes, the meta entry), so a crafted file cannot make the reader allocate much."""

from __future__ import annotations

import io
import json
import tracemalloc
import zipfile

import numpy as np
import pytest

import antisway
from antisway import ResultFileError, load_result
from antisway import _result_file


@pytest.fixture(scope="module")
def saved(tmp_path_factory):
    path = tmp_path_factory.mktemp("saved") / "run.npz"
    antisway.simulate(antisway.scenario1().replace(duration=1.0, name="one_s"), "tde_lqr").save(path)
    return path


def entries_of(path):
    """The file's entries as name -> raw .npy bytes."""
    with zipfile.ZipFile(path) as zf:
        return {n: zf.read(n) for n in zf.namelist()}


def npy(a):
    buf = io.BytesIO()
    np.lib.format.write_array(buf, np.asanyarray(a), allow_pickle=True)
    return buf.getvalue()


def write_entries(path, entries, compression=zipfile.ZIP_STORED):
    with zipfile.ZipFile(path, "w", compression=compression) as zf:
        for n, data in entries.items():
            zf.writestr(n, data)
    return path


def with_meta(saved, path, **changes):
    e = entries_of(saved)
    meta = json.loads(str(np.load(io.BytesIO(e["meta.npy"]))[()]))
    meta.update(changes)
    e["meta.npy"] = npy(np.array(json.dumps(meta)))
    return write_entries(path, e)


def refused(path, match=None):
    with pytest.raises(ResultFileError, match=match) as e:
        load_result(path)
    assert str(path) in str(e.value)
    return str(e.value)


def test_the_file_as_saved_reads(saved):
    assert load_result(saved).samples == 501


@pytest.mark.parametrize("controller", [[1, 2], "tde_lqr", 3])
def test_meta_controller_not_a_table(saved, tmp_path, controller):
    refused(with_meta(saved, tmp_path / "c.npz", controller=controller), "meta.controller")


@pytest.mark.parametrize("log", [None, [], {"samples": "501", "status": 0}, {"samples": 501, "status": 99},
                                 {"samples": True, "status": 0}, {"samples": 500, "status": 0}])
def test_meta_log_inconsistent(saved, tmp_path, log):
    meta = json.loads(str(np.load(io.BytesIO(entries_of(saved)["meta.npy"]))[()]))
    if isinstance(log, dict) and log.get("samples") == 500:  # 500 rows said, 501 written
        log = {**meta["log"], "samples": 500}
    refused(with_meta(saved, tmp_path / "l.npz", log=log))


def test_a_plain_npy_named_npz(saved, tmp_path):
    np.save(tmp_path / "plain.npy", np.arange(4.0))
    (tmp_path / "plain.npz").write_bytes((tmp_path / "plain.npy").read_bytes())
    refused(tmp_path / "plain.npz", "not a readable antisway result file")


@pytest.mark.parametrize("name, value", [
    ("arrays/q.npy", np.float64(1.0)),                       # a 0-d array
    ("arrays/q.npy", np.zeros((501, 5))),                    # a column missing
    ("arrays/q.npy", np.zeros((501, 6), dtype=np.float32)),  # another dtype
    ("arrays/q.npy", np.array(["1"] * 501)),                 # text
    ("arrays/q.npy", np.array([None] * 501, dtype=object)),  # a pickle
    ("arrays/t.npy", np.zeros((3000,))),                     # more rows than the run's samples
    ("arrays/extra.npy", np.zeros((501,))),                  # a signal no run logs
    ("meta.npy", np.array([1, 2])),                          # meta not one text
    ("scenario.npy", np.zeros(3)),                           # scenario not one text
    ("notes.txt", b"hello"),                                 # an entry that is not an array
])
def test_an_entry_of_the_wrong_kind(saved, tmp_path, name, value):
    e = entries_of(saved)
    e[name] = value if isinstance(value, bytes) else npy(value)
    refused(write_entries(tmp_path / "e.npz", e))


@pytest.mark.parametrize("drop", ["arrays/q.npy", "arrays/status.npy", "meta.npy", "scenario.npy"])
def test_an_entry_missing(saved, tmp_path, drop):
    e = entries_of(saved)
    del e[drop]
    refused(write_entries(tmp_path / "m.npz", e))


def test_nested_meta_json(saved, tmp_path):
    e = entries_of(saved)
    e["meta.npy"] = npy(np.array("[" * 100_000 + "]" * 100_000))
    refused(write_entries(tmp_path / "n.npz", e))


def _peak_while(fn):
    tracemalloc.start()
    try:
        fn()
    finally:
        peak = tracemalloc.get_traced_memory()[1]
        tracemalloc.stop()
    return peak


def test_a_header_that_claims_1e11_elements_is_refused_without_allocating(saved, tmp_path):
    e = entries_of(saved)
    head = io.BytesIO()
    np.lib.format.write_array_header_2_0(head, {"descr": "<f8", "fortran_order": False, "shape": (10**11,)})
    e["arrays/t.npy"] = head.getvalue() + b"\0" * 4008
    path = write_entries(tmp_path / "h.npz", e)
    peak = _peak_while(lambda: refused(path, "declares 100000000000 elements"))
    assert peak < 50 * 2**20, f"{peak / 2**20:.0f} MiB allocated"


def test_signals_over_the_cap_are_refused_from_the_zip_directory(saved, tmp_path, monkeypatch):
    # the real cap is the 1 GiB log budget; a cap of 8 MiB makes the same case small to build
    monkeypatch.setattr(_result_file, "MAX_ARRAY_BYTES", 8 * 2**20)
    monkeypatch.setattr(_result_file, "MAX_RESULT_FILE_BYTES", 9 * 2**20)
    e = entries_of(saved)
    e["arrays/disturbance.npy"] = npy(np.zeros((2_000_000, 6)))  # 96 MB of zeros, about 100 kB deflated
    path = write_entries(tmp_path / "big.npz", e, compression=zipfile.ZIP_DEFLATED)
    assert path.stat().st_size < 2**20
    peak = _peak_while(lambda: refused(path, "over the cap"))
    assert peak < 4 * 2**20, f"{peak / 2**20:.0f} MiB allocated"


def test_a_file_over_the_size_cap_is_refused_before_it_is_opened(saved, tmp_path, monkeypatch):
    monkeypatch.setattr(_result_file, "MAX_RESULT_FILE_BYTES", saved.stat().st_size - 1)
    refused(saved, "over the cap")


def test_the_signal_table_is_what_the_simulator_logs():
    plain = antisway.simulate(antisway.scenario1().replace(duration=0.1), "asmc_tde")
    sensed = antisway.simulate(antisway.scenario1().replace(duration=0.1, **antisway.sensing_chain("industrial")),
                               "asmc_tde")
    for r, names in ((plain, _result_file.SIGNALS), (sensed, {**_result_file.SIGNALS, **_result_file.SENSING_SIGNALS})):
        assert set(r.arrays) == set(names)
        for k, a in r.arrays.items():
            cols, dtype = names[k]
            assert a.shape == ((r.samples,) if cols == 1 else (r.samples, cols)) and a.dtype == np.dtype(dtype), k


def test_the_files_signals_are_the_log_tables():
    table = antisway._core.log_signals()
    assert _result_file.SIGNALS == {s["name"]: (s["width"], s["dtype"]) for s in table if s["group"] == "always"}
    assert _result_file.SENSING_SIGNALS == {s["name"]: (s["width"], s["dtype"]) for s in table
                                            if s["group"] == "sensing"}
    assert _result_file.HOIST_SIGNALS == {s["name"]: (s["width"], s["dtype"]) for s in table if s["group"] == "hoist"}
    assert len(_result_file.SIGNALS) + len(_result_file.SENSING_SIGNALS) + len(_result_file.HOIST_SIGNALS) == len(table)


@pytest.mark.parametrize("samples", [-1, int(_result_file._LIMITS["max_samples"]) + 1])
def test_a_sample_count_out_of_range_is_refused_naming_its_range(saved, tmp_path, samples):
    meta = json.loads(str(np.load(io.BytesIO(entries_of(saved)["meta.npy"]))[()]))
    path = with_meta(saved, tmp_path / "s.npz", log={**meta["log"], "samples": samples})
    top = int(_result_file._LIMITS["max_samples"])
    refused(path, rf"meta\.log\.samples must be an integer in \[0, {top}\] \(got {samples}\)")
