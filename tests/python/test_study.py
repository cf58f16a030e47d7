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


def test_each_parameter_sweep_scales_what_it_names_in_the_plant_and_the_nominal_alike():
    from antisway import CraneParams
    from antisway.experiments.study import sweep_scenario

    d, sc = CraneParams(), antisway.scenario1()
    named = {"damping": ("d_1", "d_2", "d_3", "d_4"), "trolley_damping": ("d_x", "d_y"),
             "friction": ("f_rx", "f_ry", "k_rx", "k_ry")}
    for kind, fields in named.items():
        swept = sweep_scenario(kind, 2.0, sc)
        for f in fields:
            want = 2.0 * getattr(d, f) if kind == "friction" else 2.0  # friction scales the defaults
            assert getattr(swept.plant, f) == getattr(swept.nominal, f) == want, (kind, f)
    noisy = sweep_scenario("noise", 0.5, sc)
    assert list(noisy.disturbance.amplitude) == [0.5 * a for a in sc.disturbance.amplitude]
    assert sweep_scenario("seed", 3, antisway.scenario2()).seed == 3
