"""A scenario file with a hoist (docs/scenarios/scenario1_lowering.toml): its [hoist] tables and
the move's rope_length reach the run through the tree reader, the designed controllers are
designed over the hoist's rope range (and the plain scenario's are not), the file runs to its goal
with the rope paid out to the move's length, and the scenario's dictionary keeps the hoist goal."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

import antisway

FILE = Path(__file__).resolve().parents[2] / "docs" / "scenarios" / "scenario1_lowering.toml"


@pytest.fixture(scope="module")
def scenario():
    return antisway.load_scenario(FILE)


def test_the_file_gives_the_hoist_and_the_rope_goal(scenario):
    params = scenario.simulation.hoist.params
    assert (params.min_rope_length, params.max_rope_length) == (0.3, 1.8)
    assert scenario.simulation.hoist.drive.max_force == 196.0
    assert scenario.plant.l1 == 0.6 and scenario.moves[0].rope_length == 1.4
    assert scenario.reference_limits.max_hoist_velocity == 0.08


def test_the_designs_span_the_rope_lengths_of_the_run(scenario):
    assert scenario.rope_range() == (0.6, 1.4)  # from l1 to the move's rope_length
    assert np.array_equal(scenario.controller_config("tde_lqr").rope_range, [0.6, 1.4])
    assert np.array_equal(scenario.controller_config("shaped_pd").shaper.rope_range, [0.6, 1.4])
    lifted = scenario.replace(moves=[scenario.moves[0].replace(rope_length=0.4)])
    assert lifted.rope_range() == (0.4, 0.6)
    fixed = antisway.scenario1()  # no hoisting: the designs at the nominal length, as before
    assert fixed.rope_range() == (0.0, 0.0)
    assert np.array_equal(fixed.controller_config("tde_lqr").rope_range, [0.0, 0.0])


def test_a_hoist_jog_designs_over_the_hoists_limits(scenario):
    jog = {"commands": [{"at": 5.0, "hoist_velocity": 0.05}]}
    sim = scenario.simulation
    jogged = scenario.replace(simulation=sim.replace(operator=sim.operator.from_dict(jog)))
    assert jogged.rope_range() == (0.3, 1.8)


def test_given_rope_range_gains_are_kept(scenario):
    own = scenario.replace(gains={"tde_lqr": {"rope_range": [0.5, 1.5]}})
    assert np.array_equal(own.controller_config("tde_lqr").rope_range, [0.5, 1.5])


def test_the_file_runs_to_its_goal_with_the_rope_lowered(scenario):
    r = antisway.simulate(scenario, "tde_lqr")
    assert r.status_name == "completed" and r.hoisting
    m = r.metrics()
    assert m.rope_length_error_m < 1e-3
    assert m.residual_payload_swing_rad < 1e-3
    assert m.payload_position_error_m < 5e-3


def test_the_rope_goal_is_kept_in_the_scenarios_dict(scenario):
    # to_dict() is what a saved result, a campaign and a written file hold.
    back = antisway.Scenario.from_dict(scenario.to_dict())
    assert back.moves[0].rope_length == 1.4 and back.simulation == scenario.simulation
    assert scenario.replace(moves=[m.replace(rope_length=1.2) for m in scenario.moves]) != scenario
