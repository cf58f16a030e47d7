"""The paper's figures (Fig. 3-11) from simulation results, headless.

Figures are built as ``matplotlib.figure.Figure`` objects on an Agg canvas: nothing needs a
display, importing :mod:`antisway` does not import matplotlib, and the global pyplot backend
and figure registry are left alone (so many figures can be made without leaking).

========================  =========================================  ===================
name                      content                                    paper
========================  =========================================  ===================
``positions``             x, y with references; errors e_x, e_y       Fig. 3 / Fig. 8
``hook``                  hook angles th1, th2                        Fig. 4 / Fig. 9
``payload``               payload angles th3, th4                     Fig. 5 / Fig. 10
``force``                 forces Fx, Fy                               Fig. 6 / Fig. 11
``disturbance``           the disturbance D(t) (Scenario 2: noise)    Fig. 7
``swing``                 hook and payload swing envelope, log scale  (none: docs/beyond.md)
``path``                  payload path seen from above, and its      (none)
                          offset from the trolley
``spectrum``              amplitude spectra of Fx, Fy (chattering)   (none)
``hoist``                 rope length and its reference, payload     (none: docs/hoisting.md)
                          swing, payload distance from its goal
                          (3D); a run with a hoist
========================  =========================================  ===================
"""

from __future__ import annotations

from typing import TYPE_CHECKING, Any, Dict, Mapping, Optional, Protocol, Sequence, Tuple

import numpy as np

from antisway.io import PathLike, atomic_writer
from antisway.kinematics import crane_points
from antisway.scenario import Scenario

if TYPE_CHECKING:  # pragma: no cover - third-party types only
    from matplotlib.figure import Figure

__all__ = ["FIGURES", "PAPER_FIGURES", "Run", "force_spectrum", "label_of", "plot_results", "save_figure"]


class Run(Protocol):
    """What a figure reads from a run: the signals of a :class:`~antisway.result.SimulationResult`.

    The figures depend on this shape, not on the result class, so that the result can offer
    :meth:`~antisway.result.SimulationResult.plot` without an import cycle.

    Attributes
    ----------
    scenario : Scenario
        The scenario that was run.
    time : numpy.ndarray, shape (n,)
        Sample times [s].
    q : numpy.ndarray, shape (n, 6)
        Coordinates.
    reference, tracking_error, force : numpy.ndarray, shape (n, 2)
        Reference position, ``q_a - q_r`` and the applied force.
    disturbance : numpy.ndarray, shape (n, 6)
        ``D(t_k)``.
    """

    @property
    def scenario(self) -> Scenario:
        """The scenario that was run."""
    @property
    def time(self) -> np.ndarray:
        """Sample times [s], shape (n,)."""
    @property
    def q(self) -> np.ndarray:
        """Coordinates, shape (n, 6)."""
    @property
    def reference(self) -> np.ndarray:
        """Reference trolley position [m], shape (n, 2)."""
    @property
    def tracking_error(self) -> np.ndarray:
        """``q_a - q_r`` [m], shape (n, 2)."""
    @property
    def force(self) -> np.ndarray:
        """Applied force [N], shape (n, 2)."""
    @property
    def disturbance(self) -> np.ndarray:
        """``D(t_k)``, shape (n, 6)."""


#: Figure names in the order of the paper.
FIGURES = ("positions", "hook", "payload", "force", "disturbance", "swing", "path", "spectrum", "hoist")
#: Paper figure numbers per scenario preset.
PAPER_FIGURES: Dict[str, Dict[str, int]] = {
    "scenario1": {"positions": 3, "hook": 4, "payload": 5, "force": 6},
    "scenario2": {"disturbance": 7, "positions": 8, "hook": 9, "payload": 10, "force": 11},
}
_STYLE = {"asmc_tde": ("C0", "-"), "smc_sac_model": ("C3", "--"), "smc_sac_plain": ("C2", ":"),
          "smc_sac": ("C1", "--"), "tde_lqr": ("C4", "-"), "zv_pd": ("C5", "-."), "zvd_pd": ("C6", "-."),
          "ei_pd": ("C7", "-."), "zv_asmc_tde": ("C8", "--"), "zvd_asmc_tde": ("C9", "--"),
          "ei_asmc_tde": ("C1", "-."), "pd": ("0.5", "-.")}
