"""The claim checks C1-C14 (experiments/claims.py) on made-up results, at both sides of every
threshold, and the verdicts of Scenarios 1 and 2 pinned.

A made-up run is a :class:`Metrics` built by hand (no simulation): the "good" pair below
satisfies every claim, and each case moves one quantity to just inside or just outside one
threshold. A bound moved (4 cm -> 5 cm), a strict comparison made loose, an axis or an index
left out: each changes a row's ``holds`` here.
"""

from __future__ import annotations

import copy
import json
import math
import sys
from pathlib import Path
from types import SimpleNamespace

import pytest

from antisway.experiments.claims import REDUCTION_TOLERANCE_PP, TABLE_FACTOR, ClaimCheck, evaluate_claims, fmt, paper_row, pct
from antisway.experiments.paper import INITIAL_SWING_RAD, TABLES, TRACKING_ERROR_BOUND_M, table_reduction
from antisway.metrics import CONVERGED_ERROR_M, INDICES, OUTPUTS, Metrics


def test_the_thresholds_are_the_documented_ones():
    # docs/reproduction.md states them; a change must be deliberate (and the docs changed with it).
    assert TRACKING_ERROR_BOUND_M == 0.04
    assert INITIAL_SWING_RAD == 0.052
    assert CONVERGED_ERROR_M == 1.0e-3
    assert REDUCTION_TOLERANCE_PP == 10.0
    assert TABLE_FACTOR == 2.0


def _metrics(indices, **over) -> Metrics:
    base = dict(indices=copy.deepcopy(indices), max_tracking_error_m=(0.01, 0.01), max_hook_swing_rad=0.04,
                max_payload_swing_rad=0.04, residual_payload_swing_rad=0.01, force_peak_N=(10.0, 10.0),
                force_rms_N=(1.0, 1.0), chattering_N_per_s=(1.0, 1.0), residual_tracking_error_m=(1e-4, 1e-4),
                residual_hook_swing_rad=0.001, residual_force_rms_N=(0.1, 0.1))
    base.update(over)
    return Metrics(**base)


def _good_proposed(**over) -> Metrics:
    return _metrics(TABLES["asmc_tde"], **over)


def _good_baseline(**over) -> Metrics:
    over = {"force_peak_N": (20.0, 20.0), "force_rms_N": (2.0, 2.0), "chattering_N_per_s": (2.0, 2.0),
            "residual_tracking_error_m": (5e-4, 5e-4), "residual_force_rms_N": (0.2, 0.2), **over}
    return _metrics(TABLES["smc_sac"], **over)


class FakeRun:
    """What evaluate_claims reads of a SimulationResult."""

    def __init__(self, metrics: Metrics, kind: str, success: bool = True, holds: int = 100, samples: int = 100,
                 gains_known: bool = True) -> None:
        self._m = metrics
        self.controller_kind = kind
        self.success = success
        self.message = "completed" if success else "diverged"
        self._sc = (SimpleNamespace(lambda_min=1.0, samples=samples, holds=holds, fraction=holds / samples,
                                    xi_median=0.1) if gains_known else None)

    def metrics(self) -> Metrics:
        return self._m

    def stability_condition(self):
        return self._sc


def _claims(p=None, b=None, p_run=None, b_run=None):
    runs = {"asmc_tde": FakeRun(p or _good_proposed(), "asmc_tde", **(p_run or {})),
            "smc_sac_plain": FakeRun(b or _good_baseline(), "smc_sac_plain", **(b_run or {}))}
    return {c.id: c for c in evaluate_claims(runs)}


def _holds(claims, cid):
    return [h for _, _, h in claims[cid].rows]


def test_the_good_pair_satisfies_every_claim():
    claims = _claims()
    assert list(claims) == [f"C{i}" for i in range(1, 15)]
    for cid, c in claims.items():
        assert c.verdict == "reproduces", (cid, c.rows)
    per_controller = {"C1", "C2", "C4", "C6", "C12", "C13", "C14"}
    for cid, c in claims.items():
        subjects = [s for s, _, _ in c.rows]
        assert subjects == (["asmc_tde", "smc_sac_plain"] if cid in per_controller else ["asmc_tde vs smc_sac_plain"])


