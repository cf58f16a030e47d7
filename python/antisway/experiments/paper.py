"""What the paper reports in section 4, as data: Table 1, Tables 2-3 and the claims of the text.

Nothing here is computed; every number is transcribed from the paper. The tables label the
baseline rows "ASMC"; the text calls the same controller SMC-SAC (eq. 25), and so does this
module. The paper does not say which scenario Tables 2-3 belong to (they are introduced in the
Scenario 2 paragraph), so comparisons are made against both scenarios.
"""

from __future__ import annotations

import math
from typing import Dict

from antisway.metrics import INDICES, OUTPUT_LABELS, OUTPUTS

__all__ = [
    "INDICES",
    "INITIAL_SWING_RAD",
    "OUTPUTS",
    "OUTPUT_LABELS",
    "STATED_REDUCTIONS_PERCENT",
    "TABLES",
    "TRACKING_ERROR_BOUND_M",
    "log_distance",
    "table_reduction",
]

#: Tables 2 (ISE, ITSE) and 3 (IAE, ITAE): ``TABLES[controller][output][index]``.
#: ``"smc_sac"`` is the row the tables label "ASMC" (the baseline of eq. 25).
TABLES: Dict[str, Dict[str, Dict[str, float]]] = {
    "asmc_tde": {
        "trolley_position": {"ISE": 0.0077089, "ITSE": 0.051702, "IAE": 0.50251, "ITAE": 6.1672},
        "hook_swing": {"ISE": 0.0039476, "ITSE": 0.020333, "IAE": 0.33547, "ITAE": 4.7794},
        "payload_swing": {"ISE": 0.024803, "ITSE": 0.53393, "IAE": 1.2036, "ITAE": 27.3242},
    },
    "smc_sac": {
        "trolley_position": {"ISE": 0.019458, "ITSE": 0.25214, "IAE": 1.0855, "ITAE": 19.3177},
        "hook_swing": {"ISE": 0.0123, "ITSE": 0.1589, "IAE": 0.86297, "ITAE": 15.3362},
        "payload_swing": {"ISE": 0.036979, "ITSE": 0.7737, "IAE": 1.4921, "ITAE": 33.2782},
    },
}

#: The reductions the text states (ASMC-TDE relative to SMC-SAC, percent). The text gives no
#: IAE/ITAE figure for the hook; those two are left out here and computed from the tables
#: where needed (``table_reduction``).
STATED_REDUCTIONS_PERCENT: Dict[str, Dict[str, float]] = {
    "trolley_position": {"ISE": 60.4, "ITSE": 79.5, "IAE": 53.7, "ITAE": 68.1},
    "hook_swing": {"ISE": 67.9, "ITSE": 87.2},
    "payload_swing": {"ISE": 32.9, "ITSE": 31.0, "IAE": 19.3, "ITAE": 17.9},
}

#: Initial swing angle of Table 1 (3 degrees rounded to 0.052 rad), also the bound the text
#: claims the hook and payload swing never exceed.
INITIAL_SWING_RAD = 0.052
#: Bound on the tracking error claimed in the text ("< 4 cm").
TRACKING_ERROR_BOUND_M = 0.04


def table_reduction(output: str, index: str) -> float:
    """Reduction of ASMC-TDE relative to SMC-SAC that Tables 2-3 imply, in percent.

    Parameters
    ----------
    output : str
        One of ``OUTPUTS``.
    index : str
        One of ``INDICES``.

    Returns
    -------
    float
        ``100 (baseline - proposed) / baseline``.
    """
    base = TABLES["smc_sac"][output][index]
    prop = TABLES["asmc_tde"][output][index]
    return 100.0 * (base - prop) / base


def log_distance(ours: Dict[str, Dict[str, float]], paper: Dict[str, Dict[str, float]]) -> float:
    """Mean of ``|log10(ours / paper)|`` over the 12 indices (3 outputs x 4 indices).

    Parameters
    ----------
    ours, paper : dict
        ``[output][index] -> value``, both with every entry of ``OUTPUTS`` x ``INDICES``.

    Returns
    -------
    float
        0 for identical tables; 1 means a factor of 10 on average. ``inf`` when any of our
        values is zero or not finite.
    """
    terms = []
    for out in OUTPUTS:
        for idx in INDICES:
            a, b = float(ours[out][idx]), float(paper[out][idx])
            if not (a > 0.0 and math.isfinite(a)):
                return math.inf
            terms.append(abs(math.log10(a / b)))
    return sum(terms) / len(terms)