_LABEL = {"asmc_tde": "ASMC-TDE", "smc_sac_model": "SMC-SAC (model f_a)", "smc_sac_plain": "SMC-SAC (f_a = 0)",
          "smc_sac": "SMC-SAC", "tde_lqr": "TDE-LQR (this project)", "zv_pd": "ZV shaper + PID",
          "zvd_pd": "ZVD shaper + PID", "ei_pd": "EI shaper + PID", "zv_asmc_tde": "ZV shaper + ASMC-TDE",
          "zvd_asmc_tde": "ZVD shaper + ASMC-TDE", "ei_asmc_tde": "EI shaper + ASMC-TDE",
          "pd": "PID, unshaped"}


def label_of(name: str) -> str:
    """The label a controller name is drawn with ("TDE-LQR (this project)", ...).

    Parameters
    ----------
    name : str
        A controller name (any other string is its own label).

    Returns
    -------
    str
        The label.
    """
    return _LABEL.get(name, name)


def _new_figure(nrows: int, ncols: int, title: str, height: float) -> "Figure":
    from matplotlib.backends.backend_agg import FigureCanvasAgg
    from matplotlib.figure import Figure

    fig = Figure(figsize=(11.0, height), layout="constrained")
    FigureCanvasAgg(fig)
    fig.subplots(nrows, ncols, sharex=True, squeeze=False)
    fig.suptitle(title)
    return fig


def _style(name: str, k: int) -> Dict[str, Any]:
    color, ls = _STYLE.get(name, (f"C{(k + 5) % 10}", "-"))
    # The swing-damping controller is drawn on top and a little heavier: its curves settle
    # to nearly zero and would otherwise vanish under the others.
    top = name == "tde_lqr"
    return {"color": color, "linestyle": ls, "linewidth": 1.3 if top else 0.9, "zorder": 3 if top else 2,
            "label": _LABEL.get(name, name)}


def _title(kind: str, text: str, scenario: str) -> str:
    fig = PAPER_FIGURES.get(scenario, {}).get(kind)
    ref = f" (cf. paper Fig. {fig})" if fig else ""
    return f"{text}, {scenario}{ref}"


def plot_results(results: Mapping[str, Run], which: Optional[Sequence[str]] = None) -> Dict[str, "Figure"]:
    """Overlay the runs of several controllers in the paper's figures.

    Parameters
    ----------
    results : mapping of str to SimulationResult
        Runs by controller name, all of the same scenario.
    which : sequence of str, optional
        Figure names (see ``FIGURES``); default: positions, hook, payload, force, and
        disturbance when the scenario's disturbance is white noise, hoist when the run has a
        hoist (``swing``, ``path`` and ``spectrum`` on request).

    Returns
    -------
    dict
        Name to ``matplotlib.figure.Figure`` (Agg canvas attached; save with
        :func:`save_figure` or ``fig.savefig``).
    """
    if not results:
        raise ValueError("nothing to plot: no results")
    first = next(iter(results.values()))
    sc = first.scenario.name
    if which is None:
        which = [f for f in FIGURES
                 if f not in ("disturbance", "swing", "path", "spectrum", "hoist") or
                 (f == "disturbance" and first.scenario.disturbance.kind == "white_noise") or
                 (f == "hoist" and bool(getattr(first, "hoisting", False)))]
    unknown = [w for w in which if w not in FIGURES]
    if unknown:
        raise ValueError(f"unknown figure {unknown[0]!r} (known: {', '.join(FIGURES)})")
    figs: Dict[str, "Figure"] = {}
    for w in which:
        figs[w] = _BUILDERS[w](results, sc)
    return figs


def _positions(results: Mapping[str, Run], sc: str) -> "Figure":
    fig = _new_figure(2, 2, _title("positions", "Trolley position and tracking error", sc), 7.0)
    ax = fig.axes
    first = next(iter(results.values()))
    for j, c in enumerate(("x", "y")):
        ax[j].plot(first.time, first.reference[:, j], color="k", linewidth=0.8, label=f"{c}_r (reference)")
    for k, (name, r) in enumerate(results.items()):
        st = _style(name, k)
        for j in range(2):
            ax[j].plot(r.time, r.q[:, j], **st)
            ax[2 + j].plot(r.time, 100.0 * r.tracking_error[:, j], **st)
    for j, c in enumerate(("x", "y")):
        ax[j].set_ylabel(f"{c} [m]")
        ax[2 + j].set_ylabel(f"e_{c} = {c} - {c}_r [cm]")
        ax[2 + j].set_xlabel("t [s]")
        ax[j].legend(loc="lower right", fontsize="small")
    _mark_moves(ax, first.scenario)
    for a in ax:
        a.grid(True, alpha=0.3)
    return fig


