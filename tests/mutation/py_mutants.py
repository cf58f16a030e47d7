#!/usr/bin/env python3
"""Mutation testing of the Python package (every module of python/antisway), with mutmut
(requirements-mutation.txt).

Two ways to run (docs/mutation.md):

* ``--sample N --seed S`` (what ``make mutation-py`` runs): every mutant of every module is
  generated once, N of them are drawn (the N whose SHA-256 of ``S:name`` is smallest, so the
  draw is reproducible and a module's edit changes it by that module's mutants only), and the
  drawn mutants of each module run against that module's tests (:func:`tests_of`), in that
  module's own scratch copy. The score is given per module and in total.
* ``--groups``: the four groups below, every mutant of each (the earlier measurements).

Run by ``make mutation`` (docs/reliability.md, "Mutation testing"). Each group (or module) is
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
import hashlib
import json
import os
import shutil
import subprocess
import sys
import sysconfig
import time
import tomllib
from pathlib import Path
from typing import Callable, Dict, List, Optional, Tuple

ROOT = Path(__file__).resolve().parents[2]

#: group -> (the modules mutated, the tests run against each mutant).
GROUPS: Dict[str, Tuple[Tuple[str, ...], Tuple[str, ...]]] = {
    "metrics": (("python/antisway/metrics.py",),
                ("test_metrics.py", "test_claims.py", "test_targets.py")),
    "claims": (("python/antisway/experiments/claims.py",), ("test_claims.py",)),
    "scenario_file": (("python/antisway/scenario_file.py", "python/antisway/_scenario_tables.py"),
                      ("test_scenarios.py", "test_scenario_schema.py", "test_scenario_file.py",
                       "test_scenario_file_messages.py")),
    "controllers": (("python/antisway/controllers.py",), ("test_controllers.py",)),
}
#: modules whose tests are not named after them (path below python/antisway -> test files).
OWN_TESTS: Dict[str, Tuple[str, ...]] = {
    "__init__.py": ("test_imports.py",),
    "experiments/__init__.py": ("test_imports.py",),
    "_interrupt.py": ("test_cli_run.py", "test_cli_campaign.py", "test_cli_tune.py"),
    "_sensing_tables.py": ("test_sensing.py",),
    "experiments/compare_runs.py": ("test_cli_compare.py",),
    "experiments/report.py": ("test_cli_run.py",),
    "experiments/shaping.py": ("test_input_shaping.py",),
    "simulation.py": ("test_results.py",),
    "stability.py": ("test_metrics.py", "test_results.py"),
}
#: mutant name -> {"change": ..., "reason": ...}: the survivors that are equivalent.
EQUIVALENT_FILE = ROOT / "docs" / "mutation_equivalent.toml"
#: mutmut's statuses that count as killed: a failing test, pytest's internal error, a timeout.
KILLED = ("killed", "timeout", "segfault")
#: the longest run of a module's tests against one mutant that only its import reaches
UNREACHED_TIMEOUT_S = 900


def _core_extension() -> Path:
    site = Path(sysconfig.get_paths()["platlib"])
    found = sorted(glob.glob(str(site / "antisway" / "_core*.so")))
    if not found:
        raise SystemExit("antisway._core is not installed in this Python (run `make install`)")
    return Path(found[0])


def modules() -> List[str]:
    """Every module of the package, as a path from the repository's root."""
    return sorted(p.relative_to(ROOT).as_posix() for p in (ROOT / "python" / "antisway").rglob("*.py"))


