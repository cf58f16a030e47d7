"""The envelope targets of the operator issue, measured through the simulator.

* The crossing: overhead_10t (industrial sensors and drive, Kalman estimator, the
  industrial_speed hoist drive, every gain designed from the crane), the rope at 6 m at the start,
  a 10 m x 0 m move, a zone over x 4-6 m and all of y with z_top = -3.0, the hoist able to shorten
  the rope to 1 m: zone intrusions (hook or payload inside the zone, the true plant with its
  swing), envelope violations, the trolley's and the payload's distance from the goal.
  Also zones and cranes the issue does not name (a diagonal move over a zone off the axis; a
  3 t workshop crane no preset names).
* 100 random moves (random goals, rope lengths and times, many given while the previous travel
  runs) in an envelope with two zones, sensor noise on: every move the planner would refuse is
  redrawn (the scenario refuses it when it is built), then one run counts intrusions and
  violations. With ``--jogs N``, N operator jogs (a random speed of up to 1 m/s per axis for 2-10
  s, then the joystick released) are given between the moves, at random times: the envelope's
  guard must stop each short of a zone or a limit, and the next move plans from wherever the jog
  left the trolley (one the planner then refuses is counted in ``commands_ignored``).

    PYTHONPATH=python python benchmarks/envelope_targets.py [--moves 100] [--jogs 0] [--seed 29] [--json FILE]
        [--figure PNG] [--crossings-only] [--random-only] [--controllers tde_lqr,zvd_pd,sway_filter]
"""

from __future__ import annotations

import argparse
import json
import math
import time

import numpy as np

import antisway
from antisway import Move
from antisway._core import ConfigError, CraneParams, EnvelopeConfig, EnvelopeZone, OperatorCommand, OperatorConfig
from antisway.hoist import HoistParams, SimulationHoist, crane_drive_preset
from antisway.metrics import envelope_metrics
from antisway.presets import crane_scenario
from antisway.sensing import sensing_chain

# The sway filter's own output is guarded by the envelope (docs/operator.md, "The sway filter and
# the envelope").
CONTROLLERS = ("tde_lqr", "zvd_pd", "sway_filter")


def industrial(sc, l1, moves, envelope, duration, v_hoist=0.2, a_hoist=0.1):
    """The scenario at rope length l1 (plant and nominal), with the industrial chain, a hoist from
    1 m to 12 m on the industrial_speed drive, the moves and the envelope."""
    plant = sc.plant.replace(l1=l1)
    sc = sc.replace(plant=plant, nominal=sc.nominal.replace(l1=l1), moves=moves, duration=duration,
                    reference_limits=sc.reference_limits.replace(max_hoist_velocity=v_hoist,
                                                                  max_hoist_acceleration=a_hoist))
    sc = sc.replace(**sensing_chain("industrial", crane=plant))
    params = HoistParams(min_rope_length=1.0, max_rope_length=12.0)
    hoist = SimulationHoist(enabled=True, params=params, drive=crane_drive_preset("industrial_speed", plant, params))
    return sc.replace(hoist=hoist, envelope=envelope)


def zone(x, y, z_top):
    return EnvelopeZone(x=list(x), y=list(y), z_top=z_top)


def row(name, controller, r, goal):
    m = envelope_metrics(r)
    payload = r.payload_goal_distance()
    return {"run": name, "controller": controller, "status": r.status_name,
            "zone_intrusions": m.zone_intrusions, "envelope_violations": m.envelope_violations,
            "payload_outside_travel": m.payload_outside_travel, "min_zone_clearance_m": m.min_zone_clearance_m,
            "min_rope_m": float(np.min(r.rope_length)),
            "trolley_goal_error_m": float(math.hypot(r.q[-1, 0] - goal[0], r.q[-1, 1] - goal[1])),
            "payload_goal_error_m": float(payload[-1]),
            "residual_payload_swing_rad": r.metrics().residual_payload_swing_rad}


def crossing_cases():
    base = crane_scenario("overhead_10t")
    wide = [-100.0, 100.0]
    env = EnvelopeConfig(x=[-2.0, 14.0], y=[-3.0, 9.0], rope_length=[1.0, 12.0],
                         zones=[zone([4.0, 6.0], wide, -3.0)])
    yield ("overhead_10t issue crossing", industrial(base, 6.0, [Move(at=0.0, goal=[10.0, 0.0])], env, 160.0),
           (10.0, 0.0))
    env2 = EnvelopeConfig(x=[-2.0, 14.0], y=[-3.0, 9.0], rope_length=[1.0, 12.0],
                          zones=[zone([5.0, 7.0], [1.0, 5.0], -4.5)])
    yield ("overhead_10t diagonal over an off-axis zone", industrial(base, 8.0, [Move(at=0.0, goal=[12.0, 6.0])], env2,
                                                                     160.0), (12.0, 6.0))
    workshop = CraneParams(M1=900.0, M2=4000.0, m1=60.0, m2=3000.0, l1=9.0, l2=0.6)
    sc = base.replace(plant=workshop, nominal=workshop)
    env3 = EnvelopeConfig(x=[-1.0, 9.0], y=[-3.0, 3.0], rope_length=[1.0, 12.0],
                          zones=[zone([2.5, 3.5], wide, -2.5), zone([5.0, 6.0], wide, -4.0)])
    yield ("workshop 3 t, two zones", industrial(sc, 9.0, [Move(at=0.0, goal=[8.0, 0.0])], env3, 200.0), (8.0, 0.0))


