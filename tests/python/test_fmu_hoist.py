"""Both FMUs with the hoist: a co-simulation of controller FMU + crane FMU that lowers the rope
during Scenario 1's move is the native hoisting run bit for bit, and a rope goal, a start length
or a rope outside the hoist's range is refused with a message naming it."""

from __future__ import annotations

import math

import numpy as np
import pytest

fmpy = pytest.importorskip("fmpy")
from fmpy.fmi1 import FMICallException  # noqa: E402

import antisway  # noqa: E402
from antisway import Move  # noqa: E402
from antisway.controllers import make_controller  # noqa: E402
from antisway.hoist import simulate  # noqa: E402
from test_fmu import T, _Fmu  # noqa: E402


def _lowering(duration: float):
    """Scenario 1 with plant and nominal at 0.6 m and its move lowering the rope to 1.4 m."""
    sc = antisway.scenario1()
    return sc.replace(plant=sc.plant.replace(l1=0.6), nominal=sc.nominal.replace(l1=0.6),
                      moves=[Move(at=m.at, goal=m.goal, duration=m.duration, rope_length=1.4) for m in sc.moves],
                      reference_limits=sc.reference_limits.replace(max_hoist_velocity=0.08,
                                                                   max_hoist_acceleration=0.1),
                      duration=duration)


def _set_bool(fmu: _Fmu, name: str, value: bool) -> None:
    fmu.slave.setBoolean([fmu.vr[name]], [value])


def _start_crane(crane: _Fmu, sc) -> None:
    d = sc.disturbance
    crane.slave.setupExperiment(startTime=0.0)
    crane.slave.enterInitializationMode()
    for name, value in dict(q0=sc.initial.q, qd0=sc.initial.qd, disturbance_amplitude=d.amplitude,
                            disturbance_omega=d.omega, disturbance_phase=d.phase).items():
        crane.set(name, value)
    crane.set("plant.l1", sc.plant.l1)
    _set_bool(crane, "hoist.enabled", True)
    crane.slave.exitInitializationMode()


def _set_real_parameters(fmu: _Fmu, prefix: str, config) -> None:
    """Every Real parameter "prefix.field[i]" of the FMU from the field of ``config``."""
    for v in fmu.md.modelVariables:
        if v.causality != "parameter" or v.type != "Real" or not v.name.startswith(prefix + "."):
            continue
        field, _, index = v.name[len(prefix) + 1:].partition("[")
        value = getattr(config, field)
        value = float(np.ravel(value)[int(index[:-1])]) if index else float(value)
        fmu.slave.setReal([v.valueReference], [value])


def _start_controller(ctl: _Fmu, sc) -> None:
    ctl.slave.setupExperiment(startTime=0.0)
    ctl.slave.enterInitializationMode()
    ctl.slave.setInteger([ctl.vr["controller"]], [3])
    cfg = make_controller("tde_lqr", sc).config  # the scenario's: its Q is scaled with the rope
    _set_real_parameters(ctl, "tde_lqr", cfg)
    _set_real_parameters(ctl, "nominal", cfg.nominal)
    _set_bool(ctl, "hoist.enabled", True)
    ctl.set("rope_start", sc.plant.l1)
    ctl.set("hoist_limits.max_hoist_velocity", sc.reference_limits.max_hoist_velocity)
    ctl.set("hoist_limits.max_hoist_acceleration", sc.reference_limits.max_hoist_acceleration)
    ctl.slave.exitInitializationMode()


def _scalar(fmu: _Fmu, name: str) -> float:
    return float(fmu.slave.getReal([fmu.vr[name]])[0])


def test_cosimulation_with_the_hoist_is_the_native_hoisting_run(tmp_path):
    sc = _lowering(4.0)
    native = simulate(sc, "tde_lqr")
    ctl, crane = _Fmu("controller", tmp_path, name="ch"), _Fmu("crane", tmp_path, name="ph")
    _start_crane(crane, sc)
    _start_controller(ctl, sc)
    n = native.samples
    q, rope, force, hoist_force = np.empty((n, 6)), np.empty(n), np.empty((n, 2)), np.empty(n)
    for k in range(n):
        q[k], rope[k] = crane.get("q", 6), _scalar(crane, "rope_length")
        ctl.set("q", q[k])
        ctl.set("qd", crane.get("qd", 6))
        ctl.set("goal", np.asarray(sc.moves[0].goal))
        ctl.set("rope_length", rope[k])
        ctl.set("rope_rate", _scalar(crane, "rope_rate"))
        ctl.set("rope_goal", 1.4)
        ctl.slave.doStep(currentCommunicationPoint=k * T, communicationStepSize=T)
        force[k], hoist_force[k] = ctl.get("force", 2), _scalar(ctl, "hoist_force")
        if k + 1 < n:
            crane.set("force", force[k])
            crane.set("hoist_force", hoist_force[k])
            crane.slave.doStep(currentCommunicationPoint=k * T, communicationStepSize=T)
    ctl.close()
    crane.close()
    assert rope[-1] > 0.6 + 0.01  # it lowered
    np.testing.assert_array_equal(q, native.q)
    np.testing.assert_array_equal(rope, native.rope_length)
    np.testing.assert_array_equal(force, native.force)
    np.testing.assert_array_equal(hoist_force, native.hoist_force)


def test_without_the_hoist_the_rope_outputs_are_the_fixed_rope(tmp_path):
    crane = _Fmu("crane", tmp_path)
    crane.start(**{"plant.l1": 0.7})
    crane.set("hoist_force", -1e4)  # not read without the hoist
    crane.slave.doStep(currentCommunicationPoint=0.0, communicationStepSize=T)
    assert (_scalar(crane, "rope_length"), _scalar(crane, "rope_rate")) == (0.7, 0.0)
    crane.close()


