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
