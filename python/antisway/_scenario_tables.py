"""Private to :mod:`antisway.scenario_file`: :class:`ScenarioFileError`, the keys that were renamed
or retired, and the schema of a file (``FILE_TABLES``), derived from the C++ configuration tree
(``fields()``, ``members()``) and the scenario's own keys, for the tests and the documentation.
"""

from __future__ import annotations

from typing import Any, Dict, Iterator, Tuple

from antisway import _core
from antisway._core import CraneParams, SimulationConfig, disturbance_keys
from antisway.scenario import _OWN_CONFIG, GAIN_SETS, OWN_FILE_KEYS, reason_of

__all__ = ["FILE_TABLES", "RETIRED", "ScenarioFileError", "reason_of"]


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


_MIGRATE = "antisway migrate rewrites the file"
#: Keys that went away, with what replaces them (said instead of "unknown key").
RETIRED = {"plant_step": "replaced by substeps, the whole number of RK4 steps per control period",
           "disturbance.hold_period": "gone: white noise is held per control period T",
           "reference_start": f"renamed reference.start: the key start of the [reference] table ({_MIGRATE})",
           "moves": f"renamed reference.moves: [[reference.moves]] tables ({_MIGRATE})",
           "reference_limits": f"renamed reference.limits: a [reference.limits] table ({_MIGRATE})",
           "reference.goal": f"the one-move shorthand is gone: a [[reference.moves]] table with at = 0.0, goal "
                             f"and duration ({_MIGRATE})",
           "reference.duration": f"the one-move shorthand is gone: a [[reference.moves]] table with at = 0.0, "
                                 f"goal and duration ({_MIGRATE})"}


def _tree(cls: Any, path: str, skip: Tuple[str, ...] = ()) -> Iterator[Tuple[str, Tuple[str, ...]]]:
    """Every table below ``cls`` by dotted path (``reference.moves[]`` each table of a list), with its keys."""
    members = [m for m in cls.members() if m["name"] not in skip]
    yield path, tuple(f["name"] for f in cls.fields() if f["name"] not in skip) + tuple(m["name"] for m in members)
    for m in members:
        child = getattr(_core, m["type"].removeprefix("sequence of "), None)
        if child is not None and callable(getattr(child, "members", None)):
            sub = f"{path}.{m['name']}" if path else m["name"]
            yield from _tree(child, sub + ("[]" if m["type"].startswith("sequence of ") else ""))


def _file_tables() -> Dict[str, Tuple[str, ...]]:
    tables = dict(_tree(SimulationConfig, ""))
    tables[""] = ("base",) + OWN_FILE_KEYS + tables[""]
    tables["nominal"] = tuple(CraneParams.field_names())
    for table in ("plant", "sensors", "actuator"):
        tables[table] = ("preset",) + tables[table]
    tables["sensors"] = tuple(k for k in tables["sensors"] if k != "seed")
    tables["estimator"] = tuple(k for k in tables["estimator"] if k != "nominal")
    tables["disturbance"] = ("kind",) + tuple(dict.fromkeys(k for keys, _ in disturbance_keys().values() for k in keys
                                                          if k != "seed"))
    tables.pop("estimator.nominal", None)
    tables["gains"] = GAIN_SETS
    for fam in GAIN_SETS:
        tables.update(_tree(_OWN_CONFIG[fam], f"gains.{fam}", skip=("T", "nominal")))
    return tables


#: Every table of a scenario file by dotted path ("" is the top level, "reference.moves[]" each table of
#: that array), with the keys it accepts: the C++ tree's, beside the scenario's own keys and the
#: named presets.
FILE_TABLES: Dict[str, Tuple[str, ...]] = _file_tables()
