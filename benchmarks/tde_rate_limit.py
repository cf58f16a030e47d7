"""The drive rate limit below which a controller fails, with and without the drive's force report.

    python benchmarks/tde_rate_limit.py [--scenario scenario1] [--controller asmc_tde]
                                        [--chain exact|industrial] [--report on|off|both]

``exact``: the exact state and an otherwise ideal drive with only the rate limit (both axes);
``industrial``: the industrial sensors, the Kalman filter and the industrial drive with its rate
limit replaced. ``--report off`` sets ``SensorConfig.force_measured`` to 0, so the TDE takes the
force it commanded (eq. 11-12 as the paper writes them: the behaviour before the drive reported
its force); ``on`` is the sensor preset's report. A bisection on a log scale between 500 N/s and
1e6 N/s for the smallest rate limit at which the run completes, to 2 % (it assumes one
threshold: a run that completes at R completes above it, which the printed probes let one check;
below a few hundred N/s the drive is too slow to move the crane much and the runs complete
again, hence the lower end).
"""

from __future__ import annotations

import argparse
import math

import numpy as np

import antisway
from antisway.sensing import sensing_chain


def scenario_at(name: str, chain: str, rate: float, report: bool):
    sc = antisway.get_scenario(name)
    if chain == "exact":
        sensors = antisway.SensorConfig()
        parts = {"sensors": sensors, "actuator": antisway.ActuatorConfig(rate_limit=[rate, rate])}
    else:
        parts = sensing_chain("industrial")
        parts["actuator"] = parts["actuator"].replace(rate_limit=[rate, rate])
        sensors = parts["sensors"]
    if not report:
        sensors = sensors.replace(force_measured=[0.0, 0.0])
    parts["sensors"] = sensors
    return sc.replace(**parts)


def run(name: str, controller: str, chain: str, rate: float, report: bool):
    r = antisway.simulate(scenario_at(name, chain, rate, report), controller)
    done = int(r.status) == int(antisway.SimulationStatus.COMPLETED)
    swing = r.metrics().residual_payload_swing_rad if done else math.nan
    return done, swing, float(r.t_end)


def threshold(name: str, controller: str, chain: str, report: bool, lo: float = 500.0, hi: float = 1e6):
    ok_hi, _, _ = run(name, controller, chain, hi, report)
    if not ok_hi:
        return math.inf
    ok_lo, _, _ = run(name, controller, chain, lo, report)
    if ok_lo:
        return lo
    while hi / lo > 1.02:
        mid = math.sqrt(lo * hi)
        ok, _, t = run(name, controller, chain, mid, report)
        print(f"    {mid:10.0f} N/s: {'completes' if ok else f'fails at {t:.2f} s'}", flush=True)
        if ok:
            hi = mid
        else:
            lo = mid
    return hi


def main(argv=None) -> int:
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--scenario", default="scenario1")
    p.add_argument("--controller", default="asmc_tde")
    p.add_argument("--chain", choices=("exact", "industrial"), default="exact")
    p.add_argument("--report", choices=("on", "off", "both"), default="both")
    a = p.parse_args(argv)
    for report in ([True, False] if a.report == "both" else [a.report == "on"]):
        print(f"{a.scenario} {a.controller} chain={a.chain} force report={'on' if report else 'off'}", flush=True)
        r = threshold(a.scenario, a.controller, a.chain, report)
        print(f"  fails below {r:.0f} N/s (completes at and above it, to 2 %)" if np.isfinite(r)
              else "  fails even at 1e6 N/s", flush=True)
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
