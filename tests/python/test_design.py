"""The design of every controller from the nominal crane (antisway.design, C++ design_controllers)
and the crane presets (``[plant] preset``, ``crane_scenario``, ``antisway design``): Table 1 on the
lab crane, the designed gains when a scenario gives none, and the closed loop they give on the
presets and on cranes no preset names."""

from __future__ import annotations

import math

import numpy as np
import pytest

import antisway
from antisway import CraneParams, EstimatorConfig, Move, ReferenceLimits, Scenario, Disturbance
from antisway.cli import main as cli_main
from antisway.design import designed_gains, designed_noise
from antisway.kinematics import crane_points
from antisway.presets import crane_scenario
from antisway.scenario import DEFAULT_GAINS
from antisway.scenario_file import ScenarioFileError, apply_gains_file, scenario_from_toml


def test_lab_design_is_table1_and_the_defaults_exactly():
    assert designed_gains(CraneParams()) == DEFAULT_GAINS
    e = EstimatorConfig()
    assert designed_noise(CraneParams()) == {"acceleration_noise": e.acceleration_noise,
                                             "angular_noise": e.angular_noise, "force_noise": e.force_noise}
    assert antisway.scenario1().gains == DEFAULT_GAINS


def test_a_scenario_without_gains_gets_the_designed_ones_and_replace_designs_again():
    sc = crane_scenario("overhead_10t")
    assert sc.given_gains == {}
    assert sc.gains == designed_gains(sc.nominal, sc.T, sc.actuator)
    assert sc.gains["tde_lqr"]["M_const"] == pytest.approx([0.7 * 7200 / 25] * 2)
    lab = sc.replace(nominal=CraneParams())
    assert lab.gains == DEFAULT_GAINS
    given = sc.replace(gains={"shaped_pd": {"Kp": [1.0e4, 2.0e4]}})
    assert given.gains["shaped_pd"]["Kp"] == [1.0e4, 2.0e4]
    assert given.gains["shaped_pd"]["Kd"] == sc.gains["shaped_pd"]["Kd"]
    assert given.replace(duration=30.0).given_gains == {"shaped_pd": {"Kp": [1.0e4, 2.0e4]}}


def test_the_drives_force_limit_is_designed_into_every_family():
    sc = crane_scenario("gantry_40t")
    drive = antisway.actuator_preset("industrial").replace(max_force=[50e3, 120e3])
    g = sc.replace(actuator=drive).gains
    assert all(g[fam]["limit"]["max_force"] == [50e3, 120e3] for fam in g)
    assert "limit" not in sc.gains["tde_lqr"]


def test_plant_preset_in_a_file_brings_the_crane_its_move_and_limits():
    sc = scenario_from_toml('[plant]\npreset = "gantry_40t"\nm2 = 20000.0\n[sensors]\npreset = "industrial"\n[estimator]\nkind = "kalman"\n')
    c = antisway.crane_preset("gantry_40t")
    assert sc.plant.m2 == 20000.0 and sc.plant.M2 == c.params.M2
    assert sc.nominal == sc.plant  # the nominal defaults to the plant, its keys included
    assert sc.duration == c.duration
    assert list(sc.moves[0].goal) == list(c.goal)
    assert list(sc.reference_limits.max_velocity) == pytest.approx(list(c.max_velocity))
    assert sc.gains == designed_gains(sc.nominal, sc.T, sc.actuator)
    assert sc.estimator.force_noise == pytest.approx(designed_noise(sc.nominal)["force_noise"])
    fixed = scenario_from_toml('[plant]\npreset = "gantry_40t"\n[sensors]\npreset = "industrial"\n[estimator]\nkind = "kalman"\nforce_noise = 5000.0\n'
                               '[nominal]\nl1 = 10.0\n[[reference.moves]]\nat = 0.0\ngoal = [5.0, 2.0]\nduration = [30.0, 20.0]\n')
    assert fixed.estimator.force_noise == 5000.0
    assert fixed.nominal.l1 == 10.0 and fixed.plant.l1 == c.params.l1
    assert list(fixed.moves[0].goal) == [5.0, 2.0]


