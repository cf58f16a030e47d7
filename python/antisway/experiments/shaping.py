"""The input-shaping baselines beside the others (docs/input_shaping.md): ``antisway analyze shaping``.

Two measurements:

* :func:`shaping_table`: Scenarios 1 and 2 with the true hook cable 20 % shorter than, equal
  to and 20 % longer than the nominal 1 m (the controllers keep the nominal plant), every
  controller of :data:`STUDY_CONTROLLERS`: transport time, residual swing, tracking error and
  force.
* :func:`delay_robustness`: the trade-off the shapers are known for, measured on the full loop:
  a move from rest *without* initial swing (so that what swings afterwards was excited by the
  move alone), cable length off by -20 % .. +20 %, for ZV, ZVD and EI: the residual swing
  against the shaper's delay, beside the residual the impulse sequence predicts for the true
  modes (:func:`antisway.residual_vibration`).
"""

from __future__ import annotations

import math
from dataclasses import asdict, dataclass
from typing import Any, Dict, List, Sequence, Tuple

import numpy as np

from antisway._core import Move, residual_vibration, swing_modes
from antisway.batch import simulate_many
from antisway.kinematics import crane_points
from antisway.presets import scenario1, scenario2
from antisway.result import SimulationResult
from antisway.scenario import Scenario

__all__ = ["CABLE_ERRORS", "STUDY_CONTROLLERS", "DelayRow", "ShapingRow", "delay_robustness", "rows_as_dicts",
           "shaping_table", "transport_time"]

#: The controllers the study compares: the paper's, this project's, the PID loop unshaped and
#: with each shaper, and ASMC-TDE fed the ZVD-shaped reference.
STUDY_CONTROLLERS: Tuple[str, ...] = ("asmc_tde", "tde_lqr", "pd", "zv_pd", "zvd_pd", "ei_pd", "zvd_asmc_tde")
#: Relative error of the true hook cable length against the nominal one.
CABLE_ERRORS: Tuple[float, ...] = (-0.2, 0.0, 0.2)
#: The payload counts as delivered once it stays within this horizontal distance of the goal [m].
DELIVERED_M = 0.01


def transport_time(r: SimulationResult, tolerance: float = DELIVERED_M) -> float:
    """When the payload arrives for good: the first time after which its horizontal distance to
    the final goal stays below ``tolerance`` (NaN if it never does within the run) [s].

    Parameters
    ----------
    r : SimulationResult
        The run.
    tolerance : float, optional
        Horizontal distance [m] (default 1 cm).

    Returns
    -------
    float
        The time [s].
    """
    _, _, pl = crane_points(r.q, r.scenario.plant.l1, r.scenario.plant.l2)
    d = np.hypot(pl[:, 0] - r.scenario.goal[0], pl[:, 1] - r.scenario.goal[1])
    out = np.nonzero(d >= tolerance)[0]
    if out.size == 0:
        return float(r.time[0])
    if out[-1] == len(d) - 1:
        return math.nan
    return float(r.time[out[-1] + 1])


@dataclass(frozen=True)
class ShapingRow:
    """One controller on one scenario variant.

    Attributes
    ----------
    scenario : str
        ``scenario1`` or ``scenario2``.
    cable_error : float
        True hook cable against nominal, e.g. 0.2 for 20 % longer.
    controller : str
        The controller name.
    transport_time_s : float
        :func:`transport_time` [s].
    residual_payload_swing_rad : float
        Largest payload angle over the last 5 s [rad].
    max_tracking_error_m : float
        Largest ``|q_a - q_r|`` over both axes and the run, against the raw reference [m].
    residual_tracking_error_m : float
        The same over the last 5 s [m].
    force_peak_N, force_rms_N : float
        Largest of the two axes [N].
    chattering_N_per_s : float
        Total variation of the force per second, larger axis [N/s].
    """

    scenario: str
    cable_error: float
    controller: str
    transport_time_s: float
    residual_payload_swing_rad: float
    max_tracking_error_m: float
    residual_tracking_error_m: float
    force_peak_N: float
    force_rms_N: float
    chattering_N_per_s: float


def _variants(errors: Sequence[float]) -> List[Tuple[str, float, Scenario]]:
    out = []
    for base in (scenario1(), scenario2()):
        for e in errors:
            l1 = base.nominal.l1 * (1.0 + e)
            sc = base if l1 == base.plant.l1 else base.replace(plant=base.plant.replace(l1=l1),
                                                                 name=f"{base.name}_l1_{l1:.2f}")
            out.append((base.name, e, sc))
    return out