def tests_of(module: str) -> Tuple[str, ...]:
    """The test files of a module: ``test_STEM.py`` and ``test_STEM_*.py`` (STEM without a
    leading underscore), ``test_cli_VERB.py`` for ``cli/VERB.py`` and ``test_cli.py`` for the
    CLI's shared parts, the tests of its group above; failing all of those, every test file
    that imports it."""
    tests_dir = ROOT / "tests" / "python"
    rel = module.removeprefix("python/antisway/")
    stem = Path(rel).stem.lstrip("_")
    dotted = ("antisway." + rel.removesuffix(".py").replace("/", ".")).removesuffix(".__init__")
    parent, _, leaf = dotted.rpartition(".")
    needles = (dotted, f"from {parent} import {leaf}")
    if rel.startswith("cli/") and stem in ("init__", "main__", "common"):
        names = ["test_cli.py"]
    elif rel.startswith("cli/"):
        verb = stem.split("_")[0]
        names = [n for n in (f"test_cli_{stem}.py", f"test_cli_{verb}.py") if (tests_dir / n).exists()]
        if not names:  # the verb's tests are in the files of what it runs: those whose command lines start with it
            names = sorted(p.name for p in tests_dir.glob("test_*.py") if f'(["{verb}"' in p.read_text())
        # test_cli.py (the shared parts; a full `antisway run` and a dask scheduler: the slowest
        # file a CLI module is given) only for a verb it names
        if f'"{verb}"' in (tests_dir / "test_cli.py").read_text():
            names.append("test_cli.py")
    else:
        names = [f"test_{stem}.py", f"test_{stem}s.py"] + sorted(p.name for p in tests_dir.glob(f"test_{stem}_*.py"))
        if "/" in rel:  # a subpackage's module: a test file named after its stem may be another module's
            # (test_report.py is experiments/report.py's, not identification/report.py's)
            names = [n for n in names if (tests_dir / n).exists() and any(k in (tests_dir / n).read_text()
                                                                          for k in needles)]
    for group_modules, group_tests in GROUPS.values():
        if module in group_modules:
            names += list(group_tests)
    names += list(OWN_TESTS.get(rel, ()))
    found = tuple(dict.fromkeys(n for n in names if (tests_dir / n).exists()))
    if found:
        return found
    return tuple(sorted(p.name for p in tests_dir.glob("test_*.py") if any(n in p.read_text() for n in needles)))


def _scratch(work: Path, modules: Tuple[str, ...], tests: Tuple[str, ...], reuse: bool = False) -> None:
    """The package as ``src/antisway`` (mutmut's layout) with ``_core`` beside it, the tests, and a
    pyproject.toml with the project's pytest options and this group's mutmut section.

    ``reuse``: an earlier scratch of the same module is refreshed in place instead of made anew, so
    that mutmut keeps what it measured there (which tests reach which function: its stats run, one
    run of all the module's tests) and measures again only the test files that changed
    (mutmut compares their hashes; copies keep the files' times, so an unchanged source is not
    mutated again)."""
    if work.exists() and not reuse:
        shutil.rmtree(work)
    keep = dict(dirs_exist_ok=True, ignore=shutil.ignore_patterns("__pycache__"))
    shutil.copytree(ROOT / "python" / "antisway", work / "src" / "antisway", **keep)
    shutil.copy2(_core_extension(), work / "src" / "antisway")
    fmus = _core_extension().parent / "fmu"  # the built FMUs, installed beside the package's modules
    if fmus.is_dir():
        shutil.copytree(fmus, work / "src" / "antisway" / "fmu", dirs_exist_ok=True)
    shutil.copytree(ROOT / "tests" / "python", work / "tests" / "python", **keep)
    shutil.copytree(ROOT / "docs", work / "docs", dirs_exist_ok=True)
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


def _results(work: Path, names: Tuple[str, ...] | List[str] = ()) -> Dict[str, str]:
    """mutant name -> status, from mutmut's own bookkeeping (the .meta file of each module); only
    the mutants ``names`` when given."""
    from mutmut.stats import status_by_exit_code

    out: Dict[str, str] = {}
    for meta in sorted((work / "mutants").rglob("*.meta")):
        for key, code in json.loads(meta.read_text())["exit_code_by_key"].items():
            if not names or key in names:
                out[key] = status_by_exit_code.get(code, f"exit code {code}")
    return out


_DIFFS = ("import json, sys\nfrom mutmut.mutation.diff_apply import get_diff_for_mutant\n"
          "print(json.dumps({k: get_diff_for_mutant(k) for k in sys.argv[1:]}))")


def _mutmut(python: str) -> List[str]:
    """``mutmut`` as its console script runs it (``mutmut.__main__.cli``, imported: the trampolines
    import mutmut.__main__, which must be the module already running, else it sets the start
    method twice), with :data:`_RUN`'s change."""
    return [python, "-c", _RUN]


