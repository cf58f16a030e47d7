"""Rendering what ``antisway run`` writes: ``metrics.json``, ``details.json`` and ``report.md``.

The renderers take runs and their evaluation (claims, targets, eigenvalues) already computed and
turn them into documents; they run nothing themselves (:mod:`antisway.experiments.reproduce`
runs, evaluates and then renders).
"""

from __future__ import annotations

from typing import Any, Dict, List, Mapping, Optional, Sequence

import numpy as np

from antisway._markdown import md_code, md_text
from antisway.analysis import ClosedLoopAnalysis
from antisway.controllers import SMC_SAC_ALIAS
from antisway.experiments.claims import ClaimCheck, fmt, paper_row, pct
from antisway.experiments.paper import (
    INDICES,
    OUTPUT_LABELS,
    OUTPUTS,
    STATED_REDUCTIONS_PERCENT,
    TABLES,
    log_distance,
    table_reduction,
)
from antisway.experiments.sensing import sensing_section
from antisway.experiments.targets import TargetCheck
from antisway.metrics import RESIDUAL_WINDOW_S, SETTLE_BAND_M, Metrics
from antisway.result import SimulationResult
from antisway.scenario import Scenario
from antisway.sensing import sensing_row, uses_sensing

__all__ = ["details_document", "metrics_document", "render_report"]


def _moves_text(scenario: Scenario) -> str:
    """The reference's start and moves in words (one move from rest is eq. 23-24)."""
    parts = [f"from {list(map(float, scenario.reference_start))} m"]
    for m in scenario.moves:
        dur = ("derived from the limits" if np.all(np.isnan(m.duration))
               else f"T_x, T_y = {list(map(float, m.duration))} s")
        parts.append(f"at t = {m.at:g} s to {list(map(float, m.goal))} m, {dur}")
    return "; ".join(parts) if scenario.moves else parts[0] + " (held: no moves)"


def metrics_document(scenario_name: str, results: Mapping[str, SimulationResult],
                     settle_band: float = SETTLE_BAND_M) -> Dict[str, Any]:
    """The ``metrics.json`` document.

    Parameters
    ----------
    scenario_name : str
        Scenario name.
    results : mapping of str to SimulationResult
        Runs keyed as requested (``--controllers`` names).
    settle_band : float, optional
        Band around the goal of ``settle_time_s`` [m] (``--settle-band``, 0.05 m).

    Returns
    -------
    dict
        ``{"scenario": name, "controllers": {name: Metrics.to_json_dict(), ...}}`` (each entry
        beginning with the run's ``status`` and ``success``); with a
        sensing chain each controller's entry also has ``"sensing"``:
        :func:`antisway.sensing.sensing_row` (the estimator's error, dropped readings, faults).
    """
    doc: Dict[str, Any] = {"scenario": scenario_name, "controllers": {}}
    for k, r in results.items():
        entry = r.metrics(settle_band=settle_band).to_json_dict()
        if uses_sensing(r.scenario):
            entry["sensing"] = sensing_row(r)
        doc["controllers"][k] = entry
    return doc


