"""An identification experiment for a crane: its move, then short back-and-forth moves of the
trolley that excite the fast swing mode (the hook against the payload), which a smooth move of a
whole travel leaves almost at rest."""

from __future__ import annotations

import math

import numpy as np

from antisway._core import Move, swing_modes
from antisway.scenario import Scenario

__all__ = ["BUMPS", "identification_experiment"]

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


def identification_experiment(scenario: Scenario, bumps: int = BUMPS) -> Scenario:
    """The scenario's move followed by ``bumps`` short moves away from its goal and back.

    Each bump is four back-and-forth cycles near the period of the fast swing mode of the
    scenario's nominal crane (the data sheet's, before identification), the periods of the bumps
    spread from 1 / 1.35 to 1 / 0.75 of it; each peaks at twice the crane's acceleration limit
    (0.5 m/s^2 when unlimited). They start once the move has arrived and a slow period has
    passed, at least two slow periods apart; the record ends two slow periods after the last.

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
    spacing = max(2 * slow, 12 * fast / _SPREAD[0])
    moves = list(scenario.moves)
    for i, factor in enumerate(np.geomspace(*_SPREAD, bumps) if bumps > 1 else [1.0]):
        # a train of _CYCLES back-and-forth moves near the fast mode's period builds its swing
        # up; the periods are spread around the data sheet's, which may be off
        half = 0.5 * fast / factor
        distance = 0.5 * acc * half ** 2 / _QUINTIC_PEAK
        at = first + i * spacing
        for j in range(2 * _CYCLES):
            side = goal + (distance if j % 2 == 0 else -distance)
            moves.append(Move(at=at + j * half, goal=list(side), duration=[half, half]))
        moves.append(Move(at=at + 2 * _CYCLES * half, goal=list(goal), duration=[half, half]))
    end = first + (bumps - 1) * spacing + 2 * slow + (_CYCLES + 3) * fast / _SPREAD[0]
    return scenario.replace(name=f"{scenario.name}_identification", moves=tuple(moves),
                            duration=max(float(scenario.duration), end))