def test_lab_preset_in_a_file_is_table1():
    sc = scenario_from_toml('[plant]\npreset = "lab"\n')
    assert sc.plant == CraneParams() and sc.nominal == CraneParams()
    assert sc.gains == DEFAULT_GAINS
    assert list(sc.moves[0].duration) == [30.0, 20.0]


def test_an_unknown_plant_preset_is_refused_with_the_known_ones():
    with pytest.raises(ScenarioFileError) as e:
        scenario_from_toml('[plant]\npreset = "gantry_41t"\n')
    assert e.value.key == "plant.preset"
    for name in antisway.crane_preset_names():
        assert repr(name) in e.value.reason
    with pytest.raises(antisway.ConfigError, match="overhead_10t"):
        antisway.crane_preset("crane")


def test_antisway_design_prints_each_rule_and_writes_gains_run_accepts(tmp_path, capsys):
    out = tmp_path / "gains.toml"
    assert cli_main(["design", "overhead_10t", "--out", str(out)]) == 0
    text = capsys.readouterr().out
    assert "rho = w / w_lab = 0.351844" in text and "[tde_lqr]" in text and "0.7 kg times mu = 288" in text
    sc = apply_gains_file(crane_scenario("overhead_10t").replace(gains={"tde_lqr": {"R": 2.0}}), out)
    assert sc.gains["tde_lqr"] == crane_scenario("overhead_10t").gains["tde_lqr"]
    assert cli_main(["design", "no_such_crane"]) == 2


def test_antisway_design_checks_its_out_path_before_the_work(tmp_path, capsys):
    capsys.readouterr()
    assert cli_main(["design", "overhead_10t", "--out", str(tmp_path)]) == 2
    got = capsys.readouterr()
    assert got.out == "" and "is a folder" in got.err
    assert cli_main(["design", "overhead_10t", "--out", str(tmp_path / "missing" / "g.toml")]) == 2
    assert "does not exist" in capsys.readouterr().err


def _standard(plant: CraneParams, goal, v, a, j, duration) -> Scenario:
    return Scenario(name="unnamed", plant=plant, nominal=plant, reference_start=np.zeros(2),
                    moves=(Move(at=0.0, goal=list(goal), duration=[math.nan, math.nan]),),
                    disturbance=Disturbance.none(), duration=duration,
                    reference_limits=ReferenceLimits(max_velocity=[v, v], max_acceleration=[a, a], max_jerk=[j, j]))


def _residual(sc: Scenario, controller: str):
    r = antisway.simulate(sc, controller)
    assert r.success, (controller, r.message)
    t, q = np.asarray(r.time), np.asarray(r.q)
    last = t >= t[-1] - 5.0
    _, _, load = crane_points(q, sc.plant.l1, sc.plant.l2)
    err = np.hypot(load[last, 0] - sc.goal[0], load[last, 1] - sc.goal[1])
    return float(np.max(np.abs(q[last, 4:6]))), float(np.max(err))


def _unnamed(**changes) -> CraneParams:
    p = CraneParams(M1=2000.0, M2=8000.0, m1=200.0, m2=5000.0, l1=8.0, l2=1.0).replace(**changes)
    return antisway._core.with_scaled_losses(p, 0.01, 0.01)


# Cranes no preset names: the overhead crane with a 20 m cable, with a 500 kg payload, and a
# light 2 t hoist crane; each on a move at 1 m/s, 0.3 m/s^2 (0.5 m/s, 0.2 m/s^2 for the light one).
UNNAMED = {
    "l1_20m": (_unnamed(l1=20.0), (10.0, 5.0), 1.0, 0.3, 0.5, 90.0),
    "m2_500kg": (_unnamed(m2=500.0), (10.0, 5.0), 1.0, 0.3, 0.5, 60.0),
    "hoist_2t": (_unnamed(M1=300.0, M2=1500.0, m1=40.0, m2=2000.0, l1=4.0, l2=0.5), (6.0, 3.0), 0.5, 0.2, 0.4, 50.0),
}


