"""Sweep of the TDE-LQR payload weights (the table of docs/controllers.md, "TDE-LQR").

Run: .venv/bin/python examples/tde_lqr_weight_sweep.py
"""

import numpy as np

from antisway import _core

Q0 = np.array([0.0, 0.0, 0.052, 0.052, 0.052, 0.052])
SWEEP = [
    (400, 40, 200, 20, 20, 2),
    (400, 40, 200, 200, 20, 20),
    (400, 40, 200, 500, 20, 50),
    (400, 40, 200, 2000, 20, 200),
]


def run(plant, disturbance, controller):
    out = _core._simulate(plant, Q0, np.zeros(6), 50.0, 0.002, 4, disturbance, controller)
    a, n = out["arrays"], out["samples"]
    t, q, force = a["t"][:n], a["q"][:n], a["force"][:n]
    late = t > 40.0
    last5 = t > t[-1] - 5.0
    return {
        "status": str(out["status"]).split(".")[-1],
        "swing_after_40s": float(np.abs(q[late, 2:6]).max()) if late.any() else float("nan"),
        "residual_payload": float(np.abs(q[last5, 4:6]).max()),
        "peak_force": np.abs(force).max(axis=0),
        "tv_per_s": np.abs(np.diff(force, axis=0)).sum(axis=0) / max(t[-1], 1e-9),
    }


def main():
    s1 = (_core.CraneParams(), _core.Disturbance.paper_harmonic())
    s2 = (_core.CraneParams(m2=6.0, l1=1.2), _core.Disturbance.white_noise([8, 8, 0.4, 0.4, 0.4, 0.4], 2026, 0.002))
    print("Q                              | S2 resid payload | S2 peak F (x, y) | S2 TV/s (x, y) | S1 swing t>40 s | S1 status")
    for q in SWEEP:
        ctl = _core.TdeLqr(_core.TdeLqrConfig(Q=list(q)))
        r1, r2 = run(*s1, ctl), run(*s2, ctl)
        print(f"{str(q):30s} | {r2['residual_payload']:.4f} rad       | {r2['peak_force'][0]:6.1f}, {r2['peak_force'][1]:6.1f} |"
              f" {r2['tv_per_s'][0]:5.0f}, {r2['tv_per_s'][1]:5.0f} | {r1['swing_after_40s']:.5f} rad     | {r1['status']}")
    asmc = _core.AsmcTde()
    r1, r2 = run(*s1, asmc), run(*s2, asmc)
    print(f"{'ASMC-TDE (Table 1)':30s} | {r2['residual_payload']:.4f} rad       | {r2['peak_force'][0]:6.1f}, {r2['peak_force'][1]:6.1f} |"
          f" {r2['tv_per_s'][0]:5.0f}, {r2['tv_per_s'][1]:5.0f} | {r1['swing_after_40s']:.5f} rad     | {r1['status']}")


if __name__ == "__main__":
    main()
