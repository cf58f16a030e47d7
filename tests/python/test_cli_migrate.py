"""``antisway migrate``: an old scenario file in today's form, comments kept, the result read back."""

from __future__ import annotations

import math
from pathlib import Path

import pytest

from antisway._scenario_tables import RETIRED
from antisway.cli import main
from antisway.cli.migrate import MIGRATIONS, migrate_text
from antisway.scenario_file import ScenarioFileError, load_scenario, scenario_from_toml

DOCS = Path(__file__).resolve().parents[2] / "docs"
OLD = '''# a scenario of an older antisway
base = "scenario2"
T = 0.002
plant_step = 0.0005   # RK4 step [s]

[disturbance]
kind = "white_noise"
stddev = [8, 8, 0.4, 0.4, 0.4, 0.4]
hold_period = 0.004   # held for two periods
'''


def test_every_retired_key_has_a_migration():
    assert set(MIGRATIONS) == set(RETIRED)


def test_an_old_file_is_refused_naming_the_new_key_and_migrates_to_one_that_reads(tmp_path, capsys):
    with pytest.raises(ScenarioFileError, match="plant_step: replaced by substeps"):
        scenario_from_toml(OLD)
    old = tmp_path / "old.toml"
    old.write_text(OLD)
    assert main(["migrate", str(old)]) == 0
    out = capsys.readouterr()
    assert "# a scenario of an older antisway" in out.out and "# held for two periods" not in out.out
    assert "substeps = 4" in out.out and "plant_step" not in out.out and "hold_period" not in out.out
    assert "disturbance.hold_period = 0.004 dropped" in out.err
    new = tmp_path / "new.toml"
    new.write_text(out.out)
    sc = load_scenario(new)
    assert sc.substeps == 4 and sc.plant_step == 0.0005 and sc.disturbance.kind == "white_noise"


def test_a_plant_step_that_is_not_a_whole_fraction_of_T_is_rounded_and_said():
    text, notes = migrate_text("T = 0.002\nplant_step = 0.0007\n")
    assert "substeps = 3" in text and "was plant_step = 0.0007" in text
    assert notes == ["plant_step = 0.0007: substeps = 3 gives a plant step of 0.0006666666666666666 s"]


@pytest.mark.parametrize("path", sorted(DOCS.rglob("*.toml")), ids=lambda p: p.name)
def test_the_scenario_and_campaign_files_in_docs_are_in_todays_form(path):
    text = path.read_text()
    assert migrate_text(text) == (text, [])


@pytest.mark.parametrize("name, text, message", [
    ("missing.toml", None, "No such file"),
    ("negative.toml", "plant_step = -1\n", "plant_step = -1.0 is not > 0 and finite"),
    ("broken.toml", "plant_step = \n", "broken.toml: not valid TOML: "),
    ("still_bad.toml", "plant_step = 0.0005\ndurration = 3\n", "durration: unknown key"),
])
def test_an_unreadable_or_invalid_file_exits_2_saying_why(tmp_path, capsys, name, text, message):
    if text is not None:
        (tmp_path / name).write_text(text)
    assert main(["migrate", str(tmp_path / name)]) == 2
    captured = capsys.readouterr()
    assert captured.out == "" and captured.err.startswith("antisway migrate: ") and message in captured.err


def test_a_flat_limit_or_fault_key_moves_into_its_own_table():
    old = "[gains.tde_lqr]\nQ = [400, 40, 200, 200, 20, 20]  # LQR weights\nmax_hold_samples = 3\nmax_force = [800.0, 800.0]\n"
    with pytest.raises(ScenarioFileError, match=r"gains\.tde_lqr\.max_hold_samples: moved to gains\.tde_lqr\.faults\.max_hold_samples"):
        scenario_from_toml(old)
    text, notes = migrate_text(old)
    assert "# LQR weights" in text and "[gains.tde_lqr.faults]" in text and "[gains.tde_lqr.limit]" in text
    assert notes == ["gains.tde_lqr.max_hold_samples moved to gains.tde_lqr.faults.max_hold_samples",
                     "gains.tde_lqr.max_force moved to gains.tde_lqr.limit.max_force"]
    cfg = scenario_from_toml(text).controller_config("tde_lqr")
    assert cfg.faults.max_hold_samples == 3 and list(cfg.limit.max_force) == [800.0, 800.0]