@pytest.mark.parametrize("crane", sorted(UNNAMED))
@pytest.mark.parametrize("controller", ["tde_lqr", "zvd_pd"])
def test_designed_gains_bring_the_payload_to_rest_on_cranes_no_preset_names(crane, controller):
    sc = _standard(*UNNAMED[crane])
    assert sc.given_gains == {}
    swing, err = _residual(sc, controller)
    assert swing < 1e-3 and err < 0.01, (swing, err)


@pytest.mark.parametrize("crane", ["overhead_10t", "gantry_40t"])
@pytest.mark.parametrize("controller", ["tde_lqr", "zvd_pd"])
def test_designed_gains_meet_the_targets_on_the_presets_with_the_ideal_chain(crane, controller):
    # measured (benchmarks/crane_targets.py): TDE-LQR 2.4e-9 / 1.7e-6 rad, zvd_pd 1.5e-4 / 4.6e-5 rad
    swing, err = _residual(crane_scenario(crane), controller)
    assert swing < 1e-3 and err < 0.01, (swing, err)


def test_asmc_tde_completes_on_both_presets_with_designed_gains():
    for crane in ("overhead_10t", "gantry_40t"):
        assert antisway.simulate(crane_scenario(crane), "asmc_tde").success


def test_a_drive_preset_in_a_file_is_sized_for_the_plant():
    sc = scenario_from_toml('[plant]\npreset = "overhead_10t"\n[actuator]\npreset = "industrial"\n')
    assert list(sc.actuator.rate_limit) == pytest.approx([2000.0 * 7200 / 25, 2000.0 * 13200 / 45])
    lab = scenario_from_toml('[actuator]\npreset = "industrial"\n')
    assert lab.actuator == antisway.actuator_preset("industrial")
    chain = antisway.sensing_chain("industrial", crane=sc.plant)
    assert chain["actuator"] == sc.actuator
    assert chain["estimator"].force_noise == pytest.approx(designed_noise(sc.plant)["force_noise"])


def test_the_designed_limit_is_the_cpp_drive_model_of_the_scenarios_actuator():
    # an unnamed drive: the tables carry exactly the C++ design's limits, which are the drive's
    a = antisway.ActuatorConfig(max_force=[3000.0, 8000.0], rate_limit=[9000.0, 21000.0], lag=[0.015, 0.025])
    nominal = crane_scenario("overhead_10t").nominal
    d = antisway.design_controllers(nominal, 0.002, actuator=a)
    gains = designed_gains(nominal, 0.002, a)
    for fam, table in gains.items():
        limit = getattr(d, fam).limit
        assert table["limit"] == {"max_force": list(limit.max_force), "rate_limit": list(limit.rate_limit),
                                  "lag": list(limit.lag)}
        assert table["limit"] == {"max_force": [3000.0, 8000.0], "rate_limit": [9000.0, 21000.0],
                                  "lag": [0.015, 0.025]}
    # an ideal drive leaves no limit table
    assert all("limit" not in t for t in designed_gains(nominal, 0.002, antisway.ActuatorConfig()).values())


def _industrial(crane: str, drive: str = "industrial") -> Scenario:
    sc = crane_scenario(crane)
    return sc.replace(**antisway.sensing_chain("industrial", drive, crane=sc.plant))


