"""A scenario's records as the plain tables of a scenario file: numbers and arrays as plain
Python data, the sensing chain's tables and the moves (the disturbance's table is the
configuration tree's own, ``SimulationConfig.to_dict(deep=True)["disturbance"]``).

Used by :meth:`antisway.scenario.Scenario.to_dict` (which re-exports the public names).
"""

from __future__ import annotations

from typing import Any, Dict, Mapping

import numpy as np

from antisway._core import ActuatorConfig, EstimatorConfig, Move, SensorConfig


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


def move_dict(m: Move) -> Dict[str, Any]:
    """A move as a ``[[reference.moves]]`` entry of a scenario file: ``Move.to_dict(deep=True)``
    without the keys left NaN (a duration derived from the limits, no hoist goal).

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
    return {k: v for k, v in m.to_dict(deep=True).items() if not np.all(np.isnan(v))}
