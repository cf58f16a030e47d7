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
tolerance of the fast frequency (docs/commissioning.md), at least :data:`_CYCLES`.

The frequencies fix ``l1 + l2`` and ``(1 - r) l1 l2``; only the mode shapes split l1 from l2, and
that information grows with the readings without the resonance's ``1 / zeta`` gain. So the trains
then get the cycles that put the Cramer-Rao bound on l1 of the whole fit (:func:`split_doubt`:
the pendulum fit's Jacobian on the experiment run on the data sheet's crane, every parameter
fitted together) at half the 2 % tolerance."""

from __future__ import annotations

import math

import numpy as np

from antisway._core import CraneParams, Move, swing_modes
from antisway.identification import _planes
from antisway.identification.log import log_from_result
from antisway.identification.pendulum import _SPLIT_DOUBT, _Problem, _physical, _system, _unbounded
from antisway.scenario import Scenario
from antisway.simulation import simulate

__all__ = ["BUMPS", "SPLIT_TOLERANCE", "frequency_cycles", "identification_experiment", "split_doubt", "train_cycles"]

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
#: The Cramer-Rao bound on l1's relative error the trains are sized for: half the 2 % tolerance
#: of the identification targets (the pendulum fit restarts above the whole of it).
SPLIT_TOLERANCE = 0.5 * _SPLIT_DOUBT
#: Longest time of all trains together [s]: a quarter of an hour of back-and-forth moves, a rule
#: of thumb for what a commissioning slot spares; a crane whose split needs more gets this much
#: and :func:`split_doubt` of its experiment says what it carries.
_MAX_TRAIN_TIME = 900.0
#: Bounds evaluated after the first when sizing the trains (each simulates the experiment once).
_DESIGN_STEPS = 3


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


def _trains(scenario: Scenario, cycles: int, bumps: int) -> Scenario:
    """The scenario's move followed by ``bumps`` trains of ``cycles`` back-and-forth moves each."""
    modes = swing_modes(scenario.nominal)[0, :, 0]
    slow, fast = 2 * math.pi / modes[0], 2 * math.pi / modes[1]
    acc = np.asarray(scenario.reference_limits.max_acceleration, dtype=float)
    acc = np.where(np.isfinite(acc), acc, 0.5) * _BUMP_ACCELERATION
    goal = np.asarray(scenario.goal, dtype=float)
    first = scenario.arrival_time + slow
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


def split_doubt(experiment: Scenario) -> float:
    """The relative standard deviation of l1 the pendulum fit would have on this experiment: the
    Cramer-Rao bound ``sigma^2 (J^T J)^-1`` at the data sheet's crane, ``J`` the Jacobian of the
    fit's model angles at the readings' times over its parameters (pendulum.py; all of them
    fitted together, so what the experiment cannot tell apart counts), ``sigma`` the angle
    readings' noise and quantisation. The trolley's motion is the experiment run on the data
    sheet's crane with the ``pd`` loop.

    Parameters
    ----------
    experiment : Scenario
        An identification experiment (its nominal crane and its angle sensors).

    Returns
    -------
    float
        The bound on std(l1) / l1 (inf where the readings carry no swing).
    """
    p = experiment.nominal
    sigma, _ = _angle_noise(experiment)
    run = simulate(experiment.replace(plant=p), "pd")
    log = log_from_result(run)
    planes = _planes(log)
    if not planes or sigma == 0.0:
        return 0.0 if planes else math.inf
    problem = _Problem(planes, log.t, log.g)
    q, qd = np.asarray(run.q)[0], np.asarray(run.arrays["qd"])[0] if "qd" in run.arrays else np.zeros(6)
    theta = [p.l1, p.l2, p.m2 / (p.m1 + p.m2), 0.0]
    for plane in planes:
        k = 0 if plane.name == "x" else 1
        d_hook, d_payload = (p.d_1, p.d_3) if k == 0 else (p.d_2, p.d_4)
        theta += [d_hook / ((p.m1 + p.m2) * p.l1 ** 2), d_payload / (p.m2 * p.l2 ** 2), q[2 + k], q[4 + k],
                  qd[2 + k], qd[4 + k]]
    x0 = _unbounded(np.array(theta, dtype=float))
    f0 = problem.residuals(_physical(x0))
    J = np.empty((f0.size, x0.size))
    for i in range(x0.size):
        step = 1e-6 * max(abs(x0[i]), 1e-3)
        e = np.zeros(x0.size)
        e[i] = step
        J[:, i] = (problem.residuals(_physical(x0 + e)) - f0) / step
    return float(np.sqrt(np.linalg.pinv(J.T @ J)[0, 0]) * sigma)  # p0 = log l1


