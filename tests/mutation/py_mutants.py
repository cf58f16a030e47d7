#!/usr/bin/env python3
"""Mutation testing of the Python modules that decide what the report says: metrics, claims,
the scenario-file reader and controller selection, with mutmut (requirements-mutation.txt).

Run by ``make mutation`` (docs/reliability.md, "Mutation testing"). Each group below is
mutated in its own scratch copy of the package (``build/mutation/py/GROUP/src/antisway``, the
installed ``_core`` extension copied beside the sources) and tested with its own fast subset of
the suite; the real sources are never touched, and a full run starts from an empty scratch.
mutmut 3 runs each mutant in a fork of one pytest process, only the tests that reach the
mutated function; a mutant no test reaches counts as survived.

Survivors classified as equivalent (the mutant cannot change any result) are listed, each with
its reason, in ``docs/mutation_equivalent.toml``; the score is given both over every mutant and
over the mutants that are not equivalent.

Writes ``OUT/python.json`` (per group and in total: killed, survived, equivalent, the scores and
the run time) and ``OUT/python_survivors.txt`` (the diff of every survivor, marked equivalent or
open).
"""

from __future__ import annotations

import argparse
import glob
import json
import os
import shutil
import subprocess
import sys
import sysconfig
import time
import tomllib
from pathlib import Path
from typing import Dict, List, Optional, Tuple

ROOT = Path(__file__).resolve().parents[2]

#: group -> (the modules mutated, the tests run against each mutant).
GROUPS: Dict[str, Tuple[Tuple[str, ...], Tuple[str, ...]]] = {
    "metrics": (("python/antisway/metrics.py",),
                ("test_metrics.py", "test_metrics_edges.py", "test_claims.py", "test_targets.py")),
    "claims": (("python/antisway/experiments/claims.py",), ("test_claims.py",)),
    "scenario_file": (("python/antisway/scenario_file.py", "python/antisway/_scenario_tables.py"),
                      ("test_scenarios.py", "test_scenario_schema.py", "test_scenario_file_messages.py",
                       "test_scenario_file_edges.py", "test_reliability.py")),
    "controllers": (("python/antisway/controllers.py",), ("test_controllers.py",)),
}
#: mutant name -> {"change": ..., "reason": ...}: the survivors that are equivalent.
EQUIVALENT_FILE = ROOT / "docs" / "mutation_equivalent.toml"
#: mutmut's statuses that count as killed: a failing test, pytest's internal error, a timeout.
KILLED = ("killed", "timeout", "segfault")


def _core_extension() -> Path:
    site = Path(sysconfig.get_paths()["platlib"])
    found = sorted(glob.glob(str(site / "antisway" / "_core*.so")))
    if not found:
        raise SystemExit("antisway._core is not installed in this Python (run `make install`)")
    return Path(found[0])


def _scratch(work: Path, modules: Tuple[str, ...], tests: Tuple[str, ...]) -> None:
    """The package as ``src/antisway`` (mutmut's layout) with ``_core`` beside it, the tests, and a
    pyproject.toml with the project's pytest options and this group's mutmut section."""
    if work.exists():
        shutil.rmtree(work)
    shutil.copytree(ROOT / "python" / "antisway", work / "src" / "antisway", ignore=shutil.ignore_patterns("__pycache__"))
    shutil.copy2(_core_extension(), work / "src" / "antisway")
    shutil.copytree(ROOT / "tests" / "python", work / "tests" / "python", ignore=shutil.ignore_patterns("__pycache__"))
    shutil.copytree(ROOT / "docs", work / "docs")
    only = [m.replace("python/antisway/", "src/antisway/") for m in modules]
    py = ROOT / "pyproject.toml"
    pytest_section = py.read_text().split("[tool.pytest.ini_options]", 1)[1].split("\n[", 1)[0]
    (work / "pyproject.toml").write_text(
        "[tool.pytest.ini_options]" + pytest_section.replace('testpaths = ["tests/python"]', "") + "\n"
        "[tool.mutmut]\n"
        'source_paths = ["src/"]\n'
        f"only_mutate = {json.dumps(only)}\n"
        'also_copy = ["docs/"]\n'
        f"pytest_add_cli_args_test_selection = {json.dumps([f'tests/python/{t}' for t in tests])}\n")


def _results(work: Path) -> Dict[str, str]:
    """mutant name -> status, from mutmut's own bookkeeping (the .meta file of each module)."""
    from mutmut.stats import status_by_exit_code

    out: Dict[str, str] = {}
    for meta in sorted((work / "mutants").rglob("*.meta")):
        for key, code in json.loads(meta.read_text())["exit_code_by_key"].items():
            out[key] = status_by_exit_code.get(code, f"exit code {code}")
    return out


_DIFFS = ("import json, sys\nfrom mutmut.mutation.diff_apply import get_diff_for_mutant\n"
          "print(json.dumps({k: get_diff_for_mutant(k) for k in sys.argv[1:]}))")


def _mutmut(python: str) -> str:
    return str(Path(python).parent / "mutmut")


