#!/usr/bin/env python3
"""The operator targets of docs/operator.md measured through the simulator: operator commands
in the scenario (SimulationConfig.operator), a crane preset or a crane no preset names, the
industrial sensors and drive with the Kalman estimator, the gains designed from the crane (none
given).

* jog: +1 m/s x and +0.5 m/s y from 4 s, the joystick at zero at 12 s, -0.5 m/s x from 20 s to
  26 s (and a second profile with other speeds and times); the largest payload swing
  (|th3|, |th4|) between the stop and the next jog, and the residual after 40 s.
* switch: manual -> automatic -> manual -> automatic during motion (a jog, a move, a jog, the
  move resumed); per switch the largest commanded force step over the 10 ms from the switch
  against the largest over the second before it (a ratio <= 2 is the target).
* stop: a jog at the limit speed (and at 0.6 of it), then an operator stop at that speed; the trolley's largest
  travel after the stop and where it comes to rest (speed below 0.01 m/s), each against the
  reference's controlled stop (the braking distance at the limits, a ratio <= 1.1 is the
  target), and the time until every swing angle stays below
  5e-3 rad (<= 10 s is the target). The same for an emergency stop (the brakes, no target).

    python benchmarks/operator_targets.py [--cranes overhead_10t crane_3t crane_20t] [--controllers tde_lqr zvd_pd]
    python benchmarks/operator_targets.py --cranes gantry_40t crane_5t crane_8t --controllers tde_lqr
"""
from __future__ import annotations

import argparse
import math
from typing import Dict, List, Sequence

import numpy as np

import antisway
from antisway import sensing_chain
from antisway.controllers import CONTROLLER_NAMES as REGISTRY
from antisway.metrics import stop_metrics
from antisway.presets import crane_scenario

DEFAULT_CONTROLLERS = [c for c in ("sway_filter", "zvd_pd", "tde_lqr") if c in REGISTRY]


# Cranes no preset names: (masses and ropes, speed, acceleration, jerk limits).
UNNAMED = {
    "crane_3t": (dict(M1=500.0, M2=2000.0, m1=50.0, m2=1500.0, l1=4.0, l2=0.5), 0.5, 0.2, 0.4),
    "crane_20t": (dict(M1=5000.0, M2=15000.0, m1=600.0, m2=12000.0, l1=14.0, l2=1.5), 0.8, 0.25, 0.6),
    # Two more for checking a rule on cranes it was not made on (not in the default list): a short
    # rope under a heavy hook, and a long rope with the payload far under the hook.
    "crane_5t": (dict(M1=900.0, M2=3000.0, m1=300.0, m2=5000.0, l1=5.0, l2=1.0), 0.6, 0.3, 0.6),
    "crane_8t": (dict(M1=2500.0, M2=7000.0, m1=150.0, m2=8000.0, l1=18.0, l2=3.0), 0.7, 0.2, 0.4),
}


def _unnamed_crane(crane: str):
    p = antisway.CraneParams(**UNNAMED[crane][0])
    return antisway._core.with_scaled_losses(p, 0.01, 0.01)


def base(crane: str):
    """The crane's standard experiment (or a crane no preset names), on the industrial chain."""
    if crane in UNNAMED:
        plant = _unnamed_crane(crane)
        _, v, a, j = UNNAMED[crane]
        limits = antisway.ReferenceLimits(max_velocity=[v, v], max_acceleration=[a, a], max_jerk=[j, j])
        sc = antisway.Scenario(name=crane, plant=plant, nominal=plant, reference_start=np.zeros(2),
                               moves=(), disturbance=antisway.Disturbance.none(), duration=60.0,
                               reference_limits=limits)
    else:
        sc = crane_scenario(crane)
    return sc.replace(**sensing_chain("industrial", crane=sc.plant))


def command(at: float, **kw) -> Dict:
    return dict(at=at, **kw)


def with_commands(sc, commands: Sequence[Dict], moves=(), duration: float = 60.0):
    op = antisway._core.OperatorConfig.from_dict({"commands": list(commands)})
    return sc.replace(operator=op, moves=tuple(moves), duration=duration, reference_start=np.zeros(2),
                      initial=antisway._core.State(q=np.zeros(6)))


def swing(r, t0: float, t1: float, cols=slice(4, 6)) -> float:
    k = (r.time >= t0) & (r.time <= t1)
    return float(np.max(np.abs(r.q[k, cols])))


