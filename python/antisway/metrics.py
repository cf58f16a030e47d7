"""Performance indices of a closed-loop run (Tables 2-3 of the paper and a few more).

Every integral is the trapezoidal rule on the control-sample grid ``t_k = k T`` of the run,
from its first to its last sample; time weights use the simulation time ``t`` (starting at 0):

=====  ====================
ISE    int e^2 dt
ITSE   int t e^2 dt
IAE    int |e| dt
ITAE   int t |e| dt
=====  ====================

For a vector output the squares (or absolute values) are summed over its components before
integrating: the trolley position error ``e_a = q_a - q_r`` sums x and y, the hook swing sums
``th1`` and ``th2``, the payload swing ``th3`` and ``th4``.

The sufficient condition of the stability proof is evaluated by :mod:`antisway.stability`
(re-exported here). Beyond the tables: the largest tracking error per axis, the largest hook and payload angle
(over both angles of each), the residual payload swing (the largest payload angle over the
last ``residual_window`` seconds), peak and RMS force per axis (RMS by the same trapezoidal
rule), the chattering measure: total variation of the force per second,
``sum_k |F_{k+1} - F_k| / (t_end - t_0)`` per axis, and the largest force step
``max_k |F_k - F_{k-1}|`` per axis. ``F`` is the controller's force command ``F_k`` (after its
force limit, held over the period): the force the plant receives with the ideal drive. With a
drive model (lag, rate limit) the applied force differs (``SimulationResult.applied_force``),
and on a speed-commanded drive ``F_k`` is the law's force, the drive being given a speed.

Where the payload's position and the goal are given (:meth:`SimulationResult.metrics` gives
them from the plant's rope lengths and the scenario's last goal), also the payload position
error (the largest distance of the payload from the goal over the residual window) and the
settle time (from the reference's arrival at the goal until the payload stays within
``settle_band`` of it): horizontal distances for a fixed rope, 3D ones for a run with a hoist.
"""

from __future__ import annotations

import math
from dataclasses import asdict, dataclass
from typing import Any, Dict, Optional, Tuple

import numpy as np

from antisway._stop_metrics import StopMetrics, stop_metrics  # noqa: F401 (the stop's measures, re-exported)
from antisway.stability import StabilityCondition, stability_condition
from antisway._envelope_metrics import EnvelopeMetrics, envelope_metrics  # noqa: F401 (docs/operator.md)
from antisway._indices import _as_2d, iae, integral_indices, ise, itae, itse, trapezoid  # noqa: F401 (re-exported)
from antisway._payload_goal import (RESIDUAL_WINDOW_S, SETTLE_BAND_M, HoistTrace, _hoist_measures,  # noqa: F401
                                    _window, payload_position_error, settle_time)

__all__ = [
    "INDICES",
    "OUTPUTS",
    "CONVERGED_ERROR_M",
    "OUTPUT_LABELS",
    "RESIDUAL_WINDOW_S",
    "SETTLE_BAND_M",
    "ConvergenceThresholds",
    "HoistTrace",
    "Metrics",
    "StabilityCondition",
    "compute_metrics",
    "iae",
    "integral_indices",
    "ise",
    "itae",
    "itse",
    "max_force_step",
    "payload_position_error",
    "settle_time",
    "stability_condition",
    "total_variation_rate",
    "trapezoid",
]

#: Output variables of Tables 2-3, in table order (the keys of ``Metrics.indices``).
OUTPUTS: Tuple[str, ...] = ("trolley_position", "hook_swing", "payload_swing")
#: Performance indices of Tables 2-3, in table order.
INDICES: Tuple[str, ...] = ("ISE", "ITSE", "IAE", "ITAE")
#: Human-readable names of the outputs, as the tables print them.
OUTPUT_LABELS: Dict[str, str] = {
    "trolley_position": "Trolley position",
    "hook_swing": "Hook swing angle",
    "payload_swing": "Payload swing angle",
}
#: A tracking error below this counts as "converged to zero" [m] (an a-priori choice, see
#: docs/reproduction.md).
CONVERGED_ERROR_M = 1.0e-3
def total_variation_rate(t: np.ndarray, signal: np.ndarray) -> np.ndarray:
    """Total variation per second of each column: ``sum |x_{k+1} - x_k| / (t_end - t_0)``.

    Parameters
    ----------
    t : numpy.ndarray, shape (n,)
        Sample times [s].
    signal : numpy.ndarray, shape (n,) or (n, k)
        Samples.

    Returns
    -------
    numpy.ndarray, shape (k,)
        Per column, in signal units per second; zeros for fewer than two samples.
    """
    x = _as_2d(signal, t)
    t = np.asarray(t, dtype=float)
    if x.shape[0] < 2 or not t[-1] > t[0]:
        return np.zeros(x.shape[1])
    return np.sum(np.abs(np.diff(x, axis=0)), axis=0) / (t[-1] - t[0])


