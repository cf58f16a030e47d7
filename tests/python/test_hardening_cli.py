"""Issue 13 (hardening), items 8-13 and 16-17: signals, output folders, campaigns that resume,
exit codes, argument ranges, the bounded post-processing, the messages (docs/reliability.md, 7)."""

from __future__ import annotations

import json
import os
import re
import signal
import subprocess
import sys
import time
from pathlib import Path

import pytest

import antisway
from antisway.cli import _build_parser, main
from antisway.experiments import reproduce

REPO = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
VERBS = (["run"], ["demo"], ["tune"], ["campaign"], ["analyze"], ["analyze", "zero-dynamics"],
         ["analyze", "closed-loop"], ["analyze", "gain-grid"], ["analyze", "alias"], ["analyze", "sweep"])


def short_file(tmp_path, duration=1.0, name="short", extra=""):
    p = tmp_path / f"{name}.toml"
    p.write_text(f'base = "scenario1"\nname = "{name}"\nduration = {duration}\n{extra}')
    return str(p)


# -- 8. Ctrl-C -------------------------------------------------------------------------------------

def test_ctrl_c_stops_the_c_loop_promptly_with_one_line_and_130(tmp_path):
    sc = short_file(tmp_path, duration=2000.0, name="long")
    out = tmp_path / "o"
    # The child gets the default SIGINT disposition whatever the test runner inherited: a shell
    # without job control starts background jobs (`make test &`) with SIGINT ignored, and an
    # ignored SIGINT is inherited, so Python would install no KeyboardInterrupt handler.
    proc = subprocess.Popen([sys.executable, "-m", "antisway.cli", "run", sc, "--controllers", "asmc_tde",
                             "--out", str(out), "--no-figures"], stderr=subprocess.PIPE, text=True,
                            preexec_fn=lambda: signal.signal(signal.SIGINT, signal.SIG_DFL))
    line = ""
    while "output" not in line:  # the run's first message: the loop starts right after it
        line = proc.stderr.readline()
        assert line, "the process ended before the run started"
    time.sleep(0.5)
    t0 = time.monotonic()
    proc.send_signal(signal.SIGINT)
    rest = proc.communicate(timeout=30)[1]
    took = time.monotonic() - t0
    assert proc.returncode == 130
    assert rest.strip().splitlines()[-1] == "antisway run: interrupted" and "Traceback" not in rest
    assert took < 5.0, f"{took:.1f} s from SIGINT to exit"  # the whole run takes about 6 s of C++ alone
    assert not out.exists() and not [p for p in os.listdir(tmp_path) if "staging" in p]


# -- 9. --out is one complete run or the previous one ---------------------------------------------

def test_an_interrupted_run_leaves_the_previous_output_whole(tmp_path, monkeypatch):
    out = tmp_path / "o"
    sc = short_file(tmp_path)
    assert main(["run", sc, "--controllers", "asmc_tde", "--out", str(out), "--no-figures", "--quiet"]) == 0
    before = {p: (out / p).read_bytes() for p in sorted(os.listdir(out))}
    assert "metrics.json" in before and "report.md" in before
    real = reproduce.write_json

    def write_then_stop(path, doc):
        real(path, doc)
        raise KeyboardInterrupt  # after metrics.json of the new run, before report.md

    monkeypatch.setattr(reproduce, "write_json", write_then_stop)
    assert main(["run", short_file(tmp_path, duration=2.0), "--controllers", "asmc_tde", "--out", str(out),
                 "--no-figures", "--quiet"]) == 130
    assert {p: (out / p).read_bytes() for p in sorted(os.listdir(out))} == before
    assert not [p for p in os.listdir(tmp_path) if "staging" in p or ".old-" in p]  # nothing half-written left


def test_a_finished_run_replaces_the_folder_whole(tmp_path, capsys):
    out = tmp_path / "o"
    argv = ["run", short_file(tmp_path), "--controllers", "asmc_tde", "--out", str(out), "--no-figures", "--quiet"]
    assert main(argv) == 0
    (out / "stale.png").write_text("from an older run")
    assert main(argv) == 0
    assert not (out / "stale.png").exists() and (out / "report.md").exists()
    assert oct(out.stat().st_mode & 0o777) != oct(0o700)  # the staging folder's mode did not survive
    # a folder of other files is never replaced: refused before any work
    docs = tmp_path / "documents"
    docs.mkdir()
    (docs / "letter.txt").write_text("mine")
    assert main(argv[:5] + [str(docs), "--quiet"]) == 2
    assert "holds no previous output (no metrics.json)" in capsys.readouterr().err
    assert os.listdir(docs) == ["letter.txt"]


