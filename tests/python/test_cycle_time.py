"""Controllers across control periods (issue 11): the sweep, its claim row and the command."""

from __future__ import annotations

import json

import pytest

import antisway
from antisway.cli import main as cli_main
from antisway.experiments.cycle_time import SCALED_ASMC, cycle_time_sweep, section_5_1_claim


@pytest.fixture(scope="module")
def sweep1():
    return cycle_time_sweep("scenario1", ("asmc_tde", "tde_lqr"), (1, 2, 4, 6, 8, 10), scaled_asmc=True)


def rows(sweep, label):
    return {r["T_ms"]: r for r in sweep.rows if r["label"] == label}


def test_tde_lqr_meets_the_scenario1_targets_at_every_period(sweep1):
    lqr = rows(sweep1, "tde_lqr")
    assert sorted(lqr) == [1, 2, 4, 6, 8, 10]
    for T, r in lqr.items():
        assert r["meets_targets"] is True, (T, r)
        assert r["transport_error_m"] < 0.04 and r["settled_payload_rad"] < 0.005 and r["final_error_m"] < 0.005
        for a in "xy":
            assert r[f"peak_force_{a}_N"] <= 1.5 * sweep1.reference[f"peak_force_{a}_N"]


def test_asmc_tde_with_the_papers_gains_is_told_as_measured(sweep1):
    asmc = rows(sweep1, "asmc_tde")
    assert all(asmc[T]["completed"] for T in (1, 2, 4, 6))
    assert not asmc[10]["completed"]  # the paper's gains do not reach 10 ms
    assert 0.0 <= asmc[2]["tde_condition_fraction"] <= 1.0
    claim = section_5_1_claim(sweep1)
    assert claim.id == "C15" and claim.verdict in ("partly", "does not reproduce")
    judged = [r for r in claim.rows if r[2] is not None]
    assert len(judged) == 6 and all(s.startswith("asmc_tde, T =") for s, _, _ in judged)
    assert len(rows(sweep1, SCALED_ASMC)) == 6  # shown beside, never judged
    assert "| 10 ms |" in sweep1.table_markdown()


def test_scenario2_completes_everywhere_and_meets_the_residual_target_at_every_period():
    # Measured (noise scaled to the same spectral density at every T; the swing weights stiffened
    # by tde_lqr_period_scale above 2 ms, the inner loop by its square root): residual payload
    # swing 0.0196, 0.0244, 0.0217, 0.0283, 0.0296, 0.0202 rad at 1, 2, 4, 6, 8, 10 ms against
    # the target 0.5 x 0.0597 = 0.0298 rad
    # (docs/beyond.md, "Across control periods").
    sw = cycle_time_sweep("scenario2", ("tde_lqr",), (1, 2, 4, 6, 8, 10))
    assert sw.kind == "noise"
    lqr = rows(sw, "tde_lqr")
    assert all(r["completed"] for r in lqr.values())
    for T in (1, 2, 4, 6, 8, 10):
        assert lqr[T]["meets_targets"] is True, (T, lqr[T]["residual_payload_rad"])
        assert lqr[T]["residual_payload_rad"] <= 0.5 * sw.reference["residual_payload_rad"]
    as_given = cycle_time_sweep("scenario2", ("tde_lqr",), (10,), noise_as_given=True)
    assert rows(as_given, "tde_lqr")[10]["residual_payload_rad"] > lqr[10]["residual_payload_rad"]


def test_command_prints_the_table_and_writes_the_figure(tmp_path, capsys):
    code = cli_main(["analyze", "cycle-time", "--scenario", "scenario1", "--controllers", "asmc_tde,tde_lqr",
                     "--periods", "4,10", "--out", str(tmp_path)])
    assert code == 0
    out = capsys.readouterr().out
    assert "| 4 ms | tde_lqr | completes" in out and "| 10 ms | asmc_tde |" in out
    doc = json.loads((tmp_path / "cycle_time.json").read_text())
    assert {r["T_ms"] for r in doc["rows"]} == {4, 10}
    assert (tmp_path / "cycle_time.png").stat().st_size > 10000


def test_a_period_outside_the_range_is_refused_before_any_run(capsys):
    code = cli_main(["analyze", "cycle-time", "--controllers", "tde_lqr", "--periods", "2,12"])
    assert code == 2
    err = capsys.readouterr().err
    assert "TdeLqrConfig.T" in err and "[0.001, 0.01]" in err
    with pytest.raises(antisway.ConfigError):
        cycle_time_sweep("scenario1", ("tde_lqr",), (0.5,))


def test_a_noise_sweep_is_plotted_as_its_residual_swing_and_transport_error():
    # Made-up rows (nothing is simulated): the noise sweep's first panel is the residual swing,
    # a tracking sweep's is the swing after 40 s; a run that did not complete is a cross.
    from antisway.experiments.cycle_time import CycleTimeSweep, plot_cycle_time

    def row(T, residual, settled, transport, completed=True):
        return {"label": "tde_lqr", "T_ms": T, "completed": completed, "residual_payload_rad": residual,
                "settled_payload_rad": settled, "transport_error_m": transport}

    rows = [row(2, 0.02, 0.5, 0.01), row(4, 0.03, 0.6, 0.02), row(10, float("nan"), float("nan"), 9.0, False)]
    for kind, key, title in (("noise", "residual_payload_rad", "residual payload swing [rad]"),
                             ("tracking", "settled_payload_rad", "payload swing after 40 s [rad]")):
        fig = plot_cycle_time(CycleTimeSweep("scenario2", kind, rows))
        swing, transport = fig.axes[0], fig.axes[1]
        assert swing.get_title().startswith(title)
        assert list(swing.lines[0].get_xdata()) == [2, 4]
        assert list(swing.lines[0].get_ydata()) == [rows[0][key], rows[1][key]]
        assert list(transport.lines[0].get_ydata()) == [0.01, 0.02]
        assert list(swing.lines[1].get_xdata()) == [10]  # the cross of the run that diverged


def test_a_diverged_row_of_the_table_shows_where_it_stopped_and_no_measure_of_its_partial_log():
    from antisway.experiments.cycle_time import CycleTimeSweep

    done = {"label": "tde_lqr", "T_ms": 2, "completed": True, "transport_error_m": 0.0123, "settled_payload_rad": 0.001,
            "final_error_m": 0.0004, "residual_payload_rad": 0.002, "peak_force_x_N": 10.0, "peak_force_y_N": 20.0}
    bad = dict(done, label="asmc_tde", T_ms=10, completed=False, status="DIVERGED", t_end=12.5)
    rows = CycleTimeSweep("scenario1", "tracking", [done, bad]).table_markdown().splitlines()[2:]
    cells = [[c.strip() for c in row.strip("|").split("|")] for row in rows]
    assert cells[0][:8] == ["2 ms", "tde_lqr", "completes", "1.23 cm", "0.001 rad", "0.400 mm", "0.002 rad",
                            "10.0, 20.0 N"]
    assert cells[1][:3] == ["10 ms", "asmc_tde", "**diverged** at 12.50 s"] and cells[1][3:8] == [""] * 5
