"""Files ``antisway run`` writes: ``metrics.json``, ``details.json``, ``report.md``, and the claim
checks of section 4.

Every file is written atomically: into a temporary file in the destination folder, then
renamed over the destination (``os.replace``), so a reader never sees half a file.

Claim checks turn each claim of the paper's section 4 into a measurement with a threshold fixed
beforehand (see :data:`CLAIMS`); a comparison claim ("ASMC-TDE is better than SMC-SAC") is
checked against every baseline reading that was run.
"""

from __future__ import annotations

import json
import math
import os
import tempfile
from dataclasses import dataclass, field
from typing import Any, Dict, List, Mapping, Optional, Sequence, Tuple

import numpy as np

from antisway.paper import (
    INDICES,
    INITIAL_SWING_RAD,
    OUTPUT_LABELS,
    OUTPUTS,
    STATED_REDUCTIONS_PERCENT,
    TABLES,
    TRACKING_ERROR_BOUND_M,
    log_distance,
    table_reduction,
)

__all__ = [
    "BEYOND_THRESHOLDS",
    "ClaimCheck",
    "TargetCheck",
    "REDUCTION_TOLERANCE_PP",
    "TABLE_FACTOR",
    "atomic_write_bytes",
    "atomic_write_text",
    "details_document",
    "evaluate_claims",
    "evaluate_targets",
    "metrics_document",
    "render_report",
    "write_json",
]

#: A measured % reduction "reproduces" the paper's when within this many percentage points.
REDUCTION_TOLERANCE_PP = 10.0
#: Our index table "reproduces" the paper's when the mean |log10(ours/paper)| is below
#: log10(TABLE_FACTOR), i.e. within this factor on (geometric) average.
TABLE_FACTOR = 2.0
_ANGLE_TOL = 1e-9  # rad; the initial angle itself is 0.052


def _umask() -> int:
    mask = os.umask(0o022)
    os.umask(mask)
    return mask


def atomic_write_bytes(path: "os.PathLike[str] | str", data: bytes) -> None:
    """Write ``data`` to ``path`` atomically (temporary file + ``os.replace``).

    Parameters
    ----------
    path : str or os.PathLike
        Destination file; its folder must exist.
    data : bytes
        Content.
    """
    path = os.fspath(path)
    d = os.path.dirname(os.path.abspath(path))
    fd, tmp = tempfile.mkstemp(prefix=".tmp-", dir=d)
    try:
        os.chmod(tmp, 0o666 & ~_umask())
        with os.fdopen(fd, "wb") as fh:
            fh.write(data)
            fh.flush()
            os.fsync(fh.fileno())
        os.replace(tmp, path)
    except BaseException:
        if os.path.exists(tmp):
            os.unlink(tmp)
        raise


def atomic_write_text(path: "os.PathLike[str] | str", text: str) -> None:
    """Write UTF-8 text to ``path`` atomically.

    Parameters
    ----------
    path : str or os.PathLike
        Destination file.
    text : str
        Content.
    """
    atomic_write_bytes(path, text.encode("utf-8"))


def _finite(v: Any) -> Any:
    if isinstance(v, float) and not math.isfinite(v):
        return None
    if isinstance(v, dict):
        return {k: _finite(x) for k, x in v.items()}
    if isinstance(v, (list, tuple)):
        return [_finite(x) for x in v]
    return v


def write_json(path: "os.PathLike[str] | str", doc: Mapping[str, Any]) -> None:
    """Write a JSON document atomically (non-finite floats become ``null``).

    Parameters
    ----------
    path : str or os.PathLike
        Destination file.
    doc : mapping
        JSON-serialisable content.
    """
    atomic_write_text(path, json.dumps(_finite(dict(doc)), indent=2, allow_nan=False) + "\n")


def metrics_document(scenario_name: str, results: Mapping[str, Any]) -> Dict[str, Any]:
    """The ``metrics.json`` document.

    Parameters
    ----------
    scenario_name : str
        Scenario name.
    results : mapping of str to SimulationResult
        Runs keyed as requested (``--controllers`` names).

    Returns
    -------
    dict
        ``{"scenario": name, "controllers": {name: Metrics.to_json_dict(), ...}}``.
    """
    return {"scenario": scenario_name,
            "controllers": {k: r.metrics().to_json_dict() for k, r in results.items()}}


