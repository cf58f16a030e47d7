"""Every controller across control periods (the paper's section 5.1): :func:`cycle_time_sweep`.

The paper says the sample period "can typically be set very small (e.g., 1-10 ms)" and that the
controller suits PLCs, whose tasks commonly run at 4, 8 or 10 ms. The sweep runs a scenario at
each period ``T`` (plant step ``T / substeps``, the same disturbance and moves), each controller
with its gains for that ``T``: ASMC-TDE with the paper's gains as given (and, beside it, with
``M_const`` scaled by ``T / 2 ms`` when asked), TDE-LQR designed for ``T`` by its discrete
Riccati equation. Each row carries the targets of docs/beyond.md against ASMC-TDE at 2 ms and,
for the sliding-mode controllers, how often the sufficient stability condition of the TDE
(eq. 14) held along the run.
"""

from __future__ import annotations

import math
from concurrent.futures import ThreadPoolExecutor
from dataclasses import dataclass, field
from typing import Any, Dict, List, Optional, Sequence, Tuple, Union

import numpy as np

from antisway._core import Disturbance
from antisway.analysis import run_summary
from antisway.controllers import make_controller
from antisway.experiments.claims import ClaimCheck
from antisway.scenario import Scenario
from antisway.scenario_file import PathLike, get_scenario
from antisway.simulation import simulate

__all__ = ["DEFAULT_PERIODS_MS", "SCALED_ASMC", "CycleTimeSweep", "cycle_time_sweep", "plot_cycle_time", "section_5_1_claim"]

#: The control periods swept by default: those of common PLC tasks [ms].
DEFAULT_PERIODS_MS: Tuple[float, ...] = (1.0, 2.0, 4.0, 6.0, 8.0, 10.0)
#: Label of ASMC-TDE with ``M_const`` scaled by ``T / 2 ms`` (TDE-LQR's rule), shown beside the
#: paper's reading, never instead of it.
SCALED_ASMC = "asmc_tde (M_const x T/2ms)"
_REFERENCE_T = 0.002
_TARGETS = {"transport_error_m": 0.04, "settled_payload_rad": 0.005, "final_error_m": 0.005,
            "peak_force_ratio": 1.5, "residual_payload_ratio": 0.5}


@dataclass
class CycleTimeSweep:
    """The rows of a sweep over control periods.

    Parameters
    ----------
    scenario : str
        Name of the base scenario.
    kind : str
        ``"tracking"`` (a deterministic disturbance: Scenario 1's targets) or ``"noise"``
        (white noise: Scenario 2's residual-swing target).
    rows : list of dict
        One :func:`~antisway.analysis.run_summary` row per (controller, period), with
        ``label``, ``T_ms``, ``meets_targets`` (None for rows without targets) and, for the
        sliding-mode controllers, ``tde_condition_fraction`` / ``..._after_arrival`` /
        ``tde_xi_max``.
    reference : dict
        The ASMC-TDE row at 2 ms the ratios are taken against.
    """

    scenario: str
    kind: str
    rows: List[Dict[str, Any]] = field(default_factory=list)
    reference: Dict[str, Any] = field(default_factory=dict)

    def table_markdown(self) -> str:
        """The sweep as a Markdown table, one row per (period, controller).

        Returns
        -------
        str
            The table.
        """
        head = ["T", "controller", "result", "transport error", "payload swing after 40 s", "end error",
                "residual payload (last 5 s)", "peak force x, y", "TDE condition (eq. 14) holds", "targets"]
        lines = ["| " + " | ".join(head) + " |", "|" + " --- |" * len(head)]
        for r in sorted(self.rows, key=lambda r: (r["T_ms"], r["label"])):
            done = r["completed"]
            cond = r.get("tde_condition_fraction")
            cond_text = "" if cond is None or not math.isfinite(cond) else (
                f"{100 * cond:.1f} % of samples (after arrival {100 * r['tde_condition_after_arrival']:.1f} %)")
            tgt = r.get("meets_targets")
            lines.append("| " + " | ".join([
                f"{r['T_ms']:g} ms", r["label"], "completes" if done else f"**{r['status'].lower()}** at {r['t_end']:.2f} s",
                f"{100 * r['transport_error_m']:.2f} cm" if done else "",
                f"{r['settled_payload_rad']:.2g} rad" if done else "",
                f"{1e3 * r['final_error_m']:.3f} mm" if done else "",
                f"{r['residual_payload_rad']:.3g} rad" if done else "",
                f"{r['peak_force_x_N']:.1f}, {r['peak_force_y_N']:.1f} N" if done else "",
                cond_text, "" if tgt is None else ("met" if tgt else "NOT met")]) + " |")
        return "\n".join(lines)

    def to_dict(self) -> Dict[str, Any]:
        """Plain data (JSON-ready apart from NaN).

        Returns
        -------
        dict
            ``scenario``, ``kind``, ``reference``, ``rows``.
        """
        return {"scenario": self.scenario, "kind": self.kind, "reference": dict(self.reference),
                "rows": [dict(r) for r in self.rows]}


