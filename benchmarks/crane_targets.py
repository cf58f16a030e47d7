#!/usr/bin/env python3
"""The targets of docs/cranes.md measured: every controller, with the gains designed from the
crane (none in the scenario), on a crane preset's standard move.

Per run, as the library measures them (SimulationResult.metrics, the fields of metrics.json):
the status (completed; completed_with_faults when samples held the last valid force; faulted
when the controller's fault latched; diverged), the residual payload swing (largest |th3|,
|th4| over the last 5 s), payload_position_error_m (largest horizontal distance of the payload
from the goal over the last 5 s) and settle_time_s (from the reference's arrival at the goal
until the payload stays within 0.05 m of it; nan if it never does).

    python benchmarks/crane_targets.py [--cranes overhead_10t gantry_40t]
                                       [--chains ideal industrial industrial_lab_drive]
                                       [--controllers ...] [--markdown] [--lab-gains]
"""
from __future__ import annotations

import argparse
import math
from typing import Dict, List

import numpy as np

import antisway
from antisway import actuator_preset, sensing_chain
from antisway.presets import crane_scenario
from antisway.scenario import DEFAULT_GAINS

CONTROLLERS = ["asmc_tde", "smc_sac_model", "smc_sac_plain", "tde_lqr", "zv_pd", "zvd_pd", "ei_pd", "zvd_asmc_tde"]
WINDOW_S = 5.0
BAND_M = 0.05


def chain(scenario, name: str):
    """The scenario with the ideal chain (exact state), the industrial one (industrial sensors,
    the industrial drive sized for the crane, the Kalman estimator with its designed noise
    densities), ``industrial_lab_drive``: the same with the drive preset's lab absolutes, or
    ``industrial_speed``: the industrial chain with the speed-commanded drive."""
    if name == "ideal":
        return scenario
    if name == "industrial_speed":
        return scenario.replace(**sensing_chain("industrial", "industrial_speed", crane=scenario.plant))
    sc = scenario.replace(**sensing_chain("industrial", crane=scenario.plant))
    if name == "industrial_lab_drive":
        sc = sc.replace(actuator=actuator_preset("industrial"))
    return sc


def measure(scenario, controller: str) -> Dict[str, object]:
    """One run's figures, as the library measures them (SimulationResult.metrics, metrics.json)."""
    try:
        r = antisway.simulate(scenario, controller)
    except antisway.ConfigError:  # a force-only controller on the speed drive
        nan = math.nan
        return {"status": "n/a (commands a force only)", "t_end": nan, "swing": nan, "error": nan, "settle": nan,
                "peak_force": np.array([nan, nan])}
    m = r.metrics(residual_window=WINDOW_S, settle_band=BAND_M)
    status = r.status_name
    if r.faulty_samples:
        status += f" ({r.faulty_samples} faulty samples)"
    measured = r.completed  # a run that stopped early has no residual window
    return {"status": status, "t_end": float(r.t_end),
            "swing": m.residual_payload_swing_rad if measured else math.nan,
            "error": m.payload_position_error_m if measured else math.nan,
            "settle": m.settle_time_s if measured else math.nan,
            "peak_force": np.asarray(m.force_peak_N)}


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--cranes", nargs="+", default=["overhead_10t", "gantry_40t"])
    ap.add_argument("--chains", nargs="+", default=["ideal", "industrial"], choices=["ideal", "industrial", "industrial_lab_drive", "industrial_speed"])
    ap.add_argument("--controllers", nargs="+", default=CONTROLLERS)
    ap.add_argument("--markdown", action="store_true", help="one table in Markdown")
    ap.add_argument("--lab-gains", action="store_true",
                    help="give the scenario the lab's gains (Table 1, the defaults before the design) instead")
    args = ap.parse_args()
    rows: List[str] = []
    if args.markdown:
        rows += ["| crane | chain | controller | status | residual payload swing [rad] | payload error [m] | "
                 "settle time [s] | peak force x / y [kN] |", "|---|---|---|---|---|---|---|---|"]
    for crane in args.cranes:
        base = crane_scenario(crane)
        if args.lab_gains:
            base = base.replace(gains=DEFAULT_GAINS)
        for ch in args.chains:
            sc = chain(base, ch)
            for c in args.controllers:
                m = measure(sc, c)
                f = m["peak_force"] / 1e3
                if args.markdown:
                    rows.append(f"| {crane} | {ch} | {c} | {m['status']} | {m['swing']:.2e} | {m['error']:.3g} | "
                                f"{m['settle']:.2f} | {f[0]:.1f} / {f[1]:.1f} |")
                else:
                    print(f"{crane:<13} {ch:<10} {c:<14} {m['status']:<12} swing {m['swing']:9.2e} rad  "
                          f"error {m['error']:9.3g} m  settle {m['settle']:6.2f} s  "
                          f"peak force {f[0]:8.1f} / {f[1]:8.1f} kN  (t_end {m['t_end']:.1f})", flush=True)
    if args.markdown:
        print("\n".join(rows))


if __name__ == "__main__":
    main()
