"""The trolley's force balance and the drive, from the logged force, position and hook angle.

Subtracting the hook's swing equation (row 3 of docs/model.md divided by l1) from the trolley's
(row 1) leaves, linearised, the balance of the trolley alone:

    F = M xdd - W th_hook + f tanh(xd / eps) + k |xd| xd

with ``M`` the trolley's mass on that axis (``M1`` or ``M2``), ``W = (m1 + m2) g`` the hanging
weight pulling on it through the rope, and the friction of eq. 1. It is linear in ``M, W, f, k``;
as for the pendulum, smooth test functions move both time derivatives of ``x`` onto themselves.
The drive: a first-order lag with a rate limit (docs/sensing.md); between samples where the
rate limit does not bind the logged applied force follows ``F+ = a F + c1 u+ + c0 u`` with
``a = exp(-T / lag)``, a linear fit.
"""

from __future__ import annotations

import dataclasses
from typing import Optional, Tuple

import numpy as np

from antisway.identification.pendulum import _readings, _speed, _test_functions, _weighted

__all__ = ["DriveFit", "ForceBalance", "fit_drive", "fit_force_balance"]

#: Velocity scale of the smooth Coulomb friction assumed by the fit (``CraneParams().eps_x``) [m/s].
EPS = 0.01
#: Window of the force balance's test functions [s].
_WINDOW = 2.0
#: Contiguous groups of the delete-one-group jackknife.
_GROUPS = 10


@dataclasses.dataclass(frozen=True)
class ForceBalance:
    """The force balance of one axis.

    Attributes
    ----------
    values : numpy.ndarray, shape (4,)
        ``[M, W, f, k]``: trolley mass [kg], hanging weight [N], Coulomb level [N], quadratic
        coefficient [N s^2/m^2].
    cov : numpy.ndarray, shape (4, 4)
        Their delete-one-group jackknife covariance.
    """

    values: np.ndarray
    cov: np.ndarray


@dataclasses.dataclass(frozen=True)
class DriveFit:
    """The drive of one axis.

    Attributes
    ----------
    lag, lag_std : float
        Time constant [s] and its standard deviation.
    rate_limit, rate_std : float
        Rate limit [N/s] and its standard deviation; if it did not bind, the largest rate seen
        (a lower bound) and NaN.
    rate_reached : bool
        Whether the rate limit bound in the log.
    """

    lag: float
    lag_std: float
    rate_limit: float
    rate_std: float
    rate_reached: bool


def _jackknife(A: np.ndarray, b: np.ndarray) -> Tuple[np.ndarray, np.ndarray]:
    """Least squares and the delete-one-group jackknife covariance over contiguous row groups
    (the rows of overlapping windows are correlated; whole groups are left out)."""
    sol = np.linalg.lstsq(A, b, rcond=None)[0]
    groups = np.array_split(np.arange(A.shape[0]), _GROUPS)
    fits = []
    for g in groups:
        keep = np.ones(A.shape[0], dtype=bool)
        keep[g] = False
        fits.append(np.linalg.lstsq(A[keep], b[keep], rcond=None)[0])
    F = np.array(fits)
    d = F - F.mean(axis=0)
    return sol, (len(groups) - 1) / len(groups) * d.T @ d