def frequency_cycles(scenario: Scenario, bumps: int = BUMPS) -> int:
    """The cycles per train :func:`train_cycles` gives for the experiment's own trains.

    Parameters
    ----------
    scenario : Scenario
        The crane's nominal model, its limits and its angle sensors.
    bumps : int, optional
        The number of trains.

    Returns
    -------
    int
    """
    fast = 2 * math.pi / swing_modes(scenario.nominal)[0, 1, 0]
    acc = np.asarray(scenario.reference_limits.max_acceleration, dtype=float)
    acc = np.where(np.isfinite(acc), acc, 0.5) * _BUMP_ACCELERATION
    return train_cycles(scenario, 0.5 * acc * (0.5 * fast) ** 2 / _QUINTIC_PEAK, bumps)


def _information(experiment: Scenario) -> float:
    """1 / split_doubt^2: what the experiment tells of log l1, in units of the noise."""
    doubt = split_doubt(experiment)
    return math.inf if doubt == 0.0 else doubt ** -2


def identification_experiment(scenario: Scenario, bumps: int = BUMPS) -> Scenario:
    """The scenario's move followed by ``bumps`` short moves away from its goal and back.

    Each bump is a train of back-and-forth cycles at the period of the fast swing mode of the
    scenario's nominal crane (the data sheet's, before identification); each peaks at twice the
    crane's acceleration limit (0.5 m/s^2 when unlimited). They start once the move has arrived
    and a slow period has passed, at least two slow periods (and the train and eight fast
    periods) apart; the record ends two slow periods after the last. The trains get at least
    four cycles, more where the angle sensors see the fast mode weakly (:func:`train_cycles`),
    and more again until the Cramer-Rao bound on l1 (:func:`split_doubt`) is at most half the
    2 % tolerance (:data:`SPLIT_TOLERANCE`): the information of the trains grows with their
    cycles: bounds at ``c`` and ``2 c`` cycles, then secant steps, give the count that reaches
    it (at most :data:`_DESIGN_STEPS` more bounds and :data:`_MAX_TRAIN_TIME` of trains).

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
    fast = 2 * math.pi / swing_modes(scenario.nominal)[0, 1, 0]
    cycles = frequency_cycles(scenario, bumps)
    most = max(cycles, int(_MAX_TRAIN_TIME / (bumps * fast)))
    # information 1 / doubt^2 grows with the cycles: secant steps from c and 2 c to the count
    # whose bound meets the tolerance (it grows a little less than linearly)
    points = [(cycles, _information(_trains(scenario, cycles, bumps)))]
    while points[-1][1] < SPLIT_TOLERANCE ** -2 and points[-1][0] < most and len(points) <= _DESIGN_STEPS:
        if len(points) == 1:
            nxt = min(2 * cycles, most)
        else:
            (ca, ia), (cb, ib) = points[-2:]
            slope = (ib - ia) / (cb - ca)
            if not slope > 0.0:
                break
            nxt = min(most, int(math.ceil(cb + (SPLIT_TOLERANCE ** -2 - ib) / slope)))
        points.append((nxt, _information(_trains(scenario, nxt, bumps))))
    return _trains(scenario, points[-1][0], bumps)
