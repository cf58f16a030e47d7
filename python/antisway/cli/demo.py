"""``antisway demo``: free-swing energy check of the plant model."""

from __future__ import annotations

import argparse

import numpy as np

from antisway._core import CraneParams, Plant, limits, minimum_potential_energy
from antisway.cli._common import bounded, fail

__all__ = ["add_parser", "main"]

#: Most RK4 steps of the demo (a Python loop: about 10 s).
MAX_STEPS = 2_000_000
_MAX_DT = float(limits()["max_plant_step"])


def add_parser(sub: "argparse._SubParsersAction[argparse.ArgumentParser]") -> None:
    """Register the verb.

    Parameters
    ----------
    sub : argparse subparsers
        The subcommands of ``antisway``.
    """
    demo = sub.add_parser("demo", help="free-swing energy check of the plant model")
    demo.add_argument("--duration", type=bounded(float, 0.0, 1e5, lo_open=True), default=20.0,
                      help="simulated time [s], in (0, 1e5] (default 20)")
    demo.add_argument("--dt", type=bounded(float, 0.0, _MAX_DT, lo_open=True), default=1e-3,
                      help=f"RK4 step [s], in (0, {_MAX_DT:g}] (default 0.001); duration / dt at most {MAX_STEPS}")
    demo.set_defaults(func=main)


def main(args: argparse.Namespace) -> int:
    """Free swing without friction or damping: print the energy drift of RK4.

    Parameters
    ----------
    args : argparse.Namespace
        ``duration`` and ``dt``.

    Returns
    -------
    int
        0, or 2 when duration / dt exceeds :data:`MAX_STEPS`.
    """
    steps = int(round(args.duration / args.dt))
    if steps > MAX_STEPS:
        return fail("demo", f"--duration / --dt = {steps} RK4 steps, more than {MAX_STEPS} (about 10 s)")
    params = CraneParams(f_rx=0, f_ry=0, k_rx=0, k_ry=0, d_1=0, d_2=0, d_3=0, d_4=0)
    q0 = np.array([0.0, 0.0, 0.3, -0.2, 0.5, 0.4])
    plant = Plant(params, q0, np.zeros(6))
    e0 = plant.energy()
    scale = e0 - minimum_potential_energy(params)
    worst = 0.0
    for _ in range(steps):
        plant.step([0.0, 0.0], None, args.dt)
        worst = max(worst, abs(plant.energy() - e0))
    print(f"free swing, {args.duration:g} s at dt = {args.dt:g} s ({steps} RK4 steps)")
    print(f"  initial energy E0 = {e0:.9f} J, swing energy E0 - E_min = {scale:.6f} J")
    print(f"  max |E - E0| / (E0 - E_min) = {worst / scale:.3e}")
    print(f"  final q = {np.array2string(plant.q, precision=4)}")
    return 0
