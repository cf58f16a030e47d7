"""Render time of the animation of a 50 s run (docs/results_and_figures.md, "The animation").

Runs Scenario 1 (50 s) with the controllers of each row count and writes the MP4 (and one GIF)
into a temporary folder, printing the wall time of each with the load average of the machine
(the renderer is single-threaded; other jobs on the cores slow it down proportionally).

    .venv/bin/python benchmarks/animation_render.py [--rows 1,2,5] [--fps 15] [--json FILE]
"""

from __future__ import annotations

import argparse
import json
import os
import tempfile

import antisway
from antisway.animation import animate_results


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--rows", default="1,2,5", help="comma-separated numbers of controllers per video")
    ap.add_argument("--fps", type=float, default=15.0)
    ap.add_argument("--json", default=None)
    args = ap.parse_args()
    names = ["tde_lqr", "zvd_pd", "asmc_tde", "smc_sac_model", "smc_sac_plain"]
    runs = {c: antisway.simulate("scenario1", c) for c in names}
    out = []
    with tempfile.TemporaryDirectory() as d:
        for n in (int(v) for v in args.rows.split(",")):
            secs = animate_results({c: runs[c] for c in names[:n]}, os.path.join(d, f"{n}.mp4"), fps=args.fps)
            row = {"rows": n, "format": "mp4", "fps": args.fps, "seconds": secs, "load": os.getloadavg()[0]}
            print(f"{n} controller(s), 50 s, {args.fps:g} fps MP4: {secs:.1f} s (load average {row['load']:.1f})",
                  flush=True)
            out.append(row)
        secs = animate_results({"tde_lqr": runs["tde_lqr"]}, os.path.join(d, "1.gif"), fps=10.0)
        print(f"1 controller, 50 s, 10 fps GIF: {secs:.1f} s (load average {os.getloadavg()[0]:.1f})")
        out.append({"rows": 1, "format": "gif", "fps": 10.0, "seconds": secs, "load": os.getloadavg()[0]})
    if args.json:
        with open(args.json, "w", encoding="utf-8") as fh:
            json.dump(out, fh, indent=1)


if __name__ == "__main__":
    main()