def fit_force_balance(t: np.ndarray, position: np.ndarray, hook: np.ndarray, force: np.ndarray,
                      latency: float) -> ForceBalance:
    """``M, W, f, k`` of one axis from its force, position and hook angle readings.

    Parameters
    ----------
    t : numpy.ndarray
        Uniform sample times [s].
    position, hook, force : numpy.ndarray
        The axis' trolley position [m], the hook angle in its plane [rad] (readings, NaN
        where none) and the force the drive applied [N].
    latency : float
        The angle readings' latency [s] (from the pendulum fit).

    Returns
    -------
    ForceBalance
    """
    h = float(t[1] - t[0])
    keep = _readings(t, hook[:, None])
    th = np.interp(t + latency, t[keep], hook[keep])
    v = _speed(position, h)
    phi, _, d2 = _test_functions(min(_WINDOW, 0.25 * (t[-1] - t[0])), h)
    hop = max(1, phi.size // 8)
    A = np.column_stack([_weighted(position, d2, h, hop), -_weighted(th, phi, h, hop),
                         _weighted(np.tanh(v / EPS), phi, h, hop), _weighted(np.abs(v) * v, phi, h, hop)])
    sol, cov = _jackknife(A, _weighted(force, phi, h, hop))
    return ForceBalance(sol, cov)


def lagged(command: np.ndarray, lag: float, h: float) -> np.ndarray:
    """The command through a first-order lag of time constant ``lag`` (exact for a held input)."""
    from scipy import signal

    if lag <= 0.0:
        return command.copy()
    a = np.exp(-h / lag)
    return signal.lfilter([1.0 - a], [1.0, -a], command, zi=[a * command[0]])[0]


def fit_lag_from_response(t: np.ndarray, position: np.ndarray, hook: np.ndarray, command: np.ndarray,
                          latency: float) -> float:
    """The drive's lag when only its command is logged: the lag whose lagged command best fits
    the force balance (a one-dimensional search over 0 .. 0.5 s)."""
    from scipy import optimize

    h = float(t[1] - t[0])

    def cost(lag: float) -> float:
        fb = fit_force_balance(t, position, hook, lagged(command, lag, h), latency)
        keep = _readings(t, hook[:, None])
        th = np.interp(t + latency, t[keep], hook[keep])
        phi, _, d2 = _test_functions(min(_WINDOW, 0.25 * (t[-1] - t[0])), h)
        v = _speed(position, h)
        A = np.column_stack([_weighted(position, d2, h, 8), -_weighted(th, phi, h, 8),
                             _weighted(np.tanh(v / EPS), phi, h, 8), _weighted(np.abs(v) * v, phi, h, 8)])
        return float(np.sum((A @ fb.values - _weighted(lagged(command, lag, h), phi, h, 8)) ** 2))

    return float(optimize.minimize_scalar(cost, bounds=(0.0, 0.5), method="bounded", options={"xatol": 1e-4}).x)


def _lag_fit(A: np.ndarray, b: np.ndarray, use: np.ndarray):
    """Least squares ``b = A sol`` over the rows ``use``, with the solution's covariance."""
    sol, *_ = np.linalg.lstsq(A[use], b[use], rcond=None)
    resid = b[use] - A[use] @ sol
    dof = max(int(use.sum()) - A.shape[1], 1)
    return sol, np.linalg.pinv(A[use].T @ A[use]) * float(resid @ resid) / dof


def fit_drive(t: np.ndarray, command: np.ndarray, applied: np.ndarray) -> Optional[DriveFit]:
    """The lag and the rate limit of one axis' drive from its command and applied force.

    Parameters
    ----------
    t : numpy.ndarray
        Uniform sample times [s].
    command, applied : numpy.ndarray
        The commanded and the applied force [N].

    Returns
    -------
    DriveFit or None
        None when the force never changed (nothing to identify).
    """
    h = float(t[1] - t[0])
    step = np.abs(np.diff(applied))
    top = float(step.max())
    if top == 0.0:
        return None
    plateau = step >= (1.0 - 1e-3) * top
    A = np.column_stack([applied[:-1], command[1:], command[:-1]])
    sol, cov = _lag_fit(A, applied[1:], ~plateau)
    # The limit binds where the lag alone would have moved the force further than it moved: a
    # repeated excitation also repeats its largest step, so recurrence alone proves nothing.
    unlimited = np.abs(A @ sol - applied[:-1])
    binds = plateau & (unlimited > (1.0 + 1e-2) * step)
    reached = int(binds.sum()) >= 3
    if reached:
        sol, cov = _lag_fit(A, applied[1:], ~binds & (step < 0.9 * top))
    a, sa = float(sol[0]), float(np.sqrt(max(cov[0, 0], 0.0)))
    lag = -h / np.log(a) if 0.0 < a < 1.0 else 0.0
    lag_std = h * sa / (a * np.log(a) ** 2) if 0.0 < a < 1.0 else float("nan")
    rate_std = float(np.std(step[binds]) / h) if reached else float("nan")
    return DriveFit(float(lag), float(lag_std), top / h, rate_std, reached)
