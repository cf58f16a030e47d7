"""``antisway run``: the exit status names every failed run; every output path is checked before
the work; SIGTERM leaves no staging folder; files put into --out meanwhile are never deleted."""

from __future__ import annotations

import os
import signal
import subprocess
import sys
import time

import pytest

from _cli_files import short_file
from antisway.cli import main
from antisway.experiments import reproduce


def scenario_file(tmp_path, name, extra="", duration=3.0):
    p = tmp_path / f"{name}.toml"
    p.write_text(f'base = "scenario1"\nname = "{name}"\nduration = {duration}\n{extra}')
    return str(p)


def _run(argv, tmp_path):
    return main(["run", *argv, "--out", str(tmp_path / "o"), "--no-figures", "--quiet"])


# -- exit status: 1 when any run failed, whichever --------------------------------------------------

@pytest.mark.parametrize("order", ["asmc_tde,tde_lqr", "tde_lqr,asmc_tde", "tde_lqr,asmc_tde,smc_sac"])
def test_one_diverged_controller_of_several_exits_1_and_is_named(tmp_path, capsys, order):
    wild = scenario_file(tmp_path, "wild", "[gains.asmc_tde]\nK = [1e6, 1e6]\n")  # ASMC-TDE alone diverges
    assert _run([wild, "--controllers", order], tmp_path) == 1
    err = capsys.readouterr().err
    failed = [ln for ln in err.splitlines() if " failed: " in ln]
    assert failed == ["antisway run: asmc_tde failed: " + failed[0].split("failed: ", 1)[1]]
    assert "diverged" in failed[0]
    assert _run([wild, "--controllers", order, "--allow-failures"], tmp_path) == 0


@pytest.mark.parametrize("order", ["tde_lqr,asmc_tde", "asmc_tde,tde_lqr"])
def test_a_completed_run_with_faulty_samples_exits_1_and_is_named(tmp_path, capsys, order):
    # TDE-LQR calls every swing rate above 0.01 rad/s implausible: it completes, with faulty samples
    rate = scenario_file(tmp_path, "rate", "[gains.tde_lqr.faults]\nmax_abs_rate = 0.01\n")
    assert _run([rate, "--controllers", order], tmp_path) == 1
    failed = [ln for ln in capsys.readouterr().err.splitlines() if " failed: " in ln]
    assert len(failed) == 1 and failed[0].startswith("antisway run: tde_lqr failed: completed (")
    assert "faulty samples)" in failed[0]
    assert _run([rate, "--controllers", order, "--allow-failures"], tmp_path) == 0


def test_every_controller_fine_exits_0(tmp_path, capsys):
    assert _run([scenario_file(tmp_path, "fine", duration=1.0), "--controllers", "asmc_tde,tde_lqr"], tmp_path) == 0
    assert " failed: " not in capsys.readouterr().err


# -- every output path checked before the work ------------------------------------------------------

@pytest.mark.parametrize("where, why", [("/proc/x.gif", "cannot write into /proc"),
                                        ("{tmp}/no/such/x.gif", "does not exist"),
                                        ("{tmp}/adir.gif", "is a folder")])
def test_an_animation_path_that_cannot_be_written_fails_before_the_run(tmp_path, monkeypatch, capsys, where, why):
    (tmp_path / "adir.gif").mkdir()
    monkeypatch.setattr(reproduce, "run_controllers", lambda *a, **k: pytest.fail("ran before checking --animate"))
    from antisway.cli import run as run_cli

    monkeypatch.setattr(run_cli, "run_controllers", lambda *a, **k: pytest.fail("ran before checking --animate"))
    argv = [scenario_file(tmp_path, "short", duration=1.0), "--controllers", "asmc_tde",
            "--animate", where.format(tmp=tmp_path)]
    assert _run(argv, tmp_path) == 2
    err = capsys.readouterr().err
    assert len(err.strip().splitlines()) == 1 and why in err and "Traceback" not in err
    assert not (tmp_path / "o").exists()