def _settle_time(sc: Scenario, r) -> float:
    t, q = np.asarray(r.time), np.asarray(r.q)
    _, _, load = crane_points(q, sc.plant.l1, sc.plant.l2)
    dist = np.hypot(load[:, 0] - sc.goal[0], load[:, 1] - sc.goal[1])
    outside = np.nonzero((dist > 0.05) & (t >= sc.arrival_time))[0]
    return 0.0 if outside.size == 0 else float(t[outside[-1] + 1] - sc.arrival_time)


# Measured with benchmarks/crane_targets.py --chains industrial (docs/cranes.md): TDE-LQR
# 2.6e-4 / 2.1e-4 rad, 3.7 / 1.9 mm, settled 3.8 / 0 s after arrival (its drive modelled); zvd_pd 1.8e-4 / 5.3e-5 rad.
@pytest.mark.parametrize("crane", ["overhead_10t", "gantry_40t"])
def test_the_targets_on_the_industrial_chain_with_designed_gains(crane):
    sc = _industrial(crane)
    for controller in antisway.DEFAULT_CONTROLLERS:
        r = antisway.simulate(sc, controller)
        assert r.success and r.faulty_samples == 0, (controller, r.message, r.faulty_samples)
    swing, err = _residual(sc, "tde_lqr")
    assert swing < 1e-3 and err < 0.01, (swing, err)
    assert _settle_time(sc, antisway.simulate(sc, "tde_lqr")) <= 5.0
    swing, _ = _residual(sc, "zvd_pd")
    assert swing < 2e-3


def test_tde_lqr_meets_its_targets_on_the_speed_drive_of_the_industrial_crane():
    sc = _industrial("overhead_10t", "industrial_speed")
    swing, err = _residual(sc, "tde_lqr")
    assert swing < 1e-3 and err < 0.01, (swing, err)


def test_the_documented_industrial_scenario_file_is_the_measured_chain():
    from pathlib import Path
    path = Path(__file__).resolve().parents[2] / "docs" / "scenarios" / "overhead_10t_industrial.toml"
    sc = antisway.load_scenario(path)
    measured = _industrial("overhead_10t")
    for k in ("plant", "nominal", "sensors", "actuator", "estimator", "reference_limits", "gains", "duration"):
        assert getattr(sc, k) == getattr(measured, k), k
    assert list(sc.moves[0].goal) == [10.0, 5.0]


def _similar_crane_scenario(lam: float, kap: float) -> Scenario:
    """The Table 1 experiment (no disturbance) on the lab crane's dynamically similar image:
    lengths x lam, masses x kap, time x sqrt(lam) at the same g (every loss scaled to match)."""
    p, tau = CraneParams(), math.sqrt(lam)
    damp = kap * lam ** 1.5
    img = p.replace(M1=p.M1 * kap, M2=p.M2 * kap, m1=p.m1 * kap, m2=p.m2 * kap, l1=p.l1 * lam, l2=p.l2 * lam,
                    f_rx=p.f_rx * kap, f_ry=p.f_ry * kap, eps_x=p.eps_x * tau, eps_y=p.eps_y * tau,
                    k_rx=p.k_rx * kap / lam, k_ry=p.k_ry * kap / lam,
                    d_1=p.d_1 * damp, d_2=p.d_2 * damp, d_3=p.d_3 * damp, d_4=p.d_4 * damp)
    return Scenario(name="similar", plant=img, nominal=img, initial={"q": [0, 0, 0.052, 0.052, 0.052, 0.052]},
                    reference_start=np.zeros(2),
                    moves=(Move(at=0.0, goal=[3 * lam, 3 * lam], duration=[30 * tau, 20 * tau]),),
                    disturbance=Disturbance.none(), duration=50 * tau)


def _dimensionless(sc: Scenario, controller: str, lam: float):
    """Largest payload swing over t' = 10-20 s and over the last 5 s, and the residual trolley
    error over the length scale, t' = t / sqrt(lam)."""
    r = antisway.simulate(sc, controller)
    assert r.success
    t, q = np.asarray(r.time) / math.sqrt(lam), np.asarray(r.q)
    mid, last = (t >= 10) & (t <= 20), t >= t[-1] - 5
    return (float(np.max(np.abs(q[mid, 4]))), float(np.max(np.abs(q[last, 4]))),
            float(np.max(np.abs(q[last, 0] - 3 * lam))) / lam)


