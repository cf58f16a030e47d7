"""The integral indices of Tables 2-3 (ISE, ITSE, IAE, ITAE) by the trapezoidal rule on the run's
sample grid (re-exported by :mod:`antisway.metrics`, whose docstring defines them).
"""

from __future__ import annotations

from typing import Dict

import numpy as np


def trapezoid(y: np.ndarray, t: np.ndarray) -> float:
    """Trapezoidal rule ``sum (y_k + y_{k+1}) / 2 (t_{k+1} - t_k)``.

    Parameters
    ----------
    y : numpy.ndarray, shape (n,)
        Samples.
    t : numpy.ndarray, shape (n,)
        Sample times, increasing.

    Returns
    -------
    float
        The integral; 0 for fewer than two samples.
    """
    y = np.asarray(y, dtype=float)
    t = np.asarray(t, dtype=float)
    if y.shape != t.shape or y.ndim != 1:
        raise ValueError(f"y and t must be 1-D of the same length, got {y.shape} and {t.shape}")
    if y.size < 2:
        return 0.0
    return float(0.5 * np.sum((y[1:] + y[:-1]) * np.diff(t)))


def _as_2d(err: np.ndarray, t: np.ndarray) -> np.ndarray:
    e = np.asarray(err, dtype=float)
    if e.ndim == 1:
        e = e[:, None]
    if e.ndim != 2 or e.shape[0] != np.shape(t)[0]:
        raise ValueError(f"error must have shape (n,) or (n, k) with n = len(t) = {np.shape(t)[0]}, got {np.shape(err)}")
    return e


def ise(t: np.ndarray, err: np.ndarray) -> float:
    """Integral of the squared error, summed over the columns of ``err``.

    Parameters
    ----------
    t : numpy.ndarray, shape (n,)
        Sample times [s].
    err : numpy.ndarray, shape (n,) or (n, k)
        Error samples.

    Returns
    -------
    float
        ``int sum_j e_j^2 dt``.
    """
    e = _as_2d(err, t)
    return trapezoid(np.sum(e * e, axis=1), t)


def itse(t: np.ndarray, err: np.ndarray) -> float:
    """Integral of time times the squared error, summed over the columns of ``err``.

    Parameters
    ----------
    t : numpy.ndarray, shape (n,)
        Sample times [s].
    err : numpy.ndarray, shape (n,) or (n, k)
        Error samples.

    Returns
    -------
    float
        ``int t sum_j e_j^2 dt``.
    """
    e = _as_2d(err, t)
    return trapezoid(np.asarray(t, dtype=float) * np.sum(e * e, axis=1), t)


def iae(t: np.ndarray, err: np.ndarray) -> float:
    """Integral of the absolute error, summed over the columns of ``err``.

    Parameters
    ----------
    t : numpy.ndarray, shape (n,)
        Sample times [s].
    err : numpy.ndarray, shape (n,) or (n, k)
        Error samples.

    Returns
    -------
    float
        ``int sum_j |e_j| dt``.
    """
    e = _as_2d(err, t)
    return trapezoid(np.sum(np.abs(e), axis=1), t)


def itae(t: np.ndarray, err: np.ndarray) -> float:
    """Integral of time times the absolute error, summed over the columns of ``err``.

    Parameters
    ----------
    t : numpy.ndarray, shape (n,)
        Sample times [s].
    err : numpy.ndarray, shape (n,) or (n, k)
        Error samples.

    Returns
    -------
    float
        ``int t sum_j |e_j| dt``.
    """
    e = _as_2d(err, t)
    return trapezoid(np.asarray(t, dtype=float) * np.sum(np.abs(e), axis=1), t)


def _row_sum(x: np.ndarray) -> np.ndarray:
    # The same numbers as np.sum(x, axis=1) (for two columns that is x0 + x1, for one x0),
    # without numpy's reduction over a short strided axis, which costs more than the arithmetic.
    if x.shape[1] == 1:
        return x[:, 0].copy()
    if x.shape[1] == 2:
        return x[:, 0] + x[:, 1]
    return np.sum(x, axis=1)


def integral_indices(t: np.ndarray, err: np.ndarray) -> Dict[str, float]:
    """ISE, ITSE, IAE and ITAE of one output.

    The same numbers as :func:`ise`, :func:`itse`, :func:`iae` and :func:`itae` (the same
    operations in the same order), with the squares, absolute values and time steps computed
    once for the four.

    Parameters
    ----------
    t : numpy.ndarray, shape (n,)
        Sample times [s].
    err : numpy.ndarray, shape (n,) or (n, k)
        Error samples; the components are summed (squares or absolute values).

    Returns
    -------
    dict
        ``{"ISE": ..., "ITSE": ..., "IAE": ..., "ITAE": ...}``.
    """
    e = _as_2d(err, t)
    t = np.asarray(t, dtype=float)
    if t.ndim != 1:
        raise ValueError(f"y and t must be 1-D of the same length, got {e.shape[:1]} and {t.shape}")
    if t.size < 2:
        return {"ISE": 0.0, "ITSE": 0.0, "IAE": 0.0, "ITAE": 0.0}
    dt = np.diff(t)

    def trap(y: np.ndarray) -> float:  # trapezoid() with dt computed once
        return float(0.5 * np.sum((y[1:] + y[:-1]) * dt))

    sq = _row_sum(e * e)
    ab = _row_sum(np.abs(e))
    return {"ISE": trap(sq), "ITSE": trap(t * sq), "IAE": trap(ab), "ITAE": trap(t * ab)}
