"""Every controller judged on what a crane can measure (docs/sensing.md).

:func:`sensing_sweep` runs a scenario under a sensor chain whose angle noise and angle latency
are swept (one at a time, around the chain's own values), each controller fed by the chosen
estimator, and measures on the *true* plant state: the residual payload swing, the force
chattering, the estimator's error, the faults. :func:`sensing_section` writes the report's
section for a run under a chain, with the targets of the sensing issue when the run is
Scenario 1 on the industrial chain.
"""

from __future__ import annotations

import math
import os
from concurrent.futures import ThreadPoolExecutor
from dataclasses import dataclass, field
from typing import Any, Dict, List, Mapping, Optional, Sequence, Tuple

import numpy as np

from antisway.analysis import run_summary
from antisway.result import SimulationResult
from antisway.scenario import Scenario
from antisway.scenario_file import PathLike, get_scenario
from antisway.sensing import sensing_chain, uses_sensing
from antisway.simulation import simulate

__all__ = ["DEFAULT_LATENCIES_MS", "DEFAULT_NOISE_SCALES", "SensingSweep", "industrial_targets", "plot_sensing",
           "sensing_section", "sensing_sweep"]

#: Multiples of the chain's angle noise (and quantisation step) swept by default.
DEFAULT_NOISE_SCALES: Tuple[float, ...] = (0.0, 0.5, 1.0, 2.0, 4.0)
#: Angle latencies swept by default [ms] (whole control periods of 2 ms).
DEFAULT_LATENCIES_MS: Tuple[float, ...] = (0.0, 10.0, 20.0, 40.0, 80.0)
_ANGLES = slice(2, 6)


@dataclass
class SensingSweep:
    """The rows of a sweep: one :func:`~antisway.analysis.run_summary` row per run.

    Parameters
    ----------
    scenario : str
        The base scenario's name.
    chain : str
        The sensor preset the sweep starts from.
    estimator : str
        The estimator kind the controllers were fed by.
    rows : list of dict
        Each with ``controller``, ``sweep`` (``"noise"`` or ``"latency"``), ``noise_scale``,
        ``latency_ms``, ``chattering_N_per_s`` (mean of the axes) and the summary's measures;
        the ``"chain"`` rows also ``chain``, the label of the chain's variant.
    """

    scenario: str
    chain: str
    estimator: str
    rows: List[Dict[str, Any]] = field(default_factory=list)

    def to_dict(self) -> Dict[str, Any]:
        """The sweep as plain values (for JSON).

        Returns
        -------
        dict
        """
        return {"scenario": self.scenario, "chain": self.chain, "estimator": self.estimator, "rows": self.rows}

    def table_markdown(self) -> str:
        """A Markdown table: one line per run.

        Returns
        -------
        str
        """
        hdr = ["controller", "sweep", "noise x", "latency [ms]", "status", "t_end [s]", "residual payload [rad]",
               "chattering [N/s]", "estimator RMS th3/th4 [mrad]", "latched"]
        lines = ["| " + " | ".join(hdr) + " |", "|" + "---|" * len(hdr)]
        for r in self.rows:
            est = f"{1e3 * r.get('estimator_rms_th3', math.nan):.3g} / {1e3 * r.get('estimator_rms_th4', math.nan):.3g}"
            sweep = r["sweep"] if r["sweep"] != "chain" else r["chain"]
            lines.append(f"| {r['controller']} | {sweep} | {r['noise_scale']:g} | {r['latency_ms']:g} | {r['status']} "
                         f"| {r['t_end']:g} | {r['residual_payload_rad']:.3g} | {r['chattering_N_per_s']:.4g} | {est} "
                         f"| {r.get('latched', '-')} |")
        return "\n".join(lines)


def _variant(base: Scenario, chain: str, estimator: str, noise_scale: float, latency_ms: float) -> Scenario:
    c = sensing_chain(chain, estimator=estimator)
    s = c["sensors"]
    noise, res, lat = np.array(s.noise_std), np.array(s.resolution), np.array(s.latency)
    noise[_ANGLES] *= noise_scale
    res[_ANGLES] *= noise_scale
    lat[_ANGLES] = np.where(np.array(s.measured)[_ANGLES] > 0, latency_ms * 1e-3, 0.0)
    c["sensors"] = s.replace(noise_std=noise, resolution=res, latency=lat)
    return base.replace(**c)


#: The chain taken apart (the ``"chain"`` rows of a sweep): which element degrades a controller.
#: Each entry: label -> (sensors preset or None for the exact state, drive changes).
_BREAKDOWN: Dict[str, Tuple[Optional[str], Dict[str, Any]]] = {
    "exact state, ideal drive": (None, {}),
    "sensors + estimator, ideal drive": ("industrial", {}),
    "exact state, drive lag only": (None, {"lag": [0.02, 0.02]}),
    "exact state, rate limit only": (None, {"rate_limit": [2000.0, 2000.0]}),
    "exact state, industrial drive": (None, {"lag": [0.02, 0.02], "rate_limit": [2000.0, 2000.0]}),
    "the whole industrial chain": ("industrial", {"lag": [0.02, 0.02], "rate_limit": [2000.0, 2000.0]}),
}