def _mark_moves(axes: Sequence[Any], scenario: Scenario, labelled: int = 2) -> None:
    """A new goal given after the start is marked on every axis, and named on the first `labelled`."""
    for m in scenario.moves:
        if m.at <= 0.0:
            continue
        for j, a in enumerate(axes):
            a.axvline(m.at, color="0.4", linestyle=":", linewidth=1.0)
            if j < labelled:
                a.annotate(f"goal ({m.goal[0]:g}, {m.goal[1]:g}) m\nat {m.at:g} s", xy=(m.at, 1.0),
                           xycoords=("data", "axes fraction"), xytext=(3, -3), textcoords="offset points",
                           va="top", fontsize="small", color="0.3")


def _angles(results: Mapping[str, Run], sc: str, cols: Sequence[int], kind: str, what: str) -> "Figure":
    fig = _new_figure(len(cols), 1, _title(kind, what, sc), 6.0)
    ax = fig.axes
    for k, (name, r) in enumerate(results.items()):
        st = _style(name, k)
        for i, c in enumerate(cols):
            ax[i].plot(r.time, r.q[:, c], **st)
    for i, c in enumerate(cols):
        ax[i].set_ylabel(f"th{c - 1} [rad]")
        ax[i].axhline(0.052, color="0.5", linewidth=0.6, linestyle="-.")
        ax[i].axhline(-0.052, color="0.5", linewidth=0.6, linestyle="-.")
        ax[i].grid(True, alpha=0.3)
    ax[0].legend(loc="upper right", fontsize="small")
    ax[-1].set_xlabel("t [s]   (dash-dot: the 0.052 rad bound of the text)")
    _mark_moves(ax, next(iter(results.values())).scenario, labelled=1)
    return fig


def _hook(results: Mapping[str, Run], sc: str) -> "Figure":
    return _angles(results, sc, (2, 3), "hook", "Hook swing angles")


def _payload(results: Mapping[str, Run], sc: str) -> "Figure":
    return _angles(results, sc, (4, 5), "payload", "Payload swing angles")


def _force(results: Mapping[str, Run], sc: str) -> "Figure":
    # One row per controller with its own scale: the baselines' forces can be two orders of
    # magnitude larger than ASMC-TDE's and would hide it in a shared axis.
    n = len(results)
    fig = _new_figure(n, 2, _title("force", "Force on the trolley", sc), 2.2 + 2.0 * n)
    ax = fig.axes
    for k, (name, r) in enumerate(results.items()):
        st = _style(name, k)
        st["linestyle"] = "-"
        st["linewidth"] = 0.6
        for j, c in enumerate(("x", "y")):
            a = ax[2 * k + j]
            a.plot(r.time, r.force[:, j], **st)
            a.set_ylabel(f"F_{c} [N]")
            a.set_title(st["label"], fontsize="small", loc="left")
            a.grid(True, alpha=0.3)
    ax[-2].set_xlabel("t [s]")
    ax[-1].set_xlabel("t [s]")
    _mark_moves(ax, next(iter(results.values())).scenario, labelled=2)
    return fig


def _disturbance(results: Mapping[str, Run], sc: str) -> "Figure":
    r = next(iter(results.values()))  # D(t) does not depend on the controller
    fig = _new_figure(2, 1, _title("disturbance", f"Disturbance acting on the system ({r.scenario.disturbance.kind})", sc), 6.0)
    ax = fig.axes
    for j, lab in enumerate(("D1 (x)", "D2 (y)")):
        ax[0].plot(r.time, r.disturbance[:, j], linewidth=0.5, label=lab, color=f"C{j}")
    for j, lab in enumerate(("D3 (th1)", "D4 (th2)", "D5 (th3)", "D6 (th4)")):
        ax[1].plot(r.time, r.disturbance[:, 2 + j], linewidth=0.5, label=lab, color=f"C{j + 2}", alpha=0.8)
    ax[0].set_ylabel("force [N]")
    ax[1].set_ylabel("torque [N m]")
    for a in ax:
        a.grid(True, alpha=0.3)
        a.legend(loc="upper right", fontsize="small", ncol=4)
    ax[-1].set_xlabel("t [s]")
    return fig


