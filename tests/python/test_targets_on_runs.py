"""The TDE-LQR targets (experiments/targets.py) on full runs of Scenarios 1 and 2: every target
met, the deterministic and the forced-swing sets, and checks that can fail (ASMC-TDE checked as
if it were the proposed controller). The thresholds on made-up rows are in test_targets.py."""

from __future__ import annotations

import pytest

import antisway
from antisway.analysis import run_summary
from antisway.experiments.targets import evaluate_targets


@pytest.fixture(scope="module")
def runs(beyond_runs):
    """Full 50 s runs of both scenarios with ASMC-TDE, SMC-SAC and TDE-LQR (conftest.py)."""
    return beyond_runs


def test_scenario1_targets_all_met(runs):
    sc = antisway.scenario1()
    checks = evaluate_targets(sc, runs["scenario1"])
    assert [c.id for c in checks] == [f"T{i}" for i in range(1, len(checks) + 1)]
    assert all(c.holds is True for c in checks), [(c.id, c.target, c.measured) for c in checks if not c.holds]
    row = run_summary(runs["scenario1"]["tde_lqr"])
    assert row["settled_hook_rad"] < 0.005 and row["settled_payload_rad"] < 0.005
    assert row["transport_error_m"] < 0.04 and row["final_error_m"] < 0.005
    # every target of the issue for a deterministic disturbance is there
    names = " | ".join(c.target for c in checks)
    for needle in ("hook swing", "payload swing", "during transport", "at the end", "peak force", "chattering",
                   "eigenvalue"):
        assert needle in names, needle


def test_scenario2_targets_all_met_and_relative_to_asmc(runs):
    sc = antisway.scenario2()
    checks = evaluate_targets(sc, runs["scenario2"])
    assert all(c.holds is True for c in checks)
    names = " | ".join(c.target for c in checks)
    assert "residual payload swing" in names and "at the end" not in names  # the forced-swing set
    p = run_summary(runs["scenario2"]["tde_lqr"])
    a = run_summary(runs["scenario2"]["asmc_tde"])
    assert p["residual_payload_rad"] <= 0.5 * a["residual_payload_rad"]
    for ax in "xy":
        assert p[f"peak_force_{ax}_N"] <= 1.5 * a[f"peak_force_{ax}_N"]
        assert p[f"chattering_{ax}_N_per_s"] <= a[f"chattering_{ax}_N_per_s"]


def test_the_checks_can_fail(runs):
    # ASMC-TDE itself, checked as if it were the proposed controller: its swing does not settle.
    checks = evaluate_targets(antisway.scenario1(), runs["scenario1"], proposed="asmc_tde", reference="asmc_tde")
    failed = {c.target.split(" amplitude")[0] for c in checks if c.holds is False}
    assert {"hook swing", "payload swing"} <= failed
    # without the reference run the relative targets are not applicable, not passed
    only = {"tde_lqr": runs["scenario2"]["tde_lqr"]}
    rel = [c for c in evaluate_targets(antisway.scenario2(), only) if "asmc_tde's" in c.threshold]
    assert rel and all(c.holds is None and c.verdict == "n/a" for c in rel)