def max_force_step(force: np.ndarray) -> np.ndarray:
    """The largest step of the force between two samples, per axis: ``max_k |F_k - F_{k-1}|``.

    Parameters
    ----------
    force : numpy.ndarray, shape (n,) or (n, k)
        Force samples [N].

    Returns
    -------
    numpy.ndarray, shape (k,)
        Per column [N]; zeros for fewer than two samples.
    """
    f = np.asarray(force, dtype=float)
    if f.ndim == 1:
        f = f[:, None]
    if f.ndim != 2:
        raise ValueError(f"force must have shape (n,) or (n, k), got {np.shape(force)}")
    if f.shape[0] < 2:
        return np.zeros(f.shape[1])
    return np.max(np.abs(np.diff(f, axis=0)), axis=0)


@dataclass(frozen=True)
class ConvergenceThresholds:
    """Thresholds used to turn the claims of section 4 into yes/no checks.

    Parameters
    ----------
    residual_window : float
        Length of the final window for the residual measures [s].
    converged_error : float
        A tracking error below this counts as converged [m].
    settle_band : float
        Radius of the band around the goal for the settle time [m].
    """

    residual_window: float = RESIDUAL_WINDOW_S
    converged_error: float = CONVERGED_ERROR_M
    settle_band: float = SETTLE_BAND_M


@dataclass(frozen=True)
class Metrics:
    """Performance indices of one run.

    ``to_json_dict()`` gives the ``metrics.json`` entry of a controller; the remaining fields
    (``residual_*``, ``convergence_time_s``, the window and run bounds) support the claim
    checks of the report.

    Attributes
    ----------
    indices : dict
        ``indices[output][index]`` for the outputs ``trolley_position``, ``hook_swing``,
        ``payload_swing`` and the indices ISE, ITSE, IAE, ITAE.
    max_tracking_error_m : tuple of float
        ``max |e_a|`` per axis (x, y) [m].
    max_hook_swing_rad, max_payload_swing_rad : float
        Largest ``|th1|, |th2|`` (resp. ``|th3|, |th4|``) over the run [rad].
    residual_payload_swing_rad : float
        Largest ``|th3|, |th4|`` over the last ``residual_window_s`` [rad].
    force_peak_N, force_rms_N : tuple of float
        Peak ``|F|`` and RMS force per axis [N], of the force command ``F_k`` (module docstring).
    chattering_N_per_s : tuple of float
        Total variation of the force command per second, per axis [N/s].
    residual_tracking_error_m : tuple of float
        ``max |e_a|`` per axis over the last ``residual_window_s`` [m].
    residual_hook_swing_rad : float
        Largest ``|th1|, |th2|`` over the last ``residual_window_s`` [rad].
    residual_force_rms_N : tuple of float
        RMS force per axis over the last ``residual_window_s`` [N].
    convergence_time_s : tuple of float
        Per axis, the last sample time at which ``|e_a|`` exceeded ``converged_error_m``
        (0 if never; ``nan`` if it still exceeds it at the end of the run).
    max_force_step_N : tuple of float
        ``max_k |F_k - F_{k-1}|`` of the force command per axis [N].
    payload_position_error_m : float
        Largest horizontal distance of the payload from the goal over the last
        ``residual_window_s`` [m] (NaN when the payload's position was not given); in 3D for
        a run with a hoist (the goal then hangs at the final rope length below it).
    settle_time_s : float
        From the reference's arrival at the goal until the payload stays within
        ``settle_band_m`` of it [s] (NaN when it does not, or the position was not given);
        in 3D for a run with a hoist.
    rope_length_error_m : float
        A run with a hoist: ``|l1 - l1_goal|`` at the last sample [m] (NaN without a hoist).
    hoist_force_peak_N : float
        A run with a hoist: the largest ``|F_h|`` of the hoist over the run [N] (NaN without).
    converged_error_m, residual_window_s, settle_band_m : float
        The thresholds used.
    t_start, t_end : float
        First and last sample time of the run [s].
    status : str or None
        How the run ended, the ``SimulationStatus`` name in lower case (``"completed"``,
        ``"completed_with_faults"``, ``"faulted"``, ``"diverged"``, ...); None for metrics of
        bare arrays (:meth:`SimulationResult.metrics` sets it).
    success : bool or None
        True only for ``"completed"``: a fault is never a success (None as ``status``).
    """

    indices: Dict[str, Dict[str, float]]
    max_tracking_error_m: Tuple[float, float]
    max_hook_swing_rad: float
    max_payload_swing_rad: float
    residual_payload_swing_rad: float
    force_peak_N: Tuple[float, float]
    force_rms_N: Tuple[float, float]
    chattering_N_per_s: Tuple[float, float]
    residual_tracking_error_m: Tuple[float, float] = (math.nan, math.nan)
    residual_hook_swing_rad: float = math.nan
    residual_force_rms_N: Tuple[float, float] = (math.nan, math.nan)
    convergence_time_s: Tuple[float, float] = (math.nan, math.nan)
    max_force_step_N: Tuple[float, float] = (math.nan, math.nan)
    payload_position_error_m: float = math.nan
    settle_time_s: float = math.nan
    rope_length_error_m: float = math.nan
    hoist_force_peak_N: float = math.nan
    converged_error_m: float = CONVERGED_ERROR_M
    residual_window_s: float = RESIDUAL_WINDOW_S
    settle_band_m: float = SETTLE_BAND_M
    t_start: float = 0.0
    t_end: float = 0.0
    status: Optional[str] = None
    success: Optional[bool] = None

    #: Keys of a ``metrics.json`` controller entry, in order.
    JSON_KEYS = (
        "status",
        "success",
        "indices",
        "max_tracking_error_m",
        "max_hook_swing_rad",
        "max_payload_swing_rad",
        "residual_payload_swing_rad",
        "residual_tracking_error_m",
        "force_peak_N",
        "force_rms_N",
        "chattering_N_per_s",
        "max_force_step_N",
        "payload_position_error_m",
        "settle_time_s",
    )
    #: Keys a run with a hoist adds to its ``metrics.json`` entry.
    HOIST_JSON_KEYS = ("rope_length_error_m", "hoist_force_peak_N")

    def to_json_dict(self) -> Dict[str, Any]:
        """The ``metrics.json`` entry of one controller (plain floats and lists).

        Returns
        -------
        dict
            The keys of ``Metrics.JSON_KEYS``, and ``HOIST_JSON_KEYS`` for a run with a hoist.
        """
        d = self.to_dict()
        keys = self.JSON_KEYS + (self.HOIST_JSON_KEYS if math.isfinite(self.rope_length_error_m) else ())
        return {k: d[k] for k in keys}

    def to_dict(self) -> Dict[str, Any]:
        """Every field as plain floats, lists and dicts.

        Returns
        -------
        dict
            Field name to value; tuples become lists.
        """

        def plain(v: Any) -> Any:
            if isinstance(v, dict):
                return {k: plain(x) for k, x in v.items()}
            if isinstance(v, (tuple, list, np.ndarray)):
                return [plain(x) for x in v]
            if isinstance(v, (np.floating, float)):
                return float(v)
            if isinstance(v, (np.integer,)):
                return int(v)
            return v

        return {k: plain(v) for k, v in asdict(self).items()}

    def index_table(self) -> Dict[str, Dict[str, float]]:
        """The 12 indices as ``[output][index]``, in the order of Tables 2-3.

        Returns
        -------
        dict
            A copy of ``indices`` with outputs and indices in table order.
        """
        return {o: {i: float(self.indices[o][i]) for i in INDICES} for o in OUTPUTS}


