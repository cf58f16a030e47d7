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
#: Peak acceleration of a bump relative to the crane's acceleration limit.
_BUMP_ACCELERATION = 2.0
#: Peak acceleration of a quintic move of distance d in time D is this times d / D^2.
_QUINTIC_PEAK = 10.0 / math.sqrt(3.0)


def identification_experiment(scenario: Scenario, bumps: int = BUMPS) -> Scenario:
    """The scenario's move followed by ``bumps`` short moves away from its goal and back.

    Each bump lasts one period of the fast swing mode of the scenario's nominal crane (the data
    sheet's, before identification) and peaks at twice the crane's acceleration limit (0.5 m/s^2
    when unlimited); they start once the move has arrived and a slow period has passed, three slow
    periods apart, and the record ends two slow periods after the last.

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
    distance = 0.5 * acc * (0.5 * fast) ** 2 / _QUINTIC_PEAK
    goal = np.asarray(scenario.goal, dtype=float)
    first = scenario.arrival_time + slow
    spacing = max(2 * slow, 12 * fast)
    moves = list(scenario.moves)
    for i in range(bumps):
        at = first + i * spacing
        # a train of _CYCLES back-and-forth moves at the fast mode's period builds its swing up
        for j in range(2 * _CYCLES):
            side = goal + (distance if j % 2 == 0 else -distance)
            moves.append(Move(at=at + 0.5 * j * fast, goal=list(side), duration=[0.5 * fast] * 2))
        moves.append(Move(at=at + _CYCLES * fast, goal=list(goal), duration=[0.5 * fast] * 2))
    end = first + (bumps - 1) * spacing + 2 * slow + (_CYCLES + 3) * fast
    return scenario.replace(name=f"{scenario.name}_identification", moves=tuple(moves),
                            duration=max(float(scenario.duration), end))