#: mutmut's console script, with its clean run skipped after a full statistics run in the same
#: process. mutmut runs every test of the selection without a mutant for its statistics and stops
#: on any failure (``run_stats_collection``: exit 1), then runs the tests that reach the drawn
#: mutants once more without a mutant, only to gate the run (``run_clean_tests``): on the same
#: sources a second pass that cannot fail where the first passed. It was 21 of the 69 minutes of
#: the 50-mutant ``--together`` run of 25 Dec, session 9 (docs/mutation.md). When the statistics
#: are loaded (``--reuse``, ``--recheck``: only changed tests re-run) the clean run runs as before.
#: Each phase's time goes to the run's log.
_RUN = """import sys, time
import mutmut.__main__ as mm

full_stats = []
stats_collection, make_runner = mm.run_stats_collection, mm.get_mutant_runner


def timed_stats(runner, tests=None):
    t0 = time.monotonic()
    stats_collection(runner, tests)
    print(f"py_mutants: statistics run of {len(tests) if tests else 'all'} tests: "
          f"{time.monotonic() - t0:.0f} s", file=sys.__stderr__, flush=True)
    if not tests:
        full_stats.append(True)


def gated_runner(*args, **kwargs):
    runner = make_runner(*args, **kwargs)
    clean_tests = runner.run_clean_tests

    def gated_clean_tests(tests):
        tests = list(tests)
        if full_stats:
            took = sum(mm.state().duration_by_test.get(t, 0.0) for t in tests)
            print(f"py_mutants: clean run of {len(tests)} tests skipped (passed in this run's statistics run, "
                  f"{took:.0f} s there)", file=sys.__stderr__, flush=True)
            return 0
        t0 = time.monotonic()
        code = clean_tests(tests=tests)
        print(f"py_mutants: clean run of {len(tests)} tests: {time.monotonic() - t0:.0f} s",
              file=sys.__stderr__, flush=True)
        return code

    runner.run_clean_tests = gated_clean_tests
    return runner


mm.run_stats_collection, mm.get_mutant_runner = timed_stats, gated_runner
sys.exit(mm.cli())
"""


_GENERATE = ("import os\nfrom mutmut.__main__ import create_mutants\n"
             "from mutmut.configuration import config, get_mutants_dir\n"
             "from mutmut.utils.file_utils import copy_also_copy_files, copy_src_dir, setup_source_paths\n"
             "config()\nos.makedirs(get_mutants_dir(), exist_ok=True)\n"
             "copy_src_dir()\ncopy_also_copy_files()\nsetup_source_paths()\ncreate_mutants(os.cpu_count() or 2)\n")


def every_mutant(work_root: Path, python: str) -> Dict[str, List[str]]:
    """module -> the names of all its mutants, generated (not run) in one scratch of every module."""
    work = work_root / "all"
    _scratch(work, tuple(modules()), ())
    subprocess.run([python, "-c", _GENERATE], cwd=work, env=_env(), check=True, stdout=subprocess.DEVNULL)
    out: Dict[str, List[str]] = {}
    for meta in sorted((work / "mutants" / "src").rglob("*.py.meta")):
        module = "python/" + meta.relative_to(work / "mutants" / "src").as_posix().removesuffix(".meta")
        out[module] = sorted(json.loads(meta.read_text())["exit_code_by_key"])
    return out


def draw(mutants: Dict[str, List[str]], seed: int, count: int) -> Dict[str, List[str]]:
    """The ``count`` mutants whose SHA-256 of ``seed:name`` is smallest, by module. A mutant's
    name is its function's and its number in that function, so an edit of one function changes
    the draw by that function's mutants only."""
    rank = sorted((hashlib.sha256(f"{seed}:{name}".encode()).hexdigest(), module, name)
                  for module, names in mutants.items() for name in names)
    out: Dict[str, List[str]] = {}
    for _, module, name in rank[:count]:
        out.setdefault(module, []).append(name)
    return {m: sorted(v) for m, v in sorted(out.items())}


def _env() -> Dict[str, str]:
    env = dict(os.environ, PYTHONDONTWRITEBYTECODE="1")
    env.pop("PYTHONPATH", None)
    return env


def run_group(name: str, work_root: Path, python: str, collect: bool = False, diffs_too: bool = True) -> Dict[str, object]:
    """Every mutant of one of :data:`GROUPS` against its tests."""
    group_modules, tests = GROUPS[name]
    return run_set(name, group_modules, tests, work_root / name, python, collect=collect, diffs_too=diffs_too)