def random_moves(sc, n, rng):
    """n moves the envelope accepts: each new one drawn until the scenario takes it."""
    env = sc.simulation_config().envelope
    moves, t = [], 0.0
    redrawn = 0
    for _ in range(n):
        for _attempt in range(40):
            t_next = t + float(rng.uniform(3.0, 45.0))
            goal = [float(rng.uniform(env.x[0], env.x[1])), float(rng.uniform(env.y[0], env.y[1]))]
            rope = float(rng.uniform(2.0, 9.0)) if rng.uniform() < 0.5 else math.nan
            cand = moves + [Move(at=t_next, goal=goal, rope_length=rope)]
            try:
                sc.replace(moves=cand, duration=t_next + 60.0)
            except (ConfigError, ValueError):
                redrawn += 1
                continue
            moves, t = cand, t_next
            break
    return sc.replace(moves=moves, duration=t + 90.0), redrawn


def random_jogs(sc, n, rng):
    """n jogs at random times within the run, each released 2-10 s later (a zero speed)."""
    commands = []
    for t in np.sort(rng.uniform(5.0, sc.duration - 60.0, n)):
        speed = [float(v) for v in rng.uniform(-1.0, 1.0, 2)]
        commands.append(OperatorCommand(at=float(t), velocity=speed))
        commands.append(OperatorCommand(at=float(t + rng.uniform(2.0, 10.0)), velocity=[0.0, 0.0]))
    commands.sort(key=lambda c: c.at)
    return sc.replace(operator=OperatorConfig(commands=commands))


def random_case(n_moves, seed, n_jogs=0):
    base = crane_scenario("overhead_10t")
    wide = [-100.0, 100.0]
    env = EnvelopeConfig(x=[-2.0, 22.0], y=[-2.0, 12.0], rope_length=[1.5, 11.0],
                         zones=[zone([5.0, 8.0], wide, -4.0), zone([13.0, 16.0], [2.0, 9.0], -6.0)])
    sc = industrial(base, 6.0, [], env, 100.0).replace(seed=seed)
    rng = np.random.default_rng(seed)
    sc, redrawn = random_moves(sc, n_moves, rng)
    return (random_jogs(sc, n_jogs, rng) if n_jogs else sc), redrawn


def random_rows(n_moves, seed, n_jogs=0, controllers=CONTROLLERS):
    t0 = time.perf_counter()
    sc, redrawn = random_case(n_moves, seed, n_jogs)
    print(f"random moves: {len(sc.moves)} accepted, {redrawn} redrawn, {n_jogs} jogs, {sc.duration:.0f} s "
          f"(built in {time.perf_counter() - t0:.1f} s)")
    rows = []
    for c in controllers:
        r = antisway.simulate(sc, c)
        rows.append(row(f"{len(sc.moves)} random moves, {n_jogs} jogs, two zones, seed {seed}", c, r, sc.moves[-1].goal))
        rows[-1]["commands_ignored"] = int(r.summary.commands_ignored)
    return rows


def fmt(v):
    if isinstance(v, str):
        return v
    if isinstance(v, int):
        return str(v)
    return "nan" if math.isnan(v) else f"{v:.3g}"


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--moves", type=int, default=100)
    ap.add_argument("--jogs", type=int, default=0)
    ap.add_argument("--seed", type=int, default=29)
    ap.add_argument("--json")
    ap.add_argument("--figure")
    ap.add_argument("--crossings-only", action="store_true")
    ap.add_argument("--random-only", action="store_true")
    ap.add_argument("--controllers", default=",".join(CONTROLLERS), help="comma-separated controller names")
    args = ap.parse_args(argv)
    controllers = tuple(args.controllers.split(","))
    rows, issue_runs = [], {}
    for name, sc, goal in ([] if args.random_only else crossing_cases()):
        for c in controllers:
            r = antisway.simulate(sc, c)
            rows.append(row(name, c, r, goal))
            if name.endswith("issue crossing"):
                issue_runs[c] = r
    if not args.crossings_only:
        rows += random_rows(args.moves, args.seed, args.jogs, controllers)
    keys = list(dict.fromkeys(k for r in rows for k in r))
    print(" | ".join(keys))
    for r in rows:
        print(" | ".join(fmt(r.get(k, "")) for k in keys))
    if args.json:
        with open(args.json, "w") as fh:
            json.dump(rows, fh, indent=1)
    if args.figure:
        from antisway.plotting import save_figure
        from antisway.plotting_envelope import plot_envelope_path

        save_figure(plot_envelope_path(issue_runs), args.figure)
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