def details_document(scenario: Scenario, results: Mapping[str, SimulationResult], claims: Sequence[ClaimCheck],
                     targets: Optional[Sequence[TargetCheck]] = None,
                     closed_loop: Optional[ClosedLoopAnalysis] = None,
                     settle_band: float = SETTLE_BAND_M) -> Dict[str, Any]:
    """Everything behind the report, as data (``details.json``).

    Parameters
    ----------
    scenario : Scenario
        The scenario run.
    results : mapping of str to SimulationResult
        The runs.
    claims : sequence of ClaimCheck
        From :func:`~antisway.experiments.claims.evaluate_claims`.
    targets : sequence of TargetCheck, optional
        From :func:`~antisway.experiments.targets.evaluate_targets` (key ``targets``, omitted
        when None).
    closed_loop : ClosedLoopAnalysis, optional
        From :func:`antisway.analysis.closed_loop_analysis` (key ``closed_loop``).
    settle_band : float, optional
        Band around the goal of the settle time [m].

    Returns
    -------
    dict
        Scenario definition, per run its status, faulty-sample counts, full metrics, stability condition and
        distance to the paper's rows, and the claim checks (and the targets and eigenvalues
        when given).
    """
    runs = {}
    for k, r in results.items():
        sc = r.stability_condition()
        row = paper_row(r.controller_kind)
        runs[k] = {
            "controller": r.controller_kind,
            "status": r.status.name,
            "success": r.success,
            "message": r.message,
            "samples": r.samples,
            "t_end": r.t_end,
            "faulty_samples": r.faulty_samples,
            "holding_samples": r.holding_samples,
            "fault_latched_samples": r.fault_latched_samples,
            "fault_latched_at": r.fault_latched_at,
            "metrics": r.metrics(settle_band=settle_band).to_dict(),
            "stability_condition": None if sc is None else sc.to_dict(),
            "paper_row": row,
            "log10_distance_to_paper": None if row is None else log_distance(r.metrics().index_table(), TABLES[row]),
        }
    doc: Dict[str, Any] = {"scenario": scenario.to_dict(), "runs": runs, "claims": [c.to_dict() for c in claims]}
    if targets is not None:
        doc["targets"] = [t.to_dict() for t in targets]
    if closed_loop is not None:
        doc["closed_loop"] = closed_loop.to_dict()
    return doc


def _md_table(header: Sequence[str], rows: Sequence[Sequence[str]]) -> str:
    out = ["| " + " | ".join(header) + " |", "|" + "|".join("---" for _ in header) + "|"]
    out += ["| " + " | ".join(str(x).replace("|", "\\|") for x in r) + " |" for r in rows]
    return "\n".join(out)


def render_report(scenario: Scenario, results: Mapping[str, SimulationResult], claims: Sequence[ClaimCheck],
                  figures: Mapping[str, str], command: str, targets: Optional[Sequence[TargetCheck]] = None,
                  closed_loop: Optional[ClosedLoopAnalysis] = None, settle_band: float = SETTLE_BAND_M) -> str:
    """The ``report.md`` text.

    Parameters
    ----------
    scenario : Scenario
        The scenario run.
    results : mapping of str to SimulationResult
        The runs by name.
    claims : sequence of ClaimCheck
        From :func:`~antisway.experiments.claims.evaluate_claims`.
    figures : mapping of str to str
        Figure name to file name (relative to the report).
    command : str
        The command line that produced the report.
    targets : sequence of TargetCheck, optional
        From :func:`~antisway.experiments.targets.evaluate_targets`; with ``closed_loop`` they
        make the section "Beyond the paper: TDE-LQR" (absent when None: nothing is computed
        here; :func:`antisway.experiments.reproduce.evaluate_run` computes both).
    closed_loop : ClosedLoopAnalysis, optional
        The eigenvalues for that section.
    settle_band : float, optional
        Band around the goal of the settle time [m].

    Returns
    -------
    str
        Markdown.
    """
    m = {k: r.metrics(settle_band=settle_band) for k, r in results.items()}
    L: List[str] = []
    L.extend(_setting_section(scenario, command))
    L.extend(_runs_section(results))
    L.extend(_indices_section(results, m))
    L.extend(_reduction_section(results, m))
    L.extend(_other_measures_section(m))
    L.extend(_hoist_section(results, m))
    L.extend(_stability_section(results))
    L.extend(_claims_section(claims))
    L.extend(sensing_section(scenario, results))
    if targets is not None:
        L.extend(_beyond_section(scenario, results, targets, closed_loop))
    L.extend(_figures_section(figures))
    return "\n".join(L)


def _disturbance_text(scenario: Scenario) -> str:
    dist = scenario.disturbance
    dtext = dist.kind
    if dist.kind == "white_noise":
        dtext += (f", stddev {list(map(float, dist.stddev))}, new value every control period ({scenario.T:g} s), "
                  f"seed {dist.seed}")
    return dtext


