"""The C++ core against the plain NumPy baseline on Scenario 1, in one process.

Runs the same closed loop (same plant, controller, disturbance, T = 2 ms, 4 RK4 substeps) in
both implementations over the first ``--slice`` seconds (default 5 s), checks that they give the
same performance indices (ISE, ITSE, IAE, ITAE of the trolley error and of both swing angles,
to ``--rtol``, default 1e-9 relative), so the comparison is between equal work, and prints the
time ratio. The C++ side is also timed on the full 50 s scenario (its cost per simulated second
is the figure of merit).

    .venv/bin/python benchmarks/compare_numpy.py [--slice 5] [--json FILE]

Exit status 1 if the indices disagree.
"""

from __future__ import annotations

import argparse
import json
import os
import platform
import statistics
import sys
import time

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import numpy_baseline as nb  # noqa: E402  (the baseline lives beside this script)

import antisway  # noqa: E402
from antisway import _core  # noqa: E402

OUTPUTS = ("trolley", "hook", "payload")
INDICES = ("ISE", "ITSE", "IAE", "ITAE")


def indices(t: np.ndarray, q: np.ndarray, q_ref: np.ndarray) -> dict:
    """ISE, ITSE, IAE, ITAE (trapezoidal rule on the sample grid) of the three outputs."""
    errs = {"trolley": q[:, :2] - q_ref, "hook": q[:, 2:4], "payload": q[:, 4:6]}
    out = {}
    for name, e in errs.items():
        sq, ab = np.sum(e * e, axis=1), np.sum(np.abs(e), axis=1)
        trap = lambda y: float(0.5 * np.sum((y[1:] + y[:-1]) * np.diff(t)))  # noqa: E731
        out[name] = {"ISE": trap(sq), "ITSE": trap(t * sq), "IAE": trap(ab), "ITAE": trap(t * ab)}
    return out


def setup():
    """Scenario 1 and ASMC-TDE as the package defines them, and the same numbers for NumPy."""
    sc = antisway.scenario1()
    cfg = antisway.make_controller("asmc_tde", sc).config  # what antisway.simulate(sc) would run
    dist = sc.disturbance
    if dist.kind != "harmonic" or sc.substeps != 4:
        raise SystemExit(f"compare_numpy: expected Scenario 1 with a harmonic disturbance, got {dist.kind}")
    params = nb.Params(**sc.plant.to_dict())
    amp, omega, phase = (np.array(v, dtype=float) for v in (dist.amplitude, dist.omega, dist.phase))
    ref = sc.reference  # the one move from rest of Scenario 1 as the closed form (eq. 23-24)
    ctrl = nb.AsmcTde(Gamma=np.array(cfg.Gamma), M_const=np.array(cfg.M_const), Lambda=np.array(cfg.Lambda),
                      K=np.array(cfg.K), T=cfg.T, l1=cfg.nominal.l1, l2=cfg.nominal.l2,
                      start=tuple(ref.start), goal=tuple(ref.goal), duration=tuple(ref.duration))
    np_dist = lambda t: amp * np.sin(omega * t + phase)  # noqa: E731
    return sc, cfg, params, ctrl, np_dist


def run_cpp(sc, cfg, duration: float):
    return _core._simulate(sc.replace(duration=duration).simulation_config(), antisway.AsmcTde(cfg))


