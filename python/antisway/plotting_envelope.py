"""The payload's path around the envelope's zones (docs/operator.md, "The envelope in a scenario").

:func:`plot_envelope_path` draws, for runs of a scenario with an envelope, the view from above
(the travel limits, each zone's footprint with its margin, the payload's path) and the view
from the side along x (each zone up to its top, the payload's height), where a lift over a zone
shows.
"""

from __future__ import annotations

from typing import TYPE_CHECKING, Any, Mapping, Optional

import numpy as np

from antisway.kinematics import crane_points
from antisway.plotting import _style

if TYPE_CHECKING:
    from matplotlib.figure import Figure

__all__ = ["plot_envelope_path"]


def _payload(run: Any, l2: float) -> np.ndarray:
    return crane_points(run.q, np.asarray(run.rope_length, dtype=float)[:, None], l2)[2]


def _draw_top(ax: Any, envelope: Any) -> None:
    from matplotlib.patches import Rectangle

    x, y = envelope.x, envelope.y
    if all(np.isfinite([x[0], x[1], y[0], y[1]])) and max(abs(v) for v in (*x, *y)) < 1e3:
        ax.add_patch(Rectangle((x[0], y[0]), x[1] - x[0], y[1] - y[0], fill=False, edgecolor="k",
                               linestyle="--", linewidth=0.8, label="travel limits"))
    m = float(envelope.margin)
    for k, z in enumerate(envelope.zones):
        ax.add_patch(Rectangle((z.x[0], z.y[0]), z.x[1] - z.x[0], z.y[1] - z.y[0], color="C3", alpha=0.35,
                               label="zone" if k == 0 else None))
        ax.add_patch(Rectangle((z.x[0] - m, z.y[0] - m), z.x[1] - z.x[0] + 2 * m, z.y[1] - z.y[0] + 2 * m,
                               fill=False, edgecolor="C3", linestyle=":", label="margin" if k == 0 else None))


def _draw_side(ax: Any, envelope: Any, bottom: float) -> None:
    from matplotlib.patches import Rectangle

    for k, z in enumerate(envelope.zones):
        ax.add_patch(Rectangle((z.x[0], bottom), z.x[1] - z.x[0], z.z_top - bottom, color="C3", alpha=0.35,
                               label="zone (any y)" if k == 0 else None))
        ax.plot([z.x[0], z.x[1]], [z.z_top + envelope.margin] * 2, color="C3", linestyle=":",
                label="margin" if k == 0 else None)


def plot_envelope_path(results: Mapping[str, Any], envelope: Optional[Any] = None) -> "Figure":
    """The payload's path from above and from the side, with the envelope's zones.

    Parameters
    ----------
    results : mapping of str to SimulationResult
        Runs of one scenario, by controller name.
    envelope : EnvelopeConfig, optional
        The envelope drawn (default: the first run's ``scenario.simulation.envelope``).

    Returns
    -------
    matplotlib.figure.Figure
        Two axes: x-y (equal scale) and x-z.
    """
    from matplotlib.backends.backend_agg import FigureCanvasAgg
    from matplotlib.figure import Figure

    if not results:
        raise ValueError("plot_envelope_path: no runs given")
    first = next(iter(results.values()))
    sim = first.scenario.simulation_config()
    env = sim.envelope if envelope is None else envelope
    l2 = float(sim.plant.l2)
    fig = Figure(figsize=(11.0, 5.2), layout="constrained")
    FigureCanvasAgg(fig)
    top, side = fig.subplots(1, 2)
    fig.suptitle("Payload path around the envelope's zones")
    paths = {name: _payload(r, l2) for name, r in results.items()}
    bottom = min(float(np.min(p[:, 2])) for p in paths.values()) - 0.5
    _draw_top(top, env)
    _draw_side(side, env, bottom)
    for k, (name, p) in enumerate(paths.items()):
        st = _style(name, k)
        top.plot(p[:, 0], p[:, 1], **st)
        st["label"] = None
        side.plot(p[:, 0], p[:, 2], **st)
    x, y = env.x, env.y
    if max(abs(v) for v in (*x, *y)) < 1e3:  # a zone may reach far beyond the travel limits
        top.set_xlim(x[0] - 1.0, x[1] + 1.0)
        top.set_ylim(y[0] - 1.0, y[1] + 1.0)
    top.set(xlabel="x [m]", ylabel="y [m]", title="from above")
    side.set(xlabel="x [m]", ylabel="z [m] (rail at 0)", title="from the side")
    top.set_aspect("equal", adjustable="box")
    for a in (top, side):
        a.grid(True, alpha=0.3)
        a.legend(loc="best", fontsize="small")
    return fig
