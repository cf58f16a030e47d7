#!/usr/bin/env python3
"""Mutation testing of the C++ core (cpp/src) without mull: a seeded sample of one-token source
mutations, each applied alone to a scratch copy of the sources, rebuilt incrementally in its own
build directory and tested with ctest.

Run by ``make mutation`` (docs/reliability.md, "Mutation testing"). A mutant is *killed* when
ctest fails or times out, *survives* when every test passes, and is *invalid* when it does not
compile (left out of the score). The real sources are never touched: each --parallel slot K has
its copy under ``build/mutation/cpp-src-K``, and every mutated file is written back (even on
Ctrl-C or SIGTERM) before that slot takes the next one.

Writes ``OUT/cpp.json`` (every mutant and its outcome, the score and the run time) and
``OUT/cpp_survivors.txt``.
"""

from __future__ import annotations

import argparse
import hashlib
import json
import os
import queue
import re
import shutil
import signal
import subprocess
import sys
import threading
import time
import tomllib
from concurrent.futures import ThreadPoolExecutor, as_completed
from dataclasses import asdict, dataclass
from pathlib import Path
from typing import Iterator, List, Optional

ROOT = Path(__file__).resolve().parents[2]
#: Survivors classified as equivalent, each with its reason (shared with py_mutants.py).
EQUIVALENT_FILE = ROOT / "docs" / "mutation_equivalent.toml"
#: What the scratch copy needs to configure the library and its C++ tests.
COPY = ("CMakeLists.txt", "cmake", "cpp", "tests/cpp", "docs/configuration.md")

#: One alternative per token, as mutmut does for Python: (regex, replacement). The binary
#: operators need a space on both sides (the code is clang-formatted), so template brackets,
#: unary minus, pointers and stream operators are not matched.
OPERATORS = (
    (r"(?<= )<(?= )", "<="), (r"(?<= )<=(?= )", "<"), (r"(?<= )>(?= )", ">="), (r"(?<= )>=(?= )", ">"),
    (r"(?<= )==(?= )", "!="), (r"(?<= )!=(?= )", "=="),
    (r"(?<= )\+(?= )", "-"), (r"(?<= )-(?= )", "+"), (r"(?<= )\*(?= )", "/"), (r"(?<= )/(?= )", "*"),
    (r"(?<= )&&(?= )", "||"), (r"(?<= )\|\|(?= )", "&&"),
    (r"(?<= )\+=(?= )", "-="), (r"(?<= )-=(?= )", "+="),
    (r"\btrue\b", "false"), (r"\bfalse\b", "true"),
    (r"(?<![\w.])!(?=[\w(])", ""),  # drop a logical not
    (r"(?<![\w.])(\d+\.\d*(?:e[-+]?\d+)?|\d+e[-+]?\d+)(?![\w.])", lambda x: "1.0" if float(x) == 0 else f"({x} * 1.5)"),  # a real constant
    (r"(?<![\w.])([1-9]\d*)(?![\w.'])", r"(\1 + 1)"),  # an integer constant
)


@dataclass
class Mutant:
    """One mutation: where, what, and (after the run) the outcome."""

    id: int
    file: str
    line: int
    col: int
    old: str
    new: str
    site: str = ""  # stable name of the site: see site_name()
    outcome: str = "pending"  # killed | survived | invalid | timeout
    seconds: float = 0.0
    detail: str = ""


def _code_lines(text: str) -> Iterator[tuple]:
    """(line number, line, the mutable span end) with comments and preprocessor lines left out."""
    in_block = False
    for n, line in enumerate(text.splitlines(), 1):
        s = line
        if in_block:
            if "*/" not in s:
                continue
            s = " " * (s.index("*/") + 2) + s[s.index("*/") + 2:]
            in_block = False
        if s.lstrip().startswith("#"):
            continue
        if "/*" in s and "*/" not in s[s.index("/*"):]:
            in_block = True
            s = s[:s.index("/*")]
        cut = s.find("//")
        code = s if cut < 0 else s[:cut]
        # string and char literals are not mutated: blank them (same length)
        code = re.sub(r'"(?:[^"\\]|\\.)*"', lambda m: " " * len(m.group()), code)
        code = re.sub(r"'(?:[^'\\]|\\.)*'", lambda m: " " * len(m.group()), code)
        yield n, line, code


