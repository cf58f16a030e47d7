"""The crane with a hoist: the rope length as a seventh coordinate, and the hoist drive.

``q = [x, y, th1, th2, th3, th4, l1]``: the fixed-length plant's six coordinates (the module
:mod:`antisway` and docs/model.md) and the hook rope length ``l1`` [m], with its rate ``l1d``
(positive lowers the load). The forces are ``[Fx, Fy, Fh]``: ``Fh`` acts along ``l1`` and is
positive when it lengthens the rope, so the drum's pull that holds the load is negative
(``-(m1 + m2) g`` at rest). The crane is a :class:`~antisway.CraneParams` (its ``l1`` is not read
here) and the hoist a :class:`HoistParams` (reflected drum inertia, friction, rope-length
limits); ``hoist=None`` means ``HoistParams()``.

The functions mirror the fixed-length plant's (:func:`antisway.mass_matrix`, ...) with arrays of 7
and forces of 3; with ``l1d = 0`` and ``l1 = params.l1`` their first six rows are the
fixed-length plant's. The derivation, the conventions, the defaults and the verification (an
independent sympy derivation, the Pinocchio multibody engine, the energy balance) are in
docs/hoisting.md.

The hoist drive: :class:`HoistDriveConfig` (force or speed command, lag, rate and force limits,
speed limit, the holding brake), its presets :func:`drive_preset` and :func:`crane_drive_preset`,
and :class:`HoistDrive`, the drive itself, stepped once per RK4 step of the plant.

The rope-length reference: :class:`HoistReference` plans the hoist's motion (a quintic to a goal
length at rest within :class:`HoistLimits`, or a jog), independent of the trolley's
:class:`~antisway.OnlineReference`; :func:`profile` samples it over an array of times.

In the simulator: a run hoists when a move carries a ``rope_length`` (or its
:class:`SimulationHoist` is ``enabled``): the 7-DOF plant, the rope-length reference planned from
the moves within ``max_hoist_velocity`` / ``max_hoist_acceleration`` of the reference limits,
the hoist position loop (:class:`HoistLoopConfig`) into the hoist drive, the hoist encoder in
the sensor chain. :func:`simulate` runs a scenario with a given hoist.
"""

from __future__ import annotations

from typing import TYPE_CHECKING, List, Optional

import numpy as np
from numpy.typing import ArrayLike

from antisway._core import (
    BrakeState,
    CraneParams,
    HoistDrive,
    HoistDriveConfig,
    HoistLimits,
    HoistParams,
    HoistReference,
    HoistReferenceResult,
    HoistLoopConfig,
    HoistSample,
    SimulationHoist,
    crane_hoist_drive_preset,
    hoist_coriolis,
    hoist_drive_preset,
    hoist_drive_preset_names,
    hoist_forward_dynamics,
    hoist_gravity,
    hoist_mass_matrix,
    hoist_resistance,
    hoist_total_energy,
)
from antisway import _core
from antisway.controllers import make_controller
from antisway.result import SimulationResult

if TYPE_CHECKING:  # pragma: no cover - import cycle at run time
    from antisway.scenario import Scenario

__all__ = [
    "BrakeState",
    "HoistDrive",
    "HoistDriveConfig",
    "HoistLimits",
    "HoistParams",
    "HoistReference",
    "HoistLoopConfig",
    "HoistReferenceResult",
    "HoistSample",
    "SimulationHoist",
    "coriolis",
    "crane_drive_preset",
    "drive_preset",
    "drive_preset_names",
    "forward_dynamics",
    "gravity",
    "mass_matrix",
    "profile",
    "resistance",
    "simulate",
    "total_energy",
]



