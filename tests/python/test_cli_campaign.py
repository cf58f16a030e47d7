"""``antisway campaign``: interruption ends every process it started and leaves no staging
folder; a configuration that would fail is refused before anything is written."""

from __future__ import annotations

import json
import os
import signal
import time
from pathlib import Path

import pytest

from _cli_files import TINY_CAMPAIGN
from _processes import left_after, own_session, session_members, wait_for_members  # noqa: F401 (a fixture)
from antisway.cli import main

BUSY = """n = 16
seed = 1
controllers = ["asmc_tde", "tde_lqr"]
base = "scenario1"
duration = 1500.0
"""


def _staging(folder):
    return [p for p in os.listdir(folder) if ".staging-" in p or ".old-" in p]


@pytest.mark.parametrize("sig, rc", [(signal.SIGTERM, 143), (signal.SIGINT, 130)])
@pytest.mark.parametrize("members", [2, 5], ids=["while-the-workers-start", "while-they-run"])
def test_a_signal_ends_the_workers_and_helpers_within_3_s(tmp_path, own_session, sig, rc, members):
    cfg = tmp_path / "busy.toml"
    cfg.write_text(BUSY)
    proc = own_session(["campaign", str(cfg), "--out", str(tmp_path / "o"), "--workers", "2",
                                 "--no-figures"])
    # 2: the command and the forkserver; 5: with the resource tracker and both workers
    wait_for_members(proc.pid, members, proc)
    if members == 5:
        time.sleep(0.5)  # the workers take their first runs (a pool then waited for them to finish)
    running = len(session_members(proc.pid))
    left = left_after(proc, sig, within=3.0)
    assert left == [], f"{len(left)} of {running} processes still alive after 3 s ({left.timing()})"
    assert proc.returncode == rc
    with proc.stderr:
        err = proc.stderr.read()
    assert err.strip().splitlines()[-1] == f"antisway campaign: {'terminated' if rc == 143 else 'interrupted'}"
    assert "Traceback" not in err
    assert not (tmp_path / "o").exists() and _staging(tmp_path) == []


@pytest.mark.parametrize("entry, key", [
    ("m2 = -3", "distributions.m2"),
    ("m2 = {uniform = [-5, -1]}", "distributions.m2"),
    ("m2 = {normal = [1, 3]}", "distributions.m2"),
    ("noise_seed = -1", "distributions.noise_seed"),
    ("m2 = {uniform = [-1.7e308, 1.7e308]}", "distributions.m2"),
])
def test_a_value_out_of_range_is_refused_before_anything_is_written(tmp_path, capsys, entry, key):
    cfg = tmp_path / "c.toml"
    good = 'n = 2\ncontrollers = ["tde_lqr"]\nbase = "scenario1"\nduration = 1.0\n[distributions]\n'
    cfg.write_text(good + entry + "\n")
    out = tmp_path / "o"
    assert main(["campaign", str(cfg), "--out", str(out), "--workers", "1", "--no-figures", "--quiet"]) == 2
    err = capsys.readouterr().err
    assert len(err.strip().splitlines()) == 1 and key in err and "Traceback" not in err
    assert sorted(os.listdir(tmp_path)) == ["c.toml"]  # no journal, no staging folder, no output
    # the corrected file then runs, with or without --resume
    cfg.write_text(good + "m2 = {uniform = [4, 6]}\n")
    assert main(["campaign", str(cfg), "--out", str(out), "--workers", "1", "--no-figures", "--quiet"]) == 0
    assert main(["campaign", str(cfg), "--out", str(tmp_path / "p"), "--workers", "1", "--no-figures", "--quiet",
                 "--resume"]) == 0


