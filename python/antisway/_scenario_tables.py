"""Private to :mod:`antisway.scenario_file`: the tables of a scenario file read one by one (the
schema of every key, the checks that name the file's dotted key) and :class:`ScenarioFileError`.

The keys of ``[gains.FAMILY]`` (and its nested ``limit`` and ``faults``), ``[reference.limits]``
and the moves come from the C++ field tables and tree (``fields()``, ``members()``); the rest of the file's
structure is written here once. :mod:`antisway.scenario_file` assembles a scenario from them.
"""

from __future__ import annotations

import math
from typing import Any, Dict, List, Mapping, Optional, Sequence, Tuple

import numpy as np

from antisway._core import ConfigError, CraneParams, Disturbance, Move, ReferenceLimits
from antisway._sensing_tables import SENSING_TABLES
from antisway.presets import table1_move
from antisway.scenario import _OWN_CONFIG, GAIN_SETS, MAX_MOVES, MAX_TABLE_ROWS, Scenario, disturbance_dict
from antisway.scenario import _child_classes as _gain_children

__all__ = ["FILE_TABLES", "ScenarioFileError"]


class ScenarioFileError(ValueError):
    """A scenario file that cannot be used.

    Parameters
    ----------
    path : str
        The file (or ``"<string>"``).
    key : str
        Dotted key of the offending entry (``"plant.m2"``), or ``"-"`` for the whole file.
    reason : str
        What is wrong.
    """

    def __init__(self, path: str, key: str, reason: str) -> None:
        self.path = str(path)
        self.key = key
        self.reason = reason
        super().__init__(f"{self.path}: {key}: {reason}")


_TOP_KEYS = ("base", "name", "description", "duration", "T", "substeps", "seed", "divergence_angle")
_TABLES = ("plant", "nominal", "initial", "reference", "disturbance", "gains", "sensors", "estimator", "actuator")
#: Keys of [reference]: the one-move shorthand (start, goal, duration), a list of moves, limits.
_REFERENCE_KEYS = ("start", "goal", "duration", "moves", "limits")
_MOVE_KEYS = ("at", "goal", "duration")
_DIST_KEYS = {
    "none": (),
    "paper_harmonic": (),
    "harmonic": ("amplitude", "omega", "phase"),
    "white_noise": ("stddev",),
    "table": ("times", "values"),
}
_INITIAL_KEYS = ("q", "qd")


def _gain_keys(fam: str) -> Tuple[str, ...]:
    """The keys of ``[gains.FAMILY]``: the configuration's fields but T (the scenario's), then its
    nested configurations (but nominal, the scenario's)."""
    return tuple(f["name"] for f in _OWN_CONFIG[fam].fields() if f["name"] != "T") + tuple(_gain_children(fam))


#: Every table of a scenario file by dotted path ("" is the top level, "reference.moves[]" each
#: table of that array), with the keys it accepts. The readers take their keys from here, and the
#: tests derive their unknown-key cases from it. [disturbance] accepts the keys of its kind only
#: (_DIST_KEYS); listed here is the union.
FILE_TABLES: Dict[str, Tuple[str, ...]] = {
    "": _TOP_KEYS + _TABLES,
    "plant": ("preset",) + tuple(CraneParams.field_names()),
    "nominal": tuple(CraneParams.field_names()),
    "initial": _INITIAL_KEYS,
    "reference": _REFERENCE_KEYS,
    "reference.limits": tuple(f["name"] for f in ReferenceLimits.fields()),
    "reference.moves[]": _MOVE_KEYS,
    "disturbance": ("kind",) + tuple(k for keys in _DIST_KEYS.values() for k in keys),
    "gains": tuple(GAIN_SETS),
    **{f"gains.{fam}": _gain_keys(fam) for fam in GAIN_SETS},
    **{f"gains.{fam}.{name}": tuple(f["name"] for f in cls.fields())
       for fam in GAIN_SETS for name, cls in _gain_children(fam).items()},
    **SENSING_TABLES,
}
#: Keys that went away, with what replaces them (said instead of "unknown key").
_RETIRED = {"plant_step": "replaced by substeps, the whole number of RK4 steps per control period",
            "disturbance.hold_period": "gone: white noise is held per control period T"}


