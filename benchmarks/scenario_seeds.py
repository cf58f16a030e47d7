"""The paper's scenarios on the industrial chain over many seeds: the residual swing ratio per seed.

    python benchmarks/scenario_seeds.py [--scenarios scenario1 scenario2]
                                        [--controllers asmc_tde smc_sac_model smc_sac_plain]
                                        [--seeds 100 129] [--chain industrial]
                                        [--elements noise_std] [--drive 0.01 1500]
                                        [--noise-scale 0.5] [--exact resolution latency]

A scenario's seed draws its white-noise disturbance and every sensor's noise, so the industrial
chain's residual payload swing over the ideal chain's (issue 27's target: at most 1.3) is a
random variable. Per controller, scenario and seed the ideal chain (the scenario as it is, the
exact state on an ideal drive) and the industrial chain (`sensing_chain("industrial")`:
industrial sensors, the Kalman filter, the 20 ms / 2,000 N/s drive) are run on that seed; the
script prints each ratio and, per controller and scenario, the mean, spread, extremes and how many
seeds exceed 1.3 or do not complete.

``--chain exact``: the exact state (ideal sensors) on the industrial drive.

``--drive LAG RATE``: the chain's drive with this lag [s] and rate limit [N/s] on both axes (a
drive nobody named).

``--noise-scale F``: the angle sensor's noise standard deviation of the chain under test times F
(0: no angle noise; the rest of the chain kept), to see how the ratio depends on the noise.

``--exact FIELD ...``: these sensor fields of the chain under test set to the exact sensors' (the
rest of the chain kept), to see which element carries the ratio.

``--elements FIELD ...``: instead of the whole chain, the exact sensors with only these fields of
the industrial sensor preset, the Kalman filter and the ideal drive (e.g. ``noise_std``: the angle
noise alone), to see which element carries the spread.
"""

from __future__ import annotations

import argparse
import math

import numpy as np

import antisway
from antisway.sensing import sensing_chain

TARGET = 1.3


def chain_parts(chain: str, elements, drive=None, noise_scale: float = 1.0, exact=()) -> dict:
    """The scenario parts of the chain under test (see the module's docstring); ``drive``, a
    (lag [s], rate limit [N/s]) pair, replaces the drive's on both axes; ``noise_scale`` scales
    the sensors' noise standard deviations; the sensor fields ``exact`` are the exact sensors'."""
    parts = chain_sensors(chain, elements)
    if exact:
        ideal = antisway.SensorConfig()
        parts["sensors"] = parts["sensors"].replace(**{f: getattr(ideal, f) for f in exact})
    if noise_scale != 1.0:
        noise = np.asarray(parts["sensors"].noise_std, dtype=float) * noise_scale
        parts["sensors"] = parts["sensors"].replace(noise_std=noise.tolist())
    if drive is not None and "actuator" in parts:
        lag, rate = drive
        parts["actuator"] = parts["actuator"].replace(lag=[lag, lag], rate_limit=[rate, rate])
    return parts


def chain_sensors(chain: str, elements) -> dict:
    if chain == "exact":
        return {"sensors": antisway.SensorConfig(), "actuator": sensing_chain("industrial")["actuator"]}
    ind = sensing_chain(chain)
    if not elements:
        return ind
    sensors = antisway.SensorConfig().replace(**{f: getattr(ind["sensors"], f) for f in elements})
    return {"sensors": sensors, "estimator": ind["estimator"]}


def residual(sc, controller: str) -> float:
    r = antisway.simulate(sc, controller)
    return r.metrics().residual_payload_swing_rad if r.completed else math.nan


def ratio_per_seed(name: str, controller: str, seeds, parts: dict):
    base = antisway.get_scenario(name)
    ratios = []
    for seed in seeds:
        sc = base.replace(seed=seed)
        ideal, chain = residual(sc, controller), residual(sc.replace(**parts), controller)
        ratios.append(chain / ideal)
        print(f"  seed {seed:>5}: ideal {ideal:.4f} rad, chain {chain:.4f} rad, ratio {ratios[-1]:.3f}", flush=True)
    return np.array(ratios)


def summary(label: str, r: np.ndarray) -> str:
    return (f"{label}: {r.size} seeds, mean {np.nanmean(r):.3f}, std {np.nanstd(r):.3f}, min {np.nanmin(r):.3f}, "
            f"max {np.nanmax(r):.3f}, above {TARGET}: {int(np.sum(r > TARGET))}, "
            f"not completed: {int(np.sum(np.isnan(r)))}")


def main(argv=None) -> int:
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--scenarios", nargs="+", default=["scenario1", "scenario2"])
    p.add_argument("--controllers", nargs="+", default=["asmc_tde", "smc_sac_model", "smc_sac_plain"])
    p.add_argument("--seeds", nargs=2, type=int, default=[100, 129], metavar=("FIRST", "LAST"))
    p.add_argument("--chain", default="industrial", help="a sensing_chain name, or exact: the exact state on the industrial drive")
    p.add_argument("--elements", nargs="*", default=[], help="industrial sensor fields alone (see above)")
    p.add_argument("--drive", nargs=2, type=float, metavar=("LAG", "RATE"),
                   help="the chain's drive with this lag [s] and rate limit [N/s] on both axes (inf: none)")
    p.add_argument("--noise-scale", type=float, default=1.0, help="the sensors' noise std times this factor")
    p.add_argument("--exact", nargs="*", default=[], help="sensor fields of the chain set to the exact sensors'")
    a = p.parse_args(argv)
    seeds = range(a.seeds[0], a.seeds[1] + 1)
    parts = chain_parts(a.chain, a.elements, a.drive, a.noise_scale, a.exact)
    lines = []
    for controller in a.controllers:
        for name in a.scenarios:
            print(f"{name} {controller}", flush=True)
            lines.append(summary(f"{name} {controller}", ratio_per_seed(name, controller, seeds, parts)))
            print(lines[-1], flush=True)
    print("\n" + "\n".join(lines))
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
