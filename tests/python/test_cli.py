"""The command line: ``antisway run`` writes every file (one module-scoped run, figures are
slow), metrics.json follows the schema, ``antisway analyze`` works, bad input exits with 2."""

from __future__ import annotations

import json
import math
import re
import subprocess
import sys

import numpy as np
import pytest

import antisway
from _cli_files import TINY_CAMPAIGN, short_file
from antisway.cli import _build_parser, main
from antisway.experiments import reproduce

INDEX_KEYS = {"ISE", "ITSE", "IAE", "ITAE"}
OUTPUT_KEYS = {"trolley_position", "hook_swing", "payload_swing"}
PAIR_KEYS = ("max_tracking_error_m", "residual_tracking_error_m", "force_peak_N", "force_rms_N", "chattering_N_per_s",
             "max_force_step_N")
VERBS = (["run"], ["demo"], ["tune"], ["campaign"], ["analyze"], ["analyze", "zero-dynamics"],
         ["analyze", "closed-loop"], ["analyze", "gain-grid"], ["analyze", "alias"], ["analyze", "sweep"])
SCALAR_KEYS = ("max_hook_swing_rad", "max_payload_swing_rad", "residual_payload_swing_rad", "payload_position_error_m")


@pytest.fixture(scope="module")
def run_dir(tmp_path_factory):
    out = tmp_path_factory.mktemp("scenario2")
    assert main(["run", "scenario2", "--out", str(out)]) == 0
    return out


def check_schema(doc, scenario, controllers):
    assert set(doc) == {"scenario", "controllers"}
    assert doc["scenario"] == scenario
    assert list(doc["controllers"]) == list(controllers)
    for entry in doc["controllers"].values():
        assert set(entry) == {"status", "success", "indices", "settle_time_s", *PAIR_KEYS, *SCALAR_KEYS}
        settle = entry["settle_time_s"]  # null (NaN): the payload does not stay within the band
        assert settle is None or (isinstance(settle, float) and 0.0 <= settle < math.inf)
        assert entry["status"] == "completed" and entry["success"] is True
        assert set(entry["indices"]) == OUTPUT_KEYS
        for idx in entry["indices"].values():
            assert set(idx) == INDEX_KEYS
            assert all(isinstance(v, float) and math.isfinite(v) and v >= 0 for v in idx.values())
        for k in PAIR_KEYS:
            assert isinstance(entry[k], list) and len(entry[k]) == 2
            assert all(isinstance(v, float) and math.isfinite(v) for v in entry[k])
        for k in SCALAR_KEYS:
            assert isinstance(entry[k], float) and math.isfinite(entry[k])


def test_run_writes_every_file(run_dir):
    names = {p.name for p in run_dir.iterdir()}
    expected = {"metrics.json", "details.json", "report.md", "scenario.toml", "positions.png", "hook.png",
                "payload.png", "force.png", "disturbance.png"}
    assert expected <= names
    assert not [n for n in names if n.startswith(".tmp-")]  # atomic writes left no temporary file
    for png in ("positions.png", "hook.png", "payload.png", "force.png", "disturbance.png"):
        data = (run_dir / png).read_bytes()
        assert data[:8] == b"\x89PNG\r\n\x1a\n" and len(data) > 10_000


def test_metrics_json_schema(run_dir):
    doc = json.loads((run_dir / "metrics.json").read_text())
    check_schema(doc, "scenario2", antisway.DEFAULT_CONTROLLERS)


def test_metrics_json_values_equal_the_api(run_dir):
    doc = json.loads((run_dir / "metrics.json").read_text())
    r = antisway.simulate("scenario2", "asmc_tde")
    assert doc["controllers"]["asmc_tde"] == r.metrics().to_json_dict()


def test_report_lists_tables_and_claims(run_dir):
    text = (run_dir / "report.md").read_text()
    for needle in ("Tables 2-3", "0.0077089", "0.25214", "smc_sac_model (ours)", "smc_sac_plain (ours)",
                   "Stability condition", "C1", "C14", "positions.png", "disturbance.png", "antisway run scenario2"):
        assert needle in text, needle
    assert "does not say which scenario" in text


def test_scenario_toml_reloads_equal(run_dir):
    assert antisway.load_scenario(run_dir / "scenario.toml") == antisway.scenario2()


def test_details_json(run_dir):
    d = json.loads((run_dir / "details.json").read_text())
    assert set(d["runs"]) == set(antisway.DEFAULT_CONTROLLERS)
    assert d["runs"]["asmc_tde"]["stability_condition"]["samples"] == 25001
    assert [c["id"] for c in d["claims"]] == [f"C{i}" for i in range(1, 16)]  # C15: section 5.1
    for c in d["claims"]:
        assert c["verdict"] in ("reproduces", "does not reproduce", "partly", "n/a")


