"""What a gain tuning minimises: :class:`CostSpec` (the formula is in
:mod:`antisway.experiments.tuning`, which re-exports these names) and the force limit of its
penalty on a scenario (:func:`force_limit_of`).
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Any, Dict, Optional, Tuple

from antisway.scenario import Scenario

__all__ = ["CostSpec", "FORCE_LIMIT_FACTOR", "force_limit_of"]

#: Without a drive limit, the force penalty starts at this many times the start's peak force.
FORCE_LIMIT_FACTOR = 1.5


def force_limit_of(scenario: Scenario, start_row: Optional[Dict[str, Any]] = None) -> Tuple[float, float]:
    """The force limit of the cost on a scenario: its drive's, else from the start's peak force.

    Parameters
    ----------
    scenario : Scenario
        Its ``actuator.max_force`` is the limit on each axis where finite.
    start_row : dict, optional
        The start's :func:`antisway.analysis.run_summary` row: an axis the drive does not
        limit gets :data:`FORCE_LIMIT_FACTOR` times its ``peak_force_{x,y}_N`` (at least 1 %
        of the other axis', so an axis the move leaves still is not a zero limit).

    Returns
    -------
    tuple of 2 floats
        [N] per axis.

    Raises
    ------
    ValueError
        An axis without a drive limit and no (finite, nonzero) start row to derive it from.
    """
    drive = [float(f) for f in scenario.actuator.max_force]
    if all(math.isfinite(f) for f in drive):
        return (drive[0], drive[1])
    peak = [float(start_row[f"peak_force_{a}_N"]) if start_row else math.nan for a in "xy"]
    floor = 0.01 * max(peak) if all(math.isfinite(v) for v in peak) else math.nan
    limit = [d if math.isfinite(d) else FORCE_LIMIT_FACTOR * max(v, floor) for d, v in zip(drive, peak)]
    if not all(math.isfinite(v) and v > 0 for v in limit):
        raise ValueError(f"tune: no force limit on {scenario.name}: its drive has none and the start's peak force "
                         f"is {peak} N; give one (--force-limit)")
    return (limit[0], limit[1])


@dataclass(frozen=True)
class CostSpec:
    """The cost a tuning minimises (formula in the module docstring).

    Parameters
    ----------
    hook_weight, payload_weight : float
        ``w_h``, ``w_p``: weights of the hook and payload ITAE against the trolley's.
    force_limit : tuple of 2 floats, optional
        Peak force per axis above which the penalty starts [N]; None (default): :func:`tune`
        sets it from the first scenario (:func:`force_limit_of`: its drive's limit, else 1.5 x
        the start's peak force); a spec used directly with None has no force term.
    force_penalty : float
        ``P_F``, per unit of relative excess.
    chattering_limit : tuple of 2 floats, optional
        Total variation of the force per second per axis above which a penalty starts [N/s];
        None (default): no chattering term.
    chattering_penalty : float
        ``P_C``.
    diverged_cost : float
        The cost of a scenario whose run diverges or faults.
    """

    hook_weight: float = 1.0
    payload_weight: float = 1.0
    force_limit: Optional[Tuple[float, float]] = None
    force_penalty: float = 100.0
    chattering_limit: Optional[Tuple[float, float]] = None
    chattering_penalty: float = 10.0
    diverged_cost: float = 1.0e6

    def scenario_cost(self, row: Dict[str, Any]) -> Dict[str, float]:
        """The terms of one scenario's cost from a :func:`run_summary` row.

        Parameters
        ----------
        row : dict
            One run's summary.

        Returns
        -------
        dict
            ``itae`` (the weighted ITAE sum), ``force`` and ``chattering`` (the penalties) and
            ``total``; ``total = diverged_cost`` for a diverged or faulted run.
        """
        if not row["completed"] or row["faulty_samples"] > 0:
            return {"itae": math.nan, "force": math.nan, "chattering": math.nan, "total": self.diverged_cost}
        itae = row["trolley_ITAE"] + self.hook_weight * row["hook_ITAE"] + self.payload_weight * row["payload_ITAE"]
        force = 0.0 if self.force_limit is None else self.force_penalty * sum(
            max(0.0, row[f"peak_force_{a}_N"] / self.force_limit[j] - 1.0) for j, a in enumerate("xy"))
        chat = 0.0
        if self.chattering_limit is not None:
            chat = self.chattering_penalty * sum(
                max(0.0, row[f"chattering_{a}_N_per_s"] / self.chattering_limit[j] - 1.0) for j, a in enumerate("xy"))
        total = itae + force + chat
        return {"itae": itae, "force": force, "chattering": chat,
                "total": total if math.isfinite(total) else self.diverged_cost}

    def describe(self) -> str:
        """The formula with this spec's numbers.

        Returns
        -------
        str
            One line.
        """
        limit = ("F_limit (not set: no force term)" if self.force_limit is None else
                 f"[{self.force_limit[0]:g}, {self.force_limit[1]:g}] N")
        s = (f"sum over scenarios of ITAE_trolley + {self.hook_weight:g} ITAE_hook + {self.payload_weight:g} "
             f"ITAE_payload + {self.force_penalty:g} sum_axis max(0, peak|F| / {limit} - 1)")
        if self.chattering_limit is not None:
            s += (f" + {self.chattering_penalty:g} sum_axis max(0, chattering / [{self.chattering_limit[0]:g}, "
                  f"{self.chattering_limit[1]:g}] N/s - 1)")
        return s + f"; a diverged or faulted run costs {self.diverged_cost:g}"
