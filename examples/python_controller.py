"""Your own controller, written in Python, beside the built-in ones.

A controller is any object with ``update(q, qd, reference, t)`` returning the force
``[Fx, Fy]`` [N]; ``reference`` is this cycle's ``antisway.ReferenceSample`` (``pos``, ``vel``,
``acc`` of the two trolley axes). Optionally ``reset()``, ``name`` and ``period``. It runs in
the same C++ loop as the built-in controllers, called back with the GIL held once per control
period, so it costs a Python call per period; this script measures how much.

Here: a PD trolley loop with reference feed-forward and no anti-sway action at all, compared
with TDE-LQR on Scenario 1 (the C++ version of the same PD is examples/custom_controller/).

Run: .venv/bin/python examples/python_controller.py
"""

import statistics
import time

import numpy as np

import antisway


class TrolleyPd:
    """F = m_ff a_r - kp (x - x_r) - kd (xd - xd_r) per axis, with m_ff the trolley mass guess."""

    name = "trolley_pd"

    def __init__(self, kp: float = 200.0, kd: float = 120.0, mass: float = 25.0) -> None:
        self.kp, self.kd, self.mass = kp, kd, mass

    def update(self, q, qd, reference, t):
        return self.mass * reference.acc - self.kp * (q[:2] - reference.pos) - self.kd * (qd[:2] - reference.vel)


def best_of(fn, repeat: int = 7) -> float:
    """Median wall time of `repeat` calls [s]."""
    times = []
    for _ in range(repeat):
        t0 = time.perf_counter()
        fn()
        times.append(time.perf_counter() - t0)
    return statistics.median(times)


def main() -> None:
    sc = antisway.scenario1()
    runs = {"trolley_pd": antisway.simulate(sc, TrolleyPd()), "tde_lqr": antisway.simulate(sc, "tde_lqr")}
    print(f"Scenario 1, {sc.duration:g} s, T = {sc.T * 1e3:g} ms ({sc.samples} control periods)")
    print(f"{'controller':12s} {'end error [m]':>14s} {'peak payload [rad]':>19s} {'last 5 s payload [rad]':>23s}")
    for name, r in runs.items():
        m = r.metrics()
        end = float(np.hypot(*(r.q[-1, :2] - sc.goal)))
        print(f"{name:12s} {end:14.2e} {m.max_payload_swing_rad:19.4f} {m.residual_payload_swing_rad:23.2e}")
    t_py = best_of(lambda: antisway.simulate(sc, TrolleyPd()))
    t_cpp = best_of(lambda: antisway.simulate(sc, "tde_lqr"))
    per_call = (t_py - t_cpp) / sc.samples * 1e6
    print(f"wall time (median of 7): Python PD {t_py * 1e3:.1f} ms, built-in TDE-LQR {t_cpp * 1e3:.1f} ms: "
          f"{t_py / t_cpp:.1f}x slower, about {per_call:.1f} us more per control period")


if __name__ == "__main__":
    main()