def _breakdown(base: Scenario, label: str, estimator: str) -> Scenario:
    sensors, drive = _BREAKDOWN[label]
    c = sensing_chain(sensors or "ideal", actuator="ideal", estimator=None if sensors is None else estimator)
    c["actuator"] = c["actuator"].replace(**drive)
    return base.replace(**c)


def _run(sc: Scenario, controller: str) -> Dict[str, Any]:
    r = simulate(sc, controller)
    row = run_summary(r)
    row["chattering_N_per_s"] = 0.5 * (row["chattering_x_N_per_s"] + row["chattering_y_N_per_s"])
    return row


def sensing_sweep(scenario: PathLike | Scenario, controllers: Sequence[str], chain: str = "industrial",
                  estimator: str = "kalman", noise_scales: Sequence[float] = DEFAULT_NOISE_SCALES,
                  latencies_ms: Sequence[float] = DEFAULT_LATENCIES_MS, workers: Optional[int] = None,
                  breakdown: bool = True) -> SensingSweep:
    """Sweep the angle noise and the angle latency of a chain for every controller.

    Parameters
    ----------
    scenario : Scenario, str or path
        The base scenario.
    controllers : sequence of str
        Controller names.
    chain : str, optional
        The sensor preset (and its drive) the sweep starts from (default ``'industrial'``).
    estimator : str, optional
        ``'kalman'`` (default) or ``'difference'``.
    noise_scales : sequence of float, optional
        Multiples of the preset's angle noise and quantisation (latency at the preset's).
    latencies_ms : sequence of float, optional
        Angle latencies [ms], whole control periods (noise at the preset's).
    workers : int, optional
        Threads (the C++ loop runs without the GIL); default the CPU count.
    breakdown : bool, optional
        Also the ``"chain"`` rows: the chain taken apart (exact state or the sensors with the
        estimator; ideal drive, lag only, rate limit only, both), which shows the element that
        degrades a controller (default True).

    Returns
    -------
    SensingSweep

    Raises
    ------
    ValueError
        A latency that is not a whole number of control periods, a negative scale, an
        unknown controller or preset (before anything runs).
    """
    base = get_scenario(scenario)
    jobs: List[Tuple[Dict[str, Any], Scenario, str]] = []
    preset_latency = 1e3 * float(np.max(np.array(sensing_chain(chain)["sensors"].latency)[_ANGLES]))
    for s in noise_scales:
        if not (s >= 0 and math.isfinite(s)):
            raise ValueError(f"noise scale must be >= 0 and finite, got {s!r}")
        for c in controllers:
            jobs.append(({"controller": c, "sweep": "noise", "noise_scale": float(s), "latency_ms": preset_latency},
                         _variant(base, chain, estimator, s, preset_latency), c))
    for lat in latencies_ms:
        for c in controllers:
            jobs.append(({"controller": c, "sweep": "latency", "noise_scale": 1.0, "latency_ms": float(lat)},
                         _variant(base, chain, estimator, 1.0, lat), c))
    if breakdown:
        for label in _BREAKDOWN:
            for c in controllers:
                jobs.append(({"controller": c, "sweep": "chain", "chain": label, "noise_scale": math.nan,
                              "latency_ms": math.nan}, _breakdown(base, label, estimator), c))
    with ThreadPoolExecutor(max_workers=workers or os.cpu_count() or 1) as pool:
        rows = list(pool.map(lambda j: {**j[0], **_run(j[1], j[2])}, jobs))
    return SensingSweep(scenario=base.name, chain=chain, estimator=estimator, rows=rows)


def plot_sensing(sweep: SensingSweep) -> Any:
    """Residual payload swing and chattering per controller against noise and latency.

    Parameters
    ----------
    sweep : SensingSweep

    Returns
    -------
    matplotlib.figure.Figure
        Four panels (swing and chattering against the noise scale and the latency).
    """
    import matplotlib

    matplotlib.use("Agg", force=False)
    import matplotlib.pyplot as plt

    fig, axes = plt.subplots(2, 2, figsize=(11, 7), constrained_layout=True)
    for col, (kind, key, label) in enumerate((("noise", "noise_scale", "angle noise and quantisation (x preset)"),
                                              ("latency", "latency_ms", "angle latency [ms]"))):
        for c in dict.fromkeys(r["controller"] for r in sweep.rows):
            rows = [r for r in sweep.rows if r["sweep"] == kind and r["controller"] == c]
            x = [r[key] for r in rows]
            swing = [r["residual_payload_rad"] if r["completed"] else math.nan for r in rows]
            axes[0][col].semilogy(x, swing, "o-", label=c)
            axes[1][col].semilogy(x, [r["chattering_N_per_s"] if r["completed"] else math.nan for r in rows], "o-", label=c)
        axes[0][col].set_ylabel("residual payload swing [rad]")
        axes[1][col].set_ylabel("chattering [N/s]")
        axes[1][col].set_xlabel(label)
        for a in (axes[0][col], axes[1][col]):
            a.grid(True, which="both", alpha=0.3)
    axes[0][0].legend(fontsize=8)
    fig.suptitle(f"{sweep.scenario}: the '{sweep.chain}' chain, estimator '{sweep.estimator}' (a missing point: "
                 "the run diverged)")
    return fig