def test_a_start_that_fails_leaves_a_journal_the_next_start_replaces(tmp_path, monkeypatch, capsys):
    from antisway.experiments import campaign as camp

    cfg = tmp_path / "c.toml"
    cfg.write_text('n = 2\ncontrollers = ["tde_lqr"]\nbase = "scenario1"\nduration = 1.0\n')
    out = tmp_path / "o"

    def broken(*a, **k):
        raise RuntimeError("a worker failed")

    monkeypatch.setattr(camp, "simulate_many", broken)
    with pytest.raises(RuntimeError):
        main(["campaign", str(cfg), "--out", str(out), "--workers", "1", "--no-figures", "--quiet"])
    assert not os.path.exists(str(out) + ".journal.jsonl")
    monkeypatch.undo()
    assert main(["campaign", str(cfg), "--out", str(out), "--workers", "1", "--no-figures", "--quiet"]) == 0


def test_a_journal_line_that_is_not_a_record_is_one_line_and_2(tmp_path, capsys):
    cfg = tmp_path / "c.toml"
    cfg.write_text('n = 2\ncontrollers = ["tde_lqr"]\nbase = "scenario1"\nduration = 1.0\n')
    out = tmp_path / "o"
    from antisway.experiments.campaign_config import load_campaign_config
    from antisway.experiments.campaign_journal import CampaignJournal

    CampaignJournal(str(out) + ".journal.jsonl", load_campaign_config(cfg), resume=False)
    with open(str(out) + ".journal.jsonl", "a") as fh:
        fh.write('{"foo": 1}\n')
    assert main(["campaign", str(cfg), "--out", str(out), "--resume", "--workers", "1", "--quiet"]) == 2
    err = capsys.readouterr().err
    assert len(err.strip().splitlines()) == 1 and "line 2" in err and "not a record" in err


def test_files_put_into_out_during_the_campaign_are_kept(tmp_path, monkeypatch, capsys):
    from antisway.experiments import campaign as camp

    cfg = tmp_path / "c.toml"
    cfg.write_text('n = 2\ncontrollers = ["tde_lqr"]\nbase = "scenario1"\nduration = 1.0\n')
    out = tmp_path / "o"
    real = camp.simulate_many

    def and_a_user_file(*a, **k):
        out.mkdir(exist_ok=True)
        (out / "notes.txt").write_text("mine")
        return real(*a, **k)

    monkeypatch.setattr(camp, "simulate_many", and_a_user_file)
    assert main(["campaign", str(cfg), "--out", str(out), "--workers", "1", "--no-figures", "--quiet"]) == 2
    assert "changed while the run went on" in capsys.readouterr().err
    assert sorted(os.listdir(out)) == ["notes.txt"] and (out / "notes.txt").read_text() == "mine"
    kept = [p for p in os.listdir(tmp_path) if p.startswith("o.new-")]
    assert len(kept) == 1 and json.loads((tmp_path / kept[0] / "summary.json").read_text())["n"] == 2


def test_a_campaign_name_with_markup_is_shown_as_text_in_summary_md(tmp_path):
    cfg = tmp_path / "c.toml"
    cfg.write_text('name = "<img src=x> # [a](b)"\nn = 1\ncontrollers = ["tde_lqr"]\nbase = "scenario1"\n'
                   'duration = 1.0\n')
    assert main(["campaign", str(cfg), "--out", str(tmp_path / "o"), "--workers", "1", "--no-figures", "--quiet"]) == 0
    md = (tmp_path / "o" / "summary.md").read_text()
    assert md.splitlines()[0] == r"# Campaign &lt;img src\=x&gt; \# \[a\]\(b\)"
    assert "<img" not in md


def test_a_signal_ends_a_local_dask_clusters_processes_within_3_s(tmp_path, own_session, dashboard_port_taken):
    cfg = tmp_path / "busy.toml"
    cfg.write_text(BUSY)
    proc = own_session(["campaign", str(cfg), "--out", str(tmp_path / "o"), "--scheduler", "local:2",
                                 "--no-figures"])
    line = ""
    while "runs (" not in line:  # the campaign's first message: the cluster is up, the runs go out
        line = proc.stderr.readline()
        assert line, "the command ended before the campaign started"
    time.sleep(0.5)  # the workers take their first runs
    running = len(session_members(proc.pid))
    left = left_after(proc, signal.SIGTERM, within=3.0)
    assert left == [], f"{len(left)} of {running} processes still alive after 3 s ({left.timing()})"
    with proc.stderr:
        err = proc.stderr.read()
    assert proc.returncode == 143 and err.strip().splitlines()[-1] == "antisway campaign: terminated"
    assert "Traceback" not in err


