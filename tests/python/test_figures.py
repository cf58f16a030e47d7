"""The figures beyond the paper's: the force spectrum against a known sine, the payload path
against the kinematics, and the TDE-LQR loop against a direct evaluation of K (sI - A)^-1 B."""

from __future__ import annotations

import math

import numpy as np
import pytest

import antisway
from antisway.kinematics import crane_points
from antisway.plotting import force_spectrum, plot_results


def test_force_spectrum_reads_a_sine_amplitude():
    t = np.arange(0, 20.0, 0.002)
    f0 = 12.5  # on a bin: 20 s gives 0.05 Hz bins
    force = np.column_stack([3.0 * np.sin(2 * np.pi * f0 * t) + 7.0, 0.5 * np.cos(2 * np.pi * 1.0 * t)])
    freq, amp = force_spectrum(t, force)
    assert freq[-1] == pytest.approx(250.0)
    k = int(np.argmax(amp[:, 0]))
    assert freq[k] == pytest.approx(f0)
    assert amp[k, 0] == pytest.approx(3.0, rel=1e-3)  # the Hann window's coherent gain removed
    assert amp[0, 0] < 1e-9  # the mean is removed
    assert amp[int(np.argmax(amp[:, 1])), 1] == pytest.approx(0.5, rel=1e-3)


def test_crane_points_match_the_documented_kinematics():
    rng = np.random.default_rng(5)
    q = rng.uniform(-1.0, 1.0, size=(50, 6))
    tr, hk, pl = crane_points(q, 1.3, 0.4)
    s, c = np.sin(q[:, 2:]), np.cos(q[:, 2:])
    np.testing.assert_allclose(hk[:, 2], -1.3 * c[:, 0] * c[:, 1])
    # The cable and rigging keep their lengths.
    np.testing.assert_allclose(np.linalg.norm(hk - tr, axis=1), 1.3)
    np.testing.assert_allclose(np.linalg.norm(pl - hk, axis=1), 0.4)
    np.testing.assert_allclose(pl[:, 1] - hk[:, 1], 0.4 * s[:, 3])


def test_path_and_spectrum_figures_draw_every_run():
    sc = antisway.scenario1().replace(duration=5.0, name="figs")
    rs = {c: antisway.simulate(sc, c) for c in ("asmc_tde", "zvd_pd")}
    figs = plot_results(rs, which=["path", "spectrum"])
    assert len(figs["path"].axes) == 2 and len(figs["spectrum"].axes) == 2
    # The payload path drawn is the kinematics of the log.
    line = figs["path"].axes[0].lines[2]  # after the reference and the goal
    _, _, pl = crane_points(rs["asmc_tde"].q, sc.plant.l1, sc.plant.l2)
    np.testing.assert_array_equal(line.get_xdata(), pl[:, 0])


def test_loop_transfer_is_K_zI_minus_Phi_inverse_G():
    control = pytest.importorskip("control")
    from antisway.loop import frequency_response, loop_margins, loop_transfer, plot_loop

    sc = antisway.scenario2()
    ctl = antisway.TdeLqr(sc.controller_config("tde_lqr"))
    K = np.asarray(ctl.gain)[0]
    p = sc.plant
    gamma = float(np.asarray(ctl.inertia)[0]) / (p.M1 + p.m1 + p.m2)
    Phi, G = (np.asarray(a) for a in antisway._core.tde_lqr_axis_model(p, sc.T, gamma))
    sys = loop_transfer(sc, 0)
    assert sys.dt == sc.T
    for w in (0.1, 2.97, 10.0, 100.0):
        z = np.exp(1j * w * sc.T)
        direct = K @ np.linalg.solve(z * np.eye(7) - Phi, G.reshape(7))
        assert frequency_response(sys, np.array([w]))[0] == pytest.approx(direct, rel=1e-9)
    m = loop_margins(sc, 0)
    # At the gain crossover |L| = 1 and the phase margin is 180 deg + the phase there.
    L = frequency_response(sys, np.array([m.crossover_rad_s]))[0]
    assert abs(L) == pytest.approx(1.0, rel=1e-6)
    assert m.phase_margin_deg == pytest.approx(180.0 + math.degrees(np.angle(L)), abs=1e-6)
    assert m.delay_margin_s == pytest.approx(math.radians(m.phase_margin_deg) / m.crossover_rad_s)
    # The closed loop of the Nyquist plot is stable: inside the unit circle.
    assert np.all(np.abs(np.linalg.eigvals(Phi - np.outer(G, K))) < 1.0)
    assert len(plot_loop(sc).axes) == 3
    with pytest.raises(ValueError, match="axis"):
        loop_transfer(sc, 2)
    assert isinstance(sys, control.StateSpace)


@pytest.fixture(scope="module")
def runs(beyond_runs):
    """Full 50 s runs of both scenarios with ASMC-TDE, SMC-SAC and TDE-LQR (conftest.py)."""
    return beyond_runs