def _setting_section(scenario: Scenario, command: str) -> List[str]:
    """The title, the command, the description and the table of the scenario's settings."""
    L = [f"# antisway run: {md_text(scenario.name)}", "", f"Reproduce: {md_code(command)}", "",
         md_text(scenario.description) or "(no description)", ""]
    diff = {k: (scenario.nominal.to_dict()[k], v) for k, v in scenario.plant.to_dict().items()
            if scenario.nominal.to_dict()[k] != v}
    L.append(_md_table(["setting", "value"], [
        ["duration / T / substeps", f"{scenario.duration:g} s / {scenario.T:g} s / {scenario.substeps} RK4 steps of "
                                    f"{scenario.plant_step:g} s"],
        ["initial q", str([float(x) for x in scenario.initial.q])],
        ["reference", _moves_text(scenario)],
        ["disturbance", _disturbance_text(scenario)],
        ["plant vs controllers' nominal", ", ".join(f"{k}: true {v[1]:g}, nominal {v[0]:g}" for k, v in diff.items())
         or "identical"],
        ["friction / damping (assumed, docs/model.md)",
         ", ".join(f"{k}={scenario.plant.to_dict()[k]:g}" for k in ("f_rx", "eps_x", "k_rx", "d_x", "d_y", "d_1", "d_3"))],
    ]))
    L.append("")
    L.append(f"`smc_sac` is an alias of `{SMC_SAC_ALIAS}` (decided by measurement, docs/reproduction.md).")
    L.append("")
    return L


def _runs_section(results: Mapping[str, SimulationResult]) -> List[str]:
    """Each run's status (a fault is never a success), its message and its sample counts."""
    return ["## Runs", "",
            _md_table(["name", "controller", "status", "success", "message", "samples", "t_end [s]", "saturated",
                       "faulty", "holding force", "fault latched"],
                      [[k, r.controller_kind, r.status_name, "yes" if r.success else "**no**", r.message,
                        str(r.samples), f"{r.t_end:g}", str(r.saturated_samples), str(r.faulty_samples),
                        str(r.holding_samples),
                        f"at {r.fault_latched_at:g} s ({r.fault_latched_samples} samples)"
                        if r.fault_latched_samples else "no"] for k, r in results.items()]),
            ""]


def _indices_section(results: Mapping[str, SimulationResult], m: Mapping[str, Metrics]) -> List[str]:
    """Tables 2-3: each run's indices beside the paper's."""
    L = ["## Tables 2-3: our indices beside the paper's", ""]
    L.append("Trapezoidal rule on the 2 ms control grid over the whole run; trolley: e_a = q_a - q_r summed over "
             "x, y; hook: th1 + th2; payload: th3 + th4. The paper's baseline rows are labelled \"ASMC\" in its "
             "tables, and the paper does not say which scenario Tables 2-3 belong to: the same paper values are "
             "shown in both scenarios' reports.")
    L.append("")
    rows = []
    for o in OUTPUTS:
        for k in results:
            rows.append([OUTPUT_LABELS[o], f"{k} (ours)"] + [fmt(m[k].indices[o][i], 5) for i in INDICES])
        rows.append([OUTPUT_LABELS[o], "ASMC-TDE (paper)"] + [fmt(TABLES["asmc_tde"][o][i], 5) for i in INDICES])
        rows.append([OUTPUT_LABELS[o], "SMC-SAC (paper, \"ASMC\")"] + [fmt(TABLES["smc_sac"][o][i], 5) for i in INDICES])
    L.append(_md_table(["output", "controller"] + list(INDICES), rows))
    L.append("")
    return L


