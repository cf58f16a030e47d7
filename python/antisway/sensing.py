"""Sensors, drives and the state estimator between the plant and the controller (docs/sensing.md).

The chain itself is C++ (``SensorConfig``, ``ActuatorConfig``, ``EstimatorConfig``,
``StateEstimator``); this module names its presets for scenarios and measures what it did to a
run: the estimator's error against the true plant state and the chain's events.

Examples
--------
>>> import antisway
>>> sc = antisway.scenario1().replace(**antisway.sensing_chain("industrial"))
>>> sc.estimator.kind
'kalman'
"""

from __future__ import annotations

import math
from typing import Any, Dict, Optional

import numpy as np

from antisway._core import (
    ActuatorConfig,
    CraneParams,
    EstimatorConfig,
    actuator_preset,
    actuator_preset_names,
    crane_actuator_preset,
    crane_sensor_preset,
    with_designed_noise,
    sensor_preset,
    sensor_preset_names,
)

__all__ = ["ACTUATOR_PRESETS", "SENSOR_PRESETS", "estimation_error", "sensing_chain", "sensing_row", "uses_sensing"]


def sensing_chain(sensors: str = "ideal", actuator: Optional[str] = None,
                  estimator: Optional[str] = None, crane: Optional[CraneParams] = None) -> Dict[str, Any]:
    """The ``sensors``, ``actuator`` and ``estimator`` of a named chain, for ``Scenario.replace``.

    Parameters
    ----------
    sensors : str, optional
        A sensor preset: ``'ideal'`` (default), ``'lab'`` or ``'industrial'``.
    actuator : str, optional
        A drive preset (``'ideal'``, ``'industrial'``, ``'industrial_speed'``); default: the
        preset of the sensors' name when there is one (``'industrial'``), else ``'ideal'``.
    estimator : str, optional
        ``'truth'``, ``'difference'`` or ``'kalman'``; default ``'truth'`` for ideal sensors,
        ``'kalman'`` otherwise.
    crane : CraneParams, optional
        The crane (the plant and the estimator's model): the drive and the sensors' applied-force
        report are sized for it and the Kalman filter's noise densities designed for it
        (docs/cranes.md); default: the lab's.

    Returns
    -------
    dict
        ``sensors`` (SensorConfig), ``actuator`` (ActuatorConfig), ``estimator``
        (EstimatorConfig; its input is ``'none'`` on a speed-commanded drive whose applied
        force is not reported).

    Raises
    ------
    ConfigError
        An unknown preset name.
    ValueError
        An unknown estimator kind, or a name that is not a str (bytes included).
    """
    for arg, value in (("sensors", sensors), ("actuator", actuator), ("estimator", estimator)):
        if not isinstance(value, str) and (value is not None or arg == "sensors"):
            raise ValueError(f"sensing_chain: {arg} must be a name (a str), got {value!r}")
    s = sensor_preset(sensors) if crane is None else crane_sensor_preset(sensors, crane)
    if actuator is None:
        actuator = sensors if sensors in actuator_preset_names() else "ideal"
    a = actuator_preset(actuator) if crane is None else crane_actuator_preset(actuator, crane)
    kinds = [str(c) for c in next(f for f in EstimatorConfig.fields() if f["name"] == "kind")["choices"]]
    kind = estimator or ("truth" if sensors == "ideal" else "kalman")
    if kind not in kinds:
        raise ValueError(f"estimator must be one of {', '.join(repr(k) for k in kinds)}, got {kind!r}")
    e = EstimatorConfig(kind=kind, input="none" if str(a.mode) == "speed" and not _reports_force(s) else "force")
    if crane is not None:
        e = with_designed_noise(e.replace(nominal=crane))
    return {"sensors": s, "actuator": a, "estimator": e}


def uses_sensing(scenario: Any) -> bool:
    """Whether a scenario's controllers see anything else than the exact state and ideal drives.

    Parameters
    ----------
    scenario : Scenario

    Returns
    -------
    bool
    """
    return str(scenario.estimator.kind) != "truth" or scenario.actuator != ActuatorConfig()


def _rms(a: np.ndarray) -> np.ndarray:
    with np.errstate(invalid="ignore"):
        ok = np.isfinite(a)
        n = ok.sum(axis=0)
        s = np.where(ok, a, 0.0)
        return np.where(n > 0, np.sqrt((s * s).sum(axis=0) / np.maximum(n, 1)), math.nan)


def estimation_error(result: Any) -> Dict[str, np.ndarray]:
    """The error of what the controller was given against the true plant state.

    Parameters
    ----------
    result : SimulationResult
        A run; with the ideal chain the error is zero.

    Returns
    -------
    dict
        ``q_rms``, ``qd_rms`` (6,): RMS over the samples of ``q_est - q``, ``qd_est - qd`` (NaN
        samples, an estimator fault, left out); ``q_max``, ``qd_max`` (6,): the largest.
    """
    if "q_est" not in result.arrays:
        z = np.zeros(6)
        return {"q_rms": z, "qd_rms": z, "q_max": z, "qd_max": z}
    eq = result.arrays["q_est"] - result.q
    ev = result.arrays["qd_est"] - result.qd
    with np.errstate(invalid="ignore"):
        return {"q_rms": _rms(eq), "qd_rms": _rms(ev), "q_max": np.nanmax(np.abs(eq), axis=0, initial=0.0),
                "qd_max": np.nanmax(np.abs(ev), axis=0, initial=0.0)}


def sensing_row(result: Any) -> Dict[str, Any]:
    """The chain's part of a run's summary row (:func:`antisway.analysis.run_summary`).

    Parameters
    ----------
    result : SimulationResult

    Returns
    -------
    dict
        ``estimator_rms_{x,y,th1..th4}`` and ``estimator_rms_rate_{...}`` (true-state error of
        the controller's input), ``dropped_readings``, ``estimator_coasting``,
        ``estimator_faults``, ``actuator_limited`` (RK4 steps), ``latched`` (the controller
        latched a fault).
    """
    err = estimation_error(result)
    names = ("x", "y", "th1", "th2", "th3", "th4")
    row: Dict[str, Any] = {}
    for i, n in enumerate(names):
        row[f"estimator_rms_{n}"] = float(err["q_rms"][i])
        row[f"estimator_rms_rate_{n}"] = float(err["qd_rms"][i])
    for k in ("dropped_readings", "estimator_coasting", "estimator_faults", "actuator_limited"):
        row[k] = int(getattr(result.summary, k))
    row["latched"] = bool(np.any(np.asarray(result.control_status) == 3))
    return row


#: The preset names, for the command line (their definitions are C++: sensors.cpp, actuator.cpp).
SENSOR_PRESETS = tuple(sensor_preset_names())


def _reports_force(sensors: Any) -> bool:
    """Whether the drives of both axes report the force they applied (the estimator's input then)."""
    return bool(np.all(np.asarray(sensors.force_measured, dtype=float) == 1.0))
ACTUATOR_PRESETS = tuple(actuator_preset_names())