def _pair(a: np.ndarray) -> Tuple[float, float]:
    return (float(a[0]), float(a[1]))


def _run_arrays(t, q, q_ref, force):
    """The logged signals as float arrays, their shapes checked (ValueError naming them)."""
    t = np.asarray(t, dtype=float)
    q = np.asarray(q, dtype=float)
    q_ref = np.asarray(q_ref, dtype=float)
    force = np.asarray(force, dtype=float)
    n = t.shape[0]
    if n < 1:
        raise ValueError("a run needs at least one sample")
    if q.shape != (n, 6) or q_ref.shape != (n, 2) or force.shape != (n, 2):
        raise ValueError(f"shapes must be q (n, 6), q_ref (n, 2), force (n, 2) with n = {n}; "
                         f"got {q.shape}, {q_ref.shape}, {force.shape}")
    return t, q, q_ref, force


def _force_rms(t: np.ndarray, force: np.ndarray, win: np.ndarray):
    """RMS force per axis over the whole run and over the residual window ``win``.

    A run (window) without duration takes the magnitude of its first (last) force instead.
    """
    span = t[-1] - t[0]
    if span > 0:
        rms = np.sqrt(np.array([trapezoid(force[:, j] ** 2, t) for j in range(2)]) / span)
    else:
        rms = np.abs(force[0])
    tw = t[win]
    if tw.size >= 2 and tw[-1] > tw[0]:
        rrms = np.sqrt(np.array([trapezoid(force[win, j] ** 2, tw) for j in range(2)]) / (tw[-1] - tw[0]))
    else:
        rrms = np.abs(force[-1])
    return rms, rrms


