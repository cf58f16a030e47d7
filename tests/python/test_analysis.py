"""antisway.analysis: the bounded post-processing of a run."""

from __future__ import annotations

import numpy as np
import pytest

import antisway
from antisway.analysis import run_summary


def test_the_swing_decay_measurement_is_bounded(monkeypatch):
    from antisway import analysis
    seen = []
    real = analysis.simulate
    monkeypatch.setattr(analysis, "simulate", lambda sc, c: (seen.append(sc.duration), real(sc.replace(duration=5.0), c))[1])
    analysis.measured_swing_decay(antisway.scenario1().replace(duration=2000.0), "tde_lqr")
    assert seen == [60.0]
    analysis.measured_swing_decay(antisway.scenario1().replace(duration=20.0), "tde_lqr")
    assert seen == [60.0, 20.0]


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
