"""The claims of the paper's section 4 as measurements: :func:`evaluate_claims`.

Each claim becomes a measurement with a threshold fixed beforehand (see :class:`ClaimCheck`
and :func:`evaluate_claims`); a comparison claim ("ASMC-TDE is better than SMC-SAC") is checked
against every baseline reading that was run.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from typing import Any, Dict, List, Mapping, Optional, Tuple

from antisway.experiments.paper import (
    INDICES,
    INITIAL_SWING_RAD,
    OUTPUTS,
    TABLES,
    TRACKING_ERROR_BOUND_M,
    log_distance,
    table_reduction,
)
from antisway.metrics import RESIDUAL_WINDOW_S, Metrics
from antisway.result import SimulationResult

__all__ = ["REDUCTION_TOLERANCE_PP", "TABLE_FACTOR", "ClaimCheck", "evaluate_claims", "fmt", "paper_row", "pct"]

#: A measured % reduction "reproduces" the paper's when within this many percentage points.
REDUCTION_TOLERANCE_PP = 10.0
#: Our index table "reproduces" the paper's when the mean |log10(ours/paper)| is below
#: log10(TABLE_FACTOR), i.e. within this factor on (geometric) average.
TABLE_FACTOR = 2.0
_ANGLE_TOL = 1e-9  # rad; the initial angle itself is 0.052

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


def pct(new: float, base: float) -> float:
    """Change of ``new`` against ``base`` in percent.

    Parameters
    ----------
    new, base : float
        The values.

    Returns
    -------
    float
        ``100 (new - base) / base``; NaN when ``base`` is 0.
    """
    return 100.0 * (new - base) / base if base else math.nan


def fmt(x: Optional[float], digits: int = 4) -> str:
    """A number for a table, ``"n/a"`` for None or NaN.

    Parameters
    ----------
    x : float or None
        The number.
    digits : int, optional
        Significant digits.

    Returns
    -------
    str
        The text.
    """
    if x is None or (isinstance(x, float) and math.isnan(x)):
        return "n/a"
    return f"{x:.{digits}g}"


@dataclass(frozen=True)
class _Runs:
    """What every claim reads: the runs, their metrics, the proposed controller and the baselines."""

    results: Mapping[str, SimulationResult]
    m: Mapping[str, Metrics]
    proposed: str
    base: List[str]
    has_p: bool


def _c1_tracking_error_bound(runs: _Runs) -> ClaimCheck:
    m = runs.m
    c = ClaimCheck("C1", "Tracking errors stay below 4 cm during the transient (Fig. 3, 8).",
                   "max |x - x_r| and max |y - y_r| over the whole run < 0.04 m, per controller.")
    for k, mk in m.items():
        e = mk.max_tracking_error_m
        c.rows.append((k, f"{100 * e[0]:.2f} cm, {100 * e[1]:.2f} cm", max(e) < TRACKING_ERROR_BOUND_M))
    return c


def _c2_errors_converge(runs: _Runs) -> ClaimCheck:
    m = runs.m
    c = ClaimCheck("C2", "The errors converge to zero once the payload reaches the goal.",
                   f"max |e_a| per axis over the last {RESIDUAL_WINDOW_S:g} s of the run (the reference arrives at "
                   "30 s) below 1 mm, per controller.")
    for k, mk in m.items():
        e = mk.residual_tracking_error_m
        c.rows.append((k, f"{1000 * e[0]:.2f} mm, {1000 * e[1]:.2f} mm", max(e) < mk.converged_error_m))
    return c


def _c3_smaller_steady_state_error(runs: _Runs) -> ClaimCheck:
    m, proposed, base, has_p = runs.m, runs.proposed, runs.base, runs.has_p
    c = ClaimCheck("C3", "ASMC-TDE has a smaller steady-state error and faster convergence than SMC-SAC.",
                   f"residual max |e_a| (last {RESIDUAL_WINDOW_S:g} s) of ASMC-TDE smaller than the baseline's on both axes.")
    if has_p:
        for b in base:
            ep, eb = m[proposed].residual_tracking_error_m, m[b].residual_tracking_error_m
            c.rows.append((f"{proposed} vs {b}", f"{1000 * max(ep):.2f} mm vs {1000 * max(eb):.2f} mm",
                           ep[0] < eb[0] and ep[1] < eb[1]))
    return c


def _c4_hook_swing_bound(runs: _Runs) -> ClaimCheck:
    m = runs.m
    c = ClaimCheck("C4", "The hook swing never exceeds its initial value 0.052 rad (Fig. 4, 9).",
                   "max |th1|, |th2| over the run <= 0.052 rad (+1e-9), per controller.")
    for k, mk in m.items():
        c.rows.append((k, f"{mk.max_hook_swing_rad:.4f} rad", mk.max_hook_swing_rad <= INITIAL_SWING_RAD + _ANGLE_TOL))
    return c


def _c5_hook_swing_reduced(runs: _Runs) -> ClaimCheck:
    m, proposed, base, has_p = runs.m, runs.proposed, runs.base, runs.has_p
    c = ClaimCheck("C5", "ASMC-TDE reduces the hook swing compared with SMC-SAC.",
                   "all four hook-swing indices (ISE, ITSE, IAE, ITAE) of ASMC-TDE below the baseline's.")
    if has_p:
        for b in base:
            hp, hb = m[proposed].indices["hook_swing"], m[b].indices["hook_swing"]
            n = sum(hp[i] < hb[i] for i in INDICES)
            c.rows.append((f"{proposed} vs {b}", f"{n} of 4 smaller (IAE {hp['IAE']:.3g} vs {hb['IAE']:.3g})", n == 4))
    return c


def _c6_payload_swing_bound(runs: _Runs) -> ClaimCheck:
    m = runs.m
    c = ClaimCheck("C6", "The payload swing stays below 0.052 rad under all conditions (Fig. 5, 10).",
                   "max |th3|, |th4| over the run <= 0.052 rad (+1e-9), per controller.")
    for k, mk in m.items():
        c.rows.append((k, f"{mk.max_payload_swing_rad:.4f} rad", mk.max_payload_swing_rad <= INITIAL_SWING_RAD + _ANGLE_TOL))
    return c


def _c7_every_index_better(runs: _Runs) -> ClaimCheck:
    m, proposed, base, has_p = runs.m, runs.proposed, runs.base, runs.has_p
    c = ClaimCheck("C7", "ASMC-TDE is better than SMC-SAC on every index of Tables 2-3.",
                   "each of the 12 indices (3 outputs x ISE, ITSE, IAE, ITAE) of ASMC-TDE below the baseline's.")
    if has_p:
        for b in base:
            n = sum(m[proposed].indices[o][i] < m[b].indices[o][i] for o in OUTPUTS for i in INDICES)
            c.rows.append((f"{proposed} vs {b}", f"{n} of 12 smaller", n == 12))
    return c


def _c8_table_reductions(runs: _Runs) -> ClaimCheck:
    m, proposed, base, has_p = runs.m, runs.proposed, runs.base, runs.has_p
    c = ClaimCheck("C8", "The % reductions of Tables 2-3 (trolley 60.4/79.5/53.7/68.1 %, hook 67.9/87.2 % "
                         "for ISE/ITSE, payload 32.9/31/19.3/17.9 %).",
                   f"our reduction 100 (B - ASMC-TDE) / B within {REDUCTION_TOLERANCE_PP:g} percentage points of "
                   "the paper's, for each of the 12 indices (the hook's IAE/ITAE from the tables).")
    if has_p:
        for b in base:
            hits = 0
            for o in OUTPUTS:
                for i in INDICES:
                    ours = -pct(m[proposed].indices[o][i], m[b].indices[o][i])
                    hits += abs(ours - table_reduction(o, i)) <= REDUCTION_TOLERANCE_PP
            ours_tr = -pct(m[proposed].indices["trolley_position"]["ISE"], m[b].indices["trolley_position"]["ISE"])
            c.rows.append((f"{proposed} vs {b}", f"{hits} of 12 within {REDUCTION_TOLERANCE_PP:g} pp "
                                                 f"(trolley ISE: {ours_tr:+.1f} % vs paper 60.4 %)", hits == 12))
    return c


def _c9_smaller_force(runs: _Runs) -> ClaimCheck:
    m, proposed, base, has_p = runs.m, runs.proposed, runs.base, runs.has_p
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
    return c


def _c10_force_decays(runs: _Runs) -> ClaimCheck:
    m, proposed, base, has_p = runs.m, runs.proposed, runs.base, runs.has_p
    c = ClaimCheck("C10", "In steady state the ASMC-TDE force decays towards zero while SMC-SAC keeps a large amplitude.",
                   f"RMS force over the last {RESIDUAL_WINDOW_S:g} s of ASMC-TDE below the baseline's, on both axes.")
    if has_p:
        for b in base:
            p, q = m[proposed].residual_force_rms_N, m[b].residual_force_rms_N
            c.rows.append((f"{proposed} vs {b}", f"{p[0]:.3g}/{p[1]:.3g} N vs {q[0]:.3g}/{q[1]:.3g} N",
                           p[0] < q[0] and p[1] < q[1]))
    return c


def _c11_less_chattering(runs: _Runs) -> ClaimCheck:
    m, proposed, base, has_p = runs.m, runs.proposed, runs.base, runs.has_p
    c = ClaimCheck("C11", "ASMC-TDE suppresses chattering better than SMC-SAC (section 5.2, conclusions).",
                   "total variation of F per second of ASMC-TDE below the baseline's, on both axes.")
    if has_p:
        for b in base:
            p, q = m[proposed].chattering_N_per_s, m[b].chattering_N_per_s
            c.rows.append((f"{proposed} vs {b}", f"{p[0]:.4g}/{p[1]:.4g} N/s vs {q[0]:.4g}/{q[1]:.4g} N/s",
                           p[0] < q[0] and p[1] < q[1]))
    return c


def _c12_stays_stable(runs: _Runs) -> ClaimCheck:
    results = runs.results
    c = ClaimCheck("C12", "The closed loop stays stable under both disturbances and the parameter change.",
                   "the run completes its duration without divergence or plant failure, per controller.")
    for k, r in results.items():
        c.rows.append((k, r.message, bool(r.success)))
    return c


def _c13_proof_condition(runs: _Runs) -> ClaimCheck:
    results = runs.results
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
    return c


def _c14_table_values(runs: _Runs) -> ClaimCheck:
    m, results = runs.m, runs.results
    c = ClaimCheck("C14", "The index values of Tables 2-3 themselves.",
                   f"mean |log10(ours / paper)| over the 12 indices below log10({TABLE_FACTOR:g}) = "
                   f"{math.log10(TABLE_FACTOR):.3f} (within a factor {TABLE_FACTOR:g} on geometric average); "
                   "ASMC-TDE against the paper's ASMC-TDE rows, each SMC-SAC reading against the baseline rows.")
    for k, r in results.items():
        row = paper_row(r.controller_kind)
        if row is None:
            c.rows.append((k, "no paper row", None))
            continue
        d = log_distance(m[k].index_table(), TABLES[row])
        c.rows.append((k, f"distance {d:.3f} (factor {10 ** d:.2f})", d < math.log10(TABLE_FACTOR)))
    return c


#: The claims of section 4, in the order of the text.
_CLAIMS = (
    _c1_tracking_error_bound, _c2_errors_converge, _c3_smaller_steady_state_error, _c4_hook_swing_bound,
    _c5_hook_swing_reduced, _c6_payload_swing_bound, _c7_every_index_better, _c8_table_reductions,
    _c9_smaller_force, _c10_force_decays, _c11_less_chattering, _c12_stays_stable, _c13_proof_condition,
    _c14_table_values,
)


def evaluate_claims(results: Mapping[str, SimulationResult], proposed: str = "asmc_tde") -> List[ClaimCheck]:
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
    runs = _Runs(results, m, proposed, [k for k in results if k != proposed], proposed in results)
    return [claim(runs) for claim in _CLAIMS]


def paper_row(kind: str) -> Optional[str]:
    """The row of Tables 2-3 a concrete controller is compared with.

    Parameters
    ----------
    kind : str
        ``SimulationResult.controller_kind``.

    Returns
    -------
    str or None
        ``"asmc_tde"``, ``"smc_sac"`` (both readings), or None (no paper row).
    """
    if kind == "asmc_tde":
        return "asmc_tde"
    if kind.startswith("smc_sac"):
        return "smc_sac"
    return None
