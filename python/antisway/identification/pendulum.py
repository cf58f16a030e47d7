"""The double pendulum from the logged trolley motion and swing angles.

With the trolley position ``x(t)`` as the input, the linearised swing of one plane (docs/model.md,
rows 3 and 5 of ``M0 qdd + K q``, divided by ``(m1 + m2) l1^2`` and ``m2 l2^2``) depends only on
``g``, ``l1``, ``l2``, the payload's share of the hanging mass ``r = m2 / (m1 + m2)`` and two
damping rates ``b1 = d_1 / ((m1 + m2) l1^2)``, ``b3 = d_3 / (m2 l2^2)``. In the horizontal
positions of the hook ``u = x + l1 th1`` and the payload ``w = u + l2 th3``:

    wdd = -g (w - u) / l2 - b3 (wd - ud)
    (1 - r) udd + r wdd = -g (u - x) / l1 - b1 (ud - xd)

so the trolley's position enters without being differentiated twice. The fit is an output-error
fit: the model is driven by the logged position (first-order hold, exact for a piecewise-linear
input), its angles compared with the readings at their own times (a held reading counted once)
minus a reading latency that is fitted too. Its start comes from a linear equation-error fit of
the same equations weighted by smooth test functions (integration by parts moves every
derivative onto the test function, so no measured signal is differentiated). It needs scipy
(``pip install antisway[identify]``), imported where it is used.
"""

from __future__ import annotations

import dataclasses
from typing import List, Sequence, Tuple

import numpy as np

__all__ = ["PendulumFit", "Plane", "along_the_valley", "fit_pendulum", "held_modes", "slow_period"]

#: Readings latencies tried for the start of the fit [s].
_LATENCY_GRID = np.arange(0.0, 0.1001, 0.002)
#: Step of the model's simulation grid [s].
_MODEL_STEP = 0.005
#: Lengths of the test-function windows of the start, in slow swing periods read from the data: the
#: weighted equations resolve a swing whose period is comparable to the window (half and one and a
#: half periods; 1.07 s and 3.2 s on the lab crane, whose slow period is 2.13 s).
_WINDOW_PERIODS = (0.5, 1.5)
#: A fit whose l1 has a relative standard deviation above this, the 2 % tolerance of the
#: identification targets (the fit itself cannot claim it), is restarted along the curve of equal
#: swing frequencies. The identification experiment is sized for half of it
#: (experiment.SPLIT_TOLERANCE), so a fit of a designed experiment is not restarted.
_SPLIT_DOUBT = 0.02
#: The restarts' l2 relative to the first fit's, along that curve.
_SPLIT_RESTARTS = (0.25, 0.5, 2.0, 4.0)


@dataclasses.dataclass(frozen=True)
class Plane:
    """One swing plane: the trolley axis and the hook's and the payload's angle in it.

    Attributes
    ----------
    name : str
        ``"x"`` (th1, th3) or ``"y"`` (th2, th4).
    position : numpy.ndarray, shape (n,)
        Trolley position along the axis [m].
    hook, payload : numpy.ndarray, shape (n,)
        Hook and payload angle readings [rad] (NaN: none).
    """

    name: str
    position: np.ndarray
    hook: np.ndarray
    payload: np.ndarray


@dataclasses.dataclass(frozen=True)
class PendulumFit:
    """The identified pendulum: values, their covariance and the fit's quality.

    Attributes
    ----------
    names : tuple of str
        Labels of ``values``: ``l1``, ``l2``, ``r``, ``latency``, then per plane ``b1_P``,
        ``b3_P`` and the four initial values.
    values : numpy.ndarray
    cov : numpy.ndarray
        ``s^2 (J^T J)^-1``, ``J`` the residuals' Jacobian at the optimum and ``s^2`` their
        variance (sum of squares over samples minus parameters).
    rms : float
        RMS of the residuals [rad].
    samples : int
        Residuals (readings) in the fit.
    """

    names: Tuple[str, ...]
    values: np.ndarray
    cov: np.ndarray
    rms: float
    samples: int

    def value(self, name: str) -> float:
        """The value of one parameter.

        Parameters
        ----------
        name : str

        Returns
        -------
        float
        """
        return float(self.values[self.names.index(name)])

    def std(self, name: str) -> float:
        """The standard deviation of one parameter.

        Parameters
        ----------
        name : str

        Returns
        -------
        float
        """
        i = self.names.index(name)
        return float(np.sqrt(self.cov[i, i]))