def _reduction_section(results: Mapping[str, SimulationResult], m: Mapping[str, Metrics]) -> List[str]:
    """ASMC-TDE's reduction of each index against every other run and the paper's (empty without it)."""
    if "asmc_tde" not in results or len(results) <= 1:
        return []
    L = ["### Reduction of ASMC-TDE relative to each baseline, 100 (B - A) / B [%]", ""]
    rows = []
    for o in OUTPUTS:
        for b in results:
            if b == "asmc_tde":
                continue
            rows.append([OUTPUT_LABELS[o], f"vs {b} (ours)"] +
                        [f"{-pct(m['asmc_tde'].indices[o][i], m[b].indices[o][i]):+.1f}" for i in INDICES])
        rows.append([OUTPUT_LABELS[o], "paper (tables)"] + [f"{table_reduction(o, i):+.1f}" for i in INDICES])
        stated = STATED_REDUCTIONS_PERCENT.get(o, {})
        rows.append([OUTPUT_LABELS[o], "paper (text)"] + [f"{stated[i]:+.1f}" if i in stated else "-" for i in INDICES])
    L.append(_md_table(["output", "row"] + list(INDICES), rows))
    L.append("")
    L.append("Positive = ASMC-TDE smaller (a reduction, as the paper reports it); negative = ASMC-TDE larger.")
    L.append("")
    return L


def _other_measures_section(m: Mapping[str, Metrics]) -> List[str]:
    rows = []
    for k, mk in m.items():
        rows.append([k,
                     f"{100 * mk.max_tracking_error_m[0]:.2f} / {100 * mk.max_tracking_error_m[1]:.2f}",
                     f"{1000 * mk.residual_tracking_error_m[0]:.2f} / {1000 * mk.residual_tracking_error_m[1]:.2f}",
                     f"{mk.max_hook_swing_rad:.4f}", f"{mk.max_payload_swing_rad:.4f}",
                     f"{mk.residual_hook_swing_rad:.4f}", f"{mk.residual_payload_swing_rad:.4f}",
                     f"{mk.force_peak_N[0]:.3g} / {mk.force_peak_N[1]:.3g}",
                     f"{mk.force_rms_N[0]:.3g} / {mk.force_rms_N[1]:.3g}",
                     f"{mk.residual_force_rms_N[0]:.3g} / {mk.residual_force_rms_N[1]:.3g}",
                     f"{mk.chattering_N_per_s[0]:.4g} / {mk.chattering_N_per_s[1]:.4g}",
                     f"{mk.max_force_step_N[0]:.3g} / {mk.max_force_step_N[1]:.3g}",
                     f"{1000 * mk.payload_position_error_m:.3g}", f"{mk.settle_time_s:.2f}"])
    first = next(iter(m.values()), None)
    band = first.settle_band_m if first else SETTLE_BAND_M
    window = first.residual_window_s if first else RESIDUAL_WINDOW_S
    return ["## Other measures", "",
            _md_table(["controller", "max e_a x/y [cm]", "residual e_a x/y [mm]", "max hook [rad]",
                       "max payload [rad]", "residual hook [rad]", "residual payload [rad]", "peak F x/y [N]",
                       "RMS F x/y [N]", "residual RMS F x/y [N]", "chattering x/y [N/s]", "max F step x/y [N]",
                       "payload position error [mm]", "settle time [s]"], rows),
            "",
            f"F = the controller's force command F_k (after its force limit; with a drive model the applied force "
            f"differs, and on a speed drive the drive is given a speed). Residual = over the last {window:g} s of the "
            f"run. Chattering = total variation of F per second. Max F step = largest |F_k - F_k-1|. Payload position "
            f"error = largest distance of the payload from the goal over the residual window (horizontal; in 3D for a "
            f"run with a hoist). Settle time = from the reference's arrival at the goal until the payload stays within "
            f"{band:g} m of it (nan: it does not).",
            ""]


