"""Beyond the paper (docs/beyond.md), on full runs: the TDE-LQR targets met, the closed-loop
eigenvalues, the measured decay, and the structural reason ASMC-TDE's gains cannot remove the
residual swing. The run summary is checked in test_analysis.py, the report's section in
test_report.py, the figures in test_figures.py."""

from __future__ import annotations

import math

import numpy as np
import pytest

import antisway
from antisway import _core
from antisway.analysis import closed_loop_analysis, measured_swing_decay, run_summary
from antisway.experiments.targets import BEYOND_THRESHOLDS, evaluate_targets

@pytest.fixture(scope="module")
def runs(beyond_runs):
    """Full 50 s runs of both scenarios with ASMC-TDE, SMC-SAC and TDE-LQR (conftest.py)."""
    return beyond_runs


def by_target(checks):
    return {c.target.split(" (")[0].split(" from ")[0]: c for c in checks}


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


def test_closed_loop_eigenvalues_are_phi_minus_gk():
    for name in ("scenario1", "scenario2"):
        sc = antisway.get_scenario(name)
        cl = closed_loop_analysis(sc)
        K = _core.TdeLqr(sc.controller_config("tde_lqr")).gain
        np.testing.assert_array_equal(cl.gain, K)
        ctrl = _core.TdeLqr(sc.controller_config("tde_lqr"))
        gamma = ctrl.inertia[0] / (sc.plant.M1 + sc.plant.m1 + sc.plant.m2)
        Phi, G = _core.tde_lqr_axis_model(sc.plant, sc.T, gamma)
        ev = np.log(np.linalg.eigvals(Phi - np.outer(G[:, 0], K[0])).astype(complex)) / sc.T
        np.testing.assert_allclose(np.sort_complex(cl.tde_lqr_true[0]), np.sort_complex(ev), rtol=1e-10)
        zd = np.linalg.eigvals(_core.zero_dynamics_matrix(sc.plant, sc.nominal.l1, sc.nominal.l2))
        assert math.isclose(cl.zero_dynamics_slowest, float(np.max(zd.real)), rel_tol=1e-12)
        assert cl.tde_lqr_slowest < 0 and cl.ratio >= BEYOND_THRESHOLDS["eigenvalue_ratio"]
    # Scenario 2's plant differs from the nominal the gain was designed on
    cl2 = closed_loop_analysis("scenario2")
    assert not np.allclose(cl2.tde_lqr_true, cl2.tde_lqr_nominal)
    d = cl2.to_dict()
    assert set(d["tde_lqr_true"]) == {"x", "y"} and len(d["zero_dynamics"]) == 8


def test_measured_decay_agrees_with_the_zero_dynamics_and_is_fast_for_tde_lqr():
    cl = closed_loop_analysis("scenario1")
    asmc = measured_swing_decay("scenario1", "asmc_tde")
    lqr = measured_swing_decay("scenario1", "tde_lqr")
    assert asmc["completed"] and lqr["completed"]
    assert asmc["rate"] == pytest.approx(cl.zero_dynamics_slowest, rel=0.25)
    assert lqr["rate"] < 50 * cl.zero_dynamics_slowest  # at least 50 times faster, measured


def test_no_asmc_tde_gain_set_removes_the_residual_swing():
    # The zero dynamics (eq. 16-20) contain no Gamma, Lambda or K: whatever they are, the swing
    # that is left after arrival stays at the level of Table 1's gains.
    base = antisway.scenario1()
    ref = run_summary(antisway.simulate(base, "asmc_tde"))["settled_payload_rad"]
    for gains in ({"Gamma": [3.0, 3.0], "Lambda": [0.5, 0.5], "K": [1.0, 1.0]},
                  {"Gamma": [60.0, 60.0], "Lambda": [10.0, 10.0], "K": [20.0, 20.0]}):
        sc = base.replace(gains={"asmc_tde": gains})
        row = run_summary(antisway.simulate(sc, "asmc_tde"))
        assert row["completed"]
        assert row["settled_payload_rad"] > 0.5 * ref
        assert row["settled_payload_rad"] > 2 * BEYOND_THRESHOLDS["settled_swing_rad"]
