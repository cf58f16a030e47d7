#!/usr/bin/env python3
"""The score of ``make mutation``: reads OUT/python.json and OUT/cpp.json, writes OUT/summary.md."""

from __future__ import annotations

import json
import sys
from pathlib import Path


def main(out: Path) -> int:
    lines = ["| part | mutants (valid) | killed | survived | score | run time |", "| --- | --- | --- | --- | --- | --- |"]
    for name, f in (("Python", "python.json"), ("C++ (cpp/src)", "cpp.json")):
        p = out / f
        if not p.exists():
            lines.append(f"| {name} | not run | | | | |")
            continue
        r = json.loads(p.read_text())
        lines.append(f"| {name} | {r['killed'] + r['survived']} | {r['killed']} | {r['survived']} | "
                     f"{r['score_percent']} % | {r['seconds'] / 60:.1f} min |")
    text = "\n".join(lines) + "\n"
    (out / "summary.md").write_text(text)
    print(text, end="")
    return 0


if __name__ == "__main__":
    sys.exit(main(Path(sys.argv[1] if len(sys.argv) > 1 else "out/mutation")))
