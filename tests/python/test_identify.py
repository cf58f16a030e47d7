"""Identification from logged experiments (antisway.identification, docs/commissioning.md):
simulated identification experiments of each crane preset and of one crane no preset names,
with the industrial sensors and drive; the issue's tolerances; a TDE-LQR designed from the
identified crane on the true one; the log readers."""

from __future__ import annotations

import math

import numpy as np
import pytest

import antisway
from antisway import crane_scenario, sensing_chain
from antisway._core import CraneParams, swing_modes, with_scaled_losses
from antisway.identification import LogError, identify, log_from_frame, log_from_result, read_log
from antisway.identification.experiment import BUMPS, frequency_cycles, identification_experiment
from antisway.identification.log import ExperimentLog
from antisway.identification.pendulum import along_the_valley, held_modes
from antisway.identification.report import Estimate, Identification
from antisway.kinematics import crane_points


def _unnamed() -> CraneParams:
    """The 10 t bridge crane with a 500 kg payload: no preset names it."""
    p = CraneParams(M1=2000.0, M2=8000.0, m1=200.0, m2=500.0, l1=8.0, l2=1.0)
    return with_scaled_losses(p, 0.01, 0.01)


def _experiment(name: str):
    sc = crane_scenario("overhead_10t").replace(name=name, plant=_unnamed(), nominal=_unnamed()) \
        if name == "m2_500kg" else crane_scenario(name)
    return identification_experiment(sc.replace(**sensing_chain("industrial", crane=sc.plant)))


CRANES = ("lab", "overhead_10t", "gantry_40t", "m2_500kg")


@pytest.fixture(scope="module")
def identified():
    """Each crane's identification experiment run with the pd loop, and what identify found."""
    out = {}
    for name in CRANES:
        sc = _experiment(name)
        run = antisway.simulate(sc, "pd")
        assert run.success, run.message
        out[name] = (sc, run, identify(log_from_result(run)))
    return out


def _rel(got: float, want: float) -> float:
    return abs(got - want) / abs(want)


@pytest.mark.parametrize("name", CRANES)
def test_rope_lengths_modes_and_friction_within_the_issues_tolerances(identified, name):
    sc, _, idn = identified[name]
    true, got = sc.plant, idn.crane()
    assert _rel(got.l1, true.l1) < 0.02, (got.l1, true.l1)
    modes_true, modes_got = swing_modes(true)[:, :, 0], swing_modes(got)[:, :, 0]
    assert np.all(np.abs(modes_got / modes_true - 1.0) < 0.01), (modes_got, modes_true)
    for k in ("f_rx", "f_ry"):
        assert _rel(getattr(got, k), getattr(true, k)) < 0.2, (k, getattr(got, k), getattr(true, k))


@pytest.mark.parametrize("name", CRANES)
def test_each_estimate_has_a_finite_uncertainty_and_the_masses_are_close(identified, name):
    sc, _, idn = identified[name]
    for key in ("l1", "l2", "payload_share", "mass_ratio", "omega_slow", "omega_fast", "M1", "M2", "m1", "m2",
                "f_rx", "f_ry", "k_rx", "k_ry", "lag_x", "lag_y"):
        e = idn.estimates[key]
        assert math.isfinite(e.value) and math.isfinite(e.std) and e.std >= 0.0 and e.method, (key, e)
    assert _rel(idn.value("hanging_mass"), sc.plant.m1 + sc.plant.m2) < 0.02
    assert _rel(idn.value("M2"), sc.plant.M2) < 0.02


@pytest.mark.parametrize("name", CRANES)
def test_the_drives_lag_is_found_and_an_unreached_rate_limit_is_left_unlimited(identified, name):
    sc, run, idn = identified[name]
    for i, a in enumerate("xy"):
        assert _rel(idn.value(f"lag_{a}"), sc.actuator.lag[i]) < 0.05
        seen = float(np.max(np.abs(np.diff(run.arrays["applied"][:, i])))) / sc.T
        assert seen < sc.actuator.rate_limit[i]  # the experiment never reaches the industrial drive's limit
        assert not idn.rate_reached[a]
    assert idn.drive()["rate_limit"] == [math.inf, math.inf]


def test_a_rate_limit_that_binds_is_measured():
    sc = crane_scenario("lab")
    sc = sc.replace(**sensing_chain("industrial", crane=sc.plant))
    sc = sc.replace(actuator=sc.actuator.replace(rate_limit=[40.0, 40.0]), duration=20.0)
    run = antisway.simulate(sc, "pd")
    from antisway.identification.trolley import fit_drive

    fit = fit_drive(np.asarray(run.time), run.arrays["force"][:, 0], run.arrays["applied"][:, 0])
    assert fit is not None and fit.rate_reached
    assert fit.rate_limit == pytest.approx(40.0, rel=1e-6)
    assert fit.lag == pytest.approx(0.02, rel=0.05)