@dataclass
class ClaimCheck:
    """One claim of section 4, how it is measured, and the outcome per subject.

    Parameters
    ----------
    id : str
        Short identifier (``"C1"``...).
    claim : str
        The claim, paraphrased.
    interpretation : str
        What is measured and the threshold.
    rows : list of (str, str, bool or None)
        Per subject (a controller, or "asmc_tde vs B"): the measured value and whether the
        claim holds for it (None: not applicable).
    """

    id: str
    claim: str
    interpretation: str
    rows: List[Tuple[str, str, Optional[bool]]] = field(default_factory=list)

    @property
    def verdict(self) -> str:
        """``"reproduces"``, ``"does not reproduce"``, ``"partly"`` or ``"n/a"``."""
        vals = [v for _, _, v in self.rows if v is not None]
        if not vals:
            return "n/a"
        if all(vals):
            return "reproduces"
        if not any(vals):
            return "does not reproduce"
        return "partly"

    def to_dict(self) -> Dict[str, Any]:
        """Plain-data form for ``details.json``.

        Returns
        -------
        dict
            id, claim, interpretation, verdict and rows.
        """
        return {"id": self.id, "claim": self.claim, "interpretation": self.interpretation,
                "verdict": self.verdict,
                "rows": [{"subject": s, "measured": m, "holds": v} for s, m, v in self.rows]}


def _pct(new: float, base: float) -> float:
    return 100.0 * (new - base) / base if base else math.nan


def _fmt(x: float, digits: int = 4) -> str:
    if x is None or (isinstance(x, float) and math.isnan(x)):
        return "n/a"
    return f"{x:.{digits}g}"