def site_name(file: str, line: str, col: int, old: str, new: str, repeat: int) -> str:
    """A name for a mutation site that edits elsewhere do not change: the file, the line's text
    without its indentation, the column in that text, the mutation, and how many identical
    (text, column, mutation) sites come earlier in the file. Line numbers are left out, so a
    line added above a site keeps the site's name and its place in every seeded sample."""
    text = line.strip()
    offset = col - (len(line) - len(line.lstrip()))
    key = "\0".join((file, text, str(offset), old, new, str(repeat)))
    return hashlib.sha256(key.encode()).hexdigest()[:16]


def candidates(src: Path) -> List[Mutant]:
    """Every mutation site of every .cpp under ``src``, in file and line order."""
    out: List[Mutant] = []
    for f in sorted(src.rglob("*.cpp")):
        rel = f.relative_to(src.parent.parent).as_posix()
        seen: dict = {}
        for n, line, code in _code_lines(f.read_text()):
            if re.match(r"\s*(static_assert|namespace|template|using|case )", code):
                continue
            for pat, rep in OPERATORS:
                for m in re.finditer(pat, code):
                    new = rep(m.group()) if callable(rep) else (m.expand(rep) if "\\" in rep else rep)
                    ident = (line.strip(), m.start() - (len(line) - len(line.lstrip())), m.group(), new)
                    repeat = seen[ident] = seen.get(ident, -1) + 1
                    out.append(Mutant(len(out), rel, n, m.start(), m.group(), new,
                                      site_name(rel, line, m.start(), m.group(), new, repeat)))
    return out


def draw(every: List[Mutant], seed: int, count: int) -> List[Mutant]:
    """The seeded sample: the ``count`` sites whose sha256(seed, site name) is smallest. A site's
    rank depends only on its own name, so a site added or removed elsewhere changes the sample by
    at most that one site (an index-based draw renumbers every later site of every later file)."""
    rank = sorted(every, key=lambda m: hashlib.sha256(f"{seed}:{m.site}".encode()).digest())
    return sorted(rank[:count], key=lambda m: m.id)


def apply(text: str, m: Mutant) -> str:
    lines = text.splitlines(keepends=True)
    ln = lines[m.line - 1]
    assert ln[m.col:m.col + len(m.old)] == m.old, (m, ln)
    lines[m.line - 1] = ln[:m.col] + m.new + ln[m.col + len(m.old):]
    return "".join(lines)


def sync_copy(dest: Path) -> None:
    for part in COPY:
        s, d = ROOT / part, dest / part
        if s.is_dir():
            shutil.copytree(s, d, dirs_exist_ok=True, copy_function=_copy_if_changed)
        else:
            d.parent.mkdir(parents=True, exist_ok=True)
            _copy_if_changed(str(s), str(d))


def _copy_if_changed(s: str, d: str) -> None:
    # Unchanged files keep their mtime, so the incremental build stays incremental.
    if os.path.exists(d) and Path(d).read_bytes() == Path(s).read_bytes():
        return
    shutil.copy2(s, d)


def _end_session(sid: int) -> None:
    """SIGKILL every process left in session ``sid``. ctest, killed at the driver's timeout (its
    ``--repeat until-pass:3`` of a hanging test outlasts it), leaves the test it was running
    behind: on 22 Dec 2026 a mutant's endless loop held a core for 37 min after its outcome was
    recorded, and three tests of other mutants slept on."""
    for entry in Path("/proc").iterdir():
        if not entry.name.isdigit():
            continue
        try:
            # Field 6 of /proc/PID/stat is the session id; the name in field 2 may hold spaces.
            fields = (entry / "stat").read_text().rsplit(")", 1)[1].split()
            if int(fields[3]) == sid:
                os.kill(int(entry.name), signal.SIGKILL)
        except (OSError, ValueError, IndexError):
            pass  # the process ended meanwhile


