#!/usr/bin/env python3
"""The shortest stop within the reference's limits that leaves a given swing: a bound on what any
stop reference can do by itself (docs/operator.md, "The stop from full speed").

A trolley at speed v brakes to rest with its acceleration within +-A and its jerk within +-J,
never reversing (the travel is then the distance to where it rests). The payload's slow swing
mode (frequency w of the double pendulum under an imposed trolley motion, undamped) is left
swinging at (w / g) |integral a(t) exp(i w t) dt| rad. A linear programme over the trolley's
acceleration on a 20 ms grid finds the shortest such stop whose swing is at most eps; the ratio
to the braking distance at the limits, v (v / A + A / J) / 2, is printed (the grid costs about
1 % of the distance: the unconstrained stop comes out at 0.99).

The second table drops "never reversing": the trolley brakes and may then move back, at rest at
the end of the target's 10 s window with the swing left at most eps; the programme minimises the
largest position reached. That is a bound on any trolley motion within the limits, a feedback
law's included (the plant's slow mode is linear in the trolley's acceleration).

    python benchmarks/stop_bound.py
"""
from __future__ import annotations

import math

import numpy as np
from scipy.optimize import linprog

G = 9.81
# name: (M1, m1, m2, l1, l2, v_max, A, J); the cranes after the first are named by no preset.
CRANES = {
    "overhead_10t": (2000.0, 200.0, 5000.0, 8.0, 1.0, 1.0, 0.3, 0.5),
    "crane_3t": (500.0, 50.0, 1500.0, 4.0, 0.5, 0.5, 0.2, 0.4),
    "crane_20t": (5000.0, 600.0, 12000.0, 14.0, 1.5, 0.8, 0.25, 0.6),
    # operator_targets.py's two cranes for checking a rule (a short rope under a heavy hook; a long
    # rope, slow period 9.2 s, with the payload far under the hook)
    "crane_5t": (900.0, 300.0, 5000.0, 5.0, 1.0, 0.6, 0.3, 0.6),
    "crane_8t": (2500.0, 150.0, 8000.0, 18.0, 3.0, 0.7, 0.2, 0.4),
}


def slow_mode(m1: float, m2: float, l1: float, l2: float) -> float:
    a = (m1 + m2) * (l1 + l2)
    disc = math.sqrt(a * a - 4.0 * m1 * (m1 + m2) * l1 * l2)
    return math.sqrt(G * (a - disc) / (2.0 * m1 * l1 * l2))


def braking_distance(v: float, A: float, J: float) -> float:
    return 0.5 * v * (v / A + A / J) if v >= A * A / J else v * math.sqrt(v / J)


def shortest_stop(v: float, A: float, J: float, w: float, eps: float, horizon: float = 20.0, dt: float = 0.02) -> float:
    n = int(horizon / dt)
    t = (np.arange(n) + 0.5) * dt
    integ = np.tril(np.ones((n, n))) * dt  # speed_k = v + (integ a)_k
    cost = np.ones(n) @ integ * dt  # distance = n v dt + cost . a
    diff = (np.eye(n) - np.eye(n, k=-1)) / dt
    rows, bounds = [-integ, diff, -diff], [np.full(n, v), np.full(n, J), np.full(n, J)]
    for phase in np.linspace(0.0, math.pi, 16, endpoint=False):  # |phasor| <= eps on 16 directions
        row = np.cos(w * t + phase) * dt * w / G
        rows += [row[None, :], -row[None, :]]
        bounds += [[eps], [eps]]
    eq = np.vstack([np.ones(n) * dt, np.eye(n)[-1]])
    r = linprog(cost, A_ub=np.vstack(rows), b_ub=np.concatenate(bounds), A_eq=eq, b_eq=[-v, 0.0],
                bounds=[(-A, A)] * n, method="highs")
    return r.fun + v * n * dt if r.success else math.nan


def least_excursion(v: float, A: float, J: float, w: float, eps: float, horizon: float = 10.0,
                    dt: float = 0.02) -> float:
    """The smallest largest position of a stop that may reverse, at rest with swing <= eps at `horizon`."""
    n = int(horizon / dt)
    t = (np.arange(n) + 0.5) * dt
    speed = np.tril(np.ones((n, n))) * dt  # speed_k = v + (speed a)_k
    pos = np.tril(np.ones((n, n))) * dt @ speed  # pos_k = v t_k + (pos a)_k
    t_end = (np.arange(n) + 1) * dt
    diff = (np.eye(n) - np.eye(n, k=-1)) / dt
    zero = np.zeros((n, 1))
    rows = [np.hstack([pos, -np.ones((n, 1))]), np.hstack([diff, zero]), np.hstack([-diff, zero])]
    bounds = [-v * t_end, np.full(n, J), np.full(n, J)]
    for phase in np.linspace(0.0, math.pi, 16, endpoint=False):
        row = np.append(np.cos(w * t + phase) * dt * w / G, 0.0)
        rows += [row[None, :], -row[None, :]]
        bounds += [[eps], [eps]]
    eq = np.vstack([np.append(np.ones(n) * dt, 0.0), np.append(np.eye(n)[-1], 0.0)])
    cost = np.append(np.zeros(n), 1.0)  # the last variable is the largest position
    r = linprog(cost, A_ub=np.vstack(rows), b_ub=np.concatenate(bounds), A_eq=eq, b_eq=[-v, 0.0],
                bounds=[(-A, A)] * n + [(None, None)], method="highs")
    return r.fun if r.success else math.nan


def main() -> None:
    for name, (M1, m1, m2, l1, l2, vmax, A, J) in CRANES.items():
        w = slow_mode(m1, m2, l1, l2)
        for v in (vmax, 0.6 * vmax):
            d = braking_distance(v, A, J)
            ratios = [shortest_stop(v, A, J, w, eps) / d for eps in (1.0, 0.0, 5e-3, 0.02)]
            print(f"{name:13s} v = {v:.2f} m/s  w = {w:.3f} rad/s  braking distance {d:.3f} m  shortest stop / it: "
                  f"any swing {ratios[0]:.3f}, no swing {ratios[1]:.3f}, swing <= 5e-3 rad {ratios[2]:.3f}, "
                  f"<= 0.02 rad {ratios[3]:.3f}")
    print("may reverse, at rest with the swing <= 5e-3 rad 10 s after the stop: largest position / braking distance")
    for name, (M1, m1, m2, l1, l2, vmax, A, J) in CRANES.items():
        w = slow_mode(m1, m2, l1, l2)
        for v in (vmax, 0.6 * vmax):
            ratio = least_excursion(v, A, J, w, 5e-3) / braking_distance(v, A, J)
            print(f"{name:13s} v = {v:.2f} m/s  {ratio:.3f}")


if __name__ == "__main__":
    main()