def _at_period(sc: Scenario, T: float, substeps: int, scaled_asmc: bool = False,
               noise_as_given: bool = False) -> Scenario:
    T0 = float(sc.T)
    sc = sc.replace(T=T, substeps=substeps)
    d = sc.disturbance
    if d.kind == "white_noise" and not noise_as_given and T != T0:
        # Noise is held per control period: the same per-sample deviation at a longer period
        # is a stronger process (its spectral density is stddev^2 T). The same process at
        # every T keeps stddev^2 T, i.e. scales the deviation by sqrt(T0 / T).
        sc = sc.replace(disturbance=Disturbance.white_noise(np.asarray(d.stddev) * math.sqrt(T0 / T), int(d.seed)))
    if scaled_asmc:
        gains = {fam: dict(v) for fam, v in sc.gains.items()}
        m = np.asarray(gains["asmc_tde"]["M_const"], dtype=float) * (T / _REFERENCE_T)
        gains["asmc_tde"]["M_const"] = [float(v) for v in m]
        sc = sc.replace(gains=gains)
    return sc


def _row(sc: Scenario, label: str, controller: str, T: float) -> Dict[str, Any]:
    r = simulate(sc, controller)
    row = run_summary(r)
    row.update(label=label, T_ms=round(T * 1e3, 9))
    cond = r.stability_condition()
    if cond is not None:
        row.update(tde_condition_fraction=cond.fraction, tde_condition_after_arrival=cond.fraction_after_arrival,
                   tde_xi_max=cond.xi_max)
    return row


def _meets(row: Dict[str, Any], ref: Dict[str, Any], kind: str) -> bool:
    if not row["completed"]:
        return False
    if kind == "noise":
        return row["residual_payload_rad"] <= _TARGETS["residual_payload_ratio"] * ref["residual_payload_rad"]
    return (row["transport_error_m"] < _TARGETS["transport_error_m"]
            and row["settled_payload_rad"] < _TARGETS["settled_payload_rad"]
            and row["final_error_m"] < _TARGETS["final_error_m"]
            and all(row[f"peak_force_{a}_N"] <= _TARGETS["peak_force_ratio"] * ref[f"peak_force_{a}_N"] for a in "xy"))


def cycle_time_sweep(scenario: Union[Scenario, PathLike] = "scenario1", controllers: Sequence[str] = ("asmc_tde", "tde_lqr"),
                     periods_ms: Sequence[float] = DEFAULT_PERIODS_MS, substeps: int = 4, scaled_asmc: bool = False,
                     workers: Optional[int] = None, noise_as_given: bool = False) -> CycleTimeSweep:
    """Run a scenario with each controller at each control period.

    Parameters
    ----------
    scenario : Scenario, str or path, optional
        The base scenario (its plant, disturbance, moves, gains); ``T`` and ``substeps`` are
        replaced.
    controllers : sequence of str, optional
        Controller names.
    periods_ms : sequence of float, optional
        Control periods [ms]; TDE-LQR accepts 1 to 10 ms.
    substeps : int, optional
        RK4 steps per period (plant step ``T / substeps``; default 4, as the paper's 2 ms / 0.5 ms).
    scaled_asmc : bool, optional
        Also run ASMC-TDE with ``M_const`` scaled by ``T / 2 ms`` (label :data:`SCALED_ASMC`).
    workers : int, optional
        Threads (the C++ loop releases the GIL); default one per core.
    noise_as_given : bool, optional
        Keep a white-noise disturbance's per-sample deviation at every ``T``. By default it is
        scaled by ``sqrt(T_scenario / T)`` so that the held noise keeps its spectral density
        (``stddev^2 T``): the same disturbance process at every period.

    Returns
    -------
    CycleTimeSweep
        The rows, with the targets evaluated against ASMC-TDE at 2 ms.

    Raises
    ------
    antisway.ConfigError
        If a period is outside a controller's range, before any run starts.
    """
    base = get_scenario(scenario)
    jobs = _sweep_jobs(base, controllers, periods_ms, substeps, scaled_asmc, noise_as_given)
    # Every configuration is built (and checked) before the first run.
    for sc, _, c, _ in jobs:
        make_controller(c, sc)
    ref_job = (_at_period(base, _REFERENCE_T, substeps), "asmc_tde", "asmc_tde", _REFERENCE_T)
    with ThreadPoolExecutor(max_workers=workers) as pool:
        futures = [pool.submit(_row, sc, label, c, T) for sc, label, c, T in jobs + [ref_job]]
        rows = [f.result() for f in futures]
    ref = rows.pop()
    kind = "noise" if base.disturbance.kind == "white_noise" else "tracking"
    for row in rows:
        row["meets_targets"] = _meets(row, ref, kind) if row["controller"] == "tde_lqr" else None
    return CycleTimeSweep(scenario=base.name, kind=kind, rows=rows, reference=ref)


