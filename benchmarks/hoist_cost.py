"""Cost of a run with a hoist against the same run at a fixed rope length.

Runs Scenario 1 (50 s, TDE-LQR, the paper's crane) twice over: as it is (the 6-DOF plant) and
with the hoist simulated (the 7-DOF plant: the move lowers the rope from 0.6 m to 1.4 m at
0.08 m/s and 0.1 m/s^2), alternating, and reports the best CPU time of each over ``--repeat``
runs and their ratio (the issue's target: at most 1.5). CPU time of this process, not wall
time, so that other jobs on the machine count less; the machine is still noisy: read the
ratio, not the absolute times.

    PYTHONPATH=python python benchmarks/hoist_cost.py [--repeat 7] [--controller tde_lqr]
"""

from __future__ import annotations

import argparse
import os
import time

import antisway
from antisway import Move, ReferenceLimits


def hoisting(sc):
    """Scenario 1 with the rope lowered 0.6 m -> 1.4 m during its move."""
    moves = [Move(at=m.at, goal=m.goal, duration=m.duration, rope_length=1.4) for m in sc.moves]
    limits = sc.reference_limits.replace(max_hoist_velocity=0.08, max_hoist_acceleration=0.1)
    plant = sc.plant.replace(l1=0.6)
    return sc.replace(plant=plant, nominal=plant, moves=moves, reference_limits=limits)


def cpu_seconds(sc, controller):
    t0 = time.process_time()
    r = antisway.simulate(sc, controller)
    dt = time.process_time() - t0
    if not r.success:
        raise SystemExit(f"hoist_cost: {sc.name} with {controller} did not complete: {r.message}")
    return dt


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--repeat", type=int, default=7)
    ap.add_argument("--controller", default="tde_lqr")
    args = ap.parse_args(argv)
    fixed = antisway.scenario1()
    hoist = hoisting(fixed)
    best = {"fixed": float("inf"), "hoist": float("inf")}
    cpu_seconds(fixed, args.controller), cpu_seconds(hoist, args.controller)  # warm-up
    for _ in range(args.repeat):
        best["fixed"] = min(best["fixed"], cpu_seconds(fixed, args.controller))
        best["hoist"] = min(best["hoist"], cpu_seconds(hoist, args.controller))
    print(f"hoist_cost: Scenario 1, {fixed.duration:g} s, {args.controller}, best CPU time of {args.repeat}, "
          f"load average {os.getloadavg()[0]:.2f}")
    print(f"  fixed rope length (6-DOF): {best['fixed'] * 1e3:8.1f} ms")
    print(f"  with the hoist (7-DOF):    {best['hoist'] * 1e3:8.1f} ms")
    print(f"  ratio: {best['hoist'] / best['fixed']:.2f} (target <= 1.5)")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
