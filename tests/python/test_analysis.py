"""antisway.analysis: the bounded post-processing of a run, the closed-loop eigenvalues of TDE-LQR
against the zero dynamics, and the measured swing decay (with why no ASMC-TDE gain set removes the
residual swing)."""

from __future__ import annotations

import math

import numpy as np
import pytest

import antisway
from antisway import _core
from antisway.analysis import closed_loop_analysis, measured_swing_decay, run_summary
from antisway.experiments.targets import BEYOND_THRESHOLDS


def test_the_swing_decay_measurement_is_bounded(monkeypatch):
    from antisway import analysis
    seen = []
    real = analysis.simulate
    monkeypatch.setattr(analysis, "simulate", lambda sc, c: (seen.append(sc.duration), real(sc.replace(duration=5.0), c))[1])
    analysis.measured_swing_decay(antisway.scenario1().replace(duration=2000.0), "tde_lqr")
    assert seen == [60.0]
    analysis.measured_swing_decay(antisway.scenario1().replace(duration=20.0), "tde_lqr")
    assert seen == [60.0, 20.0]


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


@pytest.fixture(scope="module")
def runs(beyond_runs):
    """Full 50 s runs of both scenarios with ASMC-TDE, SMC-SAC and TDE-LQR (conftest.py)."""
    return beyond_runs


def test_run_summary_matches_the_log(runs):
    r = runs["scenario1"]["asmc_tde"]
    row = run_summary(r)
    t, e, q = r.time, r.tracking_error, r.q
    assert row["transport_error_m"] == float(np.max(np.abs(e[t <= 30.0])))
    assert row["settled_payload_rad"] == float(np.max(np.abs(q[t > 40.0, 4:6])))
    assert row["final_error_m"] == float(np.max(np.abs(e[t >= 45.0 - 1e-12])))
    assert row["trolley_ITAE"] == r.metrics().indices["trolley_position"]["ITAE"]
    assert row["completed"] is True and row["status"] == "COMPLETED"
    assert all(isinstance(v, (bool, int, float, str)) for v in row.values())


def test_each_axis_eigenvalues_follow_that_axis_swing_damping():
    # The x plane swings with d_1 (hook) and d_3 (payload), the y plane with d_2 and d_4: more
    # damping on y moves the y-axis eigenvalues only (nothing is simulated).
    from antisway.analysis import closed_loop_analysis

    sc = antisway.scenario1()
    base = closed_loop_analysis(sc)
    damped_y = closed_loop_analysis(sc.replace(plant=sc.plant.replace(d_2=0.5, d_4=0.5)))
    np.testing.assert_array_equal(damped_y.tde_lqr_true[0], base.tde_lqr_true[0])
    assert not np.allclose(damped_y.tde_lqr_true[1], base.tde_lqr_true[1])
    damped_x = closed_loop_analysis(sc.replace(plant=sc.plant.replace(d_1=0.5, d_3=0.5)))
    np.testing.assert_array_equal(damped_x.tde_lqr_true[1], base.tde_lqr_true[1])
    assert not np.allclose(damped_x.tde_lqr_true[0], base.tde_lqr_true[0])


def test_the_measured_decay_rate_is_the_slope_of_the_log_envelope(monkeypatch):
    # A made-up free swing 0.1 exp(-0.2 t) cos(2 t): its envelope decays at exactly -0.2 1/s.
    from types import SimpleNamespace

    from antisway import analysis

    t = np.arange(0.0, 60.0, 0.002)
    q = np.zeros((len(t), 6))
    q[:, 4] = 0.1 * np.exp(-0.2 * t) * np.cos(2.0 * np.pi * t / 3.0)
    fake = SimpleNamespace(time=t, q=q, completed=True)
    monkeypatch.setattr(analysis, "simulate", lambda sc, c: fake)
    out = analysis.measured_swing_decay(antisway.scenario1(), "tde_lqr", window=3.0, floor=1e-5)
    assert out["completed"] and out["windows"] >= 3
    assert out["rate"] == pytest.approx(-0.2, rel=1e-3)


def test_a_summary_row_counts_the_runs_saturated_faulty_holding_and_latched_samples():
    r = antisway.simulate(antisway.scenario1().replace(duration=2.0), "tde_lqr")
    row = run_summary(r)
    counts = ("saturated_samples", "faulty_samples", "holding_samples", "fault_latched_samples")
    assert {k: row[k] for k in counts} == {k: int(getattr(r, k)) for k in counts}
    assert all(type(row[k]) is int for k in counts)
    forces = [f"{m}_{ax}_{u}" for ax in "xy" for m, u in (("peak_force", "N"), ("rms_force", "N"),
                                                       ("chattering", "N_per_s"))]
    assert set(forces + ["max_force_step_x_N", "max_force_step_y_N"]) <= set(row)


def test_a_change_against_a_controller_whose_index_is_zero_is_nan_not_an_error():
    """compare()'s "% change" rows divide by the other controller's index: where that is 0 (no
    swing at all: a crane at rest, no move, no disturbance), the change is NaN, and the table is
    still made (a division by zero stopped it)."""
    from antisway.analysis import compare

    sc = antisway.scenario1()
    sc = sc.replace(moves=[], disturbance=antisway.Disturbance.none(), duration=1.0,
                    initial=sc.initial.replace(q=[0.0] * 6, qd=[0.0] * 6))
    runs = {c: antisway.simulate(sc, c) for c in ("asmc_tde", "tde_lqr")}
    table = compare(runs)
    assert (table.loc[("Hook swing angle", "tde_lqr")] == 0.0).all()
    swing = table.loc[("Hook swing angle", "asmc_tde vs tde_lqr [%]")]
    assert all(math.isnan(v) for v in swing), swing
