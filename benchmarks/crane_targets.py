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
    python benchmarks/crane_targets.py --paper [--markdown]

``--cranes`` also takes cranes no preset names (``UNNAMED``: a 20 t bridge crane with
l1 = 15 m, a 3 t crane with l1 = 4 m). ``--paper``: the paper's Scenarios 1 and 2 (Table 1's
gains) with ASMC-TDE and SMC-SAC on the ideal and on the industrial chain (the industrial sensors
and drive, the Kalman estimator), with the industrial residual swing over the ideal one.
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


def _unnamed_crane(M1, M2, m1, m2, l1, l2):
    p = antisway.CraneParams(M1=M1, M2=M2, m1=m1, m2=m2, l1=l1, l2=l2)
    return antisway._core.with_scaled_losses(p, 0.01, 0.01)  # 1 % travel resistance, Table 1's losses per kg


#: Cranes no preset names (the rules are not fitted to the presets): plant, goal, v, a, j, duration.
UNNAMED = {
    "bridge_20t": (_unnamed_crane(3000.0, 12000.0, 300.0, 10000.0, 15.0, 1.2), (20.0, 10.0), 1.0, 0.3, 0.5, 90.0),
    "crane_3t": (_unnamed_crane(500.0, 2000.0, 50.0, 1500.0, 4.0, 0.5), (6.0, 3.0), 0.5, 0.2, 0.4, 50.0),
}


def scenario_of(crane: str):
    """A preset's standard experiment, or that of a crane no preset names (UNNAMED)."""
    if crane not in UNNAMED:
        return crane_scenario(crane)
    plant, goal, v, a, j, duration = UNNAMED[crane]
    common = dict(name=crane, plant=plant, nominal=plant,
                  moves=(antisway.Move(at=0.0, goal=list(goal), duration=[math.nan, math.nan]),),
                  disturbance=antisway.Disturbance.none(), duration=duration,
                  reference_limits=antisway.ReferenceLimits(max_velocity=[v, v], max_acceleration=[a, a],
                                                            max_jerk=[j, j]))
    try:  # the Scenario whose initial state defaults to rest and whose start is reference_start
        sc = antisway.Scenario(reference_start=np.zeros(2), **common)
    except (TypeError, ValueError):  # the one before: q0, qd0 and start given
        sc = antisway.Scenario(q0=np.zeros(6), qd0=np.zeros(6), start=np.zeros(2), **common)
    return sc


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


def paper_rows(markdown: bool) -> None:
    """Scenarios 1 and 2, ASMC-TDE and SMC-SAC: ideal chain, industrial chain, their ratio."""
    if markdown:
        print("| scenario | controller | ideal swing [rad] | industrial status | industrial swing [rad] | ratio |")
        print("|---|---|---|---|---|---|")
    for name in ("scenario1", "scenario2"):
        sc = antisway.get_scenario(name)
        for c in ("asmc_tde", "smc_sac_model", "smc_sac_plain", "zvd_asmc_tde"):
            ideal = measure(sc, c)
            ind = measure(sc.replace(**sensing_chain("industrial")), c)
            ratio = ind["swing"] / ideal["swing"]
            if markdown:
                print(f"| {name} | {c} | {ideal['swing']:.4f} | {ind['status']} (t_end {ind['t_end']:.2f} s) | "
                      f"{ind['swing']:.4f} | {ratio:.2f} |")
            else:
                print(f"{name:<10} {c:<14} ideal {ideal['swing']:.4f} rad  industrial {ind['status']:<10} "
                      f"{ind['swing']:.4f} rad (t_end {ind['t_end']:.2f} s)  ratio {ratio:.2f}", flush=True)


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--cranes", nargs="+", default=["overhead_10t", "gantry_40t"],
                    help="crane presets, or cranes no preset names: " + ", ".join(UNNAMED))
    ap.add_argument("--chains", nargs="+", default=["ideal", "industrial"], choices=["ideal", "industrial", "industrial_lab_drive", "industrial_speed"])
    ap.add_argument("--controllers", nargs="+", default=CONTROLLERS)
    ap.add_argument("--markdown", action="store_true", help="one table in Markdown")
    ap.add_argument("--lab-gains", action="store_true",
                    help="give the scenario the lab's gains (Table 1, the defaults before the design) instead")
    ap.add_argument("--paper", action="store_true", help="the paper's Scenarios 1 and 2 on the industrial chain")
    args = ap.parse_args()
    if args.paper:
        paper_rows(args.markdown)
        return
    rows: List[str] = []
    if args.markdown:
        rows += ["| crane | chain | controller | status | residual payload swing [rad] | payload error [m] | "
                 "settle time [s] | peak force x / y [kN] |", "|---|---|---|---|---|---|---|---|"]
    for crane in args.cranes:
        base = scenario_of(crane)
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
