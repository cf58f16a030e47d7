"""antisway.experiments.tuning_cost: the cost of one scenario's run (the force and chattering
penalties, a diverged or faulted run) and its formula's text."""

from __future__ import annotations

import pytest

from antisway.experiments.tuning import CostSpec


def row(**over):
    r = {"completed": True, "faulty_samples": 0, "trolley_ITAE": 1.0, "hook_ITAE": 2.0, "payload_ITAE": 3.0,
         "peak_force_x_N": 10.0, "peak_force_y_N": 10.0, "chattering_x_N_per_s": 100.0,
         "chattering_y_N_per_s": 100.0}
    r.update(over)
    return r


def test_cost_formula():
    c = CostSpec(hook_weight=2.0, payload_weight=0.5, force_limit=(20.0, 5.0), force_penalty=10.0)
    t = c.scenario_cost(row())
    assert t["itae"] == 1.0 + 2.0 * 2.0 + 0.5 * 3.0
    assert t["force"] == pytest.approx(10.0 * (10.0 / 5.0 - 1.0))  # only y is over its limit
    assert t["chattering"] == 0.0 and t["total"] == pytest.approx(6.5 + 10.0)
    c2 = CostSpec(chattering_limit=(50.0, 1000.0), chattering_penalty=3.0)
    assert c2.scenario_cost(row())["chattering"] == pytest.approx(3.0 * (100.0 / 50.0 - 1.0))
    assert CostSpec().scenario_cost(row(completed=False))["total"] == 1e6
    assert CostSpec().scenario_cost(row(faulty_samples=3))["total"] == 1e6
    assert "ITAE_trolley" in CostSpec().describe()
