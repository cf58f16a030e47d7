"""antisway.analysis: the bounded post-processing of a run."""

from __future__ import annotations

import numpy as np
import pytest

import antisway
from antisway.analysis import run_summary


def test_the_swing_decay_measurement_is_bounded(monkeypatch):
    from antisway import analysis
    seen = []
    real = analysis.simulate
    monkeypatch.setattr(analysis, "simulate", lambda sc, c: (seen.append(sc.duration), real(sc.replace(duration=5.0), c))[1])
    analysis.measured_swing_decay(antisway.scenario1().replace(duration=2000.0), "tde_lqr")
    assert seen == [60.0]
    analysis.measured_swing_decay(antisway.scenario1().replace(duration=20.0), "tde_lqr")
    assert seen == [60.0, 20.0]


@pytest.fixture(scope="module")
def runs(beyond_runs):
    """Full 50 s runs of both scenarios with ASMC-TDE, SMC-SAC and TDE-LQR (conftest.py)."""
    return beyond_runs


def test_run_summary_matches_the_log(runs):
    r = runs["scenario1"]["asmc_tde"]
    row = run_summary(r)
    t, e, q = r.time, r.tracking_error, r.q
    assert row["transport_error_m"] == float(np.max(np.abs(e[t <= 30.0])))
    assert row["settled_payload_rad"] == float(np.max(np.abs(q[t > 40.0, 4:6])))
    assert row["final_error_m"] == float(np.max(np.abs(e[t >= 45.0 - 1e-12])))
    assert row["trolley_ITAE"] == r.metrics().indices["trolley_position"]["ITAE"]
    assert row["completed"] is True and row["status"] == "COMPLETED"
    assert all(isinstance(v, (bool, int, float, str)) for v in row.values())
