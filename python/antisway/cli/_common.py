"""What the verbs of the command line share: argument types, the command line, errors."""

from __future__ import annotations

import argparse
import math
import shlex
import sys
from typing import List, Sequence, Tuple

from antisway.controllers import CONTROLLER_NAMES

__all__ = ["command_line", "controller_list", "fail", "pair_arg"]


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
