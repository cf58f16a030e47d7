"""What the verbs of the command line share: argument types, the command line, errors."""

from __future__ import annotations

import argparse
import math
import os
import re
import shlex
import sys
import tempfile
from typing import Callable, List, Sequence, Tuple, Union

from antisway.controllers import CONTROLLER_NAMES

__all__ = ["MAX_WORKERS", "bounded", "check_output_file", "check_output_files", "command_line", "controller_list", "fail", "pair_arg",
           "plain_text", "writable_folder"]


#: Most local worker processes of ``--workers`` (tune, campaign, analyze gain-grid).
MAX_WORKERS = 256


def bounded(kind: type, lo: float, hi: float, lo_open: bool = False) -> Callable[[str], Union[int, float]]:
    """An argparse type: an int or a finite float in ``[lo, hi]`` (``(lo, hi]`` when ``lo_open``).

    Parameters
    ----------
    kind : type
        ``int`` or ``float``.
    lo, hi : float
        The allowed range (stated in the error, and by the caller in ``--help``).
    lo_open : bool, optional
        Exclude ``lo`` itself.

    Returns
    -------
    callable
        ``str -> int | float``, raising ``argparse.ArgumentTypeError`` outside the range.
    """
    what = "an integer" if kind is int else "a number"
    rng = f"{'(' if lo_open else '['}{lo:g}, {hi:g}]"

    def convert(text: str) -> Union[int, float]:
        try:
            v = kind(text)
        except ValueError:
            raise argparse.ArgumentTypeError(f"expected {what} in {rng}, got {text!r}") from None
        if not (math.isfinite(v) and (v > lo if lo_open else v >= lo) and v <= hi):
            raise argparse.ArgumentTypeError(f"expected {what} in {rng}, got {text!r}")
        return v

    convert.__name__ = kind.__name__  # argparse names the type in its own messages
    return convert


def plain_text(text: str) -> str:
    """Docstring text for ``--help``: reStructuredText roles and literals as plain words.

    Parameters
    ----------
    text : str
        numpydoc/reST text (``code``, :mod:`~antisway.cli.run`, :func:`x`).

    Returns
    -------
    str
        The text without the markup (``:mod:`~a.b``` becomes ``a.b``, a literal loses its quotes).
    """
    text = re.sub(r":[a-z]+:`~?([^`]+)`", lambda m: m.group(1), text)
    return text.replace("``", "")


def controller_list(text: str) -> List[str]:
    """``--controllers``: comma-separated controller names, each known and listed once.

    Parameters
    ----------
    text : str
        The argument.

    Returns
    -------
    list of str
        The names, in order.

    Raises
    ------
    argparse.ArgumentTypeError
        An empty list, an unknown name or a name listed twice.
    """
    names = [c.strip() for c in text.split(",") if c.strip()]
    if not names:
        raise argparse.ArgumentTypeError("no controller given")
    for n in names:
        if n not in CONTROLLER_NAMES:
            raise argparse.ArgumentTypeError(f"unknown controller {n!r} (known: {', '.join(CONTROLLER_NAMES)})")
    if len(set(names)) != len(names):
        raise argparse.ArgumentTypeError("a controller is listed twice")
    return names


def pair_arg(text: str) -> Tuple[float, float]:
    """Two comma-separated numbers > 0 (``--weights``, ``--force-limit``, ...).

    Parameters
    ----------
    text : str
        The argument.

    Returns
    -------
    tuple of 2 floats
        The numbers.

    Raises
    ------
    argparse.ArgumentTypeError
        Not two finite numbers > 0.
    """
    try:
        vals = tuple(float(v) for v in text.split(","))
    except ValueError:
        raise argparse.ArgumentTypeError(f"expected two comma-separated numbers, got {text!r}") from None
    if len(vals) != 2 or not all(math.isfinite(v) and v > 0 for v in vals):
        raise argparse.ArgumentTypeError(f"expected two comma-separated numbers > 0, got {text!r}")
    return (vals[0], vals[1])


