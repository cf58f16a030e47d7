"""Metrics on analytic signals against their closed forms (antisway.metrics).

Grid: t = k dt on [0, t_end] with t_end a whole number of half periods of sin(w t); the
trapezoidal rule then has an error O(dt^2), and the tolerances below (relative 1e-6 at
dt = 1e-4 s) are far above it and far below any formula mistake.
"""

from __future__ import annotations

import math

import numpy as np
import pytest

from antisway import metrics as M

A, B, W = 0.03, 0.02, 2.0
HALF_PERIODS = 20
T_END = HALF_PERIODS * math.pi / W
DT = 1e-4
RTOL = 1e-6


@pytest.fixture(scope="module")
def t():
    n = int(round(T_END / DT))
    return np.linspace(0.0, T_END, n + 1)


def test_trapezoid_exact_for_linear(t):
    assert M.trapezoid(3.0 * t + 1.0, t) == pytest.approx(1.5 * T_END**2 + T_END, rel=1e-12)
    assert M.trapezoid(np.array([2.0]), np.array([0.0])) == 0.0


def test_sine_closed_forms(t):
    e = A * np.sin(W * t)
    # over n half periods: int sin^2 = T/2, int t sin^2 = T^2/4, int |sin| = 2n/w,
    # int t |sin| = sum_k (2k+1) pi / w^2 = n^2 pi / w^2.
    assert M.ise(t, e) == pytest.approx(A**2 * T_END / 2, rel=RTOL)
    assert M.itse(t, e) == pytest.approx(A**2 * T_END**2 / 4, rel=RTOL)
    assert M.iae(t, e) == pytest.approx(A * 2 * HALF_PERIODS / W, rel=RTOL)
    assert M.itae(t, e) == pytest.approx(A * HALF_PERIODS**2 * math.pi / W**2, rel=RTOL)


def test_components_are_summed(t):
    e = np.column_stack([A * np.sin(W * t), B * np.cos(W * t)])
    assert M.ise(t, e) == pytest.approx((A**2 + B**2) * T_END / 2, rel=RTOL)
    # int t cos^2(wt) over whole half periods is T^2/4 as well
    assert M.itse(t, e) == pytest.approx((A**2 + B**2) * T_END**2 / 4, rel=RTOL)
    # |cos| over n half periods also integrates to 2n/w
    assert M.iae(t, e) == pytest.approx((A + B) * 2 * HALF_PERIODS / W, rel=RTOL)
    idx = M.integral_indices(t, e)
    assert set(idx) == {"ISE", "ITSE", "IAE", "ITAE"}
    assert idx["IAE"] == M.iae(t, e)


def test_exponential_closed_forms(t):
    lam = 0.7
    e = A * np.exp(-lam * t)
    decay = math.exp(-2 * lam * T_END)
    assert M.ise(t, e) == pytest.approx(A**2 / (2 * lam) * (1 - decay), rel=RTOL)
    # int_0^T t e^{-2 lam t} dt = (1 - e^{-2 lam T}(1 + 2 lam T)) / (2 lam)^2
    assert M.itse(t, e) == pytest.approx(A**2 * (1 - decay * (1 + 2 * lam * T_END)) / (2 * lam) ** 2, rel=RTOL)
    assert M.iae(t, e) == pytest.approx(A / lam * (1 - math.exp(-lam * T_END)), rel=RTOL)


def test_total_variation_of_square_wave():
    n = 1001
    t = np.linspace(0.0, 2.0, n)
    f = np.where(np.arange(n) % 2 == 0, 1.0, -1.0)
    sig = np.column_stack([f, 5.0 * np.ones(n)])
    tv = M.total_variation_rate(t, sig)
    assert tv[0] == pytest.approx(2.0 * (n - 1) / 2.0)
    assert tv[1] == 0.0


def _log(t, q_ref_fn=None):
    n = t.size
    q = np.zeros((n, 6))
    q_ref = np.zeros((n, 2))
    force = np.zeros((n, 2))
    return q, q_ref, force


def test_compute_metrics_on_synthetic_run(t):
    q, q_ref, force = _log(t)
    q_ref[:, 0] = 0.5 * t
    q[:, 0] = q_ref[:, 0] + A * np.sin(W * t)  # e_x = A sin
    q[:, 1] = B * np.cos(W * t)                # e_y = B cos (q_ref y = 0)
    q[:, 2] = 0.04 * np.sin(W * t)
    q[:, 3] = -0.01
    q[:, 4] = 0.03 * np.exp(-t)
    q[:, 5] = 0.002
    force[:, 0] = 3.0
    force[:, 1] = 4.0 * np.sin(W * t)
    m = M.compute_metrics(t, q, q_ref, force)
    assert m.indices["trolley_position"]["ISE"] == pytest.approx((A**2 + B**2) * T_END / 2, rel=RTOL)
    assert m.indices["hook_swing"]["IAE"] == pytest.approx(0.04 * 2 * HALF_PERIODS / W + 0.01 * T_END, rel=RTOL)
    assert m.max_tracking_error_m == pytest.approx((A, B), rel=1e-6)
    assert m.max_hook_swing_rad == pytest.approx(0.04, rel=1e-6)
    assert m.max_payload_swing_rad == pytest.approx(0.03)
    # last 5 s: the payload angle 0.03 e^-t is below 0.002 there; th4 = 0.002 dominates
    assert m.residual_payload_swing_rad == pytest.approx(0.002)
    assert m.force_peak_N == pytest.approx((3.0, 4.0), rel=1e-6)
    assert m.force_rms_N[0] == pytest.approx(3.0)
    assert m.force_rms_N[1] == pytest.approx(4.0 / math.sqrt(2), rel=RTOL)
    # total variation of 4 sin(wt) over n half periods is 8 n (each half period: 0 -> 4 -> 0)
    assert m.chattering_N_per_s[0] == 0.0
    assert m.chattering_N_per_s[1] == pytest.approx(8.0 * HALF_PERIODS / T_END, rel=1e-6)
    # the last time |A sin(w t)| exceeds 1 mm, just before the final zero crossing at t_end
    assert m.convergence_time_s[0] == pytest.approx(T_END - math.asin(1e-3 / A) / W, abs=2 * DT)


