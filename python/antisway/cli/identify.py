"""``antisway identify LOG [--out crane.toml]``: the crane of a logged experiment (rope lengths,
masses, friction, the drive's lag and rate limit, each with its standard deviation) written as a
scenario file; ``antisway identify --experiment SCENARIO --out experiment.toml`` writes the
experiment to log (docs/commissioning.md)."""

from __future__ import annotations

import argparse

from antisway._core import ConfigError
from antisway._scenario_checks import _checked_name, reason_of
from antisway.cli._common import check_output_file, fail
from antisway.identification import identify, read_log
from antisway.identification.experiment import identification_experiment
from antisway.io import atomic_write_text
from antisway.presets import CRANE_PRESETS, crane_scenario
from antisway.saved import ResultFileError
from antisway.scenario_file import ScenarioFileError, get_scenario, scenario_from_toml

__all__ = ["add_parser", "main"]


def add_parser(sub: "argparse._SubParsersAction[argparse.ArgumentParser]") -> None:
    """Register the verb.

    Parameters
    ----------
    sub : argparse subparsers
        The subcommands of ``antisway``.
    """
    p = sub.add_parser("identify", help="the crane of a logged experiment, as a scenario file")
    p.add_argument("log", nargs="?", help="the log: a result file (.npz, antisway run --save), a .csv or a .parquet")
    p.add_argument("--out", help="write the identified crane as a scenario file (TOML)")
    p.add_argument("--g", type=float, help="gravitational acceleration [m/s^2] (default: the result file's, else 9.8)")
    p.add_argument("--name", default="identified", help="the scenario's name in --out (default identified)")
    p.add_argument("--experiment", metavar="SCENARIO",
                   help=f"instead: write the identification experiment of a crane preset ({', '.join(CRANE_PRESETS)}) "
                        "or scenario file to --out (run it with the pd controller and log it)")
    p.set_defaults(func=main)


def _experiment(args: argparse.Namespace) -> int:
    try:
        sc = crane_scenario(args.experiment) if args.experiment in CRANE_PRESETS else get_scenario(args.experiment)
        text = identification_experiment(sc).to_toml()
    except (ScenarioFileError, ConfigError, ValueError) as exc:
        return fail("identify", exc)
    try:
        atomic_write_text(args.out, text)
    except OSError as exc:
        return fail("identify", f"cannot write {args.out}: {exc.strerror or exc}")
    print(f"wrote {args.out}: run it with the pd controller and log it (antisway run {args.out} --controllers pd --save)")
    return 0


def _check_name(name: str) -> None:
    """The name of the scenario --out will hold, checked before the work."""
    try:
        _checked_name(name)
    except ValueError as exc:
        raise ValueError(f"--name {reason_of(exc)}") from None


def main(args: argparse.Namespace) -> int:
    """Identify the crane of the log and print each estimate; with ``--out`` write the scenario.

    Parameters
    ----------
    args : argparse.Namespace
        ``log``, ``out``, ``g``, ``name``, ``experiment``.

    Returns
    -------
    int
        0, or 2 for a log that cannot be read or identified, or an unusable --out.
    """
    if (args.log is None) == (args.experiment is None):
        return fail("identify", ValueError("give either a LOG or --experiment SCENARIO"))
    try:
        if args.out:
            check_output_file(args.out, f"--out {args.out}", inputs=[a for a in (args.log, args.experiment) if a])
            _check_name(args.name)
        elif args.experiment:
            raise ValueError("--experiment needs --out FILE.toml")
    except (OSError, ValueError) as exc:
        return fail("identify", exc)
    if args.experiment:
        return _experiment(args)
    try:
        idn = identify(read_log(args.log, g=args.g))
    except (FileNotFoundError, ResultFileError, ValueError) as exc:
        return fail("identify", exc)
    print(f"identified from {args.log}:")
    print(idn.table())
    if args.out:
        try:  # what is written must load: an estimate out of its field's range is said, not saved
            text = idn.scenario_toml(args.name, source=args.log)
            scenario_from_toml(text, source=args.out)
        except ValueError as exc:
            return fail("identify", f"the identified crane is not a valid scenario, nothing written: {exc}")
        try:
            atomic_write_text(args.out, text)
        except OSError as exc:
            return fail("identify", f"cannot write {args.out}: {exc.strerror or exc}")
        print(f"wrote {args.out}")
    return 0
