"""The hoisting issue's targets, measured with the controllers as they are.

Two experiments, each run with TDE-LQR, ZVD-PD and ASMC-TDE:

* the paper's crane: Scenario 1 with the rope lowered from 0.6 m to 1.4 m during the move
  (plant and nominal l1 = 0.6 m, the move's rope_length 1.4 m, hoist limits 0.08 m/s and
  0.1 m/s^2; ideal sensors, drives and hoist drive), against the same move at a fixed 1.4 m;
* overhead_10t: its 10 m x 5 m move with the rope lowered from 2 m to 6 m at up to 0.2 m/s
  (0.1 m/s^2), the industrial sensors, drives and hoist drive (speed-commanded hoist), the
  Kalman estimator, every gain designed from the crane at 2 m.

Prints one row per run: status, residual payload swing, the payload's position error and
settle time in 3D, the rope's final error, the largest trolley force step and the hoist's peak
force; then the issue's checks.

    PYTHONPATH=python python benchmarks/hoist_targets.py [--json FILE]
"""

from __future__ import annotations

import argparse
import json
import math

import antisway
from antisway import Move
from antisway.hoist import HoistParams, SimulationHoist, crane_drive_preset, simulate
from antisway.presets import crane_scenario
from antisway.sensing import sensing_chain

CONTROLLERS = ("tde_lqr", "zvd_pd", "asmc_tde")


def with_rope(sc, l1, goal, v, a, duration=None):
    """The scenario with plant and nominal at rope length l1 and its moves lowering to `goal`."""
    plant = sc.plant.replace(l1=l1)
    nominal = sc.nominal.replace(l1=l1)
    moves = [Move(at=m.at, goal=m.goal, duration=m.duration, rope_length=math.nan if goal is None else goal)
             for m in sc.moves]
    limits = sc.reference_limits.replace(max_hoist_velocity=v, max_hoist_acceleration=a)
    kw = {} if duration is None else {"duration": duration}
    return sc.replace(plant=plant, nominal=nominal, moves=moves, reference_limits=limits, **kw)


def row(name, r):
    m = r.metrics()
    return {"run": name, "status": r.status_name, "residual_payload_swing_rad": m.residual_payload_swing_rad,
            "payload_position_error_m": m.payload_position_error_m, "settle_time_s": m.settle_time_s,
            "rope_length_error_m": m.rope_length_error_m, "max_force_step_N": max(m.max_force_step_N),
            "hoist_force_peak_N": m.hoist_force_peak_N}


def paper_runs():
    sc = antisway.scenario1()
    lowering = with_rope(sc, 0.6, 1.4, 0.08, 0.1)
    fixed = sc.replace(plant=sc.plant.replace(l1=1.4), nominal=sc.nominal.replace(l1=1.4))
    rows = []
    for c in CONTROLLERS:
        rows.append(row(f"paper lowering 0.6->1.4 {c}", simulate(lowering, c)))
        rows.append(row(f"paper fixed 1.4 {c}", antisway.simulate(fixed, c)))
    return rows


def industrial_runs():
    base = crane_scenario("overhead_10t")
    # The scenario's own hoist range ([0.2, 2] m by default) holds the 2 m start; the 6 m goal is
    # given with the hoist of the run (params up to 12 m).
    sc = with_rope(base, 2.0, None, 0.2, 0.1)
    sc = sc.replace(**sensing_chain("industrial", crane=sc.plant))
    params = HoistParams(min_rope_length=1.0, max_rope_length=12.0)
    hoist = SimulationHoist(params=params, drive=crane_drive_preset("industrial_speed", sc.plant, params))
    return [row(f"overhead_10t lowering 2->6 {c}", simulate(sc, c, hoist, rope_length=6.0)) for c in CONTROLLERS]


def checks(rows):
    by = {r["run"]: r for r in rows}
    t = by["paper lowering 0.6->1.4 tde_lqr"]
    tf = by["paper fixed 1.4 tde_lqr"]
    z, zf = by["paper lowering 0.6->1.4 zvd_pd"], by["paper fixed 1.4 zvd_pd"]
    i = by["overhead_10t lowering 2->6 tde_lqr"]
    return [
        ("paper TDE-LQR residual swing < 1e-3 rad", t["residual_payload_swing_rad"] < 1e-3),
        ("paper TDE-LQR payload position error < 5 mm", t["payload_position_error_m"] < 5e-3),
        ("paper TDE-LQR rope within 1 mm of 1.4 m", t["rope_length_error_m"] < 1e-3),
        ("paper TDE-LQR max force step <= 2x fixed 1.4 m", t["max_force_step_N"] <= 2 * tf["max_force_step_N"]),
        ("paper ZVD-PD residual swing <= 1.5x fixed 1.4 m",
         z["residual_payload_swing_rad"] <= 1.5 * zf["residual_payload_swing_rad"]),
        ("paper ASMC-TDE completes", by["paper lowering 0.6->1.4 asmc_tde"]["status"] == "completed"),
        ("overhead_10t TDE-LQR payload position error < 0.01 m", i["payload_position_error_m"] < 0.01),
        ("overhead_10t TDE-LQR residual swing < 1e-3 rad", i["residual_payload_swing_rad"] < 1e-3),
        ("overhead_10t TDE-LQR settle time <= 5 s", i["settle_time_s"] <= 5.0),
        ("overhead_10t ZVD-PD residual swing < 2e-3 rad",
         by["overhead_10t lowering 2->6 zvd_pd"]["residual_payload_swing_rad"] < 2e-3),
        ("overhead_10t ASMC-TDE completes", by["overhead_10t lowering 2->6 asmc_tde"]["status"] == "completed"),
    ]


def fmt(v):
    return v if isinstance(v, str) else ("nan" if math.isnan(v) else f"{v:.3g}")


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--json")
    args = ap.parse_args(argv)
    rows = paper_runs() + industrial_runs()
    keys = list(rows[0])
    print(" | ".join(keys))
    for r in rows:
        print(" | ".join(fmt(r[k]) for k in keys))
    print()
    for what, ok in checks(rows):
        print(f"{'met    ' if ok else 'NOT MET'}  {what}")
    if args.json:
        with open(args.json, "w") as fh:
            json.dump(rows, fh, indent=1)
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