def _residual(sc, controller: str):
    r = antisway.simulate(sc, controller)
    assert r.success, (controller, r.message)
    t, q = np.asarray(r.time), np.asarray(r.q)
    last = t >= t[-1] - 5.0
    _, _, load = crane_points(q, sc.plant.l1, sc.plant.l2)
    err = np.hypot(load[last, 0] - sc.goal[0], load[last, 1] - sc.goal[1])
    return float(np.max(np.abs(q[last, 4:6]))), float(np.max(err))


@pytest.mark.parametrize("name", ["overhead_10t", "gantry_40t", "m2_500kg"])
def test_tde_lqr_designed_from_the_identified_crane_meets_the_targets_on_the_true_crane(identified, name):
    sc_exp, _, idn = identified[name]
    crane = idn.crane()
    true = sc_exp.plant
    base = crane_scenario(name) if name != "m2_500kg" else crane_scenario("overhead_10t").replace(plant=true, nominal=true)
    model = sensing_chain("industrial", crane=crane)   # the estimator built on the identified crane
    drive = sensing_chain("industrial", crane=true)["actuator"]  # the drive the crane has
    sc = base.replace(nominal=crane, sensors=model["sensors"], estimator=model["estimator"], actuator=drive)
    assert sc.plant == true and sc.nominal == crane
    swing, err = _residual(sc, "tde_lqr")
    assert swing < 1e-3 and err < 0.01, (swing, err)


def test_csv_and_parquet_logs_give_the_result_files_estimates(identified, tmp_path):
    _, run, idn = identified["lab"]
    frame = run.to_pandas()
    frame.to_csv(tmp_path / "lab.csv")
    frame.to_parquet(tmp_path / "lab.parquet")
    for path in (tmp_path / "lab.csv", tmp_path / "lab.parquet"):
        got = identify(read_log(path))
        for key in ("l1", "l2", "f_rx", "M1"):
            assert got.value(key) == pytest.approx(idn.value(key), rel=1e-3), (path, key)


def test_a_log_from_the_speed_alone_is_integrated(identified):
    _, run, _ = identified["lab"]
    frame = run.to_pandas()[["xd", "yd", "th1", "th3", "F_x"]].iloc[:500]
    log = log_from_frame(frame, source="speeds")
    assert log.position[0, 0] == 0.0
    assert np.allclose(log.position[:, 0], np.asarray(run.q)[:500, 0] - run.q[0, 0], atol=1e-5)
    assert np.isnan(log.angles[:, 1]).all() and log.applied is None


def test_bad_logs_are_refused_with_the_column_named(tmp_path):
    import pandas as pd

    t = np.arange(200) * 0.01
    pd.DataFrame({"t": t, "x": t, "y": t}).drop(columns=["y"]).to_csv(tmp_path / "no_y.csv", index=False)
    with pytest.raises(LogError, match="y_meas or y"):
        read_log(tmp_path / "no_y.csv")
    uneven = t.copy()
    uneven[50] += 0.003
    pd.DataFrame({"t": uneven, "x": t, "y": t}).to_csv(tmp_path / "uneven.csv", index=False)
    with pytest.raises(LogError, match="uniformly sampled"):
        read_log(tmp_path / "uneven.csv")
    (tmp_path / "log.txt").write_text("x")
    with pytest.raises(LogError, match="unknown log format"):
        read_log(tmp_path / "log.txt")
    pd.DataFrame({"t": t, "x": t, "y": t}).to_csv(tmp_path / "no_angles.csv", index=False)
    with pytest.raises(ValueError, match="both angles"):
        identify(read_log(tmp_path / "no_angles.csv"))


def test_held_modes_are_the_undamped_swing_modes_of_the_crane():
    p = CraneParams(m1=200.0, m2=5000.0, l1=8.0, l2=1.0, d_1=0.0, d_2=0.0, d_3=0.0, d_4=0.0)
    want = swing_modes(p)[0, :, 0]
    assert held_modes(p.l1, p.l2, p.m2 / (p.m1 + p.m2), p.g) == pytest.approx(want, rel=1e-9)


def test_the_log_and_the_estimates_are_plain_records(identified):
    _, run, idn = identified["lab"]
    log = log_from_result(run)
    assert isinstance(log, ExperimentLog) and log.T == pytest.approx(0.002) and log.angles.shape[1] == 4
    assert all(isinstance(e, Estimate) for e in idn.estimates.values())
    assert "l1" in idn.table() and "note:" in idn.table()


def _train_cycles_of(sc) -> int:
    """Back-and-forth cycles per train the fast frequency's bound asks of a crane's experiment."""
    return frequency_cycles(sc, BUMPS)


