"""The files of a Monte-Carlo campaign: ``summary.md``, box plots, and :func:`write_campaign`.

The renderers take a finished :class:`~antisway.experiments.campaign.CampaignResult`; they run
nothing.
"""

from __future__ import annotations

import math
import os
from typing import TYPE_CHECKING, Any, Dict, List, Optional, Sequence, Tuple

import numpy as np

from antisway._markdown import md_code, md_text
from antisway.experiments.campaign import SUMMARY_METRICS, CampaignResult
from antisway.io import PathLike, atomic_write_text, write_json
from antisway.metrics import RESIDUAL_WINDOW_S
from antisway.plotting import save_figure

if TYPE_CHECKING:  # pragma: no cover - third-party types only
    from matplotlib.axes import Axes
    from matplotlib.figure import Figure

__all__ = ["BOX_METRICS", "LABELS", "plot_boxplots", "summary_markdown", "write_campaign"]

#: Metrics drawn as box plots (one PNG each, and all of them in ``boxplots.png``).
BOX_METRICS: Tuple[str, ...] = (
    "transport_error_m", "final_error_m", "settled_payload_rad", "residual_payload_rad", "payload_ITAE",
    "peak_force_y_N", "chattering_y_N_per_s",
)
#: Axis and table labels of the summary metrics.
LABELS: Dict[str, str] = {
    "transport_error_m": "max |e_a| during transport [m]", "final_error_m": f"max |e_a| over the last {RESIDUAL_WINDOW_S:g} s [m]",
    "settled_hook_rad": "hook swing after arrival + 10 s [rad]",
    "settled_payload_rad": "payload swing after arrival + 10 s [rad]",
    "residual_payload_rad": f"payload swing over the last {RESIDUAL_WINDOW_S:g} s [rad]", "max_payload_rad": "max payload swing [rad]",
    "trolley_ITAE": "ITAE trolley", "hook_ITAE": "ITAE hook", "payload_ITAE": "ITAE payload",
    "peak_force_x_N": "peak |F_x| [N]", "peak_force_y_N": "peak |F_y| [N]",
    "chattering_x_N_per_s": "chattering x [N/s]", "chattering_y_N_per_s": "chattering y [N/s]",
}


def _fmt(v: Optional[float]) -> str:
    if v is None or not math.isfinite(v):
        return "n/a"
    return f"{v:.3g}"


def summary_markdown(result: CampaignResult, command: str = "") -> str:
    """The ``summary.md`` text of a campaign.

    Parameters
    ----------
    result : CampaignResult
        The campaign.
    command : str, optional
        The command line that produced it.

    Returns
    -------
    str
        Markdown.
    """
    s = result.summary
    L = _campaign_setting(result, command)
    L += _failures_table(s)
    L += _percentiles_table(s)
    L += _paired_table(s)
    L += _by_parameter_table(s)
    L.append("Files: `runs.csv` (every run), `summary.json`, `boxplot_*.png`, `boxplots.png`, `campaign.toml` "
             "(the configuration, to rerun).")
    L.append("")
    return "\n".join(L)


def _campaign_setting(result: CampaignResult, command: str) -> List[str]:
    """The title, the command, the draws, the distributions and the targets of the failure counts."""
    s, cfg = result.summary, result.config
    L = [f"# Campaign {md_text(cfg.name)}", ""]
    if command:
        L += [f"Reproduce: {md_code(command)}", ""]
    gains = f" with the gains of {md_code(cfg.gains_spec)}" if cfg.gains_spec else ""
    L.append(f"{cfg.n} scenarios drawn from {md_code(cfg.base_spec)}{gains} ({cfg.base.duration:g} s each, seed {cfg.seed}) x "
             f"{len(cfg.controllers)} controllers = {cfg.n * len(cfg.controllers)} runs in "
             f"{result.wall_time_s:.1f} s on {result.executor}. Controllers keep "
             f"{'the base nominal parameters' if cfg.nominal == 'base' else 'the drawn plant as nominal'}.")
    L.append("")
    L.append("| parameter | distribution |")
    L.append("|---|---|")
    for k, d in s["distributions"].items():
        L.append(f"| {k} | {d} |")
    L.append("")
    t = cfg.targets
    checks = ["completed without divergence or controller fault",
              f"transport error < {t['transport_error_m']:g} m" if t.get("transport_error_m") is not None else None,
              f"final error (last {RESIDUAL_WINDOW_S:g} s) < {t['final_error_m']:g} m" if t.get("final_error_m") is not None else None,
              (f"hook and payload swing < {t['settled_swing_rad']:g} rad from arrival + {t['settle_delay_s']:g} s"
               if t.get("settled_swing_rad") is not None else None)]
    L.append("Targets of the failure counts: " + "; ".join(c for c in checks if c) + ".")
    L.append("")
    return L


