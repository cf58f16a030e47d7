"""Private to :mod:`antisway.scenario_file`: the ``[sensors]``, ``[estimator]`` and ``[actuator]``
tables. Each starts from the base scenario's value, or from a named preset (``preset = "..."``;
the estimator has its ``kind`` instead), and the fields given beside it override it. The keys
and their kinds come from the C++ field tables (``SensorConfig.fields()`` ...), so a field added
in C++ is a key of the file without a change here.
"""

from __future__ import annotations

from typing import Any, Callable, Dict, Mapping, Tuple

from antisway._core import (
    ActuatorConfig,
    ConfigError,
    EstimatorConfig,
    SensorConfig,
    actuator_preset,
    actuator_preset_names,
    crane_actuator_preset,
    crane_sensor_preset,
    sensor_preset,
    sensor_preset_names,
)

__all__ = ["SENSING_TABLES", "read_sensing"]

#: Fields a file does not set: the seed is the scenario's, the estimator's model its nominal plant.
_NOT_IN_FILES = {"sensors": ("seed",), "estimator": ()}

#: table -> (class, preset function, preset names, base attribute)
_SPECS: Dict[str, Tuple[Any, Callable[[str], Any], Tuple[str, ...]]] = {
    "sensors": (SensorConfig, sensor_preset, tuple(sensor_preset_names())),
    "actuator": (ActuatorConfig, actuator_preset, tuple(actuator_preset_names())),
    "estimator": (EstimatorConfig, lambda name: EstimatorConfig(), ()),
}


def _field_names(table: str) -> Tuple[str, ...]:
    cls = _SPECS[table][0]
    return tuple(f["name"] for f in cls.fields() if f["name"] not in _NOT_IN_FILES.get(table, ()))


#: The keys each table accepts (merged into scenario_file's FILE_TABLES).
SENSING_TABLES: Dict[str, Tuple[str, ...]] = {
    "sensors": ("preset",) + _field_names("sensors"),
    "actuator": ("preset",) + _field_names("actuator"),
    "estimator": _field_names("estimator"),
}


def read_sensing(r: Any, doc: Mapping[str, Any], base: Any, field_value: Callable[..., Any],
                 core_reason: Callable[[Exception], str], crane: Any = None) -> Dict[str, Any]:
    """The scenario keywords ``sensors``, ``estimator``, ``actuator`` the file sets.

    Parameters
    ----------
    r : _Reader
        The file's reader (its errors name the file and the dotted key).
    doc : mapping
        The parsed document.
    base : Scenario
        The scenario the file starts from.
    field_value : callable
        ``_field_value(r, v, key, spec)`` of scenario_file (a TOML value of a field-table field).
    core_reason : callable
        ``_core_reason(exc)``: the reason of a value the C++ check refused.
    crane : CraneParams, optional
        The plant: a drive preset and the sensors' applied-force report are sized for it
        (``crane_actuator_preset``, ``crane_sensor_preset``; the lab's as is).

    Returns
    -------
    dict
        Only the tables present in the file.
    """
    out: Dict[str, Any] = {}
    for table in ("sensors", "estimator", "actuator"):
        if table not in doc:
            continue
        t = r.table(doc, table, SENSING_TABLES[table])
        cls, preset, names = _SPECS[table]
        cfg = getattr(base, table)
        if "preset" in t:
            name = r.string(t["preset"], f"{table}.preset", names)
            cfg = _crane_preset(table, name, crane) if crane is not None else preset(name)
        specs = {f["name"]: f for f in cls.fields()}
        for k, v in t.items():
            if k == "preset":
                continue
            val = field_value(r, v, f"{table}.{k}", specs[k])
            try:
                cfg = cfg.replace(**{k: val})
            except ConfigError as exc:
                raise r.fail(f"{table}.{k}", core_reason(exc)) from None
        out[table] = cfg
    return out


def _crane_preset(table: str, name: str, crane: Any) -> Any:
    """The preset ``name`` of ``table`` sized for ``crane`` (the estimator's has no size)."""
    if table == "actuator":
        return crane_actuator_preset(name, crane)
    if table == "sensors":
        return crane_sensor_preset(name, crane)
    return _SPECS[table][1](name)
