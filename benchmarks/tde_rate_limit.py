"""The drive rate limit below which a controller fails, with and without the drive's force report.

    python benchmarks/tde_rate_limit.py [--scenario scenario1] [--controller asmc_tde]
                                        [--chain exact|exact_lag|industrial] [--report on|off|both]
                                        [--paper-inertia]
    python benchmarks/tde_rate_limit.py --diagnose
    python benchmarks/tde_rate_limit.py --elements [--scenario scenario2] [--controller asmc_tde] [--seed N]
    python benchmarks/tde_rate_limit.py --seeds 20 [--scenario scenario2] [--controller asmc_tde]
    python benchmarks/tde_rate_limit.py --sweep [--controllers ...] [--scenarios ...] [--chains ...]


``exact``: the exact state and an otherwise ideal drive with only the rate limit (both axes);
``exact_lag``: the exact state on the industrial drive's 20 ms lag with the rate limit swept;
``industrial``: the industrial sensors, the Kalman filter and the industrial drive with its rate
limit replaced. ``--report off`` sets ``SensorConfig.force_measured`` to 0, so the TDE takes the
force it commanded (eq. 11-12 as the paper writes them: the behaviour before the drive reported
its force); ``on`` is the sensor preset's report. A bisection on a log scale between 500 N/s and
1e6 N/s for the smallest rate limit at which the run completes, to 2 % (it assumes one
threshold: a run that completes at R completes above it, which the printed probes let one check;
below a few hundred N/s the drive is too slow to move the crane much and the runs complete
again, hence the lower end).

``--diagnose``: ASMC-TDE (Table 1's gains) on Scenarios 1 and 2 with the exact state on the
industrial drive (20 ms lag, 2,000 N/s), against the drive's parts alone, the industrial chain and
changes of the y axis' surface loop (a wider switching layer, a smaller K, a larger M_const): the
status, the end time and the residual payload swing over the ideal chain's.

``--elements``: each element of the industrial chain alone (the others ideal): the switching
layer the industrial drive's rule gives (on an ideal drive), the drive's lag and its rate limit
(exact state), the Kalman filter on exact sensors, each sensor channel of the industrial preset
with the Kalman filter (on the ideal drive, then on the industrial drive), and the whole chain:
the residual payload swing over the ideal chain's.

``--drives``: ASMC-TDE with the exact state on drives nobody named (lags of 5-40 ms, rate limits
of 1,000-4,000 N/s), Scenarios 1 and 2, with Table 1's M_const and with the TDE loop from the drive.

``--sweep``: every drive of rate limits 500-20,000 N/s x lags 0-60 ms, for each controller
(ASMC-TDE and SMC-SAC model), Scenario 1 and 2, the exact state and the industrial chain: the
residual payload swing over the ideal chain's, or the status and the time the run ended
("refused": the design refuses the drive at configuration time as too weak for the scenario).

``--seeds N``: the industrial chain's residual payload swing over the ideal chain's for the
scenario's own seed and seeds 1..N (the seed draws the white-noise disturbance and the sensors'
noise): the ratio is a random variable, and this prints its draws, mean, spread and extremes.
"""

from __future__ import annotations

import argparse
import math

import numpy as np

import antisway
from antisway.sensing import sensing_chain


def scenario_at(name: str, chain: str, rate: float, report: bool, paper_inertia: bool = False):
    sc = antisway.get_scenario(name)
    if chain in ("exact", "exact_lag"):
        sensors = antisway.SensorConfig()
        lag = sensing_chain("industrial")["actuator"].lag if chain == "exact_lag" else [0.0, 0.0]
        parts = {"sensors": sensors, "actuator": antisway.ActuatorConfig(rate_limit=[rate, rate], lag=lag)}
    else:
        parts = sensing_chain("industrial")
        parts["actuator"] = parts["actuator"].replace(rate_limit=[rate, rate])
        sensors = parts["sensors"]
    if not report:
        sensors = sensors.replace(force_measured=[0.0, 0.0])
    parts["sensors"] = sensors
    sc = sc.replace(**parts)
    if paper_inertia:  # Table 1's M_const, as the design gave it before its rule from the drive
        g = dict(sc.gains)
        g["asmc_tde"] = {**g["asmc_tde"], "M_const": [0.7, 0.7]}
        sc = sc.replace(gains=g)
    return sc


def run(name: str, controller: str, chain: str, rate: float, report: bool, paper_inertia: bool = False):
    r = antisway.simulate(scenario_at(name, chain, rate, report, paper_inertia), controller)
    done = int(r.status) == int(antisway.SimulationStatus.COMPLETED)
    swing = r.metrics().residual_payload_swing_rad if done else math.nan
    return done, swing, float(r.t_end)


