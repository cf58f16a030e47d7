"""The operator's commands through the Python package: ``[[operator.commands]]`` in a scenario
file reaches the simulator (read through the C++ tree), a jog and a stop run, the summary says
which stop came when, the stop metrics measure it, and a bad command is refused naming its key.
The simulator itself is tested in C++ (tests/cpp/test_operator_commands.cpp)."""

from __future__ import annotations

import math

import numpy as np
import pytest

import antisway
from antisway import metrics
from antisway._stop_metrics import stop_metrics
from antisway.scenario_file import ScenarioFileError, scenario_from_toml

JOG_AND_STOP = """
base = "scenario1"
duration = 19.0
[initial]
q = [0, 0, 0, 0, 0, 0]
[reference.limits]
max_velocity = [0.3, 0.3]
max_acceleration = [0.3, 0.3]
max_jerk = [0.6, 0.6]
[[reference.moves]]
at = 0.0
goal = [0.0, 0.0]
[[operator.commands]]
at = 1.0
velocity = [0.3, -0.2]
[[operator.commands]]
at = 8.0
stop = true
"""


@pytest.fixture(scope="module")
def stopped():
    return antisway.simulate(scenario_from_toml(JOG_AND_STOP), "tde_lqr")


def test_the_commands_of_a_file_reach_the_simulation_config():
    sc = scenario_from_toml(JOG_AND_STOP)
    cmds = sc.simulation.operator.commands
    assert [c.at for c in cmds] == [1.0, 8.0]
    assert list(cmds[0].velocity) == [0.3, -0.2]
    assert cmds[1].stop and not cmds[0].stop
    assert sc.simulation.operator.reaction == "auto"


def test_a_jog_then_a_stop_runs_and_the_summary_names_the_stop(stopped):
    assert stopped.success, stopped.message
    s = stopped.summary
    assert s.operator_commands_applied == 2
    assert s.stop_kind == "operator stop"
    assert s.stop_at == pytest.approx(8.0)
    # the jog's speed, reached once the ramp and the shaper of the swing modes are through (the
    # tracking law's jog is shaped: docs/operator.md)
    k = int(round(7.0 / stopped.scenario.T))
    assert stopped.reference_velocity[k, 0] == pytest.approx(0.3)


def test_the_stop_metrics_measure_the_trolley_against_the_reference(stopped):
    m = stop_metrics(stopped.time, stopped.q, stopped.qd, stopped.reference, stopped.summary.stop_at)
    # the reference's controlled stop from 0.3 m/s at 0.3 m/s^2, 0.6 m/s^3: 0.3 (1 + 0.5) / 2 m
    assert m.reference_stop_distance_m[0] == pytest.approx(0.225, abs=1e-9)
    # the trolley's travel from where it was at the stop: the reference's and the lag it had then
    k0 = int(round(8.0 / stopped.scenario.T))
    lag = stopped.reference[k0, 0] - stopped.q[k0, 0]
    assert m.stop_distance_m[0] == pytest.approx(np.max(np.abs(stopped.q[k0:, 0] - stopped.q[k0, 0])))
    assert m.stop_distance_m[0] >= m.reference_stop_distance_m[0] + lag - 1e-3
    assert stopped.q[-1, 0] == pytest.approx(stopped.reference[-1, 0], abs=0.01)  # at the reference's rest
    assert 1.5 < m.stop_time_s < 5.0
    k_rest = int(round((8.0 + m.stop_time_s) / stopped.scenario.T))
    assert m.rest_distance_m[0] == pytest.approx(abs(stopped.q[k_rest, 0] - stopped.q[k0, 0]))
    assert m.swing_after_stop_rad < 0.05
    assert metrics.stop_metrics is stop_metrics  # the public name
    none = stop_metrics(stopped.time, stopped.q, stopped.qd, stopped.reference, math.nan)
    assert math.isnan(none.stop_time_s) and np.isnan(none.stop_distance_m).all()


def test_a_bad_command_is_refused_naming_its_key():
    with pytest.raises(ScenarioFileError, match=r"operator\.commands\[0\]\.micro_speed"):
        scenario_from_toml(JOG_AND_STOP.replace("velocity = [0.3, -0.2]", "velocity = [0.3, -0.2]\nmicro_speed = 2.0"))
    with pytest.raises(ScenarioFileError, match=r"operator\.commands\[0\]\.mode"):
        scenario_from_toml(JOG_AND_STOP.replace("velocity = [0.3, -0.2]", "velocity = [0.3, -0.2]\nmode = 'automatic'"))
    with pytest.raises(ScenarioFileError, match=r"operator\.reaction"):
        scenario_from_toml(JOG_AND_STOP + "[operator]\nreaction = 'coast'\n")


def test_tde_lqr_follows_the_swing_of_the_shaped_jog_on_an_industrial_crane():
    # The jog on overhead_10t (industrial sensors and drive, Kalman, the gains designed
    # from the crane): regulating the swing to zero, TDE-LQR left the shaped jog by up to 0.20 m
    # and swung the payload 0.0219 rad between 12 and 20 s; following the swing the shaped motion
    # imposes, it stays on the path and within the 0.02 rad target.
    sc = antisway.presets.crane_scenario("overhead_10t")
    sc = sc.replace(**antisway.sensing_chain("industrial", crane=sc.plant))
    jog = [dict(at=4.0, velocity=[1.0, 0.5]), dict(at=12.0, velocity=[0.0, 0.0]),
           dict(at=20.0, velocity=[-0.5, 0.0]), dict(at=26.0, velocity=[0.0, 0.0])]
    sc = sc.replace(operator=antisway._core.OperatorConfig.from_dict({"commands": jog}), moves=(), duration=42.0,
                    reference_start=np.zeros(2), initial=antisway._core.State(q=np.zeros(6)))
    r = antisway.simulate(sc, "tde_lqr")
    assert r.success, r.message
    t = r.time
    between = (t >= 12.0) & (t <= 20.0)
    assert np.max(np.abs(r.q[between, 4:6])) <= 0.02
    assert np.max(np.abs(r.q[t >= 40.0, 4:6])) <= 1e-3
    assert np.max(np.abs(r.q[t >= 4.0, :2] - r.reference[t >= 4.0])) <= 0.05