def _envelope(t: np.ndarray, x: np.ndarray, window: float) -> Tuple[np.ndarray, np.ndarray]:
    edges = np.arange(t[0], t[-1] + 1e-9, window)  # whole windows only
    idx = np.searchsorted(t, edges)
    centres, peaks = [], []
    for a, b in zip(idx[:-1], idx[1:]):
        if b > a:
            centres.append(0.5 * (t[a] + t[b - 1]))
            peaks.append(float(np.max(x[a:b])))
    return np.array(centres), np.array(peaks)


def _swing(results: Mapping[str, Run], sc: str) -> "Figure":
    # The largest |angle| of each 1.5 s window (half a period of the slow mode), on a log scale: a decaying swing is a falling
    # straight line whose slope is the decay rate (the eigenvalues of docs/beyond.md).
    fig = _new_figure(2, 1, f"Swing envelope (max |angle| per 1.5 s, both axes), {sc}", 5.5)
    ax = fig.axes
    for k, (name, r) in enumerate(results.items()):
        st = _style(name, k)
        for i, cols in enumerate(((2, 3), (4, 5))):
            tc, env = _envelope(r.time, np.max(np.abs(r.q[:, cols]), axis=1), 1.5)
            ax[i].plot(tc, np.maximum(env, 1e-7), **st)
    arrival = next(iter(results.values())).scenario.arrival_time
    for i, what in enumerate(("hook |th1|, |th2|", "payload |th3|, |th4|")):
        ax[i].set_yscale("log")
        ax[i].set_ylabel(f"{what} [rad]")
        ax[i].axhline(0.005, color="0.4", linewidth=0.7, linestyle="--")
        ax[i].axvline(arrival + 10.0, color="0.6", linewidth=0.7, linestyle=":")
        ax[i].grid(True, alpha=0.3, which="both")
    ax[0].legend(loc="lower left", fontsize="small")
    ax[-1].set_xlabel("t [s]   (dashed: 0.005 rad; dotted: 10 s after the reference arrives)")
    _mark_moves(ax, next(iter(results.values())).scenario, labelled=1)
    return fig


def _path(results: Mapping[str, Run], sc: str) -> "Figure":
    # Seen from above: where the payload went (left), and where it hung relative to the
    # trolley (right, cm): the swing at a scale where it is visible.
    from matplotlib.backends.backend_agg import FigureCanvasAgg
    from matplotlib.figure import Figure

    fig = Figure(figsize=(11.0, 5.2), layout="constrained")
    FigureCanvasAgg(fig)
    ax = fig.subplots(1, 2)
    fig.suptitle(f"Payload seen from above, {sc}")
    first = next(iter(results.values()))
    ax[0].plot(first.reference[:, 0], first.reference[:, 1], color="k", linewidth=0.8, label="reference")
    g = first.scenario.goal
    ax[0].plot([g[0]], [g[1]], marker="x", color="k", markersize=9, linestyle="none", label="goal")
    for k, (name, r) in enumerate(results.items()):
        st = _style(name, k)
        tr, _, pl = crane_points(r.q, r.scenario.plant.l1, r.scenario.plant.l2)
        ax[0].plot(pl[:, 0], pl[:, 1], **st)
        st["label"] = None
        ax[1].plot(100.0 * (pl[:, 0] - tr[:, 0]), 100.0 * (pl[:, 1] - tr[:, 1]), **st)
    ax[0].set_xlabel("x [m]")
    ax[0].set_ylabel("y [m]")
    ax[0].set_title("payload path", fontsize="medium")
    ax[0].legend(loc="lower right", fontsize="small")
    ax[1].set_xlabel("payload x - trolley x [cm]")
    ax[1].set_ylabel("payload y - trolley y [cm]")
    ax[1].set_title("payload relative to the trolley", fontsize="medium")
    for a in ax:
        a.set_aspect("equal", adjustable="datalim")
        a.grid(True, alpha=0.3)
    return fig


