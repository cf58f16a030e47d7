#!/usr/bin/env python3
"""Generate the Python docstrings of the binding from the C++ headers' ``///`` comments.

A block of ``///`` lines in a header under cpp/include/antisway documents the declaration that
follows it (a class, struct, enum, function or member), once, for both languages: the C++ reader
sees it in the header, and this script writes it verbatim into a generated header of constants,
``antisway::doc::<Scope>_<name>`` (the scope: the enclosing namespaces below antisway and classes), that the bindings include by name (bindings/CMakeLists.txt runs
it at build time, so the wheel build and ``make stubs`` regenerate it). The text is numpydoc, kept
line for line (sections, indentation, blank lines).

pybind11_mkdoc does the same from libclang's AST, and was measured here (25 Dec 2026,
pybind11_mkdoc 3.0.0, libclang 18.1.1 from PyPI) before this script was written: it re-flows
every paragraph to 70 columns, which joins numpydoc's section headings with their underlines
("Parameters ---------- axis : int", which the docstring rule of tests/python/test_docstrings.py
rejects); the libclang wheel ships no compiler resource headers ('stddef.h' file not found), and
Eigen parses only with GCC's include directory and __SSE__ undefined; and a header takes 4-8 s.
This script needs the standard library only and reads every header in 0.2 s of CPU time.

Usage: gen_docstrings.py --include cpp/include --out build/.../antisway_docstrings.hpp
"""

from __future__ import annotations

import argparse
import pathlib
import re
import sys
from typing import Dict, Iterator, List, Optional, Tuple

DOC_LINE = re.compile(r"^\s*///( ?)(.*)$")
SCOPE = re.compile(r"^\s*(?:template\s*<.*>\s*)?(?:class|struct|enum\s+class|enum|union)\s+(?:ANTISWAY_API\s+)?(\w+)")
NAMESPACE = re.compile(r"^\s*namespace\s+([\w:]+)\s*\{")
FUNCTION_NAME = re.compile(r"(~?\w+)\s*\(")
MEMBER_NAME = re.compile(r"(\w+)\s*(?:\[[^\]]*\]\s*)*(?:=|;|\{)")
KEYWORDS = {"const", "constexpr", "inline", "static", "explicit", "virtual", "noexcept", "override", "return",
            "ANTISWAY_API", "operator", "sizeof", "decltype", "alignas", "static_cast"}
TERMINATOR = ")doc\""


class DocError(ValueError):
    """A ``///`` block the generator cannot attach to a declaration (the message names the file and line)."""


def _code(line: str) -> str:
    """The line without its // comment and string literals (for counting braces)."""
    line = re.sub(r'"(?:\\.|[^"\\])*"', '""', line)
    line = re.sub(r"'(?:\\.|[^'\\])*'", "''", line)
    return line.split("//", 1)[0]


def declared_name(declaration: str) -> Optional[str]:
    """The name a declaration introduces: a class, enum, function or member."""
    scope = SCOPE.match(declaration)
    if scope:
        return scope.group(1)
    code = _code(declaration)
    for pattern in (FUNCTION_NAME, MEMBER_NAME):
        for match in pattern.finditer(code):
            if match.group(1) not in KEYWORDS:
                return match.group(1)
    return None


def _doc_text(lines: List[str]) -> str:
    text = [DOC_LINE.match(line).group(2).rstrip() for line in lines]
    while text and not text[-1]:
        text.pop()
    return "\n".join(text)


def header_docs(path: pathlib.Path, label: str) -> Iterator[Tuple[Tuple[str, ...], str, str]]:
    """(scope, name, text) of every ``///`` block of one header, in the order of the file."""
    lines = path.read_text(encoding="utf-8").splitlines()
    scopes: List[Tuple[str, int]] = []  # (class name, brace depth at its opening)
    depth = 0
    block: List[str] = []
    for number, line in enumerate(lines, start=1):
        if DOC_LINE.match(line):
            block.append(line)
            continue
        if block and line.strip() and not line.strip().startswith(("template", "//")):
            name = declared_name(line)
            if name is None:
                raise DocError(f"{label}:{number}: a /// block must precede a declaration, got {line.strip()!r}")
            yield tuple(s for s, _ in scopes), name, _doc_text(block)
            block = []
        code = _code(line)
        scope = SCOPE.match(line)
        namespace = NAMESPACE.match(line)
        if namespace:  # antisway::hoist::f is documented as hoist_f
            for part in namespace.group(1).split("::"):
                if part != "antisway":
                    scopes.append((part, depth))
        elif scope and "{" in code:
            scopes.append((scope.group(1), depth))
        depth += code.count("{") - code.count("}")
        while scopes and depth <= scopes[-1][1]:
            scopes.pop()
    if block:
        raise DocError(f"{label}: a /// block at the end of the file documents nothing")


def collect(include: pathlib.Path) -> Dict[str, Tuple[str, str]]:
    """Key -> (source header, text) of every ``///`` block under ``include``, keys unique."""
    docs: Dict[str, Tuple[str, str]] = {}
    for path in sorted(include.rglob("*.hpp")):
        label = path.relative_to(include).as_posix()
        for scope, name, text in header_docs(path, label):
            key = "_".join(scope + (name,))
            if key in docs:
                raise DocError(f"{label}: {key} is documented twice (also in {docs[key][0]}); write one block")
            if TERMINATOR in text:
                raise DocError(f"{label}: the documentation of {key} contains {TERMINATOR!r}")
            if not text.strip():
                raise DocError(f"{label}: the documentation of {key} is empty")
            docs[key] = (label, text)
    return docs


def render(docs: Dict[str, Tuple[str, str]]) -> str:
    out = ["// Generated by tools/gen_docstrings.py from the /// comments of cpp/include/antisway; do not edit.",
           "#pragma once", "", "namespace antisway::doc {", ""]
    for key in sorted(docs):
        label, text = docs[key]
        out.append(f"// {label}")
        out.append(f'inline constexpr const char* {key} = R"doc({text}{TERMINATOR};')
    out += ["", "}  // namespace antisway::doc", ""]
    return "\n".join(out)


def main(argv: Optional[List[str]] = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--include", type=pathlib.Path, required=True, help="the include root (cpp/include)")
    parser.add_argument("--out", type=pathlib.Path, required=True, help="the generated header")
    args = parser.parse_args(argv)
    try:
        text = render(collect(args.include))
    except DocError as e:
        print(f"gen_docstrings: {e}", file=sys.stderr)
        return 1
    args.out.parent.mkdir(parents=True, exist_ok=True)
    if not args.out.exists() or args.out.read_text(encoding="utf-8") != text:
        args.out.write_text(text, encoding="utf-8")
    return 0


if __name__ == "__main__":
    sys.exit(main())
