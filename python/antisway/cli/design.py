"""``antisway design SCENARIO [--out gains.toml]``: every controller's gains designed from the
scenario's nominal crane, its control period and its drive, each with the rule behind it
(docs/controllers.md, "Design from the crane")."""

from __future__ import annotations

import argparse

from antisway._core import ConfigError
from antisway.cli._common import check_output_file, fail
from antisway.design import designed_gains, format_design
from antisway.io import atomic_write_text, dumps_toml
from antisway.presets import CRANE_PRESETS, crane_scenario
from antisway.scenario import Scenario
from antisway.scenario_file import ScenarioFileError, get_scenario

__all__ = ["add_parser", "main"]


def add_parser(sub: "argparse._SubParsersAction[argparse.ArgumentParser]") -> None:
    """Register the verb.

    Parameters
    ----------
    sub : argparse subparsers
        The subcommands of ``antisway``.
    """
    p = sub.add_parser("design", help="every controller's gains designed from the crane, with the rule behind each")
    p.add_argument("scenario", help=f"a crane preset ({', '.join(CRANE_PRESETS)}), scenario1, scenario2 or a "
                                    "scenario file (TOML)")
    p.add_argument("--out", help="write the designed [gains.FAMILY] tables to this TOML file (antisway run --gains)")
    p.set_defaults(func=main)


def _scenario(spec: str) -> Scenario:
    return crane_scenario(spec) if spec in CRANE_PRESETS else get_scenario(spec)


def main(args: argparse.Namespace) -> int:
    """Print the design of the scenario's nominal crane; with ``--out`` write its gains.

    Parameters
    ----------
    args : argparse.Namespace
        ``scenario`` and ``out``.

    Returns
    -------
    int
        0, or 2 for a scenario that cannot be read or designed for.
    """
    try:
        if args.out:
            check_output_file(args.out, f"--out {args.out}", inputs=(args.scenario,))
    except OSError as exc:
        return fail("design", exc)
    try:
        sc = _scenario(args.scenario)
        text = format_design(sc.nominal, sc.T, sc.actuator)
        gains = designed_gains(sc.nominal, sc.T, sc.actuator)
    except (ScenarioFileError, ConfigError, ValueError) as exc:
        return fail("design", exc)
    print(f"design for {sc.name}: nominal M1 = {sc.nominal.M1:g} kg, M2 = {sc.nominal.M2:g} kg, m1 = {sc.nominal.m1:g} kg, "
          f"m2 = {sc.nominal.m2:g} kg, l1 = {sc.nominal.l1:g} m, l2 = {sc.nominal.l2:g} m")
    print(text)
    given = {fam: sorted(g) for fam, g in sc.given_gains.items() if g}
    if given:
        print("the scenario gives its own " + "; ".join(f"{fam}: {', '.join(keys)}" for fam, keys in given.items()) +
              " (they replace the designed values when it runs)")
    if args.out:
        # the crane and T too, so that the file is a valid scenario of its own (run --gains checks it)
        doc = dumps_toml({"T": sc.T, "plant": dict(sc.nominal.to_dict()), "nominal": dict(sc.nominal.to_dict()),
                          "gains": gains}, comments=(
            f"antisway design {args.scenario}: the gains designed for its nominal crane (docs/controllers.md, "
            "'Design from the crane'); antisway run --gains reads the [gains] tables",))
        try:
            atomic_write_text(args.out, doc)
        except OSError as exc:
            return fail("design", f"cannot write {args.out}: {exc.strerror or exc}")
        print(f"wrote {args.out}")
    return 0