def _short_l2(sensors: str):
    """The 10 t bridge crane with l2 = 0.3 m: its fast mode (30 rad/s) barely moves the angles."""
    p = with_scaled_losses(CraneParams(M1=2000.0, M2=8000.0, m1=200.0, m2=5000.0, l1=8.0, l2=0.3), 0.01, 0.01)
    sc = crane_scenario("overhead_10t").replace(plant=p, nominal=p)
    return sc.replace(**sensing_chain(sensors, crane=p)) if sensors != "ideal" else sc


def test_a_fast_mode_the_angle_sensors_barely_see_gets_longer_trains():
    # the trains are sized from the Cramer-Rao bound of the fast frequency: 2 mrad angle noise
    # on a mode that moves the angles by a fraction of a milliradian needs many cycles; exact
    # readings need the least; the presets' experiments keep their four
    assert _train_cycles_of(_short_l2("industrial")) > 2 * _train_cycles_of(_short_l2("ideal"))
    assert _train_cycles_of(_short_l2("ideal")) == 4
    for name in ("lab", "overhead_10t", "gantry_40t"):
        assert _train_cycles_of(crane_scenario(name).replace(**sensing_chain("industrial", crane=crane_scenario(name).plant))) == 4


def test_train_cycles_grow_with_the_square_of_the_angle_noise():
    sc = _short_l2("industrial")
    noisy = sc.sensors.replace(noise_std=[0, 0, 4e-3, 4e-3, 4e-3, 4e-3], resolution=[1e-4, 1e-4, 0, 0, 0, 0])
    quiet = sc.sensors.replace(noise_std=[0, 0, 2e-3, 2e-3, 2e-3, 2e-3], resolution=[1e-4, 1e-4, 0, 0, 0, 0])
    ratio = _train_cycles_of(sc.replace(sensors=noisy)) / _train_cycles_of(sc.replace(sensors=quiet))
    assert ratio == pytest.approx(4.0, rel=0.1)


def test_a_restart_along_the_valley_keeps_both_swing_frequencies():
    # the frequencies fix l1 + l2 and (1 - r) l1 l2; the restarts of a fit whose split is
    # uncertain move along that curve only
    theta = np.array([3.0, 0.5, 1000.0 / 1030.0, 0.02])
    for factor in (0.25, 0.5, 2.0, 4.0):
        moved = along_the_valley(theta, factor)
        assert moved is not None and moved[1] == pytest.approx(factor * 0.5)
        assert held_modes(*moved[:3], 9.81) == pytest.approx(held_modes(*theta[:3], 9.81), rel=1e-12)
        assert 0.0 < moved[2] < 1.0
    assert along_the_valley(theta, 8.0) is None  # l2 = 4 m would leave no l1


def test_a_mass_the_log_does_not_determine_is_refused_by_name_not_by_craneparams():
    # a fit that lost the swing (a 30 m rope's experiment) gave a hanging mass of -552 +- 704 kg;
    # the identified crane is refused naming the estimate and its uncertainty
    est = {k: Estimate(v, 0.1 * abs(v), u, "test") for k, v, u in (
        ("M1", 20000.0, "kg"), ("M2", 45000.0, "kg"), ("m1", -220.6, "kg"), ("m2", -331.7, "kg"),
        ("l1", 6.2, "m"), ("l2", 23.4, "m"), ("f_rx", 1453.0, "N"), ("k_rx", 0.0, "N s^2/m^2"),
        ("f_ry", 245.0, "N"), ("k_ry", 0.0, "N s^2/m^2"), ("hanging_mass", -552.3, "kg"),
        ("d_1", 1.0, ""), ("d_2", 1.0, ""), ("d_3", 1.0, ""), ("d_4", 1.0, ""))}
    idn = Identification(est, [], 9.81, 0.002, 100.0, np.zeros(2), np.ones(2), {}, np.zeros(2))
    with pytest.raises(ValueError, match=r"identified m1 = -220.6 \+- 22 kg is not positive.*hanging mass -552.3"):
        idn.crane()


def _lab_problem(duration: float = 12.0):
    from antisway.identification import _planes
    from antisway.identification.pendulum import _Problem

    sc = crane_scenario("lab")
    sc = sc.replace(**sensing_chain("industrial", crane=sc.plant), duration=duration)
    log = log_from_result(antisway.simulate(sc, "pd"))
    return _Problem(_planes(log), log.t, log.g)