def test_controller_names_as_given(tmp_path, capsys):
    assert main(["run", "scenario1", "--controllers", "asmc_tde,smc_sac", "--out", str(tmp_path), "--no-figures",
                 "--quiet"]) == 0
    doc = json.loads((tmp_path / "metrics.json").read_text())
    check_schema(doc, "scenario1", ["asmc_tde", "smc_sac"])
    assert not list(tmp_path.glob("*.png"))
    assert capsys.readouterr().err == ""


def test_run_shows_progress(tmp_path, capsys):
    p = tmp_path / "short.toml"
    p.write_text('base = "scenario1"\nname = "short"\nduration = 2.0\n', encoding="utf-8")
    assert main(["run", str(p), "--controllers", "asmc_tde", "--out", str(tmp_path / "o"), "--no-figures"]) == 0
    err = capsys.readouterr().err
    assert "[1/1] asmc_tde" in err and "wrote report.md" in err
    assert json.loads((tmp_path / "o" / "metrics.json").read_text())["scenario"] == "short"


def test_run_rejects_bad_input(tmp_path, capsys):
    p = tmp_path / "bad.toml"
    p.write_text("[plant]\nm2 = -1\n", encoding="utf-8")
    assert main(["run", str(p), "--out", str(tmp_path / "o")]) == 2
    err = capsys.readouterr().err
    assert "bad.toml: plant.m2: must be in (0, 1e+06]" in err
    with pytest.raises(SystemExit) as e:
        main(["run", "scenario1", "--controllers", "asmc_tde,pid"])
    assert e.value.code == 2
    assert main(["run", "nosuchscenario"]) == 2


def test_analyze_zero_dynamics(capsys):
    assert main(["analyze", "zero-dynamics"]) == 0
    out = capsys.readouterr().out
    assert "eigenvalues" in out and "open left half-plane: yes" in out
    assert main(["analyze", "zero-dynamics", "--params", "d_1=0", "d_2=0", "d_3=0", "d_4=0"]) == 0
    assert "open left half-plane: no" in capsys.readouterr().out
    assert main(["analyze", "zero-dynamics", "--scenario", "scenario2", "--json"]) == 0
    doc = json.loads(capsys.readouterr().out)
    assert doc["params"]["m2"] == 6.0 and doc["l1n"] == 1.0
    B = np.array(doc["B"])
    assert B.shape == (8, 8)
    np.testing.assert_allclose(B, antisway.zero_dynamics_matrix(antisway.scenario2().plant, 1.0, 0.2))
    ev = np.linalg.eigvals(B)
    assert doc["open_left_half_plane"] == bool(np.all(ev.real < 0))
    assert main(["analyze", "zero-dynamics", "--params", "m2=-1"]) == 2
    assert main(["analyze", "zero-dynamics", "--params", "mass=3"]) == 2


def test_demo_still_works(capsys):
    assert main(["demo", "--duration", "0.1", "--dt", "0.001"]) == 0
    assert "max |E - E0|" in capsys.readouterr().out


def test_report_has_the_tde_lqr_section(run_dir):
    text = (run_dir / "report.md").read_text()
    for needle in ("## Beyond the paper: TDE-LQR", "### Closed-loop eigenvalues", "ASMC-TDE zero dynamics",
                   "residual payload swing", "tde_lqr (ours)", "Slowest decay measured"):
        assert needle in text, needle
    d = json.loads((run_dir / "details.json").read_text())
    assert [t["verdict"] for t in d["targets"]] == ["pass"] * len(d["targets"])
    assert d["closed_loop"]["tde_lqr_slowest"] < 10 * d["closed_loop"]["zero_dynamics_slowest"]
    assert set(d["closed_loop"]["measured_decay"]) == {"asmc_tde", "tde_lqr"}


def test_run_shows_target_verdicts(tmp_path, capsys):
    assert main(["run", "scenario1", "--controllers", "asmc_tde,tde_lqr", "--out", str(tmp_path), "--no-figures"]) == 0
    err = capsys.readouterr().err
    assert "TDE-LQR T1 pass" in err and " fail" not in err


def test_analyze_closed_loop(capsys):
    assert main(["analyze", "closed-loop", "--no-measure"]) == 0
    out = capsys.readouterr().out
    assert "Phi - G K" in out and "zero dynamics" in out and "slowest real part: TDE-LQR -1.2414" in out
    assert main(["analyze", "closed-loop", "--scenario", "scenario2", "--json"]) == 0
    doc = json.loads(capsys.readouterr().out)
    assert doc["scenario"] == "scenario2" and doc["ratio"] > 10
    assert [m["controller"] for m in doc["measured_decay"]] == ["asmc_tde", "tde_lqr"]
    assert main(["analyze", "closed-loop", "--scenario", "nosuch"]) == 2