# (claim, which run is changed, overrides of its Metrics, holds of the rows: per controller [p, b], else [p vs b])
_EPS = 1e-9
CASES = [
    # C1: max |e| < 4 cm on both axes (strict).
    ("C1", "p", {"max_tracking_error_m": (0.04 - 1e-6, 0.0)}, [True, True]),
    ("C1", "p", {"max_tracking_error_m": (0.04, 0.0)}, [False, True]),
    ("C1", "p", {"max_tracking_error_m": (0.0, 0.04)}, [False, True]),
    ("C1", "b", {"max_tracking_error_m": (0.0, 0.04 - 1e-6)}, [True, True]),
    ("C1", "b", {"max_tracking_error_m": (0.045, 0.0)}, [True, False]),
    # C2: residual max |e| < 1 mm on both axes.
    ("C2", "p", {"residual_tracking_error_m": (1e-3 - 1e-9, 0.0)}, [True, True]),
    ("C2", "p", {"residual_tracking_error_m": (1e-3, 0.0)}, [False, True]),
    ("C2", "p", {"residual_tracking_error_m": (0.0, 1e-3)}, [False, True]),
    # C4 / C6: the swing at most 0.052 rad + 1e-9.
    ("C4", "p", {"max_hook_swing_rad": INITIAL_SWING_RAD + 0.5e-9}, [True, True]),
    ("C4", "p", {"max_hook_swing_rad": INITIAL_SWING_RAD + 1e-9}, [True, True]),  # the bound itself
    ("C4", "p", {"max_hook_swing_rad": INITIAL_SWING_RAD + 2e-9}, [False, True]),
    ("C4", "b", {"max_hook_swing_rad": 0.06}, [True, False]),
    ("C6", "p", {"max_payload_swing_rad": INITIAL_SWING_RAD + 0.5e-9}, [True, True]),
    ("C6", "p", {"max_payload_swing_rad": INITIAL_SWING_RAD + 1e-9}, [True, True]),
    ("C6", "p", {"max_payload_swing_rad": INITIAL_SWING_RAD + 2e-9}, [False, True]),
    ("C6", "b", {"max_payload_swing_rad": 0.06}, [True, False]),
    # C3: residual error of ASMC-TDE smaller than the baseline's on both axes (strict).
    ("C3", "b", {"residual_tracking_error_m": (1e-4, 5e-4)}, [False]),
    ("C3", "b", {"residual_tracking_error_m": (5e-4, 1e-4)}, [False]),
    ("C3", "b", {"residual_tracking_error_m": (1.0001e-4, 1.0001e-4)}, [True]),
    # C9: peak and RMS force, both axes (strict).
    ("C9", "p", {"force_peak_N": (20.0, 10.0)}, [False]),
    ("C9", "p", {"force_peak_N": (10.0, 20.0)}, [False]),
    ("C9", "p", {"force_rms_N": (2.0, 1.0)}, [False]),
    ("C9", "p", {"force_rms_N": (1.0, 2.0)}, [False]),
    ("C9", "p", {"force_peak_N": (19.99, 19.99), "force_rms_N": (1.99, 1.99)}, [True]),
    # C10: residual RMS force, both axes.
    ("C10", "p", {"residual_force_rms_N": (0.2, 0.1)}, [False]),
    ("C10", "p", {"residual_force_rms_N": (0.1, 0.2)}, [False]),
    ("C10", "p", {"residual_force_rms_N": (0.1999, 0.1999)}, [True]),
    # C11: chattering, both axes.
    ("C11", "p", {"chattering_N_per_s": (2.0, 1.0)}, [False]),
    ("C11", "p", {"chattering_N_per_s": (1.0, 2.0)}, [False]),
    ("C11", "p", {"chattering_N_per_s": (1.999, 1.999)}, [True]),
]


