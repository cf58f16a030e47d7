"""Identification errors per crane: each preset's identification experiment (and one crane no
preset names) with the industrial sensors and drive, run with the pd loop, saved as ``antisway run
--save`` saves it, identified from that file, and TDE-LQR designed from the identified crane run
on the true one (docs/commissioning.md).

    PYTHONPATH=python .venv/bin/python benchmarks/identify_presets.py [--markdown] [--unnamed]

``--unnamed``: four of the cranes nobody named of ``crane_targets.py`` instead (their standard
moves derived as the presets derive theirs). The last column names every target missed: l1
within 2 %, both swing frequencies of both planes within 1 %, the Coulomb friction of both axes
within 20 %.
"""

from __future__ import annotations

import argparse
import os
import tempfile
import time

import numpy as np

import antisway
from antisway import crane_scenario, sensing_chain
from antisway._core import CraneParams, swing_modes, with_scaled_losses
from antisway.identification import identify, read_log
from antisway.identification.experiment import identification_experiment
from antisway.kinematics import crane_points

from crane_targets import NOBODY_NAMED, scenario_of

CRANES = ("lab", "overhead_10t", "gantry_40t", "m2_500kg")
#: Cranes nobody named (crane_targets.py): a small fast crane, long ropes, close and far modes.
UNNAMED = ("workshop_2t", "gantry_25t", "empty_hook", "short_l2", "slow_30m")


def _base(name: str):
    if name in NOBODY_NAMED:
        return scenario_of(name)
    if name != "m2_500kg":
        return crane_scenario(name)
    p = with_scaled_losses(CraneParams(M1=2000.0, M2=8000.0, m1=200.0, m2=500.0, l1=8.0, l2=1.0), 0.01, 0.01)
    return crane_scenario("overhead_10t").replace(name=name, plant=p, nominal=p)


def _targets(base, crane):
    model, drive = sensing_chain("industrial", crane=crane), sensing_chain("industrial", crane=base.plant)["actuator"]
    sc = base.replace(nominal=crane, sensors=model["sensors"], estimator=model["estimator"], actuator=drive)
    r = antisway.simulate(sc, "tde_lqr")
    t, q = np.asarray(r.time), np.asarray(r.q)
    last = t >= t[-1] - 5.0
    _, _, load = crane_points(q, sc.plant.l1, sc.plant.l2)
    err = np.hypot(load[last, 0] - sc.goal[0], load[last, 1] - sc.goal[1])
    return float(np.max(np.abs(q[last, 4:6]))), float(np.max(err)), r.success


def row(name: str):
    base = _base(name)
    sc = identification_experiment(base.replace(**sensing_chain("industrial", crane=base.plant)))
    run = antisway.simulate(sc, "pd")
    with tempfile.TemporaryDirectory() as tmp:
        path = os.path.join(tmp, "pd.npz")
        run.save(path)  # what `antisway run --save` writes
        t0 = time.perf_counter()
        idn = identify(read_log(path))
        seconds = time.perf_counter() - t0
    true, got = sc.plant, idn.crane()
    rel = {k: 100 * (getattr(got, k) / getattr(true, k) - 1) for k in ("l1", "l2", "M1", "M2", "m1", "m2", "f_rx",
                                                                        "f_ry", "k_rx", "k_ry")}
    modes = 100 * (swing_modes(got)[:, :, 0] / swing_modes(true)[:, :, 0] - 1)  # per plane and mode
    rel["ratio"] = 100 * ((got.m2 / got.m1) / (true.m2 / true.m1) - 1)
    rel["w1"], rel["w2"] = modes[np.argmax(np.abs(modes[:, 0])), 0], modes[np.argmax(np.abs(modes[:, 1])), 1]
    rel["lag"] = 100 * (idn.value("lag_x") / sc.actuator.lag[0] - 1)
    swing, err, ok = _targets(base, got)
    return rel, (swing, err, ok), seconds


def misses(rel) -> str:
    """The identification targets missed (l1 2 %, w1 and w2 1 %, f_rx and f_ry 20 %)."""
    limits = {"l1": 2.0, "w1": 1.0, "w2": 1.0, "f_rx": 20.0, "f_ry": 20.0}
    out = [f"{k} {rel[k]:+.2f} %" for k, limit in limits.items() if not abs(rel[k]) <= limit]
    return "; ".join(out) or "met"


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--markdown", action="store_true")
    ap.add_argument("--unnamed", action="store_true", help="cranes nobody named: " + ", ".join(UNNAMED))
    ap.add_argument("--cranes", nargs="+", help="these cranes (presets, m2_500kg or crane_targets.py's unnamed)")
    args = ap.parse_args()
    cranes = args.cranes or (UNNAMED if args.unnamed else CRANES)
    cols = ("l1", "l2", "ratio", "w1", "w2", "M1", "M2", "m1", "m2", "f_rx", "f_ry", "k_rx", "k_ry", "lag")
    print("| crane | " + " | ".join(f"{c} [%]" for c in cols) +
          " | TDE-LQR swing [rad] | payload error [m] | identify [s] | targets |")
    print("|---" * (len(cols) + 5) + "|")
    for name in cranes:
        try:
            rel, (swing, err, ok), seconds = row(name)
        except (antisway.ConfigError, ValueError) as e:  # an identified crane no CraneParams accepts
            print(f"| {name} | " + " | ".join("" for _ in cols) + f" | | | | identification failed: {e} |", flush=True)
            continue
        print(f"| {name} | " + " | ".join(f"{rel[c]:+.2f}" for c in cols) +
              f" | {swing:.2e} | {err:.2e}{'' if ok else ' (failed)'} | {seconds:.1f} | {misses(rel)} |", flush=True)


if __name__ == "__main__":
    main()
