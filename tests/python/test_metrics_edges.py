"""antisway.metrics at its edges: one or two samples, a zero time span, a residual window with one
or two samples, a run not starting at 0, an error above the threshold on the last sample,
integer input, and the error messages (the field and the shapes named).

Every expected value is written out by hand from the definitions in the module's docstring.
The mutation run (docs/reliability.md, section 8) found each of these cases unpinned.
"""

from __future__ import annotations

import math

import numpy as np
import pytest

from antisway import metrics as M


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