def test_an_out_that_is_a_symbolic_link_is_refused(tmp_path, capsys):
    (tmp_path / "real").mkdir()
    os.symlink(tmp_path / "real", tmp_path / "o")
    assert _run([scenario_file(tmp_path, "short", duration=1.0), "--controllers", "asmc_tde"], tmp_path) == 2
    assert "symbolic link" in capsys.readouterr().err
    assert os.path.islink(tmp_path / "o") and os.listdir(tmp_path / "real") == []


# -- the swap never deletes what it did not see -----------------------------------------------------

def test_files_put_into_out_during_the_run_are_kept_and_the_run_is_set_aside(tmp_path, monkeypatch, capsys):
    out = tmp_path / "o"
    sc = scenario_file(tmp_path, "short", duration=1.0)
    assert _run([sc, "--controllers", "asmc_tde"], tmp_path) == 0  # a previous output
    from antisway.cli import run as run_cli

    real = run_cli.run_controllers

    def and_a_user_file(*a, **k):
        (out / "notes.txt").write_text("mine")
        return real(*a, **k)

    monkeypatch.setattr(run_cli, "run_controllers", and_a_user_file)
    assert _run([sc, "--controllers", "asmc_tde"], tmp_path) == 2
    err = capsys.readouterr().err
    assert len(err.strip().splitlines()) == 1 and "changed while the run went on" in err
    assert (out / "notes.txt").read_text() == "mine" and (out / "metrics.json").exists()
    kept = [p for p in os.listdir(tmp_path) if p.startswith("o.new-")]
    assert len(kept) == 1 and (tmp_path / kept[0] / "metrics.json").exists()
    assert kept[0] in err


# -- SIGTERM ----------------------------------------------------------------------------------------

def test_sigterm_during_a_run_leaves_no_staging_folder_and_the_previous_output(tmp_path):
    out = tmp_path / "o"
    assert _run([scenario_file(tmp_path, "short", duration=1.0), "--controllers", "asmc_tde"], tmp_path) == 0
    before = {p: (out / p).read_bytes() for p in sorted(os.listdir(out))}
    long = scenario_file(tmp_path, "long", duration=2000.0)
    proc = subprocess.Popen([sys.executable, "-m", "antisway.cli", "run", long, "--controllers", "asmc_tde",
                             "--out", str(out), "--no-figures"], stderr=subprocess.PIPE, text=True)
    with proc.stderr:
        line = ""
        while "output" not in line:  # the run's first message: the loop starts right after it
            line = proc.stderr.readline()
            assert line, "the process ended before the run started"
        assert [p for p in os.listdir(tmp_path) if ".staging-" in p]  # the staging folder exists now
        time.sleep(0.3)
        proc.send_signal(signal.SIGTERM)
        rest = proc.stderr.read()
    assert proc.wait(timeout=30) == 143
    assert rest.strip().splitlines()[-1] == "antisway run: terminated" and "Traceback" not in rest
    assert [p for p in os.listdir(tmp_path) if ".staging-" in p or ".old-" in p] == []
    assert {p: (out / p).read_bytes() for p in sorted(os.listdir(out))} == before


# -- text from the scenario file is rendered as text --------------------------------------------

def test_a_description_with_markdown_and_html_is_shown_as_text_in_report_md(tmp_path):
    desc = "<script>alert(1)</script>\\n# pwned\\n![x](http://example.com/x.png) [a](javascript:x) | cell |"
    sc = scenario_file(tmp_path, "hostile", f'description = "{desc}"\n', duration=1.0)
    assert _run([sc, "--controllers", "asmc_tde"], tmp_path) == 0
    report = (tmp_path / "o" / "report.md").read_text()
    assert "<script>" not in report and "&lt;script&gt;" in report
    assert not any(ln.startswith("# pwned") for ln in report.splitlines())
    assert "![x](" not in report and "](javascript" not in report
    assert report.splitlines()[0] == "# antisway run: hostile"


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


# -- a fault is never a success, the new measures, crane presets as scenarios ---------------------

