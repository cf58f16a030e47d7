"""Metrics on analytic signals against their closed forms (antisway.metrics, antisway._indices,
antisway._payload_goal).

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


# -- the edges: one or two samples, a zero time span, a residual window with one or two samples, a
# run not starting at 0, integer input, and the error messages. Every expected value is written out
# by hand from the definitions in the module's docstring.


def _run(t, e=None, swing=None, force=None):
    """q, q_ref, force of a run with trolley error ``e`` (n, 2) and all four angles ``swing`` (n, 4)."""
    n = len(t)
    q = np.zeros((n, 6))
    q_ref = np.full((n, 2), 1.0)
    q[:, :2] = q_ref + (np.zeros((n, 2)) if e is None else np.asarray(e, dtype=float))
    if swing is not None:
        q[:, 2:] = swing
    return q, q_ref, np.zeros((n, 2)) if force is None else np.asarray(force, dtype=float)


def test_trapezoid_of_two_samples_and_of_none():
    assert M.trapezoid(np.array([1.0, 3.0]), np.array([2.0, 2.5])) == 1.0
    assert M.trapezoid(np.array([]), np.array([])) == 0.0
    assert M.trapezoid(np.array([4.0]), np.array([7.0])) == 0.0


@pytest.mark.parametrize("y, t", [(np.zeros(3), np.zeros(4)), (np.zeros((3, 1)), np.zeros((3, 1)))])
def test_trapezoid_names_the_shapes(y, t):
    with pytest.raises(ValueError, match=r"^y and t must be 1-D of the same length, got \(3,?.*\) and \(\d,?.*\)$"):
        M.trapezoid(y, t)


def test_error_shape_message_names_n_and_the_shape():
    t = np.linspace(0.0, 1.0, 5)
    with pytest.raises(ValueError, match=r"^error must have shape \(n,\) or \(n, k\) with n = len\(t\) = 5, got \(4,\)$"):
        M.itse(t, np.zeros(4))
    with pytest.raises(ValueError, match=r"got \(5, 2, 1\)$"):
        M.iae(t, np.zeros((5, 2, 1)))
    with pytest.raises(ValueError, match=r"got \(4, 2\)$"):
        M.itae(t, np.zeros((4, 2)))


def test_compute_metrics_messages():
    with pytest.raises(ValueError, match=r"^a run needs at least one sample$"):
        M.compute_metrics(np.zeros(0), np.zeros((0, 6)), np.zeros((0, 2)), np.zeros((0, 2)))
    for shapes in (((3, 5), (3, 2), (3, 2)), ((3, 6), (3, 1), (3, 2)), ((3, 6), (3, 2), (2, 2))):
        q, q_ref, f = (np.zeros(s) for s in shapes)
        msg = (r"^shapes must be q \(n, 6\), q_ref \(n, 2\), force \(n, 2\) with n = 3; "
               + r"got \({}, {}\), \({}, {}\), \({}, {}\)$".format(*shapes[0], *shapes[1], *shapes[2]))
        with pytest.raises(ValueError, match=msg):
            M.compute_metrics(np.zeros(3), q, q_ref, f)


def test_time_weighted_indices_use_the_time_not_the_index():
    # e = 1 on t in [2, 4]: ISE = IAE = 2, ITSE = ITAE = int_2^4 t dt = 6.
    t = np.array([2.0, 3.0, 4.0])
    e = np.column_stack([np.ones(3), np.zeros(3)])
    assert M.integral_indices(t, e) == {"ISE": 2.0, "ITSE": 6.0, "IAE": 2.0, "ITAE": 6.0}
    # with e = -2 in one column: squares and absolute values, each column summed
    e2 = np.column_stack([np.ones(3), np.full(3, -2.0)])
    assert M.integral_indices(t, e2) == {"ISE": 10.0, "ITSE": 30.0, "IAE": 6.0, "ITAE": 18.0}


def test_total_variation_rate_edges():
    # two samples over 0.5 s, starting at t = 2: |3 - 1| / 0.5 and |-2 - 2| / 0.5 per column
    assert M.total_variation_rate(np.array([2.0, 2.5]), np.array([[1.0, 2.0], [3.0, -2.0]])).tolist() == [4.0, 8.0]
    one = M.total_variation_rate(np.array([1.0]), np.array([[5.0, 6.0, 7.0]]))
    assert one.tolist() == [0.0, 0.0, 0.0]
    zero_span = M.total_variation_rate(np.array([3.0, 3.0]), np.array([[1.0, 0.0], [2.0, 5.0]]))
    assert zero_span.tolist() == [0.0, 0.0]
    assert M.total_variation_rate(np.array([3.0, 1.0]), np.array([1.0, 2.0])).tolist() == [0.0]  # time going back
    # 1-D input is one column
    assert M.total_variation_rate(np.array([0.0, 1.0, 2.0]), np.array([0.0, 3.0, 1.0])).tolist() == [2.5]


def test_one_sample_run():
    q, q_ref, f = _run([4.0], e=[[0.002, -0.003]], swing=[[0.01, -0.02, 0.03, -0.04]], force=[[3.0, -4.0]])
    m = M.compute_metrics(np.array([4.0]), q, q_ref, f)
    assert m.force_rms_N == (3.0, 4.0) and m.residual_force_rms_N == (3.0, 4.0)
    assert m.force_peak_N == (3.0, 4.0) and m.chattering_N_per_s == (0.0, 0.0)
    assert m.max_tracking_error_m == pytest.approx((0.002, 0.003), abs=1e-15)
    assert m.max_hook_swing_rad == 0.02 and m.max_payload_swing_rad == 0.04
    assert m.residual_hook_swing_rad == 0.02 and m.residual_payload_swing_rad == 0.04
    assert all(v == 0.0 for o in M.OUTPUTS for v in m.indices[o].values())
    assert math.isnan(m.convergence_time_s[0]) and math.isnan(m.convergence_time_s[1])  # above 1 mm at the end
    assert (m.t_start, m.t_end) == (4.0, 4.0)


def test_zero_time_span_takes_the_first_and_the_last_force():
    # two samples at the same time: the RMS over the run is |F| of the first, the residual |F| of the last
    t = np.array([1.0, 1.0])
    q, q_ref, f = _run(t, force=[[3.0, -4.0], [-5.0, 6.0]])
    m = M.compute_metrics(t, q, q_ref, f)
    assert m.force_rms_N == (3.0, 4.0)
    assert m.residual_force_rms_N == (5.0, 6.0)
    assert m.force_peak_N == (5.0, 6.0)


def test_run_not_starting_at_zero():
    # t in [10, 12] with F = (2, 4) constant, then stepping; RMS divides by t_end - t_start
    t = np.array([10.0, 11.0, 12.0])
    q, q_ref, f = _run(t, e=[[0.5, 0.0]] * 3, force=[[2.0, 4.0], [2.0, 4.0], [2.0, 4.0]])
    m = M.compute_metrics(t, q, q_ref, f)
    assert m.force_rms_N == (2.0, 4.0) and m.residual_force_rms_N == (2.0, 4.0)
    assert (m.t_start, m.t_end) == (10.0, 12.0)
    assert m.indices["trolley_position"]["ITAE"] == 0.5 * 22.0  # 0.5 int_10^12 t dt
    tv = M.compute_metrics(t, q, q_ref, np.array([[0.0, 0.0], [1.0, -1.0], [0.0, 1.0]])).chattering_N_per_s
    assert tv == (1.0, 1.5)  # (1 + 1) / 2 s, (1 + 2) / 2 s


def test_residual_window_with_one_and_with_two_samples():
    t = np.array([0.0, 6.0, 10.0])
    f = [[9.0, 9.0], [3.0, 0.0], [4.0, -2.0]]
    q, q_ref, _ = _run(t)
    one = M.compute_metrics(t, q, q_ref, np.array(f), M.ConvergenceThresholds(residual_window=3.0))
    assert one.residual_force_rms_N == (4.0, 2.0)  # only t = 10 is in the last 3 s
    assert one.residual_window_s == 3.0
    two = M.compute_metrics(t, q, q_ref, np.array(f))  # t = 6 and 10 in the last 5 s
    # int_6^10 F^2 (trapezoid) / 4 s: ((9 + 16) / 2, (0 + 4) / 2)
    assert two.residual_force_rms_N == (math.sqrt(12.5), math.sqrt(2.0))
    t_same = np.array([0.0, 10.0, 10.0])  # two samples in the window, no time between them
    same = M.compute_metrics(t_same, q, q_ref, np.array(f))
    assert same.residual_force_rms_N == (4.0, 2.0)


def test_residual_window_includes_a_sample_within_rounding_of_its_start():
    # 2 - 5e-13 counts as the window's first sample (t_end - 5 s, up to 1e-12 s); 1.99 does not.
    t = np.array([0.0, 1.99, 2.0 - 5e-13, 7.0])
    swing = np.zeros((4, 4))
    swing[1] = [0.5, 0.0, 0.0, 0.05]
    swing[2] = [0.0, 0.02, -0.03, 0.0]
    q, q_ref, f = _run(t, e=[[0.0, 0.0], [0.7, 0.0], [0.0, -0.004], [0.0, 0.0]], swing=swing)
    m = M.compute_metrics(t, q, q_ref, f)
    assert m.residual_hook_swing_rad == 0.02 and m.residual_payload_swing_rad == 0.03
    assert m.residual_tracking_error_m == (0.0, pytest.approx(0.004, abs=1e-15))
    assert m.max_hook_swing_rad == 0.5 and m.max_payload_swing_rad == 0.05


def test_convergence_time_per_axis():
    t = np.arange(6, dtype=float)
    e = np.zeros((6, 2))
    e[:, 0] = [0.5, 0.002, 1e-3, 0.0, 0.0, 0.0]  # last above 1 mm at t = 1 (exactly 1 mm is not above)
    e[:, 1] = [0.0, 0.0, 0.0, 0.0, 0.0, -0.0011]  # above on the last sample: not converged
    q, q_ref, f = _run(t, e=e)
    q[:, :2], q_ref[:] = e, 0.0  # the error exactly as written (1e-3 is not above 1 mm)
    m = M.compute_metrics(t, q, q_ref, f)
    assert m.convergence_time_s[0] == 1.0 and math.isnan(m.convergence_time_s[1])
    m = M.compute_metrics(t, q, q_ref, f, M.ConvergenceThresholds(converged_error=0.01))
    assert m.convergence_time_s == (0.0, 0.0) and m.converged_error_m == 0.01
    m = M.compute_metrics(t, q, q_ref, f, M.ConvergenceThresholds(converged_error=1.05e-3))
    assert m.convergence_time_s[0] == 1.0 and math.isnan(m.convergence_time_s[1])


@pytest.mark.parametrize("dtype", [np.int64, np.uint8, np.int16])
def test_integer_samples_are_taken_as_real_numbers(dtype):
    # Narrow integer types would wrap (200 + 100 in uint8, 150^2 in int16) if not converted.
    t = np.array([0, 1, 3], dtype=dtype)
    y = np.array([200, 100, 150], dtype=dtype)
    assert M.trapezoid(y, t) == 0.5 * (300 + 2 * 250)
    assert M.ise(t, y) == 0.5 * (200**2 + 100**2) + (100**2 + 150**2)
    assert M.itse(t, y) == 0.5 * 100**2 + (100**2 + 3 * 150**2)
    assert M.iae(t, y) == 150 + 250 and M.itae(t, y) == 50 + (100 + 450)
    assert M.total_variation_rate(t, y).tolist() == [150 / 3]
    q = np.zeros((3, 6), dtype=dtype)
    q[:, 0] = y
    force = np.column_stack([y, y]).astype(dtype)
    m = M.compute_metrics(t, q, np.zeros((3, 2), dtype=dtype), force)
    assert m.indices["trolley_position"]["ISE"] == M.ise(t, y.astype(float))
    assert m.force_rms_N[0] == math.sqrt((0.5 * (200**2 + 100**2) + (100**2 + 150**2)) / 3)
    assert m.chattering_N_per_s == (50.0, 50.0) and m.max_tracking_error_m == (200.0, 0.0)


def test_to_dict_gives_plain_python_numbers():
    m = M.Metrics(indices={"hook_swing": {"ISE": np.float32(0.5)}}, max_tracking_error_m=(np.float64(1.0), 2),
                  max_hook_swing_rad=np.int64(3), max_payload_swing_rad=0.25, residual_payload_swing_rad=np.int8(1),
                  force_peak_N=np.array([1.5, 2.5]), force_rms_N=[1.0, 2.0], chattering_N_per_s=(0.0, 0.0))
    d = m.to_dict()
    assert type(d["indices"]["hook_swing"]["ISE"]) is float and d["indices"]["hook_swing"]["ISE"] == 0.5
    assert d["max_tracking_error_m"] == [1.0, 2] and type(d["max_tracking_error_m"][1]) is int
    assert type(d["max_hook_swing_rad"]) is int and type(d["residual_payload_swing_rad"]) is int
    assert d["force_peak_N"] == [1.5, 2.5] and type(d["force_peak_N"][0]) is float
    assert d["force_rms_N"] == [1.0, 2.0] and d["t_start"] == 0.0
    assert m.to_json_dict()["max_hook_swing_rad"] == 3


def test_index_table_is_in_table_order_and_plain():
    idx = {o: {i: np.float64(10 * k + j) for j, i in enumerate(reversed(M.INDICES))}
           for k, o in enumerate(reversed(M.OUTPUTS))}
    m = M.Metrics(indices=idx, max_tracking_error_m=(0, 0), max_hook_swing_rad=0, max_payload_swing_rad=0,
                  residual_payload_swing_rad=0, force_peak_N=(0, 0), force_rms_N=(0, 0), chattering_N_per_s=(0, 0))
    table = m.index_table()
    assert list(table) == list(M.OUTPUTS) and all(list(r) == list(M.INDICES) for r in table.values())
    assert table["trolley_position"]["ISE"] == 23.0 and type(table["trolley_position"]["ISE"]) is float


def test_run_shorter_than_a_second_and_repeated_time_stamps():
    # 0.5 s: the RMS is the trapezoid's, sqrt(((9 + 25) / 2 * 0.5 + 0) / 0.5) and sqrt(16 / 2)
    t = np.array([10.0, 10.5])
    q, q_ref, _ = _run(t)
    m = M.compute_metrics(t, q, q_ref, np.array([[3.0, 4.0], [5.0, 0.0]]))
    assert m.force_rms_N == (math.sqrt(17.0), math.sqrt(8.0))
    # the first two samples of the window at the same time: still the trapezoid over the window
    t = np.array([0.0, 10.0, 10.0, 11.0])
    q, q_ref, _ = _run(t)
    f = np.array([[9.0, 9.0], [1.0, 2.0], [1.0, 2.0], [1.0, 2.0]])
    assert M.compute_metrics(t, q, q_ref, f).residual_force_rms_N == (1.0, 2.0)
    f[-1] = [3.0, 6.0]
    rr = M.compute_metrics(t, q, q_ref, f).residual_force_rms_N  # int_10^11 F^2 over 1 s: (1 + 9) / 2
    assert rr == (math.sqrt(5.0), math.sqrt(20.0))
    tv = M.total_variation_rate(np.array([0.0, 0.0, 1.0]), np.array([1.0, 2.0, 4.0]))
    assert tv.tolist() == [3.0]


def test_window_starts_exactly_at_t_end_minus_the_window_minus_1e_12():
    t_end = 7.0
    edge = t_end - 5.0 - 1e-12  # the first time the window holds, to the double
    t = np.array([0.0, np.nextafter(edge, -np.inf), edge, t_end])
    swing = np.zeros((4, 4))
    swing[1, 2] = 0.5   # just before the window
    swing[2, 2] = 0.03  # its first sample
    q, q_ref, f = _run(t, swing=swing)
    assert M.compute_metrics(t, q, q_ref, f).residual_payload_swing_rad == 0.03


def test_narrow_integer_types_do_not_wrap():
    # uint8 q below q_ref, and int8 times from -100 to 100 (t_end - t_start = 200 wraps in int8)
    t = np.array([-100, 0, 100], dtype=np.int8)
    q = np.zeros((3, 6), dtype=np.uint8)
    q[:, 0] = [100, 50, 0]
    q_ref = np.zeros((3, 2), dtype=np.uint8)
    q_ref[:, 0] = 200
    force = np.array([[1, 0], [2, 0], [4, 0]], dtype=np.int8)
    m = M.compute_metrics(t, q, q_ref, force)
    assert m.max_tracking_error_m == (200.0, 0.0)
    assert m.indices["trolley_position"]["IAE"] == 100 * (100 + 150) / 2 + 100 * (150 + 200) / 2
    assert m.force_rms_N[0] == math.sqrt((100 * (1 + 4) / 2 + 100 * (4 + 16) / 2) / 200)
    assert m.chattering_N_per_s == (3 / 200, 0.0) and (m.t_start, m.t_end) == (-100.0, 100.0)
    assert M.trapezoid(np.array([1, 1, 1], dtype=np.int8), t) == 200.0
    assert M.trapezoid(np.array([1, 1], dtype=np.int8), np.array([-100, 100], dtype=np.int8)) == 200.0
    swing = np.zeros((3, 6), dtype=np.int8)
    swing[1, 3] = -128  # |-128| is -128 in int8
    assert M.compute_metrics(t, swing, np.zeros((3, 2)), np.zeros((3, 2))).max_hook_swing_rad == 128.0
    assert M.total_variation_rate(t, np.array([0, 2, 0], dtype=np.int8)).tolist() == [4 / 200]


def test_integral_indices_of_one_three_and_one_column_outputs():
    # integral_indices against the one-index functions and an independent sum: one sample,
    # two samples, one column (1-D), three columns (the general row sum)
    assert M.integral_indices(np.array([4.0]), np.array([2.0])) == {"ISE": 0.0, "ITSE": 0.0, "IAE": 0.0, "ITAE": 0.0}
    assert M.integral_indices(np.array([1.0, 2.0]), np.array([1.0, -3.0])) == {
        "ISE": 5.0, "ITSE": 0.5 * (1.0 + 2.0 * 9.0), "IAE": 2.0, "ITAE": 0.5 * (1.0 + 2.0 * 3.0)}
    t = np.array([0.0, 0.5, 1.5, 2.0])
    e3 = np.array([[1.0, -2.0, 0.5], [0.0, 1.0, -1.0], [2.0, 0.0, 3.0], [-1.0, 1.0, 1.0]])
    sq, ab = (e3 * e3).sum(axis=1), np.abs(e3).sum(axis=1)
    trap = lambda y: float(sum(0.5 * (y[i] + y[i + 1]) * (t[i + 1] - t[i]) for i in range(3)))  # noqa: E731
    got = M.integral_indices(t, e3)
    assert got == pytest.approx({"ISE": trap(sq), "ITSE": trap(t * sq), "IAE": trap(ab), "ITAE": trap(t * ab)},
                                rel=1e-15)
    assert got == {"ISE": M.ise(t, e3), "ITSE": M.itse(t, e3), "IAE": M.iae(t, e3), "ITAE": M.itae(t, e3)}
    with pytest.raises(ValueError, match=r"^y and t must be 1-D of the same length, got \(3,\) and \(3, 1\)$"):
        M.integral_indices(np.zeros((3, 1)), np.zeros(3))


def test_integral_indices_take_narrow_integer_times_as_float():
    # int8 times 200 apart: an int8 difference would wrap to -56
    t = np.array([-100, 100], dtype=np.int8)
    assert M.integral_indices(t, np.array([1.0, 1.0])) == {"ISE": 200.0, "ITSE": 0.0, "IAE": 200.0, "ITAE": 0.0}


# -- the payload position error, the settle time and the largest force step -----------------------

def _loop_settle(t, p, goal, arrival, band):
    """The settle time by a plain backwards scan (independent of numpy's masks)."""
    last_out = None
    for k in range(len(t)):
        if t[k] >= arrival and math.hypot(p[k][0] - goal[0], p[k][1] - goal[1]) > band:
            last_out = k
    if not any(tk >= arrival for tk in t):
        return math.nan
    if last_out is None:
        return 0.0
    return math.nan if last_out == len(t) - 1 else t[last_out + 1] - arrival


def test_payload_error_settle_time_and_force_step_against_a_direct_computation():
    t = np.linspace(0.0, 20.0, 2001)
    goal = np.array([3.0, 2.0])
    # the payload approaches the goal along a decaying spiral: 0.3 exp(-0.5 (t - 8)) m away after t = 8
    r = np.where(t < 8.0, 0.3 + 0.3 * (8.0 - t), 0.3 * np.exp(-0.5 * (t - 8.0)))
    p = np.column_stack([goal[0] + r * np.cos(t), goal[1] + r * np.sin(t)])
    err = M.payload_position_error(t, p, goal, window=5.0)
    assert err == pytest.approx(max(math.hypot(*(p[k] - goal)) for k in range(len(t)) if t[k] >= 15.0 - 1e-12))
    assert err == pytest.approx(0.3 * math.exp(-0.5 * 7.0), rel=1e-9)
    for band in (0.05, 0.01, 0.2):
        want = _loop_settle(t, p, goal, 8.0, band)
        got = M.settle_time(t, p, goal, 8.0, band)
        assert got == pytest.approx(want, abs=1e-12)
        # the closed form: r falls to the band at t = 8 + 2 ln(0.3 / band), the next sample on
        assert got == pytest.approx(2.0 * math.log(0.3 / band), abs=0.01 + 1e-9)
    assert math.isnan(M.settle_time(t, p, goal, 8.0, 0.3 * math.exp(-6.0) / 2))  # outside at t_end = 20 s
    f = np.column_stack([np.sin(t), np.where(t > 10.0, 4.0, 1.0)])
    step = M.max_force_step(f)
    assert step[0] == pytest.approx(max(abs(math.sin(t[k]) - math.sin(t[k - 1])) for k in range(1, len(t))))
    assert step[1] == 3.0


def test_settle_time_edge_cases():
    t = np.arange(6) * 1.0
    goal = np.zeros(2)
    inside = np.zeros((6, 2))
    assert M.settle_time(t, inside, goal, 2.0) == 0.0  # within the band from the arrival on
    out_at_end = inside.copy()
    out_at_end[-1] = [0.1, 0.0]
    assert math.isnan(M.settle_time(t, out_at_end, goal, 2.0))  # still outside at the last sample
    assert math.isnan(M.settle_time(t, inside, goal, 9.0))  # the run ends before the arrival
    early = inside.copy()
    early[1] = [1.0, 0.0]  # outside before the arrival only: not counted
    assert M.settle_time(t, early, goal, 2.0) == 0.0
    late = inside.copy()
    late[3] = [0.0, 0.06]
    assert M.settle_time(t, late, goal, 2.0) == 2.0  # inside from t = 4 on, 2 s after the arrival
    assert M.settle_time(t, late, goal, 2.0, band=0.07) == 0.0
    with pytest.raises(ValueError, match="settle band must be > 0"):
        M.settle_time(t, inside, goal, 2.0, band=0.0)
    with pytest.raises(ValueError, match="payload_xy must have shape"):
        M.settle_time(t, np.zeros((6, 3)), goal, 2.0)
    assert M.max_force_step(np.array([[1.0, 2.0]])).tolist() == [0.0, 0.0]


def test_compute_metrics_carries_the_new_measures_into_metrics_json(t):
    q, q_ref, force = _log(t)
    plain = M.compute_metrics(t, q, q_ref, force)
    assert math.isnan(plain.payload_position_error_m) and math.isnan(plain.settle_time_s)  # no payload given
    assert plain.max_force_step_N == tuple(float(v) for v in np.max(np.abs(np.diff(force, axis=0)), axis=0))
    payload = np.column_stack([1.0 + 0.01 * np.cos(t), np.zeros_like(t)])
    m = M.compute_metrics(t, q, q_ref, force, M.ConvergenceThresholds(settle_band=0.02), payload_xy=payload,
                          goal=np.array([1.0, 0.0]), arrival_time=1.0)
    assert m.payload_position_error_m == pytest.approx(0.01) and m.settle_time_s == 0.0 and m.settle_band_m == 0.02
    d = m.to_json_dict()
    assert list(d)[:2] == ["status", "success"] and d["status"] is None  # bare arrays: no run status
    assert d["payload_position_error_m"] == m.payload_position_error_m and len(d["max_force_step_N"]) == 2
