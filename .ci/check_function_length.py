"""Every function in cpp/src, bindings/, fmu/ and python/antisway at most MAX_LINES lines long.

lizard (a maintained code analyser, on PyPI) measures each function: its length is the number of
lines from the signature to the closing line, docstring and comments included. A function longer
than MAX_LINES fails the check unless it is listed in .ci/long_functions.txt, the list of the
known offenders (docs/function_length.md). The list can only shrink: the check also fails on a
listed entry that is no longer an offender (shortened, renamed or deleted), so whoever shortens a
function removes its line in the same commit, and on a listed entry that has grown longer than the
length written next to it.

    python .ci/check_function_length.py            # the check (make check-length)
    python .ci/check_function_length.py --write    # rewrite the list from today's offenders
"""

from __future__ import annotations

import argparse
import pathlib
import sys
from typing import Dict, List, Tuple

import lizard

MAX_LINES = 60
ROOT = pathlib.Path(__file__).resolve().parent.parent
SOURCES = ("cpp/src", "bindings", "fmu", "python/antisway")
SUFFIXES = {".cpp", ".hpp", ".h", ".c", ".py"}
#: Generated files (stubs, build output) are not measured.
GENERATED = {"python/antisway/_core.pyi"}
LIST = ROOT / ".ci" / "long_functions.txt"


def source_files() -> List[pathlib.Path]:
    files = []
    for folder in SOURCES:
        for path in sorted((ROOT / folder).rglob("*")):
            rel = path.relative_to(ROOT).as_posix()
            if path.suffix in SUFFIXES and path.is_file() and "__pycache__" not in path.parts and rel not in GENERATED:
                files.append(path)
    return files


def offenders() -> Dict[str, int]:
    """``path:function`` -> length (lines) of every function longer than MAX_LINES."""
    found: Dict[str, int] = {}
    for path in source_files():
        rel = path.relative_to(ROOT).as_posix()
        for function in lizard.analyze_file(str(path)).function_list:
            if function.length > MAX_LINES:
                key = f"{rel}:{function.name}"
                found[key] = max(found.get(key, 0), function.length)
    return found


def read_list(path: pathlib.Path) -> Dict[str, int]:
    """The listed offenders: one ``path:function length`` a line; ``#`` starts a comment."""
    listed: Dict[str, int] = {}
    for number, line in enumerate(path.read_text(encoding="utf-8").splitlines(), start=1):
        line = line.split("#", 1)[0].strip()
        if not line:
            continue
        key, _, length = line.rpartition(" ")
        if not key or not length.isdigit():
            raise SystemExit(f"{path.name}:{number}: expected 'path:function length', got {line!r}")
        listed[key.strip()] = int(length)
    return listed


def compare(found: Dict[str, int], listed: Dict[str, int]) -> List[str]:
    """One line per problem: an unlisted offender, a listed entry that is none, one that grew."""
    problems: List[Tuple[str, str]] = []
    for key, length in found.items():
        if key not in listed:
            problems.append((key, f"{key} is {length} lines (at most {MAX_LINES}): shorten it"))
        elif length > listed[key]:
            problems.append((key, f"{key} grew to {length} lines (listed at {listed[key]}): shorten it"))
    for key, length in listed.items():
        if key not in found:
            problems.append((key, f"{key} is listed ({length} lines) but is no longer over {MAX_LINES} lines "
                                  f"or no longer exists: remove its line from .ci/long_functions.txt"))
    return [text for _, text in sorted(problems)]


HEADER = f"""\
# Functions longer than {MAX_LINES} lines that are allowed for now (docs/function_length.md).
# One 'path:function length' a line. The list can only shrink: .ci/check_function_length.py fails
# on an offender not listed here, on a listed one that is no longer over {MAX_LINES} lines or gone,
# and on a listed one that grew. Regenerate with `python .ci/check_function_length.py --write`.
"""


def write_list(found: Dict[str, int]) -> None:
    lines = [f"{key} {found[key]}" for key in sorted(found)]
    LIST.write_text(HEADER + "\n".join(lines) + ("\n" if lines else ""), encoding="utf-8")


def main(argv: List[str]) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--write", action="store_true", help="rewrite .ci/long_functions.txt from the current offenders")
    args = parser.parse_args(argv)
    found = offenders()
    if args.write:
        added = sorted(set(found) - set(read_list(LIST))) if LIST.exists() else sorted(found)
        write_list(found)
        print(f"{LIST.relative_to(ROOT)}: {len(found)} functions over {MAX_LINES} lines")
        for key in added:
            print(f"  new on the list: {key} {found[key]}")
        return 0
    problems = compare(found, read_list(LIST))
    for text in problems:
        print(text)
    if problems:
        return 1
    print(f"function length: {len(found)} listed functions over {MAX_LINES} lines, no other")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
