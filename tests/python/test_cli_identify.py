"""``antisway identify``: the experiment file, a log identified into a scenario file that
``antisway design`` and ``antisway run`` load, and the refusals (exit 2, the reason on stderr)."""

from __future__ import annotations

import re

import pytest

import antisway
from antisway.cli import main as cli_main
from antisway.scenario_file import get_scenario


def test_the_experiment_of_a_preset_is_a_scenario_with_the_bumps(tmp_path, capsys):
    out = tmp_path / "experiment.toml"
    assert cli_main(["identify", "--experiment", "lab", "--out", str(out)]) == 0
    assert "--controllers pd --save" in capsys.readouterr().out
    sc = get_scenario(str(out))
    base = antisway.crane_scenario("lab")
    assert len(sc.moves) == 1 + 6 * 9 and sc.duration > base.duration and sc.plant == base.plant


def test_a_saved_run_is_identified_into_a_scenario_design_and_run_load(tmp_path, capsys):
    exp = tmp_path / "experiment.toml"
    assert cli_main(["identify", "--experiment", "lab", "--out", str(exp)]) == 0
    assert cli_main(["run", str(exp), "--controllers", "pd", "--save", "--out", str(tmp_path / "runs"), "--quiet"]) == 0
    crane = tmp_path / "crane.toml"
    assert cli_main(["identify", str(tmp_path / "runs" / "pd.npz"), "--out", str(crane), "--name", "lab_id"]) == 0
    printed = capsys.readouterr().out
    assert "l1 " in printed and "omega_fast" in printed and "wrote" in printed
    text = crane.read_text()
    assert "# antisway identify" in text and "+-" in text
    sc = get_scenario(str(crane))
    assert sc.name == "lab_id" and sc.plant == sc.nominal
    assert sc.plant.l1 == pytest.approx(1.0, rel=0.02)
    assert cli_main(["design", str(crane)]) == 0
    assert cli_main(["run", str(crane), "--controllers", "tde_lqr", "--out", str(tmp_path / "id_run"), "--quiet"]) == 0


@pytest.mark.parametrize("argv, message", [
    (["identify"], "either a LOG or --experiment"),
    (["identify", "a.npz", "--experiment", "lab"], "either a LOG or --experiment"),
    (["identify", "--experiment", "lab"], "--experiment needs --out"),
    (["identify", "missing.npz"], "no log file"),
    (["identify", "--experiment", "nowhere.toml", "--out", "x.toml"], "nowhere.toml"),
])
def test_bad_arguments_exit_2_with_the_reason(tmp_path, monkeypatch, capsys, argv, message):
    monkeypatch.chdir(tmp_path)
    assert cli_main(argv) == 2
    assert message in capsys.readouterr().err


def _log_frame(n: int = 200):
    """A log of the columns the reader takes (uniform time, positions, angles, forces)."""
    import numpy as np
    import pandas as pd

    t = np.arange(n) * 0.01
    return pd.DataFrame({"t": t, "x": 0.1 * t, "y": 0.0 * t, "th1": 0.01 * np.sin(t), "th3": 0.02 * np.sin(t),
                         "F_x": 10.0 + 0 * t, "F_y": 0.0 * t})


def _with(column: str, values):
    frame = _log_frame()
    frame[column] = values
    return frame


@pytest.mark.parametrize("case, make, message", [
    ("bool_x", lambda: _with("x", [True, False] * 100), "column x must hold numbers"),
    ("bool_angle", lambda: _with("th1", [True] * 200), "column th1 must hold numbers"),
    ("text_force", lambda: _with("F_x", ["abc"] * 200), "column F_x must hold numbers"),
    ("inf_force", lambda: _with("F_x", [float("inf")] * 200), "commanded force (F_x, F_y) must be finite or NaN"),
    ("wild_angle", lambda: _with("th3", [1e300] * 200), "swing angle (th1 .. th4) must be below pi/2"),
    ("angle_at_pi_2", lambda: _with("th1", [1.5707963267948966] * 200), "swing angle (th1 .. th4) must be below pi/2"),
    ("wild_position", lambda: _with("x", [5e3] * 200), "trolley position (x, y) must be within +-1000 m"),
])
def test_a_log_column_that_is_not_a_plausible_measurement_is_refused_naming_it(tmp_path, capsys, case, make, message):
    from antisway.identification import LogError, read_log

    path = tmp_path / f"{case}.csv"
    make().to_csv(path, index=False)
    with pytest.raises(LogError, match=re.escape(message)):
        read_log(path)
    assert cli_main(["identify", str(path)]) == 2
    err = capsys.readouterr().err
    assert err.startswith(f"antisway identify: {path}: ") and message in err and err.count("\n") == 1


def test_a_log_with_angles_not_measured_nan_is_read(tmp_path):
    from antisway.identification import read_log

    path = tmp_path / "nan_angle.csv"
    _with("th1", [float("nan")] * 200).to_csv(path, index=False)
    assert read_log(path).angles.shape == (200, 4)


@pytest.mark.parametrize("content", [b"", b"\xff\xfe\x00garbage\n\x00", b"t,x\n1,2,3,4\n5\n"])
def test_an_empty_or_unparsable_table_is_refused_naming_the_file(tmp_path, capsys, content):
    path = tmp_path / "log.csv"
    path.write_bytes(content)
    assert cli_main(["identify", str(path)]) == 2
    err = capsys.readouterr().err
    assert err.startswith(f"antisway identify: {path}: ") and err.count("\n") == 1