def _failures_table(s: Dict[str, Any]) -> List[str]:
    L = ["## Failures", "", "| controller | runs | diverged | faulty | transport | final | settled | any |",
         "|---|---|---|---|---|---|---|---|"]
    for c, d in s["controllers"].items():
        f = d["failures"]
        L.append(f"| {c} | {d['runs']} | {f['diverged']} | {f['faulty']} | "
                 + " | ".join("-" if f[k] is None else str(f[k]) for k in ("transport", "final", "settled"))
                 + f" | {f['any']} |")
    L.append("")
    return L


def _percentiles_table(s: Dict[str, Any]) -> List[str]:
    L = ["## Percentiles over the completed runs (p5 / p50 / p95, max)", ""]
    names = list(s["controllers"])
    L.append("| metric | " + " | ".join(names) + " |")
    L.append("|---|" + "---|" * len(names))
    for m in SUMMARY_METRICS:
        cells = []
        for c in names:
            p = s["controllers"][c]["percentiles"][m]
            cells.append(f"{_fmt(p['p5'])} / {_fmt(p['p50'])} / {_fmt(p['p95'])}, {_fmt(p['max'])}")
        L.append(f"| {LABELS.get(m, m)} | " + " | ".join(cells) + " |")
    L.append("")
    return L


def _paired_table(s: Dict[str, Any]) -> List[str]:
    """Each controller against ASMC-TDE (empty without the pairs)."""
    if not s["paired"]:
        return []
    L = ["## Paired with ASMC-TDE (same scenario, both completed)", ""]
    L.append("| controller | scenarios | residual payload <= 0.5 x | peak F <= 1.5 x (both axes) | chattering <= "
             "(both axes) | all three | smaller payload ITAE | residual payload ratio p5 / p50 / p95 |")
    L.append("|---|---|---|---|---|---|---|---|")
    for c, p in s["paired"].items():
        r = p["residual_payload_ratio"]
        L.append(f"| {c} | {p['scenarios']} | {p['residual_payload_half']} | {p['peak_force_1_5x']} | "
                 f"{p['chattering_no_higher']} | {p['all_three']} | {p['smaller_payload_ITAE']} | "
                 f"{_fmt(r['p5'])} / {_fmt(r['p50'])} / {_fmt(r['p95'])} |")
    L.append("")
    return L


def _by_parameter_table(s: Dict[str, Any]) -> List[str]:
    """The failures per quartile of each drawn parameter (empty when nothing was drawn)."""
    if not s.get("by_parameter"):
        return []
    names = list(s["controllers"])
    L = ["## Failures by drawn parameter (quartiles of its value; failed / runs, diverged in brackets)", "",
         "| parameter | controller | Q1 | Q2 | Q3 | Q4 |", "|---|---|---|---|---|---|"]
    for k, e in s["by_parameter"].items():
        ed = e["edges"]
        rng = [f"{ed[j]:.3g}-{ed[j + 1]:.3g}" for j in range(4)]
        L.append(f"| {k} | (range) | " + " | ".join(rng) + " |")
        for c in names:
            d = e[c]
            L.append(f"| {k} | {c} | " + " | ".join(
                f"{d['failed'][j]}/{d['runs'][j]}" + (f" ({d['diverged'][j]})" if d["diverged"][j] else "")
                for j in range(4)) + " |")
    L.append("")
    return L


