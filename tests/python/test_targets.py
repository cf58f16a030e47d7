"""The TDE-LQR targets (experiments/targets.py) on made-up run summaries, at both sides of every
threshold of :data:`BEYOND_THRESHOLDS`.

``run_summary`` is replaced by a table of made-up rows and the eigenvalues by a made-up
:class:`ClosedLoopAnalysis`: nothing is simulated.
"""

from __future__ import annotations

from types import SimpleNamespace

import pytest

from antisway.experiments import targets
from antisway.experiments.targets import BEYOND_THRESHOLDS, TargetCheck, evaluate_targets


def test_the_thresholds_are_the_documented_ones():
    # docs/beyond.md states them; a change must be deliberate (and the page changed with it).
    assert BEYOND_THRESHOLDS == {"settled_swing_rad": 0.005, "settle_delay_s": 10.0, "transport_error_m": 0.04,
                                 "final_error_m": 0.005, "residual_payload_ratio": 0.5, "peak_force_ratio": 1.5,
                                 "chattering_ratio": 1.0, "eigenvalue_ratio": 10.0}


def _row(**over):
    row = {"status": "COMPLETED", "completed": True, "faulty_samples": 0, "settled_hook_rad": 0.001,
           "settled_payload_rad": 0.001, "transport_error_m": 0.01, "final_error_m": 0.001,
           "residual_payload_rad": 0.01, "peak_force_x_N": 10.0, "peak_force_y_N": 40.0,
           "chattering_x_N_per_s": 100.0, "chattering_y_N_per_s": 400.0}
    row.update(over)
    return row


def _evaluate(monkeypatch, p=None, ref=None, kind="none", duration=50.0, ratio=20.0, with_ref=True):
    rows = {"tde_lqr": _row(**{"residual_payload_rad": 0.004, **(p or {})}), "asmc_tde": _row(**(ref or {}))}
    seen = []

    def fake_summary(r, settle_delay):
        seen.append(settle_delay)
        return rows[r.name]

    monkeypatch.setattr(targets, "run_summary", fake_summary)
    results = {"tde_lqr": SimpleNamespace(name="tde_lqr", controller_kind="tde_lqr")}
    if with_ref:
        results["asmc_tde"] = SimpleNamespace(name="asmc_tde", controller_kind="asmc_tde")
    scenario = SimpleNamespace(disturbance=SimpleNamespace(kind=kind), arrival_time=30.0, duration=duration)
    cl = SimpleNamespace(zero_dynamics_slowest=-0.1, tde_lqr_slowest=-0.1 * ratio, ratio=ratio)
    out = evaluate_targets(scenario, results, closed_loop=cl)
    assert seen and all(s == 10.0 for s in seen)
    return out


def _holds(checks):
    return [c.holds for c in checks]


def test_all_met_deterministic_and_forced(monkeypatch):
    checks = _evaluate(monkeypatch)
    assert [c.id for c in checks] == [f"T{i}" for i in range(1, 9)]
    assert _holds(checks) == [True] * 8
    assert "t > 40 s" in checks[1].target and "t <= 30 s" in checks[3].target
    assert checks[6].threshold == "<= 1 x asmc_tde's = 100 / 400 N/s"
    assert checks[5].threshold == "<= 1.5 x asmc_tde's = 15 / 60 N"
    forced = _evaluate(monkeypatch, kind="white_noise")
    assert len(forced) == 6 and _holds(forced) == [True] * 6
    assert "residual payload swing" in forced[2].target and forced[2].threshold.endswith("= 0.005 rad")