def test_tune_writes_a_file_that_run_accepts(tmp_path, capsys):
    out = tmp_path / "tuned.toml"
    assert main(["tune", "tde_lqr", "--scenarios", "scenario1,scenario2", "--duration", "1", "--budget", "5",
                 "--popsize", "4", "--workers", "1", "--out", str(out)]) == 0
    cap = capsys.readouterr()
    assert "best cost" in cap.out and "start (the scenario's gains)" in cap.err
    assert (tmp_path / "tuned.history.csv").exists() and (tmp_path / "tuned.json").exists()
    doc = json.loads((tmp_path / "tuned.json").read_text())
    assert doc["evaluations"] == 5 and doc["scenarios"] == ["scenario1", "scenario2"]
    assert antisway.load_scenario(out).gains["tde_lqr"]["Q"] == doc["best_gains"]["Q"]
    assert main(["run", str(out), "--controllers", "tde_lqr", "--out", str(tmp_path / "r"), "--no-figures",
                 "--quiet"]) == 0
    with pytest.raises(SystemExit) as e:  # the parser checks the range now
        main(["tune", "tde_lqr", "--budget", "0"])
    assert e.value.code == 2


def test_run_takes_gains_from_a_file(tmp_path):
    g = tmp_path / "g.toml"
    g.write_text('base = "scenario1"\n[gains.asmc_tde]\nLambda = [3.0, 4.0]\n', encoding="utf-8")
    assert main(["run", "scenario2", "--gains", str(g), "--controllers", "asmc_tde", "--out", str(tmp_path / "o"),
                 "--no-figures", "--quiet"]) == 0
    d = json.loads((tmp_path / "o" / "details.json").read_text())
    assert d["scenario"]["name"] == "scenario2" and d["scenario"]["plant"]["m2"] == 6.0
    assert d["scenario"]["gains"]["asmc_tde"]["Lambda"] == [3.0, 4.0]
    assert d["scenario"]["gains"]["tde_lqr"] == antisway.scenario2().gains["tde_lqr"]
    g.write_text('[gains.asmc_tde]\nLambda = [-3.0, 4.0]\n', encoding="utf-8")
    assert main(["run", "scenario2", "--gains", str(g), "--out", str(tmp_path / "o")]) == 2


def test_campaign_cli(tmp_path, capsys):
    cfg = tmp_path / "c.toml"
    cfg.write_text('n = 2\nseed = 5\ncontrollers = ["asmc_tde", "tde_lqr"]\nbase = "scenario1"\nduration = 1.0\n',
                   encoding="utf-8")
    assert main(["campaign", str(cfg), "--out", str(tmp_path / "o"), "--workers", "1", "--no-figures"]) == 0
    cap = capsys.readouterr()
    assert "2/4 runs" in cap.err and "4/4 runs" in cap.err and "asmc_tde: 2 runs" in cap.out
    for n in ("runs.csv", "summary.json", "summary.md", "campaign.toml"):
        assert (tmp_path / "o" / n).exists()
    assert main(["campaign", str(tmp_path / "o" / "campaign.toml"), "--n", "1", "--out", str(tmp_path / "p"),
                 "--workers", "1", "--no-figures", "--quiet"]) == 0
    assert json.loads((tmp_path / "p" / "summary.json").read_text())["n"] == 1
    cfg.write_text("n = 2\n[distributions]\nm2 = {uniform = [5, 1]}\n", encoding="utf-8")
    assert main(["campaign", str(cfg), "--out", str(tmp_path / "q")]) == 2
    assert "c.toml: distributions.m2.uniform: needs a < b" in capsys.readouterr().err


def test_campaign_on_a_dask_scheduler(tmp_path, capsys, dashboard_port_taken):
    cfg = tmp_path / "c.toml"
    cfg.write_text('n = 2\ncontrollers = ["tde_lqr"]\nbase = "scenario2"\nduration = 1.0\n', encoding="utf-8")
    assert main(["campaign", str(cfg), "--out", str(tmp_path / "d"), "--scheduler", "local:2", "--no-figures",
                 "--quiet"]) == 0
    assert "dask.distributed scheduler" in capsys.readouterr().out
    assert main(["campaign", str(cfg), "--out", str(tmp_path / "s"), "--workers", "1", "--no-figures", "--quiet"]) == 0
    assert (tmp_path / "d" / "runs.csv").read_text() == (tmp_path / "s" / "runs.csv").read_text()


def test_run_writes_the_swing_envelope(run_dir):
    assert (run_dir / "swing.png").read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    assert "swing.png" in (run_dir / "report.md").read_text()


def test_run_writes_the_path_spectrum_and_loop_figures(run_dir):
    # The payload seen from above, the force spectra and (TDE-LQR ran) its Bode/Nyquist figure.
    report = (run_dir / "report.md").read_text()
    for png in ("path.png", "spectrum.png", "loop.png"):
        assert (run_dir / png).read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
        assert png in report