def force_spectrum(t: np.ndarray, force: np.ndarray) -> Tuple[np.ndarray, np.ndarray]:
    """One-sided amplitude spectrum of each force axis (Hann window, mean removed).

    Parameters
    ----------
    t : numpy.ndarray, shape (n,)
        Sample times on a uniform grid [s].
    force : numpy.ndarray, shape (n, 2)
        The force [N].

    Returns
    -------
    tuple of numpy.ndarray
        Frequencies [Hz], shape (m,), and amplitudes [N], shape (m, 2): a sine of amplitude A
        at a bin frequency reads A.
    """
    f = np.asarray(force, dtype=float)
    n = f.shape[0]
    if n < 4:
        raise ValueError("a spectrum needs at least 4 samples")
    dt = float(t[1] - t[0])
    w = np.hanning(n)
    spec = np.abs(np.fft.rfft((f - f.mean(axis=0)) * w[:, None], axis=0)) * 2.0 / w.sum()
    return np.fft.rfftfreq(n, dt), spec


def _spectrum(results: Mapping[str, Run], sc: str) -> "Figure":
    from matplotlib.backends.backend_agg import FigureCanvasAgg
    from matplotlib.figure import Figure

    fig = Figure(figsize=(11.0, 6.0), layout="constrained")
    FigureCanvasAgg(fig)
    ax = fig.subplots(2, 1, sharex=True)
    fig.suptitle(f"Force spectra (Hann window), {sc}: chattering is the high-frequency floor")
    for k, (name, r) in enumerate(results.items()):
        st = _style(name, k)
        st["linestyle"] = "-"
        st["linewidth"] = 0.7
        freq, amp = force_spectrum(r.time, r.force)
        for j in range(2):
            ax[j].loglog(freq[1:], np.maximum(amp[1:, j], 1e-9), **st)
    for j, c in enumerate(("x", "y")):
        ax[j].set_ylabel(f"|F_{c}| [N]")
        ax[j].grid(True, alpha=0.3, which="both")
    ax[0].legend(loc="lower left", fontsize="small")
    ax[-1].set_xlabel("frequency [Hz]   (the swing modes: 0.4-0.5 Hz and 2-2.5 Hz; Nyquist 1 / 2T)")
    return fig


def _hoist(results: Mapping[str, Run], sc: str) -> "Figure":
    # One move with a hoist: the rope length against its reference, the payload's swing (the
    # larger of |th3|, |th4|) and its distance from where it comes to rest, in 3D.
    fig = _new_figure(3, 1, f"Rope length, payload swing and payload error, {sc}", 8.0)
    ax = fig.axes
    for k, (name, r) in enumerate(results.items()):
        st = _style(name, k)
        ax[0].plot(r.time, r.rope_length, **st)  # type: ignore[attr-defined]
        if k == 0 and getattr(r, "rope_length_reference", None) is not None:
            ax[0].plot(r.time, r.rope_length_reference, color="0.3", linewidth=0.8, linestyle=":",  # type: ignore[attr-defined]
                       label="reference")
        ax[1].plot(r.time, np.max(np.abs(r.q[:, 4:6]), axis=1), **st)
        ax[2].plot(r.time, np.maximum(r.payload_goal_distance(), 1e-6), **st)  # type: ignore[attr-defined]
    ax[0].set_ylabel("rope length l1 [m]")
    ax[1].set_ylabel("payload max(|th3|, |th4|) [rad]")
    ax[2].set_ylabel("payload to goal, 3D [m]")
    ax[2].set_yscale("log")
    for a in ax:
        a.grid(True, alpha=0.3, which="both")
    ax[0].legend(loc="best", fontsize="small")
    ax[-1].set_xlabel("t [s]")
    _mark_moves(ax, next(iter(results.values())).scenario, labelled=1)
    return fig


_BUILDERS = {"positions": _positions, "hook": _hook, "payload": _payload, "force": _force,
             "disturbance": _disturbance, "swing": _swing, "path": _path, "spectrum": _spectrum, "hoist": _hoist}


def save_figure(fig: "Figure", path: PathLike, dpi: int = 110) -> None:
    """Write a figure as PNG atomically (a temporary file in the same folder, then rename).

    Parameters
    ----------
    fig : matplotlib.figure.Figure
        The figure.
    path : str or os.PathLike
        Destination ``.png``.
    dpi : int, optional
        Resolution.
    """
    with atomic_writer(path, suffix=".png", fsync=False) as fh:
        fig.savefig(fh, format="png", dpi=dpi)