# (which target, overrides of the proposed row, holds); the others stay met.
DETERMINISTIC = [
    ("T1", {"completed": False}, False),
    ("T1", {"faulty_samples": 1}, False),
    ("T2", {"settled_hook_rad": 0.005}, False),
    ("T2", {"settled_hook_rad": 0.005 - 1e-9}, True),
    ("T3", {"settled_payload_rad": 0.005}, False),
    ("T3", {"settled_payload_rad": 0.005 - 1e-9}, True),
    ("T4", {"transport_error_m": 0.04}, False),
    ("T4", {"transport_error_m": 0.04 - 1e-9}, True),
    ("T5", {"final_error_m": 0.005}, False),
    ("T5", {"final_error_m": 0.005 - 1e-9}, True),
    ("T6", {"peak_force_x_N": 15.0, "peak_force_y_N": 60.0}, True),
    ("T6", {"peak_force_x_N": 15.001}, False),
    ("T6", {"peak_force_y_N": 60.001}, False),
    ("T7", {"chattering_x_N_per_s": 100.0, "chattering_y_N_per_s": 400.0}, True),
    ("T7", {"chattering_x_N_per_s": 100.001}, False),
    ("T7", {"chattering_y_N_per_s": 400.001}, False),
]


@pytest.mark.parametrize("tid, over, holds", DETERMINISTIC)
def test_deterministic_threshold(monkeypatch, tid, over, holds):
    checks = {c.id: c for c in _evaluate(monkeypatch, p=over)}
    assert checks[tid].holds is holds, checks[tid]
    if tid != "T1":
        assert all(c.holds for k, c in checks.items() if k not in (tid, "T1")), [c for c in checks.values()]


@pytest.mark.parametrize("ratio, holds", [(10.0, True), (9.999, False)])
def test_eigenvalue_ratio(monkeypatch, ratio, holds):
    assert _evaluate(monkeypatch, ratio=ratio)[-1].holds is holds
    assert _evaluate(monkeypatch, ratio=ratio, kind="white_noise")[-1].holds is holds


def test_settled_swing_not_applicable_when_the_run_ends_early_or_diverged(monkeypatch):
    assert _holds(_evaluate(monkeypatch, duration=40.0))[1:3] == [None, None]
    assert _holds(_evaluate(monkeypatch, duration=40.001))[1:3] == [True, True]
    assert _holds(_evaluate(monkeypatch, p={"completed": False, "settled_hook_rad": 0.1}))[:3] == [False, None, None]


@pytest.mark.parametrize("over, holds", [({"residual_payload_rad": 0.005}, True),
                                         ({"residual_payload_rad": 0.005 + 1e-9}, False),
                                         ({"transport_error_m": 0.04}, None)])
def test_forced_residual_payload_ratio(monkeypatch, over, holds):
    checks = _evaluate(monkeypatch, p=over, kind="white_noise")
    if holds is None:  # transport is checked in the forced set too
        assert checks[1].holds is False and checks[2].holds is True
    else:
        assert checks[2].holds is holds


def test_relative_targets_without_the_reference(monkeypatch):
    checks = _evaluate(monkeypatch, with_ref=False, kind="white_noise")
    assert _holds(checks) == [True, True, None, None, None, True]
    assert [c.verdict for c in checks][2:5] == ["n/a"] * 3
    with pytest.raises(ValueError, match="no run named 'tde_lqr'"):
        evaluate_targets(SimpleNamespace(), {})


def test_target_check_plain_data():
    c = TargetCheck("T1", "t", "< 1", "0.5", False, {"a": "1"})
    assert c.verdict == "fail" and TargetCheck("T1", "t", "x", "m", True).verdict == "pass"
    assert c.to_dict() == {"id": "T1", "target": "t", "threshold": "< 1", "measured": "0.5", "holds": False,
                           "verdict": "fail", "beside": {"a": "1"}}


def test_every_target_is_worded_as_the_report_table_says(monkeypatch):
    # The table of docs/beyond.md and of report.md: the first words of each row are the target's.
    starts = ["runs to the end (no divergence, no controller fault)", "hook swing", "payload swing",
              "tracking error during transport", "tracking error at the end", "peak force", "chattering",
              "slowest closed-loop eigenvalue"]
    checks = _evaluate(monkeypatch)
    assert len(checks) == len(starts)
    for c, start in zip(checks, starts):
        assert c.target.startswith(start), (c.id, c.target)
    forced = _evaluate(monkeypatch, kind="white_noise")
    assert forced[0].target == starts[0] and forced[2].target.startswith("residual payload swing")
