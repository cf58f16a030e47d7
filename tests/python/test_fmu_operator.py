"""The controller FMU's operator inputs: the mode input switches manual (the velocity and
hoist_velocity jogs) and automatic positioning (goal, rope_goal), each switch re-planning from
the current motion exactly as OnlineReference and HoistReference do; a bad mode is a warning."""

from __future__ import annotations

import numpy as np
import pytest

fmpy = pytest.importorskip("fmpy")

import antisway  # noqa: E402
from antisway.hoist import HoistLimits, HoistParams, HoistReference  # noqa: E402
from test_fmu import T, _Fmu  # noqa: E402

LIMITS = dict(max_velocity=[0.5, 0.5], max_acceleration=[0.3, 0.3], max_jerk=[1.0, 1.0])
DURATION = (30.0, 20.0)  # the FMU's default move durations


def _controller(tmp_path, hoist: bool = False, shape_jogs: bool = True, kind: int = 0) -> _Fmu:
    ctl = _Fmu("controller", tmp_path, name="op")
    ctl.slave.setupExperiment(startTime=0.0)
    ctl.slave.enterInitializationMode()
    for name, value in LIMITS.items():
        ctl.set(f"reference_limits.{name}", value)
    ctl.slave.setBoolean([ctl.vr["shape_jogs"]], [shape_jogs])
    ctl.slave.setInteger([ctl.vr["controller"]], [kind])
    if hoist:
        ctl.slave.setBoolean([ctl.vr["hoist.enabled"]], [True])
        ctl.set("hoist_limits.max_hoist_velocity", 0.1)
        ctl.set("hoist_limits.max_hoist_acceleration", 0.1)
    ctl.slave.exitInitializationMode()
    return ctl


def _mode(ctl: _Fmu, mode: int) -> None:
    ctl.slave.setInteger([ctl.vr["mode"]], [mode])


def test_manual_and_automatic_switches_are_the_online_references(tmp_path):
    """Automatic move, manual jog from the middle of it, a new jog speed, back to automatic; the
    raw ramp (shape_jogs false, as for a law downstream that shapes its own reference)."""
    ctl = _controller(tmp_path, shape_jogs=False)
    ref = antisway.OnlineReference(antisway.ReferenceLimits(**LIMITS))
    ref.reset([0.0, 0.0], 0.0)
    goal = np.array([1.0, 0.5])
    worst = 0.0
    for k in range(4000):
        t = k * T
        if k == 0:
            ref.set_goal(goal, t, list(DURATION))
        elif k == 1000:  # operator takes over in the middle of the move
            _mode(ctl, 1)
            ctl.set("velocity", [0.2, -0.1])
            ref.set_velocity([0.2, -0.1], t)
        elif k == 2000:
            ctl.set("velocity", [-0.1, 0.0])
            ref.set_velocity([-0.1, 0.0], t)
        elif k == 3000:  # gives back: the goal again, from the jog's motion
            _mode(ctl, 0)
            ref.set_goal(goal, t, list(DURATION))
        ctl.set("goal", goal)
        ctl.slave.doStep(currentCommunicationPoint=t, communicationStepSize=T)
        worst = max(worst, float(np.max(np.abs(ctl.get("reference", 2) - np.asarray(ref.sample(t).pos)))))
    ctl.close()
    assert worst == 0.0


def test_the_hoist_jogs_in_manual_mode_and_stops_when_given_back(tmp_path):
    ctl = _controller(tmp_path, hoist=True)
    rope = HoistReference(HoistParams(), HoistLimits(max_hoist_velocity=0.1, max_hoist_acceleration=0.1))
    rope.reset(1.0, 0.0)
    lengths, expected = [], []
    for k in range(3000):
        t = k * T
        if k == 500:
            _mode(ctl, 1)
            ctl.set("hoist_velocity", 0.05)  # lowers
            rope.set_velocity(0.05, t)
        elif k == 2000:  # automatic without a rope goal: the rope comes to rest
            _mode(ctl, 0)
            rope.set_velocity(0.0, t)
        ctl.set("rope_length", 1.0)
        ctl.slave.doStep(currentCommunicationPoint=t, communicationStepSize=T)
        lengths.append(float(ctl.slave.getReal([ctl.vr["rope_length_reference"]])[0]))
        expected.append(rope.sample(t).length)
    ctl.close()
    assert lengths == expected
    assert lengths[-1] > 1.05  # it lowered, then held
    assert lengths[-1] == lengths[-2]


def test_a_mode_other_than_0_or_1_is_a_warning_and_the_mode_stays(tmp_path):
    ctl = _controller(tmp_path)
    _mode(ctl, 2)
    ctl.set("velocity", [0.3, 0.0])
    ctl.slave.doStep(currentCommunicationPoint=0.0, communicationStepSize=T)
    assert any("mode 2 is neither 0 (automatic) nor 1 (manual); the mode stays" in m for m in ctl.messages), \
        ctl.messages
    ctl.slave.doStep(currentCommunicationPoint=T, communicationStepSize=T)
    assert list(ctl.get("reference", 2)) == [0.0, 0.0]  # still automatic: the velocity is not read
    ctl.close()


