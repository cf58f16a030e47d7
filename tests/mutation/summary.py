#!/usr/bin/env python3
"""The score of ``make mutation``: reads OUT/python.json and OUT/cpp.json, writes OUT/summary.md."""

from __future__ import annotations

import json
import sys
from pathlib import Path


def _row(name: str, r: dict) -> str:
    eq = r.get("equivalent", 0)
    rest = r.get("score_without_equivalent_percent", r["score_percent"])
    return (f"| {name} | {r['killed'] + r['survived']} | {r['killed']} | {r['survived']} | {eq} | "
            f"{r['score_percent']} % | {rest} % | {r['seconds'] / 60:.1f} min |")


def main(out: Path) -> int:
    lines = ["| part | mutants (valid) | killed | survived | of them equivalent | score | score without the "
             "equivalent | run time |", "| --- | --- | --- | --- | --- | --- | --- | --- |"]
    py = out / "python.json"
    if py.exists():
        r = json.loads(py.read_text())
        lines += [_row(f"Python, {g}", v) for g, v in r["groups"].items()]
        if "sample" in r:
            s = r["sample"]
            lines.append(f"| Python, all drawn ({s['count']} of {s['mutants_in_package']}, seed {s['seed']}) | "
                         + _row("", r).split("| ", 2)[2])
    else:
        lines.append("| Python | not run | | | | | | |")
    cpp = out / "cpp.json"
    lines.append(_row("C++ (cpp/src)", json.loads(cpp.read_text())) if cpp.exists() else "| C++ | not run | | | | | | |")
    text = "\n".join(lines) + "\n"
    (out / "summary.md").write_text(text)
    print(text, end="")
    return 0


if __name__ == "__main__":
    sys.exit(main(Path(sys.argv[1] if len(sys.argv) > 1 else "out/mutation")))