# -- 10. campaigns keep every finished run and resume ----------------------------------------------

CAMPAIGN = """name = "tiny"
n = 3
seed = 5
controllers = ["asmc_tde", "tde_lqr"]
base = "scenario1"
duration = 1.0
[distributions]
m2 = {uniform = [4.0, 6.0]}
"""


def test_an_interrupted_campaign_resumes_to_the_same_table(tmp_path, monkeypatch, capsys):
    cfg = tmp_path / "c.toml"
    cfg.write_text(CAMPAIGN)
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
    cfg.write_text(CAMPAIGN)
    out = tmp_path / "o"
    (tmp_path / "o.journal.jsonl").write_text(json.dumps({"journal": "antisway campaign", "fingerprint": "x"}) + "\n")
    assert main(["campaign", str(cfg), "--out", str(out), "--resume", "--quiet"]) == 2
    assert "another campaign configuration" in capsys.readouterr().err


# -- 11. an unusable --out fails first -----------------------------------------------------------

@pytest.mark.parametrize("verb", ["run", "campaign", "tune"])
def test_an_unusable_out_fails_before_any_work_with_one_line(tmp_path, monkeypatch, capsys, verb):
    blocker = tmp_path / "file"
    blocker.write_text("not a folder")
    monkeypatch.setattr(reproduce, "run_controllers", lambda *a, **k: pytest.fail("ran before checking --out"))
    from antisway.cli import tune as tune_cli
    monkeypatch.setattr(tune_cli, "tune", lambda *a, **k: pytest.fail("ran before checking --out"))
    cfg = tmp_path / "c.toml"
    cfg.write_text(CAMPAIGN)
    for out in (blocker, blocker / "sub"):
        argv = {"run": ["run", short_file(tmp_path), "--out", str(out)],
                "campaign": ["campaign", str(cfg), "--out", str(out)],
                "tune": ["tune", "asmc_tde", "--out", str(out / "t.toml")]}[verb]
        assert main(argv + ["--quiet"]) == 2
        err = capsys.readouterr().err.strip().splitlines()
        assert len(err) == 1 and "cannot write there" in err[0] and "Traceback" not in err[0]


# -- 12. a failed run exits non-zero ----------------------------------------------------------------

def test_a_diverged_run_exits_1_and_names_it_unless_allowed(tmp_path, capsys):
    # A goal 900 m away in 2 s: the force needed swings the load past the divergence angle.
    far = short_file(tmp_path, duration=3.0, name="far",
                     extra="[[reference.moves]]\nat = 0.0\ngoal = [900.0, 900.0]\nduration = [2.0, 2.0]\n")
    argv = ["run", far, "--controllers", "asmc_tde", "--out", str(tmp_path / "o"), "--no-figures", "--quiet"]
    assert main(argv) == 1
    err = capsys.readouterr().err
    assert "antisway run: asmc_tde failed: diverged" in err
    assert (tmp_path / "o" / "report.md").exists()  # the files are written either way
    assert main(argv + ["--allow-failures"]) == 0


# -- 13. every argument checked, its range in --help ------------------------------------------------

@pytest.mark.parametrize("argv", [
    ["demo", "--dt", "0"], ["demo", "--dt", "nan"], ["demo", "--dt", "-0.001"], ["demo", "--dt", "1"],
    ["demo", "--duration", "inf"], ["campaign", "c.toml", "--out", "o", "--workers", "-3"],
    ["campaign", "c.toml", "--out", "o", "--workers", "100000"], ["campaign", "c.toml", "--out", "o", "--n", "100000000"],
    ["tune", "asmc_tde", "--sigma", "0"], ["tune", "asmc_tde", "--popsize", "3"], ["tune", "asmc_tde", "--seed", "-1"],
    ["tune", "asmc_tde", "--duration", "-1"], ["tune", "asmc_tde", "--workers", "0"],
    ["analyze", "gain-grid", "--workers", "0"],
])
def test_out_of_range_arguments_are_refused_by_the_parser(argv, capsys):
    with pytest.raises(SystemExit) as e:
        main(argv)
    assert e.value.code == 2
    assert "expected" in capsys.readouterr().err