def industrial_targets(results: Mapping[str, SimulationResult]) -> List[Tuple[str, str, bool]]:
    """The sensing issue's targets for Scenario 1 on the industrial chain.

    Parameters
    ----------
    results : mapping of str to SimulationResult
        The runs by controller name (``tde_lqr`` and ``asmc_tde`` among them for the
        chattering comparison).

    Returns
    -------
    list of (str, str, bool)
        (target, measured, met) per target; empty without a ``tde_lqr`` run.
    """
    if "tde_lqr" not in results:
        return []
    rows = {k: run_summary(r) for k, r in results.items()}
    t = rows["tde_lqr"]
    out = [("TDE-LQR completes", t["status"], bool(t["completed"])),
           ("transport error < 4 cm", f"{100 * t['transport_error_m']:.2f} cm", t["transport_error_m"] < 0.04),
           ("end error < 5 mm", f"{1e3 * t['final_error_m']:.2f} mm", t["final_error_m"] < 0.005),
           ("payload swing after 40 s < 0.005 rad", f"{t['settled_payload_rad']:.4g} rad",
            t["settled_payload_rad"] < 0.005)]
    if "asmc_tde" in rows:
        a = rows["asmc_tde"]
        # Chattering per second of the run (a diverged run is measured over what it ran).
        mine = max(t["chattering_x_N_per_s"], t["chattering_y_N_per_s"])
        theirs = max(a["chattering_x_N_per_s"], a["chattering_y_N_per_s"])
        out.append(("chattering at most ASMC-TDE's", f"{mine:.4g} vs {theirs:.4g} N/s ({a['status']})",
                    mine <= theirs))
    # A run that diverged latches its fault policy on the out-of-range samples of the divergence;
    # the dropouts' question is asked of the runs that stayed stable.
    stable = {k: r for k, r in rows.items() if r["completed"]}
    latched = [k for k, r in stable.items() if r.get("latched")]
    diverged = sorted(set(rows) - set(stable))
    out.append(("no controller latches a fault from 1 % dropouts",
                (", ".join(latched) or "none of the stable runs latched") +
                (f" (diverged for another cause: {', '.join(diverged)})" if diverged else ""), not latched))
    return out


def sensing_section(scenario: Scenario, results: Mapping[str, SimulationResult]) -> List[str]:
    """The report's section for a run under a sensing chain (empty for the ideal chain).

    Parameters
    ----------
    scenario : Scenario
    results : mapping of str to SimulationResult

    Returns
    -------
    list of str
        Markdown lines.
    """
    if not uses_sensing(scenario):
        return []
    s, a = scenario.sensors, scenario.actuator

    def v(x: Any) -> str:  # a field's components as "[0, 0.002, ...]"
        return "[" + ", ".join(f"{float(c):g}" for c in np.atleast_1d(np.asarray(x, dtype=float))) + "]"

    L = ["## Sensors, drives and the estimator", "",
         f"The controllers were given the estimate of a `{scenario.estimator.kind}` estimator (input "
         f"`{scenario.estimator.input}`) from sensors with noise {v(s.noise_std)}, quantisation {v(s.resolution)}, "
         f"latency {v(s.latency)} s, periods {v(s.period)} s, dropouts {v(s.dropout_fraction)}; the drive: mode "
         f"`{a.mode}`, lag {v(a.lag)} s, rate limit {v(a.rate_limit)} N/s, dead time {float(a.dead_time):g} s. "
         "Every measure is of the true plant state (docs/sensing.md).", ""]
    hdr = ["controller", "status", "transport error [m]", "payload after arrival+10 s [rad]", "residual payload [rad]",
           "chattering x/y [N/s]", "estimator RMS th1..th4 [mrad]", "dropped", "coasting", "latched"]
    lines = ["| " + " | ".join(hdr) + " |", "|" + "---|" * len(hdr)]
    for k, r in results.items():
        row = run_summary(r)
        est = " / ".join(f"{1e3 * row[f'estimator_rms_th{i}']:.2f}" for i in range(1, 5))
        lines.append(f"| {k} | {row['status']} | {row['transport_error_m']:.4g} | {row['settled_payload_rad']:.3g} | "
                     f"{row['residual_payload_rad']:.3g} | {row['chattering_x_N_per_s']:.4g} / "
                     f"{row['chattering_y_N_per_s']:.4g} | {est} | {row['dropped_readings']} | "
                     f"{row['estimator_coasting']} | {row['latched']} |")
    L.extend(lines)
    L.append("")
    targets = industrial_targets(results) if scenario.name == "scenario1" else []
    if targets:
        L.append("Targets of the sensing issue (Scenario 1, industrial chain, controllers fed by the estimator):")
        L.append("")
        L.append("| target | measured | verdict |")
        L.append("|---|---|---|")
        for name, measured, met in targets:
            L.append(f"| {name} | {measured} | **{'met' if met else 'not met'}** |")
        L.append("")
    return L