@pytest.mark.parametrize("cid, who, over, expect", CASES)
def test_claim_threshold(cid, who, over, expect):
    claims = _claims(p=_good_proposed(**over) if who == "p" else None, b=_good_baseline(**over) if who == "b" else None)
    assert _holds(claims, cid) == expect, claims[cid].rows


def _with_index(table, output, index, value):
    t = copy.deepcopy(table)
    t[output][index] = value
    return t


@pytest.mark.parametrize("index", INDICES)
def test_c5_needs_every_hook_index_smaller(index):
    equal = TABLES["smc_sac"]["hook_swing"][index]
    claims = _claims(p=_metrics(_with_index(TABLES["asmc_tde"], "hook_swing", index, equal)))
    assert _holds(claims, "C5") == [False] and "3 of 4" in claims["C5"].rows[0][1]
    claims = _claims(p=_metrics(_with_index(TABLES["asmc_tde"], "hook_swing", index, equal * (1 - 1e-9))))
    assert _holds(claims, "C5") == [True]


@pytest.mark.parametrize("output", OUTPUTS)
@pytest.mark.parametrize("index", INDICES)
def test_c7_needs_each_of_the_12_indices_smaller(output, index):
    equal = TABLES["smc_sac"][output][index]
    claims = _claims(p=_metrics(_with_index(TABLES["asmc_tde"], output, index, equal)))
    assert _holds(claims, "C7") == [False] and claims["C7"].rows[0][1] == "11 of 12 smaller"


@pytest.mark.parametrize("output", OUTPUTS)
@pytest.mark.parametrize("index", INDICES)
@pytest.mark.parametrize("off, holds", [(9.99, True), (-9.99, True), (10.01, False), (-10.01, False)])
def test_c8_reduction_within_10_percentage_points(output, index, off, holds):
    # ours = 100 (B - P) / B set to the tables' reduction + off percentage points, on one index
    b = TABLES["smc_sac"][output][index]
    p = b * (1.0 - (table_reduction(output, index) + off) / 100.0)
    claims = _claims(p=_metrics(_with_index(TABLES["asmc_tde"], output, index, p)))
    assert _holds(claims, "C8") == [holds]
    assert claims["C8"].rows[0][1].startswith(f"{12 if holds else 11} of 12 within 10 pp")


def test_c12_c13_per_controller():
    claims = _claims(b_run={"success": False})
    assert _holds(claims, "C12") == [True, False]
    assert claims["C12"].rows[1][1] == "diverged"
    claims = _claims(p_run={"holds": 99}, b_run={"gains_known": False})
    assert _holds(claims, "C13") == [False, None]
    assert claims["C13"].rows[0][1].startswith("holds at 99.0 % of samples")
    assert claims["C13"].verdict == "does not reproduce"


@pytest.mark.parametrize("factor, holds", [(1.999, True), (1 / 1.999, True), (2.001, False), (1 / 2.001, False),
                                           (2.0, False)])  # a factor 2 exactly (log10 2 to the double) is not within
def test_c14_within_a_factor_2_of_the_tables(factor, holds):
    scaled = {row: {o: {i: v * factor for i, v in t[o].items()} for o in t} for row, t in TABLES.items()}
    claims = _claims(p=_metrics(scaled["asmc_tde"]), b=_metrics(scaled["smc_sac"]))
    assert _holds(claims, "C14") == [holds, holds]
    assert claims["C14"].rows[0][1] == f"distance {abs(math.log10(factor)):.3f} (factor {factor if factor > 1 else 1 / factor:.2f})"


def test_c14_without_a_paper_row_is_not_applicable():
    runs = {"tde_lqr": FakeRun(_good_proposed(), "tde_lqr"), "smc_sac_model": FakeRun(_good_baseline(), "smc_sac_model")}
    c14 = {c.id: c for c in evaluate_claims(runs, proposed="tde_lqr")}["C14"]
    assert c14.rows[0] == ("tde_lqr", "no paper row", None) and c14.rows[1][2] is True
    assert paper_row("asmc_tde") == "asmc_tde" and paper_row("smc_sac_model") == "smc_sac"
    assert paper_row("smc_sac_plain") == "smc_sac" and paper_row("tde_lqr") is None


