"""The TDE-LQR outer loop in frequency: Bode and Nyquist through python-control.

TDE makes each trolley axis a double integrator in its commanded acceleration, delivered through
the inner loop's one-sample lag (docs/controllers.md). TDE-LQR is designed in discrete time on
that model, ``x_{k+1} = Phi x_k + G v_k`` (:func:`antisway.tde_lqr_axis_model`: the swing model
sampled at ``T`` with the lag as a 7th state), under ``v = -K x``. Broken at the plant input, the
loop transfer function is ``L(z) = K (zI - Phi)^-1 G``, evaluated on the unit circle
``z = exp(j omega T)``: the Nyquist criterion on ``L`` is the closed loop's stability, and its
margins say how much gain and phase the loop can lose; the delay margin says how much more
delay, beyond the one sample already in the model, the loop tolerates.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import TYPE_CHECKING, Any, Optional

import numpy as np

from antisway._core import TdeLqr, tde_lqr_axis_model
from antisway.scenario import Scenario

if TYPE_CHECKING:  # pragma: no cover - third-party types only
    from matplotlib.figure import Figure

__all__ = ["LoopMargins", "frequency_response", "loop_margins", "loop_transfer", "plot_loop"]


def _control() -> Any:
    try:
        import control
    except ImportError:
        raise ImportError("the Bode and Nyquist figures need python-control (pip install control)") from None
    return control


def loop_transfer(scenario: Scenario, axis: int = 0, plant: str = "true") -> Any:
    """``L(z) = K (zI - Phi)^-1 G`` of one axis as a discrete python-control state-space system.

    Parameters
    ----------
    scenario : Scenario
        Supplies the TDE-LQR gains (designed on its nominal plant), the period and the plant.
    axis : {0, 1}, optional
        0 = x (d_1, d_3), 1 = y (d_2, d_4).
    plant : {'true', 'nominal'}, optional
        Which crane the loop is closed around (default the true plant of the scenario): its
        swing model and its inner-loop lag ``gamma = M / m_axis`` with the controller's ``M``.

    Returns
    -------
    control.StateSpace
        The loop broken at the plant input, SISO, sample time ``scenario.T``.

    Raises
    ------
    ImportError
        Without python-control.
    """
    control = _control()
    if axis not in (0, 1) or plant not in ("true", "nominal"):
        raise ValueError(f"axis must be 0 or 1 and plant 'true' or 'nominal', got {axis!r}, {plant!r}")
    ctl = TdeLqr(scenario.controller_config("tde_lqr"))
    K = np.asarray(ctl.gain)[axis]
    p = scenario.plant if plant == "true" else scenario.nominal
    moving_mass = (p.M1 if axis == 0 else p.M2) + p.m1 + p.m2
    gamma = float(np.asarray(ctl.inertia)[axis]) / moving_mass
    if axis == 1:
        p = p.replace(d_1=p.d_2, d_3=p.d_4)
    Phi, G = tde_lqr_axis_model(p, scenario.T, gamma)
    n = K.size
    return control.ss(np.asarray(Phi), np.asarray(G).reshape(n, 1), K.reshape(1, n), 0.0, scenario.T)


def frequency_response(sys: Any, omega: np.ndarray) -> np.ndarray:
    """``L(exp(j omega T))`` of a discrete loop at the frequencies ``omega``.

    Parameters
    ----------
    sys : control.StateSpace
        From :func:`loop_transfer`.
    omega : numpy.ndarray
        Frequencies [rad/s], below the Nyquist frequency ``pi / T``.

    Returns
    -------
    numpy.ndarray of complex
        One value per frequency.
    """
    return np.asarray(sys(np.exp(1j * np.asarray(omega, dtype=float) * sys.dt))).reshape(-1)


@dataclass(frozen=True)
class LoopMargins:
    """Stability margins of one axis's outer loop.

    Attributes
    ----------
    gain_margin : float
        Factor by which the loop gain may change at the worst phase crossover: above 1 how much
        it may grow, below 1 how much it may shrink (a conditionally stable loop); inf when the
        phase never crosses -180 deg.
    phase_margin_deg : float
        At the gain crossover [deg].
    crossover_rad_s : float
        Gain crossover frequency [rad/s].
    delay_margin_s : float
        The pure delay the loop tolerates, ``phase margin / crossover`` [s].
    """

    gain_margin: float
    phase_margin_deg: float
    crossover_rad_s: float
    delay_margin_s: float


def loop_margins(scenario: Scenario, axis: int = 0, plant: str = "true") -> LoopMargins:
    """Gain, phase and delay margins of :func:`loop_transfer`, on the unit circle.

    Computed here from the frequency response (crossings on a dense grid up to the Nyquist
    frequency, refined by bisection): python-control 0.10's ``stability_margins`` put the gain
    crossover of these discrete loops where ``|L|`` is 0.19 (measured), not 1.

    Parameters
    ----------
    scenario : Scenario
        As for :func:`loop_transfer`.
    axis : {0, 1}, optional
        The axis.
    plant : {'true', 'nominal'}, optional
        The crane.

    Returns
    -------
    LoopMargins
        The smallest phase margin over the gain crossovers, the smallest gain margin over the
        phase crossovers (inf when the phase never reaches -180 deg).
    """
    sys = loop_transfer(scenario, axis, plant)
    w = np.logspace(-3.0, math.log10(0.999 * math.pi / scenario.T), 20000)
    L = frequency_response(sys, w)

    def at(x: float) -> complex:
        return complex(frequency_response(sys, np.array([x]))[0])

    def refine(f: Any, a: float, b: float) -> float:
        fa = f(a)
        for _ in range(80):  # bisection to rounding
            mid = 0.5 * (a + b)
            fm = f(mid)
            if (fm > 0) == (fa > 0):
                a, fa = mid, fm
            else:
                b = mid
        return 0.5 * (a + b)

    pm, wc = math.inf, math.nan
    g = np.abs(L) - 1.0
    for i in np.nonzero(np.sign(g[:-1]) != np.sign(g[1:]))[0]:
        x = refine(lambda v: abs(at(v)) - 1.0, w[i], w[i + 1])
        margin = 180.0 + math.degrees(np.angle(at(x)))
        if margin < pm:
            pm, wc = margin, x
    gm = math.inf
    im = L.imag
    for i in np.nonzero((np.sign(im[:-1]) != np.sign(im[1:])) & (L.real[:-1] < 0))[0]:
        x = refine(lambda v: at(v).imag, w[i], w[i + 1])
        gm = min(gm, 1.0 / abs(at(x)))
    delay = math.radians(pm) / wc if wc > 0 and math.isfinite(pm) else math.inf
    return LoopMargins(gm, pm, wc, delay)


def plot_loop(scenario: Scenario, omega: Optional[np.ndarray] = None) -> "Figure":
    """Bode (magnitude, phase) and Nyquist of the TDE-LQR loop, both axes, with margins.

    Parameters
    ----------
    scenario : Scenario
        As for :func:`loop_transfer` (the true plant).
    omega : numpy.ndarray, optional
        Frequencies [rad/s] (default 1e-2 up to 0.95 of the Nyquist frequency, log-spaced).

    Returns
    -------
    matplotlib.figure.Figure
        Agg canvas attached.
    """
    from matplotlib.backends.backend_agg import FigureCanvasAgg
    from matplotlib.figure import Figure

    w = np.logspace(-2, math.log10(0.95 * math.pi / scenario.T), 3000) if omega is None else np.asarray(omega, dtype=float)
    fig = Figure(figsize=(11.0, 7.5), layout="constrained")
    FigureCanvasAgg(fig)
    grid = fig.add_gridspec(2, 2)
    ax_mag, ax_ph, ax_ny = fig.add_subplot(grid[0, 0]), fig.add_subplot(grid[1, 0]), fig.add_subplot(grid[:, 1])
    fig.suptitle(f"TDE-LQR outer loop L(z) = K (zI - Phi)^-1 G at the plant input, z = exp(j w T), "
                 f"{scenario.name} (true plant)")
    for axis, (name, color, ls) in enumerate((("x", "C0", "-"), ("y", "C3", "--"))):
        sys = loop_transfer(scenario, axis)
        L = frequency_response(sys, w)
        m = loop_margins(scenario, axis)
        lab = (f"{name}: PM {m.phase_margin_deg:.1f} deg at {m.crossover_rad_s:.2f} rad/s, "
               f"GM {'inf' if math.isinf(m.gain_margin) else f'{m.gain_margin:.2f}'}, "
               f"delay margin {1000 * m.delay_margin_s:.0f} ms")
        ax_mag.semilogx(w, 20 * np.log10(np.abs(L)), color=color, linestyle=ls, label=lab)
        ax_ph.semilogx(w, np.degrees(np.unwrap(np.angle(L))), color=color, linestyle=ls)
        ax_ny.plot(L.real, L.imag, color=color, linestyle=ls, label=f"{name}")
        ax_ny.plot(L.real, -L.imag, color=color, linestyle="-.", linewidth=0.6)
    ax_mag.axhline(0.0, color="0.4", linewidth=0.7)
    ax_mag.set_ylabel("|L| [dB]")
    ax_mag.legend(loc="lower left", fontsize="small")
    ax_ph.axhline(-180.0, color="0.4", linewidth=0.7)
    ax_ph.set_ylabel("phase [deg]")
    ax_ph.set_xlabel(f"omega [rad/s]   (the inner loop's one-sample lag, T = {1000 * scenario.T:g} ms, is in the model)")
    ax_ny.plot([-1.0], [0.0], marker="+", color="k", markersize=12)
    ax_ny.set_xlim(-3.0, 2.0)
    ax_ny.set_ylim(-3.0, 3.0)
    ax_ny.set_aspect("equal")
    ax_ny.set_title("Nyquist (zoom on -1; dash-dot: negative frequencies)", fontsize="medium")
    ax_ny.set_xlabel("Re L")
    ax_ny.set_ylabel("Im L")
    ax_ny.legend(loc="upper right", fontsize="small")
    for a in (ax_mag, ax_ph, ax_ny):
        a.grid(True, alpha=0.3, which="both")
    return fig
