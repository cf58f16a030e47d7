"""``antisway tune``: every file it writes is checked before the search; interruption ends
every process it started."""

from __future__ import annotations

import os
import signal
import time

import pytest

import antisway
from _processes import left_after, own_session, session_members, wait_for_members  # noqa: F401 (a fixture)
from antisway.cli import main
from antisway.cli import tune as tune_cli
from antisway.simulation import check_logs_budget


@pytest.fixture
def no_search(monkeypatch):
    monkeypatch.setattr(tune_cli, "tune", lambda *a, **k: pytest.fail("the search ran before the outputs were checked"))


def test_an_out_that_is_a_folder_is_refused_before_the_search(tmp_path, capsys, no_search):
    (tmp_path / "d").mkdir()
    assert main(["tune", "tde_lqr", "--out", str(tmp_path / "d"), "--quiet"]) == 2
    err = capsys.readouterr().err
    assert len(err.strip().splitlines()) == 1 and "is a folder" in err


@pytest.mark.parametrize("beside", ["t.history.csv", "t.json"])
def test_a_history_or_summary_path_that_is_a_folder_is_refused_before_the_search(tmp_path, capsys, no_search,
                                                                              beside):
    (tmp_path / beside).mkdir()
    assert main(["tune", "tde_lqr", "--out", str(tmp_path / "t.toml"), "--quiet"]) == 2
    err = capsys.readouterr().err
    assert len(err.strip().splitlines()) == 1 and beside in err and "is a folder" in err
    assert sorted(os.listdir(tmp_path)) == [beside]  # t.toml not written either


def test_an_out_name_too_long_is_refused_before_the_search(tmp_path, capsys, no_search):
    assert main(["tune", "tde_lqr", "--out", str(tmp_path / ("x" * 300 + ".toml")), "--quiet"]) == 2
    assert "the file system allows" in capsys.readouterr().err


def test_logs_over_the_budget_per_worker_are_refused_before_the_search(capsys, no_search):
    limits = antisway._core.limits()
    # one log of 60 % of the budget fits a run alone; two workers hold two at once
    duration = 0.6 * limits["max_log_bytes"] / limits["log_bytes_per_sample"] * 0.002
    check_logs_budget([antisway.get_scenario("scenario1").replace(duration=round(duration))], 1, "tune")
    assert main(["tune", "tde_lqr", "--duration", f"{duration:.0f}", "--workers", "2", "--quiet"]) == 2
    assert "over the budget" in capsys.readouterr().err


def test_sigterm_ends_the_workers_and_helpers_within_3_s(tmp_path, own_session):
    sc = tmp_path / "long.toml"
    sc.write_text('base = "scenario1"\nname = "long"\nduration = 400.0\n')
    proc = own_session(["tune", "tde_lqr", "--scenarios", str(sc), "--budget", "40", "--workers", "2",
                                 "--out", str(tmp_path / "t.toml")])
    wait_for_members(proc.pid, 5, proc)
    time.sleep(0.5)  # the workers take their first runs
    running = len(session_members(proc.pid))
    left = left_after(proc, signal.SIGTERM, within=3.0)
    assert left == [], f"{len(left)} of {running} processes still alive after 3 s ({left.timing()})"
    with proc.stderr:
        err = proc.stderr.read()
    assert proc.returncode == 143 and err.strip().splitlines()[-1] == "antisway tune: terminated"
    assert sorted(os.listdir(tmp_path)) == ["long.toml"]


def test_tune_runs_a_shaped_family_on_an_industrial_crane(tmp_path, capsys):
    out = tmp_path / "t.toml"
    assert main(["tune", "zvd_pd", "--scenarios", "overhead_10t", "--duration", "2", "--budget", "5", "--popsize",
                 "4", "--workers", "1", "--out", str(out), "--quiet"]) == 0
    assert "zvd_pd: best cost" in capsys.readouterr().out
    sc = antisway.load_scenario(out)
    assert sc.plant == antisway.get_scenario("overhead_10t").plant and set(sc.gains["shaped_pd"]) >= {"Kp", "Kd"}
    text = out.read_text()
    assert "Kp[0] in [" in text and "35, 180" not in text
