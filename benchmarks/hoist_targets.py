"""The hoisting issue's targets, measured with the controllers scheduled on the measured rope length.

A run that hoists designs TDE-LQR, the shapers and the Kalman filter over the hoist's rope range
(``Scenario.rope_range``) and schedules them on the hoist encoder's length; ASMC-TDE and SMC-SAC
use the measured length and rate every cycle. Each profile runs TDE-LQR, ZVD-PD and ASMC-TDE:

* the paper's crane, Scenario 1 (ideal sensors, drives and hoist drive; hoist limits 0.08 m/s,
  0.1 m/s^2): the issue's lowering 0.6 -> 1.4 m during the move, against the same move at a fixed
  1.4 m; lifting 1.4 -> 0.6 m during the move; lift-travel-lower (1.0 -> 0.5 m at rest, the
  travel, then 0.5 -> 1.5 m at the goal);
* overhead_10t, its 10 m x 5 m move, industrial sensors (hoist encoder), drives and hoist drive
  (speed-commanded, the brake parks the load), the Kalman estimator, no gains given: the issue's
  lowering 2 -> 6 m at up to 0.2 m/s (0.1 m/s^2), and lift-travel-lower 4 -> 2 -> 8 m;
* bridge_20t, a crane no preset names (benchmarks/crane_targets.py), the same chain: a long rope
  lowered 15 -> 30 m during its 20 m x 10 m move.

``--unscheduled`` adds, for the issue's two lowering runs, TDE-LQR and ZVD-PD designed once at
the start length (no rope range) for comparison.

Prints one row per run: status, residual payload swing, the payload's position error and
settle time in 3D, the rope's final error, the largest trolley force step and the hoist's peak
force; then the issue's checks.

    PYTHONPATH=python python benchmarks/hoist_targets.py [--unscheduled] [--json FILE]
"""

from __future__ import annotations

import argparse
import json
import math
import sys
from pathlib import Path

import antisway
from antisway import Move, _core
from antisway.controllers import make_controller
from antisway.hoist import HoistParams, SimulationHoist, crane_drive_preset
from antisway.presets import crane_scenario
from antisway.result import SimulationResult
from antisway.sensing import sensing_chain

sys.path.insert(0, str(Path(__file__).resolve().parent))
from crane_targets import scenario_of  # noqa: E402  (the cranes no preset names)

CONTROLLERS = ("tde_lqr", "zvd_pd", "asmc_tde")
NAN = math.nan


def hoisting(sc, l1, moves, v, a, hoist=None, duration=None):
    """The scenario with plant and nominal at rope length l1, the given moves, hoist limits v, a."""
    limits = sc.reference_limits.replace(max_hoist_velocity=v, max_hoist_acceleration=a)
    kw = {} if duration is None else {"duration": duration}
    if hoist is not None:
        kw["hoist"] = hoist
    return sc.replace(plant=sc.plant.replace(l1=l1), nominal=sc.nominal.replace(l1=l1), moves=moves,
                      reference_limits=limits, **kw)


def with_rope_goal(sc, goal):
    """Every move of the scenario with the rope_length goal."""
    return [Move(at=m.at, goal=m.goal, duration=m.duration, rope_length=goal) for m in sc.moves]


def lift_travel_lower(sc, up, down, t_travel, t_lower):
    """At rest: the rope to `up`; at t_travel the scenario's move; at t_lower the rope to `down`."""
    start, (move,) = sc.reference_start, sc.moves
    hold = [1.0, 1.0]
    return [Move(at=0.0, goal=list(start), duration=hold, rope_length=up),
            Move(at=t_travel, goal=move.goal, duration=move.duration),
            Move(at=t_lower, goal=move.goal, duration=hold, rope_length=down)]


def row(name, r):
    m = r.metrics()
    return {"run": name, "status": r.status_name, "residual_payload_swing_rad": m.residual_payload_swing_rad,
            "payload_position_error_m": m.payload_position_error_m, "settle_time_s": m.settle_time_s,
            "rope_length_error_m": m.rope_length_error_m, "max_force_step_N": max(m.max_force_step_N),
            "hoist_force_peak_N": m.hoist_force_peak_N}


def unscheduled(sc, controller):
    """The run with the controller designed once at the start length (no rope range)."""
    fixed = sc.replace(moves=[m.replace(rope_length=NAN) for m in sc.moves])
    ctrl = make_controller(controller, fixed)
    return SimulationResult(sc, controller, ctrl, _core._simulate(sc.simulation_config(), ctrl, period=sc.T))


def runs(label, sc, controllers=CONTROLLERS, extra_unscheduled=False):
    rows = [row(f"{label} {c}", antisway.simulate(sc, c)) for c in controllers]
    if extra_unscheduled:
        rows += [row(f"{label} {c} unscheduled", unscheduled(sc, c)) for c in ("tde_lqr", "zvd_pd")]
    return rows


def paper_runs(extra):
    sc = antisway.scenario1()
    fixed = sc.replace(plant=sc.plant.replace(l1=1.4), nominal=sc.nominal.replace(l1=1.4))
    rows = runs("paper lowering 0.6->1.4", hoisting(sc, 0.6, with_rope_goal(sc, 1.4), 0.08, 0.1), extra_unscheduled=extra)
    rows += [row(f"paper fixed 1.4 {c}", antisway.simulate(fixed, c)) for c in CONTROLLERS]
    rows += runs("paper lifting 1.4->0.6", hoisting(sc, 1.4, with_rope_goal(sc, 0.6), 0.08, 0.1))
    ltl = hoisting(sc, 1.0, lift_travel_lower(sc, 0.5, 1.5, 8.0, 40.0), 0.08, 0.1, duration=80.0)
    rows += runs("paper lift-travel-lower 1.0->0.5->1.5", ltl)
    return rows


def industrial(sc, max_rope):
    """The scenario on the industrial chain with a hoist of rope range [1, max_rope] m and the
    crane-sized industrial speed-commanded hoist drive."""
    sc = sc.replace(**sensing_chain("industrial", crane=sc.plant))
    params = HoistParams(min_rope_length=1.0, max_rope_length=max_rope)
    return sc, SimulationHoist(params=params, drive=crane_drive_preset("industrial_speed", sc.plant, params))


def industrial_runs(extra):
    base, hoist = industrial(crane_scenario("overhead_10t"), 12.0)
    rows = runs("overhead_10t lowering 2->6", hoisting(base, 2.0, with_rope_goal(base, 6.0), 0.2, 0.1, hoist),
                extra_unscheduled=extra)
    ltl = hoisting(base, 4.0, lift_travel_lower(base, 2.0, 8.0, 12.0, 40.0), 0.2, 0.1, hoist, duration=115.0)
    rows += runs("overhead_10t lift-travel-lower 4->2->8", ltl)
    bridge, hoist = industrial(scenario_of("bridge_20t"), 40.0)
    rows += runs("bridge_20t lowering 15->30", hoisting(bridge, 15.0, with_rope_goal(bridge, 30.0), 0.3, 0.1, hoist,
                                                         duration=120.0))
    return rows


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
    ap.add_argument("--unscheduled", action="store_true", help="add the controllers designed at the start length")
    ap.add_argument("--json")
    args = ap.parse_args(argv)
    rows = paper_runs(args.unscheduled) + industrial_runs(args.unscheduled)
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