def evaluate_claims(results: Mapping[str, Any], proposed: str = "asmc_tde") -> List[ClaimCheck]:
    """Check every claim of section 4 against a set of runs of one scenario.

    Parameters
    ----------
    results : mapping of str to SimulationResult
        Runs by controller name; comparison claims need ``proposed`` and at least one other.
    proposed : str, optional
        The paper's controller.

    Returns
    -------
    list of ClaimCheck
        In the order of the text.
    """
    m = {k: r.metrics() for k, r in results.items()}
    base = [k for k in results if k != proposed]
    has_p = proposed in results
    claims: List[ClaimCheck] = []

    c = ClaimCheck("C1", "Tracking errors stay below 4 cm during the transient (Fig. 3, 8).",
                   "max |x - x_r| and max |y - y_r| over the whole run < 0.04 m, per controller.")
    for k, mk in m.items():
        e = mk.max_tracking_error_m
        c.rows.append((k, f"{100 * e[0]:.2f} cm, {100 * e[1]:.2f} cm", max(e) < TRACKING_ERROR_BOUND_M))
    claims.append(c)

    c = ClaimCheck("C2", "The errors converge to zero once the payload reaches the goal.",
                   "max |e_a| per axis over the last 5 s of the run (t >= 45 s; the reference arrives at "
                   "30 s) below 1 mm, per controller.")
    for k, mk in m.items():
        e = mk.residual_tracking_error_m
        c.rows.append((k, f"{1000 * e[0]:.2f} mm, {1000 * e[1]:.2f} mm", max(e) < mk.converged_error_m))
    claims.append(c)

    c = ClaimCheck("C3", "ASMC-TDE has a smaller steady-state error and faster convergence than SMC-SAC.",
                   "residual max |e_a| (last 5 s) of ASMC-TDE smaller than the baseline's on both axes.")
    if has_p:
        for b in base:
            ep, eb = m[proposed].residual_tracking_error_m, m[b].residual_tracking_error_m
            c.rows.append((f"{proposed} vs {b}", f"{1000 * max(ep):.2f} mm vs {1000 * max(eb):.2f} mm",
                           ep[0] < eb[0] and ep[1] < eb[1]))
    claims.append(c)

    c = ClaimCheck("C4", "The hook swing never exceeds its initial value 0.052 rad (Fig. 4, 9).",
                   "max |th1|, |th2| over the run <= 0.052 rad (+1e-9), per controller.")
    for k, mk in m.items():
        c.rows.append((k, f"{mk.max_hook_swing_rad:.4f} rad", mk.max_hook_swing_rad <= INITIAL_SWING_RAD + _ANGLE_TOL))
    claims.append(c)

    c = ClaimCheck("C5", "ASMC-TDE reduces the hook swing compared with SMC-SAC.",
                   "all four hook-swing indices (ISE, ITSE, IAE, ITAE) of ASMC-TDE below the baseline's.")
    if has_p:
        for b in base:
            hp, hb = m[proposed].indices["hook_swing"], m[b].indices["hook_swing"]
            n = sum(hp[i] < hb[i] for i in INDICES)
            c.rows.append((f"{proposed} vs {b}", f"{n} of 4 smaller (IAE {hp['IAE']:.3g} vs {hb['IAE']:.3g})", n == 4))
    claims.append(c)

    c = ClaimCheck("C6", "The payload swing stays below 0.052 rad under all conditions (Fig. 5, 10).",
                   "max |th3|, |th4| over the run <= 0.052 rad (+1e-9), per controller.")
    for k, mk in m.items():
        c.rows.append((k, f"{mk.max_payload_swing_rad:.4f} rad", mk.max_payload_swing_rad <= INITIAL_SWING_RAD + _ANGLE_TOL))
    claims.append(c)

    c = ClaimCheck("C7", "ASMC-TDE is better than SMC-SAC on every index of Tables 2-3.",
                   "each of the 12 indices (3 outputs x ISE, ITSE, IAE, ITAE) of ASMC-TDE below the baseline's.")
    if has_p:
        for b in base:
            n = sum(m[proposed].indices[o][i] < m[b].indices[o][i] for o in OUTPUTS for i in INDICES)
            c.rows.append((f"{proposed} vs {b}", f"{n} of 12 smaller", n == 12))
    claims.append(c)

    c = ClaimCheck("C8", "The % reductions of Tables 2-3 (trolley 60.4/79.5/53.7/68.1 %, hook 67.9/87.2 % "
                         "for ISE/ITSE, payload 32.9/31/19.3/17.9 %).",
                   f"our reduction 100 (B - ASMC-TDE) / B within {REDUCTION_TOLERANCE_PP:g} percentage points of "
                   "the paper's, for each of the 12 indices (the hook's IAE/ITAE from the tables).")
    if has_p:
        for b in base:
            hits = 0
            for o in OUTPUTS:
                for i in INDICES:
                    ours = -_pct(m[proposed].indices[o][i], m[b].indices[o][i])
                    hits += abs(ours - table_reduction(o, i)) <= REDUCTION_TOLERANCE_PP
            ours_tr = -_pct(m[proposed].indices["trolley_position"]["ISE"], m[b].indices["trolley_position"]["ISE"])
            c.rows.append((f"{proposed} vs {b}", f"{hits} of 12 within {REDUCTION_TOLERANCE_PP:g} pp "
                                                 f"(trolley ISE: {ours_tr:+.1f} % vs paper 60.4 %)", hits == 12))
    claims.append(c)

    c = ClaimCheck("C9", "ASMC-TDE needs a much smaller control force than SMC-SAC (Fig. 6, 11).",
                   "peak |F| and RMS F of ASMC-TDE below the baseline's, on both axes.")
    if has_p:
        for b in base:
            p, q = m[proposed], m[b]
            ok = all(p.force_peak_N[j] < q.force_peak_N[j] and p.force_rms_N[j] < q.force_rms_N[j] for j in range(2))
            c.rows.append((f"{proposed} vs {b}",
                           f"peak {p.force_peak_N[0]:.3g}/{p.force_peak_N[1]:.3g} N vs {q.force_peak_N[0]:.3g}/"
                           f"{q.force_peak_N[1]:.3g} N; RMS {p.force_rms_N[0]:.3g}/{p.force_rms_N[1]:.3g} N vs "
                           f"{q.force_rms_N[0]:.3g}/{q.force_rms_N[1]:.3g} N", ok))
    claims.append(c)

    c = ClaimCheck("C10", "In steady state the ASMC-TDE force decays towards zero while SMC-SAC keeps a large amplitude.",
                   "RMS force over the last 5 s of ASMC-TDE below the baseline's, on both axes.")
    if has_p:
        for b in base:
            p, q = m[proposed].residual_force_rms_N, m[b].residual_force_rms_N
            c.rows.append((f"{proposed} vs {b}", f"{p[0]:.3g}/{p[1]:.3g} N vs {q[0]:.3g}/{q[1]:.3g} N",
                           p[0] < q[0] and p[1] < q[1]))
    claims.append(c)

    c = ClaimCheck("C11", "ASMC-TDE suppresses chattering better than SMC-SAC (section 5.2, conclusions).",
                   "total variation of F per second of ASMC-TDE below the baseline's, on both axes.")
    if has_p:
        for b in base:
            p, q = m[proposed].chattering_N_per_s, m[b].chattering_N_per_s
            c.rows.append((f"{proposed} vs {b}", f"{p[0]:.4g}/{p[1]:.4g} N/s vs {q[0]:.4g}/{q[1]:.4g} N/s",
                           p[0] < q[0] and p[1] < q[1]))
    claims.append(c)

    c = ClaimCheck("C12", "The closed loop stays stable under both disturbances and the parameter change.",
                   "the run completes its duration without divergence or plant failure, per controller.")
    for k, r in results.items():
        c.rows.append((k, r.message, bool(r.success)))
    claims.append(c)

    c = ClaimCheck("C13", "The sufficient condition of the proof (eq. 14), Lambda_min > ||M_const^-1 sigma||.",
                   "sigma = f_hat - f_a with f_a = F - M_const qdd_a from the true plant acceleration; the "
                   "condition must hold at every control sample.")
    for k, r in results.items():
        sc = r.stability_condition()
        if sc is None:
            c.rows.append((k, "gains unknown", None))
        else:
            c.rows.append((k, f"holds at {100 * sc.fraction:.1f} % of samples (median xi {sc.xi_median:.3g} vs "
                              f"Lambda_min {sc.lambda_min:g})", sc.holds == sc.samples))
    claims.append(c)

    c = ClaimCheck("C14", "The index values of Tables 2-3 themselves.",
                   f"mean |log10(ours / paper)| over the 12 indices below log10({TABLE_FACTOR:g}) = "
                   f"{math.log10(TABLE_FACTOR):.3f} (within a factor {TABLE_FACTOR:g} on geometric average); "
                   "ASMC-TDE against the paper's ASMC-TDE rows, each SMC-SAC reading against the baseline rows.")
    for k, r in results.items():
        row = _paper_row(r.controller_kind)
        if row is None:
            c.rows.append((k, "no paper row", None))
            continue
        d = log_distance(m[k].index_table(), TABLES[row])
        c.rows.append((k, f"distance {d:.3f} (factor {10 ** d:.2f})", d < math.log10(TABLE_FACTOR)))
    claims.append(c)
    return claims