@pytest.mark.parametrize("verb", ["run", "campaign", "tune"])
def test_an_unusable_out_fails_before_any_work_with_one_line(tmp_path, monkeypatch, capsys, verb):
    blocker = tmp_path / "file"
    blocker.write_text("not a folder")
    monkeypatch.setattr(reproduce, "run_controllers", lambda *a, **k: pytest.fail("ran before checking --out"))
    from antisway.cli import tune as tune_cli
    monkeypatch.setattr(tune_cli, "tune", lambda *a, **k: pytest.fail("ran before checking --out"))
    cfg = tmp_path / "c.toml"
    cfg.write_text(TINY_CAMPAIGN)
    for out in (blocker, blocker / "sub"):
        argv = {"run": ["run", short_file(tmp_path), "--out", str(out)],
                "campaign": ["campaign", str(cfg), "--out", str(out)],
                "tune": ["tune", "asmc_tde", "--out", str(out / "t.toml")]}[verb]
        assert main(argv + ["--quiet"]) == 2
        err = capsys.readouterr().err.strip().splitlines()
        assert len(err) == 1 and "cannot write there" in err[0] and "Traceback" not in err[0]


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


def test_the_cli_parser_accepts_or_exits_cleanly_on_fuzz_like_input():
    """What fuzz/fuzz_cli.py checks at length, here on a few hand-picked lists."""
    for argv in (["run"], ["demo", "--dt", "1e308"], ["tune", "--budget"], ["campaign", "--n", "x"], ["\x00"],
                 ["analyze", "sweep", "nosuch"], ["demo", "--duration", "-inf"]):
        with pytest.raises(SystemExit) as e:
            _build_parser().parse_args(argv)
        assert e.value.code == 2


@pytest.mark.parametrize(
    "argv",
    [
        ["run", "scenario3"],
        ["run", "scenario1", "--controllers", "asmc_tde,pid"],
        ["run", "scenario1", "--controllers", ""],
        ["analyze", "zero-dynamics", "--params", "m2=-1"],
        ["analyze", "zero-dynamics", "--params", "m2"],
    ],
)
def test_cli_refuses_bad_flags_before_running(tmp_path, argv):
    out = subprocess.run([sys.executable, "-m", "antisway.cli", *argv, *(["--out", str(tmp_path / "o")] if argv[0] == "run" else [])],
                         capture_output=True, text=True)
    assert out.returncode != 0
    assert out.stderr.strip(), "the refusal must say why"
    assert not (tmp_path / "o" / "metrics.json").exists()


@pytest.mark.parametrize("text, message", [
    ("asmc_tde,asmc_tde", "argument --controllers: a controller is listed twice"),
    ("asmc_tde,nosuch", "argument --controllers: unknown controller 'nosuch' (known: "),
    (" , ", "argument --controllers: no controller given"),
])
def test_a_bad_controller_list_is_refused_with_what_is_wrong(text, message, capsys):
    # The user reads the reason on stderr; the run never starts.
    with pytest.raises(SystemExit) as e:
        main(["run", "scenario1", "--controllers", text])
    assert e.value.code == 2
    assert message in capsys.readouterr().err


# The options of every command as `--help` shows them: names, defaults, choices, metavars and
# help texts (not the formatting, which depends on the terminal). A changed option or help text
# changes the golden: regenerate it deliberately, after reading the help, with
#   .venv/bin/python tests/python/test_cli.py --update-options
def _options_golden_path():
    from pathlib import Path

    return Path(__file__).parent / "data" / "cli_options.json"


def _command_options(parser, path):
    import argparse

    subcommands, options = {}, []
    for a in parser._actions:
        if isinstance(a, argparse._SubParsersAction):
            helps = {c.dest: c.help for c in a._choices_actions}
            for name, sub in a.choices.items():
                subcommands[name] = helps.get(name)
                yield from _command_options(sub, path + [name])
        elif not isinstance(a, (argparse._HelpAction, argparse._VersionAction)):
            options.append({"option": a.option_strings or [a.dest], "default": repr(a.default), "const": repr(a.const),
                            "nargs": a.nargs, "choices": None if a.choices is None else list(a.choices),
                            "metavar": a.metavar, "required": a.required, "help": a.help})
    yield " ".join(path), {"description": parser.description, "subcommands": subcommands, "options": options}


def _options_text():
    return json.dumps(dict(_command_options(_build_parser(), ["antisway"])), indent=1) + "\n"


def test_every_commands_options_defaults_and_help_are_the_committed_ones():
    assert _options_text() == _options_golden_path().read_text()


if __name__ == "__main__" and sys.argv[1:] == ["--update-options"]:
    _options_golden_path().write_text(_options_text())
