"""Accuracy cost of the plant step: the performance indices at T/n against a fine reference.

For Scenario 1 and Scenario 2 (ASMC-TDE and SMC-SAC, 50 s, T = 2 ms) the 12 indices (ISE, ITSE,
IAE, ITAE of the trolley error, hook swing and payload swing) are computed at plant steps T/1,
T/2, T/4 (the default) and T/20, and compared with T/20, and T/20 with T/40 (how well T/20
itself is converged). A step is acceptable where every index agrees with the reference to
``--rtol`` (default 1e-6) relative.

    .venv/bin/python benchmarks/plant_step_accuracy.py [--json FILE]
"""

from __future__ import annotations

import argparse
import json
import sys
import time

import antisway

SUBSTEPS = (1, 2, 4, 20)
REFERENCE = 20
CHECK = 40


def table(result):
    tab = result.metrics().index_table()
    return {(o, i): float(v) for o, row in tab.items() for i, v in row.items()}


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--rtol", type=float, default=1e-6)
    ap.add_argument("--json")
    args = ap.parse_args(argv)
    out = {}
    ok_default = True
    print(f"plant step accuracy: max relative difference of the 12 indices against T/{REFERENCE} "
          f"(tolerance {args.rtol:g})")
    print(f"  {'scenario':10s} {'controller':14s} " + " ".join(f"{'T/' + str(n):>9s}" for n in SUBSTEPS)
          + f"   T/{REFERENCE} vs T/{CHECK}")
    for scen in ("scenario1", "scenario2"):
        for ctrl in ("asmc_tde", "smc_sac"):
            base = antisway.get_scenario(scen)
            runs, secs = {}, {}
            for n in sorted(set(SUBSTEPS) | {REFERENCE, CHECK}):
                sc = base.replace(substeps=n)
                t0 = time.perf_counter()
                runs[n] = table(antisway.simulate(sc, ctrl))
                secs[n] = time.perf_counter() - t0
            ref = runs[REFERENCE]
            diffs = {n: max(abs(runs[n][k] - ref[k]) / abs(ref[k]) for k in ref) for n in SUBSTEPS}
            conv = max(abs(runs[REFERENCE][k] - runs[CHECK][k]) / abs(runs[CHECK][k]) for k in ref)
            ok_default &= diffs[4] <= args.rtol
            print(f"  {scen:10s} {ctrl:14s} " + " ".join(f"{diffs[n]:9.1e}" for n in SUBSTEPS) + f"   {conv:9.1e}")
            out[f"{scen}/{ctrl}"] = {"rel_diff_vs_T/20": {f"T/{n}": diffs[n] for n in SUBSTEPS},
                                     "T/20_vs_T/40": conv, "seconds": {f"T/{n}": secs[n] for n in secs}}
    acceptable = [n for n in SUBSTEPS if all(v["rel_diff_vs_T/20"][f"T/{n}"] <= args.rtol for v in out.values())]
    print(f"  steps within {args.rtol:g} everywhere: " + ", ".join(f"T/{n}" for n in acceptable)
          + f"; the default T/4 {'holds' if ok_default else 'does NOT hold'}")
    if args.json:
        with open(args.json, "w") as f:
            json.dump({"rtol": args.rtol, "runs": out, "acceptable": [f"T/{n}" for n in acceptable],
                       "default_ok": ok_default}, f, indent=1)
    return 0 if ok_default else 1


if __name__ == "__main__":
    sys.exit(main())
