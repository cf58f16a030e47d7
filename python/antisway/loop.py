"""The TDE-LQR outer loop in frequency: Bode and Nyquist through python-control.

TDE makes each trolley axis a double integrator in its commanded acceleration (``qdd_a ~= v``,
docs/controllers.md), so the outer loop of one axis is the linearised swing model
``zdot = A z + B a`` (:func:`antisway.pendulum_axis_model`) under ``a = -K z``. Broken at the
plant input, its loop transfer function is ``L(s) = K (sI - A)^-1 B``: the Nyquist criterion on
``L`` is the closed loop's stability, and its margins say how much gain and phase the loop can
lose. The TDE acts on the previous sample, a delay of about one period ``T``: the figure also
draws ``L(s) exp(-sT)``, and the delay margin says how many periods of delay the loop tolerates.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import TYPE_CHECKING, Any, Optional

import numpy as np

from antisway._core import TdeLqr, pendulum_axis_model
from antisway.scenario import Scenario

if TYPE_CHECKING:  # pragma: no cover - third-party types only
    from matplotlib.figure import Figure

__all__ = ["LoopMargins", "loop_margins", "loop_transfer", "plot_loop"]


def _control() -> Any:
    try:
        import control
    except ImportError:
        raise ImportError("the Bode and Nyquist figures need python-control (pip install control)") from None
    return control


def loop_transfer(scenario: Scenario, axis: int = 0, plant: str = "true") -> Any:
    """``L(s) = K (sI - A)^-1 B`` of one axis as a python-control state-space system.

    Parameters
    ----------
    scenario : Scenario
        Supplies the TDE-LQR gains (designed on its nominal plant) and the plant.
    axis : {0, 1}, optional
        0 = x (d_1, d_3), 1 = y (d_2, d_4).
    plant : {'true', 'nominal'}, optional
        Which crane the loop is closed around (default the true plant of the scenario).

    Returns
    -------
    control.StateSpace
        The loop broken at the plant input, SISO.

    Raises
    ------
    ImportError
        Without python-control.
    """
    control = _control()
    if axis not in (0, 1) or plant not in ("true", "nominal"):
        raise ValueError(f"axis must be 0 or 1 and plant 'true' or 'nominal', got {axis!r}, {plant!r}")
    K = np.asarray(TdeLqr(scenario.controller_config("tde_lqr")).gain)[axis]
    p = scenario.plant if plant == "true" else scenario.nominal
    if axis == 1:
        p = p.replace(d_1=p.d_2, d_3=p.d_4)
    A, B = pendulum_axis_model(p)
    return control.ss(A, np.asarray(B).reshape(6, 1), K.reshape(1, 6), 0.0)


@dataclass(frozen=True)
class LoopMargins:
    """Stability margins of one axis's outer loop.

    Attributes
    ----------
    gain_margin : float
        Factor by which the loop gain may grow (inf when the phase never crosses -180 deg).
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
    """Gain, phase and delay margins of :func:`loop_transfer`.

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
        From ``control.stability_margins``.
    """
    control = _control()
    gm, pm, _, _, wpc, _ = control.stability_margins(loop_transfer(scenario, axis, plant), returnall=False)
    wc = float(wpc)
    gm = float(gm) if gm is not None and np.isfinite(gm) else math.inf
    return LoopMargins(gm, float(pm), wc, math.radians(float(pm)) / wc if wc > 0 else math.inf)


def plot_loop(scenario: Scenario, omega: Optional[np.ndarray] = None) -> "Figure":
    """Bode (magnitude, phase) and Nyquist of the TDE-LQR loop, both axes, with margins.

    Parameters
    ----------
    scenario : Scenario
        As for :func:`loop_transfer` (the true plant).
    omega : numpy.ndarray, optional
        Frequencies [rad/s] (default 1e-2 .. 1e3, log-spaced).

    Returns
    -------
    matplotlib.figure.Figure
        Agg canvas attached.
    """
    from matplotlib.backends.backend_agg import FigureCanvasAgg
    from matplotlib.figure import Figure

    w = np.logspace(-2, 3, 3000) if omega is None else np.asarray(omega, dtype=float)
    fig = Figure(figsize=(11.0, 7.5), layout="constrained")
    FigureCanvasAgg(fig)
    grid = fig.add_gridspec(2, 2)
    ax_mag, ax_ph, ax_ny = fig.add_subplot(grid[0, 0]), fig.add_subplot(grid[1, 0]), fig.add_subplot(grid[:, 1])
    fig.suptitle(f"TDE-LQR outer loop L(s) = K (sI - A)^-1 B at the plant input, {scenario.name} (true plant)")
    for axis, (name, color, ls) in enumerate((("x", "C0", "-"), ("y", "C3", "--"))):
        sys = loop_transfer(scenario, axis)
        resp = sys(1j * w)
        L = np.asarray(resp).reshape(-1)
        Ld = L * np.exp(-1j * w * scenario.T)
        m = loop_margins(scenario, axis)
        lab = (f"{name}: PM {m.phase_margin_deg:.1f} deg at {m.crossover_rad_s:.2f} rad/s, "
               f"GM {'inf' if math.isinf(m.gain_margin) else f'{m.gain_margin:.2f}'}, "
               f"delay margin {1000 * m.delay_margin_s:.0f} ms")
        ax_mag.semilogx(w, 20 * np.log10(np.abs(L)), color=color, linestyle=ls, label=lab)
        ax_ph.semilogx(w, np.degrees(np.unwrap(np.angle(L))), color=color, linestyle=ls)
        ax_ph.semilogx(w, np.degrees(np.unwrap(np.angle(Ld))), color=color, linestyle=":", linewidth=0.9)
        ax_ny.plot(L.real, L.imag, color=color, linestyle=ls, label=f"{name}")
        ax_ny.plot(L.real, -L.imag, color=color, linestyle="-.", linewidth=0.6)
        ax_ny.plot(Ld.real, Ld.imag, color=color, linestyle=":", linewidth=0.9)
    ax_mag.axhline(0.0, color="0.4", linewidth=0.7)
    ax_mag.set_ylabel("|L| [dB]")
    ax_mag.legend(loc="lower left", fontsize="small")
    ax_ph.axhline(-180.0, color="0.4", linewidth=0.7)
    ax_ph.set_ylabel("phase [deg]")
    ax_ph.set_xlabel(f"omega [rad/s]   (dotted: with the TDE's one-period delay T = {1000 * scenario.T:g} ms)")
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
