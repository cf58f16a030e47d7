"""The result file: one ``.npz`` holding a run (docs/reproduction.md, "Saved results").

Entries: ``meta`` (JSON text: the format and its version, the package version, the controller
and its configuration, the summary of the log), ``scenario`` (the scenario's TOML text) and
``arrays/NAME`` for every logged signal, stored as their raw bytes (a round trip is bit
identical). Text is stored as numpy unicode arrays, so reading needs no pickle.
"""

from __future__ import annotations

import json
import os
import zipfile
from typing import Any, Dict, Mapping, Tuple

import numpy as np

from antisway import _core
from antisway.io import PathLike, atomic_writer

__all__ = ["FORMAT", "FORMAT_VERSION", "HOIST_SIGNALS", "LOG_SIGNALS", "MAX_ARRAY_BYTES", "MAX_RESULT_FILE_BYTES", "SENSING_SIGNALS", "SIGNALS",
           "ResultFileError", "read_result_file", "write_result_file"]

#: What ``meta["format"]`` says of an antisway result.
FORMAT = "antisway-result"
#: The version of the layout this package writes and the newest it reads.
FORMAT_VERSION = 1
_ARRAY_PREFIX = "arrays/"


class ResultFileError(ValueError):
    """A file that is not a result this antisway can read; the message names it and says why."""


def write_result_file(path: PathLike, meta: Mapping[str, Any], scenario_toml: str,
                      arrays: Mapping[str, np.ndarray]) -> None:
    """Write a result file atomically (a temporary file beside it, then a rename).

    Parameters
    ----------
    path : str or os.PathLike
        Destination, ending in ``.npz``; its folder must exist.
    meta : mapping
        JSON-serialisable description; ``format`` and ``format_version`` are added.
    scenario_toml : str
        The scenario as TOML.
    arrays : mapping of str to numpy.ndarray
        The logged signals.

    Raises
    ------
    ValueError
        If the name does not end in ``.npz``.
    FileNotFoundError
        If the folder does not exist.
    """
    dest = os.fspath(path)
    if not dest.endswith(".npz"):
        raise ValueError(f"a result file must end in .npz, got {dest!r}")
    folder = os.path.dirname(os.path.abspath(dest))
    if not os.path.isdir(folder):
        raise FileNotFoundError(f"cannot write {dest}: the folder {folder} does not exist (create it first)")
    doc = {"format": FORMAT, "format_version": FORMAT_VERSION, **meta}
    entries: Dict[str, np.ndarray] = {"meta": np.array(json.dumps(doc, sort_keys=True)),
                                      "scenario": np.array(scenario_toml)}
    for k, a in arrays.items():
        entries[_ARRAY_PREFIX + k] = np.ascontiguousarray(a)
    with atomic_writer(dest, suffix=".npz") as fh:
        np.savez(fh, **entries)  # type: ignore[arg-type]


#: The C++ log table (``_core.log_signals()``), in log order: one dict per signal with its name,
#: width, dtype, group, unit, to_pandas column pattern and doc.
LOG_SIGNALS: Tuple[Dict[str, Any], ...] = tuple(_core.log_signals())
#: Every signal a run logs: name -> (columns, dtype); a 1-column signal has shape (n,). The
#: sensing signals are logged only with a sensing chain (non-ideal sensors, estimator or drive).
SIGNALS: Dict[str, Tuple[int, str]] = {s["name"]: (s["width"], s["dtype"]) for s in LOG_SIGNALS
                                       if s["group"] == "always"}
SENSING_SIGNALS: Dict[str, Tuple[int, str]] = {s["name"]: (s["width"], s["dtype"]) for s in LOG_SIGNALS
                                               if s["group"] == "sensing"}
#: The hoist's signals: logged only by a run with a hoist (a move with a rope_length, or hoist.enabled).
HOIST_SIGNALS: Dict[str, Tuple[int, str]] = {s["name"]: (s["width"], s["dtype"]) for s in LOG_SIGNALS
                                             if s["group"] == "hoist"}
_LIMITS = _core.limits()
#: Most bytes of the signals of one result: a run's log never exceeds the simulator's budget.
MAX_ARRAY_BYTES = int(_LIMITS["max_log_bytes"])
#: Most characters of the ``meta`` and ``scenario`` entries (the scenario file's own cap is 2 MiB).
MAX_TEXT_CHARS = 4 * 1024 * 1024
#: Largest result file [bytes]: the signals, their text entries (4 bytes a character) and the zip's headers.
MAX_RESULT_FILE_BYTES = MAX_ARRAY_BYTES + 2 * 4 * MAX_TEXT_CHARS + 1024 * 1024