def run_group(name: str, work_root: Path, python: str, collect: bool = False, diffs_too: bool = True) -> Dict[str, object]:
    modules, tests = GROUPS[name]
    work = work_root / name
    env = dict(os.environ, PYTHONDONTWRITEBYTECODE="1")
    env.pop("PYTHONPATH", None)
    t0 = time.monotonic()
    if not collect:
        _scratch(work, modules, tests)
        with open(work_root / f"{name}.log", "w") as log:
            # the console script, not ``python -m mutmut``: the trampolines import mutmut.__main__,
            # which must be the module already running (else it sets the start method twice)
            subprocess.run([_mutmut(python), "run", "--max-children", str(os.cpu_count() or 2)], cwd=work, env=env,
                           stdout=log, stderr=subprocess.STDOUT, check=False)
    st = _results(work)
    again = [] if collect else sorted(k for k, s in st.items() if s == "suspicious")
    if again:
        # "suspicious": mutmut's worker raised outside the tests (seen under load, 6 of 1299 once,
        # each killed when run again): neither a kill nor a survivor, so run those once more
        with open(work_root / f"{name}.log", "a") as log:
            subprocess.run([_mutmut(python), "run", "--max-children", str(os.cpu_count() or 2), *again], cwd=work,
                           env=env, stdout=log, stderr=subprocess.STDOUT, check=False)
        st = _results(work)
    seconds = time.monotonic() - t0
    killed = sorted(k for k, s in st.items() if s in KILLED)
    pending = sorted(k for k, s in st.items() if s == "not checked")
    survived = sorted(k for k, s in st.items() if s not in KILLED and s != "not checked")
    listed = tomllib.loads(EQUIVALENT_FILE.read_text()) if EQUIVALENT_FILE.exists() else {}
    equivalent = [k for k in survived if k in listed]
    diffs = []
    if diffs_too and survived:
        # one process for every diff (``mutmut show`` per survivor takes a second each)
        shown = subprocess.run([python, "-c", _DIFFS, *survived], cwd=work, env=env, capture_output=True, text=True)
        got = json.loads(shown.stdout or "{}")
        diffs = [f"## {name}: {key} ({st[key]}, {'equivalent' if key in listed else 'open'})\n"
                 f"{got.get(key, shown.stderr[-500:]).strip()}\n" for key in survived]
    return {"modules": list(modules), "tests": list(tests), "mutants": len(st), "killed": len(killed),
            "survived": len(survived), "equivalent": len(equivalent), "not_checked": len(pending),
            "run_again": again,
            "score_percent": _score(len(killed), len(survived)),
            "score_without_equivalent_percent": _score(len(killed), len(survived) - len(equivalent)),
            "seconds": round(seconds, 1), "survivors": {k: st[k] for k in survived},
            "open": [k for k in survived if k not in listed], "_diffs": diffs}


def _score(killed: int, survived: int) -> float:
    return round(100.0 * killed / max(1, killed + survived), 1)


def main(argv: Optional[List[str]] = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--out", type=Path, default=ROOT / "out" / "mutation")
    ap.add_argument("--work", type=Path, default=ROOT / "build" / "mutation" / "py")
    ap.add_argument("--groups", default=",".join(GROUPS), help=f"comma-separated, of {', '.join(GROUPS)}")
    ap.add_argument("--collect", action="store_true", help="only read the results of an earlier (or interrupted) run")
    ap.add_argument("--no-diffs", action="store_true", help="list the survivors without their diffs")
    args = ap.parse_args(argv)
    args.out.mkdir(parents=True, exist_ok=True)
    args.work.mkdir(parents=True, exist_ok=True)
    t0 = time.monotonic()
    groups = {}
    diffs: List[str] = []
    for name in args.groups.split(","):
        g = run_group(name, args.work, sys.executable, args.collect, not args.no_diffs)
        diffs += g.pop("_diffs")
        groups[name] = g
        print(f"{name}: {g['killed']} of {g['killed'] + g['survived']} killed ({g['score_percent']} %; "
              f"{g['equivalent']} survivors equivalent, {g['score_without_equivalent_percent']} % of the rest), "
              f"{g['seconds']:.0f} s", flush=True)
    killed = sum(g["killed"] for g in groups.values())
    survived = sum(g["survived"] for g in groups.values())
    equivalent = sum(g["equivalent"] for g in groups.values())
    report = {"tool": subprocess.run([sys.executable, "-m", "mutmut", "--version"], capture_output=True,
                                     text=True).stdout.strip(),
              "killed": killed, "survived": survived, "equivalent": equivalent,
              "score_percent": _score(killed, survived),
              "score_without_equivalent_percent": _score(killed, survived - equivalent),
              "seconds": round(time.monotonic() - t0, 1), "groups": groups}
    (args.out / "python.json").write_text(json.dumps(report, indent=1) + "\n")
    (args.out / "python_survivors.txt").write_text("\n".join(diffs))
    print(f"Python: {killed} of {killed + survived} mutants killed ({report['score_percent']} %); "
          f"{report['seconds']:.0f} s")
    return 0


if __name__ == "__main__":
    sys.exit(main())
