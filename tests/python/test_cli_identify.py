"""``antisway identify``: the experiment file, a log identified into a scenario file that
``antisway design`` and ``antisway run`` load, and the refusals (exit 2, the reason on stderr)."""

from __future__ import annotations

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