def threshold(name: str, controller: str, chain: str, report: bool, lo: float = 500.0, hi: float = 1e6,
              paper_inertia: bool = False):
    ok_hi, _, _ = run(name, controller, chain, hi, report, paper_inertia)
    if not ok_hi:
        return math.inf
    ok_lo, _, _ = run(name, controller, chain, lo, report, paper_inertia)
    if ok_lo:
        return lo
    while hi / lo > 1.02:
        mid = math.sqrt(lo * hi)
        ok, _, t = run(name, controller, chain, mid, report, paper_inertia)
        print(f"    {mid:10.0f} N/s: {'completes' if ok else f'fails at {t:.2f} s'}", flush=True)
        if ok:
            hi = mid
        else:
            lo = mid
    return hi


def _layers(tau_eff: float, K=(5.0, 10.0), Lambda=(1.5, 2.5)):
    """The lag rule's layer Lambda / (1 / (4 tau_eff) - K) per axis (1e9: no switching)."""
    return [lam / (0.25 / tau_eff - k) if 0.25 / tau_eff > k else 1e9 for k, lam in zip(K, Lambda)]


def _diagnose_run(name, parts: dict, gains: dict, controller: str = "asmc_tde"):
    """One run of ``name`` (a scenario name or a Scenario) with ``parts`` and the ASMC-TDE gain
    overrides ``gains``."""
    sc = (antisway.get_scenario(name) if isinstance(name, str) else name).replace(**parts)
    if gains:
        g = dict(sc.gains)
        g["asmc_tde"] = {**g["asmc_tde"], **gains}
        sc = sc.replace(gains=g)
    r = antisway.simulate(sc, controller)
    return r.status_name, float(r.t_end), r.metrics().residual_payload_swing_rad if r.completed else math.nan


def diagnose() -> None:
    drive = sensing_chain("industrial")["actuator"]
    exact = {"sensors": antisway.SensorConfig(), "actuator": drive}
    chains = {
        "exact state, 20 ms + 2,000 N/s": (exact, {}),
        "exact state, 20 ms lag alone": ({"sensors": antisway.SensorConfig(),
                                          "actuator": drive.replace(rate_limit=[math.inf, math.inf])}, {}),
        "exact state, 2,000 N/s alone": ({"sensors": antisway.SensorConfig(), "actuator": drive.replace(lag=[0.0, 0.0])}, {}),
        "exact state, 20 ms + 4,000 N/s": ({"sensors": antisway.SensorConfig(),
                                            "actuator": drive.replace(rate_limit=[4000.0, 4000.0])}, {}),
        "industrial chain": (sensing_chain("industrial"), {}),
    }
    for label, lay in (("layer, lag tau + T/2", _layers(0.021)), ("layer, lag tau + T", _layers(0.022)),
                       ("no switching on y", [0.2, 1e9])):
        for ch, parts in (("exact state", exact), ("industrial chain", sensing_chain("industrial"))):
            chains[f"{ch}, {label} {np.round(lay, 3).tolist()}"] = (parts, {"switching": "saturation", "boundary_layer": lay})
    ind = sensing_chain("industrial")
    for ch, field in (("angle latency", "latency"), ("angle noise", "noise_std"), ("force report noise", "force_noise_std")):
        one = antisway.SensorConfig().replace(**{field: getattr(ind["sensors"], field)})
        chains[f"industrial {ch} alone, Kalman"] = ({"sensors": one, "actuator": drive, "estimator": ind["estimator"]}, {})
    for ch, gains in (("K_y = 5", {"K": [5.0, 5.0]}), ("M_const_y = 1.4 kg", {"M_const": [0.7, 1.4]})):
        chains[f"exact state, {ch}"] = (exact, gains)
    for name in ("scenario1", "scenario2"):
        ideal = _diagnose_run(name, {}, {})[2]
        print(f"{name}: ideal chain residual payload swing {ideal:.4f} rad", flush=True)
        for label, (parts, gains) in chains.items():
            status, t_end, swing = _diagnose_run(name, parts, gains)
            print(f"  {label:<62} {status:<9} t_end {t_end:6.2f} s  swing {swing:.4f} rad  ratio {swing / ideal:.3f}",
                  flush=True)


_INDUSTRIAL_CHANNELS = ("resolution", "noise_std", "period", "latency", "dropout_fraction",
                        "force_resolution", "force_noise_std")