@pytest.mark.parametrize("controller,rel", [("tde_lqr", 1e-3), ("zvd_pd", 0.02), ("asmc_tde", 0.01)])
def test_the_design_gives_the_same_closed_loop_on_a_dynamically_similar_crane(controller, rel):
    # A crane 16 times longer and 2,000 times heavier than the lab's, designed by the rules: the
    # closed loop in its own units is the lab's (measured: TDE-LQR's swing mid-move 1.52218e-3 and
    # 1.52239e-3 rad; zvd_pd's residual 5.31e-4 and 5.25e-4 rad; ASMC-TDE's 2.661e-2, 2.667e-2 rad).
    lab = _dimensionless(_similar_crane_scenario(1.0, 1.0), controller, 1.0)
    big = _dimensionless(_similar_crane_scenario(16.0, 2000.0), controller, 16.0)
    assert big[0] == pytest.approx(lab[0], rel=rel)
    if controller != "tde_lqr":  # TDE-LQR's residual is at the 1e-11 rad of rounding on both
        assert big[1] == pytest.approx(lab[1], rel=rel)
        assert big[2] == pytest.approx(lab[2], rel=rel, abs=1e-6)


def _exact_state_on_the_industrial_drive(name: str) -> Scenario:
    sc = antisway.get_scenario(name)
    return sc.replace(sensors=antisway.SensorConfig(), actuator=antisway.actuator_preset("industrial"))


@pytest.mark.parametrize("name", ["scenario1", "scenario2"])
def test_asmc_tde_with_the_exact_state_completes_on_the_industrial_drive(name):
    """Table 1's ASMC-TDE with the exact state on the 20 ms / 2,000 N/s drive: the design makes its
    TDE loop at least as fast as the surface's loop on the drive (it diverged on y at 3.7 / 3.0 s
    when the TDE loop, 7.8 rad/s, was slower than the surface's, 12.5 1/s)."""
    sc = _exact_state_on_the_industrial_drive(name)
    assert sc.controller_config("asmc_tde").M_const[1] > 0.7
    ideal = antisway.simulate(antisway.get_scenario(name), "asmc_tde").metrics().residual_payload_swing_rad
    r = antisway.simulate(sc, "asmc_tde")
    assert r.completed, r.message
    assert r.metrics().residual_payload_swing_rad <= 1.3 * ideal


@pytest.mark.parametrize("seed", [106, 119])
def test_asmc_tde_with_the_exact_state_completes_on_the_industrial_drive_on_seeds_nobody_named(seed):
    """Scenario 2's disturbance drawn from seeds other than its own: with the TDE loop only as fast
    as the surface loop (g = k, damping 0.38 behind the 20 ms lag) ASMC-TDE diverged on 4 of seeds
    100-129 (106, 113, 115, 119 at 3.16-4.33 s); with g = 2 k (damping 0.5) every one completes
    (benchmarks/scenario_seeds.py --chain exact)."""
    sc = _exact_state_on_the_industrial_drive("scenario2").replace(seed=seed)
    ideal = antisway.simulate(antisway.get_scenario("scenario2").replace(seed=seed), "asmc_tde")
    r = antisway.simulate(sc, "asmc_tde")
    assert r.completed, r.message
    assert r.metrics().residual_payload_swing_rad <= 1.3 * ideal.metrics().residual_payload_swing_rad