def test_a_start_length_outside_the_rope_range_is_refused(tmp_path):
    crane = _Fmu("crane", tmp_path)
    crane.slave.setupExperiment(startTime=0.0)
    crane.slave.enterInitializationMode()
    crane.set("plant.l1", 3.0)  # the default hoist reaches [0.2, 2] m
    _set_bool(crane, "hoist.enabled", True)
    with pytest.raises(FMICallException):
        crane.slave.exitInitializationMode()
    assert any("plant.l1 must be within the hoist's rope range [0.2, 2] m (got 3)" in m for m in crane.messages), \
        crane.messages
    ctl = _Fmu("controller", tmp_path)
    ctl.slave.setupExperiment(startTime=0.0)
    ctl.slave.enterInitializationMode()
    _set_bool(ctl, "hoist.enabled", True)
    ctl.set("rope_start", 2.5)
    with pytest.raises(FMICallException):
        ctl.slave.exitInitializationMode()
    assert any("rope_start must be within the hoist's rope range [0.2, 2] m (got 2.5)" in m for m in ctl.messages), \
        ctl.messages


def test_a_refused_rope_goal_is_a_warning_and_the_reference_holds(tmp_path):
    ctl = _Fmu("controller", tmp_path)
    ctl.slave.setupExperiment(startTime=0.0)
    ctl.slave.enterInitializationMode()
    _set_bool(ctl, "hoist.enabled", True)
    ctl.set("rope_start", 1.0)
    ctl.slave.setInteger([ctl.vr["controller"]], [3])
    ctl.slave.exitInitializationMode()
    ctl.set("rope_length", 1.0)
    ctl.set("rope_goal", 2.5)  # beyond the range's 2 m
    ctl.slave.doStep(currentCommunicationPoint=0.0, communicationStepSize=T)
    assert any("rope_goal 2.5: refused" in m for m in ctl.messages), ctl.messages
    assert _scalar(ctl, "rope_length_reference") == 1.0
    weight = (antisway.CraneParams().m1 + antisway.CraneParams().m2) * antisway.CraneParams().g
    assert _scalar(ctl, "hoist_force") == pytest.approx(-weight, rel=1e-12)  # holds the load
    ctl.close()


def test_a_rope_past_a_limit_switch_is_an_error(tmp_path):
    crane = _Fmu("crane", tmp_path)
    crane.slave.setupExperiment(startTime=0.0)
    crane.slave.enterInitializationMode()
    crane.set("plant.l1", 1.9)
    _set_bool(crane, "hoist.enabled", True)
    crane.slave.exitInitializationMode()
    crane.set("hoist_force", 0.0)  # nothing holds the load: it falls to the 2 m limit
    with pytest.raises(FMICallException):
        for k in range(1000):
            crane.slave.doStep(currentCommunicationPoint=k * T, communicationStepSize=T)
    assert any("left the hoist's rope range [0.2, 2] m" in m for m in crane.messages), crane.messages
    assert math.isfinite(_scalar(crane, "rope_length"))


@pytest.mark.parametrize("length, rate", [(1e300, 0.0), (-5.0, 0.0), (0.0, 0.0), (1.0, 1e300), (1.0, -1e300)])
def test_a_wild_rope_reading_of_the_controller_fmu_is_no_hoist_force(tmp_path, length, rate):
    """The rope_length input 1e300 m gave a hoist force of -1.8e303 N with status 0: a reading no
    rope has is a dropout (the last command held), a rate beyond 100 m/s counts as none."""
    from test_fmu_operator import _controller

    ctl = _controller(tmp_path, hoist=True)
    vr = [ctl.vr["hoist_force"]]
    for k in range(5):
        ctl.set("rope_length", 1.0)
        ctl.set("rope_rate", 0.0)
        ctl.slave.doStep(k * T, T)
    plausible = ctl.slave.getReal(vr)[0]
    for k in range(5, 10):
        ctl.set("rope_length", length)
        ctl.set("rope_rate", rate)
        ctl.slave.doStep(k * T, T)
        assert abs(ctl.slave.getReal(vr)[0] - plausible) < 1.0, k


def test_a_rope_dropout_of_the_controller_fmu_is_reported_and_counted(tmp_path):
    """A rope_length input no rope has held hoist_force without a word (status 0, nothing
    counted): hoist_status says which step's force is a held one, hoist_dropouts how many."""
    from test_fmu_operator import _controller

    ctl = _controller(tmp_path, hoist=True)
    status, count = ctl.vr["hoist_status"], ctl.vr["hoist_dropouts"]
    seen = []
    for k, length in enumerate([1.0, 1.0, float("nan"), 1e300, 1.0, -5.0, float("inf"), 1.0]):
        ctl.set("rope_length", length)
        ctl.set("rope_rate", 0.0)
        ctl.slave.doStep(k * T, T)
        seen.append((ctl.slave.getInteger([status])[0], ctl.slave.getInteger([count])[0]))
    assert seen == [(0, 0), (0, 0), (1, 1), (1, 2), (0, 2), (1, 3), (1, 4), (0, 4)]
    ctl.close()
    plain = _controller(tmp_path / "plain")  # without the hoist the rope inputs are not read
    plain.set("rope_length", float("nan"))
    plain.slave.doStep(0.0, T)
    assert (plain.slave.getInteger([plain.vr["hoist_status"]])[0],
            plain.slave.getInteger([plain.vr["hoist_dropouts"]])[0]) == (0, 0)
    plain.close()