def shaping_table(controllers: Sequence[str] = STUDY_CONTROLLERS, errors: Sequence[float] = CABLE_ERRORS,
                  max_workers: Any = None) -> List[ShapingRow]:
    """Every controller on Scenarios 1 and 2 with the hook cable off by each error.

    Parameters
    ----------
    controllers : sequence of str, optional
        Controller names.
    errors : sequence of float, optional
        Relative errors of the true hook cable against the nominal 1 m: the true ``l1`` is
        ``1 + e`` metres (Scenario 1 as given is e = 0; Scenario 2 as given, 1.2 m, is e = +0.2).
    max_workers : int, optional
        Threads.

    Returns
    -------
    list of ShapingRow
        In the order scenario, error, controller.
    """
    rows: List[ShapingRow] = []
    variants = _variants(errors)
    for c in controllers:
        runs = simulate_many([v[2] for v in variants], c, max_workers=max_workers)
        for (name, e, _), r in zip(variants, runs):
            m = r.metrics()
            rows.append(ShapingRow(name, e, c, transport_time(r), m.residual_payload_swing_rad,
                                   max(m.max_tracking_error_m), max(m.residual_tracking_error_m),
                                   max(m.force_peak_N), max(m.force_rms_N), max(m.chattering_N_per_s)))
    order = {(n, e): k for k, (n, e, _) in enumerate(variants)}
    return sorted(rows, key=lambda r: (order[(r.scenario, r.cable_error)], list(controllers).index(r.controller)))


@dataclass(frozen=True)
class DelayRow:
    """One shaper under one cable-length error, from rest without initial swing.

    Attributes
    ----------
    shaper : str
        ``none`` (the PID loop on the raw reference), ``zv``, ``zvd`` or ``ei``.
    cable_error : float
        True hook cable against nominal.
    delay_s : float
        The shaper's delay (its last impulse) [s].
    predicted_residual : float
        The residual vibration of the impulse sequence at the true plant's slower mode (x axis),
        relative to an unshaped move.
    residual_payload_swing_rad : float
        Measured on the full loop: the largest payload angle after the shaped move ended
        (``arrival + delay + 1 s`` to the end) [rad].
    residual_hook_swing_rad : float
        The same for the hook [rad].
    transport_time_s : float
        :func:`transport_time` [s].
    """

    shaper: str
    cable_error: float
    delay_s: float
    predicted_residual: float
    residual_payload_swing_rad: float
    residual_hook_swing_rad: float
    transport_time_s: float


def delay_robustness(errors: Sequence[float] = (-0.2, -0.1, 0.0, 0.1, 0.2), move_time: float = 6.0,
                     max_workers: Any = None) -> List[DelayRow]:
    """The PID loop unshaped and with ZV, ZVD, EI: residual swing against delay and cable error.

    Parameters
    ----------
    errors : sequence of float, optional
        Relative errors of the true hook cable.
    move_time : float, optional
        Duration of the (fast) quintic move of 3 m on both axes [s]: a move a few swing periods
        long excites the swing strongly without a shaper.
    max_workers : int, optional
        Threads.

    Returns
    -------
    list of DelayRow
        In the order shaper, error.
    """
    base = scenario1().replace(initial={"q": np.zeros(6)}, moves=(Move(at=0.0, goal=[3.0, 3.0], duration=[move_time] * 2),),
                               duration=40.0, name="shaping_delay")
    scenarios = [base.replace(plant=base.plant.replace(l1=base.nominal.l1 * (1.0 + e)),
                              name=f"shaping_delay_{1 + e:.2f}") for e in errors]
    rows: List[DelayRow] = []
    for kind in ("none", "zv", "zvd", "ei"):
        runs = simulate_many(scenarios, "pd" if kind == "none" else f"{kind}_pd", max_workers=max_workers)
        for e, r in zip(errors, runs):
            delay = float(r.controller.delay)
            t, a = r.controller.impulses["x"]
            true_mode = swing_modes(r.scenario.plant)[0, 0]
            after = r.time >= r.scenario.arrival_time + delay + 1.0
            rows.append(DelayRow(kind, e, delay, float(residual_vibration(t, a, true_mode[0], true_mode[1])),
                                 float(np.max(np.abs(r.q[after, 4:6]))), float(np.max(np.abs(r.q[after, 2:4]))),
                                 transport_time(r)))
    return rows


def rows_as_dicts(rows: Sequence[Any]) -> List[Dict[str, Any]]:
    """Rows as plain dicts (for JSON).

    Parameters
    ----------
    rows : sequence of ShapingRow or DelayRow
        The rows.

    Returns
    -------
    list of dict
        ``dataclasses.asdict`` of each.
    """
    return [asdict(r) for r in rows]
