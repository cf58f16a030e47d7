"""antisway.experiments.campaign: deterministic draws, the same table on a dask.distributed
LocalCluster, a local process pool and the serial loop, and the files (the configuration file:
test_campaign_config.py)."""

from __future__ import annotations

import json

import numpy as np
import pandas as pd
import pytest

import antisway
from antisway.experiments.campaign import draw_scenarios, run_campaign
from antisway.experiments.campaign_config import campaign_config_from_toml
from antisway.experiments.campaign_report import write_campaign

SMALL = """
n = 6
seed = 11
controllers = ["asmc_tde", "tde_lqr"]
base = "scenario2"
duration = 2.0
"""


@pytest.fixture(scope="module")
def small():
    return campaign_config_from_toml(SMALL, "small.toml")


@pytest.fixture(scope="module")
def serial(small):
    return run_campaign(small, workers=1)


def test_draws_are_deterministic_per_scenario_and_in_range(small):
    a = draw_scenarios(small)
    b = draw_scenarios(small.replace(n=3))
    assert [s for _, s in a[:3]] == [s for _, s in b]  # scenario i does not depend on n
    assert [d for d, _ in a] == [d for d, _ in draw_scenarios(small)]
    other = draw_scenarios(small.replace(seed=12))
    assert [d for d, _ in a] != [d for d, _ in other]
    base = small.base
    for d, s in a:
        assert 2 <= s.plant.m2 <= 10 and 0.5 <= s.plant.l1 <= 2 and 0.1 <= s.plant.l2 <= 0.4
        assert s.plant.d_1 == s.plant.d_4 == d["damping"] and 0.01 <= d["damping"] <= 0.25
        assert s.plant.f_rx == pytest.approx(d["friction_scale"] * base.plant.f_rx)
        np.testing.assert_allclose(s.disturbance.stddev, d["disturbance_scale"] * np.asarray(base.disturbance.stddev))
        assert s.seed == d["noise_seed"] == s.disturbance.seed
        assert s.nominal == base.nominal  # the controllers do not know the drawn plant
    t = draw_scenarios(campaign_config_from_toml(SMALL + 'nominal = "true"\n[distributions]\nl2 = "base"\nm2 = 4.5\n'))
    for d, s in t:
        assert s.nominal == s.plant and s.plant.m2 == 4.5 and s.plant.l2 == base.plant.l2 and "l2" not in d


def test_dask_local_cluster_gives_the_serial_table(small, serial, dashboard_port_taken):
    import dask.distributed as distributed  # a dev requirement: no silent skip

    with distributed.LocalCluster(n_workers=2, threads_per_worker=1, processes=True, dashboard_address=":0") as cl, \
            distributed.Client(cl) as client:
        res = run_campaign(small, executor=client.get_executor())
    assert res.table.shape == (12, serial.table.shape[1])
    pd.testing.assert_frame_equal(res.table, serial.table, check_exact=True)
    assert res.summary["controllers"] == serial.summary["controllers"]


def test_local_process_pool_gives_the_serial_table(small, serial):
    res = run_campaign(small, workers=2)
    pd.testing.assert_frame_equal(res.table, serial.table, check_exact=True)
    assert "process pool" in res.executor and serial.executor == "serial loop"


def test_table_and_summary(small, serial):
    t = serial.table
    assert list(t["scenario"]) == [0, 0, 1, 1, 2, 2, 3, 3, 4, 4, 5, 5]
    assert list(t["controller"][:2]) == ["asmc_tde", "tde_lqr"]
    for k in ("m2", "l1", "noise_seed", "transport_error_m", "residual_payload_rad", "peak_force_y_N", "ok_all"):
        assert k in t.columns
    # one row equals a direct run of the same drawn scenario
    _, sc3 = draw_scenarios(small)[3]
    direct = antisway.run_summary(antisway.simulate(sc3, "tde_lqr"))
    row = t[(t["scenario"] == 3) & (t["controller"] == "tde_lqr")].iloc[0]
    assert row["payload_ITAE"] == direct["payload_ITAE"] and row["peak_force_x_N"] == direct["peak_force_x_N"]
    s = serial.summary
    for c in small.controllers:
        d = s["controllers"][c]
        assert d["runs"] == 6
        assert d["failures"]["transport"] == int((~t[t["controller"] == c]["ok_transport"].astype(bool)).sum())
        assert d["failures"]["settled"] is None
        p = d["percentiles"]["transport_error_m"]
        assert p["p5"] <= p["p50"] <= p["p95"] <= p["max"]
    assert s["paired"]["tde_lqr"]["scenarios"] == 6