class _Reader:
    """Walks a parsed TOML document; every error names the file and the dotted key."""

    def __init__(self, path: str) -> None:
        self.path = path

    def fail(self, key: str, reason: str) -> "ScenarioFileError":
        return ScenarioFileError(self.path, key, reason)

    def table(self, doc: Mapping[str, Any], key: str, allowed: Sequence[str]) -> Dict[str, Any]:
        v = doc.get(key.rsplit(".", 1)[-1], {})
        if not isinstance(v, dict):
            raise self.fail(key, f"must be a table, got {_tname(v)}")
        for k in v:
            if k not in allowed:
                raise self.fail(f"{key}.{k}", f"unknown key (known: {', '.join(allowed)})")
        return v

    def real(self, v: Any, key: str, rule: str = "any") -> float:
        if isinstance(v, bool) or not isinstance(v, (int, float)):
            raise self.fail(key, f"must be a number, got {_tname(v)}")
        try:
            x = float(v)
        except OverflowError:
            raise self.fail(key, f"is out of range (got an integer of {len(str(abs(v)))} digits)") from None
        if rule == "finite" and not math.isfinite(x):
            raise self.fail(key, f"must be finite (got {x!r})")
        if rule == "positive" and not (math.isfinite(x) and x > 0):
            raise self.fail(key, f"must be > 0 and finite (got {x!r})")
        if rule == "nonnegative" and not (math.isfinite(x) and x >= 0):
            raise self.fail(key, f"must be >= 0 and finite (got {x!r})")
        return x

    def integer(self, v: Any, key: str, lo: int, hi: int) -> int:
        if isinstance(v, bool) or not isinstance(v, int):
            raise self.fail(key, f"must be an integer, got {_tname(v)}")
        if not lo <= v <= hi:
            raise self.fail(key, f"must be in [{lo}, {hi}] (got {v})")
        return v

    def string(self, v: Any, key: str, choices: Optional[Sequence[str]] = None) -> str:
        if not isinstance(v, str):
            raise self.fail(key, f"must be a string, got {_tname(v)}")
        if choices is not None and v not in choices:
            raise self.fail(key, f"must be one of {', '.join(repr(c) for c in choices)} (got {v!r})")
        return v

    def vector(self, v: Any, key: str, n: Optional[int], rule: str = "finite") -> List[float]:
        if not isinstance(v, list):
            raise self.fail(key, f"must be an array of {n if n else 'some'} numbers, got {_tname(v)}")
        if n is not None and len(v) != n:
            raise self.fail(key, f"must have {n} entries, got {len(v)}")
        return [self.real(x, f"{key}[{i}]", rule) for i, x in enumerate(v)]


def _tname(v: Any) -> str:
    return {bool: "a boolean", int: "an integer", float: "a number", str: "a string", list: "an array",
            dict: "a table"}.get(type(v), type(v).__name__)


def _core_reason(exc: ConfigError) -> str:
    """The reason of a refused value: a ConfigError's rule and value (no message parsing)."""
    return f"must be {exc.rule} (got {exc.value!r})" if exc.value == exc.value else f"{exc.rule}"


#: Where a SimulationConfig field lives in a scenario file.
_FILE_KEYS = (("moves", "reference.moves"), ("reference_start", "reference.start"), ("reference_limits", "reference.limits"))


_SENSING_OWNERS = {"SensorConfig": "sensors", "EstimatorConfig": "estimator", "ActuatorConfig": "actuator"}