def test_a_jog_without_limits_is_refused_with_a_warning(tmp_path):
    ctl = _Fmu("controller", tmp_path, name="nolimits")
    ctl.start()
    _mode(ctl, 1)
    ctl.set("velocity", [0.3, 0.0])
    ctl.slave.doStep(currentCommunicationPoint=0.0, communicationStepSize=T)
    assert any("velocity [0.3, 0]: refused: needs finite limits" in m for m in ctl.messages), ctl.messages
    ctl.close()


def test_micro_speed_and_inching_are_the_simulators_operator_commands(tmp_path):
    """The same commands as a scenario's [[operator.commands]]: a jog at half micro-speed, the
    joystick released, an inching; the FMU's reference equals the simulator's, sample by sample.
    The simulator's is the jog ramp for a law that shapes its own reference (ZVD-PD): the FMU with
    shape_jogs false (a tracking law's shaped jog: the next test)."""
    ctl = _controller(tmp_path, shape_jogs=False)
    cmd = antisway._core.OperatorCommand
    commands = [cmd(at=500 * T, velocity=[0.4, -0.2], micro_speed=0.5), cmd(at=2000 * T, velocity=[0.0, 0.0]),
                cmd(at=3000 * T, inching=[0.1, 0.05])]
    sc = antisway.crane_scenario("lab").replace(
        moves=[], duration=4500 * T, reference_limits=antisway.ReferenceLimits(**LIMITS),
        operator=antisway._core.OperatorConfig(commands=commands))
    sim = antisway.simulate(sc, "zvd_pd")
    fmu_ref = []
    for k in range(4500):
        if k == 500:
            _mode(ctl, 1)
            ctl.set("micro_speed", 0.5)
            ctl.set("velocity", [0.4, -0.2])
        elif k == 2000:
            ctl.set("velocity", [0.0, 0.0])
        elif k == 3000:
            ctl.set("inching", [0.1, 0.05])
        ctl.set("goal", [0.0, 0.0])
        ctl.slave.doStep(currentCommunicationPoint=k * T, communicationStepSize=T)
        fmu_ref.append(ctl.get("reference", 2))
    ctl.close()
    fmu_ref = np.asarray(fmu_ref)
    assert np.max(np.abs(fmu_ref - sim.reference[:4500])) == 0.0
    assert np.max(np.abs(np.diff(fmu_ref[:2000, 0]))) == pytest.approx(0.2 * T)  # 0.4 m/s at half scale
    rest = fmu_ref[2999]
    assert fmu_ref[-1] == pytest.approx(rest + [0.1, 0.05], abs=1e-12)  # the inching's distance


def test_a_micro_speed_outside_0_1_is_a_warning_and_the_scale_stays(tmp_path):
    ctl = _controller(tmp_path)
    _mode(ctl, 1)
    ctl.set("micro_speed", 1.5)
    ctl.set("velocity", [0.3, 0.0])
    ctl.slave.doStep(currentCommunicationPoint=0.0, communicationStepSize=T)
    assert any("micro_speed 1.5 is outside (0, 1]; the scale stays 1" in m for m in ctl.messages), ctl.messages
    ctl.close()


def test_a_tracking_laws_jog_and_stop_are_the_simulators(tmp_path):
    """TDE-LQR: the jog shaped on the swing modes, a release, an inching, a second jog and the
    operator stop with its move back; the FMU's reference equals simulate()'s, sample by sample."""
    ctl = _controller(tmp_path, kind=3)
    cmd = antisway._core.OperatorCommand
    commands = [cmd(at=500 * T, velocity=[0.4, -0.2], micro_speed=0.5), cmd(at=2000 * T, velocity=[0.0, 0.0]),
                cmd(at=3000 * T, inching=[0.1, 0.05]), cmd(at=3500 * T, velocity=[0.5, 0.3]),
                cmd(at=5000 * T, stop=True)]
    n = 9000
    sc = antisway.crane_scenario("lab").replace(
        moves=[], duration=n * T, reference_limits=antisway.ReferenceLimits(**LIMITS),
        operator=antisway._core.OperatorConfig(commands=commands))
    sim = antisway.simulate(sc, "tde_lqr")
    ramp = antisway.simulate(sc, "zvd_pd").reference[:n]  # the same commands unshaped
    fmu_ref = []
    for k in range(n):
        if k == 500:
            _mode(ctl, 1)
            ctl.set("micro_speed", 0.5)
            ctl.set("velocity", [0.4, -0.2])
        elif k == 2000:
            ctl.set("velocity", [0.0, 0.0])
        elif k == 3000:
            ctl.set("inching", [0.1, 0.05])
        elif k == 3500:
            ctl.set("velocity", [0.5, 0.3])
        elif k == 5000:
            ctl.slave.setBoolean([ctl.vr["stop"]], [True])
        ctl.set("goal", [0.0, 0.0])
        ctl.slave.doStep(currentCommunicationPoint=k * T, communicationStepSize=T)
        fmu_ref.append(ctl.get("reference", 2))
    ctl.close()
    fmu_ref = np.asarray(fmu_ref)
    assert np.max(np.abs(fmu_ref - sim.reference[:n])) == 0.0
    assert np.max(np.abs(fmu_ref - ramp)) > 0.01  # shaped: not the ramp
    after = fmu_ref[5000:, 0]
    assert after.max() - after[-1] > 1e-3  # the move back behind the braking's rest point
