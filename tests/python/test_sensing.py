"""Sensors, drives and the state estimator from Python (issue 12, docs/sensing.md)."""

from __future__ import annotations

import math

import numpy as np
import pytest

import antisway as a
from antisway import _core as core
from antisway.experiments.sensing import industrial_targets, sensing_sweep
from antisway.scenario_file import ScenarioFileError, scenario_from_toml
from antisway.sensing import estimation_error, sensing_chain, sensing_row


def test_presets_are_the_numbers_of_the_issue():
    lab, ind = a.sensor_preset("lab"), a.sensor_preset("industrial")
    assert list(lab.resolution[:2]) == [1e-5, 1e-5] and list(lab.noise_std[2:]) == [0.5e-3] * 4
    assert list(lab.latency) == [0.0] * 6 and list(lab.period) == [0.0] * 6
    assert list(ind.resolution) == [1e-4, 1e-4, 1e-3, 1e-3, 1e-3, 1e-3]
    assert list(ind.noise_std[2:]) == [2e-3] * 4 and list(ind.noise_std[:2]) == [0.0, 0.0]
    assert list(ind.period[2:]) == [0.01] * 4 and list(ind.latency[2:]) == [0.02] * 4
    assert list(ind.dropout_fraction[2:]) == [0.01] * 4
    drive = a.actuator_preset("industrial")
    assert list(drive.lag) == [0.02, 0.02] and list(drive.rate_limit) == [2000.0, 2000.0] and drive.mode == "force"
    assert a.actuator_preset("industrial_speed").mode == "speed"
    assert a.sensor_preset("ideal") == a.SensorConfig() and a.actuator_preset("ideal") == a.ActuatorConfig()
    with pytest.raises(a.ConfigError, match="SensorConfig.preset must be one of 'ideal', 'lab', 'industrial'"):
        a.sensor_preset("camera")


@pytest.fixture(scope="module")
def industrial_runs():
    sc = a.scenario1().replace(**a.sensing_chain("industrial"))
    return sc, {name: a.simulate(sc, name) for name in ("tde_lqr", "asmc_tde", "smc_sac_plain", "zvd_pd")}


def test_industrial_targets_of_scenario_1(industrial_runs):
    sc, runs = industrial_runs
    assert sc.estimator.kind == "kalman" and sc.actuator == a.actuator_preset("industrial")
    checks = industrial_targets(runs)
    assert [name for name, _, _ in checks] == [
        "TDE-LQR completes", "transport error < 4 cm", "end error < 5 mm", "payload swing after 40 s < 0.005 rad",
        "chattering at most ASMC-TDE's", "no controller latches a fault from 1 % dropouts"]
    for name, measured, met in checks:
        assert met, f"{name}: {measured}"
    row = a.run_summary(runs["tde_lqr"])
    assert row["transport_error_m"] < 0.04 and row["final_error_m"] < 0.005 and row["settled_payload_rad"] < 0.005
    assert row["dropped_readings"] > 0  # the dropouts happened, and nothing latched
    for name in ("tde_lqr", "smc_sac_plain", "zvd_pd"):
        assert runs[name].success and not sensing_row(runs[name])["latched"], name


def test_measures_are_of_the_true_state_and_the_estimate_is_logged_beside_it(industrial_runs):
    _, runs = industrial_runs
    r = runs["tde_lqr"]
    assert r.estimated_q.shape == r.q.shape and not np.array_equal(r.estimated_q, r.q)
    err = estimation_error(r)
    # The Kalman filter's angle error is below the sensors' own (2 mrad noise and 1 mrad steps).
    sensor_sd = math.sqrt(2e-3 ** 2 + 1e-3 ** 2 / 12)
    assert np.all(err["q_rms"][2:] < sensor_sd), err["q_rms"]
    assert np.all(err["q_rms"][:2] < 1e-4)
    # NaN readings came through (dropouts) but no NaN force, and no estimator fault.
    assert np.isnan(r.readings[:, 2:]).any()
    assert np.all(np.isfinite(r.force)) and r.summary.estimator_faults == 0


def test_sensing_signals_reach_pandas_and_metrics_json(industrial_runs):
    from antisway.experiments.report import metrics_document

    _, runs = industrial_runs
    df = runs["tde_lqr"].to_pandas()
    assert np.array_equal(df["th3_est"].to_numpy(), runs["tde_lqr"].estimated_q[:, 4])
    assert {"x_meas", "th4d_est", "F_y_applied"} <= set(df.columns)
    doc = metrics_document("scenario1", runs)
    assert doc["controllers"]["tde_lqr"]["sensing"]["dropped_readings"] > 0


