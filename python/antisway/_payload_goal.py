"""The payload against the goal: its largest distance from the goal over the residual window, the
settle time, and the hoist's rope measures (re-exported by :mod:`antisway.metrics`, whose
docstring defines them). Horizontal distances for a fixed rope, 3D ones for a run with a hoist.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Dict, Optional

import numpy as np

#: Default length of the window at the end of a run for the residual measures [s].
RESIDUAL_WINDOW_S = 5.0
#: Default band around the goal the payload must stay within for the settle time [m] (a port
#: tender's acceptance test: the spreader at rest within +-50 mm).
SETTLE_BAND_M = 0.05


def _window(t: np.ndarray, window: float) -> np.ndarray:
    return t >= t[-1] - window - 1e-12


def _goal_distance(payload_xy: np.ndarray, goal: np.ndarray) -> np.ndarray:
    """Horizontal distance (payload (n, 2), goal (2,)), or in 3D (payload (n, 3), goal (3,))."""
    p = np.asarray(payload_xy, dtype=float)
    g = np.asarray(goal, dtype=float)
    if p.ndim != 2 or p.shape[1] not in (2, 3) or g.shape != (p.shape[1],):
        raise ValueError(f"payload_xy must have shape (n, 2) and goal (2,), or (n, 3) and (3,) in 3D, got {p.shape} "
                         f"and {g.shape}")
    if p.shape[1] == 2:
        return np.hypot(p[:, 0] - g[0], p[:, 1] - g[1])
    return np.sqrt(np.sum((p - g) ** 2, axis=1))


def payload_position_error(t: np.ndarray, payload_xy: np.ndarray, goal: np.ndarray,
                           window: float = RESIDUAL_WINDOW_S) -> float:
    """The largest distance of the payload from the goal over the last ``window``.

    Parameters
    ----------
    t : numpy.ndarray, shape (n,)
        Sample times [s].
    payload_xy : numpy.ndarray, shape (n, 2) or (n, 3)
        The payload's horizontal position ``(x, y)``, or ``(x, y, z)`` for a run with a hoist [m].
    goal : numpy.ndarray, shape (2,) or (3,)
        Where the reference ends, of the same dimension [m].
    window : float, optional
        Length of the final window [s] (:data:`RESIDUAL_WINDOW_S`).

    Returns
    -------
    float
        ``max sqrt((x_p - x_g)^2 + (y_p - y_g)^2)`` over ``t >= t_end - window`` [m], with the
        ``(z_p - z_g)^2`` term in 3D.
    """
    t = np.asarray(t, dtype=float)
    dist = _goal_distance(payload_xy, goal)
    if dist.shape != t.shape or t.size == 0:
        raise ValueError(f"t must have shape ({dist.shape[0]},) and at least one sample, got {t.shape}")
    return float(np.max(dist[_window(t, window)]))


def settle_time(t: np.ndarray, payload_xy: np.ndarray, goal: np.ndarray, arrival_time: float,
                band: float = SETTLE_BAND_M) -> float:
    """Time from the reference's arrival at the goal until the payload stays within ``band`` of it.

    Parameters
    ----------
    t : numpy.ndarray, shape (n,)
        Sample times [s].
    payload_xy : numpy.ndarray, shape (n, 2) or (n, 3)
        The payload's horizontal position ``(x, y)``, or ``(x, y, z)`` for a run with a hoist [m].
    goal : numpy.ndarray, shape (2,) or (3,)
        Where the reference ends, of the same dimension [m].
    arrival_time : float
        When the reference arrives at the goal [s].
    band : float, optional
        Radius of the band around the goal [m] (:data:`SETTLE_BAND_M`, 0.05 m); positive.

    Returns
    -------
    float
        ``t_s - arrival_time`` [s], where ``t_s`` is the first sample at or after the arrival
        from which on every distance from the goal (horizontal, or 3D) is at most ``band``: 0 when the
        payload is within the band from the arrival on, NaN when it is outside at the last
        sample or the run ends before the arrival.
    """
    if not band > 0:
        raise ValueError(f"settle band must be > 0 m, got {band!r}")
    t = np.asarray(t, dtype=float)
    dist = _goal_distance(payload_xy, goal)
    if dist.shape != t.shape:
        raise ValueError(f"t must have shape ({dist.shape[0]},), got {t.shape}")
    after = np.nonzero(t >= arrival_time - 1e-12)[0]
    if after.size == 0:
        return math.nan
    outside = after[dist[after] > band]
    if outside.size == 0:
        return 0.0
    if outside[-1] + 1 >= t.size:
        return math.nan
    return float(t[outside[-1] + 1] - arrival_time)


@dataclass(frozen=True)
class HoistTrace:
    """What the hoist metrics read of a run with a hoist.

    Parameters
    ----------
    rope_length : numpy.ndarray, shape (n,)
        The true hook rope length [m].
    rope_goal : float
        The rope length the last move asked for [m].
    hoist_force : numpy.ndarray, shape (n,)
        The hoist force ``F_h`` [N].
    """

    rope_length: np.ndarray
    rope_goal: float
    hoist_force: np.ndarray


def _hoist_measures(hoist: Optional[HoistTrace]) -> Dict[str, float]:
    """``rope_length_error_m`` and ``hoist_force_peak_N`` of :class:`Metrics` (NaN without a hoist)."""
    if hoist is None:
        return {"rope_length_error_m": math.nan, "hoist_force_peak_N": math.nan}
    rope = np.asarray(hoist.rope_length, dtype=float)
    force = np.asarray(hoist.hoist_force, dtype=float)
    if rope.ndim != 1 or rope.size == 0 or force.shape != rope.shape:
        raise ValueError(f"HoistTrace: rope_length and hoist_force must have the same shape (n,), n >= 1, got "
                         f"{rope.shape} and {force.shape}")
    return {"rope_length_error_m": float(abs(rope[-1] - hoist.rope_goal)),
            "hoist_force_peak_N": float(np.max(np.abs(force)))}