def test_comparisons_need_both_runs():
    only_p = {c.id: c for c in evaluate_claims({"asmc_tde": FakeRun(_good_proposed(), "asmc_tde")})}
    only_b = {c.id: c for c in evaluate_claims({"smc_sac_plain": FakeRun(_good_baseline(), "smc_sac_plain")})}
    for cid in ("C3", "C5", "C7", "C8", "C9", "C10", "C11"):
        assert only_p[cid].rows == [] and only_p[cid].verdict == "n/a"
        assert only_b[cid].rows == [] and only_b[cid].verdict == "n/a"
    assert only_p["C1"].verdict == "reproduces"


def test_verdict_words():
    def check(*holds):
        return ClaimCheck("X", "c", "i", [(str(k), "m", h) for k, h in enumerate(holds)]).verdict

    assert check() == "n/a" and check(None, None) == "n/a"
    assert check(True, None, True) == "reproduces"
    assert check(False, None) == "does not reproduce"
    assert check(True, False) == "partly" and check(False, True, None) == "partly"
    d = ClaimCheck("C9", "claim", "interp", [("a", "1", True)]).to_dict()
    assert d == {"id": "C9", "claim": "claim", "interpretation": "interp", "verdict": "reproduces",
                 "rows": [{"subject": "a", "measured": "1", "holds": True}]}


def test_pct_and_fmt():
    assert pct(3.0, 2.0) == 50.0 and pct(1.0, 4.0) == -75.0 and math.isnan(pct(1.0, 0.0))
    assert fmt(None) == "n/a" and fmt(math.nan) == "n/a"
    assert fmt(1.234567) == "1.235" and fmt(1.234567, 2) == "1.2" and fmt(3) == "3"


# -- the verdicts of Scenarios 1 and 2 (every default controller), pinned -----------------------
# Rows in the order asmc_tde, smc_sac_model, smc_sac_plain, tde_lqr, zvd_pd (per controller) or
# "asmc_tde vs" each other (comparisons). A change here changes report.md: deliberate only.
PINNED = {
    "scenario1": {"C1": [True, True, True, True, False], "C2": [False, False, False, True, True],
                  "C3": [False, False, False, False], "C4": [True, True, True, True, True],
                  "C5": [False, False, False, False], "C6": [True, True, True, True, False],
                  "C7": [False, False, False, False], "C8": [False, False, False, False],
                  "C9": [True, False, False, False], "C10": [True, False, False, False],
                  "C11": [True, True, False, False], "C12": [True, True, True, True, True],
                  "C13": [False, True, False, None, None], "C14": [False, True, True, None, None]},
    "scenario2": {"C1": [True, True, True, True, False], "C2": [False, False, False, False, True],
                  "C3": [False, False, False, False], "C4": [True, True, True, True, True],
                  "C5": [False, False, False, False], "C6": [False, False, False, False, False],
                  "C7": [False, False, False, False], "C8": [False, False, False, False],
                  "C9": [True, False, False, False], "C10": [True, False, False, False],
                  "C11": [True, True, False, False], "C12": [True, True, True, True, True],
                  "C13": [False, True, False, None, None], "C14": [False, False, True, None, None]},
}


@pytest.mark.parametrize("scenario", sorted(PINNED))
def test_paper_scenario_verdicts_are_pinned(paper_runs, scenario):
    claims = {c.id: c for c in evaluate_claims(paper_runs[scenario])}
    assert {cid: _holds(claims, cid) for cid in claims} == PINNED[scenario]


@pytest.mark.parametrize("scenario, n", [("scenario1", 8), ("scenario2", 6)])
def test_paper_scenario_targets_are_pinned(paper_runs, scenario, n):
    import antisway
    from antisway.experiments.targets import evaluate_targets

    checks = evaluate_targets(antisway.get_scenario(scenario), paper_runs[scenario])
    assert [(c.id, c.holds) for c in checks] == [(f"T{i}", True) for i in range(1, n + 1)]


