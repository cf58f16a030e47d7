"""antisway.experiments.report: the report's section beyond the paper (TDE-LQR's targets and the
closed-loop eigenvalues), there only with a TDE-LQR run."""

from __future__ import annotations

import pytest

import antisway
from antisway.analysis import closed_loop_analysis
from antisway.experiments.claims import evaluate_claims
from antisway.experiments.report import render_report
from antisway.experiments.targets import evaluate_targets


@pytest.fixture(scope="module")
def runs(beyond_runs):
    return beyond_runs


def test_report_has_the_beyond_section(runs):
    sc = antisway.scenario2()
    res = runs["scenario2"]
    cl = closed_loop_analysis(sc)  # the renderer renders what it is given: evaluate first
    targets = evaluate_targets(sc, res, closed_loop=cl)
    text = render_report(sc, res, evaluate_claims(res), {}, "antisway run scenario2", targets, cl)
    assert "## Beyond the paper: TDE-LQR" in text and "### Closed-loop eigenvalues" in text
    assert "ASMC-TDE zero dynamics" in text and "**pass**" in text and "**fail**" not in text
    # without a tde_lqr run there is no such section
    plain = {k: v for k, v in res.items() if k != "tde_lqr"}
    assert "Beyond the paper" not in render_report(sc, plain, evaluate_claims(plain), {}, "x")


def test_the_runs_table_says_faulted_and_the_measures_have_the_new_columns():
    sc = antisway.scenario1(duration=3.0)
    rate = sc.replace(gains={**sc.gains, "tde_lqr": {**sc.gains["tde_lqr"], "faults": {"max_abs_rate": 0.01}}})
    res = {"tde_lqr": antisway.simulate(rate, "tde_lqr"), "asmc_tde": antisway.simulate(sc, "asmc_tde")}
    text = render_report(sc, res, [], {}, "x", settle_band=0.01)
    r = res["tde_lqr"]
    assert (f"| tde_lqr | tde_lqr | faulted | **no** | {r.message} | 1501 | 3 | {r.saturated_samples} | "
            f"{r.faulty_samples} | {r.holding_samples} | at {r.fault_latched_at:g} s ({r.fault_latched_samples} "
            f"samples) |") in text
    assert "| asmc_tde | asmc_tde | completed | yes | completed |" in text
    m = res["asmc_tde"].metrics(settle_band=0.01)
    step = f"{m.max_force_step_N[0]:.3g} / {m.max_force_step_N[1]:.3g}"
    assert step in text and "max F step x/y [N]" in text and "within 0.01 m of it" in text


def test_the_hoisting_section_gives_the_rope_and_payload_errors_in_mm():
    # Made-up run and metrics (nothing is simulated): the metrics are in m, the table in mm.
    from types import SimpleNamespace

    import numpy as np

    from antisway.experiments.report import _hoist_section

    run = SimpleNamespace(hoisting=True, rope_length=np.array([0.6, 1.0, 1.398]), rope_goal=1.4)
    mk = SimpleNamespace(rope_length_error_m=0.002, hoist_force_peak_N=12.5, payload_position_error_m=0.0035,
                         settle_time_s=4.25)
    text = "\n".join(_hoist_section({"tde_lqr": run, "flat": SimpleNamespace(hoisting=False)}, {"tde_lqr": mk}))
    assert "| tde_lqr | 0.6 -> 1.4 | 1.398 | 2 | 12.5 | 3.5 | 4.25 |" in text
    assert "flat" not in text
    assert _hoist_section({"flat": SimpleNamespace(hoisting=False)}, {}) == []


def test_the_measured_decay_is_given_beside_each_controllers_prediction():
    """The beyond section's measured swing decay names, for TDE-LQR and for ASMC-TDE, the rate
    the eigenvalues predict beside the one measured (a reader compares the two there)."""
    import dataclasses

    sc = antisway.scenario1(duration=3.0)
    res = {c: antisway.simulate(sc, c) for c in ("asmc_tde", "tde_lqr")}
    cl = dataclasses.replace(closed_loop_analysis(sc), measured_decay={"tde_lqr": -1.25, "asmc_tde": -0.0123})
    text = render_report(sc, res, [], {}, "x", [], cl)
    assert f"tde_lqr measured -1.25 1/s, predicted {cl.tde_lqr_slowest:.3g} 1/s" in text
    assert f"asmc_tde measured -0.0123 1/s, predicted {cl.zero_dynamics_slowest:.3g} 1/s" in text