def run_module(module: str, names: List[str], work_root: Path, python: str, collect: bool = False,
               diffs_too: bool = True, earlier: Optional[Dict[str, str]] = None, reuse: bool = False) -> Dict[str, object]:
    """The drawn mutants of one module against the tests of that module. ``earlier`` (a recheck):
    the outcomes of an earlier run of this draw, name -> status; only the mutants it lists as
    survived run again (in the earlier scratch, reused), the others keep their outcome."""
    tests = tests_of(module)
    label = module.removeprefix("python/antisway/")
    kept = {n: s for n, s in (earlier or {}).items() if n in names and s in KILLED}
    names = [n for n in names if n not in kept]
    if not tests:  # nothing to run: each drawn mutant survives
        return _outcome(label, (module,), tests, work_root, python,
                        {**kept, **{n: "no tests of its module" for n in names}}, [], 0.0, False)
    if not names:
        return _outcome(label, (module,), tests, work_root, python, kept, [], 0.0, False)
    return run_set(label, (module,), tests, work_root / "sample" / label.replace("/", "."), python, names,
                   collect, diffs_too, kept, reuse=reuse or earlier is not None)


def run_set(label: str, mutated: Tuple[str, ...], tests: Tuple[str, ...], work: Path, python: str,
            names: Tuple[str, ...] | List[str] = (), collect: bool = False, diffs_too: bool = True,
            kept: Optional[Dict[str, str]] = None, reuse: bool = False) -> Dict[str, object]:
    """Run mutmut in the scratch ``work`` over ``mutated`` (only the mutants ``names`` when given);
    ``kept``: outcomes of other mutants of the same draw, counted as they are."""
    t0 = time.monotonic()
    st, again, unreached = _run_mutmut(mutated, tests, work, python, names, collect, reuse, lambda name: tests)
    return _outcome(label, mutated, tests, work, python, {**(kept or {}), **st}, again, time.monotonic() - t0,
                    diffs_too, unreached)


def _run_mutmut(mutated: Tuple[str, ...], tests: Tuple[str, ...], work: Path, python: str,
                names: Tuple[str, ...] | List[str], collect: bool, reuse: bool,
                tests_at_import: Callable[[str], Tuple[str, ...]]) -> Tuple[Dict[str, str], List[str], List[str]]:
    """mutmut over ``mutated`` in the scratch ``work`` against ``tests``: each mutant's status, the
    mutants run a second time (suspicious) and those run by the driver (import-time code, each
    against ``tests_at_import(name)``)."""
    env = _env()
    log_path = work.parent / f"{work.name}.log"
    if not collect:
        _scratch(work, mutated, tests, reuse)
        with open(log_path, "w") as log:
            subprocess.run([*_mutmut(python), "run", "--max-children", str(os.cpu_count() or 2), *names], cwd=work,
                           env=env, stdout=log, stderr=subprocess.STDOUT, check=False)
    st = _results(work, names)
    again = [] if collect else sorted(k for k, s in st.items() if s == "suspicious")
    if again:
        # "suspicious": mutmut's worker raised outside the tests (seen under load, 6 of 1299 once,
        # each killed when run again): neither a kill nor a survivor, so run those once more
        with open(log_path, "a") as log:
            subprocess.run([*_mutmut(python), "run", "--max-children", str(os.cpu_count() or 2), *again], cwd=work,
                           env=env, stdout=log, stderr=subprocess.STDOUT, check=False)
        st = _results(work, names)
    # "not checked" after mutmut's run: it stopped early, no test of the selection reaching any mutant
    unreached = [] if collect else sorted(k for k, s in st.items() if s in ("no tests", "not checked"))
    by_tests: Dict[Tuple[str, ...], List[str]] = {}
    for name in unreached:
        by_tests.setdefault(tests_at_import(name), []).append(name)
    for its_tests, its_names in by_tests.items():
        st.update(_run_unreached(work, its_tests, python, its_names, log_path))
    return st, again, unreached


def tests_together(modules_drawn: Tuple[str, ...] | List[str]) -> Tuple[str, ...]:
    """The test files a :func:`run_together` scratch runs: every file of every drawn module
    (:func:`tests_of`), each once, in the modules' order."""
    return tuple(dict.fromkeys(t for m in modules_drawn for t in tests_of(m)))