def _hoist_section(results: Mapping[str, SimulationResult], m: Mapping[str, Metrics]) -> List[str]:
    """The rope length of a run with a hoist (empty without one)."""
    rows = []
    for k, r in results.items():
        if not r.hoisting:
            continue
        mk = m[k]
        rows.append([k, f"{r.rope_length[0]:.4g} -> {r.rope_goal:.4g}", f"{r.rope_length[-1]:.6g}",
                     f"{1000 * mk.rope_length_error_m:.3g}", f"{mk.hoist_force_peak_N:.4g}",
                     f"{1000 * mk.payload_position_error_m:.3g}", f"{mk.settle_time_s:.2f}"])
    if not rows:
        return []
    return ["## Hoisting", "",
            _md_table(["controller", "rope start -> goal [m]", "rope at the end [m]", "rope length error [mm]",
                       "peak hoist force [N]", "payload position error, 3D [mm]", "settle time, 3D [s]"], rows),
            "",
            "The rope length is a coordinate of the plant (docs/hoisting.md). Rope length error = |l1 - goal| at the "
            "last sample. The payload's position error and settle time are counted in 3D: its goal hangs the final "
            "rope length plus l2 below the trolley's goal.",
            ""]


def _stability_section(results: Mapping[str, SimulationResult]) -> List[str]:
    """The stability condition of the proof (eq. 14), per run."""
    L = ["## Stability condition of the proof (eq. 14)", ""]
    L.append("xi_k = ||M_const^-1 (f_hat_k - f_a,k)||_2 with f_a,k = F_k - M_const qdd_a,k, qdd_a the true plant "
             "acceleration logged at t_k; the proof needs Lambda_min > xi at all times. For SMC-SAC the same "
             "quantity with its own f_hat (the model's f_a, or 0) and Lambda_s.")
    L.append("")
    rows = []
    for k, r in results.items():
        sc = r.stability_condition()
        if sc is None:
            rows.append([k, "-", "-", "-", "-", "-", "-"])
            continue
        rows.append([k, f"{sc.lambda_min:g}", f"{100 * sc.fraction:.2f} %", f"{100 * sc.fraction_after_arrival:.2f} %",
                     f"{sc.xi_median:.3g}", f"{sc.xi_p95:.3g}", f"{sc.xi_max:.3g}"])
    L.append(_md_table(["controller", "Lambda_min", "holds (all samples)", "holds (after arrival)", "median xi",
                        "95 % xi", "max xi"], rows))
    L.append("")
    return L


def _claims_section(claims: Sequence[ClaimCheck]) -> List[str]:
    L = ["## Claims of section 4", ""]
    rows = []
    for c in claims:
        measured = "; ".join(f"{s}: {mm} ({'yes' if v else 'no' if v is not None else 'n/a'})" for s, mm, v in c.rows)
        rows.append([c.id, c.claim, c.interpretation, measured or "-", f"**{c.verdict}**"])
    if claims:
        L.append(_md_table(["#", "claim", "measured as", "measured", "verdict"], rows))
        L.append("")
        L.append("Thresholds were fixed before looking at the results; why the results differ from the paper's is "
                 "discussed in docs/reproduction.md.")
    else:
        L.append("Not applicable: the claims C1-C14 are the paper's about its Scenarios 1 and 2, and this scenario "
                 "is neither (docs/reproduction.md).")
    L.append("")
    return L


def _figures_section(figures: Mapping[str, str]) -> List[str]:
    """Links to the figures, then the figures themselves (empty without figures)."""
    if not figures:
        return []
    L = ["## Figures", ""]
    for name, fn in figures.items():
        L.append(f"- {name}: [{fn}]({fn})")
    L.append("")
    for name, fn in figures.items():
        L.append(f"![{name}]({fn})")
        L.append("")
    return L


def _ev_text(e: complex) -> str:
    return f"{e.real:.4g}" if abs(e.imag) < 1e-12 else f"{e.real:.4g} ± {abs(e.imag):.4g}j"


def _pairs(ev: np.ndarray) -> List[str]:
    """Eigenvalues as text, one entry per real value or conjugate pair, repeated ones merged."""
    seen: List[str] = []
    for e in ev:
        if e.imag < -1e-12:
            continue
        seen.append(_ev_text(e))
    out: List[str] = []
    for txt in seen:
        n = seen.count(txt)
        label = txt if n == 1 else f"{txt} (x{n})"
        if label not in out:
            out.append(label)
    return out


