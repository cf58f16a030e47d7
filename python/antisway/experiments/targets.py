"""The targets of this project's swing-damping controller (docs/beyond.md): :func:`evaluate_targets`.

The thresholds (:data:`BEYOND_THRESHOLDS`) were fixed before the runs; the ratios compare with
ASMC-TDE in the same scenario.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from typing import Any, Callable, Dict, List, Mapping, Optional

from antisway.analysis import ClosedLoopAnalysis, closed_loop_analysis, run_summary
from antisway.metrics import RESIDUAL_WINDOW_S
from antisway.result import SimulationResult
from antisway.scenario import Scenario

__all__ = ["BEYOND_THRESHOLDS", "TargetCheck", "evaluate_targets"]

#: Thresholds of the targets of this project's swing-damping controller (docs/beyond.md), fixed
#: before the runs. Ratios are against ASMC-TDE in the same scenario.
BEYOND_THRESHOLDS: Dict[str, float] = {
    "settled_swing_rad": 0.005,      # hook and payload, for t > arrival + settle_delay_s
    "settle_delay_s": 10.0,
    "transport_error_m": 0.04,       # max |e_a| for t <= arrival
    "final_error_m": 0.005,          # max |e_a| over the last RESIDUAL_WINDOW_S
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


def evaluate_targets(scenario: Scenario, results: Mapping[str, SimulationResult], proposed: str = "tde_lqr",
                     reference: str = "asmc_tde", closed_loop: Optional[ClosedLoopAnalysis] = None) -> List[TargetCheck]:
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
        Default: :func:`antisway.analysis.closed_loop_analysis` of ``scenario`` (eigenvalues
        only; nothing is simulated).

    Returns
    -------
    list of TargetCheck
        One per target that applies to the scenario.
    """
    th = BEYOND_THRESHOLDS
    if proposed not in results:
        raise ValueError(f"evaluate_targets: no run named {proposed!r}")
    rows = {k: run_summary(r, settle_delay=th["settle_delay_s"]) for k, r in results.items()}
    checks = _Checks(rows, proposed, [k for k in results if k != proposed])
    p = checks.p
    forced = scenario.disturbance.kind == "white_noise"
    checks.add("runs to the end (no divergence, no controller fault)", "completed, 0 faulty samples",
               lambda r: f"{r['status'].lower()}, {r['faulty_samples']} faulty",
               p["completed"] and p["faulty_samples"] == 0)
    if not forced:
        _settling_targets(checks, scenario)
    checks.add(f"tracking error during transport (t <= {scenario.arrival_time:g} s), max over x, y",
               f"< {100 * th['transport_error_m']:g} cm", lambda r: _cm(r["transport_error_m"]),
               p["transport_error_m"] < th["transport_error_m"])
    if not forced:
        checks.add(f"tracking error at the end (last {RESIDUAL_WINDOW_S:g} s), max over x, y",
                   f"< {1000 * th['final_error_m']:g} mm", lambda r: _mm(r["final_error_m"]),
                   p["final_error_m"] < th["final_error_m"])
    else:
        _residual_swing_target(checks, rows.get(reference), reference)
    _ratio_targets(checks, rows.get(reference), reference)
    _eigenvalue_target(checks, scenario, results, closed_loop)
    return checks.out


class _Checks:
    """The targets checked so far, and the run summaries they read (the proposed run's and the others')."""

    def __init__(self, rows: Dict[str, Dict[str, Any]], proposed: str, others: List[str]) -> None:
        self.rows, self.p, self.others = rows, rows[proposed], others
        self.out: List[TargetCheck] = []

    def add(self, target: str, threshold: str, fmt: Callable[[Dict[str, Any]], str], holds: Optional[bool]) -> None:
        """One target: the proposed run's value and verdict, and the other runs' values beside it."""
        beside = {k: fmt(self.rows[k]) for k in self.others}
        self.out.append(TargetCheck(f"T{len(self.out) + 1}", target, threshold, fmt(self.p), holds, beside))