def held_modes(l1: float, l2: float, r: float, g: float) -> np.ndarray:
    """The undamped swing frequencies with the trolley's motion as the input: the roots of
    ``(1 - r) l1 l2 w^4 - g (l1 + l2) w^2 + g^2 = 0`` (docs/model.md).

    Parameters
    ----------
    l1, l2 : float
        Rope lengths [m].
    r : float
        The payload's share of the hanging mass, m2 / (m1 + m2).
    g : float
        Gravitational acceleration [m/s^2].

    Returns
    -------
    numpy.ndarray, shape (2,)
        Slow and fast frequency [rad/s].
    """
    a, b, c = (1.0 - r) * l1 * l2, g * (l1 + l2), g * g
    disc = np.sqrt(b * b - 4 * a * c)
    return np.sqrt(np.array([(b - disc) / (2 * a), (b + disc) / (2 * a)]))


def _system(l1: float, l2: float, r: float, b1: float, b3: float, g: float) -> Tuple[np.ndarray, np.ndarray]:
    """State [u, w, ud, wd], input [x, xd]: the matrices of sdot = A s + B in."""
    A, B = np.zeros((4, 4)), np.zeros((4, 2))
    A[0, 2] = A[1, 3] = 1.0
    wdd = np.array([g / l2, -g / l2, b3, -b3])           # on [u, w, ud, wd]
    udd = (np.array([-g / l1, 0.0, -b1, 0.0]) - r * wdd) / (1.0 - r)
    A[2], A[3] = udd, wdd
    B[2] = [g / l1 / (1.0 - r), b1 / (1.0 - r)]
    return A, B


def _simulate(A: np.ndarray, B: np.ndarray, h: float, inputs: np.ndarray, s0: np.ndarray) -> np.ndarray:
    """Positions u, w at the samples under a first-order-hold input, per eigenmode of A: with
    E = exp(lam h), a mode follows z+ = E z + b (c0 in_k + c1 in_k+1), c1 = (E - 1 - lam h) /
    (lam^2 h), c0 = (E - 1) / lam - c1, the exact integrals of the linear interpolation. Each mode
    is one first-order filter over the samples (no matrix product over them)."""
    from scipy import signal

    lam, V = np.linalg.eig(A)
    Vi = np.linalg.inv(V)
    b = Vi @ B
    z0 = Vi @ s0.astype(complex)
    out = np.zeros((inputs.shape[0], 2))
    for i in range(A.shape[0]):
        E = np.exp(lam[i] * h)
        c1 = (E - 1.0 - lam[i] * h) / (lam[i] ** 2 * h)
        c0 = (E - 1.0) / lam[i] - c1
        drive = (c0 * (inputs[:-1, 0] * b[i, 0] + inputs[:-1, 1] * b[i, 1])
                 + c1 * (inputs[1:, 0] * b[i, 0] + inputs[1:, 1] * b[i, 1]))
        z = np.empty(inputs.shape[0], dtype=complex)
        z[0] = z0[i]
        z[1:] = signal.lfilter([1.0], [1.0, -E], drive, zi=[E * z0[i]])[0]
        out[:, 0] += (z * V[0, i]).real
        out[:, 1] += (z * V[1, i]).real
    return out


