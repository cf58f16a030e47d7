"""The operator's pieces in Python: the sway filter and the braking distance (antisway.operator)."""

from __future__ import annotations

import math

import numpy as np
import pytest

import antisway
from antisway import operator


def test_config_errors_name_the_field():
    with pytest.raises(antisway.ConfigError, match="SwayFilterConfig.feedback_damping"):
        operator.SwayFilterConfig(feedback_damping=0.9)
    crane = antisway.crane_preset("overhead_10t").params
    with pytest.raises(antisway.ConfigError, match="max_rope_length"):
        operator.SwayFilter(operator.SwayFilterConfig(max_rope_length=5.0), crane)  # the crane's l1 is 8 m


def test_a_speed_step_arrives_one_shaper_duration_after_its_ramp():
    f = operator.sway_filter_for("overhead_10t")
    T = f.config.period
    reached = None
    for k in range(8000):
        out = f.update([1.0, 0.0], k * T, rope_length=8.0)
        assert out["status"] == operator.SwayFilterStatus.OK
        if reached is None and out["speed"][0] >= 1.0 - 1e-12:
            reached = k * T
    ramp = 1.0 / 0.3 + 0.3 / 0.5
    assert reached == pytest.approx(ramp + f.delay(8.0), abs=0.05)
    assert out["omega"][0] == pytest.approx(operator.pendulum_modes(8.0, 1.0, 200.0, 5000.0, 9.8)[0])


def test_closed_loop_without_angles_says_so_and_corrects_with_them():
    f = operator.sway_filter_for("overhead_10t", mode="closed_loop")
    assert f.update([0.0, 0.0], 0.0)["status"] == operator.SwayFilterStatus.NO_ANGLES
    out = f.update([0.0, 0.0], 0.002, angles=[0.01, 0.0, 0.01, 0.0])
    assert out["status"] == operator.SwayFilterStatus.OK
    assert out["correction"][0] > 0.0  # the payload ahead: the trolley follows it
    assert out["correction"][1] == 0.0


def test_pendulum_modes_match_the_eigenvalues():
    p = antisway.crane_preset("gantry_40t").params
    slow, fast = operator.pendulum_modes(p.l1, p.l2, p.m1, p.m2, p.g)
    assert math.isnan(operator.pendulum_modes(-1.0, 1.0, 1.0, 1.0, 9.8)[0])
    assert slow == pytest.approx(0.868, abs=1e-3)  # docs/cranes.md
    assert fast > slow


def test_braking_distance_at_the_limits():
    assert operator.braking_distance(1.0, 0.3, 0.5) == pytest.approx(0.5 * (1 / 0.3 + 0.3 / 0.5))
    assert operator.braking_distance(0.1, 0.3, 0.5) == pytest.approx(0.1 * np.sqrt(0.1 / 0.5))
    assert operator.braking_time(1.0, 0.3, 0.5) == pytest.approx(1 / 0.3 + 0.3 / 0.5)


# -- the controlled stop of a reference ---------------------------------------------------------

def _limits(v=1.0, a=0.3, j=0.5):
    return antisway.ReferenceLimits(max_velocity=[v, v], max_acceleration=[a, a], max_jerk=[j, j])


def test_a_controlled_stop_from_full_speed_takes_the_braking_distance():
    ref = antisway.OnlineReference(_limits())
    T = 0.002
    ref.set_velocity([1.0, 0.5], 0.0)
    t = 10.0  # at full speed
    start = ref.sample(t).pos
    predicted = operator.predict_stop(ref, t)
    assert operator.controlled_stop(ref, t) == antisway.ReferenceResult.OK
    for k in range(1, 5000):
        s = ref.sample(t + k * T)
    np.testing.assert_allclose(s.vel, [0.0, 0.0], atol=1e-12)
    travelled = s.pos - start
    assert travelled[0] == pytest.approx(operator.braking_distance(1.0, 0.3, 0.5), abs=1e-9)
    assert travelled[1] == pytest.approx(operator.braking_distance(0.5, 0.3, 0.5), abs=1e-9)
    np.testing.assert_allclose(predicted["rest"], s.pos, atol=1e-9)
    np.testing.assert_allclose(predicted["distance"], travelled, atol=1e-9)


def test_predict_stop_leaves_the_reference_and_needs_limits():
    ref = antisway.OnlineReference(_limits())
    ref.set_velocity([1.0, 0.0], 0.0)
    before = ref.sample(3.0)
    operator.predict_stop(ref, 3.0)
    assert ref.sample(3.0) == before
    free = antisway.OnlineReference(antisway.ReferenceLimits())
    assert math.isnan(operator.predict_stop(free, 0.0)["rest"][0])
    assert operator.controlled_stop(free, 0.0) == antisway.ReferenceResult.NO_LIMITS


