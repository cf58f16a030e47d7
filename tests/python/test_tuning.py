"""antisway.experiments.tuning: a seeded CMA-ES run that is the same on every executor, the TOML file
that antisway run accepts, and tuning on any crane (the cost: test_tuning_cost.py, the search space:
test_tuning_space.py)."""

from __future__ import annotations

import logging
from concurrent.futures import ThreadPoolExecutor
import math

import numpy as np
import pytest

import antisway
from antisway.experiments.tuning import SPACES, tune


def short(name, duration=2.0):
    return antisway.get_scenario(name).replace(duration=duration)


def test_tune_is_seeded_and_the_same_on_every_executor():
    scs = [short("scenario1"), short("scenario2")]
    a = tune("asmc_tde", scs, budget=13, seed=3, workers=1)
    b = tune("asmc_tde", scs, budget=13, seed=3, workers=2)  # local process pool
    assert len(a.history) == 13  # 1 start + a generation of 10 + a partial one of 2
    assert a.history_frame().equals(b.history_frame())
    assert a.best_gains == b.best_gains and a.best_cost == b.best_cost
    assert a.best_cost <= a.start_cost
    assert a.history[0]["generation"] == -1 and a.history[0]["Gamma[0]"] == 12.0
    c = tune("asmc_tde", scs, budget=13, seed=4, workers=1)
    assert not a.history_frame().equals(c.history_frame())
    # every evaluation stays in the bounds
    h = a.history_frame()
    for p in a.space:
        assert h[p.label].between(p.lo * (1 - 1e-12), p.hi * (1 + 1e-12)).all()


def test_best_gains_reproduce_the_best_cost_through_toml(tmp_path):
    scs = [short("scenario1")]
    res = tune("tde_lqr", scs, budget=11, seed=0, workers=1)
    p = tmp_path / "tuned.toml"
    p.write_text(res.to_toml(), encoding="utf-8")
    sc = antisway.load_scenario(p)
    assert sc.gains["tde_lqr"]["Q"] == res.best_gains["Q"]
    assert sc.gains["asmc_tde"] == antisway.scenario1().gains["asmc_tde"]  # other families untouched
    from antisway.analysis import run_summary

    again = res.cost.scenario_cost(run_summary(antisway.simulate(sc, "tde_lqr")))["total"]
    assert again == res.best_cost


def test_preset_base_is_written_as_base_and_gains(tmp_path):
    res = tune("smc_sac_plain", ["scenario1"], budget=1, workers=1)
    text = res.to_toml()
    assert 'base = "scenario1"' in text and "[gains.smc_sac]" in text and "[plant]" not in text
    p = tmp_path / "t.toml"
    p.write_text(text, encoding="utf-8")
    sc = antisway.load_scenario(p)
    assert sc.name == "scenario1_tuned_smc_sac_plain"
    assert sc.replace(name="scenario1") == antisway.scenario1()  # budget 1 = the start itself
    d = res.to_dict()
    assert d["evaluations"] == 1 and d["best_evaluation"] == 0 and set(d["best_rows"]) == {"scenario1"}


def test_progress_and_bad_input(caplog):
    steps = []
    with caplog.at_level(logging.INFO, logger="antisway"):
        tune("asmc_tde", [short("scenario1", 0.5)], budget=2, workers=1, progress=lambda d, t: steps.append((d, t)))
    lines = caplog.messages  # the messages go to the module's logger
    assert lines[0].startswith("tuning asmc_tde") and any("start" in m for m in lines)
    assert steps == [(1, 2), (2, 2)]  # the one callback signature: (done, total)
    with pytest.raises(ValueError, match="budget"):
        tune("asmc_tde", ["scenario1"], budget=0)
    with pytest.raises(ValueError, match="unknown controller"):
        tune("pid", ["scenario1"], budget=1)
    with pytest.raises(ValueError, match="same name"):
        tune("asmc_tde", ["scenario1", "scenario1"], budget=1)
    assert math.isfinite(np.log10(SPACES["asmc_tde"][0].hi))


def test_logs_over_the_budget_are_refused_before_the_search(monkeypatch):
    from antisway.experiments import tuning

    monkeypatch.setattr(tuning, "summary_run", lambda *a, **k: pytest.fail("a run started before the budget check"))
    long = antisway.scenario1().replace(duration=3000.0, name="long")  # 471 MB of log per run in flight
    with ThreadPoolExecutor(max_workers=3) as pool:
        with pytest.raises(ValueError, match="over the budget"):
            tune("tde_lqr", [long], budget=11, executor=pool)


# -- tuning that scales: the force limit from its drive, every family (the bounds: test_tuning_space.py)

def _peak(row, axis):
    return row[f"peak_force_{axis}_N"]


@pytest.mark.parametrize("controller", ["zvd_pd", "tde_lqr", "zv_asmc_tde"])
def test_tune_runs_every_family_on_an_industrial_crane_with_its_scale(controller):
    from antisway.analysis import summary_run

    sc = short("overhead_10t", 3.0)
    res = tune(controller, [sc], budget=3, seed=1, workers=1, population_size=4)  # the start and 2 draws
    assert len(res.history) == 3 and res.best_cost <= res.start_cost
    h = res.history_frame()
    for p in res.space:
        assert h[p.label].between(p.lo * (1 - 1e-12), p.hi * (1 + 1e-12)).all()
    # an ideal drive: the force limit is 1.5 x the start's peak force, per axis
    start = summary_run(sc, controller)
    assert res.cost.force_limit == pytest.approx((1.5 * _peak(start, "x"), 1.5 * _peak(start, "y")), rel=1e-12)
    assert res.cost.force_limit[0] > 180.0  # not the lab's 35 / 180 N


def test_the_force_limit_is_the_scenario_drives_when_it_has_one():
    from antisway.experiments.tuning import force_limit_of

    sc = short("overhead_10t", 2.0)
    driven = sc.replace(actuator=sc.actuator.replace(max_force=[9000.0, 20000.0]))
    res = tune("tde_lqr", [driven], budget=1, workers=1)
    assert res.cost.force_limit == (9000.0, 20000.0) == force_limit_of(driven)
    with pytest.raises(ValueError, match="no force limit on overhead_10t"):
        force_limit_of(sc)  # an ideal drive and no start to take it from


def test_the_summary_names_each_searched_parameter_with_its_bounds():
    import json

    res = tune("smc_sac_plain", ["scenario1"], budget=1, workers=1)
    space = json.loads(json.dumps(res.to_dict()))["space"]
    assert space == [{"param": p.label, "lo": p.lo, "hi": p.hi} for p in res.space]
    assert [s["param"] for s in space] == [p.label for p in SPACES["smc_sac"]]
    assert all(s["param"] in res.history[0] for s in space)  # the history's columns by the same names