def jog_row(sc, name: str, profile) -> Dict:
    (v1, t_stop, v2, t_back, t_zero) = profile
    cmds = [command(4.0, velocity=v1), command(t_stop, velocity=[0.0, 0.0]), command(t_back, velocity=v2),
            command(t_zero, velocity=[0.0, 0.0])]
    r = antisway.simulate(with_commands(sc, cmds), name)
    return {"status": r.status_name, "swing_between": swing(r, t_stop, t_back), "residual": swing(r, 40.0, r.time[-1])}


def force_steps(r, switches: Sequence[float]) -> List[float]:
    f = r.force
    step = np.max(np.abs(np.diff(f, axis=0)), axis=1)  # step[k-1] = |F_k - F_{k-1}|
    ratios = []
    for ts in switches:
        k = int(round(ts / r.scenario.T))
        across = np.max(step[k - 1:k + 5])
        before = np.max(step[k - 1 - int(round(1.0 / r.scenario.T)):k - 1])
        ratios.append(float(across / before))
    return ratios


def switch_row(sc, name: str, times) -> Dict:
    t1, t2, t3, t4 = times
    goal = [12.0, 6.0]
    moves = [antisway.Move(at=t2, goal=goal, duration=[math.nan, math.nan])]
    cmds = [command(t1, velocity=[0.6, 0.3]), command(t3, velocity=[-0.4, 0.2]), command(t4, mode="automatic")]
    r = antisway.simulate(with_commands(sc, cmds, moves=moves), name)
    return {"status": r.status_name, "ratios": force_steps(r, times[1:]),
            "goal_error": float(np.max(np.abs(r.q[-1, :2] - goal)))}


def stop_row(sc, name: str, emergency: bool, fraction: float = 1.0) -> Dict:
    speed = [fraction * v for v in sc.reference_limits.max_velocity]
    stop = command(14.0, emergency_stop=True) if emergency else command(14.0, stop=True)
    r = antisway.simulate(with_commands(sc, [command(1.0, velocity=speed), stop], duration=40.0), name)
    m = stop_metrics(r.time, r.q, r.qd, r.reference, r.summary.stop_at)
    ratio = max(m.stop_distance_m[i] / m.reference_stop_distance_m[i] for i in range(2))
    rest = max(m.rest_distance_m[i] / m.reference_stop_distance_m[i] for i in range(2))
    return {"status": r.status_name, "kind": r.summary.stop_kind, "ratio": ratio, "rest": rest, "stop_time": m.stop_time_s,
            "swing_settle": m.swing_settle_s, "swing_after": m.swing_after_stop_rad}


JOGS = {"issue": ([1.0, 0.5], 12.0, [-0.5, 0.0], 20.0, 26.0),
        "other": ([0.7, -0.4], 10.5, [0.0, 0.35], 18.0, 23.5)}
SWITCHES = {"a": (2.0, 8.0, 14.0, 20.0), "b": (3.0, 7.5, 11.2, 16.4)}


def main(argv=None) -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--cranes", nargs="+", default=["overhead_10t", "crane_3t", "crane_20t"])
    ap.add_argument("--controllers", nargs="+", default=DEFAULT_CONTROLLERS)
    a = ap.parse_args(argv)
    for crane in a.cranes:
        sc = base(crane)
        for name in a.controllers:
            for jog, profile in JOGS.items():
                row = jog_row(sc, name, profile)
                print(f"{crane:13s} {name:12s} jog {jog:6s} {row['status']:22s} swing {row['swing_between']:.4f} rad"
                      f"  residual {row['residual']:.2e} rad")
            for label, times in SWITCHES.items():
                row = switch_row(sc, name, times)
                print(f"{crane:13s} {name:12s} switches {label} {row['status']:18s} force step ratios "
                      f"{', '.join(f'{x:.2f}' for x in row['ratios'])}  goal error {row['goal_error']:.4f} m")
            for emergency, fraction in ((False, 1.0), (False, 0.6), (True, 1.0)):
                row = stop_row(sc, name, emergency, fraction)
                print(f"{crane:13s} {name:12s} {row['kind']:15s} at {fraction:.1f} v_max {row['status']:18s} travel/braking "
                      f"{row['ratio']:.3f} (at rest {row['rest']:.3f})  at rest after {row['stop_time']:.2f} s  swing < 5e-3 after "
                      f"{row['swing_settle']:.2f} s  swing 10 s on {row['swing_after']:.2e} rad")


if __name__ == "__main__":
    main()