# -- the envelope planner ----------------------------------------------------------------------

def _issue_envelope(z_top=-3.0):
    return {"x": [-5.0, 20.0], "y": [-5.0, 5.0], "rope_length": [1.0, 10.0],
            "zones": [{"x": [4.0, 6.0], "y": [-1000.0, 1000.0], "z_top": z_top}]}


def _planner(envelope):
    hoist = antisway._core.HoistLimits(max_hoist_velocity=0.5, max_hoist_acceleration=0.3)
    return operator.EnvelopePlanner(envelope, 1.0, _limits(), hoist, 0.002)


def test_the_issue_crossing_lifts_over_the_zone_and_reaches_the_goal():
    p = _planner(_issue_envelope())
    assert p.reset([0.0, 0.0], 6.0) == operator.EnvelopeResult.OK
    plan = p.move_to([10.0, 0.0], t=0.0)
    assert plan["result"] == operator.EnvelopeResult.OK and plan["zone"] == 0
    assert plan["rope_length"] == pytest.approx(1.7, abs=0.05)  # 3 m - margin 0.3 - rigging 1 - swing
    phases, inside = set(), 0
    for k in range(1, 40000):
        s = p.sample(k * 0.002)
        phases.add(s["phase"])
        inside += p.zone_at(s["trolley"].pos, s["hoist"].length, 0.0) >= 0
    assert inside == 0
    assert {operator.EnvelopePhase.LIFT, operator.EnvelopePhase.TRAVEL, operator.EnvelopePhase.LOWER} <= phases
    assert s["trolley"].pos[0] == pytest.approx(10.0, abs=1e-9)
    assert s["hoist"].length == pytest.approx(6.0, abs=1e-9)
    # the same move straight at 6 m would have put the payload in the zone
    assert p.zone_at([5.0, 0.0], 6.0, 0.0) == 0


def test_a_zone_the_hoist_cannot_clear_is_refused_before_anything_moves():
    p = _planner(_issue_envelope(z_top=-1.5))
    p.reset([0.0, 0.0], 6.0)
    plan = p.move_to([10.0, 0.0], t=0.0)
    assert plan["result"] == operator.EnvelopeResult.CANNOT_CLEAR and plan["zone"] == 0
    assert plan["rope_length"] < 1.0  # below the rope range
    assert p.phase == operator.EnvelopePhase.IDLE


def test_a_jog_toward_the_travel_limit_stops_short_of_it():
    p = _planner({"x": [-5.0, 8.0], "y": [-5.0, 5.0], "rope_length": [1.0, 10.0]})
    p.reset([0.0, 0.0], 6.0)
    assert p.jog([1.0, 0.0], 0.0) == operator.EnvelopeResult.OK
    top = 0.0
    for k in range(1, 15000):
        top = max(top, p.sample(k * 0.002)["trolley"].pos[0])
    assert 8.0 - 0.05 <= top <= 8.0
    assert p.guard_stops >= 1


def test_envelope_errors_name_the_key():
    bad = _issue_envelope()
    bad["zones"].append({"x": [6.0, 4.0], "y": [0.0, 1.0], "z_top": -1.0})
    with pytest.raises(antisway.ConfigError, match=r"zones\[1\]\.x"):
        _planner(bad)
    with pytest.raises(antisway.ConfigError, match="margin"):
        _planner({**_issue_envelope(), "margin": -0.1})
    with pytest.raises(antisway.ConfigError, match="colour"):
        _planner({**_issue_envelope(), "colour": 1})
    with pytest.raises(TypeError, match="envelope"):
        _planner(3.0)
    assert _planner(_issue_envelope()).envelope["zones"][0]["z_top"] == -3.0


# -- the PLCopen motion blocks ---------------------------------------------------------------

def test_move_absolute_busy_then_done_and_a_later_block_aborts_it():
    axis = operator.MotionAxis(_limits(), 0)
    move, jog = operator.McMoveAbsolute(), operator.McMoveVelocity()
    T = 0.002
    out = move(axis, True, 5.0, 1.0, 0.3, 0.5, 0.0)
    assert out.busy and out.active and not out.done
    k = 1
    while not move(axis, True, 5.0, 1.0, 0.3, 0.5, k * T).done:
        axis.sample(k * T)
        k += 1
        assert k < 20000
    assert axis.sample(k * T)[0] == pytest.approx(5.0, abs=1e-9)
    out = move(axis, False, 5.0, 1.0, 0.3, 0.5, (k + 1) * T)
    assert not out.done  # reset by the falling Execute, once seen
    # a new move, taken over by MC_MoveVelocity: CommandAborted, and the reference stays continuous
    t0 = (k + 2) * T
    move(axis, True, 0.0, 1.0, 0.3, 0.5, t0)
    before = axis.sample(t0 + 2.0)
    assert jog(axis, True, 0.5, t0 + 2.0 + T).busy
    after = axis.sample(t0 + 2.0 + T)
    assert move(axis, True, 0.0, 1.0, 0.3, 0.5, t0 + 2.0 + 2 * T).command_aborted
    assert abs(after[1] - before[1]) < 0.3 * T * 1.01  # no speed step across the take-over