def _speed(x: np.ndarray, h: float) -> np.ndarray:
    """The trolley speed from its position: a cubic Savitzky-Golay derivative over 41 samples."""
    from scipy import signal

    win = min(41, (x.size // 2) * 2 - 1)
    return signal.savgol_filter(x, win, 3, deriv=1, delta=h)


def _readings(t: np.ndarray, y: np.ndarray) -> np.ndarray:
    """Mask of the readings that count: finite and not a repeat of the sample before."""
    ok = np.isfinite(y).all(axis=1)
    fresh = np.ones(len(t), dtype=bool)
    fresh[1:] = np.any(y[1:] != y[:-1], axis=1)
    return ok & fresh


def slow_period(t: np.ndarray, planes: Sequence[Tuple[np.ndarray, np.ndarray]]) -> float:
    """The slow swing period of the readings: the peak of the real part of the hook's and the
    payload's cross spectrum, summed over the planes, among the periods of which a segment
    holds at least two. In the slow mode the two angles swing in phase; in the fast mode, and
    in the response to trains that drive it, against each other (negative real part), and their
    noise is independent (no part on average). The spectrum is Welch's average over three
    half-overlapping Hann segments of half the record each (mean removed, zero-padded eight
    times): the independent noise's cross periodogram has zero mean but a spread that grows
    with the record's length while a damped swing's peak does not, so on a long log one bin of
    noise in thousands outgrows the slow peak (workshop_2t's 716 s experiment: 0.042 s read
    for 3.75 s, docs/commissioning.md); the average shrinks that spread and halves the bins.

    Parameters
    ----------
    t : numpy.ndarray
        Uniform sample times [s].
    planes : sequence of (numpy.ndarray, numpy.ndarray)
        Hook and payload angle readings per plane [rad] (NaN: none; filled by interpolation).

    Returns
    -------
    float
        The period [s].
    """
    from scipy import signal

    h, n = float(t[1] - t[0]), t.size
    segment = max(8, n // 2)
    cross = 0.0
    for pair in planes:
        filled = []
        for y in pair:
            ok = np.isfinite(y)
            filled.append(np.interp(t, t[ok], y[ok]))
        f, spectrum = signal.csd(filled[0], filled[1], fs=1.0 / h, window="hann", nperseg=segment,
                                 noverlap=segment // 2, nfft=8 * segment, detrend="constant")
        cross = cross + spectrum.real
    usable = f >= 2.0 / (segment * h)
    return float(1.0 / f[usable][np.argmax(cross[usable])])


class _Problem:
    """The residuals of the output-error fit over every plane with readings."""

    def __init__(self, planes: Sequence[Plane], t: np.ndarray, g: float) -> None:
        self.t, self.g, self.h = t, g, float(t[1] - t[0])
        self.planes = list(planes)
        self.inputs = [np.column_stack([p.position, _speed(p.position, self.h)]) for p in planes]
        # the model runs on a grid of about 5 ms (exact for the piecewise-linear input; the
        # position varies little over it), compared with the readings at their own times
        self.stride = max(1, int(round(_MODEL_STEP / self.h)))
        self.grid = t[::self.stride]
        self.meas = []
        for p in planes:
            y = np.column_stack([p.hook, p.payload])
            keep = _readings(t, y)
            self.meas.append((t[keep], y[keep]))
        fresh = [_readings(t, np.column_stack([p.hook, p.payload])) for p in planes]
        self.slow = slow_period(t, [(np.where(k, p.hook, np.nan), np.where(k, p.payload, np.nan))
                                    for p, k in zip(planes, fresh)])

    def names(self) -> Tuple[str, ...]:
        per = [f"{k}_{p.name}" for p in self.planes for k in ("b1", "b3", "th_hook0", "th_payload0", "w_hook0",
                                                                 "w_payload0")]
        return ("l1", "l2", "r", "latency", *per)

    def angles(self, theta: np.ndarray, k: int) -> np.ndarray:
        """The model's hook and payload angles of plane k on the simulation grid."""
        l1, l2, r = theta[:3]
        b1, b3, th1, th3, w1, w3 = theta[4 + 6 * k:10 + 6 * k]
        A, B = _system(l1, l2, r, b1, b3, self.g)
        inputs = self.inputs[k][::self.stride]
        x0, v0 = inputs[0]
        u0, ud0 = x0 + l1 * th1, v0 + l1 * w1
        s = _simulate(A, B, self.h * self.stride, inputs, np.array([u0, u0 + l2 * th3, ud0, ud0 + l2 * w3]))
        return np.column_stack([(s[:, 0] - inputs[:, 0]) / l1, (s[:, 1] - s[:, 0]) / l2])

    def residuals(self, theta: np.ndarray) -> np.ndarray:
        """Model minus readings; a trial parameter set whose model blows up gets large residuals."""
        return np.concatenate([self.plane_residuals(theta, k) for k in range(len(self.meas))])

    def plane_residuals(self, theta: np.ndarray, k: int) -> np.ndarray:
        """The residuals of plane k (its readings of both angles)."""
        tm, ym = self.meas[k]
        with np.errstate(over="ignore", invalid="ignore"):
            model = self.angles(theta, k)
            at = tm - theta[3]
            r = np.concatenate([np.interp(at, self.grid, model[:, j]) - ym[:, j] for j in range(2)])
        return np.where(np.isfinite(r), r, 1e3)


class _Objective:
    """The fit's residuals over the unbounded parameters and their forward-difference Jacobian,
    the one scipy's least_squares forms (step sqrt(eps) max(1, |p|)), built plane by plane: a
    plane's own damping and initial values move only its residuals, so their columns simulate
    that plane alone (20 plane simulations per Jacobian instead of 32 with both planes read;
    the Jacobian, and so the fit, is the same to the bit)."""

    def __init__(self, problem: _Problem) -> None:
        self.problem = problem
        self.last: "Tuple[np.ndarray, List[np.ndarray]] | None" = None

    def _parts(self, p: np.ndarray) -> List[np.ndarray]:
        if self.last is None or not np.array_equal(self.last[0], p):
            theta = _physical(p)
            self.last = (p.copy(), [self.problem.plane_residuals(theta, k) for k in range(len(self.problem.meas))])
        return self.last[1]

    def __call__(self, p: np.ndarray) -> np.ndarray:
        return np.concatenate(self._parts(p))

    def jac(self, p: np.ndarray) -> np.ndarray:
        """d residuals / d p by forward differences."""
        f0 = self._parts(p)
        sizes = [f.size for f in f0]
        edges = np.concatenate([[0], np.cumsum(sizes)])
        J = np.zeros((edges[-1], p.size))
        h = np.sqrt(np.finfo(float).eps) * np.where(p >= 0, 1.0, -1.0) * np.maximum(1.0, np.abs(p))
        for i in range(p.size):
            x1 = p.copy()
            x1[i] = p[i] + h[i]
            dx = x1[i] - p[i]
            theta = _physical(x1)
            planes = range(len(f0)) if i < 4 else [(i - 4) // 6]
            for k in planes:
                J[edges[k]:edges[k + 1], i] = (self.problem.plane_residuals(theta, k) - f0[k]) / dx
        return J


def _test_functions(window: float, h: float) -> Tuple[np.ndarray, np.ndarray, np.ndarray]:
    """phi = sin^4(pi s) over the window (s in [0, 1]) and its first two time derivatives: they
    vanish at both ends, so the integrals of phi ydd and phi'' y agree."""
    s = np.arange(0.0, 1.0 + 0.5 * h / window, h / window)
    sn, cs = np.sin(np.pi * s), np.cos(np.pi * s)
    phi = sn ** 4
    d1 = 4 * np.pi * sn ** 3 * cs / window
    d2 = 4 * np.pi ** 2 * (3 * sn ** 2 * cs ** 2 - sn ** 4) / window ** 2
    return phi, d1, d2


def _weighted(y: np.ndarray, kernel: np.ndarray, h: float, hop: int) -> np.ndarray:
    """The integral of kernel(tau) y(t0 + tau) over each window start t0 (every hop samples)."""
    from scipy import signal

    return signal.fftconvolve(y, kernel[::-1], mode="valid")[::hop] * h


def _equation_rows(problem: _Problem, latency: float) -> Tuple[np.ndarray, np.ndarray]:
    """Rows of the linear equation-error fit, unknowns [l1, l2, r l2, then per plane b3 l2, b1 l1]."""
    t, h, g = problem.t, problem.h, problem.g
    rows, rhs = [], []
    n_p = len(problem.planes)
    for k, (tm, ym) in enumerate(problem.meas):
        x = problem.inputs[k][:, 0]
        th = [np.interp(t + latency, tm, ym[:, j]) for j in range(2)]
        for window in (f * problem.slow for f in _WINDOW_PERIODS):
            phi, d1, d2 = _test_functions(window, h)
            if phi.size >= t.size:
                continue
            hop = max(1, phi.size // 8)
            X = _weighted(x, d2, h, hop)
            P = [_weighted(y, d2, h, hop) for y in th]
            Q = [_weighted(y, d1, h, hop) for y in th]
            R = [_weighted(y, phi, h, hop) for y in th]
            zero = np.zeros_like(X)
            payload = np.column_stack([P[0], P[1], zero] + [(-Q[1] if j == k else zero) for j in range(n_p)]
                                      + [zero] * n_p)
            hook = np.column_stack([P[0], zero, P[1]] + [zero] * n_p + [(-Q[0] if j == k else zero) for j in range(n_p)])
            rows += [payload, hook]
            rhs += [-(X + g * R[1]), -(X + g * R[0])]
    return np.vstack(rows), np.concatenate(rhs)


def _start(problem: _Problem) -> np.ndarray:
    """Start of the output-error fit: the equation-error fit at the best latency of a grid."""
    best = None
    for latency in _LATENCY_GRID:
        A, b = _equation_rows(problem, latency)
        sol, *_ = np.linalg.lstsq(A, b, rcond=None)
        cost = float(np.sum((A @ sol - b) ** 2) / np.sum(b ** 2))
        if best is None or cost < best[0]:
            best = (cost, latency, sol)
    assert best is not None
    _, latency, sol = best
    n_p = len(problem.planes)
    l1, l2 = max(sol[0], 1e-3), max(sol[1], 1e-3)
    r = float(np.clip(sol[2] / l2, 0.01, 0.99))
    theta = [l1, l2, r, latency]
    for k, (tm, ym) in enumerate(problem.meas):
        b3, b1 = max(sol[3 + k] / l2, 0.0), max(sol[3 + n_p + k] / l1, 0.0)
        theta += [b1, b3, ym[0, 0], ym[0, 1], 0.0, 0.0]
    return np.array(theta, dtype=float)


def fit_pendulum(planes: Sequence[Plane], t: np.ndarray, g: float) -> PendulumFit:
    """Identify l1, l2, r, the reading latency and each plane's damping from the readings.

    Parameters
    ----------
    planes : sequence of Plane
        The planes with both angles read (x: th1, th3; y: th2, th4).
    t : numpy.ndarray
        The log's uniform sample times [s].
    g : float
        Gravitational acceleration [m/s^2].

    Returns
    -------
    PendulumFit

    Raises
    ------
    ValueError
        No plane with both angles read, or a fit that does not converge.
    """
    if not planes:
        raise ValueError("the pendulum needs both angles of at least one plane (th1 and th3, or th2 and th4)")
    problem = _Problem(planes, t, g)
    res = _lm(problem, _unbounded(_start(problem)))
    if not res.success:
        raise ValueError(f"the pendulum fit did not converge: {res.message}")
    res = _best_along_the_valley(problem, res)
    theta, cov = _covariance(res)
    return PendulumFit(problem.names(), theta, cov, float(np.sqrt(np.mean(res.fun ** 2))), res.fun.size)


def _lm(problem: _Problem, p0: np.ndarray):
    """MINPACK's Levenberg-Marquardt on the unbounded parameters (its QR costs far less than the
    bounded solvers' SVD at this size)."""
    from scipy import optimize

    objective = _Objective(problem)
    return optimize.least_squares(objective, p0, jac=lambda p: objective.jac(p), method="lm", x_scale="jac")


def _covariance(res) -> Tuple[np.ndarray, np.ndarray]:
    """The physical parameters at the optimum and their covariance s^2 (J^T J)^-1."""
    theta = _physical(res.x)
    n, p = res.fun.size, res.x.size
    s2 = float(res.fun @ res.fun) / max(n - p, 1)
    D = np.ones(p)
    D[0], D[1], D[2] = theta[0], theta[1], theta[2] * (1.0 - theta[2])  # d theta / d p
    return theta, np.linalg.pinv(res.jac.T @ res.jac) * s2 * np.outer(D, D)


def along_the_valley(theta: np.ndarray, factor: float) -> "np.ndarray | None":
    """``theta`` with l2 times ``factor`` and the same swing frequencies: ``l1 + l2`` and
    ``(1 - r) l1 l2`` held (they fix both roots of :func:`held_modes`).

    Parameters
    ----------
    theta : numpy.ndarray
        The fit's parameters, l1, l2 and the payload share r first.
    factor : float
        What l2 is multiplied by.

    Returns
    -------
    numpy.ndarray or None
        The moved parameters; None where no payload share in (0, 1) keeps both frequencies.
    """
    l1, l2, r = theta[:3]
    total, product = l1 + l2, (1.0 - r) * l1 * l2
    new_l2 = factor * l2
    new_l1 = total - new_l2
    if not (new_l1 > 0.0 and new_l1 * new_l2 > product):
        return None
    out = theta.copy()
    out[0], out[1], out[2] = new_l1, new_l2, 1.0 - product / (new_l1 * new_l2)
    return out


def _best_along_the_valley(problem: _Problem, res):
    """The frequencies fix l1 + l2 and (1 - r) l1 l2; only the mode shapes split l1 from l2. Where
    the fast mode shows weakly (a light hook, a short l2, noisy angles) the cost is almost flat
    along the curve of equal frequencies and holds more than one minimum: when the fit's own l1
    is less certain than :data:`_SPLIT_DOUBT`, the fit is restarted along that curve and the
    lowest cost kept."""
    theta, cov = _covariance(res)
    if not np.sqrt(cov[0, 0]) / theta[0] > _SPLIT_DOUBT:
        return res
    best = res
    for factor in _SPLIT_RESTARTS:
        start = along_the_valley(theta, factor)
        if start is None:
            continue
        trial = _lm(problem, _unbounded(start))
        if trial.success and trial.cost < best.cost:
            best = trial
    return best


def _unbounded(theta: np.ndarray) -> np.ndarray:
    """l1 = exp(p0), l2 = exp(p1), r = 1 / (1 + exp(-p2)): the inverse of :func:`_physical`."""
    p = theta.copy()
    p[0], p[1] = np.log(theta[0]), np.log(theta[1])
    p[2] = np.log(theta[2] / (1.0 - theta[2]))
    return p


def _physical(p: np.ndarray) -> np.ndarray:
    theta = p.copy()
    theta[0], theta[1] = np.exp(p[0]), np.exp(p[1])
    theta[2] = 1.0 / (1.0 + np.exp(-p[2]))
    return theta
