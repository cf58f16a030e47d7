"""An identification experiment for a crane: its move, then short back-and-forth moves of the
trolley that excite the fast swing mode (the hook against the payload), which a smooth move of a
whole travel leaves almost at rest.

How long each train lasts follows from what the angle sensors can see of the fast mode: a train
drives the mode at its frequency, and the phase of the forced response against the drive tells
the frequency, with a standard deviation of at least ``zeta sqrt(2 / N) sigma / A`` (the
Cramer-Rao bound of a sinusoid's phase from N readings of noise sigma, its slope ``1 / zeta``
at resonance; ``A`` the angles' response, ``zeta`` the mode's damping ratio). A crane whose
fast mode couples weakly to the trolley (a light hook under a heavy payload, a short l2) or a
noisy sensor needs more readings; the trains get as many cycles as put that bound at the 1 %
tolerance of the fast frequency (docs/commissioning.md), at least :data:`_CYCLES`."""

from __future__ import annotations

import math

import numpy as np

from antisway._core import CraneParams, Move, swing_modes
from antisway.identification.pendulum import _system
from antisway.scenario import Scenario

__all__ = ["BUMPS", "identification_experiment", "train_cycles"]

#: Back-and-forth moves of the experiment.
BUMPS = 6
#: Back-and-forth cycles of one bump.
_CYCLES = 4
#: The fast periods of the bumps span the data sheet's divided by these factors.
_SPREAD = (1.0, 1.0)
#: Peak acceleration of a bump relative to the crane's acceleration limit.
_BUMP_ACCELERATION = 2.0
#: Peak acceleration of a quintic move of distance d in time D is this times d / D^2.
_QUINTIC_PEAK = 10.0 / math.sqrt(3.0)
#: The fast frequency's relative standard deviation the trains are sized for: the 1 %
#: tolerance of the identification targets (docs/commissioning.md).
_FREQUENCY_TOLERANCE = 0.01


def _fast_response(p: CraneParams, w: float) -> float:
    """The hook's and the payload's angle amplitude per metre of trolley motion at the
    frequency ``w``, root-sum-square: the linear swing of one plane (pendulum.py's model)."""
    share = p.m2 / (p.m1 + p.m2)
    A, B = _system(p.l1, p.l2, share, p.d_1 / ((p.m1 + p.m2) * p.l1 ** 2), p.d_3 / (p.m2 * p.l2 ** 2), p.g)
    s = 1j * w
    u, x_payload = np.linalg.solve(s * np.eye(4) - A, B @ np.array([1.0, s]))[:2]
    return float(np.hypot(abs((u - 1.0) / p.l1), abs((x_payload - u) / p.l2)))


def _angle_noise(scenario: Scenario) -> "tuple[float, float]":
    """The angle readings' standard deviation (noise and quantisation) and their period, the
    worst of the four angle channels."""
    s = scenario.sensors
    sigma = max(math.hypot(float(s.noise_std[k]), float(s.resolution[k]) / math.sqrt(12.0)) for k in range(2, 6))
    return sigma, max([float(s.period[k]) for k in range(2, 6)] + [float(scenario.T)])


def train_cycles(scenario: Scenario, distance: np.ndarray, bumps: int) -> int:
    """Back-and-forth cycles per train: as many readings as put the Cramer-Rao bound of the fast
    frequency, ``zeta sqrt(2 / N) sigma / A``, at :data:`_FREQUENCY_TOLERANCE` over the
    ``bumps`` trains, ``A`` the angles' response to the trains' excursion ``distance`` per axis
    (both planes read); at least :data:`_CYCLES`.

    Parameters
    ----------
    scenario : Scenario
        The crane's nominal model (its fast mode) and its angle sensors (their noise).
    distance : numpy.ndarray
        The trains' excursion per axis [m].
    bumps : int
        The number of trains.

    Returns
    -------
    int
        Back-and-forth cycles per train.
    """
    modes = swing_modes(scenario.nominal)[0, 1]
    w, zeta = float(modes[0]), float(modes[1])
    sigma, period = _angle_noise(scenario)
    response = _fast_response(scenario.nominal, w) * float(np.hypot(*distance))
    if sigma == 0.0 or not response > 0.0:
        return _CYCLES
    readings = 2.0 * (zeta * sigma / (response * _FREQUENCY_TOLERANCE)) ** 2
    return max(_CYCLES, int(math.ceil(readings * period * w / (2 * math.pi * bumps))))


def identification_experiment(scenario: Scenario, bumps: int = BUMPS) -> Scenario:
    """The scenario's move followed by ``bumps`` short moves away from its goal and back.

    Each bump is a train of back-and-forth cycles at the period of the fast swing mode of the
    scenario's nominal crane (the data sheet's, before identification), at least four, more where
    the angle sensors see the mode weakly (:func:`train_cycles`); each peaks at twice the
    crane's acceleration limit (0.5 m/s^2 when unlimited). They start once the move has arrived
    and a slow period has passed, at least two slow periods (and the train and eight fast
    periods) apart; the record ends two slow periods after the last.

    Parameters
    ----------
    scenario : Scenario
        The crane, its drive and sensors, and its move (run it with the ``pd`` controller: the
        trolley loop leaves the swing free).
    bumps : int, optional
        How many short moves (default :data:`BUMPS`).

    Returns
    -------
    Scenario
        Named ``<name>_identification``.
    """
    modes = swing_modes(scenario.nominal)[0, :, 0]
    slow, fast = 2 * math.pi / modes[0], 2 * math.pi / modes[1]
    acc = np.asarray(scenario.reference_limits.max_acceleration, dtype=float)
    acc = np.where(np.isfinite(acc), acc, 0.5) * _BUMP_ACCELERATION
    goal = np.asarray(scenario.goal, dtype=float)
    first = scenario.arrival_time + slow
    cycles = train_cycles(scenario, 0.5 * acc * (0.5 * fast) ** 2 / _QUINTIC_PEAK, bumps)
    spacing = max(2 * slow, (cycles + 8) * fast / _SPREAD[0])
    moves = list(scenario.moves)
    for i, factor in enumerate(np.geomspace(*_SPREAD, bumps) if bumps > 1 else [1.0]):
        # a train of back-and-forth moves near the fast mode's period builds its swing up; the
        # periods are spread around the data sheet's, which may be off
        half = 0.5 * fast / factor
        distance = 0.5 * acc * half ** 2 / _QUINTIC_PEAK
        at = first + i * spacing
        for j in range(2 * cycles):
            side = goal + (distance if j % 2 == 0 else -distance)
            moves.append(Move(at=at + j * half, goal=list(side), duration=[half, half]))
        moves.append(Move(at=at + 2 * cycles * half, goal=list(goal), duration=[half, half]))
    end = first + (bumps - 1) * spacing + 2 * slow + (cycles + 3) * fast / _SPREAD[0]
    return scenario.replace(name=f"{scenario.name}_identification", moves=tuple(moves),
                            duration=max(float(scenario.duration), end))