@pytest.mark.parametrize("sig, rc", [(signal.SIGTERM, 143), (signal.SIGINT, 130)])
def test_a_signal_while_a_local_dask_cluster_starts_is_a_clean_interruption(tmp_path, own_session,
                                                                              dashboard_port_taken, sig, rc):
    cfg = tmp_path / "busy.toml"
    cfg.write_text(BUSY)
    proc = own_session(["campaign", str(cfg), "--out", str(tmp_path / "o"), "--scheduler", "local:2",
                                 "--no-figures"])
    # 3: the command and the first worker processes; the cluster up holds 2 nannies and 2 workers
    wait_for_members(proc.pid, 3, proc)
    running = len(session_members(proc.pid))
    left = left_after(proc, sig, within=3.0)
    assert left == [], f"{len(left)} of {running} processes still alive after 3 s ({left.timing()})"
    with proc.stderr:
        err = proc.stderr.read()
    assert "runs (" not in err  # the campaign had not started
    assert "Traceback" not in err and "AssertionError" not in err
    assert proc.returncode == rc
    assert err.strip().splitlines()[-1] == f"antisway campaign: {'terminated' if rc == 143 else 'interrupted'}"


def test_an_interrupted_campaign_resumes_to_the_same_table(tmp_path, monkeypatch, capsys):
    cfg = tmp_path / "c.toml"
    cfg.write_text(TINY_CAMPAIGN)
    whole = tmp_path / "whole"
    assert main(["campaign", str(cfg), "--out", str(whole), "--workers", "1", "--no-figures", "--quiet"]) == 0
    assert not os.path.exists(str(whole) + ".journal.jsonl")

    from antisway.experiments import campaign as camp
    real, calls = camp.simulate_many, []

    def stop_at_the_second(*a, **k):
        calls.append(1)
        if len(calls) == 2:
            raise KeyboardInterrupt
        return real(*a, **k)

    out = tmp_path / "part"
    monkeypatch.setattr(camp, "simulate_many", stop_at_the_second)
    assert main(["campaign", str(cfg), "--out", str(out), "--workers", "1", "--no-figures", "--quiet"]) == 130
    journal = str(out) + ".journal.jsonl"
    lines = Path(journal).read_text().splitlines()
    assert len(lines) == 1 + 3 and all(json.loads(x)["controller"] == "asmc_tde" for x in lines[1:])
    assert not out.exists()
    monkeypatch.undo()
    # without --resume the journal is not overwritten
    assert main(["campaign", str(cfg), "--out", str(out), "--workers", "1", "--no-figures", "--quiet"]) == 2
    assert "--resume" in capsys.readouterr().err
    ran = []
    monkeypatch.setattr(camp, "simulate_many", lambda items, c, **k: (ran.append((len(items), c)), real(items, c, **k))[1])
    assert main(["campaign", str(cfg), "--out", str(out), "--workers", "1", "--no-figures", "--quiet", "--resume"]) == 0
    assert ran == [(3, "tde_lqr")]  # only the runs the journal did not hold
    assert (out / "runs.csv").read_text() == (whole / "runs.csv").read_text()
    assert not os.path.exists(journal)


def test_a_journal_of_another_configuration_is_refused(tmp_path, capsys):
    cfg = tmp_path / "c.toml"
    cfg.write_text(TINY_CAMPAIGN)
    out = tmp_path / "o"
    (tmp_path / "o.journal.jsonl").write_text(json.dumps({"journal": "antisway campaign", "fingerprint": "x"}) + "\n")
    assert main(["campaign", str(cfg), "--out", str(out), "--resume", "--quiet"]) == 2
    assert "another campaign configuration" in capsys.readouterr().err
