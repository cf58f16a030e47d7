#!/usr/bin/env python3
"""Every class and every out-of-line function that the public headers declare at namespace scope
carries ANTISWAY_API, so that a shared build (hidden visibility by default) exports the whole
C++ API. Prints what is missing and exits 1; ``--fix`` adds the macro (and the include).

Run by ``make test-install``; ``python3 .ci/check_exports.py --fix`` after adding a header.
"""
from __future__ import annotations

import pathlib
import re
import sys

ROOT = pathlib.Path(__file__).resolve().parents[1]
HEADERS = ROOT / "cpp" / "include" / "antisway"
# Not API (detail/), or only templates and inline code (nothing to export).
SKIP = {"detail", "antisway.h", "antisway.hpp"}
MACRO = "ANTISWAY_API"
INCLUDE = '#include "antisway/export.h"'

CLASS = re.compile(r"^(class|struct) (?!ANTISWAY_API)([A-Za-z_]\w*)( final)?\s*(:|\{)")
# A namespace-scope declaration starting in column 0 with a type, ending in ';' (not a body).
NOT_FUNCTION = ("inline ", "template", "class ", "struct ", "enum ", "namespace ", "using ", "return ",
                "typedef ", "#", "//", "}", "static_assert", "extern ", "constexpr ", "static ", MACRO)
FUNCTION_START = re.compile(r"^[A-Za-z_][\w:<>,\s\*&]*[\s\*&]\w+(<[^()]*>)?\(")


def scan(path: pathlib.Path, fix: bool) -> list:
    lines = path.read_text().splitlines(keepends=True)
    missing = []
    depth_in_class = 0  # braces opened by class bodies (declarations inside them are members)
    i = 0
    while i < len(lines):
        line = lines[i]
        # A template's code is in the header (nothing to export); an explicit specialisation
        # ("template <>") is compiled into the library like any function.
        templated = i > 0 and lines[i - 1].startswith("template <") and not lines[i - 1].startswith("template <>")
        if depth_in_class == 0 and not templated:
            m = CLASS.match(line)
            if m:
                missing.append((i + 1, line.strip()))
                if fix:
                    lines[i] = line.replace(f"{m.group(1)} {m.group(2)}", f"{m.group(1)} {MACRO} {m.group(2)}", 1)
            elif not line.startswith(NOT_FUNCTION) and FUNCTION_START.match(line):
                j, decl = i, line
                while not re.search(r"[;{]\s*(//.*)?$", decl.rstrip("\n")) and j + 1 < len(lines):
                    j += 1
                    decl += lines[j]
                if decl.rstrip().endswith(";") and "= delete" not in decl:
                    missing.append((i + 1, line.strip()))
                    if fix:
                        lines[i] = f"{MACRO} {line}"
        # Track class bodies: a line opening a class at column 0 enters one; "};" at 0 leaves it.
        if re.match(r"^(class|struct) ", line) and "{" in line and not line.rstrip().endswith("};"):
            depth_in_class += 1
        elif line.startswith("};") and depth_in_class > 0:
            depth_in_class -= 1
        i += 1
    if fix and missing:
        text = "".join(lines)
        if INCLUDE not in text:
            text = text.replace("#pragma once\n", f"#pragma once\n\n{INCLUDE}\n", 1)
        path.write_text(text)
    return missing


def main() -> int:
    fix = "--fix" in sys.argv[1:]
    problems = 0
    for path in sorted(HEADERS.rglob("*.hpp")):
        rel = path.relative_to(HEADERS)
        if rel.parts[0] in SKIP or rel.name in SKIP:
            continue
        for line_no, text in scan(path, fix):
            problems += 1
            if not fix:
                print(f"{path.relative_to(ROOT)}:{line_no}: not exported ({MACRO} missing): {text}")
    if problems and not fix:
        print(f"check_exports: {problems} declarations lack {MACRO}; run python3 .ci/check_exports.py --fix")
        return 1
    if fix:
        print(f"check_exports: {problems} declarations marked {MACRO}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