def test_write_campaign(serial, tmp_path):
    names = write_campaign(serial, tmp_path / "c", command="antisway campaign small.toml --out c")
    for n in ("runs.csv", "summary.json", "summary.md", "campaign.toml", "boxplots.png",
              "boxplot_transport_error_m.png"):
        assert n in names and (tmp_path / "c" / n).exists()
    back = pd.read_csv(tmp_path / "c" / "runs.csv")
    assert len(back) == 12
    np.testing.assert_array_equal(back["payload_ITAE"].to_numpy(), serial.table["payload_ITAE"].to_numpy())
    doc = json.loads((tmp_path / "c" / "summary.json").read_text())
    assert doc["n"] == 6 and set(doc["controllers"]) == {"asmc_tde", "tde_lqr"} and doc["wall_time_s"] > 0
    md = (tmp_path / "c" / "summary.md").read_text()
    assert "## Failures" in md and "p5 / p50 / p95" in md and "antisway campaign small.toml" in md
    png = (tmp_path / "c" / "boxplots.png").read_bytes()
    assert png[:8] == b"\x89PNG\r\n\x1a\n"


def test_logs_over_the_budget_per_worker_are_refused_before_any_run(monkeypatch):
    from concurrent.futures import ThreadPoolExecutor

    from antisway.experiments import campaign as camp

    monkeypatch.setattr(camp, "simulate_many", lambda *a, **k: pytest.fail("a run started before the budget check"))
    cfg = campaign_config_from_toml('n = 4\ncontrollers = ["tde_lqr"]\nbase = "scenario1"\nduration = 3000.0\n')
    with ThreadPoolExecutor(max_workers=3) as pool:  # three logs of 471 MB in flight
        with pytest.raises(ValueError, match="campaign: 3 run log.s. held at once"):
            run_campaign(cfg, executor=pool)


def test_the_summary_states_every_target_and_the_paired_ratios_p5_p50_p95(serial):
    import dataclasses

    from antisway.experiments.campaign_report import _fmt, summary_markdown

    targets = dict(serial.config.targets, settled_swing_rad=0.02, settle_delay_s=10.0)
    md = summary_markdown(dataclasses.replace(serial, config=serial.config.replace(targets=targets)))
    assert "hook and payload swing < 0.02 rad from arrival + 10 s" in md
    r = serial.summary["paired"]["tde_lqr"]["residual_payload_ratio"]
    assert all(np.isfinite(r[k]) for k in ("p5", "p50", "p95"))
    assert f"| {_fmt(r['p5'])} / {_fmt(r['p50'])} / {_fmt(r['p95'])} |" in md


def test_the_settled_swing_is_measured_after_the_settle_delay_the_targets_give():
    from antisway.analysis import run_summary

    arrival = float(antisway.scenario1().arrival_time)
    cfg = campaign_config_from_toml(f'n = 1\ncontrollers = ["tde_lqr"]\nbase = "scenario1"\nduration = {arrival + 2.0}\n'
                                    "[targets]\nsettle_delay_s = 0.5\n")
    row = run_campaign(cfg, workers=1).table.iloc[0]
    alone = run_summary(antisway.simulate(draw_scenarios(cfg)[0][1], "tde_lqr"), settle_delay=0.5)
    assert np.isfinite(alone["settled_payload_rad"])  # 1.5 s of the run lie after arrival + 0.5 s (none after + 10 s)
    assert row["settled_payload_rad"] == alone["settled_payload_rad"]
    assert row["settled_hook_rad"] == alone["settled_hook_rad"]


def test_each_box_plot_marks_its_target_with_a_dashed_line_and_one_without_a_target_has_none(serial):
    from antisway.experiments.campaign_report import plot_boxplots

    lim = serial.config.targets["transport_error_m"]
    assert lim == 0.04 and serial.config.targets["final_error_m"] is None  # white noise: no final target
    figs = plot_boxplots(serial, metrics=("transport_error_m", "final_error_m"))
    for fig in (figs["transport_error_m"], figs["boxplots"]):
        marks = [ln for ln in fig.axes[0].lines if list(ln.get_ydata()) == [lim, lim]]
        assert [(ln.get_linestyle(), ln.get_color()) for ln in marks] == [("--", "C3")]
    for ax in (figs["final_error_m"].axes[0], figs["boxplots"].axes[1]):
        assert not [ln for ln in ax.lines if ln.get_linestyle() == "--"]