def test_figures_label_tde_lqr(runs):
    figs = plot_results(runs["scenario1"], which=["hook"])
    labels = [t.get_text() for t in figs["hook"].axes[0].get_legend().get_texts()]
    assert "TDE-LQR (this project)" in labels and len(labels) == 3


def test_swing_envelope_figure(runs, tmp_path):
    fig = plot_results(runs["scenario1"], which=["swing"])["swing"]
    hook, payload = fig.axes
    assert hook.get_yscale() == "log" and payload.get_yscale() == "log"
    lines = {ln.get_label(): ln for ln in payload.get_lines() if not ln.get_label().startswith("_")}
    y = lines["TDE-LQR (this project)"].get_ydata()
    assert y[0] > 0.04 and y[-1] < 1e-3  # the TDE-LQR envelope falls by orders of magnitude
    assert lines["ASMC-TDE"].get_ydata()[-1] > 0.02  # ASMC-TDE's does not
    assert "swing" not in plot_results(runs["scenario1"], which=None)  # only on request (antisway run asks)


def test_every_figure_of_a_run_is_laid_out_without_overlaps_and_saved_whole(tmp_path):
    # constrained layout keeps the panels' labels and titles from overlapping; save_figure
    # writes the PNG at the path asked, nothing else beside it
    from matplotlib.layout_engine import ConstrainedLayoutEngine

    from antisway.plotting import save_figure

    r = antisway.simulate(antisway.scenario1().replace(duration=2.0), "tde_lqr")
    figs = plot_results({"tde_lqr": r}, which=["positions", "swing"])
    assert figs and all(isinstance(f.get_layout_engine(), ConstrainedLayoutEngine) for f in figs.values())
    save_figure(figs["positions"], tmp_path / "p.png")
    assert [p.name for p in tmp_path.iterdir()] == ["p.png"]
    assert (tmp_path / "p.png").read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"


def test_the_swing_envelope_takes_the_largest_angle_of_each_whole_window():
    from antisway.plotting import _envelope

    t = np.arange(0.0, 6.0 + 1e-9, 0.5)  # 0, 0.5, ..., 6.0
    x = np.abs(np.sin(t))
    centres, peaks = _envelope(t, x, 1.5)
    assert len(centres) == 4  # [0, 1.5), [1.5, 3), [3, 4.5), [4.5, 6)
    np.testing.assert_allclose(centres, [0.5, 2.0, 3.5, 5.0])
    np.testing.assert_allclose(peaks, [max(x[0:3]), max(x[3:6]), max(x[6:9]), max(x[9:12])])


def test_the_path_figure_shows_each_payload_relative_to_its_trolley_in_cm_side_by_side():
    sc = antisway.scenario1().replace(duration=5.0, name="figs")
    r = antisway.simulate(sc, "asmc_tde")
    fig = plot_results({"asmc_tde": r}, which=["path"])["path"]
    assert tuple(fig.get_size_inches()) == (11.0, 5.2)  # two equal-aspect panels side by side
    tr, _, pl = crane_points(r.q, sc.plant.l1, sc.plant.l2)
    (line,) = fig.axes[1].lines
    np.testing.assert_allclose(line.get_xdata(), 100.0 * (pl[:, 0] - tr[:, 0]), rtol=1e-12, atol=1e-12)
    np.testing.assert_allclose(line.get_ydata(), 100.0 * (pl[:, 1] - tr[:, 1]), rtol=1e-12, atol=1e-12)


def test_the_swing_figure_marks_a_later_goal_on_both_axes_and_names_it_on_the_first():
    first = antisway.scenario1().moves[0]
    sc = antisway.scenario1().replace(duration=4.0, name="later", moves=[
        first, antisway.Move(at=2.0, goal=[1.0, 0.5], duration=[3.0, 3.0])])
    fig = plot_results({"tde_lqr": antisway.simulate(sc, "tde_lqr")}, which=["swing"])["swing"]
    hook, payload = fig.axes
    assert [t.get_text() for t in hook.texts] == ["goal (1, 0.5) m\nat 2 s"] and not payload.texts
    for ax in (hook, payload):
        assert [list(ln.get_xdata()) for ln in ax.lines if list(ln.get_xdata()) == [2.0, 2.0]] == [[2.0, 2.0]]


def test_the_loop_figure_draws_the_frequencies_given_or_a_log_grid_up_to_near_the_nyquist_frequency():
    pytest.importorskip("control")
    from antisway.loop import plot_loop

    sc = antisway.scenario1()
    w = plot_loop(sc).axes[0].lines[0].get_xdata()  # the magnitude of the x axis
    assert len(w) == 3000 and w[0] == pytest.approx(1e-2) and w[-1] == pytest.approx(0.95 * math.pi / sc.T)
    given = [0.1, 1.0, 10.0]
    assert list(plot_loop(sc, omega=np.array(given)).axes[0].lines[0].get_xdata()) == given