def test_stop_holds_the_axis_and_refusals_carry_an_error_id():
    axis = operator.MotionAxis(_limits(), 1, start=2.0)
    stop, move = operator.McStop(), operator.McMoveAbsolute()
    assert stop(axis, True, 0.0).busy
    out = move(axis, True, 5.0, 1.0, 0.3, 0.5, 0.002)
    assert out.error and out.error_id == operator.McError.AXIS_STOPPING
    assert stop(axis, True, 0.004).done
    move(axis, False, 5.0, 1.0, 0.3, 0.5, 0.006)
    stop(axis, False, 0.006)
    out = move(axis, True, 5.0, 2.0, 0.3, 0.5, 0.008)  # 2 m/s beyond the axis' 1 m/s
    assert out.error and out.error_id == operator.McError.EXCEEDS_AXIS_LIMIT
    with pytest.raises(antisway.ConfigError, match="max_jerk"):
        operator.MotionAxis(antisway.ReferenceLimits(max_velocity=[1.0, 1.0], max_acceleration=[0.3, 0.3]), 0)


def test_the_sway_filter_is_guarded_by_the_envelope():
    # The filter commands its own speed; inside an envelope the planner guards that output, so a
    # jog held toward a travel limit stops short of it (unguarded, the same jog runs past it).
    sc = antisway.crane_scenario("overhead_10t")
    jog = antisway._core.OperatorConfig(commands=[antisway._core.OperatorCommand(at=1.0, velocity=[1.0, 0.0])])
    sc = sc.replace(moves=[], duration=24.0, operator=jog)
    limit = float(sc.simulation_config().reference.start[0]) + 12.0
    fenced = sc.replace(envelope=antisway._core.EnvelopeConfig(x=[-50.0, limit], y=[-50.0, 50.0]))
    assert operator.sway_filter_config(fenced).filter.period == sc.T
    guarded = antisway.simulate(fenced, "sway_filter")
    free = antisway.simulate(sc, "sway_filter")
    assert np.max(guarded.q[:, 0]) <= limit
    assert np.max(guarded.q[:, 0]) > limit - 3.0  # it went most of the way
    assert np.max(free.q[:, 0]) > limit + 5.0


def test_the_sway_filters_stop_brakes_at_the_limits_then_moves_back():
    """SwayFilter.update(stop=True), held: from 1 m/s the output brakes unshaped at the limits,
    travels at most 1.1x the braking distance, moves back (a negative speed) and ends at rest."""
    f = operator.sway_filter_for("overhead_10t")
    T = f.config.period
    x, peak, x_stop, backward, t_stop = 0.0, -math.inf, None, False, 20.0
    for k in range(int(45.0 / T)):
        t = k * T
        out = f.update([1.0, 0.0], t, rope_length=8.0, stop=t >= t_stop)
        x += out["speed"][0] * T
        if t >= t_stop:
            x_stop = x if x_stop is None else x_stop
            peak = max(peak, x)
            backward = backward or out["speed"][0] < -1e-3
    braking = operator.braking_distance(1.0, 0.3, 0.5)
    assert backward
    assert peak - x_stop <= 1.1 * braking
    assert out["speed"][0] == pytest.approx(0.0, abs=1e-9)
    with pytest.raises(TypeError):
        f.update([0.0, 0.0], 46.0, stop="yes")


def test_the_no_angles_status_says_an_angle_of_half_pi_or_beyond_is_no_reading():
    """Since the hostile round, an angle of magnitude pi/2 or more is no reading, as NaN is; the
    status's docstring said only "without finite angles"."""
    doc = operator.SwayFilterStatus.NO_ANGLES.__doc__
    assert "pi/2 or beyond" in doc and "NaN" in doc, doc
    f = operator.sway_filter_for("overhead_10t", mode="closed_loop")
    for k, wild in enumerate([math.pi / 2, -math.pi / 2, 1e300, math.inf]):
        out = f.update([0.0, 0.0], 0.002 * k, angles=[wild, 0.0, 0.0, 0.0])
        assert out["status"] == operator.SwayFilterStatus.NO_ANGLES, wild
        assert list(out["correction"]) == [0.0, 0.0]