def test_the_fits_jacobian_is_scipys_forward_difference_from_fewer_plane_simulations(monkeypatch):
    # a plane's own damping and initial values move only its residuals: their columns simulate
    # that plane alone (4 shared parameters x 2 planes + 12 own = 20 plane simulations, not 32)
    from scipy.optimize._numdiff import approx_derivative

    from antisway.identification.pendulum import _Objective, _physical, _start, _unbounded

    problem = _lab_problem()
    p0 = _unbounded(_start(problem))
    want = approx_derivative(lambda p: problem.residuals(_physical(p)), p0, method="2-point")
    objective = _Objective(problem)
    objective(p0)
    calls = []
    angles = problem.angles
    monkeypatch.setattr(problem, "angles", lambda theta, k: calls.append(k) or angles(theta, k))
    assert np.array_equal(objective.jac(p0), want)
    assert len(calls) == 20


def test_the_slow_period_is_read_from_the_hook_angles():
    # the start's windows are half and one and a half of it: a 30 m rope's 11.3 s period, not
    # the lab's 2 s, sets them
    from antisway.identification.pendulum import slow_period

    t = np.arange(0.0, 150.0, 0.01)
    rng = np.random.default_rng(3)
    # the trains drive the fast mode, hook and payload against each other, harder than the slow
    # swing that moves them together (a spectrum of the hook alone peaks at the trains' 0.22 s)
    slow, fast = 0.01 * np.sin(2 * np.pi * t / 11.3), 0.03 * np.sin(2 * np.pi * t / 0.22)
    hook = slow + fast + rng.normal(0, 2e-3, t.size)
    payload = slow - 6.0 * fast + rng.normal(0, 2e-3, t.size)
    hook[::7] = np.nan
    assert slow_period(t, [(hook, payload), (0.5 * hook, 0.5 * payload)]) == pytest.approx(11.3, rel=0.01)
    problem = _lab_problem()
    assert problem.slow == pytest.approx(2 * np.pi / swing_modes(crane_scenario("lab").plant)[0, 0, 0], rel=0.05)


def test_the_experiment_is_sized_until_the_bound_on_l1_is_half_the_tolerance(identified):
    # the Cramer-Rao bound of the experiment predicts the fit's own uncertainty of l1, and the
    # trains get the cycles that put it at 1 %: overhead_10t's four cycles carried 2.5 % (21 cycles now)
    from antisway.identification.experiment import SPLIT_TOLERANCE, split_doubt

    sc, _, idn = identified["overhead_10t"]
    bound = split_doubt(sc)
    assert bound <= 1.05 * SPLIT_TOLERANCE
    assert (len(sc.moves) - len(crane_scenario("overhead_10t").moves)) // BUMPS > 2 * 4 + 1
    own = idn.estimates["l1"].std / idn.value("l1")
    assert 0.5 < own / bound < 2.0, (own, bound)


def _fit_with_l1_doubt(doubt: float):
    """A least-squares result whose covariance gives l1 the relative standard deviation ``doubt``."""
    from types import SimpleNamespace

    from antisway.identification.pendulum import _unbounded

    x = _unbounded(np.array([3.0, 0.5, 0.97, 0.02]))
    fun = np.full(1004, 1e-3)
    s2 = float(fun @ fun) / (fun.size - x.size)
    jac = np.diag(np.sqrt(s2) / np.array([doubt, 0.1, 0.1, 0.01]))
    return SimpleNamespace(x=x, fun=fun, jac=jac, cost=0.5 * float(fun @ fun), success=True)


def test_a_fit_that_claims_the_tolerance_is_not_restarted(monkeypatch):
    # the restarts (four more fits, 5x the time) run only where the fit's own l1 doubt is above
    # the 2 % tolerance; a designed experiment carries 1 %
    from antisway.identification import pendulum

    monkeypatch.setattr(pendulum, "_lm", lambda problem, p0: (_ for _ in ()).throw(AssertionError("restarted")))
    calm = _fit_with_l1_doubt(0.015)
    assert pendulum._best_along_the_valley(None, calm) is calm
    with pytest.raises(AssertionError, match="restarted"):
        pendulum._best_along_the_valley(None, _fit_with_l1_doubt(0.03))


def test_the_slow_period_holds_on_a_long_noisy_log():
    # a long experiment: the slow swing rung once by the move and decaying, the trains' fast
    # line against it, independent noise on both angles; in one periodogram of the whole 700 s a
    # bin of noise outgrows the slow peak (0.027 s read), the segments' average does not
    from antisway.identification.pendulum import slow_period

    t = np.arange(0.0, 700.0, 0.01)
    rng = np.random.default_rng(1)
    slow = 0.01 * np.exp(-t / 40.0) * np.sin(2 * np.pi * t / 3.75)
    fast = 0.002 * np.sin(2 * np.pi * t / 0.225) * (t > 20.0)
    hook = slow + fast + rng.normal(0, 6e-3, t.size)
    payload = slow - 6.0 * fast + rng.normal(0, 6e-3, t.size)
    assert slow_period(t, [(hook, payload)]) == pytest.approx(3.75, rel=0.01)