def _element_chains() -> dict:
    """Each element of the industrial chain alone: label -> (scenario parts, gain overrides)."""
    ind = sensing_chain("industrial")
    drive, exact_sensors, kalman = ind["actuator"], antisway.SensorConfig(), ind["estimator"]
    layer = _layers(float(drive.lag[1]))  # the lag rule's layer; the rate rule's is narrower on the lab crane
    chains = {
        f"the drive's switching layer {np.round(layer, 3).tolist()} alone (ideal drive)":
            ({}, {"switching": "saturation", "boundary_layer": layer}),
        "the drive's 20 ms lag alone (exact state)":
            ({"sensors": exact_sensors, "actuator": drive.replace(rate_limit=[math.inf, math.inf])}, {}),
        "the drive's rate limit alone (exact state)":
            ({"sensors": exact_sensors, "actuator": drive.replace(lag=[0.0, 0.0])}, {}),
        "the whole drive (exact state)": ({"sensors": exact_sensors, "actuator": drive}, {}),
        "the Kalman filter on exact sensors (ideal drive)": ({"estimator": kalman}, {}),
    }
    for field in _INDUSTRIAL_CHANNELS:
        one = exact_sensors.replace(**{field: getattr(ind["sensors"], field)})
        chains[f"sensor {field} alone + Kalman (ideal drive)"] = ({"sensors": one, "estimator": kalman}, {})
        chains[f"sensor {field} alone + Kalman + the drive"] = ({"sensors": one, "estimator": kalman,
                                                                 "actuator": drive}, {})
    chains["the industrial sensors + Kalman (ideal drive)"] = ({"sensors": ind["sensors"], "estimator": kalman}, {})
    chains["the whole industrial chain"] = (ind, {})
    return chains


def elements(name: str, controller: str, seed=None) -> None:
    sc = antisway.get_scenario(name)
    sc = sc if seed is None else sc.replace(seed=seed)
    ideal = _diagnose_run(sc, {}, {}, controller)[2]
    print(f"{name} seed {sc.seed} {controller}: ideal chain residual payload swing {ideal:.4f} rad", flush=True)
    for label, (parts, gains) in _element_chains().items():
        status, t_end, swing = _diagnose_run(sc, parts, gains, controller)
        print(f"  {label:<62} {status:<9} t_end {t_end:6.2f} s  swing {swing:.4f} rad  ratio {swing / ideal:.3f}",
              flush=True)


def seeds(name: str, controller: str, n: int) -> None:
    base = antisway.get_scenario(name)
    ratios = []
    for seed in [base.seed] + list(range(1, n + 1)):
        sc = base.replace(seed=seed)
        ideal = _diagnose_run(sc, {}, {}, controller)[2]
        status, t_end, swing = _diagnose_run(sc, sensing_chain("industrial"), {}, controller)
        ratios.append(swing / ideal)
        print(f"  seed {seed:>5}: ideal {ideal:.4f} rad, industrial {status} {swing:.4f} rad, ratio {ratios[-1]:.3f}",
              flush=True)
    r = np.array(ratios)
    print(f"{name} {controller}: ratio over {r.size} seeds: mean {np.nanmean(r):.3f}, std {np.nanstd(r):.3f}, "
          f"min {np.nanmin(r):.3f}, max {np.nanmax(r):.3f}, above 1.3: {int(np.sum(r > 1.3))}, "
          f"not completed: {int(np.sum(np.isnan(r)))}", flush=True)


def drives(controller: str) -> None:
    """ASMC-TDE with the exact state on drives nobody named (lag x rate limit), Scenarios 1 and 2:
    the status with Table 1's M_const and with the TDE loop from the drive."""
    for lag in (0.005, 0.01, 0.02, 0.04):
        for rate in (1000.0, 2000.0, 4000.0):
            row = []
            for name in ("scenario1", "scenario2"):
                ideal = _diagnose_run(name, {}, {}, controller)[2]
                parts = {"sensors": antisway.SensorConfig(),
                         "actuator": antisway.ActuatorConfig(lag=[lag, lag], rate_limit=[rate, rate])}
                for label, gains in (("Table 1 M", {"M_const": [0.7, 0.7]}), ("drive rule", {})):
                    status, t_end, swing = _diagnose_run(name, parts, gains, controller)
                    row.append(f"{name[-1]} {label}: " + (f"{swing / ideal:.3f}" if status == "completed"
                                                           else f"{status} {t_end:.2f} s"))
            print(f"lag {lag * 1e3:4.0f} ms, {rate:6.0f} N/s | " + " | ".join(row), flush=True)