def test_work_that_the_arguments_make_too_long_is_refused(capsys):
    assert main(["demo", "--duration", "1e5", "--dt", "1e-9"]) == 2
    assert "RK4 steps, more than" in capsys.readouterr().err
    assert main(["analyze", "sweep", "damping", "--values", "0.1,nan"]) == 2
    assert main(["analyze", "sweep", "damping", "--values", ",".join(["0.1"] * 101)]) == 2
    assert "at most 100 finite numbers" in capsys.readouterr().err
    assert main(["tune", "asmc_tde", "--budget", "8"]) == 2  # below one generation (1 + 10)
    assert "at least 1 + the population (11" in capsys.readouterr().err
    with pytest.raises(ValueError, match="sigma0"):
        antisway.experiments.tuning.tune("asmc_tde", ["scenario1"], budget=2, sigma0=0.0)
    with pytest.raises(ValueError, match="population_size"):
        antisway.experiments.tuning.tune("asmc_tde", ["scenario1"], budget=2, population_size=3)


def test_help_states_the_ranges(capsys):
    for argv, want in ((["demo"], "(0, 0.01]"), (["campaign"], "[1, 256]"), (["campaign"], "[1, 100000]"),
                       (["tune"], "(0, 10]"), (["tune"], "[4, 1000]")):
        with pytest.raises(SystemExit):
            main(argv + ["--help"])
        assert want in capsys.readouterr().out, (argv, want)


# -- 16. the TDE-LQR post-processing is bounded ----------------------------------------------------

def test_the_swing_decay_measurement_is_bounded(monkeypatch):
    from antisway import analysis
    seen = []
    real = analysis.simulate
    monkeypatch.setattr(analysis, "simulate", lambda sc, c: (seen.append(sc.duration), real(sc.replace(duration=5.0), c))[1])
    analysis.measured_swing_decay(antisway.scenario1().replace(duration=2000.0), "tde_lqr")
    assert seen == [60.0]
    analysis.measured_swing_decay(antisway.scenario1().replace(duration=20.0), "tde_lqr")
    assert seen == [60.0, 20.0]


# -- 17. messages ---------------------------------------------------------------------------------

@pytest.mark.parametrize("argv", [[]] + list(VERBS))
def test_help_has_no_restructuredtext_markup(argv, capsys):
    with pytest.raises(SystemExit):
        main(argv + ["--help"])
    text = capsys.readouterr().out
    assert "``" not in text and not re.search(r":(mod|func|class|data|meth):", text), text
    assert "python/antisway" not in text  # no pointer into the source


def test_version(capsys):
    with pytest.raises(SystemExit) as e:
        main(["--version"])
    assert e.value.code == 0 and capsys.readouterr().out.strip() == f"antisway {antisway.__version__}"


def test_scenario_file_header_cites_what_exists():
    header = antisway.scenario1().to_toml().splitlines()[0]
    for path in re.findall(r"docs/[\w./-]+\.md", header):
        assert os.path.exists(os.path.join(REPO, path)), path
    assert "load_scenario" in header and antisway.load_scenario.__doc__


def test_claims_only_for_the_paper_scenarios(tmp_path):
    own = antisway.scenario1().replace(name="own", duration=2.0, plant=antisway.CraneParams(m2=9.0))
    res = reproduce.run_controllers(own, ["asmc_tde", "smc_sac_plain"])
    ev = reproduce.evaluate_run(own, res)
    assert ev.claims == []
    names = reproduce.write_run(tmp_path, own, res, ev, "antisway run own.toml", figures=False)
    assert "report.md" in names
    assert "Not applicable: the claims C1-C14" in (tmp_path / "report.md").read_text()
    assert reproduce.is_paper_scenario(antisway.scenario1()) and reproduce.is_paper_scenario(antisway.scenario2())
    assert not reproduce.is_paper_scenario(antisway.scenario1().replace(duration=2.0))


def test_the_cli_parser_accepts_or_exits_cleanly_on_fuzz_like_input():
    """What fuzz/fuzz_cli.py checks at length, here on a few hand-picked lists."""
    for argv in (["run"], ["demo", "--dt", "1e308"], ["tune", "--budget"], ["campaign", "--n", "x"], ["\x00"],
                 ["analyze", "sweep", "nosuch"], ["demo", "--duration", "-inf"]):
        with pytest.raises(SystemExit) as e:
            _build_parser().parse_args(argv)
        assert e.value.code == 2