def _file_key(exc: ConfigError) -> str:
    """The file's key of a combination Scenario's C++ checks refused."""
    if exc.owner == "TdeLqrConfig" and exc.field != "T":  # the LQR design of the weights failed
        return f"gains.tde_lqr.{exc.field}"
    if exc.owner == "CraneParams":  # the design from the nominal crane refused it
        return f"nominal.{exc.field}"
    if exc.owner in _SENSING_OWNERS:
        return f"{_SENSING_OWNERS[exc.owner]}.{exc.field}"
    # the rest: a SimulationConfig field, or the T of a controller's configuration (the file's T;
    # every other controller field is checked alone when it is read)
    for ours, theirs in _FILE_KEYS:
        if exc.field.startswith(ours):
            return theirs + exc.field[len(ours):]
    return exc.field


def _field_value(r: _Reader, v: Any, key: str, spec: Mapping[str, Any]) -> Any:
    """A TOML value of a field-table field: its kind and size come from the C++ table."""
    kind, size = spec["kind"], int(spec["size"])
    if kind == "real":
        return r.vector(v, key, size, "any") if size > 1 else r.real(v, key)
    if kind == "integer":
        return r.integer(v, key, int(spec["lo"]), int(spec["hi"]))
    if kind == "flag":
        if not isinstance(v, bool):
            raise r.fail(key, f"must be a boolean, got {_tname(v)}")
        return v
    return r.string(v, key, tuple(spec["choices"]))


def _read_reference(r: _Reader, doc: Mapping[str, Any], base: Scenario) -> Dict[str, Any]:
    """``reference_start``, ``moves`` and ``reference_limits`` from [reference] (or the base's)."""
    t = r.table(doc, "reference", FILE_TABLES["reference"])
    out: Dict[str, Any] = {}
    if "start" in t:
        out["reference_start"] = np.array(r.vector(t["start"], "reference.start", 2))
    if "limits" in t:
        lt = r.table(t, "reference.limits", FILE_TABLES["reference.limits"])
        specs = {f["name"]: f for f in ReferenceLimits.fields()}
        vals = {k: _field_value(r, v, f"reference.limits.{k}", specs[k]) for k, v in lt.items()}
        try:  # _field_value gave each value its type and size: only a range can be refused
            out["reference_limits"] = base.reference_limits.replace(**vals)
        except ConfigError as exc:
            raise r.fail(f"reference.limits.{exc.field.split('[')[0]}", _core_reason(exc)) from None
    shorthand = [k for k in ("goal", "duration") if k in t]
    if shorthand and "moves" in t:
        raise r.fail(f"reference.{shorthand[0]}", "the one-move shorthand (goal, duration) and [[reference.moves]] "
                                                  "exclude each other")
    if shorthand:
        old = base.moves[0] if len(base.moves) == 1 else table1_move()
        goal = r.vector(t["goal"], "reference.goal", 2) if "goal" in t else list(old.goal)
        dur = r.vector(t["duration"], "reference.duration", 2, "positive") if "duration" in t else list(old.duration)
        out["moves"] = (_move(r, "reference", 0.0, goal, dur),)
    if "moves" in t:
        rows = t["moves"]
        if not isinstance(rows, list) or not all(isinstance(m, dict) for m in rows):
            raise r.fail("reference.moves", "must be an array of tables ([[reference.moves]] with at, goal, duration)")
        if len(rows) > MAX_MOVES:
            raise r.fail("reference.moves", f"must hold at most {MAX_MOVES} moves (got {len(rows)})")
        moves = []
        for i, m in enumerate(rows):
            key = f"reference.moves[{i}]"
            known = FILE_TABLES["reference.moves[]"]
            for k in m:
                if k not in known:
                    raise r.fail(f"{key}.{k}", f"unknown key (known: {', '.join(known)})")
            for k in ("at", "goal"):
                if k not in m:
                    raise r.fail(f"{key}.{k}", "missing (every move needs at and goal)")
            at = r.real(m["at"], f"{key}.at", "nonnegative")
            if moves and at < moves[-1].at:
                raise r.fail(f"{key}.at", f"must be >= the previous move's at = {moves[-1].at!r} (moves in order of time)")
            goal = r.vector(m["goal"], f"{key}.goal", 2)
            dur = r.vector(m["duration"], f"{key}.duration", 2, "positive") if "duration" in m else None
            moves.append(_move(r, key, at, goal, [math.nan, math.nan] if dur is None else dur))
        out["moves"] = tuple(moves)
    return out