def test_ideal_chain_logs_nothing_extra_and_gives_the_exact_state():
    r = a.simulate(a.scenario1().replace(duration=1.0), "tde_lqr")
    assert "q_est" not in r.arrays and r.estimated_q is r.q and r.applied_force is r.force
    assert estimation_error(r)["q_rms"].tolist() == [0.0] * 6


def test_same_seed_same_readings_other_seed_other_readings():
    sc = a.scenario1().replace(duration=2.0, **a.sensing_chain("industrial"))
    r1, r2 = a.simulate(sc, "tde_lqr"), a.simulate(sc, "tde_lqr")
    for k in ("reading", "q_est", "force", "q"):
        assert np.array_equal(r1.arrays[k], r2.arrays[k], equal_nan=True), k
    r3 = a.simulate(sc.replace(seed=5), "tde_lqr")
    assert not np.array_equal(r1.arrays["reading"], r3.arrays["reading"], equal_nan=True)


def test_kalman_beats_the_plain_differentiator_on_the_rates():
    base = a.scenario1().replace(duration=20.0)
    kal = a.simulate(base.replace(**a.sensing_chain("lab", actuator="ideal")), "tde_lqr")
    dif = a.simulate(base.replace(**a.sensing_chain("lab", actuator="ideal", estimator="difference")), "tde_lqr")
    ek, ed = estimation_error(kal)["qd_rms"], estimation_error(dif)["qd_rms"]
    # Measured (50 s): the angle rates 5-16x closer with the filter (a factor 2 is asserted).
    assert np.all(ek[2:] * 2 < ed[2:]), (ek, ed)


def test_the_plain_differentiator_turns_dropouts_into_held_forces_not_nan():
    sc = a.scenario1().replace(duration=10.0, **a.sensing_chain("industrial", actuator="ideal", estimator="difference"))
    r = a.simulate(sc, "zvd_pd")
    assert np.all(np.isfinite(r.force))
    held = r.control_status == int(a.ControlStatus.HOLDING_FORCE)
    assert held.any()
    # Measured: the differentiator passes a dropped reading on as NaN for the 5 periods it is
    # held; two dropped samples in a row (any angle channel) exceed max_hold_samples = 5 and the
    # policy latches zero force, as it is told to (docs/sensing.md; the Kalman filter coasts).
    latched = r.control_status == int(a.ControlStatus.FAULT)
    assert np.all(r.force[latched] == 0.0)


def test_speed_drive_runs_tde_lqr_and_refuses_a_force_only_controller():
    sc = a.scenario1().replace(duration=40.0, **a.sensing_chain("lab", actuator="industrial_speed"))
    assert sc.estimator.input == "force"  # the drive reports the force it applied: the filter's input
    r = a.simulate(sc, "tde_lqr")
    assert r.success and a.run_summary(r)["transport_error_m"] < 0.04
    with pytest.raises(a.ConfigError, match="ActuatorConfig.mode is 'speed', but zvd_pd commands a force only"):
        a.simulate(sc, "zvd_pd")


def test_sensing_chain_sizes_the_force_report_for_the_crane():
    crane = a.crane_preset("overhead_10t").params
    lab, big = a.sensing_chain("industrial")["sensors"], a.sensing_chain("industrial", crane=crane)["sensors"]
    ratio = (crane.M1 + crane.m1 + crane.m2) / 25.0
    assert big.force_noise_std[0] == pytest.approx(ratio * lab.force_noise_std[0], rel=1e-12)
    assert list(big.noise_std) == list(lab.noise_std)
    sc = scenario_from_toml('base = "scenario1"\n[sensors]\npreset = "industrial"\n[estimator]\nkind = "kalman"\n')
    assert list(sc.sensors.force_noise_std) == list(lab.force_noise_std)


def test_the_simulator_gives_the_controller_the_drives_report():
    sc = a.scenario1().replace(duration=2.0, actuator=a.ActuatorConfig(rate_limit=[2000.0, 2000.0]))
    r = a.simulate(sc, "asmc_tde")
    report = r.log["arrays"]["applied_report"]
    assert np.array_equal(report[0], [0.0, 0.0])
    # The report at k is the drive's mean over period k - 1; the first RK4 step's force of that
    # period is logged as `applied`: they differ where the rate limit acts, and agree in sign.
    assert not np.array_equal(report[1:], r.log["arrays"]["applied"][:-1])
    silent = a.simulate(sc.replace(sensors=a.SensorConfig(force_measured=[0.0, 0.0])), "asmc_tde")
    assert np.isnan(silent.log["arrays"]["applied_report"]).all()
    assert not np.array_equal(silent.force, r.force)


