"""What a gain tuning searches: the gains of a controller family (:class:`Param`), their bounds
on the lab crane (:data:`SPACES`) and on any crane (:func:`search_space`), a point of the search
as gains, and CMA-ES's default population. The search is :func:`antisway.experiments.tuning.tune`,
which re-exports these names.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Any, Dict, List, Optional, Sequence

import numpy as np

from antisway.controllers import family_of
from antisway.design import designed_gains
from antisway.presets import crane_scenario
from antisway.scenario import Scenario

__all__ = ["Param", "SHAPED_PD_SPAN", "SPACES", "default_population", "search_space"]


@dataclass(frozen=True)
class Param:
    """One searched gain: an entry of a scenario-gains field, with its bounds.

    Parameters
    ----------
    key : str
        Field of the family's gains (``"Gamma"``, ``"Q"``...).
    index : int
        Entry of that (vector) field.
    lo, hi : float
        Bounds, ``0 < lo < hi``; the search runs on ``log10`` of the value.
    """

    key: str
    index: int
    lo: float
    hi: float

    @property
    def label(self) -> str:
        """``"Gamma[0]"``."""
        return f"{self.key}[{self.index}]"


def _pair(key: str, lo: float, hi: float) -> List[Param]:
    return [Param(key, 0, lo, hi), Param(key, 1, lo, hi)]


_Q_NAMES = ("e", "ed", "th_hook", "th_payload", "thd_hook", "thd_payload")
#: What is searched per controller family, with the bounds.
SPACES: Dict[str, List[Param]] = {
    "asmc_tde": _pair("Gamma", 0.5, 100.0) + _pair("Lambda", 0.05, 50.0) + _pair("K", 0.1, 200.0)
                + _pair("M_const", 0.1, 20.0),
    "smc_sac": _pair("Gamma", 0.5, 100.0) + _pair("Lambda", 0.05, 100.0) + _pair("K", 0.1, 200.0)
               + _pair("M_const", 0.1, 20.0),
    "tde_lqr": [Param("Q", i, lo, hi) for i, (lo, hi) in
                enumerate(((1.0, 1e5), (0.1, 1e4), (1.0, 1e5), (1.0, 1e5), (0.1, 1e4), (0.1, 1e4)))]
               + _pair("M_const", 0.1, 20.0),
}
#: The shaped PD gains are searched within this factor of their designed values, either way.
SHAPED_PD_SPAN = 10.0


def _scaled(p: Param, crane: Dict[str, Any], lab: Dict[str, Any]) -> Param:
    ratio = float(crane[p.key][p.index]) / float(lab[p.key][p.index])
    return Param(p.key, p.index, p.lo * ratio, p.hi * ratio)


def search_space(family: str, scenario: Scenario) -> List[Param]:
    """What a family's search runs over on a scenario's crane: bounds that follow its scale.

    Parameters
    ----------
    family : str
        ``"asmc_tde"``, ``"smc_sac"``, ``"tde_lqr"`` or ``"shaped_pd"`` (:func:`family_of`).
    scenario : Scenario
        Its nominal crane and period give the designed gains the bounds are relative to.

    Returns
    -------
    list of Param
        For the first three families :data:`SPACES` times, per gain, the ratio of the designed
        value on this crane to the one on the lab crane (the same period): exactly
        :data:`SPACES` on the lab crane. For ``shaped_pd``, each designed gain that is > 0
        divided and multiplied by :data:`SHAPED_PD_SPAN`.
    """
    crane = designed_gains(scenario.nominal, scenario.T)[family]
    if family == "shaped_pd":
        return [Param(k, i, v / SHAPED_PD_SPAN, v * SHAPED_PD_SPAN) for k in ("Kp", "Kd", "Ki")
                for i, v in enumerate(float(x) for x in crane[k]) if v > 0]
    lab = designed_gains(crane_scenario("lab").nominal, scenario.T)[family]
    return [_scaled(p, crane, lab) for p in SPACES[family]]


def _gains(family: str, base: Dict[str, Any], space: Sequence[Param], x: np.ndarray) -> Dict[str, Any]:
    g = {k: (list(v) if isinstance(v, (list, tuple)) else v) for k, v in base.items()}
    for p, xi in zip(space, x):
        vec = list(g[p.key])
        vec[p.index] = float(10.0 ** xi)
        g[p.key] = vec
    return g


def default_population(controller: str, scenario: Optional[Scenario] = None) -> int:
    """CMA-ES's default population for a controller's search space: ``4 + floor(3 ln n)``.

    Parameters
    ----------
    controller : str
        A controller name.
    scenario : Scenario, optional
        The first scenario of the cost (its crane decides whether a shaped PD's ``Ki`` is
        searched); default: the lab crane's standard experiment.

    Returns
    -------
    int
        Gain sets per generation (10 for the 8 gains of ASMC-TDE or TDE-LQR).
    """
    n = len(search_space(family_of(controller), scenario or crane_scenario("lab")))
    return 4 + int(math.floor(3 * math.log(n)))