def test_metrics_json_dict_has_the_schema(t):
    q, q_ref, force = _log(t)
    d = M.compute_metrics(t, q, q_ref, force).to_json_dict()
    assert list(d) == list(M.Metrics.JSON_KEYS)
    assert set(d["indices"]) == {"trolley_position", "hook_swing", "payload_swing"}
    for v in d["indices"].values():
        assert set(v) == {"ISE", "ITSE", "IAE", "ITAE"}
    for k in ("max_tracking_error_m", "force_peak_N", "force_rms_N", "chattering_N_per_s"):
        assert isinstance(d[k], list) and len(d[k]) == 2
    for k in ("max_hook_swing_rad", "max_payload_swing_rad", "residual_payload_swing_rad"):
        assert isinstance(d[k], float)


def test_convergence_time():
    t = np.linspace(0.0, 10.0, 1001)
    q = np.zeros((t.size, 6))
    q[:, 0] = 0.01 * np.exp(-t)  # below 1 mm after ln(10) s
    q[:, 1] = 0.0
    m = M.compute_metrics(t, q, np.zeros((t.size, 2)), np.zeros((t.size, 2)))
    assert m.convergence_time_s[0] == pytest.approx(math.log(10.0), abs=0.011)
    assert m.convergence_time_s[1] == 0.0


def test_stability_condition_synthetic():
    n = 100
    t = np.arange(n) * 0.01
    m_const = np.array([0.7, 0.5])
    qdd = np.zeros((n, 6))
    qdd[:, 0] = np.linspace(-1, 1, n)
    qdd[:, 1] = 2.0
    f_a = np.column_stack([np.full(n, 3.0), np.full(n, -1.0)])
    force = f_a + m_const * qdd[:, :2]
    sigma = np.zeros((n, 2))
    sigma[: n // 4, 0] = 0.7 * 2.0  # xi = 2 on the first quarter
    f_hat = f_a + sigma
    sc = M.stability_condition(t, force, f_hat, qdd, m_const, [1.5, 2.5], arrival_time=0.5)
    assert sc.lambda_min == 1.5
    assert sc.samples == n
    assert sc.holds == n - n // 4
    assert sc.fraction == pytest.approx(0.75)
    assert sc.xi_max == pytest.approx(2.0)
    assert sc.xi_median == pytest.approx(0.0, abs=1e-12)
    assert sc.fraction_after_arrival == 1.0


def test_bad_shapes_raise():
    t = np.linspace(0, 1, 5)
    with pytest.raises(ValueError):
        M.ise(t, np.zeros(4))
    with pytest.raises(ValueError):
        M.compute_metrics(t, np.zeros((5, 5)), np.zeros((5, 2)), np.zeros((5, 2)))


def test_residual_window_is_5_s_through_the_public_result(paper_runs):
    # One constant (RESIDUAL_WINDOW_S) behind every default: the metrics, the result's
    # metrics(), run_summary() and the report texts. Pinned through what a user reads: the
    # residual RMS force over the last 5 s (computed here independently) changes with any other
    # window length.
    import inspect

    from antisway.analysis import run_summary
    from antisway.experiments.claims import evaluate_claims
    from antisway.result import SimulationResult

    assert M.RESIDUAL_WINDOW_S == 5.0
    assert inspect.signature(run_summary).parameters["residual_window"].default == 5.0
    assert inspect.signature(SimulationResult.metrics).parameters["residual_window"].default == 5.0
    for sc in ("scenario1", "scenario2"):
        r = paper_runs[sc]["asmc_tde"]
        m = r.metrics()
        assert m.residual_window_s == 5.0 and M.ConvergenceThresholds().residual_window == 5.0
        t, f = r.time, r.force

        def rms(w):
            sel = t >= t[-1] - w - 1e-12
            ts = t[sel]
            sq = f[sel] ** 2
            area = 0.5 * np.sum((sq[1:] + sq[:-1]) * np.diff(ts)[:, None], axis=0)
            return tuple(float(v) for v in np.sqrt(area / (ts[-1] - ts[0])))

        assert m.residual_force_rms_N == pytest.approx(rms(5.0), rel=1e-13, abs=0)
        for w in (4.9, 5.1):  # the measure is sensitive to the window's length
            assert rms(w) != pytest.approx(rms(5.0), rel=1e-9), (sc, w)
        last5 = t >= t[-1] - 5.0 - 1e-12
        assert m.residual_tracking_error_m == tuple(float(v) for v in np.max(np.abs(r.tracking_error[last5]), axis=0))
        row = run_summary(r)
        assert row["final_error_m"] == max(m.residual_tracking_error_m)
        assert row["residual_payload_rad"] == m.residual_payload_swing_rad == float(np.max(np.abs(r.q[last5, 4:6])))
    c2 = {c.id: c for c in evaluate_claims(paper_runs["scenario1"])}["C2"]
    assert "over the last 5 s of the run" in c2.interpretation