def test_scenario_file_tables_with_presets_and_overrides():
    sc = scenario_from_toml('base = "scenario1"\n[sensors]\npreset = "industrial"\nnoise_std = [0, 0, 1e-3, 1e-3, 0, 0]\n'
                            '[estimator]\nkind = "kalman"\nforce_noise = 20.0\n[actuator]\npreset = "industrial"\n'
                            'dead_time = 0.004\n')
    assert list(sc.sensors.noise_std) == [0, 0, 1e-3, 1e-3, 0, 0] and list(sc.sensors.period[2:]) == [0.01] * 4
    assert sc.estimator.force_noise == 20.0 and sc.actuator.dead_time == 0.004 and list(sc.actuator.lag) == [0.02] * 2
    assert scenario_from_toml(sc.to_toml()) == sc


@pytest.mark.parametrize("text,key,match", [
    ('[sensors]\npreset = "camera"', "sensors.preset", "one of"),
    ('[sensors]\nseed = 3', "sensors.seed", "unknown key"),
    ('[sensors]\nnoise_std = [0, 0, -1, 0, 0, 0]', "sensors.noise_std[2]", "must be in [0, 1]"),
    ('[sensors]\nlatency = [0, 0, 0.003, 0, 0, 0]\n[estimator]\nkind = "kalman"', "sensors.latency[th1]",
     "whole number of control periods"),
    ('[sensors]\nperiod = [0, 0, 0.005, 0, 0, 0]\n[estimator]\nkind = "kalman"', "sensors.period[th1]",
     "whole number of control periods"),
    ('[sensors]\npreset = "lab"', "estimator.kind", "choose 'difference' or 'kalman'"),
    ('[sensors]\nmeasured = [0, 1, 1, 1, 1, 1]\n[estimator]\nkind = "kalman"', "sensors.measured[x]",
     "trolley position"),
    ('[sensors]\nmeasured = [1, 1, 1, 0, 1, 0]\n[estimator]\nkind = "kalman"', "sensors.measured[th2, th4]",
     "must not both be 0"),
    ('[estimator]\nkind = "kalman"\nmax_coast = -1', "estimator.max_coast", "[0, 10]"),
    ('[actuator]\ndead_time = 0.001', "actuator.dead_time", "whole number of control periods"),
    ('[sensors]\nforce_measured = [0, 0]\n[actuator]\nmode = "speed"\n[estimator]\nkind = "kalman"', "estimator.input",
     "must be 'none'"),
])
def test_bad_sensing_tables_name_the_key(text, key, match):
    with pytest.raises(ScenarioFileError) as info:
        scenario_from_toml('base = "scenario1"\n' + text)
    assert info.value.key == key and match in info.value.reason, (info.value.key, info.value.reason)


def test_state_estimator_from_python_matches_the_simulator():
    sc = a.scenario1().replace(duration=3.0, **a.sensing_chain("industrial"))
    r = a.simulate(sc, "tde_lqr")
    est = a.StateEstimator(sc.estimator, sc.sensors, sc.T)
    n = r.samples
    fresh = np.array([sum(1 << i for i in range(6) if (k - round(sc.sensors.latency[i] / sc.T))
                          % max(1, round(sc.sensors.period[i] / sc.T)) == 0) for k in range(n)], dtype=np.uint8)
    forces = r.log["arrays"]["applied_report"]  # the drive's report is the filter's input
    out = est.run(r.readings, fresh, forces)
    assert np.array_equal(out["q"], r.estimated_q) and np.array_equal(out["qd"], r.estimated_qd)
    est.reset()
    one = est.update(r.readings[0], int(fresh[0]), [0.0, 0.0])
    assert np.array_equal(one["q"], r.estimated_q[0]) and one["status"] == a.EstimatorStatus.OK
    assert est.covariance(0, 0).shape == (7, 7) and est.schedule_length == 5
    with pytest.raises(ValueError, match=r"readings must have shape \(n, 6\)"):
        est.run(np.zeros((3, 5)), np.zeros(3, dtype=np.uint8), np.zeros((3, 2)))
    with pytest.raises(a.ConfigError, match="'truth' is the simulator's exact state"):
        a.StateEstimator(a.EstimatorConfig(), a.SensorConfig(), 0.002)