#: Thresholds of the targets of this project's swing-damping controller (docs/beyond.md, the
#: issue that asked for it), fixed before the runs. Ratios are against ASMC-TDE in the same
#: scenario.
BEYOND_THRESHOLDS: Dict[str, float] = {
    "settled_swing_rad": 0.005,      # hook and payload, for t > arrival + settle_delay_s
    "settle_delay_s": 10.0,
    "transport_error_m": 0.04,       # max |e_a| for t <= arrival
    "final_error_m": 0.005,          # max |e_a| over the last 5 s
    "residual_payload_ratio": 0.5,   # white noise: residual payload swing <= 0.5 x ASMC-TDE's
    "peak_force_ratio": 1.5,         # per axis, <= 1.5 x ASMC-TDE's
    "chattering_ratio": 1.0,         # per axis, no higher than ASMC-TDE's
    "eigenvalue_ratio": 10.0,        # slowest real part at least 10 x further left
}


@dataclass
class TargetCheck:
    """One target of the swing-damping controller, measured, with the other controllers beside.

    Parameters
    ----------
    id : str
        ``"T1"``...
    target : str
        What is asked.
    threshold : str
        The threshold, as text.
    measured : str
        The proposed controller's value.
    holds : bool or None
        Whether the target is met (None: not applicable, e.g. ASMC-TDE was not run).
    beside : dict of str to str
        The same quantity for each other controller that was run.
    """

    id: str
    target: str
    threshold: str
    measured: str
    holds: Optional[bool]
    beside: Dict[str, str] = field(default_factory=dict)

    @property
    def verdict(self) -> str:
        """``"pass"``, ``"fail"`` or ``"n/a"``."""
        return "n/a" if self.holds is None else ("pass" if self.holds else "fail")

    def to_dict(self) -> Dict[str, Any]:
        """Plain-data form for ``details.json``.

        Returns
        -------
        dict
            Every field and the verdict.
        """
        return {"id": self.id, "target": self.target, "threshold": self.threshold, "measured": self.measured,
                "holds": self.holds, "verdict": self.verdict, "beside": dict(self.beside)}