def command_line(argv: Sequence[str]) -> str:
    """The command line that reproduces a run, as quoted in reports.

    Parameters
    ----------
    argv : sequence of str
        The arguments after ``antisway``.

    Returns
    -------
    str
        ``"antisway ARG ..."``, shell-quoted.
    """
    return "antisway " + " ".join(shlex.quote(a) for a in argv)


def fail(verb: str, exc: BaseException) -> int:
    """Report invalid input on stderr and give the exit status for it.

    Parameters
    ----------
    verb : str
        ``"run"``, ``"analyze sweep"``...
    exc : BaseException
        What was wrong.

    Returns
    -------
    int
        2.
    """
    print(f"antisway {verb}: {exc}", file=sys.stderr)
    return 2


def writable_folder(path: str) -> None:
    """Create the folder if needed and prove it writable by creating and removing a file.

    Parameters
    ----------
    path : str
        The folder.

    Raises
    ------
    OSError
        It cannot be created or written (a file in the way, a read-only file system).
    """
    os.makedirs(path, exist_ok=True)
    with tempfile.NamedTemporaryFile(dir=path, prefix=".antisway-probe-"):
        pass


def check_output_file(path: str, what: str, inputs: Sequence[str] = ()) -> None:
    """Check, before any work, that ``path`` can be written as a new or replaced file.

    The file itself is written later through :func:`antisway.io.atomic_writer` (a temporary
    file beside it, renamed over it). A symbolic link at ``path`` is refused, as for output
    folders: replacing the link would leave the file it points to as it was.

    Parameters
    ----------
    path : str
        The file.
    what : str
        How the message names it (``"--out x.toml"``, ``"the history x.history.csv"``).
    inputs : sequence of str, optional
        The files the command reads: ``path`` must be none of them (by any name or hard link),
        or the output would replace what the user gave.

    Raises
    ------
    OSError
        An empty name, a name too long for the file system, a path that is a folder, a link
        or another non-regular file, a folder that does not exist or cannot be written, one of
        ``inputs``; the message names ``what`` and the reason.
    """
    if not path or path.endswith(("/", os.sep)):
        raise IsADirectoryError(f"{what}: not a file name")
    folder = os.path.dirname(os.path.abspath(path))
    base = os.path.basename(path)
    if os.path.islink(path):
        raise IsADirectoryError(f"{what}: is a symbolic link (to {os.readlink(path)}): give the file itself")
    if os.path.isdir(path):
        raise IsADirectoryError(f"{what}: is a folder")
    if os.path.lexists(path) and not os.path.isfile(path):
        raise FileExistsError(f"{what}: exists and is not a regular file")
    for source in inputs:
        if os.path.isfile(path) and os.path.isfile(source) and os.path.samefile(path, source):
            raise FileExistsError(f"{what}: is the input {source}: writing it would replace what the command reads; "
                                  "give another file")
    if not os.path.isdir(folder):
        raise FileNotFoundError(f"{what}: the folder {folder} does not exist (create it first)")
    try:
        name_max = os.pathconf(folder, "PC_NAME_MAX")
    except (OSError, ValueError):  # pragma: no cover - every Linux file system answers
        name_max = 255
    if len(os.fsencode(base)) > name_max:
        raise OSError(f"{what}: the name is {len(os.fsencode(base))} bytes long, the file system allows {name_max}")
    try:
        writable_folder(folder)
    except OSError as exc:
        raise PermissionError(f"{what}: cannot write into {folder} ({exc.strerror or exc})") from None


def check_output_files(folder: str, names: Sequence[str], what: str) -> None:
    """Check, before any work, that ``folder`` can hold the files ``names`` (it is created).

    Parameters
    ----------
    folder : str
        The output folder.
    names : sequence of str
        The files the command will write there.
    what : str
        How the message names the folder (``"--out d"``).

    Raises
    ------
    OSError
        The folder cannot be created or written, or one of the files cannot be (see
        :func:`check_output_file`).
    """
    try:
        writable_folder(folder)
    except OSError as exc:
        raise PermissionError(f"{what}: cannot write there ({exc.strerror or exc})") from None
    for n in names:
        check_output_file(os.path.join(folder, n), f"{what}: {n}")
