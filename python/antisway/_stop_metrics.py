"""The measures of a stop (an operator stop, an emergency stop or the fault reaction): how far
the trolley travels after it, when it is at rest, and how much the load still swings.

From the stop's time ``t0`` (``SimulationSummary.stop_at``) on:

* ``stop_distance_m``: per axis the farthest the trolley gets from where it was at ``t0``
  (``max |x(t) - x(t0)|``, an overshoot included);
* ``rest_distance_m``: per axis how far from there the trolley is when it comes to rest (at
  ``stop_time_s``; NaN when it does not);
* ``reference_stop_distance_m``: the same of the reference, whose controlled stop is the
  time-optimal one at its acceleration and jerk limits (the braking distance at the limits);
* ``stop_time_s``: from ``t0`` until the trolley's speed stays below ``rest_speed`` on both axes
  (NaN when it does not by the end of the run);
* ``swing_after_stop_rad``: the largest hook or payload angle from ``t0 + swing_delay`` to the end;
* ``swing_settle_s``: from ``t0`` until every angle stays below ``swing_band`` (NaN when not).
"""

from __future__ import annotations

import math
from dataclasses import asdict, dataclass
from typing import Any, Dict, Tuple

import numpy as np

__all__ = ["StopMetrics", "stop_metrics", "REST_SPEED_M_S", "SWING_BAND_RAD", "SWING_DELAY_S"]

#: A trolley slower than this on both axes is at rest [m/s].
REST_SPEED_M_S = 0.01
#: The swing band of the settle time [rad] and the delay after the stop of the swing measure [s].
SWING_BAND_RAD = 5e-3
SWING_DELAY_S = 10.0


@dataclass(frozen=True)
class StopMetrics:
    """The measures of one stop (the module docstring defines each); NaN where there was no stop.

    Attributes
    ----------
    stop_at : float
        The stop's time [s].
    stop_distance_m, rest_distance_m, reference_stop_distance_m : tuple of float
        Per axis the trolley's largest travel after the stop, its distance when at rest, and
        the reference's travel (the braking distance at the limits) [m].
    stop_time_s : float
        Until the trolley stays below the rest speed [s].
    swing_after_stop_rad : float
        The largest swing angle from the swing delay after the stop on [rad].
    swing_settle_s : float
        Until every swing angle stays below the band [s].
    """

    stop_at: float
    stop_distance_m: Tuple[float, float]
    rest_distance_m: Tuple[float, float]
    reference_stop_distance_m: Tuple[float, float]
    stop_time_s: float
    swing_after_stop_rad: float
    swing_settle_s: float

    def to_dict(self) -> Dict[str, Any]:
        """Every field as plain floats and lists.

        Returns
        -------
        dict
            Field name to value; tuples become lists.
        """
        return {k: list(v) if isinstance(v, tuple) else v for k, v in asdict(self).items()}


def _stays_below(t: np.ndarray, value: np.ndarray, bound: float, t0: float) -> float:
    """From ``t0`` until ``value`` stays below ``bound`` to the end [s]; NaN when it ends above it."""
    after = np.nonzero(t >= t0 - 1e-12)[0]
    above = after[value[after] >= bound]
    if above.size == 0:
        return 0.0
    if above[-1] + 1 >= t.size:
        return math.nan
    return float(t[above[-1] + 1] - t0)


def stop_metrics(t: np.ndarray, q: np.ndarray, qd: np.ndarray, q_ref: np.ndarray, stop_at: float,
                 rest_speed: float = REST_SPEED_M_S, swing_band: float = SWING_BAND_RAD,
                 swing_delay: float = SWING_DELAY_S) -> StopMetrics:
    """The measures of the stop at ``stop_at`` of one run.

    Parameters
    ----------
    t : numpy.ndarray, shape (n,)
        Control-sample times [s].
    q, qd : numpy.ndarray, shape (n, 6)
        The plant's coordinates and rates.
    q_ref : numpy.ndarray, shape (n, 2)
        The reference's trolley position [m].
    stop_at : float
        The stop's time [s] (NaN: no stop; every measure is then NaN).
    rest_speed, swing_band, swing_delay : float, optional
        The rest speed [m/s], the settle band of the swing [rad] and the delay of the swing
        measure after the stop [s].

    Returns
    -------
    StopMetrics
        The measures.
    """
    nan2 = (math.nan, math.nan)
    t = np.asarray(t, dtype=float)
    if not math.isfinite(stop_at) or t.size == 0 or stop_at > t[-1]:
        return StopMetrics(stop_at, nan2, nan2, nan2, math.nan, math.nan, math.nan)
    q, qd, q_ref = (np.asarray(a, dtype=float) for a in (q, qd, q_ref))
    k0 = int(np.searchsorted(t, stop_at - 1e-12))
    travel = np.max(np.abs(q[k0:, :2] - q[k0, :2]), axis=0)
    ref_travel = np.max(np.abs(q_ref[k0:] - q_ref[k0]), axis=0)
    speed = np.max(np.abs(qd[:, :2]), axis=1)
    swing = np.max(np.abs(q[:, 2:6]), axis=1)
    late = t >= stop_at + swing_delay - 1e-12
    stop_time = _stays_below(t, speed, rest_speed, stop_at)
    rest = nan2
    if math.isfinite(stop_time):
        k_rest = int(np.searchsorted(t, stop_at + stop_time - 1e-12))
        rest = tuple(float(abs(q[k_rest, i] - q[k0, i])) for i in range(2))
    return StopMetrics(
        stop_at=float(stop_at),
        stop_distance_m=(float(travel[0]), float(travel[1])),
        rest_distance_m=rest,
        reference_stop_distance_m=(float(ref_travel[0]), float(ref_travel[1])),
        stop_time_s=stop_time,
        swing_after_stop_rad=float(np.max(swing[late])) if late.any() else math.nan,
        swing_settle_s=_stays_below(t, swing, swing_band, stop_at),
    )