def _beyond_section(scenario: Scenario, results: Mapping[str, SimulationResult], targets: Sequence[TargetCheck],
                    closed_loop: Optional[ClosedLoopAnalysis]) -> List[str]:
    L: List[str] = ["## Beyond the paper: TDE-LQR", ""]
    forced = scenario.disturbance.kind == "white_noise"
    L.append("This project's swing-damping controller (docs/controllers.md, \"Beyond the paper: TDE-LQR\"; "
             "results and the tuning and Monte-Carlo studies: docs/beyond.md) checked against the targets it was "
             "built for, fixed before the runs. " +
             ("The white noise of this scenario acts on the payload itself, so some residual swing is forced: "
              "the swing target is relative to ASMC-TDE." if forced else
              "The disturbance is deterministic, so the swing must settle."))
    L.append("")
    others = [k for k in results if k != "tde_lqr"]
    hdr = ["#", "target", "threshold", "tde_lqr", "verdict"] + others
    rows = [[t.id, t.target, t.threshold, t.measured, f"**{t.verdict}**"] + [t.beside.get(k, "-") for k in others]
            for t in targets]
    L.append(_md_table(hdr, rows))
    L.append("")
    n_ok = sum(t.holds is True for t in targets)
    n_app = sum(t.holds is not None for t in targets)
    L.append(f"{n_ok} of {n_app} targets met.")
    L.append("")
    if closed_loop is not None:
        cl = closed_loop
        L.append("### Closed-loop eigenvalues")
        L.append("")
        L.append("TDE-LQR: `log(z) / T` of the eigenvalues z of `Phi - G K`, the per-axis discrete design model "
                 "(`tde_lqr_axis_model`: the swing sampled at T with the TDE inner loop's one-sample lag) of the "
                 "scenario's true plant, with the gain the controller designed on its nominal plant (`antisway "
                 "analyze closed-loop` also measures the decay on the full sampled loop). ASMC-TDE: the zero "
                 "dynamics on its sliding surface (eq. 16-20), which its gains Gamma, Lambda, K do not enter.")
        L.append("")
        rows = []
        for j, ax in enumerate("xy"):
            rows.append([f"TDE-LQR, {ax} axis, true plant", ", ".join(_pairs(cl.tde_lqr_true[j])),
                         f"{float(np.max(cl.tde_lqr_true[j].real)):.4g}"])
        for j, ax in enumerate("xy"):
            rows.append([f"TDE-LQR, {ax} axis, nominal (design)", ", ".join(_pairs(cl.tde_lqr_nominal[j])),
                         f"{float(np.max(cl.tde_lqr_nominal[j].real)):.4g}"])
        rows.append(["ASMC-TDE zero dynamics (both axes)", ", ".join(_pairs(cl.zero_dynamics)),
                     f"{cl.zero_dynamics_slowest:.4g}"])
        L.append(_md_table(["system", "eigenvalues [1/s]", "slowest real part [1/s]"], rows))
        L.append("")
        tc = (f"{-1 / cl.zero_dynamics_slowest:.0f} s" if cl.zero_dynamics_slowest < 0 else "none (undamped)")
        L.append(f"Slowest decay time constant: TDE-LQR {-1 / cl.tde_lqr_slowest:.3g} s, ASMC-TDE zero dynamics "
                 f"{tc}; the slowest mode decays {cl.ratio:.0f} times faster.")
        L.append("")
        if cl.measured_decay:
            pred = {"tde_lqr": cl.tde_lqr_slowest, "asmc_tde": cl.zero_dynamics_slowest}
            L.append("Slowest decay measured on the full nonlinear, sampled loop (reference held at the start, no "
                     "disturbance, the initial swing left to decay; fit of the swing envelope over the later half of "
                     "its decay), beside the prediction above: " +
                     "; ".join(f"{k} measured {v:.3g} 1/s" + (f", predicted {pred[k]:.3g} 1/s" if k in pred else "")
                               for k, v in cl.measured_decay.items()) +
                     ". The eigenvalues assume that the TDE inner loop delivers the commanded trolley acceleration "
                     "exactly; the measurement includes its one-sample delay and the finite M_const.")
            L.append("")
    return L