SWEEP_RATES = (500.0, 1000.0, 2000.0, 4000.0, 8000.0, 20000.0)
SWEEP_LAGS = (0.0, 0.005, 0.01, 0.02, 0.04, 0.06)


def sweep_parts(chain: str, lag: float, rate: float) -> dict:
    """The scenario parts of one drive of the sweep: the exact state or the industrial chain
    (sensors, Kalman) on a drive of this lag and rate limit on both axes."""
    drive = antisway.ActuatorConfig(lag=[lag, lag], rate_limit=[rate, rate])
    if chain == "exact":
        return {"sensors": antisway.SensorConfig(), "actuator": drive}
    parts = sensing_chain("industrial")
    parts["actuator"] = parts["actuator"].replace(lag=[lag, lag], rate_limit=[rate, rate])
    return parts


def sweep_cell(name: str, controller: str, chain: str, lag: float, rate: float, ideal: float) -> str:
    try:
        status, t_end, swing = _diagnose_run(name, sweep_parts(chain, lag, rate), {}, controller)
    except antisway.ConfigError as e:  # the design refuses a drive too weak for the scenario
        return "refused" if "rate_limit" in str(e) else f"error {e}"
    return f"{swing / ideal:.3f}" if status == "completed" else f"{status[:4]} {t_end:.2f}"


def sweep(controllers, scenarios, chains) -> None:
    """Every drive of SWEEP_RATES x SWEEP_LAGS: per controller, scenario and chain a table of the
    residual payload swing over the ideal chain's (or the status and the end time)."""
    for controller in controllers:
        for name in scenarios:
            ideal = _diagnose_run(name, {}, {}, controller)[2]
            for chain in chains:
                print(f"\n{controller} {name} chain={chain} (ideal chain {ideal:.4f} rad)", flush=True)
                print("| lag \\ rate [N/s] | " + " | ".join(f"{r:.0f}" for r in SWEEP_RATES) + " |", flush=True)
                print("| --- " * (len(SWEEP_RATES) + 1) + "|", flush=True)
                for lag in SWEEP_LAGS:
                    cells = [sweep_cell(name, controller, chain, lag, r, ideal) for r in SWEEP_RATES]
                    print(f"| {lag * 1e3:.0f} ms | " + " | ".join(cells) + " |", flush=True)


def main(argv=None) -> int:
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--scenario", default="scenario1")
    p.add_argument("--controller", default="asmc_tde")
    p.add_argument("--chain", choices=("exact", "exact_lag", "industrial"), default="exact")
    p.add_argument("--paper-inertia", action="store_true",
                   help="ASMC-TDE with Table 1's M_const (the design before its rule from the drive)")
    p.add_argument("--report", choices=("on", "off", "both"), default="both")
    p.add_argument("--diagnose", action="store_true", help="the exact-state divergence on the industrial drive")
    p.add_argument("--elements", action="store_true", help="each element of the industrial chain alone")
    p.add_argument("--seed", type=int, default=None, help="--elements on this seed (default: the scenario's)")
    p.add_argument("--drives", action="store_true", help="exact state on drives nobody named, before/after the rule")
    p.add_argument("--seeds", type=int, default=0, help="the industrial/ideal ratio over this many seeds")
    p.add_argument("--sweep", action="store_true",
                   help="every drive of rate limits 500-20,000 N/s x lags 0-60 ms (see SWEEP_RATES, SWEEP_LAGS)")
    p.add_argument("--controllers", nargs="+", default=["asmc_tde", "smc_sac_model"])
    p.add_argument("--scenarios", nargs="+", default=["scenario1", "scenario2"])
    p.add_argument("--chains", nargs="+", default=["exact", "industrial"])
    a = p.parse_args(argv)
    if a.sweep:
        sweep(a.controllers, a.scenarios, a.chains)
        return 0
    if a.elements:
        elements(a.scenario, a.controller, a.seed)
        return 0
    if a.drives:
        drives(a.controller)
        return 0
    if a.seeds:
        seeds(a.scenario, a.controller, a.seeds)
        return 0
    if a.diagnose:
        diagnose()
        return 0
    for report in ([True, False] if a.report == "both" else [a.report == "on"]):
        print(f"{a.scenario} {a.controller} chain={a.chain} force report={'on' if report else 'off'}", flush=True)
        r = threshold(a.scenario, a.controller, a.chain, report, paper_inertia=a.paper_inertia)
        print(f"  fails below {r:.0f} N/s (completes at and above it, to 2 %)" if np.isfinite(r)
              else "  fails even at 1e6 N/s", flush=True)
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