def _sweep_jobs(base: Scenario, controllers: Sequence[str], periods_ms: Sequence[float], substeps: int,
                scaled_asmc: bool, noise_as_given: bool) -> List[Tuple[Scenario, str, str, float]]:
    """(scenario at the period, label, controller, T) of every run of the sweep, period by period."""
    jobs: List[Tuple[Scenario, str, str, float]] = []
    for T in [float(p) * 1e-3 for p in periods_ms]:
        for c in controllers:
            jobs.append((_at_period(base, T, substeps, noise_as_given=noise_as_given), c, c, T))
        if scaled_asmc:
            jobs.append((_at_period(base, T, substeps, True, noise_as_given), SCALED_ASMC, "asmc_tde", T))
    return jobs


def plot_cycle_time(sweep: CycleTimeSweep) -> "Figure":
    """Payload swing after 40 s and transport error against the period, one line per controller.

    Parameters
    ----------
    sweep : CycleTimeSweep
        What to draw; a run that did not complete is a cross at the top of the axes.

    Returns
    -------
    matplotlib.figure.Figure
        Two panels.
    """
    import matplotlib

    matplotlib.use("Agg", force=False)
    import matplotlib.pyplot as plt

    fig, axes = plt.subplots(1, 2, figsize=(10, 4), constrained_layout=True)
    key = "residual_payload_rad" if sweep.kind == "noise" else "settled_payload_rad"
    panels = ((key, "residual payload swing [rad]" if sweep.kind == "noise" else "payload swing after 40 s [rad]"),
              ("transport_error_m", "transport error [m]"))
    labels = sorted({r["label"] for r in sweep.rows})
    for ax, (k, title) in zip(axes, panels):
        top = max([r[k] for r in sweep.rows if r["completed"] and math.isfinite(r[k])] + [1e-6]) * 3
        for lab in labels:
            rs = sorted((r for r in sweep.rows if r["label"] == lab), key=lambda r: r["T_ms"])
            ok = [(r["T_ms"], max(r[k], 1e-9)) for r in rs if r["completed"]]
            bad = [r["T_ms"] for r in rs if not r["completed"]]
            line = ax.semilogy([p[0] for p in ok], [p[1] for p in ok], "o-", label=lab)[0]
            if bad:
                ax.semilogy(bad, [top] * len(bad), "x", color=line.get_color(), markersize=10)
        ax.set_xlabel("control period T [ms]")
        ax.set_title(title + " (x: diverged)")
        ax.grid(True, which="both", alpha=0.3)
    axes[0].legend(fontsize=8)
    fig.suptitle(f"{sweep.scenario}: every controller across control periods")
    return fig


def section_5_1_claim(sweep: CycleTimeSweep) -> ClaimCheck:
    """Claim C15 (section 5.1): the sample period "can typically be set very small (e.g., 1-10 ms)".

    Parameters
    ----------
    sweep : CycleTimeSweep
        A sweep with ``asmc_tde`` rows (the paper's gains); other controllers' rows are shown
        beside, not judged.

    Returns
    -------
    ClaimCheck
        One row per (controller, period): ASMC-TDE holds when the run completes with a transport
        error below 4 cm (claim C1's threshold).
    """
    c = ClaimCheck("C15", "Section 5.1: T_s can be set anywhere in 1-10 ms (PLC task periods) with the high "
                          "precision kept.",
                   "the scenario at T = 1, 2, 4, 6, 8, 10 ms (plant step T/4), ASMC-TDE with the paper's gains: "
                   "the run completes and the transport error stays below 4 cm; the fraction of samples where "
                   "eq. 14 holds is reported. Other controllers are shown beside (n/a).")
    for r in sorted(sweep.rows, key=lambda r: (r["label"] != "asmc_tde", r["label"], r["T_ms"])):
        judged = r["label"] == "asmc_tde"
        subject = f"{r['label']}, T = {r['T_ms']:g} ms"
        if not r["completed"]:
            c.rows.append((subject, f"{r['status'].lower()} at {r['t_end']:.2f} s", False if judged else None))
            continue
        text = (f"completes, transport error {100 * r['transport_error_m']:.2f} cm, payload swing after 40 s "
                f"{r['settled_payload_rad']:.2g} rad")
        cond = r.get("tde_condition_fraction")
        if cond is not None and math.isfinite(cond):
            text += f", eq. 14 holds at {100 * cond:.1f} % of samples"
        c.rows.append((subject, text, (r["transport_error_m"] < _TARGETS["transport_error_m"]) if judged else None))
    return c
