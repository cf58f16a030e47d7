"""``antisway migrate OLD.toml``: print a scenario file in today's form.

A key that was renamed or retired is refused by :func:`antisway.load_scenario`, with the key
that replaces it named. This verb rewrites such a file: each retired key (the table
``RETIRED`` of :mod:`antisway._scenario_tables`) is replaced as :data:`MIGRATIONS` says (the
top-level ``reference_start``, ``[[moves]]`` and ``[reference_limits]`` move into the
``[reference]`` table as ``start``, ``[[reference.moves]]`` and ``[reference.limits]``, the members
of SimulationConfig::reference; the one-move shorthand ``[reference] goal, duration`` becomes a
``[[reference.moves]]`` table), and a field of a controller's limit or fault policy written
flat in ``[gains.FAMILY]`` moves into ``[gains.FAMILY.limit]`` / ``[gains.FAMILY.faults]`` (where
the C++ configuration nests it).
Everything else, comments and layout included, is kept (tomlkit edits the document in place;
the comment on the line of a moved or removed key does not follow it).
The result is checked by reading it as a scenario before it is printed.
"""

from __future__ import annotations

import argparse
import math
import sys
from typing import Any, Callable, Dict, List, Tuple

import tomlkit

from antisway.cli._common import fail
from antisway.presets import PRESETS, table1_move
from antisway.scenario import GAIN_SETS, MAX_FILE_BYTES, MAX_SUBSTEPS, TABLE1_T, moved_gain_key
from antisway.scenario_file import scenario_from_toml

__all__ = ["MIGRATIONS", "add_parser", "main", "migrate_text"]


def _real(doc: Any, key: str, default: float) -> float:
    """``doc[key]`` as a float: a TOML integer or float (a boolean or a string is no number)."""
    value = doc.get(key, default)
    if isinstance(value, bool) or not isinstance(value, (int, float)):
        raise ValueError(f"{key} = {value!r} is not a number: there is no substeps to write")
    return float(value)


def _plant_step(doc: Any, notes: List[str]) -> None:
    """``plant_step = h`` becomes ``substeps = round(T / h)``: the whole number of RK4 steps per period."""
    h = _real(doc, "plant_step", math.nan)
    T = _real(doc, "T", TABLE1_T)
    if not (math.isfinite(h) and h > 0):
        raise ValueError(f"plant_step = {h!r} is not > 0 and finite: there is no substeps to write")
    if not (math.isfinite(T) and T > 0):
        raise ValueError(f"T = {T!r} is not > 0 and finite: there is no substeps to write")
    ratio = T / h
    substeps = min(max(1, round(ratio)), MAX_SUBSTEPS) if math.isfinite(ratio) else MAX_SUBSTEPS
    del doc["plant_step"]
    doc["substeps"] = substeps
    if not math.isclose(T / substeps, h, rel_tol=1e-12):
        doc["substeps"].comment(f"was plant_step = {h!r}, not T / a whole number")
        notes.append(f"plant_step = {h!r}: substeps = {substeps} gives a plant step of {T / substeps!r} s")


def _hold_period(doc: Any, notes: List[str]) -> None:
    """``[disturbance] hold_period`` is dropped: white noise is held per control period ``T``."""
    table = doc["disturbance"]
    old = table["hold_period"]
    del table["hold_period"]
    notes.append(f"disturbance.hold_period = {old!r} dropped: white noise is held per control period T")


def _nest_gains(doc: Any, notes: List[str]) -> None:
    """A field of a controller's nested configuration written flat in ``[gains.FAMILY]``
    (``max_hold_samples``) moves into the nested table (``[gains.FAMILY.faults]``)."""
    gains = doc.get("gains")
    for fam in GAIN_SETS if hasattr(gains, "keys") else ():
        table = gains.get(fam)
        if not hasattr(table, "keys"):
            continue
        for key in list(table.keys()):
            moved = moved_gain_key(fam, key)
            if not moved:
                continue
            child, name = moved.split(".")
            if child not in table:
                table[child] = tomlkit.table()
            if not hasattr(table[child], "keys"):
                raise ValueError(f"gains.{fam}.{child} is not a table: gains.{fam}.{key} cannot move into it")
            table[child][name] = table[key]
            del table[key]
            notes.append(f"gains.{fam}.{key} moved to gains.{fam}.{moved}")


def _base_move(doc: Any) -> Tuple[List[float], List[float]]:
    """The goal and duration of the one move of the file's base (Table 1's without a base)."""
    base = doc.get("base")
    moves = PRESETS[base]().moves if isinstance(base, str) and base in PRESETS else (table1_move(),)
    m = moves[0] if len(moves) == 1 else table1_move()
    return [float(x) for x in m.goal], [float(x) for x in m.duration]