def test_analyze_sensing_sweep_is_small_and_honest():
    sweep = sensing_sweep("scenario1", ["tde_lqr"], noise_scales=(0.0, 4.0), latencies_ms=(0.0,), breakdown=False)
    rows = {(r["sweep"], r["noise_scale"], r["latency_ms"]): r for r in sweep.rows}
    assert len(rows) == 3
    quiet, loud = rows[("noise", 0.0, 20.0)], rows[("noise", 4.0, 20.0)]
    assert loud["residual_payload_rad"] > quiet["residual_payload_rad"]
    assert loud["estimator_rms_th3"] > quiet["estimator_rms_th3"]
    assert "| tde_lqr | noise |" in sweep.table_markdown()
    with pytest.raises(a.ConfigError, match="whole number of control periods"):
        sensing_sweep("scenario1", ["tde_lqr"], noise_scales=(), latencies_ms=(3.0,), breakdown=False)


def test_c_level_objects_check_their_arguments():
    with pytest.raises(a.ConfigError, match=r"SensorConfig.measured\[th1\] must be 0 \(not measured\) or 1"):
        core.StateEstimator(a.EstimatorConfig(kind="kalman"), a.SensorConfig(measured=[1, 1, 0.5, 1, 1, 1]), 0.002)
    with pytest.raises(ValueError, match="fresh must be a bit mask"):
        core.StateEstimator(a.EstimatorConfig(kind="kalman"), a.SensorConfig(), 0.002).update(np.zeros(6), 64, [0, 0])


@pytest.mark.parametrize("kwargs, arg", [({"sensors": b"industrial"}, "sensors"), ({"sensors": None}, "sensors"),
                                         ({"actuator": b"industrial"}, "actuator"),
                                         ({"estimator": b"kalman"}, "estimator")])
def test_sensing_chain_takes_names_as_str_only(kwargs, arg):
    with pytest.raises(ValueError, match=f"sensing_chain: {arg} must be a name"):
        sensing_chain(**kwargs)


@pytest.mark.parametrize("workers", [1, 3, None])
def test_the_sweep_runs_on_as_many_threads_as_asked(monkeypatch, workers):
    # `workers` bounds the load a sweep puts on the machine (default: the CPU count); the rows
    # come back in the jobs' order whatever the number. Nothing is simulated here.
    import os
    from concurrent.futures import ThreadPoolExecutor

    from antisway.experiments import sensing

    pools = []

    class Recorded(ThreadPoolExecutor):
        def __init__(self, max_workers=None, **kw):
            pools.append(max_workers)
            super().__init__(max_workers=max_workers, **kw)

    monkeypatch.setattr(sensing, "ThreadPoolExecutor", Recorded)
    monkeypatch.setattr(sensing, "_run", lambda sc, c: {"ran": c})
    sweep = sensing_sweep("scenario1", ["tde_lqr", "asmc_tde"], noise_scales=(0.0, 2.0), latencies_ms=(),
                          breakdown=False, workers=workers)
    assert pools == [workers or os.cpu_count()]
    assert [(r["ran"], r["noise_scale"]) for r in sweep.rows] == [("tde_lqr", 0.0), ("asmc_tde", 0.0),
                                                                  ("tde_lqr", 2.0), ("asmc_tde", 2.0)]


def test_the_sweep_table_names_its_columns_as_the_documentation_does():
    from antisway.experiments.sensing import SensingSweep

    head = SensingSweep(scenario="s", chain="industrial", estimator="kalman", rows=[]).table_markdown().splitlines()[0]
    assert [c.strip() for c in head.strip("|").split("|")] == [
        "controller", "sweep", "noise x", "latency [ms]", "status", "t_end [s]", "residual payload [rad]",
        "chattering [N/s]", "estimator RMS th3/th4 [mrad]", "latched"]


def test_a_sweep_rows_chattering_is_the_mean_of_both_axes():
    sweep = sensing_sweep(a.scenario1().replace(duration=5.0), ["tde_lqr"], noise_scales=(1.0,), latencies_ms=(),
                          breakdown=False)
    (row,) = sweep.rows
    x, y = row["chattering_x_N_per_s"], row["chattering_y_N_per_s"]
    assert x > 0 and y > 0
    assert row["chattering_N_per_s"] == pytest.approx(0.5 * (x + y), rel=1e-12)
