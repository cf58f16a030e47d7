"""The sufficient condition of the stability proof along a run (eq. 14): :func:`stability_condition`."""

from __future__ import annotations

import math
from dataclasses import asdict, dataclass
from typing import Any, Dict, Sequence

import numpy as np

__all__ = ["StabilityCondition", "stability_condition"]


@dataclass(frozen=True)
class StabilityCondition:
    """How often the sufficient condition of the proof, ``Lambda_min > ||M_const^-1 sigma||``
    (eq. 14), holds along a run.

    ``sigma_k = f_hat_k - f_a,k`` with the true lumped term ``f_a,k = F_k - M_const qdd_a,k``
    (eq. 6, 11) from the logged plant acceleration; ``xi_k = ||M_const^-1 sigma_k||_2``.

    Attributes
    ----------
    lambda_min : float
        ``min(Lambda_1, Lambda_2)`` of the controller.
    samples : int
        Samples evaluated.
    holds : int
        Samples with ``xi_k < lambda_min``.
    fraction : float
        ``holds / samples``.
    xi_median, xi_p95, xi_max : float
        Median, 95th percentile and maximum of ``xi`` [m/s^2].
    fraction_after_arrival : float
        The fraction over the samples after the reference has arrived (``t > max(T_x, T_y)``);
        ``nan`` if there are none.
    """

    lambda_min: float
    samples: int
    holds: int
    fraction: float
    xi_median: float
    xi_p95: float
    xi_max: float
    fraction_after_arrival: float

    def to_dict(self) -> Dict[str, Any]:
        """Every field as a plain number.

        Returns
        -------
        dict
            Field name to value.
        """
        return {k: (int(v) if isinstance(v, (int, np.integer)) else float(v)) for k, v in asdict(self).items()}


def stability_condition(
    t: np.ndarray,
    force: np.ndarray,
    f_hat: np.ndarray,
    qdd: np.ndarray,
    M_const: Sequence[float],
    Lambda: Sequence[float],
    arrival_time: float = math.inf,
) -> StabilityCondition:
    """Evaluate ``Lambda_min > ||M_const^-1 (f_hat - f_a)||`` at every control sample.

    Parameters
    ----------
    t : numpy.ndarray, shape (n,)
        Sample times [s].
    force : numpy.ndarray, shape (n, 2)
        Applied force ``F_k`` [N].
    f_hat : numpy.ndarray, shape (n, 2)
        The controller's estimate of the lumped term at sample k [N].
    qdd : numpy.ndarray, shape (n, 6) or (n, 2)
        True plant acceleration at ``t_k`` under ``F_k`` (only x and y are used).
    M_const, Lambda : sequence of 2 floats
        The controller's nominal mass matrix and switching gain (diagonals).
    arrival_time : float, optional
        End of the reference motion, for ``fraction_after_arrival``.

    Returns
    -------
    StabilityCondition
        Counts and statistics of ``xi``.
    """
    m = np.asarray(M_const, dtype=float).reshape(2)
    lam = float(np.min(np.asarray(Lambda, dtype=float)))
    qdd_a = np.asarray(qdd, dtype=float)[:, :2]
    f_a = np.asarray(force, dtype=float) - m * qdd_a
    sigma = np.asarray(f_hat, dtype=float) - f_a
    xi = np.linalg.norm(sigma / m, axis=1)
    # Rejected samples (held force, fault) log f_hat as NaN: nothing was estimated there.
    evaluated = np.isfinite(xi)
    t = np.asarray(t)[evaluated]
    xi = xi[evaluated]
    ok = xi < lam
    after = np.asarray(t) > arrival_time
    n = int(xi.size)
    return StabilityCondition(
        lambda_min=lam,
        samples=n,
        holds=int(np.count_nonzero(ok)),
        fraction=float(np.mean(ok)) if n else math.nan,
        xi_median=float(np.median(xi)) if n else math.nan,
        xi_p95=float(np.percentile(xi, 95)) if n else math.nan,
        xi_max=float(np.max(xi)) if n else math.nan,
        fraction_after_arrival=float(np.mean(ok[after])) if np.any(after) else math.nan,
    )
