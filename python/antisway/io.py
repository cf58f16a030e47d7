"""Files: atomic writes, JSON, and TOML (read by ``tomllib``/``tomli``, written by ``tomli_w``).

Every file the package writes goes through :func:`atomic_writer`: into a temporary file in the
destination folder (with the permissions of the file it replaces, or for a new file those the
process umask allows), then renamed over the destination (``os.replace``), so a reader never sees half a file and an interrupted write
leaves the old file and no temporary one.
"""

from __future__ import annotations

import contextlib
import json
import math
import os
import stat
import sys
import tempfile
from typing import Any, BinaryIO, Dict, Iterator, Mapping, Sequence, Union

import tomli_w

if sys.version_info >= (3, 11):  # pragma: no cover - depends on the interpreter
    import tomllib as _tomllib
else:  # pragma: no cover
    import tomli as _tomllib

__all__ = [
    "PathLike",
    "TOMLDecodeError",
    "atomic_write_bytes",
    "atomic_write_text",
    "atomic_writer",
    "current_umask",
    "dumps_toml",
    "json_safe",
    "parse_toml",
    "write_json",
]

PathLike = Union[str, "os.PathLike[str]"]
#: Raised by :func:`parse_toml` for text that is not TOML.
TOMLDecodeError = _tomllib.TOMLDecodeError


def current_umask() -> int:
    """The process umask (read without changing it for longer than the call).

    Returns
    -------
    int
        The mask, e.g. ``0o022``.
    """
    mask = os.umask(0o022)
    os.umask(mask)
    return mask


def _mode_for(dest: str) -> int:
    """The permissions a written file gets: an existing regular file keeps its own, a new one
    gets what the umask allows (0666 minus the mask), as ``open()`` would give it."""
    try:
        st = os.stat(dest, follow_symlinks=False)
    except OSError:
        return 0o666 & ~current_umask()
    return stat.S_IMODE(st.st_mode) if stat.S_ISREG(st.st_mode) else 0o666 & ~current_umask()


@contextlib.contextmanager
def atomic_writer(path: PathLike, suffix: str = "", fsync: bool = True) -> Iterator[BinaryIO]:
    """Open a temporary file beside ``path`` for writing; rename it over ``path`` on success.

    Parameters
    ----------
    path : str or os.PathLike
        Destination file; its folder must exist.
    suffix : str, optional
        Suffix of the temporary file's name (``".png"`` for writers that look at it).
    fsync : bool, optional
        Flush the data to disk before the rename.

    Yields
    ------
    file object
        The temporary file, opened in binary mode. If the block raises (any exception, a
        ``KeyboardInterrupt`` included), the temporary file is removed and ``path`` is untouched.
    """
    dest = os.fspath(path)
    folder = os.path.dirname(os.path.abspath(dest))
    fd, tmp = tempfile.mkstemp(prefix=".tmp-", suffix=suffix, dir=folder)
    try:
        os.chmod(tmp, _mode_for(dest))
        with os.fdopen(fd, "wb") as fh:
            yield fh
            if fsync:
                fh.flush()
                os.fsync(fh.fileno())
        os.replace(tmp, dest)
    except BaseException:
        if os.path.exists(tmp):
            os.unlink(tmp)
        raise


def atomic_write_bytes(path: PathLike, data: bytes) -> None:
    """Write ``data`` to ``path`` atomically (temporary file + ``os.replace``).

    Parameters
    ----------
    path : str or os.PathLike
        Destination file; its folder must exist.
    data : bytes
        Content.
    """
    with atomic_writer(path) as fh:
        fh.write(data)


def atomic_write_text(path: PathLike, text: str) -> None:
    """Write UTF-8 text to ``path`` atomically.

    Parameters
    ----------
    path : str or os.PathLike
        Destination file.
    text : str
        Content.
    """
    atomic_write_bytes(path, text.encode("utf-8"))


def json_safe(value: Any) -> Any:
    """A copy of a JSON-like value with every non-finite float replaced by ``None``.

    Parameters
    ----------
    value : object
        Nested dicts, lists, tuples and scalars.

    Returns
    -------
    object
        The same structure (tuples become lists); NaN and infinities are ``None``.
    """
    if isinstance(value, float) and not math.isfinite(value):
        return None
    if isinstance(value, dict):
        return {k: json_safe(x) for k, x in value.items()}
    if isinstance(value, (list, tuple)):
        return [json_safe(x) for x in value]
    return value


def write_json(path: PathLike, doc: Mapping[str, Any]) -> None:
    """Write a JSON document atomically (non-finite floats become ``null``).

    Parameters
    ----------
    path : str or os.PathLike
        Destination file.
    doc : mapping
        JSON-serialisable content.
    """
    atomic_write_text(path, json.dumps(json_safe(dict(doc)), indent=2, allow_nan=False) + "\n")


def parse_toml(text: str) -> Dict[str, Any]:
    """Parse a TOML document (``tomllib``, or ``tomli`` before Python 3.11).

    Parameters
    ----------
    text : str
        The document.

    Returns
    -------
    dict
        The parsed document.

    Raises
    ------
    TOMLDecodeError
        The text is not valid TOML.
    """
    return _tomllib.loads(text)


def dumps_toml(doc: Mapping[str, Any], comments: Sequence[str] = ()) -> str:
    """Serialise a document as TOML with ``tomli_w``, after an optional comment header.

    Parameters
    ----------
    doc : mapping
        Plain data: str, int, float, bool, lists and nested mappings (tables).
    comments : sequence of str, optional
        Lines written first, each as ``# line``; a control character in one (a line break of a
        file name) is written as its ``\\xNN`` escape, so that no comment ends early.

    Returns
    -------
    str
        The TOML text; :func:`parse_toml` reads it back equal to ``doc``.
    """
    head = "".join(f"# {_comment_text(c)}\n" for c in comments)
    return head + tomli_w.dumps(dict(doc))


def _comment_text(text: str) -> str:
    """``text`` with every character a TOML comment may not hold (controls but the tab) escaped."""
    return "".join(f"\\x{ord(c):02x}" if (ord(c) < 0x20 and c != "\t") or ord(c) == 0x7F else c for c in text)