def run(cmd: List[str], timeout: Optional[float], log: Path, env: Optional[dict] = None) -> tuple:
    t0 = time.monotonic()
    with open(log, "w") as fh:
        p = subprocess.Popen(cmd, stdout=fh, stderr=subprocess.STDOUT, start_new_session=True, env=env)
        try:
            rc = p.wait(timeout=timeout)
        except subprocess.TimeoutExpired:
            rc = None
        # Also after a normal exit: a test ctest's own timeout ended may leave children behind. The
        # session id stays reserved while any process holds it, so no other process is named.
        _end_session(p.pid)
        p.wait()
    return rc, time.monotonic() - t0


def _key(m: Mutant) -> str:
    """The mutant as docs/mutation_equivalent.toml names it: ``file:line:column 'old' -> 'new'``
    (where it was when it was classified; the entry's ``site`` is what is matched)."""
    return f"{m.file}:{m.line}:{m.col + 1} {m.old!r} -> {m.new!r}"


def equivalent_sites() -> dict:
    """Site name -> table name of every C++ mutant docs/mutation_equivalent.toml lists."""
    listed = tomllib.loads(EQUIVALENT_FILE.read_text()) if EQUIVALENT_FILE.exists() else {}
    return {v["site"]: k for k, v in listed.items() if isinstance(v, dict) and "site" in v}


def wilson(k: int, n: int, z: float = 1.959964) -> List[float]:
    """The 95 % Wilson score interval of a proportion k / n, in percent (the sample's score as an
    estimate of the score over every mutation site)."""
    if n == 0:
        return [0.0, 100.0]
    p, d = k / n, 1.0 + z * z / n
    c, h = (p + z * z / (2 * n)) / d, z * ((p * (1 - p) / n + z * z / (4 * n * n)) ** 0.5) / d
    return [round(100.0 * (c - h), 1), round(100.0 * (c + h), 1)]


def write_report(args: argparse.Namespace, every: List[Mutant], sample: List[Mutant], seconds: float) -> dict:
    done = [m for m in sample if m.outcome != "pending"]
    valid = [m for m in done if m.outcome != "invalid"]
    killed = [m for m in valid if m.outcome in ("killed", "timeout")]
    survivors = [m for m in valid if m.outcome == "survived"]
    listed = equivalent_sites()
    equivalent = [m for m in survivors if m.site in listed]
    report = {"tool": "tests/mutation/cpp_mutants.py", "seed": args.seed,
              "files": args.file or "all of cpp/src",
              "excluded": [str(p) for p in args.exclude], "sanitize": args.sanitize,
              "recheck_of": str(args.recheck) if args.recheck else None, "sites": len(every), "sample": len(sample),
              "done": len(done), "valid": len(valid), "killed": len(killed), "survived": len(survivors),
              "invalid": len(done) - len(valid), "equivalent": len(equivalent),
              "score_percent": round(100.0 * len(killed) / len(valid), 1) if valid else 0.0,
              "score_without_equivalent_percent":
                  round(100.0 * len(killed) / (len(valid) - len(equivalent)), 1) if len(valid) > len(equivalent) else 0.0,
              "wilson_95_percent": wilson(len(killed), len(valid)),
              "seconds": round(seconds, 1), "mutants": [asdict(m) for m in sample]}
    (args.out / "cpp.json").write_text(json.dumps(report, indent=1) + "\n")
    (args.out / "cpp_survivors.txt").write_text(
        "".join(f"{m.site} {_key(m)} ({'equivalent' if m.site in listed else 'open'})\n" for m in survivors))
    return report


