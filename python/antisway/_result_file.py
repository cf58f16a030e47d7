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

from antisway.io import PathLike, atomic_writer

__all__ = ["FORMAT", "FORMAT_VERSION", "ResultFileError", "read_result_file", "write_result_file"]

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


def read_result_file(path: PathLike) -> Tuple[Dict[str, Any], str, Dict[str, np.ndarray]]:
    """Read a result file written by :func:`write_result_file`.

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
        A truncated or damaged file, an ``.npz`` that is not an antisway result, or one written
        in a newer format than this package reads.
    """
    p = os.fspath(path)
    if not os.path.isfile(p):
        raise FileNotFoundError(f"no result file {p}")
    try:
        # The file is opened here, not by np.load, so that a damaged zip does not leak it.
        with open(p, "rb") as fh, np.load(fh, allow_pickle=False) as z:
            names = list(z.files)
            if "meta" not in names or "scenario" not in names:
                raise ResultFileError(f"{p} is an .npz file but not an antisway result (it has no 'meta' and "
                                      f"'scenario' entries; entries: {', '.join(names[:8]) or 'none'}): write "
                                      "results with SimulationResult.save() or antisway run --save")
            meta = json.loads(str(z["meta"][()]))
            if not isinstance(meta, dict) or meta.get("format") != FORMAT:
                raise ResultFileError(f"{p} is an .npz file but not an antisway result (its 'meta' entry does not "
                                      f"say format {FORMAT!r})")
            version = meta.get("format_version")
            if not isinstance(version, int) or version > FORMAT_VERSION:
                raise ResultFileError(f"{p} was written by antisway {meta.get('package_version', '?')} in result "
                                      f"format {version!r}; this antisway reads format {FORMAT_VERSION} and older: "
                                      "upgrade antisway to read it")
            scenario = str(z["scenario"][()])
            arrays = {n[len(_ARRAY_PREFIX):]: z[n] for n in names if n.startswith(_ARRAY_PREFIX)}
    except ResultFileError:
        raise
    except (zipfile.BadZipFile, EOFError, OSError, ValueError, KeyError, json.JSONDecodeError) as exc:
        raise ResultFileError(f"{p} is not a readable antisway result file (truncated, damaged or not an .npz: "
                              f"{type(exc).__name__}: {exc}); write it again with SimulationResult.save()") from None
    return meta, scenario, arrays