def mass_matrix(params: CraneParams, q: ArrayLike, hoist: Optional[HoistParams] = None) -> np.ndarray:
    """Return the inertia matrix M(q) of the crane with a hoist.

    Parameters
    ----------
    params : CraneParams
        The crane.
    q : array_like, shape (7,)
        [x, y, th1, th2, th3, th4, l1] [m, m, rad, rad, rad, rad, m], finite.
    hoist : HoistParams, optional
        The hoist (default ``HoistParams()``); its ``drum_inertia`` adds to ``M[6, 6]``.

    Returns
    -------
    numpy.ndarray, shape (7, 7)
        Symmetric, positive definite for ``l1 > 0`` and ``|th2|, |th4| < pi/2``.
    """
    return hoist_mass_matrix(params, q, hoist)


def coriolis(params: CraneParams, q: ArrayLike, qd: ArrayLike) -> np.ndarray:
    """Return the Coriolis and centrifugal vector c = C(q, qd) qd, with the rope-speed terms.

    Parameters
    ----------
    params : CraneParams
        The crane.
    q : array_like, shape (7,)
        Coordinates, finite.
    qd : array_like, shape (7,)
        Rates [xd, yd, th1d, th2d, th3d, th4d, l1d], finite.

    Returns
    -------
    numpy.ndarray, shape (7,)
        c [N, N, N m, N m, N m, N m, N].
    """
    return hoist_coriolis(params, q, qd)


def gravity(params: CraneParams, q: ArrayLike) -> np.ndarray:
    """Return the gravity vector G(q) = dV/dq.

    Parameters
    ----------
    params : CraneParams
        The crane.
    q : array_like, shape (7,)
        Coordinates, finite.

    Returns
    -------
    numpy.ndarray, shape (7,)
        G; ``G[6] = -(m1 + m2) g cos(th1) cos(th2)`` (gravity lengthens the rope).
    """
    return hoist_gravity(params, q)


def resistance(params: CraneParams, qd: ArrayLike, hoist: Optional[HoistParams] = None) -> np.ndarray:
    """Return the friction and air resistance U_f(qd).

    Parameters
    ----------
    params : CraneParams
        The crane: rows 1-6 are the fixed-length plant's (:func:`antisway.resistance`).
    qd : array_like, shape (7,)
        Rates, finite.
    hoist : HoistParams, optional
        The hoist (default ``HoistParams()``): ``U_f[6] = f_rh tanh(l1d / eps_h) + d_h l1d``.

    Returns
    -------
    numpy.ndarray, shape (7,)
        U_f [N, N, N m, N m, N m, N m, N].
    """
    return hoist_resistance(params, qd, hoist)


def forward_dynamics(params: CraneParams, q: ArrayLike, qd: ArrayLike, force: ArrayLike,
                     disturbance: Optional[ArrayLike] = None, hoist: Optional[HoistParams] = None) -> np.ndarray:
    """Return the accelerations qdd = M^-1 (F - c - G - D - U_f) of the crane with a hoist.

    Parameters
    ----------
    params : CraneParams
        The crane.
    q, qd : array_like, shape (7,)
        Coordinates and rates, finite.
    force : array_like, shape (3,)
        [Fx, Fy, Fh] [N]; ``Fh`` is positive when it lengthens the rope.
    disturbance : array_like, shape (7,), optional
        D, generalised forces on the left-hand side like the fixed-length plant's (default zero).
    hoist : HoistParams, optional
        The hoist (default ``HoistParams()``).

    Returns
    -------
    numpy.ndarray, shape (7,)
        qdd.

    Raises
    ------
    ValueError
        For a bad argument (the message names it), or when M(q) is singular (``l1 <= 0``,
        ``|th2|`` or ``|th4|`` at pi/2) or the result is not finite.
    """
    return hoist_forward_dynamics(params, q, qd, force, disturbance, hoist)


def total_energy(params: CraneParams, q: ArrayLike, qd: ArrayLike, hoist: Optional[HoistParams] = None) -> float:
    """Return the mechanical energy E = T + V, with the drum's kinetic energy.

    Parameters
    ----------
    params : CraneParams
        The crane.
    q, qd : array_like, shape (7,)
        Coordinates and rates, finite.
    hoist : HoistParams, optional
        The hoist (default ``HoistParams()``).

    Returns
    -------
    float
        E [J], the potential energy measured from the trolley plane.
    """
    return hoist_total_energy(params, q, qd, hoist)


