"""Identification of a crane from a logged experiment (docs/commissioning.md).

:func:`identify` estimates from a log (:func:`read_log`: a result file of ``antisway run
--save``, a CSV or a Parquet file) the rope lengths ``l1``, ``l2`` and the payload's share of
the hanging mass from the swing (:mod:`~antisway.identification.pendulum`), the trolley masses,
the hanging weight and the friction of each axis from the trolley's force balance, and the
drive's lag and rate limit from its command and applied force
(:mod:`~antisway.identification.trolley`), each with a standard deviation;
:meth:`Identification.scenario_toml` writes them as a scenario file.

Examples
--------
>>> import antisway
>>> from antisway.identification import identify, log_from_result
>>> sc = antisway.crane_scenario("overhead_10t")
>>> crane = identify(log_from_result(antisway.simulate(sc, "zv_pd"))).crane()  # doctest: +SKIP
"""

from __future__ import annotations

import dataclasses
from typing import Dict, List, Optional

import numpy as np

from antisway._core import CraneParams
from antisway.identification.log import ExperimentLog, LogError, log_from_frame, log_from_result, read_log
from antisway.identification.pendulum import PendulumFit, Plane, fit_pendulum, held_modes
from antisway.identification.trolley import EPS, DriveFit, fit_drive, fit_force_balance, fit_lag_from_response, lagged
from antisway.identification.report import Estimate, Identification

__all__ = ["Estimate", "ExperimentLog", "Identification", "LogError", "identify", "log_from_frame",
           "log_from_result", "read_log"]

_PLANES = (("x", 0, 0, 2), ("y", 1, 1, 3))  # name, trolley axis, hook and payload angle columns


def _planes(log: ExperimentLog) -> List[Plane]:
    out = []
    for name, axis, hook, payload in _PLANES:
        ok = np.isfinite(log.angles[:, hook]) & np.isfinite(log.angles[:, payload])
        if ok.sum() >= 100:
            out.append(Plane(name, log.position[:, axis], log.angles[:, hook], log.angles[:, payload]))
    return out


def _delta(f, x: np.ndarray, cov: np.ndarray) -> float:
    """Standard deviation of f(x) by the delta method (a central-difference gradient)."""
    grad = np.zeros(x.size)
    for i in range(x.size):
        step = 1e-6 * max(abs(x[i]), 1e-6)
        e = np.zeros(x.size)
        e[i] = step
        grad[i] = (f(x + e) - f(x - e)) / (2 * step)
    return float(np.sqrt(max(grad @ cov @ grad, 0.0)))


def _pendulum_estimates(fit: PendulumFit, g: float) -> Dict[str, Estimate]:
    idx = [fit.names.index(n) for n in ("l1", "l2", "r")]
    x, cov = fit.values[idx], fit.cov[np.ix_(idx, idx)]
    how = "output-error fit of the swing: s^2 (J^T J)^-1 at the optimum"
    out = {n: Estimate(fit.value(n), fit.std(n), u, how) for n, u in (("l1", "m"), ("l2", "m"), ("latency", "s"))}
    out["payload_share"] = Estimate(float(x[2]), float(np.sqrt(cov[2, 2])), "-", how + " (m2 / (m1 + m2))")
    out["mass_ratio"] = Estimate(x[2] / (1 - x[2]), _delta(lambda v: v[2] / (1 - v[2]), x, cov), "-",
                                 how + ", delta method (m2 / m1)")
    for j, mode in enumerate(("omega_slow", "omega_fast")):
        out[mode] = Estimate(float(held_modes(*x, g)[j]), _delta(lambda v, j=j: held_modes(*v, g)[j], x, cov), "rad/s",
                             how + ", delta method (undamped, trolley motion as the input)")
    return out


def _axis_force(log: ExperimentLog, axis: int, hook: np.ndarray, latency: float) -> Optional[np.ndarray]:
    """The force the drive applied on an axis: logged, or the command through the lag fitted to
    the trolley's response; None without a force command."""
    if log.applied is not None and np.all(np.isfinite(log.applied[:, axis])):
        return log.applied[:, axis]
    if log.command is None or log.speed_drive or not np.all(np.isfinite(log.command[:, axis])):
        return None
    lag = fit_lag_from_response(log.t, log.position[:, axis], hook, log.command[:, axis], latency)
    return lagged(log.command[:, axis], lag, log.T)


def _drives(log: ExperimentLog) -> Dict[str, DriveFit]:
    out: Dict[str, DriveFit] = {}
    if log.command is None or log.applied is None or log.speed_drive:
        return out
    for axis, c in enumerate("xy"):
        if np.all(np.isfinite(log.command[:, axis])) and np.all(np.isfinite(log.applied[:, axis])):
            fit = fit_drive(log.t, log.command[:, axis], log.applied[:, axis])
            if fit is not None:
                out[c] = fit
    return out


def identify(log: ExperimentLog) -> Identification:
    """Identify the crane of a logged experiment.

    Parameters
    ----------
    log : ExperimentLog
        From :func:`read_log` or :func:`log_from_result`.

    Returns
    -------
    Identification
        The estimates with their standard deviations; ``crane()`` and ``scenario_toml()``.

    Raises
    ------
    ValueError
        A log without both angles of a plane, or without a force on any axis (the masses and the
        friction need the trolley's force balance).
    """
    fit = fit_pendulum(_planes(log), log.t, log.g)
    est = _pendulum_estimates(fit, log.g)
    latency = fit.value("latency")
    balance = {}
    for name, axis, hook, _ in _PLANES:
        if not np.isfinite(log.angles[:, hook]).any():
            continue
        force = _axis_force(log, axis, log.angles[:, hook], latency)
        if force is not None:
            balance[name] = fit_force_balance(log.t, log.position[:, axis], log.angles[:, hook], force, latency)
    if not balance:
        raise ValueError(f"{log.source}: no axis with a force (F_x or F_y) and its hook angle: the masses and the "
                         "friction cannot be identified")
    return Identification.assemble(log, fit, est, balance, _drives(log))