def _mm(x: float) -> str:
    return f"{1000 * x:.2f} mm"


def _cm(x: float) -> str:
    return f"{100 * x:.2f} cm"


def _rad(x: float) -> str:
    return "n/a" if x is None or not math.isfinite(x) else f"{x:.3g} rad"


def evaluate_targets(scenario: Any, results: Mapping[str, Any], proposed: str = "tde_lqr",
                     reference: str = "asmc_tde", closed_loop: Any = None) -> List[TargetCheck]:
    """Check the targets of the swing-damping controller in one scenario (docs/beyond.md).

    A scenario with a white-noise disturbance forces some residual swing: there the swing
    target is relative (residual payload swing at most half of ASMC-TDE's); otherwise the
    hook and payload must settle below 0.005 rad from ``arrival + 10 s`` on and the trolley
    end within 5 mm. In both: tracking error during transport < 4 cm, peak force per axis at
    most 1.5 x ASMC-TDE's, chattering per axis no higher than ASMC-TDE's, and the slowest
    closed-loop eigenvalue at least 10 times further left than ASMC-TDE's zero dynamics
    (:data:`BEYOND_THRESHOLDS`).

    Parameters
    ----------
    scenario : Scenario
        The scenario run.
    results : mapping of str to SimulationResult
        Runs by name; must contain ``proposed``.
    proposed : str, optional
        The controller checked.
    reference : str, optional
        The controller the relative targets compare with.
    closed_loop : ClosedLoopAnalysis, optional
        Default: :func:`antisway.analysis.closed_loop_analysis` of ``scenario``.

    Returns
    -------
    list of TargetCheck
        One per target that applies to the scenario.
    """
    from antisway.analysis import closed_loop_analysis, run_summary

    th = BEYOND_THRESHOLDS
    if proposed not in results:
        raise ValueError(f"evaluate_targets: no run named {proposed!r}")
    rows = {k: run_summary(r, settle_delay=th["settle_delay_s"]) for k, r in results.items()}
    p = rows[proposed]
    ref = rows.get(reference)
    others = [k for k in results if k != proposed]
    forced = scenario.disturbance.kind == "white_noise"
    settle_at = scenario.arrival_time + th["settle_delay_s"]
    out: List[TargetCheck] = []

    def beside(fmt: Any) -> Dict[str, str]:
        return {k: fmt(rows[k]) for k in others}

    def add(target: str, threshold: str, fmt: Any, holds: Optional[bool]) -> None:
        out.append(TargetCheck(f"T{len(out) + 1}", target, threshold, fmt(p), holds, beside(fmt)))

    add("runs to the end (no divergence, no controller fault)", "completed, 0 faulty samples",
        lambda r: f"{r['status'].lower()}, {r['faulty_samples']} faulty", p["completed"] and p["faulty_samples"] == 0)
    if not forced:
        applies = scenario.duration > settle_at
        for what, key in (("hook", "settled_hook_rad"), ("payload", "settled_payload_rad")):
            add(f"{what} swing amplitude from {th['settle_delay_s']:g} s after arrival (t > {settle_at:g} s)",
                f"< {th['settled_swing_rad']:g} rad", lambda r, key=key: _rad(r[key]),
                (p[key] < th["settled_swing_rad"]) if applies and p["completed"] else None)
    add(f"tracking error during transport (t <= {scenario.arrival_time:g} s), max over x, y",
        f"< {100 * th['transport_error_m']:g} cm", lambda r: _cm(r["transport_error_m"]),
        p["transport_error_m"] < th["transport_error_m"])
    if not forced:
        add("tracking error at the end (last 5 s), max over x, y", f"< {1000 * th['final_error_m']:g} mm",
            lambda r: _mm(r["final_error_m"]), p["final_error_m"] < th["final_error_m"])
    else:
        lim = None if ref is None else th["residual_payload_ratio"] * ref["residual_payload_rad"]
        add("residual payload swing (last 5 s), forced by the noise on the payload",
            f"<= {th['residual_payload_ratio']:g} x {reference}'s" + ("" if lim is None else f" = {lim:.3g} rad"),
            lambda r: _rad(r["residual_payload_rad"]), None if lim is None else p["residual_payload_rad"] <= lim)
    for what, key, ratio, unit in (("peak force", "peak_force", "peak_force_ratio", "N"),
                                   ("chattering (total variation of F per second)", "chattering", "chattering_ratio",
                                    "N/s")):
        suffix = "_N" if key == "peak_force" else "_N_per_s"
        fmt = (lambda r, key=key, suffix=suffix, unit=unit:
               f"{r[f'{key}_x{suffix}']:.4g} / {r[f'{key}_y{suffix}']:.4g} {unit}")
        if ref is None:
            add(f"{what} per axis x / y", f"<= {th[ratio]:g} x {reference}'s", fmt, None)
            continue
        lims = [th[ratio] * ref[f"{key}_{a}{suffix}"] for a in "xy"]
        ok = all(p[f"{key}_{a}{suffix}"] <= lims[j] for j, a in enumerate("xy"))
        add(f"{what} per axis x / y", f"<= {th[ratio]:g} x {reference}'s = {lims[0]:.4g} / {lims[1]:.4g} {unit}",
            fmt, ok)
    cl = closed_loop if closed_loop is not None else closed_loop_analysis(scenario)
    out.append(TargetCheck(
        f"T{len(out) + 1}", "slowest closed-loop eigenvalue (A - B K, true plant, gain from the nominal) against "
        "ASMC-TDE's zero dynamics (eq. 16-20)",
        f"real part <= {th['eigenvalue_ratio']:g} x {cl.zero_dynamics_slowest:.4g} = "
        f"{th['eigenvalue_ratio'] * cl.zero_dynamics_slowest:.4g} 1/s",
        f"{cl.tde_lqr_slowest:.4g} 1/s ({cl.ratio:.0f} x)", cl.ratio >= th["eigenvalue_ratio"],
        {k: (f"{cl.zero_dynamics_slowest:.4g} 1/s (zero dynamics)" if results[k].controller_kind == "asmc_tde"
             else "-") for k in others}))
    return out


