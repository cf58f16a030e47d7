"""Simulation speed before and after, measured in one run on the same machine.

"Before" is the package of the baseline commit (``make bench-baseline`` builds it into
``build/baseline/pkg``, from ``BASELINE_REF``); "after" is the installed package. Each measure
runs in a fresh interpreter of either, alternating before / after, so both see the same load:

* a 50 s Scenario 1 run with ASMC-TDE through ``antisway.simulate`` (median of ``--repeat``),
  wall clock and CPU time of the process;
* the 1,000 x 3 Scenario 1 campaign of ``docs/campaigns/scenario1_robustness.toml`` (its wall
  time, the runs and the summary, no files; its workers are processes, whose CPU time the
  parent cannot see, so only the wall clock), once each unless ``--campaign-repeat``.

On a machine shared with other jobs the wall clock measures the load as much as the code; the
CPU times are the comparison that holds there.

    .venv/bin/python benchmarks/before_after.py [--baseline build/baseline/pkg] [--json FILE]
"""

from __future__ import annotations

import argparse
import json
import os
import statistics
import subprocess
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(HERE)

SCENARIO = r"""
import time, antisway
sc = antisway.scenario1()
antisway.simulate(sc, "asmc_tde")
ts, cs = [], []
for _ in range({repeat}):
    t0, c0 = time.perf_counter(), time.process_time()
    r = antisway.simulate(sc, "asmc_tde")
    ts.append(time.perf_counter() - t0); cs.append(time.process_time() - c0)
    assert r.success
ts.sort(); cs.sort(); print(ts[len(ts) // 2], cs[len(cs) // 2])
"""

CAMPAIGN = r"""
import time
from antisway.experiments.campaign import run_campaign
from antisway.experiments.campaign_config import load_campaign_config
cfg = load_campaign_config({path!r})
if {n} != cfg.n:
    cfg = cfg.replace(n={n}) if hasattr(cfg, "replace") else cfg
t0 = time.perf_counter(); res = run_campaign(cfg); print(time.perf_counter() - t0, "nan")
"""


def run(code: str, pythonpath: str | None) -> tuple:
    env = dict(os.environ)
    if pythonpath:
        env["PYTHONPATH"] = pythonpath
    else:
        env.pop("PYTHONPATH", None)
    out = subprocess.run([sys.executable, "-c", code], env=env, check=True, capture_output=True, text=True, cwd="/")
    wall, cpu = (float(v) for v in out.stdout.strip().splitlines()[-1].split())
    return wall, cpu


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--baseline", default=os.path.join(ROOT, "build", "baseline", "pkg"))
    ap.add_argument("--repeat", type=int, default=21, help="Scenario 1 runs per interpreter (median)")
    ap.add_argument("--rounds", type=int, default=3, help="alternating before/after interpreters for Scenario 1")
    ap.add_argument("--campaign", default=os.path.join(ROOT, "docs", "campaigns", "scenario1_robustness.toml"))
    ap.add_argument("--campaign-n", type=int, default=1000)
    ap.add_argument("--campaign-repeat", type=int, default=1)
    ap.add_argument("--skip-campaign", action="store_true")
    ap.add_argument("--json")
    args = ap.parse_args(argv)
    if not os.path.isdir(os.path.join(args.baseline, "antisway")):
        print(f"before_after: no baseline package in {args.baseline} (make bench-baseline)", file=sys.stderr)
        return 1
    ref = open(os.path.join(args.baseline, "REF")).read().strip() if os.path.exists(os.path.join(args.baseline, "REF")) else "?"
    res = {"baseline": ref, "before": {}, "after": {}, "load_average_start": os.getloadavg()[0]}
    sc = {"before": [], "after": []}
    for _ in range(args.rounds):
        for side, path in (("before", args.baseline), ("after", None)):
            sc[side].append(run(SCENARIO.format(repeat=args.repeat), path))
    for side in sc:
        res[side]["scenario1_s"] = statistics.median(w for w, _ in sc[side])
        res[side]["scenario1_cpu_s"] = statistics.median(c for _, c in sc[side])
        res[side]["scenario1_rounds"] = sc[side]
    if not args.skip_campaign:
        cp = {"before": [], "after": []}
        for _ in range(args.campaign_repeat):
            for side, path in (("before", args.baseline), ("after", None)):
                cp[side].append(run(CAMPAIGN.format(path=args.campaign, n=args.campaign_n), path))
        for side in cp:
            res[side]["campaign_s"] = min(w for w, _ in cp[side])
            res[side]["campaign_rounds"] = cp[side]
        res["campaign_n"] = args.campaign_n
    res["load_average_end"] = os.getloadavg()[0]
    for key in ("scenario1_s", "scenario1_cpu_s", "campaign_s"):
        if key in res["after"]:
            b, a = res["before"][key], res["after"][key]
            print(f"{key}: before {b:.4f} s, after {a:.4f} s, after / before = {a / b:.3f}")
    if args.json:
        with open(args.json, "w") as f:
            json.dump(res, f, indent=1)
    return 0


if __name__ == "__main__":
    sys.exit(main())