def timed(fn, repeat: int):
    times, result = [], None
    for _ in range(repeat):
        t0 = time.perf_counter()
        result = fn()
        times.append(time.perf_counter() - t0)
    return result, times


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--slice", type=float, default=5.0, help="simulated seconds for the NumPy side [s]")
    ap.add_argument("--rtol", type=float, default=1e-9, help="allowed relative difference of the indices")
    ap.add_argument("--numpy-repeat", type=int, default=3)
    ap.add_argument("--cpp-repeat", type=int, default=21)
    ap.add_argument("--json", help="write the figures to this file")
    args = ap.parse_args(argv)

    sc, cfg, params, ctrl, np_dist = setup()
    run_cpp(sc, cfg, 1.0)  # warm-up (first call imports, allocates)
    cpp_slice, t_cpp_slice = timed(lambda: run_cpp(sc, cfg, args.slice), args.cpp_repeat)
    cpp_full, t_cpp_full = timed(lambda: run_cpp(sc, cfg, sc.duration), args.cpp_repeat)
    np_log, t_np = timed(lambda: nb.simulate(params, sc.initial.q, sc.initial.qd, args.slice, sc.T, sc.substeps, np_dist, ctrl),
                         args.numpy_repeat)

    a = cpp_slice["arrays"]
    if cpp_slice["samples"] != len(np_log["t"]) or cpp_full["status"] != antisway.SimulationStatus.COMPLETED:
        raise SystemExit("compare_numpy: the C++ runs did not complete")
    ind_cpp = indices(a["t"], a["q"], a["q_ref"])
    ind_np = indices(np_log["t"], np_log["q"], np_log["q_ref"])
    worst = max(abs(ind_cpp[o][i] - ind_np[o][i]) / abs(ind_np[o][i]) for o in OUTPUTS for i in INDICES)
    state_diff = float(np.max(np.abs(a["q"] - np_log["q"])))
    force_diff = float(np.max(np.abs(a["force"] - np_log["force"])) / np.max(np.abs(np_log["force"])))

    med = statistics.median
    np_per_s = med(t_np) / args.slice
    cpp_slice_per_s = med(t_cpp_slice) / args.slice
    cpp_full_per_s = med(t_cpp_full) / sc.duration
    print(f"Scenario 1, ASMC-TDE, T = {sc.T * 1e3:g} ms, plant step T/{sc.substeps} "
          f"({platform.python_implementation()} {platform.python_version()}, numpy {np.__version__})")
    print(f"  NumPy baseline, {args.slice:g} s slice : {med(t_np) * 1e3:10.1f} ms   (median of {len(t_np)}; "
          f"{np_per_s * 1e3:.1f} ms per simulated s)")
    print(f"  C++ core,       {args.slice:g} s slice : {med(t_cpp_slice) * 1e3:10.2f} ms   (median of {len(t_cpp_slice)}; "
          f"min {min(t_cpp_slice) * 1e3:.2f}, max {max(t_cpp_slice) * 1e3:.2f})")
    print(f"  C++ core,       {sc.duration:g} s full  : {med(t_cpp_full) * 1e3:10.2f} ms   (median of {len(t_cpp_full)}; "
          f"min {min(t_cpp_full) * 1e3:.2f}, max {max(t_cpp_full) * 1e3:.2f}; "
          f"{sc.duration / med(t_cpp_full):.0f}x real time)")
    print(f"  ratio NumPy / C++, same {args.slice:g} s slice : {np_per_s / cpp_slice_per_s:8.0f}x")
    print(f"  ratio NumPy / C++, per simulated second (C++ from the full run): {np_per_s / cpp_full_per_s:8.0f}x")
    print(f"  equal work: 12 indices agree to {worst:.2e} relative (tolerance {args.rtol:g}); "
          f"max |q_cpp - q_numpy| = {state_diff:.2e}, force {force_diff:.2e} relative")
    ok = worst <= args.rtol
    if not ok:
        print("  FAILED: the two implementations disagree", file=sys.stderr)
    if args.json:
        with open(args.json, "w") as f:
            json.dump({"slice_s": args.slice, "numpy_s": t_np, "cpp_slice_s": t_cpp_slice, "cpp_full_s": t_cpp_full,
                       "duration_s": sc.duration, "ratio_slice": np_per_s / cpp_slice_per_s,
                       "ratio_per_simulated_s": np_per_s / cpp_full_per_s, "indices_rel_diff": worst,
                       "rtol": args.rtol, "state_abs_diff": state_diff, "indices_cpp": ind_cpp,
                       "indices_numpy": ind_np, "ok": ok}, f, indent=1)
    return 0 if ok else 1


if __name__ == "__main__":
    sys.exit(main())