def test_a_log_over_the_size_cap_is_refused_before_it_is_read(tmp_path):
    from antisway.identification import LogError, read_log
    from antisway.identification.log import MAX_LOG_FILE_BYTES

    path = tmp_path / "huge.csv"
    with open(path, "wb") as fh:  # sparse: no disk used (read whole, the base commit took 127 s and 7.7 GB)
        fh.truncate(MAX_LOG_FILE_BYTES + 1)
    with pytest.raises(LogError, match="over the"):
        read_log(path)


@pytest.mark.parametrize("g", ["nan", "inf", "-9.8", "0", "1000", "1e400"])
def test_a_gravity_outside_the_crane_field_range_exits_2_before_any_work(tmp_path, capsys, g):
    path = tmp_path / "log.csv"
    _log_frame().to_csv(path, index=False)
    assert cli_main(["identify", str(path), f"--g={g}", "--out", str(tmp_path / "crane.toml")]) == 2
    err = capsys.readouterr().err
    assert "g must be in (0, 100] and finite" in err and err.count("\n") == 1
    assert not (tmp_path / "crane.toml").exists()


@pytest.mark.parametrize("g", [True, "9.8", 9.8j])
def test_a_gravity_that_is_not_a_real_number_is_refused(tmp_path, g):
    from antisway.identification import LogError, read_log

    path = tmp_path / "log.csv"
    _log_frame().to_csv(path, index=False)
    with pytest.raises(LogError, match="g must be a real number"):
        read_log(path, g=g)


def test_an_out_that_is_the_log_itself_is_refused_and_the_log_kept(tmp_path, capsys):
    path = tmp_path / "log.csv"
    _log_frame().to_csv(path, index=False)
    before = path.read_bytes()
    assert cli_main(["identify", str(path), "--out", str(path)]) == 2
    err = capsys.readouterr().err
    assert f"is the input {path}" in err and err.count("\n") == 1
    assert path.read_bytes() == before


def test_an_out_that_is_the_experiments_scenario_file_is_refused(tmp_path, capsys):
    scenario = tmp_path / "crane.toml"
    scenario.write_text('name = "crane"\nbase = "scenario1"\n')
    before = scenario.read_bytes()
    assert cli_main(["identify", "--experiment", str(scenario), "--out", str(scenario)]) == 2
    assert "is the input" in capsys.readouterr().err and scenario.read_bytes() == before


@pytest.mark.parametrize("name", ["bad name!", "", "-x", "a" * 101])
def test_a_name_no_scenario_may_have_is_refused_before_any_work(tmp_path, capsys, name):
    path = tmp_path / "log.csv"
    _log_frame().to_csv(path, index=False)
    out = tmp_path / "crane.toml"
    assert cli_main(["identify", str(path), "--out", str(out), f"--name={name}"]) == 2
    err = capsys.readouterr()
    assert err.err.startswith("antisway identify: --name must be 1-100 characters") and err.out == ""
    assert not out.exists()


def test_an_identified_crane_that_would_not_load_is_not_written(tmp_path, monkeypatch, capsys):
    from antisway.identification import Identification

    monkeypatch.setattr(Identification, "scenario_toml", lambda self, name, source: 'name = "x"\n[plant]\nm1 = -1.0\n')
    monkeypatch.setattr("antisway.cli.identify.identify", lambda log: Identification.__new__(Identification))
    monkeypatch.setattr(Identification, "table", lambda self: "")
    path = tmp_path / "log.csv"
    _log_frame().to_csv(path, index=False)
    out = tmp_path / "crane.toml"
    assert cli_main(["identify", str(path), "--out", str(out)]) == 2
    err = capsys.readouterr().err
    assert "the identified crane is not a valid scenario, nothing written" in err and "plant.m1" in err
    assert not out.exists()


def test_a_crane_the_log_does_not_determine_is_one_line_and_nothing_written(tmp_path, monkeypatch, capsys):
    # Identification.crane() refuses a mass or rope length that is not positive (a log that does not
    # determine it); the scenario built from it is never written and the command says why in one line
    import antisway.cli.identify as verb

    class Undetermined:
        def table(self):
            return "hanging_mass -552 +- 704 kg"

        def scenario_toml(self, name, source):
            raise ValueError("the identified hanging_mass = -552 +- 7e+02 kg is not positive: the log does not determine it")

    monkeypatch.setattr(verb, "read_log", lambda path, g: object())
    monkeypatch.setattr(verb, "identify", lambda log: Undetermined())
    out = tmp_path / "crane.toml"
    assert cli_main(["identify", str(tmp_path / "run.npz"), "--out", str(out)]) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and err[0].startswith("antisway identify: the identified crane is not a valid scenario")
    assert "hanging_mass" in err[0] and not out.exists()


def test_an_out_that_fails_when_written_is_one_line_with_the_file_and_the_reason(tmp_path, monkeypatch, capsys):
    # the folder passed the check before the work and failed at the write (a full disk, a
    # permission taken away meanwhile): exit 2 and the reason, no traceback
    import antisway.cli.identify as verb

    class Identified:
        def table(self):
            return "l1 1.0"

        def scenario_toml(self, name, source):
            return "# antisway identify\n"

    def refuse(path, text):
        raise PermissionError(13, "Permission denied", str(path))

    monkeypatch.setattr(verb, "read_log", lambda path, g: object())
    monkeypatch.setattr(verb, "identify", lambda log: Identified())
    monkeypatch.setattr(verb, "atomic_write_text", refuse)
    out = tmp_path / "crane.toml"
    assert cli_main(["identify", str(tmp_path / "run.npz"), "--out", str(out)]) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert err == [f"antisway identify: cannot write {out}: Permission denied"]
