"""Throughput of antisway.batch.simulate_many: scenarios per second for 1 and 2 workers.

Runs the same batch of independent 50 s Scenario 1 runs (ASMC-TDE) with the default thread pool
at 1 and 2 workers (and a process pool for reference), best of ``--repeat`` batches each. For the
thread pools it also prints how many cores the process kept busy (its CPU time over the wall
time): about 1 with one worker, about 2 with two on an otherwise idle 2-core machine (the C++
loop releases the GIL); less when other jobs hold the cores.

    .venv/bin/python benchmarks/batch_throughput.py [--runs 8] [--repeat 3] [--json FILE]
"""

from __future__ import annotations

import argparse
import json
import multiprocessing
import os
import sys
import time
from concurrent.futures import ProcessPoolExecutor

import antisway
from antisway.batch import simulate_many


def rate(items, repeat, **kw):
    """Best batch: (scenarios per second, seconds, CPU seconds of this process / wall seconds)."""
    best, par = float("inf"), 0.0
    for _ in range(repeat):
        t0, c0 = time.perf_counter(), time.process_time()
        results = simulate_many(items, **kw)
        wall, cpu = time.perf_counter() - t0, time.process_time() - c0
        if wall < best:
            best, par = wall, cpu / wall
        if not all(r.success for r in results):
            raise SystemExit("batch_throughput: a run did not complete")
    return len(items) / best, best, par


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--runs", type=int, default=8, help="scenarios per batch")
    ap.add_argument("--repeat", type=int, default=3)
    ap.add_argument("--json")
    args = ap.parse_args(argv)
    sc = antisway.scenario1()
    items = [sc] * args.runs
    simulate_many(items[:2], max_workers=2)  # warm-up
    rows = {}
    for workers in (1, 2):
        rows[f"threads x{workers}"] = rate(items, args.repeat, max_workers=workers)
    with ProcessPoolExecutor(max_workers=2, mp_context=multiprocessing.get_context("spawn")) as pool:
        simulate_many(items[:2], executor=pool)  # start the workers
        rows["processes x2"] = rate(items, args.repeat, executor=pool)
    base = rows["threads x1"][0]
    load = os.getloadavg()[0]
    print(f"simulate_many: {args.runs} x Scenario 1 (50 s, ASMC-TDE) per batch, best of {args.repeat}, "
          f"{os.cpu_count()} cores, load average {load:.2f}")
    for name, (r, t, par) in rows.items():
        cpu = f", {par:.2f} cores busy in this process" if name.startswith("threads") else ""
        print(f"  {name:13s}: {r:7.2f} scenarios/s  ({t * 1e3:7.1f} ms per batch, x{r / base:.2f}{cpu})")
    if args.json:
        with open(args.json, "w") as f:
            json.dump({"runs": args.runs, "cores": os.cpu_count(), "load_average": load,
                       "rows": {k: {"scenarios_per_s": r, "batch_s": t, "cpu_per_wall": p}
                                for k, (r, t, p) in rows.items()}}, f, indent=1)
    return 0


if __name__ == "__main__":
    sys.exit(main())
