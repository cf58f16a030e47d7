#!/usr/bin/env python3
"""Mutation testing of the Python modules that decide what the report says: metrics, claims,
the scenario-file reader and controller selection, with mutmut (requirements-mutation.txt).

Run by ``make mutation`` (docs/reliability.md, "Mutation testing"). Each group below is
mutated in its own scratch copy of the package (``build/mutation/py/GROUP``, the installed
``_core`` extension copied beside the sources, found first through ``PYTHONPATH``) and tested
with its own fast subset of the suite; the real sources are never touched. A full run starts
from an empty mutmut cache.

Writes ``OUT/python.json`` (per group and in total: killed, survived, timeouts, the score and
the run time) and ``OUT/python_survivors.txt`` (the diff of every survivor).
"""

from __future__ import annotations

import argparse
import glob
import json
import os
import shutil
import sqlite3
import subprocess
import sys
import sysconfig
import time
from pathlib import Path
from typing import Dict, List, Optional, Tuple

ROOT = Path(__file__).resolve().parents[2]

#: group -> (the modules mutated, the tests run against each mutant).
GROUPS: Dict[str, Tuple[Tuple[str, ...], Tuple[str, ...]]] = {
    "metrics": (("python/antisway/metrics.py",),
                ("test_metrics.py", "test_claims.py", "test_targets.py")),
    "claims": (("python/antisway/experiments/claims.py",), ("test_claims.py",)),
    "scenario_file": (("python/antisway/scenario_file.py", "python/antisway/_scenario_tables.py"),
                      ("test_scenarios.py", "test_scenario_schema.py", "test_reliability.py")),
    "controllers": (("python/antisway/controllers.py",), ("test_controllers.py",)),
}
#: mutmut's statuses: killed by a failing test, or by the timeout (an endless loop).
KILLED = ("ok_killed", "bad_timeout")
SURVIVED = ("bad_survived", "ok_suspicious")


def _core_extension() -> Path:
    site = Path(sysconfig.get_paths()["platlib"])
    found = sorted(glob.glob(str(site / "antisway" / "_core*.so")))
    if not found:
        raise SystemExit("antisway._core is not installed in this Python (run `make install`)")
    return Path(found[0])


def _scratch(work: Path) -> None:
    if work.exists():
        shutil.rmtree(work)
    shutil.copytree(ROOT / "python", work / "python", ignore=shutil.ignore_patterns("__pycache__"))
    shutil.copy2(_core_extension(), work / "python" / "antisway")
    shutil.copytree(ROOT / "tests" / "python", work / "tests" / "python", ignore=shutil.ignore_patterns("__pycache__"))
    shutil.copy2(ROOT / "pyproject.toml", work / "pyproject.toml")
    for extra in ("docs", "examples", "README.md"):
        (work / extra).symlink_to(ROOT / extra)


def _statuses(cache: Path) -> List[Tuple[int, str]]:
    with sqlite3.connect(cache) as db:
        return [(int(i), str(s)) for i, s in db.execute("SELECT id, status FROM Mutant ORDER BY id")]


def run_group(name: str, work_root: Path, python: str) -> Dict[str, object]:
    modules, tests = GROUPS[name]
    work = work_root / name
    _scratch(work)
    runner = " ".join([python, "-m", "pytest", "-x", "-q", "-p", "no:cacheprovider", "-c", "pyproject.toml",
                       "--rootdir", "."] + [f"tests/python/{t}" for t in tests])
    env = dict(os.environ, PYTHONPATH=str(work / "python"), PYTHONDONTWRITEBYTECODE="1")
    t0 = time.monotonic()
    cmd = [python, "-m", "mutmut", "run", "--paths-to-mutate", ",".join(modules), "--tests-dir", "tests/python",
           "--runner", runner, "--no-progress", "--simple-output"]
    with open(work_root / f"{name}.log", "w") as log:
        subprocess.run(cmd, cwd=work, env=env, stdout=log, stderr=subprocess.STDOUT, check=False)
    seconds = time.monotonic() - t0
    st = _statuses(work / ".mutmut-cache")
    killed = [i for i, s in st if s in KILLED]
    survived = [i for i, s in st if s in SURVIVED]
    other = [(i, s) for i, s in st if s not in KILLED + SURVIVED]
    diffs = []
    for i in survived:
        show = subprocess.run([python, "-m", "mutmut", "show", str(i)], cwd=work, env=env, capture_output=True, text=True)
        diffs.append(f"## {name} mutant {i}\n{show.stdout.strip()}\n")
    return {"modules": list(modules), "tests": list(tests), "mutants": len(st), "killed": len(killed),
            "survived": len(survived), "not_run": [f"{i}:{s}" for i, s in other],
            "score_percent": round(100.0 * len(killed) / max(1, len(killed) + len(survived)), 1),
            "seconds": round(seconds, 1), "survivor_ids": survived, "_diffs": diffs}


def main(argv: Optional[List[str]] = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--out", type=Path, default=ROOT / "out" / "mutation")
    ap.add_argument("--work", type=Path, default=ROOT / "build" / "mutation" / "py")
    ap.add_argument("--groups", default=",".join(GROUPS), help=f"comma-separated, of {', '.join(GROUPS)}")
    args = ap.parse_args(argv)
    args.out.mkdir(parents=True, exist_ok=True)
    args.work.mkdir(parents=True, exist_ok=True)
    t0 = time.monotonic()
    groups = {}
    diffs: List[str] = []
    for name in args.groups.split(","):
        g = run_group(name, args.work, sys.executable)
        diffs += g.pop("_diffs")
        groups[name] = g
        print(f"{name}: {g['killed']} of {g['killed'] + g['survived']} killed ({g['score_percent']} %), "
              f"{g['seconds']:.0f} s", flush=True)
    killed = sum(g["killed"] for g in groups.values())
    survived = sum(g["survived"] for g in groups.values())
    report = {"tool": "mutmut " + subprocess.run([sys.executable, "-m", "mutmut", "version"], capture_output=True,
                                                 text=True).stdout.strip(),
              "killed": killed, "survived": survived,
              "score_percent": round(100.0 * killed / max(1, killed + survived), 1),
              "seconds": round(time.monotonic() - t0, 1), "groups": groups}
    (args.out / "python.json").write_text(json.dumps(report, indent=1) + "\n")
    (args.out / "python_survivors.txt").write_text("\n".join(diffs))
    print(f"Python: {killed} of {killed + survived} mutants killed ({report['score_percent']} %); "
          f"{report['seconds']:.0f} s")
    return 0


if __name__ == "__main__":
    sys.exit(main())
