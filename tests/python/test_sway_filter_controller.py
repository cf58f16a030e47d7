"""The sway filter as a controller in Python: the name ``sway_filter``, its configuration from a
scenario (no gains), a run in the simulator and the Controller interface (antisway.operator)."""

from __future__ import annotations

import copy
import math
import pickle

import numpy as np
import pytest

import antisway
from antisway import operator
from antisway.controllers import CONTROLLER_NAMES, family_of, make_controller
from antisway.sensing import sensing_chain


def _overhead(**changes):
    sc = antisway.crane_scenario("overhead_10t")
    return sc.replace(duration=40.0, **changes)


def test_the_name_builds_the_controller_from_the_crane_and_the_limits():
    assert "sway_filter" in CONTROLLER_NAMES
    sc = _overhead(T=0.004)
    c = make_controller("sway_filter", sc)
    assert isinstance(c, operator.SwayFilterController) and c.name == "sway_filter" and c.commands_speed
    cfg = c.config
    assert cfg == operator.sway_filter_config(sc)
    assert cfg.filter.period == 0.004 == c.period and cfg.nominal == sc.nominal
    assert cfg.filter.mode == "closed_loop"
    np.testing.assert_array_equal(cfg.filter.max_velocity, sc.reference_limits.max_velocity)
    np.testing.assert_array_equal(cfg.filter.max_jerk, sc.reference_limits.max_jerk)
    with pytest.raises(ValueError, match="sway_filter has no gains family"):
        family_of("sway_filter")


def test_a_limit_the_scenario_leaves_open_does_not_limit_the_filter():
    sc = antisway.scenario1()  # Table 1's move: fixed durations, no reference limits
    cfg = operator.sway_filter_config(sc, mode="open_loop")
    top = {f["name"]: f["hi"] for f in operator.SwayFilterConfig.fields()}
    np.testing.assert_array_equal(cfg.filter.max_acceleration, [top["max_acceleration"]] * 2)
    assert cfg.filter.min_rope_length <= sc.nominal.l1 <= cfg.filter.max_rope_length
    assert antisway.simulate(sc.replace(duration=2.0), "sway_filter").success


def test_a_move_on_the_industrial_speed_drive_leaves_no_swing():
    sc = _overhead(**sensing_chain("ideal", "industrial_speed", crane=antisway.crane_preset("overhead_10t").params))
    r = antisway.simulate(sc, "sway_filter")
    assert r.success and r.controller_name == "sway_filter"
    late = r.time >= 30.0
    assert np.abs(r.q[late, 2:6]).max() < 1e-3
    assert r.q[-1, 0] == pytest.approx(sc.moves[0].goal[0], abs=0.1)


def test_the_unshaped_loop_would_swing_on_the_same_move():
    # The same filter without a shaper (the ramp alone): the residual the shaper removes.
    sc = _overhead()
    cfg = operator.sway_filter_config(sc, mode="open_loop")
    bare = operator.SwayFilterController(cfg.replace(filter=cfg.filter.replace(shaper="none")))
    shaped = operator.SwayFilterController(cfg)
    swing = {}
    for name, c in (("bare", bare), ("shaped", shaped)):
        r = antisway.simulate(sc, c)
        swing[name] = float(np.abs(r.q[r.time >= 30.0, 2:6]).max())
    assert swing["shaped"] < 1e-3 < swing["bare"]


def test_update_takes_the_reference_velocity_in_automatic_mode():
    c = operator.SwayFilterController(operator.sway_filter_config(_overhead(), mode="open_loop"))
    r = antisway.ReferenceSample(vel=[0.5, 0.0])
    out = None
    for k in range(10000):  # 20 s: past the ramp and the shaper (~11 s)
        out = c.update(np.zeros(6), np.zeros(6), r, k * c.period)
    assert out.status == antisway.ControlStatus.OK
    assert out.speed[0] == pytest.approx(0.5, abs=1e-9) and out.speed[1] == 0.0
    assert out.force[0] > 0.0  # the force-drive speed loop pushes toward the speed
    assert c.filter_status == operator.SwayFilterStatus.OK


def test_copy_pickle_and_bad_configuration():
    c = make_controller("sway_filter", _overhead())
    assert pickle.loads(pickle.dumps(c)).config == c.config
    c.update(np.zeros(6), np.zeros(6), antisway.ReferenceSample(vel=[0.2, 0.0]), 0.0)
    with pytest.raises(TypeError, match="cannot pickle"):
        pickle.dumps(c)
    assert copy.deepcopy(c).config == c.config
    with pytest.raises(antisway.ConfigError, match="SwayFilterControllerConfig.speed_loop_time"):
        operator.SwayFilterControllerConfig(speed_loop_time=0.0)
    with pytest.raises(antisway.ConfigError, match="max_rope_length"):
        operator.SwayFilterController(operator.SwayFilterControllerConfig(
            filter=operator.SwayFilterConfig(max_rope_length=0.8), nominal=antisway.crane_preset("lab").params))
    assert math.isfinite(c.period)


def test_the_cli_runs_it_by_name(tmp_path):
    from antisway.cli import main

    f = tmp_path / "jog.toml"
    f.write_text('base = "scenario1"\nname = "short"\nduration = 1.0\n')
    assert main(["run", str(f), "--controllers", "sway_filter,tde_lqr", "--out", str(tmp_path / "o"),
                 "--no-figures", "--quiet"]) == 0
