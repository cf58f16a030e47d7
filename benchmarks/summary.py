"""One table from the outputs of `make bench` (the JSON files in the directory given).

    .venv/bin/python benchmarks/summary.py out/bench

Timing targets are the issue's, for the 2-core reference machine; they are reported, not
enforced (timing depends on the machine and its load). The correctness checks are enforced by
the programs that produce them.
"""

from __future__ import annotations

import json
import os
import platform
import sys


def load(path):
    with open(path) as f:
        return json.load(f)


def cpu_model() -> str:
    try:
        with open("/proc/cpuinfo") as f:
            for line in f:
                if line.startswith("model name"):
                    return line.split(":", 1)[1].strip()
    except OSError:
        pass
    return platform.processor() or "unknown"


def main(argv) -> int:
    d = argv[1] if len(argv) > 1 else "out/bench"
    core = load(os.path.join(d, "core.json"))
    lat = load(os.path.join(d, "latency.json"))
    npy = load(os.path.join(d, "numpy.json"))
    step = load(os.path.join(d, "plant_step.json"))
    batch = load(os.path.join(d, "batch.json"))

    scale = {"ns": 1.0, "us": 1e3, "ms": 1e6, "s": 1e9}
    med, cpu, cv = {}, {}, {}
    for b in core["benchmarks"]:
        if b.get("run_type") != "aggregate":
            continue
        name = b["run_name"]
        if b["aggregate_name"] == "median":
            med[name] = b["real_time"] * scale[b["time_unit"]]  # ns, wall clock
            cpu[name] = b["cpu_time"] * scale[b["time_unit"]]
        elif b["aggregate_name"] == "cv":
            cv[name] = b["real_time"]
    rows = []

    def row(what, value, target=None, ok=None):
        status = "" if ok is None else ("met" if ok else "NOT met")
        rows.append((what, value, target or "", status))

    def bm(name, label, target_ns=None, unit="ns"):
        if name not in med:
            return
        v = med[name]
        fmt = (lambda t: f"{t:.1f} ns") if unit == "ns" else (lambda t: f"{t / 1e6:.2f} ms")
        shown = fmt(v)
        spread = f" (cv {cv.get(name, 0.0) * 100:.1f} %, cpu {fmt(cpu[name])})"
        tgt = None if target_ns is None else (f"<= {target_ns:g} ns" if unit == "ns" else f"<= {target_ns / 1e6:g} ms")
        row(label, shown + spread, tgt, None if target_ns is None else v <= target_ns)

    bm("BM_AsmcTdeUpdate", "ASMC-TDE update(), median", 50)
    asmc = next(r for r in lat["rows"] if r["name"] == "asmc_tde")
    clock = next(r for r in lat["rows"] if r["name"] == "clock_overhead")
    row("ASMC-TDE update() p50 / p99 / p99.9 / max",
        f"{asmc['p50']:.0f} / {asmc['p99']:.0f} / {asmc['p99.9']:.0f} / {asmc['max']:.0f} ns",
        "p99.9 <= 1000 ns", asmc["p99.9"] <= 1000)
    row("  (timer overhead in each sample, p50)", f"{clock['p50']:.0f} ns")
    bm("BM_SmcSacModelUpdate", "SMC-SAC (model) update(), median")
    bm("BM_SmcSacPlainUpdate", "SMC-SAC (plain) update(), median")
    bm("BM_ForwardDynamics", "one dynamics evaluation, median")
    bm("BM_Rk4Step", "one RK4 plant step, median", 400)
    bm("BM_Rk4StepHarmonic", "one RK4 step + harmonic D at stages, median")
    for base, label in (("BM_TdeLqrUpdate", "TDE-LQR update()"), ("BM_AsmcTdeUpdate", "ASMC-TDE update()"),
                        ("BM_Rk4Step", "one RK4 step")):
        sub, ok = f"{base}Subnormal/ftz:1", f"{base}Resting/ftz:1"
        if sub in cpu and ok in cpu:  # CPU time: the wall clock of a loaded machine is noise here
            ratio = cpu[sub] / cpu[ok]
            raw = cpu.get(f"{base}Subnormal/ftz:0", float("nan")) / cpu.get(f"{base}Resting/ftz:0", float("nan"))
            row(f"{label}, subnormal / normal state, FTZ (CPU)", f"{cpu[sub]:.1f} / {cpu[ok]:.1f} ns = x{ratio:.2f} "
                f"(without FTZ x{raw:.2f})", "<= x1.2", ratio <= 1.2)
    bm("BM_Scenario1/substeps:4", "Scenario 1, 50 s, step T/4, median", 50e6, unit="ms")
    if "BM_Scenario1/substeps:4" in med:
        rt = 50.0 / (med["BM_Scenario1/substeps:4"] * 1e-9)
        row("  real-time factor", f"{rt:.0f}x", ">= 1000x", rt >= 1000)
    bm("BM_Scenario1/substeps:20", "Scenario 1, 50 s, step T/20, median", unit="ms")
    bm("BM_Scenario2/substeps:4", "Scenario 2, 50 s, step T/4, median", unit="ms")
    row("NumPy baseline / C++ (same 5 s slice)", f"{npy['ratio_slice']:.0f}x", ">= 300x", npy["ratio_slice"] >= 300)
    row("  per simulated second (C++ 50 s run)", f"{npy['ratio_per_simulated_s']:.0f}x")
    row("  indices C++ vs NumPy", f"{npy['indices_rel_diff']:.1e} rel.", f"<= {npy['rtol']:g}", npy["ok"])
    worst4 = max(v["rel_diff_vs_T/20"]["T/4"] for v in step["runs"].values())
    worst2 = max(v["rel_diff_vs_T/20"]["T/2"] for v in step["runs"].values())
    row("indices T/4 vs T/20 (worst of 4 runs)", f"{worst4:.1e} rel.", f"<= {step['rtol']:g}", step["default_ok"])
    row("  T/2 vs T/20 (a faster step)", f"{worst2:.1e} rel.", f"<= {step['rtol']:g}", worst2 <= step["rtol"])
    b = batch["rows"]
    one, two = b["threads x1"]["scenarios_per_s"], b["threads x2"]["scenarios_per_s"]
    row("simulate_many, Scenario 1 runs/s, 1 / 2 threads", f"{one:.1f} / {two:.1f} (x{two / one:.2f})")
    if "cpu_per_wall" in b["threads x2"]:
        row("  cores kept busy, 1 / 2 threads", f"{b['threads x1']['cpu_per_wall']:.2f} / "
            f"{b['threads x2']['cpu_per_wall']:.2f} (load {batch.get('load_average', float('nan')):.1f})")
    row("  2 processes", f"{b['processes x2']['scenarios_per_s']:.1f}")

    speed_path = os.path.join(d, "before_after.json")
    if os.path.exists(speed_path):
        sp = load(speed_path)
        for key, label in (("scenario1_s", "Scenario 1, 50 s (Python), wall, before / after"),
                           ("scenario1_cpu_s", "Scenario 1, 50 s (Python), CPU, before / after"),
                           ("campaign_s", f"campaign {sp.get('campaign_n', 1000)} x 3, wall, before / after")):
            if key in sp["after"] and key in sp["before"]:
                b, a = sp["before"][key], sp["after"][key]
                row(label, f"{b:.3f} / {a:.3f} s = x{a / b:.2f} (baseline {sp['baseline']})", "<= x0.7", a / b <= 0.7)
    w = [max(len(r[i]) for r in rows) for i in range(4)]
    head = ("measure", "measured", "target", "")
    line = "+-" + "-+-".join("-" * x for x in w) + "-+"
    print(f"antisway benchmarks on {cpu_model()}, {os.cpu_count()} cores; load average now "
          f"{os.getloadavg()[0]:.2f}. Times are medians of the wall clock; cv is their spread, cpu the")
    print("median CPU time of the thread (on a machine shared with other jobs the wall clock is inflated)")
    print(line)
    print("| " + " | ".join(h.ljust(x) for h, x in zip(head, w)) + " |")
    print(line)
    for r in rows:
        print("| " + " | ".join(c.ljust(x) for c, x in zip(r, w)) + " |")
    print(line)
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