def run_together(drawn: Dict[str, List[str]], work_root: Path, python: str, collect: bool = False,
                 diffs_too: bool = True, reuse: bool = False, own_too: bool = False) -> Dict[str, Dict[str, object]]:
    """Every drawn mutant in ONE scratch of all the drawn modules, against the union of their
    modules' test files (:func:`tests_of`). mutmut's statistics (one run of that union) give each
    mutant every test of the union that calls its function, whichever module's file the test is
    in: a module's own files miss the tests of the commands that run it (a report written by
    ``antisway campaign``, a figure drawn by ``antisway run``). One generation of the mutants and
    one statistics run for the whole draw instead of one per module. The parts are per module;
    their ``seconds`` are 0 (the run's time is the report's). ``own_too``: each part also says
    which of its kills its own module's files make (:func:`own_files_outcomes`)."""
    modules_drawn = tuple(drawn)
    tests = tests_together(modules_drawn)
    names = [n for m in modules_drawn for n in drawn[m]]
    module_of = {n: m for m in modules_drawn for n in drawn[m]}
    work = work_root / "together"
    st, again, unreached = _run_mutmut(modules_drawn, tests, work, python, names, collect, reuse,
                                       lambda name: tests_of(module_of[name]))
    own = own_files_outcomes(work, drawn, st, python, unreached) if own_too else {}
    parts = {}
    for m in modules_drawn:
        part = _outcome(m.removeprefix("python/antisway/"), (m,), tests, work, python,
                        {n: s for n, s in st.items() if module_of.get(n) == m}, [n for n in again if module_of[n] == m],
                        0.0, diffs_too, [n for n in unreached if module_of[n] == m])
        if own_too:
            part["own_files_outcomes"] = {n: own.get(n, st.get(n, "not run")) for n in drawn[m]}
            part["killed_by_own_files"] = sum(own.get(n) == "killed" for n in drawn[m])
        parts[m.removeprefix("python/antisway/")] = part
    return parts


def _run_unreached(work: Path, tests: Tuple[str, ...], python: str, names: List[str], log_path: Path) -> Dict[str, str]:
    """Mutants of functions that mutmut saw no test call: those that run only while the module is
    imported (tables built at import), since mutmut forgets what runs during collection. mutmut
    does not run them; here each runs against all of its module's tests, in the scratch mutmut
    made, with the mutant active from the start (MUTANT_UNDER_TEST, which mutmut's trampolines
    read at import), after one clean run that must pass. A failing or erroring test, or a
    package that no longer imports, kills it."""
    cwd = work / "mutants"
    argv = [python, "-m", "pytest", "-x", "-q", "-p", "no:cacheprovider", "-p", "no:randomly", "--rootdir=.",
            *[f"tests/python/{t}" for t in tests]]
    env = dict(_env(), PYTHONPATH=str(cwd / "src"))
    out: Dict[str, str] = {}
    with open(log_path, "a") as log:
        log.write(f"\nrunning {len(names)} mutant(s) no test reached at test time (import-time code)\n")
        log.flush()
        # the tests pass without a mutant (else a failure would be the load's or the suite's, not a kill)
        clean = subprocess.run(argv, cwd=cwd, env=dict(env, MUTANT_UNDER_TEST=""), stdout=log, stderr=subprocess.STDOUT)
        if clean.returncode != 0:
            log.write(f"the tests fail without a mutant (pytest exit {clean.returncode}): outcomes left as they are\n")
            return out
        for name in names:
            try:
                code = subprocess.run(argv, cwd=cwd, env=dict(env, MUTANT_UNDER_TEST=name), stdout=log,
                                      stderr=subprocess.STDOUT, timeout=UNREACHED_TIMEOUT_S).returncode
            except subprocess.TimeoutExpired:
                out[name] = "timeout"
                continue
            # 0: every test passed; 5: none collected; anything else is a failure, an error in
            # collection or a conftest that no longer imports (pytest's 1 to 4)
            out[name] = "survived" if code in (0, 5) else "killed"
            log.write(f"{name}: pytest exit {code} -> {out[name]}\n")
    return out