def _settling_targets(checks: _Checks, scenario: Scenario) -> None:
    """Hook and payload settled from arrival + settle_delay_s on (n/a when the run ends before)."""
    th, p = BEYOND_THRESHOLDS, checks.p
    settle_at = scenario.arrival_time + th["settle_delay_s"]
    applies = scenario.duration > settle_at
    for what, key in (("hook", "settled_hook_rad"), ("payload", "settled_payload_rad")):
        checks.add(f"{what} swing amplitude from {th['settle_delay_s']:g} s after arrival (t > {settle_at:g} s)",
                   f"< {th['settled_swing_rad']:g} rad", lambda r, key=key: _rad(r[key]),
                   (p[key] < th["settled_swing_rad"]) if applies and p["completed"] else None)


def _residual_swing_target(checks: _Checks, ref: Optional[Dict[str, Any]], reference: str) -> None:
    """Under white noise: the residual payload swing against the reference run's (n/a without it)."""
    th, p = BEYOND_THRESHOLDS, checks.p
    lim = None if ref is None else th["residual_payload_ratio"] * ref["residual_payload_rad"]
    checks.add(f"residual payload swing (last {RESIDUAL_WINDOW_S:g} s), forced by the noise on the payload",
               f"<= {th['residual_payload_ratio']:g} x {reference}'s" + ("" if lim is None else f" = {lim:.3g} rad"),
               lambda r: _rad(r["residual_payload_rad"]), None if lim is None else p["residual_payload_rad"] <= lim)


def _ratio_targets(checks: _Checks, ref: Optional[Dict[str, Any]], reference: str) -> None:
    """Peak force and chattering per axis against the reference run's (n/a without it)."""
    th, p = BEYOND_THRESHOLDS, checks.p
    for what, key, ratio, unit in (("peak force", "peak_force", "peak_force_ratio", "N"),
                                   ("chattering (total variation of F per second)", "chattering", "chattering_ratio",
                                    "N/s")):
        suffix = "_N" if key == "peak_force" else "_N_per_s"
        fmt = (lambda r, key=key, suffix=suffix, unit=unit:
               f"{r[f'{key}_x{suffix}']:.4g} / {r[f'{key}_y{suffix}']:.4g} {unit}")
        if ref is None:
            checks.add(f"{what} per axis x / y", f"<= {th[ratio]:g} x {reference}'s", fmt, None)
            continue
        lims = [th[ratio] * ref[f"{key}_{a}{suffix}"] for a in "xy"]
        ok = all(p[f"{key}_{a}{suffix}"] <= lims[j] for j, a in enumerate("xy"))
        checks.add(f"{what} per axis x / y",
                   f"<= {th[ratio]:g} x {reference}'s = {lims[0]:.4g} / {lims[1]:.4g} {unit}", fmt, ok)


def _eigenvalue_target(checks: _Checks, scenario: Scenario, results: Mapping[str, SimulationResult],
                       closed_loop: Optional[ClosedLoopAnalysis]) -> None:
    """The slowest closed-loop eigenvalue against ASMC-TDE's zero dynamics."""
    th, out = BEYOND_THRESHOLDS, checks.out
    cl = closed_loop if closed_loop is not None else closed_loop_analysis(scenario)
    out.append(TargetCheck(
        f"T{len(out) + 1}", "slowest closed-loop eigenvalue (log(z) / T of Phi - G K, true plant, gain from the nominal) against "
        "ASMC-TDE's zero dynamics (eq. 16-20)",
        f"real part <= {th['eigenvalue_ratio']:g} x {cl.zero_dynamics_slowest:.4g} = "
        f"{th['eigenvalue_ratio'] * cl.zero_dynamics_slowest:.4g} 1/s",
        f"{cl.tde_lqr_slowest:.4g} 1/s ({cl.ratio:.0f} x)", cl.ratio >= th["eigenvalue_ratio"],
        {k: (f"{cl.zero_dynamics_slowest:.4g} 1/s (zero dynamics)" if results[k].controller_kind == "asmc_tde"
             else "-") for k in checks.others}))
