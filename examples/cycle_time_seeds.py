"""Scenario 2's residual payload swing of TDE-LQR across control periods and noise seeds.

The cycle-time sweep (``antisway analyze cycle-time --scenario scenario2``) runs one seed of the
white noise; its residual payload swing (max over the last 5 s) is one draw of a forced random
response. This example runs the same sweep for several seeds (``Scenario.seed`` + 0, 1, ...) and
prints, per period, the pinned seed's value, the mean, standard deviation, range, and how many
draws exceed the target (half of ASMC-TDE's residual at 2 ms on the pinned seed, 0.0298 rad), so
a miss can be told apart from a design that is worse at that period (docs/beyond.md, "Across
control periods").

    .venv/bin/python examples/cycle_time_seeds.py [--seeds 12] [--periods 1,2,4,6,8,10]
        [--gains '{"M_const": [2.1, 2.1]}'] [--factors A,B]

``--gains`` replaces TDE-LQR's gains (given for 2 ms; the library's stiffening
``tde_lqr_period_scale(T)`` still applies at T). ``--factors A,B`` reproduces the search of
docs/beyond.md: the design at each T has ``A`` times the inertia ``M_const T / 2 ms`` and ``B`` times
the swing weights, i.e. the library's ``s(T)`` divided out (``--factors 1,1`` is the rule before
the stiffening).
"""

from __future__ import annotations

import argparse
import json

import numpy as np

import antisway
from antisway._core import tde_lqr_period_scale
from antisway.analysis import run_summary
from antisway.experiments.cycle_time import _at_period
from antisway.simulation import simulate


def residual(base, seed_offset, T, gains, factors=None):
    sc = _at_period(base.replace(seed=int(base.seed) + seed_offset), T, 4)
    g = {fam: dict(v) for fam, v in sc.gains.items()}
    g["tde_lqr"].update(gains)
    if factors is not None:
        a, b = (f / tde_lqr_period_scale(T) for f in factors)
        q = np.array(g["tde_lqr"]["Q"], dtype=float)
        q[2:] *= b
        g["tde_lqr"].update(Q=[float(v) for v in q], M_const=[float(v) * a for v in g["tde_lqr"]["M_const"]])
    sc = sc.replace(gains=g)
    return run_summary(simulate(sc, "tde_lqr"))["residual_payload_rad"]


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--seeds", type=int, default=12)
    ap.add_argument("--periods", default="1,2,4,6,8,10", help="control periods [ms]")
    ap.add_argument("--gains", default="", help="TDE-LQR gains as JSON (default: the scenario's)")
    ap.add_argument("--factors", default="", help="A,B: inertia and swing-weight factors on the rule before the stiffening")
    args = ap.parse_args(argv)
    gains = json.loads(args.gains) if args.gains else {}
    factors = tuple(float(v) for v in args.factors.split(",")) if args.factors else None
    base = antisway.get_scenario("scenario2")
    target = 0.5 * run_summary(simulate(base, "asmc_tde"))["residual_payload_rad"]
    print(f"target: residual payload swing <= {target:.4f} rad (half ASMC-TDE's at 2 ms, seed {base.seed})")
    for p in (float(v) for v in args.periods.split(",")):
        v = np.array([residual(base, s, p / 1000.0, gains, factors) for s in range(args.seeds)])
        sd = v.std(ddof=1) if v.size > 1 else float("nan")
        print(f"T = {p:g} ms: pinned seed {v[0]:.4f} rad; {v.size} seeds mean {v.mean():.4f}, sd {sd:.4f}, "
              f"min {v.min():.4f}, max {v.max():.4f}; above the target {int((v > target).sum())}/{v.size}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