def _bad(path: str, why: str) -> ResultFileError:
    return ResultFileError(f"{path} is not a usable antisway result file: {why}")


def _entry_header(path: str, zf: zipfile.ZipFile, info: zipfile.ZipInfo) -> Tuple[Tuple[int, ...], np.dtype, int]:
    """The shape, dtype and data size an ``.npy`` entry declares, read from its header only."""
    with zf.open(info) as fh:
        version = np.lib.format.read_magic(fh)
        if version == (1, 0):
            shape, fortran, dtype = np.lib.format.read_array_header_1_0(fh)
        elif version in ((2, 0), (3, 0)):
            shape, fortran, dtype = np.lib.format.read_array_header_2_0(fh)
        else:  # pragma: no cover - read_magic accepts only these
            raise _bad(path, f"entry {info.filename!r} has .npy version {version}")
        header_bytes = fh.tell()
    if fortran or dtype.hasobject or not all(isinstance(d, int) and d >= 0 for d in shape):
        raise _bad(path, f"entry {info.filename!r} is not a plain C-ordered array of numbers or text")
    count = 1
    for d in shape:
        count *= d
    if count * dtype.itemsize != info.file_size - header_bytes:
        raise _bad(path, f"entry {info.filename!r} declares {count} elements of {dtype.itemsize} bytes but holds "
                         f"{info.file_size - header_bytes} bytes of data")
    return shape, dtype, count * dtype.itemsize


def _read_text(path: str, zf: zipfile.ZipFile, info: zipfile.ZipInfo) -> str:
    shape, dtype, nbytes = _entry_header(path, zf, info)
    if shape != () or dtype.kind != "U" or nbytes > 4 * MAX_TEXT_CHARS:
        raise _bad(path, f"entry {info.filename!r} must be one text of at most {MAX_TEXT_CHARS} characters "
                         f"(got shape {shape}, dtype {dtype})")
    with zf.open(info) as fh:
        return str(np.lib.format.read_array(fh, allow_pickle=False)[()])


def _check_signal(path: str, name: str, shape: Tuple[int, ...], dtype: np.dtype, samples: int) -> None:
    spec = SIGNALS.get(name) or SENSING_SIGNALS.get(name) or HOIST_SIGNALS.get(name)
    if spec is None:
        raise _bad(path, f"unknown signal {name!r} (known: {', '.join([*SIGNALS, *SENSING_SIGNALS, *HOIST_SIGNALS])})")
    cols, want = spec
    expect = (samples,) if cols == 1 else (samples, cols)
    if tuple(shape) != expect or dtype != np.dtype(want):
        raise _bad(path, f"signal {name!r} has shape {tuple(shape)} and dtype {dtype}, the run's "
                         f"{samples} samples need shape {expect} and dtype {np.dtype(want)}")


def _check_meta(path: str, meta: Any) -> int:
    """Refuse a ``meta`` entry that is not an antisway result's; return its sample count."""
    if not isinstance(meta, dict) or meta.get("format") != FORMAT:
        raise ResultFileError(f"{path} is an .npz file but not an antisway result (its 'meta' entry does not "
                              f"say format {FORMAT!r})")
    version = meta.get("format_version")
    if isinstance(version, bool) or not isinstance(version, int) or version > FORMAT_VERSION:
        raise ResultFileError(f"{path} was written by antisway {str(meta.get('package_version', '?'))[:40]} in result "
                              f"format {str(version)[:40]}; this antisway reads format {FORMAT_VERSION} and older: "
                              "upgrade antisway to read it")
    log = meta.get("log")
    if not isinstance(log, dict):
        raise _bad(path, "its 'meta' entry has no 'log' table")
    samples, status = log.get("samples"), log.get("status")
    if isinstance(samples, bool) or not isinstance(samples, int) or not 0 <= samples <= int(_LIMITS["max_samples"]):
        raise _bad(path, f"meta.log.samples must be an integer in [0, {int(_LIMITS['max_samples'])}] (got "
                         f"{str(samples)[:40]})")
    if isinstance(status, bool) or not isinstance(status, int) or status not in _STATUS_VALUES:
        raise _bad(path, f"meta.log.status must be one of {sorted(_STATUS_VALUES)} (got {str(status)[:40]})")
    if not isinstance(meta.get("controller_name", ""), str):
        raise _bad(path, "meta.controller_name must be a string")
    if not isinstance(meta.get("controller", {}), dict):
        raise _bad(path, "meta.controller must be a table")
    return samples