def own_files_outcomes(work: Path, drawn: Dict[str, List[str]], outcomes: Dict[str, str], python: str,
                       ran_at_import: Tuple[str, ...] | List[str] = ()) -> Dict[str, str]:
    """What each mutant killed in a :func:`run_together` scratch would have been against its own
    module's files only (one scratch per module, the harness without ``--together``): the tests
    mutmut's statistics found calling its function, kept if they are in :func:`tests_of` its
    module, run fastest first until one fails (pytest ``-x``, the mutant active from the start).
    None left: all of its module's files, as the harness then does. The mutants the union did not
    kill, and those run at import (against their own files already), are not run again."""
    stats = json.loads((work / "mutants" / "mutmut-stats.json").read_text())
    reach, duration = stats["tests_by_mangled_function_name"], stats["duration_by_test"]
    cwd = work / "mutants"
    env = dict(_env(), PYTHONPATH=str(cwd / "src"))
    out: Dict[str, str] = {}
    with open(work.parent / f"{work.name}.own.log", "w") as log:
        for module, names in drawn.items():
            own = tuple(f"tests/python/{t}" for t in tests_of(module))
            for name in names:
                if outcomes.get(name) not in KILLED or name in ran_at_import:
                    continue  # not killed by the union, or run against its own files already
                tests = sorted((t for t in reach.get(name.rpartition("__mutmut_")[0], ()) if t.startswith(own)),
                               key=lambda t: duration.get(t, 0.0))
                if not tests:  # as the harness does then (_run_unreached): all of its files, the mutant active
                    tests = list(own)
                argv = [python, "-m", "pytest", "-x", "-q", "-p", "no:cacheprovider", "-p", "no:randomly",
                        "--rootdir=.", *tests]
                try:
                    code = subprocess.run(argv, cwd=cwd, env=dict(env, MUTANT_UNDER_TEST=name), stdout=log,
                                          stderr=subprocess.STDOUT, timeout=UNREACHED_TIMEOUT_S).returncode
                except subprocess.TimeoutExpired:
                    code = -1
                out[name] = "survived" if code in (0, 5) else "killed"
                log.write(f"{name}: {len(tests)} test(s) of its module's files, pytest exit {code} -> {out[name]}\n")
                log.flush()
    return out


def _outcome(label: str, mutated: Tuple[str, ...], tests: Tuple[str, ...], work: Path, python: str,
             st: Dict[str, str], again: List[str], seconds: float, diffs_too: bool,
             unreached: Tuple[str, ...] | List[str] = ()) -> Dict[str, object]:
    """The counts, scores and survivors (with their diffs) of one scratch's results ``st``."""
    killed = sorted(k for k, s in st.items() if s in KILLED)
    pending = sorted(k for k, s in st.items() if s == "not checked")
    survived = sorted(k for k, s in st.items() if s not in KILLED and s != "not checked")
    listed = tomllib.loads(EQUIVALENT_FILE.read_text()) if EQUIVALENT_FILE.exists() else {}
    equivalent = [k for k in survived if k in listed]
    diffs = []
    if diffs_too and survived:
        # one process for every diff (``mutmut show`` per survivor takes a second each)
        shown = subprocess.run([python, "-c", _DIFFS, *survived], cwd=work, env=_env(), capture_output=True, text=True)
        got = json.loads(shown.stdout or "{}")
        diffs = [f"## {label}: {key} ({st[key]}, {'equivalent' if key in listed else 'open'})\n"
                 f"{got.get(key, shown.stderr[-500:]).strip()}\n" for key in survived]
    return {"modules": list(mutated), "tests": list(tests), "mutants": len(st), "killed": len(killed),
            "survived": len(survived), "equivalent": len(equivalent), "not_checked": len(pending),
            "run_again": again, "run_at_import": list(unreached),
            "score_percent": _score(len(killed), len(survived)),
            "score_without_equivalent_percent": _score(len(killed), len(survived) - len(equivalent)),
            "seconds": round(seconds, 1), "outcomes": dict(sorted(st.items())), "survivors": {k: st[k] for k in survived},
            "open": [k for k in survived if k not in listed], "_diffs": diffs}


def _score(killed: int, survived: int) -> float:
    return round(100.0 * killed / max(1, killed + survived), 1)