def test_a_faulted_run_is_named_faulted_in_stderr_and_metrics_json(tmp_path, capsys):
    import json

    rate = scenario_file(tmp_path, "rate", "[gains.tde_lqr.faults]\nmax_abs_rate = 0.01\n")
    assert _run([rate, "--controllers", "tde_lqr"], tmp_path) == 1
    failed = [ln for ln in capsys.readouterr().err.splitlines() if " failed: " in ln]
    assert failed[0].startswith("antisway run: tde_lqr failed: completed (faulted: the controller's fault latched at t = ")
    entry = json.loads((tmp_path / "o" / "metrics.json").read_text())["controllers"]["tde_lqr"]
    assert entry["status"] == "faulted" and entry["success"] is False
    assert "| tde_lqr | tde_lqr | faulted | **no** |" in (tmp_path / "o" / "report.md").read_text()


def test_settle_band_reaches_metrics_json(tmp_path):
    import json

    import antisway

    fine = scenario_file(tmp_path, "fine", duration=40.0)
    assert _run([fine, "--controllers", "tde_lqr", "--settle-band", "0.0002"], tmp_path) == 0
    entry = json.loads((tmp_path / "o" / "metrics.json").read_text())["controllers"]["tde_lqr"]
    m = antisway.simulate(fine, "tde_lqr").metrics(settle_band=0.0002)
    assert entry["settle_time_s"] == m.settle_time_s > 0.0 and m.settle_band_m == 0.0002
    assert entry["settle_time_s"] != antisway.simulate(fine, "tde_lqr").metrics().settle_time_s  # 0.05 m default
    assert entry["max_force_step_N"] == list(m.max_force_step_N)
    assert entry["payload_position_error_m"] == m.payload_position_error_m


def test_a_settle_band_out_of_range_is_refused(tmp_path, capsys):
    with pytest.raises(SystemExit):
        _run(["scenario1", "--settle-band", "0"], tmp_path)
    assert "--settle-band" in capsys.readouterr().err


@pytest.mark.parametrize("crane", ["overhead_10t", "gantry_40t", "lab"])
def test_crane_preset_names_are_scenarios(crane):
    import antisway

    assert antisway.get_scenario(crane) == antisway.crane_scenario(crane)


def test_sensors_industrial_sizes_the_drive_for_the_scenarios_crane():
    import antisway
    from antisway.cli import _build_parser
    from antisway.cli import run as run_cli

    args = _build_parser().parse_args(["run", "overhead_10t", "--sensors", "industrial"])
    sc = run_cli._scenario_of(args)
    assert sc.actuator == antisway.crane_actuator_preset("industrial", sc.plant)
    assert sc.actuator != antisway.actuator_preset("industrial")  # not the lab's absolutes
    assert sc.estimator.nominal == sc.nominal and str(sc.estimator.kind) == "kalman"
    lab = run_cli._scenario_of(_build_parser().parse_args(["run", "scenario1", "--sensors", "industrial"]))
    assert lab.actuator == antisway.actuator_preset("industrial")  # the lab's drive is the preset itself


def test_a_crane_preset_runs_from_the_command_line(tmp_path):
    import json

    assert main(["run", "overhead_10t", "--controllers", "tde_lqr", "--out", str(tmp_path / "o"), "--no-figures",
                 "--quiet"]) == 0
    doc = json.loads((tmp_path / "o" / "metrics.json").read_text())
    assert doc["scenario"] == "overhead_10t" and doc["controllers"]["tde_lqr"]["status"] == "completed"


def test_a_run_under_a_sensing_chain_logs_each_controllers_estimator_figures(tmp_path, capsys):
    argv = ["run", short_file(tmp_path, duration=1.0), "--controllers", "asmc_tde,tde_lqr", "--sensors", "industrial",
            "--out", str(tmp_path / "o"), "--no-figures"]
    assert main(argv) == 0
    err = capsys.readouterr().err
    for name in ("asmc_tde", "tde_lqr"):
        lines = [ln for ln in err.splitlines() if f"{name}: estimator RMS error th3/th4 " in ln]
        assert len(lines) == 1 and " dropped readings, " in lines[0] and lines[0].endswith("latched: False"), err
