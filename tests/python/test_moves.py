"""Goals that change at run time: moves in scenarios, in files and in the closed loop."""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np
import pytest

import antisway
from antisway import Move, ReferenceLimits
from antisway.scenario_file import load_scenario, scenario_from_toml
from antisway.cli.migrate import migrate_text

SECOND_GOAL = Path(__file__).resolve().parents[2] / "docs" / "scenarios" / "second_goal.toml"


def test_the_one_move_shorthand_and_the_list_are_the_same_scenario():
    a = scenario_from_toml(migrate_text('base = "scenario1"\n[reference]\ngoal = [2, 1]\nduration = [10, 12]\n')[0])
    b = scenario_from_toml('base = "scenario1"\n[[reference.moves]]\nat = 0.0\ngoal = [2, 1]\nduration = [10, 12]\n')
    assert a == b
    assert list(a.reference.goal) == [2.0, 1.0]
    ra, rb = antisway.simulate(a.replace(duration=2.0), "tde_lqr"), antisway.simulate(b.replace(duration=2.0), "tde_lqr")
    assert np.array_equal(ra.q, rb.q)


def test_a_second_goal_mid_move_is_followed_continuously():
    sc = load_scenario(SECOND_GOAL)
    assert [m.at for m in sc.moves] == [0.0, 12.0]
    assert sc.arrival_time == pytest.approx(72.0)
    with pytest.raises(ValueError, match="2 moves"):
        sc.reference  # noqa: B018 - not the one-move shorthand
    r = antisway.simulate(sc, "tde_lqr")
    assert r.success and r.summary.moves_applied == 2
    ref = r.log["arrays"]
    k = int(round(12.0 / sc.T))
    # The switch at t = 12 s: position, velocity and acceleration of the reference continuous.
    for name, tol in (("q_ref", 1e-3), ("qd_ref", 1e-3), ("qdd_ref", 1e-3)):
        step = np.abs(ref[name][k] - ref[name][k - 1])
        typical = np.max(np.abs(np.diff(ref[name][k - 50:k], axis=0)), axis=0)
        assert np.all(step <= 2 * typical + 1e-12), (name, step, typical)
    assert np.allclose(r.reference[-1], [1.0, 4.0], atol=0, rtol=0)
    m = r.metrics()
    end_error = float(np.hypot(*(r.q[-1, :2] - [1.0, 4.0])))
    assert end_error < 0.005, end_error  # the target: within 5 mm of the new goal
    assert m.residual_payload_swing_rad < 0.005, m.residual_payload_swing_rad  # over the last 5 s


def test_derived_durations_respect_the_limits_in_the_closed_loop():
    limits = ReferenceLimits(max_velocity=[0.3, 0.3], max_acceleration=[0.1, 0.1])
    sc = antisway.scenario1().replace(moves=(Move(at=0.0, goal=[1.5, -1.0]), Move(at=8.0, goal=[0.5, 0.5])),
                                      reference_limits=limits, duration=40.0)
    r = antisway.simulate(sc, "tde_lqr")
    assert r.success and r.summary.moves_limited == 0
    vel, acc = r.log["arrays"]["qd_ref"], r.log["arrays"]["qdd_ref"]
    assert np.max(np.abs(vel)) <= 0.3 * (1 + 1e-9)
    assert np.max(np.abs(acc)) <= 0.1 * (1 + 1e-9)
    assert np.allclose(r.reference[-1], [0.5, 0.5])


def test_moves_round_trip_through_toml():
    sc = load_scenario(SECOND_GOAL).replace(
        reference_limits=ReferenceLimits(max_velocity=[0.5, 0.4], max_jerk=[math.inf, 2.0]),
        moves=(Move(at=0.0, goal=[3, 3], duration=[30, 20]), Move(at=12.0, goal=[1, 4])))
    text = sc.to_toml()
    assert "[[reference.moves]]" in text and "[reference.limits]" in text
    back = scenario_from_toml(text)
    assert back == sc
    assert np.all(np.isnan(back.moves[1].duration))


def test_a_python_controller_runs_and_is_compared():
    class TrolleyPd:
        name = "trolley_pd"

        def update(self, q, qd, reference, t):
            return 25.0 * reference.acc - 200.0 * (q[:2] - reference.pos) - 120.0 * (qd[:2] - reference.vel)

    sc = antisway.scenario1().replace(duration=5.0)
    mine = antisway.simulate(sc, TrolleyPd())
    theirs = antisway.simulate(sc, "tde_lqr")
    assert mine.success and mine.controller_name == "trolley_pd"
    assert mine.samples == theirs.samples
    table = antisway.compare({"trolley_pd": mine, "tde_lqr": theirs})
    assert set(table.index.get_level_values("row")) == {"trolley_pd", "tde_lqr"}