def _reference_table(doc: Any) -> Any:
    """The file's ``[reference]`` table, made when it has none."""
    if "reference" not in doc:
        doc["reference"] = tomlkit.table()
    ref = doc["reference"]
    if not hasattr(ref, "keys"):
        raise ValueError("reference is not a table: there is nothing to migrate")
    return ref


def _moves_of(ref: Any) -> Any:
    """The ``[[reference.moves]]`` array of ``ref``, made when it has none."""
    if "moves" not in ref:
        ref["moves"] = tomlkit.aot()
    return ref["moves"]


def _shorthand(doc: Any, notes: List[str]) -> None:
    """The one-move shorthand ``[reference] goal, duration`` becomes the first
    ``[[reference.moves]]`` table, at ``t = 0`` (the base's goal or duration where one is left out)."""
    ref = _reference_table(doc)
    goal, duration = _base_move(doc)
    move = tomlkit.table()
    move.update({"at": 0.0, "goal": ref.get("goal", goal), "duration": ref.get("duration", duration)})
    for key in ("goal", "duration"):
        if key in ref:
            del ref[key]
    _moves_of(ref).insert(0, move)
    notes.append("reference.goal, reference.duration (the one-move shorthand) became a [[reference.moves]] table "
                 "at 0.0")


def _into_reference(old: str, new: str) -> Callable[[Any, List[str]], None]:
    """A top-level key of the reference generator (``reference_start``, ``[[moves]]``,
    ``[reference_limits]``) moved into ``[reference]`` as ``new``."""
    def rewrite(doc: Any, notes: List[str]) -> None:
        value = doc[old]
        del doc[old]
        ref = _reference_table(doc)
        if new == "moves":
            if not isinstance(value, list) or not all(hasattr(m, "keys") for m in value):
                raise ValueError(f"{old} is not an array of tables ([[{old}]]): there is nothing to migrate")
            for m in value:
                _moves_of(ref).append(m)
        else:
            ref[new] = value
    return rewrite


#: How each retired key is rewritten (the keys of RETIRED; a test checks they are the same).
MIGRATIONS: Dict[str, Callable[[Any, List[str]], None]] = {
    "plant_step": _plant_step,
    "disturbance.hold_period": _hold_period,
    "reference_start": _into_reference("reference_start", "start"),
    "moves": _into_reference("moves", "moves"),
    "reference_limits": _into_reference("reference_limits", "limits"),
    "reference.goal": _shorthand,
    "reference.duration": _shorthand,
}


def _present(doc: Any, key: str) -> bool:
    *tables, last = key.split(".")
    node = doc
    for t in tables:
        if t not in node or not hasattr(node[t], "keys"):
            return False
        node = node[t]
    return last in node


def migrate_text(text: str) -> Tuple[str, List[str]]:
    """A scenario file's text in today's form, and a note per change that is not a plain rename.

    Parameters
    ----------
    text : str
        The old document.

    Returns
    -------
    (str, list of str)
        The new document (comments and layout kept) and the notes.

    Raises
    ------
    ValueError
        Invalid TOML, or a retired key whose value cannot be carried over.
    """
    doc = tomlkit.parse(text)
    notes: List[str] = []
    for key, rewrite in MIGRATIONS.items():
        if _present(doc, key):
            rewrite(doc, notes)
    _nest_gains(doc, notes)
    return tomlkit.dumps(doc), notes


def add_parser(sub: "argparse._SubParsersAction[argparse.ArgumentParser]") -> None:
    """Register the verb.

    Parameters
    ----------
    sub : argparse subparsers
        The subcommands of ``antisway``.
    """
    p = sub.add_parser("migrate", help="print a scenario file with its retired keys rewritten in today's form")
    p.add_argument("file", help="the old scenario file (TOML)")
    p.set_defaults(func=main)


def main(args: argparse.Namespace) -> int:
    """Print the migrated file on stdout (the notes on stderr).

    Parameters
    ----------
    args : argparse.Namespace
        ``file``.

    Returns
    -------
    int
        0, or 2 when the file cannot be read or parsed, or the migrated file is still refused.
    """
    try:
        with open(args.file, "rb") as fh:
            raw = fh.read(MAX_FILE_BYTES + 1)
        if len(raw) > MAX_FILE_BYTES:
            raise ValueError(f"{args.file}: too large: at most {MAX_FILE_BYTES} bytes")
        text, notes = migrate_text(raw.decode("utf-8"))
        scenario_from_toml(text, source=args.file)
    except tomlkit.exceptions.ParseError as exc:
        return fail("migrate", f"{args.file}: not valid TOML: {exc}")
    except (OSError, ValueError) as exc:  # a ScenarioFileError and bad UTF-8 are ValueErrors
        return fail("migrate", exc)
    for note in notes:
        print(f"antisway migrate: {note}", file=sys.stderr)
    sys.stdout.write(text)
    return 0
