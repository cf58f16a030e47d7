"""TDE-LQR's settle target (docs/cranes.md: the payload within 0.05 m of the goal within 5 s of the
reference's arrival, payload error < 0.01 m, residual swing < 1e-3 rad) on long-rope cranes no preset
names, with the gains designed from the crane. The slow period of these cranes (8-12 s) is longer than
the 5 s allowed, so the payload must arrive with the reference: the trolley follows a reference that
leads the payload (docs/controllers.md, "TDE-LQR")."""

from __future__ import annotations

import math

import numpy as np
import pytest

import antisway
from antisway import sensing_chain

# M1, M2, m1, m2, l1, l2 and the top speeds per axis: two cranes no preset and no benchmark names.
LONG_ROPES = {
    "portal_20m": (6000.0, 30000.0, 600.0, 9000.0, 20.0, 1.8, (0.5, 0.75)),
    "yard_28m": (9000.0, 50000.0, 1200.0, 15000.0, 28.0, 1.2, (0.4, 0.4)),
}


def _standard_move(plant, v):
    """The standard move of benchmarks/crane_targets.py: acceleration v / 3.33 s, jerk a / 0.6 s,
    10 s x 5 s of travel at full speed, then the larger of 30 s and four slow periods."""
    v = np.asarray(v, dtype=float)
    a = v / (10.0 / 3.0)
    limits = antisway.ReferenceLimits(max_velocity=list(v), max_acceleration=list(a), max_jerk=list(a / 0.6))
    goal = v * np.array([10.0, 5.0])
    sc = antisway.Scenario(name="long_rope", plant=plant, nominal=plant,
                           moves=(antisway.Move(at=0.0, goal=list(goal), duration=[math.nan, math.nan]),),
                           disturbance=antisway.Disturbance.none(), duration=1.0, reference_limits=limits,
                           reference_start=np.zeros(2))
    slow = 2 * math.pi / float(antisway._core.swing_modes(plant)[0, 0, 0])
    return sc.replace(duration=10.0 * math.ceil((sc.arrival_time + max(30.0, 4 * slow)) / 10.0))


def _scenario(name):
    M1, M2, m1, m2, l1, l2, v = LONG_ROPES[name]
    plant = antisway._core.with_scaled_losses(antisway.CraneParams(M1=M1, M2=M2, m1=m1, m2=m2, l1=l1, l2=l2),
                                              0.01, 0.01)
    return _standard_move(plant, v)


@pytest.mark.parametrize("chain", ["ideal", "industrial"])
@pytest.mark.parametrize("crane", sorted(LONG_ROPES))
def test_tde_lqr_settles_within_5_s_on_long_ropes(crane, chain):
    sc = _scenario(crane)
    slow = 2 * math.pi / float(antisway._core.swing_modes(sc.plant)[0, 0, 0])
    assert slow > 8.0  # a slow period longer than the 5 s allowed: the case the rule is for
    if chain == "industrial":
        sc = sc.replace(**sensing_chain("industrial", crane=sc.plant))
    r = antisway.simulate(sc, "tde_lqr")
    assert r.status_name == "completed"
    m = r.metrics(residual_window=5.0, settle_band=0.05)
    assert m.settle_time_s <= 5.0, m.settle_time_s
    assert m.payload_position_error_m < 0.01
    assert m.residual_payload_swing_rad < 1e-3
