"""``antisway export fmu controller|crane --out FILE.fmu``: the FMI 2.0 Co-Simulation FMUs."""

from __future__ import annotations

import argparse

from antisway.cli._common import check_output_file, fail
from antisway.fmu import FMU_NAMES, export_fmu

__all__ = ["add_parser", "main"]

def add_parser(sub: "argparse._SubParsersAction[argparse.ArgumentParser]") -> None:
    """Register the verb.

    Parameters
    ----------
    sub : argparse subparsers
        The subcommands of ``antisway``.
    """
    export = sub.add_parser("export", help="write an FMU of the controller, the crane or the sway filter (FMI 2.0 Co-Simulation)")
    what = export.add_subparsers(dest="what", required=True)
    fmu = what.add_parser("fmu", help="an FMU file (variables: docs/fmu_variables.md)")
    fmu.add_argument("which", choices=FMU_NAMES, help="the controller (with its reference), the crane or the sway filter")
    fmu.add_argument("--out", required=True, help="the .fmu file to write (its folder must exist)")
    fmu.set_defaults(func=main)


def main(args: argparse.Namespace) -> int:
    """Write the FMU.

    Parameters
    ----------
    args : argparse.Namespace
        ``which`` and ``out``.

    Returns
    -------
    int
        0, or 2 when the file cannot be written (an empty or too long name, a folder, a link,
        a missing or read-only folder: one line on stderr, checked before writing).
    """
    try:
        check_output_file(args.out, f"--out {args.out!r}")
        path = export_fmu(args.which, args.out)
    except OSError as exc:
        return fail("export", exc)
    print(path)
    return 0
