"""antisway.analysis: the bounded post-processing of a run."""

from __future__ import annotations

import antisway


def test_the_swing_decay_measurement_is_bounded(monkeypatch):
    from antisway import analysis
    seen = []
    real = analysis.simulate
    monkeypatch.setattr(analysis, "simulate", lambda sc, c: (seen.append(sc.duration), real(sc.replace(duration=5.0), c))[1])
    analysis.measured_swing_decay(antisway.scenario1().replace(duration=2000.0), "tde_lqr")
    assert seen == [60.0]
    analysis.measured_swing_decay(antisway.scenario1().replace(duration=20.0), "tde_lqr")
    assert seen == [60.0, 20.0]