def drive_preset(name: str) -> HoistDriveConfig:
    """Return a named hoist drive for the lab crane (Table 1, default HoistParams).

    Parameters
    ----------
    name : str
        One of :func:`drive_preset_names`: 'ideal', 'industrial', 'industrial_speed'.

    Returns
    -------
    HoistDriveConfig
    """
    return hoist_drive_preset(name)


def crane_drive_preset(name: str, crane: CraneParams, hoist: Optional[HoistParams] = None) -> HoistDriveConfig:
    """Return a named hoist drive sized for a crane (forces scale with the hoisted mass).

    Parameters
    ----------
    name : str
        As for :func:`drive_preset`.
    crane : CraneParams
        The crane.
    hoist : HoistParams, optional
        The hoist (default ``HoistParams()``).

    Returns
    -------
    HoistDriveConfig
    """
    return crane_hoist_drive_preset(name, crane, hoist)


def drive_preset_names() -> List[str]:
    """Return the names of the hoist drive presets.

    Returns
    -------
    list of str
    """
    return list(hoist_drive_preset_names())


def profile(reference: HoistReference, times: ArrayLike) -> np.ndarray:
    """Sample a rope-length reference at each of `times`, in order.

    Sampling advances the reference (its time only moves forward), as the control loop would.

    Parameters
    ----------
    reference : HoistReference
        The reference, with its goal or jog already commanded.
    times : array_like, shape (n,)
        Non-decreasing, finite times [s].

    Returns
    -------
    numpy.ndarray, shape (n, 3)
        Per time: rope length [m], rate [m/s] (positive lowers), acceleration [m/s^2].

    Raises
    ------
    ValueError
        If times is not one-dimensional, not finite or decreasing.
    """
    t = np.asarray(times, dtype=float)
    if t.ndim != 1 or not np.all(np.isfinite(t)) or np.any(np.diff(t) < 0.0):
        raise ValueError("profile: times must be a one-dimensional array of finite, non-decreasing times")
    out = np.empty((t.size, 3))
    for k, tk in enumerate(t):
        r = reference.sample(float(tk))
        out[k] = (r.length, r.rate, r.acc)
    return out


def simulate(scenario: "Scenario", controller: str = "tde_lqr", hoist: Optional[SimulationHoist] = None,
             rope_length: Optional[float] = None) -> "SimulationResult":
    """Run a scenario with the hoist ``hoist`` (its parameters, drive and loop).

    Parameters
    ----------
    scenario : Scenario
        The scenario; its moves may carry a ``rope_length``.
    controller : str, optional
        A controller name (:data:`antisway.controllers.CONTROLLER_NAMES`).
    hoist : SimulationHoist, optional
        Replaces the scenario's hoist (default: the scenario's own).
    rope_length : float, optional
        Gives every move this ``rope_length`` [m] in the run (checked against ``hoist``'s rope
        range): a goal beyond the scenario's own hoist range.

    Returns
    -------
    SimulationResult
        The run; its rope length, rope-length reference and hoist force are logged when it
        hoists (:attr:`~antisway.result.SimulationResult.hoisting`).
    """
    cfg = scenario.simulation_config()
    if hoist is not None:
        cfg = cfg.replace(hoist=hoist)
    if rope_length is not None:
        moves = [m.replace(rope_length=rope_length) for m in cfg.reference.moves]
        cfg = cfg.replace(reference=cfg.reference.replace(moves=moves))
    # The controllers are designed over the run's hoist (Scenario.rope_range).
    ctrl = make_controller(controller, scenario.replace(simulation=cfg))
    log = _core._simulate(cfg, ctrl, period=scenario.T)
    return SimulationResult(scenario, controller, ctrl, log)
