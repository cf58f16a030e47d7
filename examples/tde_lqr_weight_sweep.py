"""Sweep of the TDE-LQR payload weights (the table of docs/controllers.md, "TDE-LQR").

Run: .venv/bin/python examples/tde_lqr_weight_sweep.py
"""

import numpy as np

import antisway

SWEEP = [
    (400, 40, 200, 20, 20, 2),
    (400, 40, 200, 200, 20, 20),
    (400, 40, 200, 500, 20, 50),
    (400, 40, 200, 2000, 20, 200),
]


def summary(result):
    t, q, force = result.time, result.q, result.force
    late = t > 40.0
    last5 = t > t[-1] - 5.0
    return {
        "status": result.status.name,
        "swing_after_40s": float(np.abs(q[late, 2:6]).max()) if late.any() else float("nan"),
        "residual_payload": float(np.abs(q[last5, 4:6]).max()),
        "peak_force": np.abs(force).max(axis=0),
        "tv_per_s": np.abs(np.diff(force, axis=0)).sum(axis=0) / max(t[-1], 1e-9),
    }


def row(label, r1, r2):
    print(f"{label:30s} | {r2['residual_payload']:.4f} rad       | {r2['peak_force'][0]:6.1f}, {r2['peak_force'][1]:6.1f} |"
          f" {r2['tv_per_s'][0]:5.0f}, {r2['tv_per_s'][1]:5.0f} | {r1['swing_after_40s']:.5f} rad     | {r1['status']}")


def main():
    s1, s2 = antisway.scenario1(), antisway.scenario2()
    print("Q                              | S2 resid payload | S2 peak F (x, y) | S2 TV/s (x, y) | S1 swing t>40 s | S1 status")
    for q in SWEEP:
        gains = {"tde_lqr": {"Q": list(q)}}
        r1 = summary(antisway.simulate(s1.replace(gains=gains), "tde_lqr"))
        r2 = summary(antisway.simulate(s2.replace(gains=gains), "tde_lqr"))
        row(str(q), r1, r2)
    row("ASMC-TDE (Table 1)", summary(antisway.simulate(s1, "asmc_tde")), summary(antisway.simulate(s2, "asmc_tde")))


if __name__ == "__main__":
    main()