def _check_complete(path: str, got: set) -> None:
    """Every signal of a run is there, and the sensing ones and the hoist's each all or none."""
    lost = [k for k in SIGNALS if k not in got]
    for group in (SENSING_SIGNALS, HOIST_SIGNALS):
        if any(k in got for k in group):
            lost += [k for k in group if k not in got]
    if lost:
        raise _bad(path, f"signal(s) {', '.join(lost)} missing")


_STATUS_VALUES = frozenset(int(v) for v in _core.SimulationStatus.__members__.values())


def read_result_file(path: PathLike) -> Tuple[Dict[str, Any], str, Dict[str, np.ndarray]]:
    """Read a result file written by :func:`write_result_file`.

    Every entry is checked from its ``.npy`` header before its data is read: the file's size
    (at most :data:`MAX_RESULT_FILE_BYTES`), the signals' total (at most
    :data:`MAX_ARRAY_BYTES`, the simulator's log budget), each signal's name, shape (the run's
    sample count rows) and dtype, and that the data size matches what the header declares.

    Parameters
    ----------
    path : str or os.PathLike
        The ``.npz``.

    Returns
    -------
    tuple
        ``(meta, scenario_toml, arrays)``.

    Raises
    ------
    FileNotFoundError
        If the file does not exist.
    ResultFileError
        A truncated, damaged, oversized or inconsistent file, an ``.npz`` that is not an
        antisway result, or one written in a newer format than this package reads.
    """
    p = os.fspath(path)
    if not os.path.isfile(p):
        raise FileNotFoundError(f"no result file {p}")
    try:
        size = os.path.getsize(p)
        if size > MAX_RESULT_FILE_BYTES:
            raise _bad(p, f"{size} bytes, over the cap of {MAX_RESULT_FILE_BYTES} (a run's log is at most "
                          f"{MAX_ARRAY_BYTES} bytes)")
        with zipfile.ZipFile(p) as zf:
            return _read_entries(p, zf)
    except ResultFileError:
        raise
    except (zipfile.BadZipFile, zipfile.LargeZipFile, EOFError, OSError, ValueError, KeyError, TypeError,
            RecursionError, MemoryError, NotImplementedError, RuntimeError) as exc:
        raise ResultFileError(f"{p} is not a readable antisway result file (truncated, damaged or not an .npz: "
                              f"{type(exc).__name__}: {str(exc)[:200]}); write it again with SimulationResult.save()"
                              ) from None


def _read_entries(p: str, zf: zipfile.ZipFile) -> Tuple[Dict[str, Any], str, Dict[str, np.ndarray]]:
    infos = {i.filename: i for i in zf.infolist()}
    names = [n[:-4] for n in infos if n.endswith(".npy")]
    if len(names) != len(infos):
        raise _bad(p, "it holds entries that are not .npy arrays")
    if "meta" not in names or "scenario" not in names:
        raise ResultFileError(f"{p} is an .npz file but not an antisway result (it has no 'meta' and "
                              f"'scenario' entries; entries: {', '.join(names[:8]) or 'none'}): write "
                              "results with SimulationResult.save() or antisway run --save")
    total = sum(i.file_size for i in infos.values())
    if total > MAX_RESULT_FILE_BYTES:
        raise _bad(p, f"its entries hold {total} bytes, over the cap of {MAX_RESULT_FILE_BYTES}")
    meta = json.loads(_read_text(p, zf, infos["meta.npy"]))
    samples = _check_meta(p, meta)
    scenario = _read_text(p, zf, infos["scenario.npy"])
    signals = [n for n in names if n not in ("meta", "scenario")]
    if not all(n.startswith(_ARRAY_PREFIX) for n in signals):
        raise _bad(p, f"unknown entry {next(n for n in signals if not n.startswith(_ARRAY_PREFIX))!r}")
    heads = {n: _entry_header(p, zf, infos[n + ".npy"]) for n in signals}
    nbytes = sum(h[2] for h in heads.values())
    if nbytes > MAX_ARRAY_BYTES:
        raise _bad(p, f"its signals declare {nbytes} bytes, over the log budget of {MAX_ARRAY_BYTES}")
    for n, (shape, dtype, _) in heads.items():
        _check_signal(p, n[len(_ARRAY_PREFIX):], shape, dtype, samples)
    _check_complete(p, {n[len(_ARRAY_PREFIX):] for n in signals})
    arrays: Dict[str, np.ndarray] = {}
    for n in signals:
        with zf.open(infos[n + ".npy"]) as fh:
            arrays[n[len(_ARRAY_PREFIX):]] = np.lib.format.read_array(fh, allow_pickle=False)
    return meta, scenario, arrays