def _paper_row(kind: str) -> Optional[str]:
    if kind == "asmc_tde":
        return "asmc_tde"
    if kind.startswith("smc_sac"):
        return "smc_sac"
    return None


def details_document(scenario: Any, results: Mapping[str, Any], claims: Sequence[ClaimCheck],
                     targets: Optional[Sequence[TargetCheck]] = None, closed_loop: Any = None) -> Dict[str, Any]:
    """Everything behind the report, as data (``details.json``).

    Parameters
    ----------
    scenario : Scenario
        The scenario run.
    results : mapping of str to SimulationResult
        The runs.
    claims : sequence of ClaimCheck
        From :func:`evaluate_claims`.
    targets : sequence of TargetCheck, optional
        From :func:`evaluate_targets` (key ``targets``, omitted when None).
    closed_loop : ClosedLoopAnalysis, optional
        From :func:`antisway.analysis.closed_loop_analysis` (key ``closed_loop``).

    Returns
    -------
    dict
        Scenario definition, per run its status, full metrics, stability condition and
        distance to the paper's rows, and the claim checks (and the targets and eigenvalues
        when given).
    """
    runs = {}
    for k, r in results.items():
        sc = r.stability_condition()
        row = _paper_row(r.controller_kind)
        runs[k] = {
            "controller": r.controller_kind,
            "status": r.status.name,
            "message": r.message,
            "samples": r.samples,
            "t_end": r.t_end,
            "metrics": r.metrics().to_dict(),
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


def render_report(scenario: Any, results: Mapping[str, Any], claims: Sequence[ClaimCheck],
                  figures: Mapping[str, str], command: str, targets: Optional[Sequence[TargetCheck]] = None,
                  closed_loop: Any = None) -> str:
    """The ``report.md`` text.

    Parameters
    ----------
    scenario : Scenario
        The scenario run.
    results : mapping of str to SimulationResult
        The runs by name.
    claims : sequence of ClaimCheck
        From :func:`evaluate_claims`.
    figures : mapping of str to str
        Figure name to file name (relative to the report).
    command : str
        The command line that produced the report.
    targets : sequence of TargetCheck, optional
        From :func:`evaluate_targets`; with ``closed_loop`` they make the section "Beyond the
        paper: TDE-LQR" (computed here when omitted and a ``tde_lqr`` run is present).
    closed_loop : ClosedLoopAnalysis, optional
        The eigenvalues for that section.

    Returns
    -------
    str
        Markdown.
    """
    from antisway.controllers import SMC_SAC_ALIAS

    m = {k: r.metrics() for k, r in results.items()}
    L: List[str] = []
    L.append(f"# antisway run: {scenario.name}")
    L.append("")
    L.append(f"Reproduce: `{command}`")
    L.append("")
    L.append(scenario.description or "(no description)")
    L.append("")
    diff = {k: (scenario.nominal.to_dict()[k], v) for k, v in scenario.plant.to_dict().items()
            if scenario.nominal.to_dict()[k] != v}
    dist = scenario.disturbance
    dtext = dist.kind
    if dist.kind == "white_noise":
        dtext += (f", stddev {list(map(float, dist.stddev))}, new value every {dist.hold_period:g} s, "
                  f"seed {dist.seed}")
    L.append(_md_table(["setting", "value"], [
        ["duration / T / plant step", f"{scenario.duration:g} s / {scenario.T:g} s / {scenario.plant_step:g} s (RK4)"],
        ["initial q", str([float(x) for x in scenario.q0])],
        ["reference", f"{list(map(float, scenario.reference.start))} -> {list(map(float, scenario.reference.goal))} m in "
                      f"T_x, T_y = {list(map(float, scenario.reference.duration))} s"],
        ["disturbance", dtext],
        ["plant vs controllers' nominal", ", ".join(f"{k}: true {v[1]:g}, nominal {v[0]:g}" for k, v in diff.items())
         or "identical"],
        ["friction / damping (assumed, docs/model.md)",
         ", ".join(f"{k}={scenario.plant.to_dict()[k]:g}" for k in ("f_rx", "eps_x", "k_rx", "d_x", "d_y", "d_1", "d_3"))],
    ]))
    L.append("")
    L.append(f"`smc_sac` is an alias of `{SMC_SAC_ALIAS}` (decided by measurement, docs/reproduction.md).")
    L.append("")
    L.append("## Runs")
    L.append("")
    L.append(_md_table(["name", "controller", "status", "samples", "t_end [s]", "saturated", "faulty"],
                       [[k, r.controller_kind, r.message, str(r.samples), f"{r.t_end:g}", str(r.saturated_samples),
                         str(r.faulty_samples)] for k, r in results.items()]))
    L.append("")
    L.append("## Tables 2-3: our indices beside the paper's")
    L.append("")
    L.append("Trapezoidal rule on the 2 ms control grid over the whole run; trolley: e_a = q_a - q_r summed over "
             "x, y; hook: th1 + th2; payload: th3 + th4. The paper's baseline rows are labelled \"ASMC\" in its "
             "tables, and the paper does not say which scenario Tables 2-3 belong to: the same paper values are "
             "shown in both scenarios' reports.")
    L.append("")
    rows = []
    for o in OUTPUTS:
        for k in results:
            rows.append([OUTPUT_LABELS[o], f"{k} (ours)"] + [_fmt(m[k].indices[o][i], 5) for i in INDICES])
        rows.append([OUTPUT_LABELS[o], "ASMC-TDE (paper)"] + [_fmt(TABLES["asmc_tde"][o][i], 5) for i in INDICES])
        rows.append([OUTPUT_LABELS[o], "SMC-SAC (paper, \"ASMC\")"] + [_fmt(TABLES["smc_sac"][o][i], 5) for i in INDICES])
    L.append(_md_table(["output", "controller"] + list(INDICES), rows))
    L.append("")
    if "asmc_tde" in results and len(results) > 1:
        L.append("### Reduction of ASMC-TDE relative to each baseline, 100 (B - A) / B [%]")
        L.append("")
        rows = []
        for o in OUTPUTS:
            for b in results:
                if b == "asmc_tde":
                    continue
                rows.append([OUTPUT_LABELS[o], f"vs {b} (ours)"] +
                            [f"{-_pct(m['asmc_tde'].indices[o][i], m[b].indices[o][i]):+.1f}" for i in INDICES])
            rows.append([OUTPUT_LABELS[o], "paper (tables)"] + [f"{table_reduction(o, i):+.1f}" for i in INDICES])
            stated = STATED_REDUCTIONS_PERCENT.get(o, {})
            rows.append([OUTPUT_LABELS[o], "paper (text)"] + [f"{stated[i]:+.1f}" if i in stated else "-" for i in INDICES])
        L.append(_md_table(["output", "row"] + list(INDICES), rows))
        L.append("")
        L.append("Positive = ASMC-TDE smaller (a reduction, as the paper reports it); negative = ASMC-TDE larger.")
        L.append("")
    L.append("## Other measures")
    L.append("")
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
                     f"{mk.chattering_N_per_s[0]:.4g} / {mk.chattering_N_per_s[1]:.4g}"])
    L.append(_md_table(["controller", "max e_a x/y [cm]", "residual e_a x/y [mm]", "max hook [rad]",
                        "max payload [rad]", "residual hook [rad]", "residual payload [rad]", "peak F x/y [N]",
                        "RMS F x/y [N]", "residual RMS F x/y [N]", "chattering x/y [N/s]"], rows))
    L.append("")
    L.append("Residual = over the last 5 s of the run. Chattering = total variation of F per second.")
    L.append("")
    L.append("## Stability condition of the proof (eq. 14)")
    L.append("")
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
    L.append("## Claims of section 4")
    L.append("")
    rows = []
    for c in claims:
        measured = "; ".join(f"{s}: {mm} ({'yes' if v else 'no' if v is not None else 'n/a'})" for s, mm, v in c.rows)
        rows.append([c.id, c.claim, c.interpretation, measured or "-", f"**{c.verdict}**"])
    L.append(_md_table(["#", "claim", "measured as", "measured", "verdict"], rows))
    L.append("")
    L.append("Thresholds were fixed before looking at the results; why the results differ from the paper's is "
             "discussed in docs/reproduction.md.")
    L.append("")
    if targets is None and "tde_lqr" in results:
        from antisway.analysis import closed_loop_analysis

        closed_loop = closed_loop if closed_loop is not None else closed_loop_analysis(scenario)
        targets = evaluate_targets(scenario, results, closed_loop=closed_loop)
    if targets is not None:
        L.extend(_beyond_section(scenario, results, targets, closed_loop))
    if figures:
        L.append("## Figures")
        L.append("")
        for name, fn in figures.items():
            L.append(f"- {name}: [{fn}]({fn})")
        L.append("")
        for name, fn in figures.items():
            L.append(f"![{name}]({fn})")
            L.append("")
    return "\n".join(L)


def _ev_text(e: complex) -> str:
    return f"{e.real:.4g}" if abs(e.imag) < 1e-12 else f"{e.real:.4g} ± {abs(e.imag):.4g}j"


def _pairs(ev: Any) -> List[str]:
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


def _beyond_section(scenario: Any, results: Mapping[str, Any], targets: Sequence[TargetCheck],
                    closed_loop: Any) -> List[str]:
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
        L.append("TDE-LQR: `A - B K` of the per-axis swing model (`pendulum_axis_model`) of the scenario's true "
                 "plant, with the gain the controller designed on its nominal plant; this assumes the TDE inner loop "
                 "delivers the commanded trolley acceleration exactly (`antisway analyze closed-loop` also measures "
                 "the decay on the full sampled loop). ASMC-TDE: the zero dynamics on its sliding surface "
                 "(eq. 16-20), which its gains Gamma, Lambda, K do not enter.")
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