def main(argv: Optional[List[str]] = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--out", type=Path, default=ROOT / "out" / "mutation")
    ap.add_argument("--work", type=Path, default=ROOT / "build" / "mutation" / "py")
    ap.add_argument("--sample", type=int, metavar="N",
                    help="draw N mutants from every module of the package (instead of --groups)")
    ap.add_argument("--seed", type=int, default=1, help="the draw's seed (with --sample)")
    ap.add_argument("--groups", default=",".join(GROUPS), help=f"comma-separated, of {', '.join(GROUPS)}")
    ap.add_argument("--list", action="store_true", help="print each module's tests (and, with --sample, its "
                    "drawn mutants) and stop")
    ap.add_argument("--collect", action="store_true", help="only read the results of an earlier (or interrupted) run")
    ap.add_argument("--no-diffs", action="store_true", help="list the survivors without their diffs")
    ap.add_argument("--only", metavar="NAME,NAME",
                    help="run only these mutants (mutmut names), each against its module's tests: a training "
                    "run over an earlier draw's survivors, never a measurement")
    ap.add_argument("--reuse", action="store_true",
                    help="refresh each module's scratch copy of an earlier run instead of making it anew: mutmut "
                    "then runs its test statistics again only for the test files that changed (training runs; a "
                    "measurement starts from empty scratch copies)")
    ap.add_argument("--recheck", type=Path, metavar="PYTHON_JSON",
                    help="with --sample: run again only the survivors of that earlier run of the same draw (in its "
                    "scratch copies, whose test statistics mutmut keeps) and keep its other outcomes")
    ap.add_argument("--together", action="store_true",
                    help="with --sample or --only: every drawn mutant in one scratch of all the drawn modules, each "
                    "against the tests of the union of their modules' test files that call its function "
                    "(run_together), instead of one scratch per module against that module's files")
    ap.add_argument("--own-files-too", action="store_true",
                    help="with --together: also run each mutant the union killed against its own module's files "
                    "only, as the harness without --together would (own_files_outcomes)")
    args = ap.parse_args(argv)
    if args.sample is not None and args.sample < 1:
        ap.error(f"--sample must be an integer >= 1, got {args.sample}")
    if args.together and (args.recheck or (args.sample is None and not args.only)):
        ap.error("--together is for --sample or --only, and not with --recheck")
    args.out.mkdir(parents=True, exist_ok=True)
    args.work.mkdir(parents=True, exist_ok=True)
    t0 = time.monotonic()
    if args.only and (args.sample is not None or args.recheck):
        ap.error("--only is a run of its own: not with --sample or --recheck")
    if args.recheck and args.sample is None:
        ap.error("--recheck needs the --sample and --seed of the run it rechecks")
    if args.sample is None and not args.only:
        if args.list:
            return _list({m: [] for ms, _ in GROUPS.values() for m in ms})
        jobs = [(name, lambda n=name: run_group(n, args.work, sys.executable, args.collect, not args.no_diffs))
                for name in args.groups.split(",")]
    else:
        drawn = jobs_drawn = _drawn(args)
        if args.list:
            return _list(drawn)
        earlier = _earlier_outcomes(args, drawn) if args.recheck else {}
        if args.together:
            parts = run_together(drawn, args.work, sys.executable, args.collect, not args.no_diffs, args.reuse,
                                 args.own_files_too)
            jobs = [(m, lambda g=g: g) for m, g in parts.items()]
        else:
            jobs = [(m.removeprefix("python/antisway/"),
                     lambda m=m, n=n: run_module(m, n, args.work, sys.executable, args.collect, not args.no_diffs,
                                                 earlier.get(m) if args.recheck else None, args.reuse))
                    for m, n in drawn.items()]
    parts, diffs = _run_jobs(jobs)
    report = _report(parts, time.monotonic() - t0)
    if args.sample is not None:
        report["sample"] = {"count": args.sample, "seed": args.seed,
                            "mutants_in_package": json.loads((args.work / "all.json").read_text())["total"]}
        if args.recheck:
            report["sample"]["recheck_of"] = str(args.recheck)
    if args.only:
        report["only"] = sorted(n for names in jobs_drawn.values() for n in names)
    (args.out / "python.json").write_text(json.dumps(report, indent=1) + "\n")
    (args.out / "python_survivors.txt").write_text("\n".join(diffs))
    print(f"Python: {report['killed']} of {report['killed'] + report['survived']} mutants killed "
          f"({report['score_percent']} %; {report['score_without_equivalent_percent']} % without the equivalent); "
          f"{report['seconds']:.0f} s")
    return 0


def _drawn(args: argparse.Namespace) -> Dict[str, List[str]]:
    """The drawn mutants by module (or the mutants ``--only`` names). Every mutant's name is kept
    in WORK/all.json, generated again (a few minutes) only when a module changed since."""
    listing = args.work / "all.json"
    newest = max(p.stat().st_mtime for p in (ROOT / "python" / "antisway").rglob("*.py"))
    if listing.exists() and (args.collect or listing.stat().st_mtime > newest):  # the sources are unchanged
        every = json.loads(listing.read_text())["mutants"]
    else:
        every = every_mutant(args.work, sys.executable)
        listing.write_text(json.dumps({"total": sum(map(len, every.values())), "mutants": every}, indent=1) + "\n")
    if args.only:
        wanted = [n.strip() for n in args.only.split(",") if n.strip()]
        unknown = sorted(set(wanted) - {n for names in every.values() for n in names})
        if unknown:
            raise SystemExit(f"--only: not a mutant of today's sources: {', '.join(unknown)}")
        return {m: sorted(n for n in names if n in wanted) for m, names in sorted(every.items())
                if any(n in wanted for n in names)}
    return draw(every, args.seed, args.sample)


def _earlier_outcomes(args: argparse.Namespace, drawn: Dict[str, List[str]]) -> Dict[str, Dict[str, str]]:
    """module -> name -> status in the earlier run ``args.recheck`` of the same draw (a module it
    did not run, or ran over other mutants, gets nothing: all its mutants run)."""
    report = json.loads(args.recheck.read_text())
    sample = report.get("sample", {})
    if (sample.get("count"), sample.get("seed")) != (args.sample, args.seed):
        raise SystemExit(f"--recheck {args.recheck}: that run drew --sample {sample.get('count')} --seed "
                         f"{sample.get('seed')}, not --sample {args.sample} --seed {args.seed}")
    out: Dict[str, Dict[str, str]] = {}
    for module, names in drawn.items():
        part = report["groups"].get(module.removeprefix("python/antisway/"))
        if part is None or part["mutants"] != len(names) or part["not_checked"]:
            continue
        # runs before the outcomes were kept by name listed only the survivors: the rest were killed
        out[module] = part.get("outcomes") or {n: part["survivors"].get(n, "killed") for n in names}
    return out


def _list(drawn: Dict[str, List[str]]) -> int:
    for module in sorted(set(modules()) | set(drawn)):
        print(f"{module}: {', '.join(tests_of(module)) or '(no tests)'}")
        for name in drawn.get(module, []):
            print(f"    {name}")
    return 0


def _run_jobs(jobs: List[Tuple[str, Callable[[], Dict[str, object]]]]) -> Tuple[Dict[str, Dict[str, object]], List[str]]:
    parts: Dict[str, Dict[str, object]] = {}
    diffs: List[str] = []
    for name, job in jobs:
        g = job()
        diffs += g.pop("_diffs")
        parts[name] = g
        unrun = f", {g['not_checked']} NOT RUN (see its log)" if g["not_checked"] else ""
        print(f"{name}: {g['killed']} of {g['killed'] + g['survived']} killed ({g['score_percent']} %; "
              f"{g['equivalent']} survivors equivalent, {g['score_without_equivalent_percent']} % of the rest), "
              f"{g['seconds']:.0f} s{unrun}", flush=True)
    return parts, diffs


def _report(parts: Dict[str, Dict[str, object]], seconds: float) -> Dict[str, object]:
    killed = sum(int(g["killed"]) for g in parts.values())
    survived = sum(int(g["survived"]) for g in parts.values())
    equivalent = sum(int(g["equivalent"]) for g in parts.values())
    return {"tool": subprocess.run([sys.executable, "-m", "mutmut", "--version"], capture_output=True,
                                   text=True).stdout.strip(),
            "killed": killed, "survived": survived, "equivalent": equivalent,
            "not_checked": sum(int(g["not_checked"]) for g in parts.values()),
            "score_percent": _score(killed, survived),
            "score_without_equivalent_percent": _score(killed, survived - equivalent),
            "seconds": round(seconds, 1), "groups": parts}


if __name__ == "__main__":
    sys.exit(main())
