"""The envelope metrics of a run (docs/operator.md, "The envelope in a scenario").

Counted on the true plant, the bodies placed with :func:`antisway.kinematics.crane_points`
(the logged rope length when the run hoists), so the payload's swing counts:

* ``zone_intrusions``: samples with the hook or the payload inside a zone (its footprint and
  below its ``z_top``; the margin is the planner's allowance, not part of the zone);
* ``envelope_violations``: samples with the trolley beyond the travel limits ``x``, ``y`` or the
  rope length outside ``rope_length``;
* ``payload_outside_travel``: samples with the payload (with its swing) horizontally beyond the
  travel limits, reported apart: the limits are the trolley's;
* ``min_zone_clearance_m``: the smallest distance of the hook or payload from any zone [m]
  (0 inside one; inf without zones).
"""

from __future__ import annotations

import math
from dataclasses import asdict, dataclass
from typing import Any, Dict, Sequence

import numpy as np

from antisway.kinematics import crane_points

__all__ = ["EnvelopeMetrics", "envelope_metrics", "envelope_counts"]


@dataclass(frozen=True)
class EnvelopeMetrics:
    """The envelope metrics of one run.

    Attributes
    ----------
    zone_intrusions : int
        Samples with the hook or the payload inside a zone.
    envelope_violations : int
        Samples with the trolley beyond the travel limits or the rope outside its range.
    payload_outside_travel : int
        Samples with the payload horizontally beyond the travel limits.
    min_zone_clearance_m : float
        The smallest distance of the hook or payload from any zone [m].
    """

    zone_intrusions: int
    envelope_violations: int
    payload_outside_travel: int
    min_zone_clearance_m: float

    def to_dict(self) -> Dict[str, Any]:
        """The fields as plain data.

        Returns
        -------
        dict
            Field name to int or float.
        """
        return asdict(self)


def _zone_distance(points: np.ndarray, zone: Any) -> np.ndarray:
    """(n,) Euclidean distance of each point from the zone's box (0 inside)."""
    lo = np.array([zone.x[0], zone.y[0], -np.inf])
    hi = np.array([zone.x[1], zone.y[1], zone.z_top])
    gap = np.maximum(np.maximum(lo - points, points - hi), 0.0)
    return np.sqrt(np.sum(gap**2, axis=1))


def _outside(values: np.ndarray, limits: Sequence[float]) -> np.ndarray:
    return (values < limits[0]) | (values > limits[1])


def envelope_counts(q: np.ndarray, rope_length: np.ndarray, l2: float, envelope: Any) -> EnvelopeMetrics:
    """The envelope metrics from logged coordinates.

    Parameters
    ----------
    q : numpy.ndarray, shape (n, 6)
        Coordinates ``[x, y, th1, th2, th3, th4]`` of the true plant.
    rope_length : numpy.ndarray, shape (n,)
        The true hook rope length per sample [m].
    l2 : float
        The rigging length [m].
    envelope : EnvelopeConfig
        Travel limits, rope range and zones.

    Returns
    -------
    EnvelopeMetrics
    """
    q = np.asarray(q, dtype=float)
    rope = np.asarray(rope_length, dtype=float)
    if q.ndim != 2 or q.shape[1] != 6 or rope.shape != (q.shape[0],):
        raise ValueError(f"envelope_counts: q must be (n, 6) and rope_length (n,), got {q.shape} and {rope.shape}")
    _, hook, payload = crane_points(q, rope[:, None], float(l2))
    inside = np.zeros(q.shape[0], dtype=bool)
    clearance = math.inf
    for zone in envelope.zones:
        d = np.minimum(_zone_distance(hook, zone), _zone_distance(payload, zone))
        inside |= d == 0.0
        clearance = min(clearance, float(np.min(d))) if d.size else clearance
    x, y = envelope.x, envelope.y
    trolley_out = _outside(q[:, 0], x) | _outside(q[:, 1], y) | _outside(rope, envelope.rope_length)
    payload_out = _outside(payload[:, 0], x) | _outside(payload[:, 1], y)
    return EnvelopeMetrics(zone_intrusions=int(np.count_nonzero(inside)),
                           envelope_violations=int(np.count_nonzero(trolley_out)),
                           payload_outside_travel=int(np.count_nonzero(payload_out)),
                           min_zone_clearance_m=clearance)


def envelope_metrics(result: Any) -> EnvelopeMetrics:
    """The envelope metrics of a :class:`~antisway.result.SimulationResult`, against its scenario's
    ``simulation.envelope``.

    Parameters
    ----------
    result : SimulationResult

    Returns
    -------
    EnvelopeMetrics
    """
    sim = result.scenario.simulation_config()
    return envelope_counts(result.q, result.rope_length, float(sim.plant.l2), sim.envelope)