def plot_boxplots(result: CampaignResult, metrics: Sequence[str] = BOX_METRICS) -> Dict[str, "Figure"]:
    """Box plots of the completed runs per controller, one figure per metric and one of all.

    Parameters
    ----------
    result : CampaignResult
        The campaign.
    metrics : sequence of str, optional
        Columns of the table.

    Returns
    -------
    dict
        ``metric -> Figure`` and ``"boxplots" -> Figure`` (all metrics).
    """
    from matplotlib.backends.backend_agg import FigureCanvasAgg  # lazily: matplotlib is heavy
    from matplotlib.figure import Figure

    table = result.table
    names = list(result.config.controllers)
    data = {m: [table[(table["controller"] == c) & table["completed"].astype(bool)][m].to_numpy(dtype=float)
                for c in names] for m in metrics}

    def draw(ax: "Axes", m: str) -> None:
        vals = [v[np.isfinite(v)] for v in data[m]]
        ax.boxplot(vals, whis=(5, 95), showfliers=True, flierprops={"markersize": 2, "alpha": 0.4})
        ax.set_xticks(range(1, len(names) + 1), names)
        ax.set_title(LABELS.get(m, m), fontsize="small")
        pos = np.concatenate([v[v > 0] for v in vals if v.size]) if any(v.size for v in vals) else np.array([])
        if pos.size and pos.max() / max(pos.min(), 1e-300) > 100:
            ax.set_yscale("log")
        lim = {"transport_error_m": result.config.targets.get("transport_error_m"),
               "final_error_m": result.config.targets.get("final_error_m"),
               "settled_payload_rad": result.config.targets.get("settled_swing_rad")}.get(m)
        if lim:
            ax.axhline(lim, color="C3", linewidth=0.8, linestyle="--")
        ax.grid(True, alpha=0.3)

    figs: Dict[str, "Figure"] = {}
    for m in metrics:
        fig = Figure(figsize=(5.0, 3.6), layout="constrained")
        FigureCanvasAgg(fig)
        draw(fig.add_subplot(1, 1, 1), m)
        fig.suptitle(f"{result.config.name}: {result.config.n} scenarios (whiskers p5-p95)", fontsize="small")
        figs[m] = fig
    cols = 4 if len(metrics) > 4 else len(metrics)
    rows = int(math.ceil(len(metrics) / cols))
    fig = Figure(figsize=(3.3 * cols, 2.9 * rows), layout="constrained")
    FigureCanvasAgg(fig)
    for k, m in enumerate(metrics):
        draw(fig.add_subplot(rows, cols, k + 1), m)
    fig.suptitle(f"Campaign {result.config.name}: {result.config.n} scenarios from {result.config.base_spec}, "
                 "completed runs (whiskers p5-p95, dashed: target)", fontsize="medium")
    figs["boxplots"] = fig
    return figs


def write_campaign(result: CampaignResult, out: PathLike, command: str = "", figures: bool = True) -> List[str]:
    """Write a campaign's files into a folder (atomically, file by file).

    Parameters
    ----------
    result : CampaignResult
        The campaign.
    out : str or os.PathLike
        The folder (created).
    command : str, optional
        The command line, for ``summary.md``.
    figures : bool, optional
        Also write the box plots.

    Returns
    -------
    list of str
        The file names written.
    """
    d = os.fspath(out)
    os.makedirs(d, exist_ok=True)
    names = ["runs.csv", "summary.json", "summary.md", "campaign.toml"]
    atomic_write_text(os.path.join(d, "runs.csv"), result.table.to_csv(index=False))
    write_json(os.path.join(d, "summary.json"), result.summary)
    atomic_write_text(os.path.join(d, "summary.md"), summary_markdown(result, command))
    atomic_write_text(os.path.join(d, "campaign.toml"), result.config.to_toml())
    if figures:
        for m, fig in plot_boxplots(result).items():
            fn = "boxplots.png" if m == "boxplots" else f"boxplot_{m}.png"
            save_figure(fig, os.path.join(d, fn), dpi=90)
            names.append(fn)
    return names
