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