@pytest.mark.parametrize("cid, field", [("C3", "residual_tracking_error_m"), ("C10", "residual_force_rms_N"),
                                        ("C11", "chattering_N_per_s")])
def test_per_axis_comparisons_compare_the_same_axis(cid, field):
    # x worse, y better, and y of ASMC-TDE below x of the baseline: only an axis mix-up holds
    # (mutants that compared p[1] with q[0], or p[0] with q[1], survived the symmetric cases).
    claims = _claims(p=_good_proposed(**{field: (3.0, 1.0)}), b=_good_baseline(**{field: (2.0, 4.0)}))
    assert _holds(claims, cid) == [False]
    claims = _claims(p=_good_proposed(**{field: (1.0, 3.0)}), b=_good_baseline(**{field: (4.0, 2.0)}))
    assert _holds(claims, cid) == [False]


# -- the texts that reach report.md and details.json, pinned --------------------------------------
# Claim, interpretation and every row's measured text of made-up runs with a distinct value per
# axis and per run: a changed wording, unit, number format or a swapped axis changes the golden.
# Regenerate deliberately (after checking the report reads right) with
#   .venv/bin/python tests/python/test_claims.py --update
GOLDEN = Path(__file__).parent / "data" / "claims_golden.json"


def _golden_cases():
    p = _good_proposed(max_tracking_error_m=(0.0123, 0.0456), residual_tracking_error_m=(5.67e-3, 7.89e-3),
                       max_hook_swing_rad=0.04321, max_payload_swing_rad=0.05432, force_peak_N=(11.5, 12.5),
                       force_rms_N=(1.25, 1.75), residual_force_rms_N=(0.125, 0.175), chattering_N_per_s=(1.234, 1.567))
    b = _good_baseline(max_tracking_error_m=(0.0234, 0.0567), residual_tracking_error_m=(9.12e-3, 8.34e-3),
                       force_peak_N=(21.5, 22.5), force_rms_N=(2.25, 2.75), chattering_N_per_s=(2.345, 2.678),
                       residual_force_rms_N=(0.225, 0.275))
    both = {"asmc_tde": FakeRun(p, "asmc_tde"), "smc_sac_plain": FakeRun(b, "smc_sac_plain", success=False, holds=97)}
    other = {"tde_lqr": FakeRun(p, "tde_lqr", gains_known=False), "smc_sac_model": FakeRun(b, "smc_sac_model")}
    return {"both": evaluate_claims(both), "tde_lqr_first": evaluate_claims(other, proposed="tde_lqr")}


def _golden_text():
    return json.dumps({k: [c.to_dict() for c in v] for k, v in _golden_cases().items()}, indent=1) + "\n"


def test_claim_texts_are_pinned():
    assert _golden_text() == GOLDEN.read_text()


if __name__ == "__main__" and sys.argv[1:] == ["--update"]:
    GOLDEN.write_text(_golden_text())


def test_c8_bound_of_10_pp_is_inclusive():
    # a reduction exactly 10 pp off the paper's holds (found among the doubles next to the
    # nominal value), one ulp further does not
    o, i = "trolley_position", "ISE"
    b = TABLES["smc_sac"][o][i]
    off = lambda x: abs(-pct(x, b) - table_reduction(o, i))  # noqa: E731
    p = b * (1.0 - (table_reduction(o, i) + 10.0) / 100.0)
    for _ in range(50):
        p = math.nextafter(p, -math.inf if off(p) <= 10.0 else math.inf)
    while off(p) > 10.0:  # back to the last double that is at most 10 pp off
        p = math.nextafter(p, math.inf)
    assert off(p) == 10.0 and off(math.nextafter(p, -math.inf)) > 10.0
    assert _holds(_claims(p=_metrics(_with_index(TABLES["asmc_tde"], o, i, p))), "C8") == [True]
    beyond = math.nextafter(p, -math.inf)
    assert _holds(_claims(p=_metrics(_with_index(TABLES["asmc_tde"], o, i, beyond))), "C8") == [False]
