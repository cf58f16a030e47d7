"""The envelope in a scenario: ``[envelope]`` and ``[[envelope.zones]]`` in a file reach
``SimulationConfig.envelope`` through the tree, the run lifts the payload over a zone (0 zone
intrusions by :func:`antisway.metrics.envelope_metrics`, counted on the true payload), a move the
planner refuses is refused when the scenario is built, naming the move, and the top view draws."""

from __future__ import annotations

import math

import numpy as np
import pytest

import antisway
from antisway._core import ConfigError
from antisway._envelope_metrics import envelope_counts
from antisway.metrics import envelope_metrics
from antisway.scenario_file import ScenarioFileError, scenario_from_toml

# The crossing scaled to the lab crane (l1 = 1 m, l2 = 0.2 m): 3 m along x over a zone
# whose top is 0.8 m below the rail; the hoist shortens the rope to 0.5 m to pass.
CROSSING = """
duration = 32.0
[disturbance]
kind = "none"
[reference.limits]
max_velocity = [0.5, 0.5]
max_acceleration = [0.5, 0.5]
max_jerk = [2.0, 2.0]
max_hoist_velocity = 0.2
max_hoist_acceleration = 0.2
[[reference.moves]]
at = 0.0
goal = [3.0, 0.0]
[hoist]
enabled = true
[envelope]
x = [-1.0, 4.0]
y = [-2.0, 2.0]
rope_length = [0.3, 1.9]
margin = 0.1
[[envelope.zones]]
x = [1.2, 1.8]
y = [-5.0, 5.0]
z_top = {z_top}
"""


def crossing(z_top: float = -0.8) -> antisway.Scenario:
    return scenario_from_toml(CROSSING.format(z_top=z_top), "crossing.toml")


def test_the_file_reaches_the_envelope_of_the_tree():
    env = crossing().simulation_config().envelope
    assert list(env.x) == [-1.0, 4.0] and list(env.rope_length) == [0.3, 1.9]
    assert env.margin == 0.1
    assert len(env.zones) == 1 and env.zones[0].z_top == -0.8 and list(env.zones[0].x) == [1.2, 1.8]


def test_a_bad_zone_names_its_key():
    with pytest.raises(ScenarioFileError, match=r"zones\[0\]\.x"):
        scenario_from_toml(CROSSING.format(z_top=-0.8).replace("x = [1.2, 1.8]", "x = [1.8, 1.2]"), "bad.toml")


def test_a_move_that_cannot_clear_the_zone_is_refused_naming_it():
    with pytest.raises((ConfigError, ScenarioFileError), match=r"reference\.moves\[0\].*envelope\.zones\[0\]"):
        crossing(-0.5)


def test_the_payload_lifts_over_the_zone():
    r = antisway.simulate(crossing(), "tde_lqr")
    assert r.status_name == "completed", r.message
    m = envelope_metrics(r)
    assert m.zone_intrusions == 0
    assert m.envelope_violations == 0
    assert m.min_zone_clearance_m > 0.0
    assert float(np.min(r.rope_length)) < 0.6  # it did lift
    assert math.hypot(r.q[-1, 0] - 3.0, r.q[-1, 1]) < 0.01


def test_the_counts_see_a_payload_in_the_zone():
    sim = crossing().simulation_config()
    n = 5
    q = np.zeros((n, 6))
    q[:, 0] = np.linspace(0.0, 3.0, n)  # the trolley passes the zone at x = 1.5 with the rope at 1 m
    rope = np.full(n, 1.0)
    m = envelope_counts(q, rope, 0.2, sim.envelope)
    assert m.zone_intrusions == 1 and m.min_zone_clearance_m == 0.0
    q[:, 0] = np.linspace(0.0, 5.0, n)  # beyond x = 4 at the end: the trolley and the payload
    m = envelope_counts(q, rope, 0.2, sim.envelope)
    assert m.envelope_violations == 1 and m.payload_outside_travel == 1


def test_the_top_view_draws_the_zone_and_the_path():
    pytest.importorskip("matplotlib")
    from antisway.plotting_envelope import plot_envelope_path

    sc = crossing()
    r = antisway.simulate(sc.replace(duration=2.0), "tde_lqr")
    fig = plot_envelope_path({"tde_lqr": r}, sc.simulation_config().envelope)
    top, side = fig.axes
    assert len(top.patches) >= 3 and len(side.patches) == 1
    assert len(top.lines) == 1 and len(side.lines) == 2


def test_the_top_view_draws_each_zone_and_its_margin_in_the_zones_colour():
    pytest.importorskip("matplotlib")
    from matplotlib.colors import to_rgba

    from antisway.plotting_envelope import plot_envelope_path

    sc = crossing()
    envelope = sc.simulation_config().envelope
    fig = plot_envelope_path({"tde_lqr": antisway.simulate(sc.replace(duration=2.0), "tde_lqr")}, envelope)
    top = fig.axes[0]
    zone = next(p for p in top.patches if p.get_label() == "zone")
    margin = next(p for p in top.patches if p.get_label() == "margin")
    assert margin.get_edgecolor()[:3] == zone.get_facecolor()[:3] == to_rgba("C3")[:3]
    assert margin.get_linestyle() == ":" and not margin.get_fill()
    m, z = float(envelope.margin), envelope.zones[0]
    assert (margin.get_x(), margin.get_width()) == (z.x[0] - m, z.x[1] - z.x[0] + 2 * m)
