"""antisway.experiments.study: the gain grid, each row the gains it ran with (the SMC-SAC alias:
test_results.py)."""

from __future__ import annotations

import antisway
from antisway.analysis import summary_run
from antisway.experiments.study import gain_grid


def test_each_row_of_a_gain_grid_names_the_gains_it_ran_with():
    sc = antisway.scenario1().replace(duration=2.0)
    grid = {"Gamma": [8.0], "Lambda": [0.5, 1.5], "K": [20.0]}
    rows = gain_grid(sc, grid, workers=1)
    assert [(r["Gamma"], r["Lambda"], r["K"]) for r in rows] == [(8.0, 0.5, 20.0), (8.0, 1.5, 20.0)]
    for r in rows:  # the row's run is the scenario with those gains on both axes
        gains = {**sc.gains["asmc_tde"], "Gamma": [r["Gamma"]] * 2, "Lambda": [r["Lambda"]] * 2, "K": [r["K"]] * 2}
        alone = summary_run(sc.replace(gains={**sc.gains, "asmc_tde": gains}), "asmc_tde")
        assert {k: r[k] for k in alone} == alone
