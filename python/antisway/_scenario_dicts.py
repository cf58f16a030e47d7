"""A scenario's records as the plain tables of a scenario file: numbers and arrays as plain
Python data, the sensing chain's tables, the disturbance and the moves.

Used by :meth:`antisway.scenario.Scenario.to_dict` (which re-exports the public names).
"""

from __future__ import annotations

import math
from typing import Any, Dict, Mapping

import numpy as np

from antisway._core import ActuatorConfig, Disturbance, EstimatorConfig, Move, SensorConfig


def plain(v: Any) -> Any:
    """A value as plain Python data (numpy arrays and scalars become lists, floats and ints).

    Parameters
    ----------
    v : object
        A number, a numpy array or scalar, or a (nested) list or tuple of them.

    Returns
    -------
    object
        ``float``/``int`` scalars and lists; anything else unchanged.
    """
    if isinstance(v, np.ndarray):
        return [float(x) for x in v.tolist()]
    if isinstance(v, (list, tuple)):
        return [plain(x) for x in v]
    if isinstance(v, Mapping):
        return {k: plain(x) for k, x in v.items()}
    if isinstance(v, np.floating):
        return float(v)
    if isinstance(v, np.integer):
        return int(v)
    return v


def sensing_tables(sensors: SensorConfig, estimator: EstimatorConfig, actuator: ActuatorConfig) -> Dict[str, Any]:
    """The ``[sensors]``, ``[estimator]`` and ``[actuator]`` tables of a scenario file.

    Each table is written only when it differs from the ideal default, every field explicit
    (the sensors' seed and the estimator's model come from the scenario's seed and nominal).

    Parameters
    ----------
    sensors : SensorConfig
    estimator : EstimatorConfig
    actuator : ActuatorConfig

    Returns
    -------
    dict
        Zero to three tables by name.
    """
    out: Dict[str, Any] = {}
    for key, cfg, default, skip in (("sensors", sensors, SensorConfig(), ("seed",)),
                                    ("estimator", estimator, EstimatorConfig(), ("nominal",)),
                                    ("actuator", actuator, ActuatorConfig(), ())):
        mine = {k: plain(v) for k, v in cfg.to_dict().items() if k not in skip}
        if mine != {k: plain(v) for k, v in default.to_dict().items() if k not in skip}:
            out[key] = mine
    return out


def disturbance_dict(d: Disturbance) -> Dict[str, Any]:
    """A disturbance as the ``[disturbance]`` table of a scenario file.

    Parameters
    ----------
    d : Disturbance
        The disturbance.

    Returns
    -------
    dict
        ``kind`` and the keys of that kind (plain lists and floats).
    """
    raw = d.to_dict()
    kind = raw["kind"]
    if kind == "none":
        return {"kind": "none"}
    if kind == "harmonic":
        return {"kind": kind, "amplitude": plain(raw["amplitude"]), "omega": plain(raw["omega"]),
                "phase": plain(raw["phase"])}
    if kind == "white_noise":
        return {"kind": kind, "stddev": plain(raw["stddev"])}
    values = np.asarray(raw["values"], dtype=float).reshape(-1, 6)
    return {"kind": kind, "times": plain(raw["times"]), "values": [plain(r) for r in values]}


def move_dict(m: Move) -> Dict[str, Any]:
    """A move as a ``[[reference.moves]]`` entry of a scenario file.

    Parameters
    ----------
    m : Move
        The move.

    Returns
    -------
    dict
        ``at``, ``goal``, unless it is derived from the limits (NaN), ``duration``, and where the
        move has a hoist goal, ``rope_length``.
    """
    out: Dict[str, Any] = {"at": float(m.at), "goal": plain(m.goal)}
    if not np.all(np.isnan(m.duration)):
        out["duration"] = plain(m.duration)
    if not math.isnan(m.rope_length):
        out["rope_length"] = float(m.rope_length)
    return out
