#!/usr/bin/env python3
"""The targets of docs/cranes.md measured: every controller, with the gains designed from the
crane (none in the scenario), on a crane preset's standard move.

Per run, as the library measures them (SimulationResult.metrics, the fields of metrics.json):
the status (completed; completed_with_faults when samples held the last valid force; faulted
when the controller's fault latched; diverged), the residual payload swing (largest |th3|,
|th4| over the last 5 s), payload_position_error_m (largest horizontal distance of the payload
from the goal over the last 5 s) and settle_time_s (from the reference's arrival at the goal
until the payload stays within 0.05 m of it; nan if it never does).

    python benchmarks/crane_targets.py [--cranes overhead_10t gantry_40t | --unnamed]
                                       [--chains ideal industrial industrial_lab_drive industrial_speed]
                                       [--controllers ...] [--markdown] [--lab-gains]
    python benchmarks/crane_targets.py --paper [--markdown]

``--cranes`` also takes cranes no preset names (``UNNAMED``: a 20 t bridge crane with
l1 = 15 m, a 3 t crane with l1 = 4 m; ``NOBODY_NAMED``). ``--unnamed`` runs the eight cranes of
``NOBODY_NAMED`` (a 2 t workshop crane, a 16 t bridge crane, a 25 t gantry with 25 m ropes, a heavy
and an almost empty hook, a short and a long l2, a slow crane with 30 m ropes), each on its standard
move derived as the presets derive theirs (:func:`standard_move`). The last column names each of
the issue's targets a run of a non-ideal chain misses; the count and the list end the output. ``--paper``: the paper's Scenarios 1 and 2 (Table 1's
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


def _unnamed_crane(M1, M2, m1, m2, l1, l2, friction=(0.01, 0.01)):
    p = antisway.CraneParams(M1=M1, M2=M2, m1=m1, m2=m2, l1=l1, l2=l2)
    return antisway._core.with_scaled_losses(p, *friction)  # travel resistance, Table 1's losses per kg


#: Cranes no preset names (the rules are not fitted to the presets): plant, goal, v, a, j, duration.
UNNAMED = {
    "bridge_20t": (_unnamed_crane(3000.0, 12000.0, 300.0, 10000.0, 15.0, 1.2), (20.0, 10.0), 1.0, 0.3, 0.5, 90.0),
    "crane_3t": (_unnamed_crane(500.0, 2000.0, 50.0, 1500.0, 4.0, 0.5), (6.0, 3.0), 0.5, 0.2, 0.4, 50.0),
}

#: The acceleration time v / a and the acceleration ramp a / j of the presets' drives (docs/cranes.md).
ACCELERATION_TIME_S, RAMP_TIME_S = 10.0 / 3.0, 0.6
#: The standard move's travel per axis at full speed: overhead_10t's 10 m x 5 m at 1 m/s.
TRAVEL_TIME_S = (10.0, 5.0)
#: Time simulated after the reference arrives: the residual window and the settling, at least
#: four slow swing periods (overhead_10t: 41 s after its 18.75 s arrival).
AFTER_ARRIVAL_S, AFTER_ARRIVAL_PERIODS = 30.0, 4.0

#: Cranes nobody named, spanning the presets' range and beyond (docs/cranes.md, "Cranes nobody
#: named"): M1, M2 (trolley + bridge or gantry), m1, m2, l1, l2, the travel resistance per axis and
#: the top speeds per axis [m/s]. Their standard moves are derived by :func:`standard_move`.
NOBODY_NAMED = {
    "workshop_2t": (300.0, 1800.0, 30.0, 1000.0, 3.0, 0.5, (0.01, 0.01), (20.0 / 60, 40.0 / 60)),
    "bridge_16t": (3500.0, 14000.0, 300.0, 8000.0, 12.0, 1.2, (0.01, 0.01), (40.0 / 60, 80.0 / 60)),
    "gantry_25t": (10000.0, 80000.0, 1500.0, 12500.0, 25.0, 1.5, (0.01, 0.01), (40.0 / 60, 40.0 / 60)),
    "heavy_hook": (2000.0, 8000.0, 1000.0, 5000.0, 8.0, 1.0, (0.01, 0.01), (1.0, 1.0)),
    "empty_hook": (2000.0, 8000.0, 200.0, 200.0, 8.0, 1.0, (0.01, 0.01), (1.0, 1.0)),
    "short_l2": (2000.0, 8000.0, 200.0, 5000.0, 8.0, 0.3, (0.01, 0.01), (1.0, 1.0)),
    "long_l2": (2000.0, 8000.0, 200.0, 5000.0, 8.0, 3.0, (0.01, 0.01), (1.0, 1.0)),
    "slow_30m": (8000.0, 40000.0, 800.0, 10000.0, 30.0, 2.0, (0.01, 0.01), (10.0 / 60, 20.0 / 60)),
}


def _rest_scenario(name, plant, goal, v, a, j, duration):
    common = dict(name=name, plant=plant, nominal=plant,
                  moves=(antisway.Move(at=0.0, goal=list(goal), duration=[math.nan, math.nan]),),
                  disturbance=antisway.Disturbance.none(), duration=duration,
                  reference_limits=antisway.ReferenceLimits(max_velocity=list(v), max_acceleration=list(a),
                                                            max_jerk=list(j)))
    return antisway.Scenario(reference_start=np.zeros(2), **common)


def standard_move(name: str, plant, v):
    """The standard experiment of a crane nobody named, derived as the presets derive theirs: the
    top speeds ``v`` per axis, the acceleration ``v / 3.33 s`` and the jerk ``a / 0.6 s``
    (gantry_40t's rule from overhead_10t's drive), the goal 10 s x 5 s of travel at full speed
    (overhead_10t's 10 m x 5 m at 1 m/s), from rest; the duration the reference's arrival plus
    the larger of 30 s and four slow swing periods, rounded up to 10 s."""
    v = np.asarray(v, dtype=float)
    a = v / ACCELERATION_TIME_S
    j = a / RAMP_TIME_S
    goal = v * np.asarray(TRAVEL_TIME_S)
    sc = _rest_scenario(name, plant, goal, v, a, j, 1.0)
    slow = 2 * math.pi / float(antisway._core.swing_modes(plant)[0, 0, 0])
    after = max(AFTER_ARRIVAL_S, AFTER_ARRIVAL_PERIODS * slow)
    return sc.replace(duration=10.0 * math.ceil((sc.arrival_time + after) / 10.0))


def scenario_of(crane: str):
    """A preset's standard experiment, or that of a crane no preset names (UNNAMED, NOBODY_NAMED)."""
    if crane in NOBODY_NAMED:
        M1, M2, m1, m2, l1, l2, friction, v = NOBODY_NAMED[crane]
        return standard_move(crane, _unnamed_crane(M1, M2, m1, m2, l1, l2, friction), v)
    if crane not in UNNAMED:
        return crane_scenario(crane)
    plant, goal, v, a, j, duration = UNNAMED[crane]
    return _rest_scenario(crane, plant, goal, [v, v], [a, a], [j, j], duration)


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


def target_misses(controller: str, m: Dict[str, object]) -> List[str]:
    """The issue's targets a run of the industrial chain misses (docs/cranes.md): every controller
    completes; TDE-LQR's payload error < 0.01 m, residual swing < 1e-3 rad, settle <= 5 s in the
    0.05 m band; zvd_pd's residual swing < 2e-3 rad."""
    if str(m["status"]).startswith("n/a"):
        return []
    if m["status"] != "completed":
        return [f"status {m['status']}"]
    out = []
    if controller == "tde_lqr":
        checks = (("payload error", m["error"], 0.01, "m"), ("residual swing", m["swing"], 1e-3, "rad"))
        out += [f"{what} {value:.3g} {unit} >= {limit:g}" for what, value, limit, unit in checks if not value < limit]
        if not m["settle"] <= 5.0:
            out.append(f"settle {m['settle']:.2f} s > 5")
    if controller == "zvd_pd" and not m["swing"] < 2e-3:
        out.append(f"residual swing {m['swing']:.3g} rad >= 0.002")
    return out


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
                    help="crane presets, or cranes no preset names: " + ", ".join([*UNNAMED, *NOBODY_NAMED]))
    ap.add_argument("--unnamed", action="store_true",
                    help="the cranes nobody named (" + ", ".join(NOBODY_NAMED) + ") instead of --cranes")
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
                 "settle time [s] | peak force x / y [kN] | targets |", "|---|---|---|---|---|---|---|---|---|"]
    misses: List[str] = []
    for crane in (list(NOBODY_NAMED) if args.unnamed else args.cranes):
        base = scenario_of(crane)
        if args.lab_gains:
            base = base.replace(gains=DEFAULT_GAINS)
        for ch in args.chains:
            sc = chain(base, ch)
            for c in args.controllers:
                m = measure(sc, c)
                f = m["peak_force"] / 1e3
                missed = target_misses(c, m) if ch != "ideal" else []
                verdict = "n/a" if m["status"].startswith("n/a") else ("; ".join(missed) or "met")
                misses += [f"{crane} {ch} {c}: {x}" for x in missed]
                if args.markdown:
                    rows.append(f"| {crane} | {ch} | {c} | {m['status']} | {m['swing']:.2e} | {m['error']:.3g} | "
                                f"{m['settle']:.2f} | {f[0]:.1f} / {f[1]:.1f} | {verdict} |")
                else:
                    print(f"{crane:<13} {ch:<10} {c:<14} {m['status']:<12} swing {m['swing']:9.2e} rad  "
                          f"error {m['error']:9.3g} m  settle {m['settle']:6.2f} s  "
                          f"peak force {f[0]:8.1f} / {f[1]:8.1f} kN  (t_end {m['t_end']:.1f})  {verdict}", flush=True)
    if args.markdown:
        print("\n".join(rows))
    print(f"\n{len(misses)} targets missed" + "".join(f"\n- {x}" for x in misses))


if __name__ == "__main__":
    main()
