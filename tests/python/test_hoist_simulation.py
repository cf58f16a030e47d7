"""Runs with a hoist through the Python package: a move's rope_length lowers the rope during
the travel, the hoist's signals reach the result (properties, to_pandas), the metrics count
the payload in 3D with the rope length error and the hoist's peak force, the hoist figure,
and the configuration errors name the hoist's fields. The simulator itself is tested in C++
(tests/cpp/test_hoist_simulation.cpp)."""

from __future__ import annotations

import math

import numpy as np
import pytest

import antisway
from antisway import ConfigError, Move
from antisway.hoist import HoistParams, SimulationHoist, crane_drive_preset, simulate
from antisway.metrics import HoistTrace, compute_metrics


def lowering(duration=40.0, goal=1.4):
    """Scenario 1's move with the rope lowered 0.6 m -> goal at 0.08 m/s, 0.1 m/s^2."""
    sc = antisway.scenario1()
    plant = sc.plant.replace(l1=0.6)
    moves = [Move(at=m.at, goal=m.goal, duration=m.duration, rope_length=goal) for m in sc.moves]
    limits = sc.reference_limits.replace(max_hoist_velocity=0.08, max_hoist_acceleration=0.1)
    return sc.replace(plant=plant, nominal=plant, moves=moves, reference_limits=limits, duration=duration)


@pytest.fixture(scope="module")
def run():
    return antisway.simulate(lowering(), "tde_lqr")


def test_a_move_with_a_rope_length_lowers_the_rope(run):
    assert run.success, run.message
    assert run.hoisting
    assert run.rope_length[0] == pytest.approx(0.6)
    assert run.rope_length[-1] == pytest.approx(1.4, abs=1e-4)
    assert run.rope_length_reference[-1] == 1.4
    # The reference: 18.75 s at 0.08 m/s from the move's start (docs/hoisting.md).
    moving = np.nonzero(np.diff(run.rope_length_reference) != 0.0)[0]
    assert run.time[moving[-1] + 1] == pytest.approx(18.75, abs=0.01)
    weight = (run.scenario.plant.m1 + run.scenario.plant.m2) * run.scenario.plant.g
    assert run.hoist_force[-1] == pytest.approx(-weight, rel=0.01)


def test_the_hoist_signals_are_columns_of_the_frame(run):
    df = run.to_pandas()
    for c in ("l1", "l1d", "l1_ref", "l1d_ref", "l1_meas", "F_h", "brake_state"):
        assert c in df.columns, c
    assert df["l1"].iloc[-1] == run.rope_length[-1]
    # A run without a hoist logs none of them.
    plain = antisway.simulate(antisway.scenario1().replace(duration=1.0), "tde_lqr")
    assert not plain.hoisting
    assert "l1" not in plain.to_pandas().columns
    assert plain.hoist_force is None
    assert np.all(plain.rope_length == plain.scenario.plant.l1)


def test_metrics_count_the_payload_in_3d_and_the_rope(run):
    m = run.metrics()
    assert m.rope_length_error_m == pytest.approx(abs(run.rope_length[-1] - 1.4))
    assert m.rope_length_error_m < 1e-3
    assert m.hoist_force_peak_N == pytest.approx(float(np.max(np.abs(run.hoist_force))))
    assert "rope_length_error_m" in m.to_json_dict() and "hoist_force_peak_N" in m.to_json_dict()
    # In 3D: the payload hangs 1.4 m + l2 below the goal at the end, so a payload placed with the
    # initial 0.6 m rope would be 0.8 m off vertically.
    assert m.payload_position_error_m < 0.01
    d = run.payload_goal_distance()
    assert d[-1] == pytest.approx(m.payload_position_error_m, abs=0.01)
    assert d[0] > 0.8  # at the start: 3 m x 3 m away and 0.8 m above


def test_payload_error_in_3d_sees_a_wrong_height():
    t = np.linspace(0.0, 10.0, 101)
    q = np.zeros((101, 6))
    payload = np.zeros((101, 3))
    payload[:, 2] = -2.0
    base = dict(t=t, q=q, q_ref=np.zeros((101, 2)), force=np.zeros((101, 2)))
    flat = compute_metrics(**base, payload_xy=payload[:, :2], goal=np.zeros(2))
    deep = compute_metrics(**base, payload_xy=payload, goal=np.array([0.0, 0.0, -2.003]))
    assert flat.payload_position_error_m == 0.0
    assert deep.payload_position_error_m == pytest.approx(0.003)
    hoist = HoistTrace(np.full(101, 1.5), 1.4, np.linspace(-10.0, 20.0, 101))
    h = compute_metrics(**base, hoist=hoist)
    assert h.rope_length_error_m == pytest.approx(0.1)
    assert h.hoist_force_peak_N == 20.0
    assert math.isnan(flat.rope_length_error_m) and "rope_length_error_m" not in flat.to_json_dict()
    with pytest.raises(ValueError, match="goal"):
        compute_metrics(**base, payload_xy=payload, goal=np.zeros(2))


def test_the_hoist_figure(run):
    from antisway.plotting import plot_results

    figs = plot_results({"tde_lqr": run})
    assert "hoist" in figs
    ax = figs["hoist"].axes
    assert len(ax) == 3
    line = ax[0].get_lines()[0]
    assert np.allclose(line.get_ydata(), run.rope_length)
    assert "hoist" not in plot_results({"tde_lqr": antisway.simulate(antisway.scenario1().replace(duration=1.0))})


def test_rope_goals_outside_the_hoist_range_name_the_field():
    with pytest.raises(ConfigError, match=r"moves\[0\]\.rope_length.*rope range"):
        lowering(goal=2.5)
    with pytest.raises(ConfigError, match="max_hoist_velocity"):
        lowering().replace(reference_limits=antisway.scenario1().reference_limits)


def test_a_given_hoist_with_its_speed_drive_and_brake():
    sc = lowering(goal=1.9)
    params = HoistParams(min_rope_length=0.3, max_rope_length=3.0)
    hoist = SimulationHoist(params=params, drive=crane_drive_preset("industrial_speed", sc.plant, params))
    r = simulate(sc, "tde_lqr", hoist)
    assert r.success, r.message
    assert r.rope_length[-1] == pytest.approx(1.9, abs=5e-3)  # parked on the brake (its stretch)
    assert r.to_pandas()["brake_state"].iloc[-1] == int(antisway.hoist.BrakeState.HOLDING)
    assert int(r.summary.hoist_moves_refused) == 0


def test_the_hoist_figure_draws_the_rope_reference_dotted_beside_the_measured_length(run):
    # The viewer tells the reference from the rope length by its dotted, thin grey line.
    from antisway.plotting import plot_results

    lines = {ln.get_label(): ln for ln in plot_results({"tde_lqr": run})["hoist"].axes[0].get_lines()}
    ref = lines["reference"]
    assert np.allclose(ref.get_ydata(), run.rope_length_reference)
    assert ref.get_linestyle() == ":" and ref.get_linewidth() == 0.8
    assert all(ln.get_linestyle() == "-" for name, ln in lines.items() if name != "reference")