@pytest.mark.parametrize("lag, rate", [(0.0, 1000.0), (0.02, 1000.0), (0.04, 4000.0), (0.06, math.inf)])
@pytest.mark.parametrize("name", ["scenario1", "scenario2"])
def test_asmc_tde_with_the_exact_state_completes_on_drives_nobody_named(name, lag, rate):
    """ASMC-TDE's surface loop held to what the drive lets it run (min(1 / (4 lag), R / (m
    Lambda))): it diverged on each of these drives within 1.4-3.4 s (benchmarks/tde_rate_limit.py
    --sweep, docs/controllers.md "Drives nobody named")."""
    drive = antisway.ActuatorConfig(lag=[lag, lag], rate_limit=[rate, rate])
    sc = antisway.get_scenario(name).replace(sensors=antisway.SensorConfig(), actuator=drive)
    r = antisway.simulate(sc, "asmc_tde")
    assert r.completed, r.message


def test_scenario1_asmc_tde_on_the_industrial_chain_completes_on_a_seed_nobody_named():
    """Seed 120 draws the industrial sensors' noise (Scenario 1 has no disturbance): with the TDE
    loop only as fast as the surface ASMC-TDE diverged on it at 2.51 s (Scenario 2's seed 120 at
    3.47 s); with it twice as fast it completes within 1.3x (1.107x on average over seeds 100-129,
    benchmarks/scenario_seeds.py)."""
    sc = antisway.get_scenario("scenario1")
    ideal = antisway.simulate(sc, "asmc_tde").metrics().residual_payload_swing_rad
    r = antisway.simulate(sc.replace(seed=120, **antisway.sensing_chain("industrial")), "asmc_tde")
    assert r.completed, r.message
    assert r.metrics().residual_payload_swing_rad <= 1.3 * ideal


def test_scenario2_asmc_tde_on_the_industrial_chain_is_within_1_3_x_its_ideal_chain():
    """Issue 27's target on Scenario 2's own seed (1.224x measured with the TDE loop twice the
    surface's, 1.252x with it as fast, 1.304x before the TDE loop was designed from the drive; over
    seeds 100-129 the ratio is a random draw of mean 1.15, max 1.40: benchmarks/scenario_seeds.py)."""
    sc = antisway.get_scenario("scenario2")
    ideal = antisway.simulate(sc, "asmc_tde").metrics().residual_payload_swing_rad
    r = antisway.simulate(sc.replace(**antisway.sensing_chain("industrial")), "asmc_tde")
    assert r.completed, r.message
    assert r.metrics().residual_payload_swing_rad <= 1.3 * ideal


def _scenario_file(folder, name: str = "mine.toml"):
    path = folder / name
    path.write_text('name = "mine"\nbase = "scenario1"\nduration = 5.0\n')
    return path


@pytest.mark.parametrize("how", ["same", "dotted", "hard_link"])
def test_design_refuses_an_out_that_is_its_scenario_file_and_keeps_the_file(tmp_path, monkeypatch, capsys, how):
    import os

    monkeypatch.chdir(tmp_path)
    scenario = _scenario_file(tmp_path)
    before = scenario.read_bytes()
    out = {"same": "mine.toml", "dotted": "./mine.toml", "hard_link": "other.toml"}[how]
    if how == "hard_link":
        os.link(scenario, tmp_path / "other.toml")
    assert cli_main(["design", "mine.toml", "--out", out]) == 2
    err = capsys.readouterr().err
    assert err.startswith(f"antisway design: --out {out}: is the input mine.toml") and err.count("\n") == 1
    assert scenario.read_bytes() == before


def test_design_keeps_a_scenario_path_with_line_breaks_in_the_header_comment(tmp_path):
    from antisway.io import parse_toml

    folder = tmp_path / "a\n[plant]\nm1 = 1"
    folder.mkdir()
    out = tmp_path / "gains.toml"
    assert cli_main(["design", str(_scenario_file(folder)), "--out", str(out)]) == 0
    doc = parse_toml(out.read_text())
    assert doc["plant"]["m1"] != 1 and set(doc) == {"T", "plant", "nominal", "gains"}