def main(argv: Optional[List[str]] = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--count", type=int, default=240, help="mutants in the sample (default 240, as make mutation)")
    ap.add_argument("--seed", type=int, default=8484, help="seed of the sample (default 8484, as make mutation)")
    ap.add_argument("--jobs", type=int, default=os.cpu_count() or 2, help="cores to use, shared by the --parallel slots")
    ap.add_argument("--parallel", type=int, default=min(2, os.cpu_count() or 1),
                    help="mutants built and tested at once, each in its own copy of the sources (default 2)")
    ap.add_argument("--sanitize", choices=("address", "bounds"), default="address",
                    help="the mutant build's sanitizers: address (ASan + UBSan, as make test-sanitize; the default) "
                    "or bounds (UBSan's bounds check alone, as up to the seed 1218 measurement)")
    ap.add_argument("--timeout", type=float, default=60.0, help="ctest timeout per test [s] (the slowest takes under 1 s)")
    ap.add_argument("--out", type=Path, default=ROOT / "out" / "mutation")
    ap.add_argument("--work", type=Path, default=ROOT / "build" / "mutation")
    ap.add_argument("--file", action="append", default=[], metavar="PATH",
                    help="draw only from the sites of this file (cpp/src/...; repeatable): a training run "
                    "over one weak file, never the measured sample")
    ap.add_argument("--exclude", action="append", default=[], type=Path, metavar="JSON",
                    help="leave out of the draw every site an earlier cpp.json ran (repeatable): a training run "
                    "over sites no run has seen yet, never the measured sample")
    ap.add_argument("--list", action="store_true", help="print the sample and stop")
    ap.add_argument("--recheck", type=Path, help="an earlier cpp.json of the same sample: run only its survivors "
                    "(after new tests) and keep its other outcomes")
    args = ap.parse_args(argv)

    every = candidates(ROOT / "cpp" / "src")
    unknown = set(args.file) - {m.file for m in every}
    if unknown:
        ap.error(f"--file: no mutation site in {sorted(unknown)} (a path like cpp/src/control/tde.cpp)")
    seen = {m["site"] for path in args.exclude for m in json.loads(path.read_text())["mutants"]
            if m.get("site") and m["outcome"] != "pending"}
    pool = [m for m in every if (not args.file or m.file in args.file) and m.site not in seen]
    sample = draw(pool, args.seed, args.count)
    earlier = 0.0
    if args.recheck:
        old = json.loads(args.recheck.read_text())
        earlier = float(old["seconds"])
        prev = {m["site"]: m for m in old["mutants"]}
        for m in sample:  # the same site, the same mutation: its outcome stands unless it survived
            p = prev.get(m.site)
            if p and p["outcome"] not in ("survived", "pending"):
                m.outcome, m.seconds, m.detail = p["outcome"], p["seconds"], p["detail"] + " (earlier run)"
    todo = [m for m in sample if m.outcome == "pending"]
    if args.list:
        for m in sample:
            print(f"{m.site} {m.file}:{m.line}:{m.col + 1}  {m.old!r} -> {m.new!r}")
        print(f"{len(sample)} of {len(every)} sites")
        return 0
    args.out.mkdir(parents=True, exist_ok=True)
    logs = args.out / "cpp_logs"
    logs.mkdir(exist_ok=True)
    jobs = max(1, args.jobs // args.parallel)
    # Each worker slot has its own copy of the sources and its own build directory, so that one
    # slot compiles its mutant while another runs the tests of its own: with one mutant at a time
    # a 2-core machine idles a core through every single-file compile (measured: docs/mutation.md).
    slots = [(args.work / f"cpp-src-{k}", args.work / f"cpp-build-{args.sanitize}-{k}") for k in range(args.parallel)]
    env = dict(os.environ, ASAN_OPTIONS="detect_leaks=1:abort_on_error=1",
               UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1")

    def commands(src: Path, build: Path) -> tuple:
        # Release with assertions on (the nomalloc build's -UNDEBUG) and libstdc++'s checked
        # operator[]. `address`: AddressSanitizer and UBSan, as `make test-sanitize` runs the suite
        # in CI, so a mutant reading past a heap or stack buffer through a pointer aborts;
        # `bounds`: UBSan's bounds check alone (indices into arrays of known size), the mutant
        # build up to the seed 1218 measurement.
        flags = ["-D_GLIBCXX_ASSERTIONS"] + (["-fsanitize=bounds", "-fno-sanitize-recover=bounds"]
                                              if args.sanitize == "bounds" else [])
        configure = ["cmake", "-S", str(src), "-B", str(build), "-G", "Ninja", "-DCMAKE_BUILD_TYPE=Release",
                     "-DANTISWAY_BUILD_TESTS=ON", "-DANTISWAY_EIGEN_NO_MALLOC=ON",
                     f"-DANTISWAY_SANITIZE={'ON' if args.sanitize == 'address' else 'OFF'}",
                     "-DCMAKE_CXX_FLAGS=" + " ".join(flags)]
        if shutil.which("ccache"):  # the restored file of the previous mutant is then a cache hit, not a compile
            configure.append("-DCMAKE_CXX_COMPILER_LAUNCHER=ccache")
        compile_ = ["cmake", "--build", str(build), "-j", str(jobs), "--target", "antisway_tests"]
        # A test fails a mutant only if it fails three times in a row: the threaded RealtimeLoop
        # tests have timing margins a loaded machine can exceed once. Every test is run (the
        # RealtimeLoop goals test, once left out, no longer depends on load: docs/reliability.md).
        ctest = ["ctest", "--test-dir", str(build), "--no-tests=error", "-j", str(jobs), "--stop-on-failure",
                 "--timeout", str(args.timeout), "--repeat", "until-pass:3"]
        return configure, compile_, ctest

    def prepare(k: int) -> str:
        src, build = slots[k]
        sync_copy(src)
        for cmd, name in zip(commands(src, build), ("configure", "build", "baseline")):
            rc, _ = run(cmd, None, logs / f"slot{k}_{name}.log", env)
            if rc != 0:
                return f"the unmutated {name} of slot {k} failed (see {logs / f'slot{k}_{name}.log'})"
        return ""

    t_start = time.monotonic()
    with ThreadPoolExecutor(max_workers=args.parallel) as pool:
        failed = [e for e in pool.map(prepare, range(args.parallel)) if e]
    if failed:
        print("\n".join(failed), file=sys.stderr)
        return 2

    free: "queue.Queue[int]" = queue.Queue()
    for k in range(args.parallel):
        free.put(k)
    current: dict = {}  # slot -> (mutated file, its original text)
    stop = threading.Event()

    def restore(*_: object) -> None:
        for path, text in list(current.values()):
            path.write_text(text)
        current.clear()

    def on_signal(signum: int, _frame: object) -> None:
        stop.set()
        restore()
        raise KeyboardInterrupt(f"signal {signum}")

    def test_one(m: Mutant) -> Mutant:
        if stop.is_set():
            return m
        k = free.get()
        src, build = slots[k]
        _, compile_, ctest = commands(src, build)
        path = src / m.file
        original = path.read_text()
        current[k] = (path, original)
        try:
            path.write_text(apply(original, m))
            t0 = time.monotonic()
            rc, _ = run(compile_, None, logs / f"m{m.id}_build.log", env)
            if rc != 0:
                m.outcome, m.detail = "invalid", "does not compile"
            else:
                rc, _ = run(ctest, args.timeout * 2, logs / f"m{m.id}_ctest.log", env)
                if rc is None:
                    m.outcome = "timeout"
                else:
                    m.outcome = "killed" if rc != 0 else "survived"
                    if rc != 0:
                        failed = re.findall(r"\d+ - (\S+) \(", (logs / f"m{m.id}_ctest.log").read_text())
                        m.detail = ", ".join(failed[:3])
            m.seconds = round(time.monotonic() - t0, 1)
        finally:
            path.write_text(original)
            current.pop(k, None)
            free.put(k)
        return m

    old_int, old_term = signal.signal(signal.SIGINT, on_signal), signal.signal(signal.SIGTERM, on_signal)
    pool = ThreadPoolExecutor(max_workers=args.parallel)
    try:
        futures = [pool.submit(test_one, m) for m in todo]
        for i, f in enumerate(as_completed(futures), 1):
            m = f.result()
            print(f"[{i}/{len(todo)}] {m.outcome:8s} {m.file}:{m.line} {m.old!r} -> {m.new!r} ({m.seconds} s)",
                  flush=True)
            write_report(args, every, sample, earlier + time.monotonic() - t_start)  # a partial run leaves its numbers
    finally:
        stop.set()
        pool.shutdown(wait=True, cancel_futures=True)
        restore()
        signal.signal(signal.SIGINT, old_int)
        signal.signal(signal.SIGTERM, old_term)
    for k in range(args.parallel):  # leave each build dir matching its sources
        run(commands(*slots[k])[1], None, logs / f"slot{k}_rebuild.log", env)
    r = write_report(args, every, sample, earlier + time.monotonic() - t_start)
    print(f"C++: {r['killed']} of {r['valid']} valid mutants killed ({r['score_percent']:.1f} %), {r['survived']} "
          f"survived, {r['invalid']} did not compile; {r['seconds']:.0f} s")
    return 0

if __name__ == "__main__":
    sys.exit(main())