def _convergence_times(t: np.ndarray, e_a: np.ndarray, converged_error: float):
    """Per axis, the last time the tracking error exceeds ``converged_error``.

    0 when it never does, NaN when it still does at the last sample.
    """
    n = t.shape[0]
    conv = []
    for j in range(2):
        above = np.nonzero(np.abs(e_a[:, j]) > converged_error)[0]
        if above.size == 0:
            conv.append(0.0)
        elif above[-1] == n - 1:
            conv.append(math.nan)
        else:
            conv.append(float(t[above[-1]]))
    return conv


def compute_metrics(
    t: np.ndarray,
    q: np.ndarray,
    q_ref: np.ndarray,
    force: np.ndarray,
    thresholds: Optional[ConvergenceThresholds] = None,
    payload_xy: Optional[np.ndarray] = None,
    goal: Optional[np.ndarray] = None,
    arrival_time: float = 0.0,
    hoist: Optional["HoistTrace"] = None,
) -> Metrics:
    """All metrics of one run from its logged signals.

    Parameters
    ----------
    t : numpy.ndarray, shape (n,)
        Control-sample times [s].
    q : numpy.ndarray, shape (n, 6)
        Coordinates ``[x, y, th1, th2, th3, th4]``.
    q_ref, force : numpy.ndarray, shape (n, 2)
        Reference trolley position ``q_r`` and the force command ``[Fx, Fy]`` [N] (the force
        measures are of this signal; pass ``SimulationResult.applied_force`` for the drive's).
    thresholds : ConvergenceThresholds, optional
        Residual window, convergence threshold and settle band (defaults: 5 s, 1 mm, 0.05 m).
    payload_xy, goal : numpy.ndarray, shapes (n, 2) and (2,), or (n, 3) and (3,), optional
        Payload position and the reference's end [m], horizontal or 3D (a hoist): they give
        ``payload_position_error_m``, ``settle_time_s`` (NaN without).
    arrival_time : float, optional
        When the reference arrives at ``goal`` [s] (the settle time's start).
    hoist : HoistTrace, optional
        Gives ``rope_length_error_m``, ``hoist_force_peak_N`` (NaN without).

    Returns
    -------
    Metrics
        The indices and the additional measures.
    """
    th = thresholds or ConvergenceThresholds()
    t, q, q_ref, force = _run_arrays(t, q, q_ref, force)
    e_a, hook, payload = q[:, :2] - q_ref, q[:, 2:4], q[:, 4:6]
    indices = {"trolley_position": integral_indices(t, e_a), "hook_swing": integral_indices(t, hook),
               "payload_swing": integral_indices(t, payload)}
    win = _window(t, th.residual_window)
    rms, rrms = _force_rms(t, force, win)
    conv = _convergence_times(t, e_a, th.converged_error)
    return Metrics(
        indices=indices,
        max_tracking_error_m=_pair(np.max(np.abs(e_a), axis=0)),
        max_hook_swing_rad=float(np.max(np.abs(hook))), max_payload_swing_rad=float(np.max(np.abs(payload))),
        residual_payload_swing_rad=float(np.max(np.abs(payload[win]))),
        force_peak_N=_pair(np.max(np.abs(force), axis=0)), force_rms_N=_pair(rms),
        chattering_N_per_s=_pair(total_variation_rate(t, force)),
        residual_tracking_error_m=_pair(np.max(np.abs(e_a[win]), axis=0)),
        residual_hook_swing_rad=float(np.max(np.abs(hook[win]))), residual_force_rms_N=_pair(rrms),
        convergence_time_s=(conv[0], conv[1]), max_force_step_N=_pair(max_force_step(force)),
        **_goal_measures(t, payload_xy, goal, arrival_time, th),
        **_hoist_measures(hoist),
        converged_error_m=th.converged_error, residual_window_s=th.residual_window, settle_band_m=th.settle_band,
        t_start=float(t[0]), t_end=float(t[-1]),
    )


def _goal_measures(t: np.ndarray, payload_xy: Optional[np.ndarray], goal: Optional[np.ndarray], arrival_time: float,
                   th: ConvergenceThresholds) -> Dict[str, float]:
    """``payload_position_error_m`` and ``settle_time_s`` of :class:`Metrics` (NaN without a payload and goal)."""
    if payload_xy is None or goal is None:
        return {"payload_position_error_m": math.nan, "settle_time_s": math.nan}
    return {"payload_position_error_m": payload_position_error(t, payload_xy, goal, th.residual_window),
            "settle_time_s": settle_time(t, payload_xy, goal, arrival_time, th.settle_band)}