def _move(r: _Reader, key: str, at: float, goal: List[float], duration: List[float]) -> Move:
    """A Move; a value outside the Move table's range (e.g. a goal beyond 1 km) names the file's key."""
    try:
        return Move(at=at, goal=goal, duration=duration)
    except ConfigError as exc:
        raise r.fail(f"{key}.{exc.field.split('[')[0]}", _core_reason(exc)) from None


def _read_disturbance(r: _Reader, doc: Mapping[str, Any], base: Scenario, seed: int) -> Disturbance:
    if "disturbance" not in doc:
        return base.disturbance
    t = doc["disturbance"]
    base_d = disturbance_dict(base.disturbance)
    if "kind" in t:
        kind = r.string(t["kind"], "disturbance.kind", tuple(_DIST_KEYS))
    else:
        kind = base_d["kind"]
    allowed = ("kind",) + _DIST_KEYS[kind]
    for k in t:
        if f"disturbance.{k}" in _RETIRED:
            raise r.fail(f"disturbance.{k}", _RETIRED[f"disturbance.{k}"])
        if k not in allowed:
            raise r.fail(f"disturbance.{k}", f"unknown key for kind {kind!r} (known: {', '.join(allowed)})")
    inherit = base_d if base_d["kind"] == kind else {}
    vals = {k: t[k] for k in _DIST_KEYS[kind] if k in t}
    if kind == "none":
        return Disturbance.none()
    if kind == "paper_harmonic":
        return Disturbance.paper_harmonic()
    if kind == "harmonic":
        out = {}
        for k in ("amplitude", "omega", "phase"):
            if k in vals:
                out[k] = r.vector(vals[k], f"disturbance.{k}", 6)
            elif k in inherit:
                out[k] = inherit[k]
            elif k == "phase":
                out[k] = [0.0] * 6
            else:
                raise r.fail(f"disturbance.{k}", "missing (required for kind 'harmonic')")
        return Disturbance.harmonic(out["amplitude"], out["omega"], out["phase"])
    if kind == "white_noise":
        if "stddev" in vals:
            sd = r.vector(vals["stddev"], "disturbance.stddev", 6, "nonnegative")
        elif "stddev" in inherit:
            sd = inherit["stddev"]
        else:
            raise r.fail("disturbance.stddev", "missing (required for kind 'white_noise')")
        return Disturbance.white_noise(sd, seed)
    # table
    if "times" not in vals and "times" in inherit and "values" not in vals:
        return base.disturbance
    for k in ("times", "values"):
        if k not in vals:
            raise r.fail(f"disturbance.{k}", "missing (required for kind 'table')")
    if isinstance(vals["times"], list) and len(vals["times"]) > MAX_TABLE_ROWS:
        raise r.fail("disturbance.times", f"at most {MAX_TABLE_ROWS} times (rows), got {len(vals['times'])}")
    times = r.vector(vals["times"], "disturbance.times", None)
    if not times:
        raise r.fail("disturbance.times", "must hold at least one time")
    if any(b <= a for a, b in zip(times, times[1:])):
        raise r.fail("disturbance.times", "must be strictly increasing")
    rows = vals["values"]
    if not isinstance(rows, list) or len(rows) != len(times):
        raise r.fail("disturbance.values", f"must be an array of {len(times)} rows (one per time) of 6 numbers")
    values = [r.vector(row, f"disturbance.values[{i}]", 6) for i, row in enumerate(rows)]
    return Disturbance.table(times, np.array(values, dtype=float))