OLD_REFERENCE = '''base = "scenario1"
reference_start = [0.5, 0.0]   # where it holds

[[moves]]
at = 0.0
goal = [3.0, 3.0]
duration = [30.0, 20.0]

[[moves]]
at = 12.0   # mid-move
goal = [1.0, 4.0]

[reference_limits]
max_velocity = [0.5, 0.5]
max_acceleration = [0.2, 0.2]
'''


@pytest.mark.parametrize("key, new", [("reference_start", "reference.start"), ("reference.goal", "[[reference.moves]]"),
                                      ("moves", "reference.moves"), ("reference_limits", "reference.limits")])
def test_a_reference_key_of_an_old_file_is_refused_naming_the_new_key(key, new):
    text = {"moves": "[[moves]]\nat = 0.0\ngoal = [1, 1]\n", "reference_limits": "[reference_limits]\nmax_jerk = [1, 1]\n",
            "reference_start": "reference_start = [1, 1]\n"}.get(key, "[reference]\ngoal = [1, 1]\n")
    with pytest.raises(ScenarioFileError) as info:
        scenario_from_toml(text)
    assert info.value.key == key and new in info.value.reason and "antisway migrate" in info.value.reason


def test_the_old_reference_keys_migrate_into_the_reference_table():
    text, notes = migrate_text(OLD_REFERENCE)
    assert "reference_start" not in text and "[[moves]]" not in text and "reference_limits" not in text
    assert "[[reference.moves]]" in text and "[reference.limits]" in text and "# mid-move" in text
    sc = scenario_from_toml(text)
    assert list(sc.reference_start) == [0.5, 0.0] and [m.at for m in sc.moves] == [0.0, 12.0]
    assert list(sc.reference_limits.max_velocity) == [0.5, 0.5] and math.isnan(sc.moves[1].duration[0])
    assert sc.simulation.reference.moves == list(sc.moves)
    shorthand, notes = migrate_text('base = "scenario1"\n[reference]\ngoal = [2, 1]\n')
    moved = scenario_from_toml(shorthand)
    assert [(m.at, list(m.goal), list(m.duration)) for m in moved.moves] == [(0.0, [2, 1], [30, 20])]
    assert notes == ["reference.goal, reference.duration (the one-move shorthand) became a [[reference.moves]] table "
                     "at 0.0"]


@pytest.mark.parametrize("text, message", [
    ("T = inf\nplant_step = 0.001\n", "T = inf is not > 0 and finite"),
    ("T = -0.002\nplant_step = 0.001\n", "T = -0.002 is not > 0 and finite"),
    ("plant_step = true\n", "plant_step = True is not a number"),
    ("plant_step = \"0.001\"\n", "plant_step = '0.001' is not a number"),
    ("T = \"0.002\"\nplant_step = 0.001\n", "T = '0.002' is not a number"),
    ("moves = 5\n", "moves is not an array of tables"),
    ("moves = [1, 2]\n", "moves is not an array of tables"),
    ("[gains.tde_lqr]\nmax_hold_samples = 3\nfaults = 5\n", "gains.tde_lqr.faults is not a table"),
])
def test_a_retired_key_of_the_wrong_kind_exits_2_with_one_line(tmp_path, capsys, text, message):
    path = tmp_path / "old.toml"
    path.write_text(text)
    assert main(["migrate", str(path)]) == 2
    captured = capsys.readouterr()
    assert captured.out == "" and captured.err.startswith("antisway migrate: ") and message in captured.err
    assert captured.err.count("\n") == 1


def test_a_plant_step_far_below_T_migrates_to_the_most_substeps_and_says_so():
    text, notes = migrate_text("plant_step = 1e-320\n")
    assert scenario_from_toml(text).substeps == 10000
    assert notes and "substeps = 10000" in notes[0]
