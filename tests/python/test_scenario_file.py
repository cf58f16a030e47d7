"""antisway.scenario_file: reading a file (its defaults, a base with overrides, the disturbance
kinds, the errors naming file, key and reason, seeded random edits), limits that are allowed
exactly, what a file inherits from its base, the name taken from the file, the file-level errors
of load_scenario (size, reading, encoding), get_scenario and apply_gains_file. The mutation run
(docs/reliability.md, section 8) found each of the latter six unpinned; the refusal messages are
in test_scenario_file_messages.py. A file's gains go through antisway._scenario_gains, its own
values through antisway._scenario_checks, and its tables are written by antisway._scenario_dicts.
"""

from __future__ import annotations

import datetime
import math
import os

import numpy as np
import pytest

import antisway
from antisway import _core as core
from antisway.scenario import _tname
from antisway.scenario import (MAX_DESCRIPTION_LENGTH, MAX_FILE_BYTES, MAX_MOVES, MAX_NAME_LENGTH, MAX_TABLE_ROWS,
                               UINT64_MAX)
from antisway.presets import scenario2
from antisway.scenario_file import ScenarioFileError, apply_gains_file, get_scenario, load_scenario, scenario_from_toml
from antisway.cli.migrate import migrate_text

LIMITS = core.limits()


# -- reading a file: defaults, a base with overrides, the disturbance kinds, errors --------------

def test_minimal_file_defaults_to_table1_without_disturbance(tmp_path):
    p = tmp_path / "my run.toml"
    p.write_text("", encoding="utf-8")
    sc = load_scenario(p)
    assert sc.name == "my_run"
    assert sc.disturbance.kind == "none"
    assert list(sc.initial.q) == [0, 0, 0.052, 0.052, 0.052, 0.052]
    assert sc.duration == 50 and sc.T == 0.002 and sc.substeps == 4


def test_file_with_base_and_overrides():
    sc = scenario_from_toml("""
base = "scenario2"
name = "noisy"
duration = 10.0
seed = 5
[plant]
d_1 = 0.3
[disturbance]
stddev = [1, 1, 0.1, 0.1, 0.1, 0.1]
[gains.asmc_tde]
Lambda = [3, 4]
switching = "saturation"
""")
    assert sc.name == "noisy" and sc.duration == 10.0
    assert sc.plant.m2 == 6.0 and sc.plant.d_1 == 0.3  # base kept, override applied
    assert sc.nominal == scenario2().nominal
    assert sc.disturbance.kind == "white_noise" and sc.disturbance.seed == 5
    np.testing.assert_array_equal(sc.disturbance.stddev, [1, 1, 0.1, 0.1, 0.1, 0.1])
    cfg = sc.controller_config("asmc_tde")
    np.testing.assert_array_equal(cfg.Lambda, [3, 4])
    assert cfg.switching == "saturation"
    np.testing.assert_array_equal(cfg.Gamma, [12, 15])


def test_file_disturbance_kinds():
    h = scenario_from_toml('[disturbance]\nkind = "harmonic"\namplitude = [1,0,0,0,0,0]\nomega = [2,0,0,0,0,0]\n')
    assert h.disturbance.kind == "harmonic"
    assert h.disturbance.at(0.25)[0] == pytest.approx(math.sin(0.5))
    p = scenario_from_toml('[disturbance]\nkind = "paper_harmonic"\n')
    np.testing.assert_allclose(p.disturbance.at(0.01), antisway.Disturbance.paper_harmonic().at(0.01))
    t = scenario_from_toml('[disturbance]\nkind = "table"\ntimes = [0, 1]\nvalues = [[0,0,0,0,0,0],[2,0,0,0,0,0]]\n')
    assert t.disturbance.at(0.5)[0] == pytest.approx(1.0)


def _err(text: str) -> ScenarioFileError:
    with pytest.raises(ScenarioFileError) as info:
        scenario_from_toml(text, source="bad.toml")
    return info.value


@pytest.mark.parametrize("text,key,reason", [
    ("durration = 5", "durration", "unknown key"),
    ("[plant]\nmass = 3", "plant.mass", "unknown key"),
    ("[gains.asmc_tde]\nLamda = [1, 2]", "gains.asmc_tde.Lamda", "unknown key"),
    ("[gains.tde]\nLambda = [1, 2]", "gains.tde", "unknown key"),
    ('[disturbance]\nkind = "white_noise"\nstddev = [1,1,1,1,1,1]\namplitude = [1,1,1,1,1,1]', "disturbance.amplitude",
     "unknown key"),
    ('duration = "long"', "duration", "must be a real number"),
    ("duration = true", "duration", "must be a real number"),
    ("seed = 1.5", "seed", "must be an integer"),
    ("[plant]\nm2 = [6]", "plant.m2", "must be a real number"),
    ("[initial]\nq = [0, 0, 0.1]", "initial.q", "6 real numbers"),
    ('[initial]\nq = [0, 0, 0, 0, "a", 0]', "initial.q", "6 real numbers"),
    ("[gains.smc_sac.faults]\nmax_hold_samples = 2.5", "gains.smc_sac.faults.max_hold_samples", "integer"),
    ("[gains.smc_sac]\nmax_hold_samples = 2", "gains.smc_sac.max_hold_samples", "moved to gains.smc_sac.faults.max_hold_samples"),
    ('[gains.smc_sac]\nswitching = "smooth"', "gains.smc_sac.switching", "must be one of"),
    ("plant = 3", "plant", "or a table of its fields"),
    ("duration = -1", "duration", "> 0"),
    ("T = 0", "T", "> 0"),
    ("seed = -3", "seed", "must be in"),
    ("divergence_angle = 3.0", "divergence_angle", "in (0, 1.5707963267948966]"),
    ("plant_step = 0.0003", "plant_step", "replaced by substeps"),
    ("substeps = 0", "substeps", "in [1, 10000]"),
    ("substeps = 2.5", "substeps", "must be an integer"),
    ("[reference]\ngoal = [1, 1]\n[[reference.moves]]\nat = 1.0\ngoal = [2, 2]", "reference.goal", "shorthand is gone"),
    ("[[reference.moves]]\nat = 1.0\ngoal = [2, 2]\nspeed = 3", "reference.moves[0].speed", "unknown key"),
    ("[[reference.moves]]\ngoal = [2, 2]", "reference.moves[0].at", "missing"),
    ("[[reference.moves]]\nat = 5.0\ngoal = [2, 2]\nduration = [1, 1]\n[[reference.moves]]\nat = 4.0\ngoal = [1, 1]"
     "\nduration = [1, 1]", "reference.moves[1].at", "in order of time"),
    ("[[reference.moves]]\nat = 1.0\ngoal = [2, 2]", "reference.moves[0].duration[0]", "reference.limits"),
    ("[reference.limits]\nmax_jerk = [1, -1]", "reference.limits.max_jerk[1]", "> 0"),
    ("[reference.limits]\nmax_speed = [1, 1]", "reference.limits.max_speed", "unknown key"),
    ("[plant]\nm2 = -6", "plant.m2", "must be in (0, 1e+06]"),
    ("[nominal]\nl1 = 0", "nominal.l1", "must be in (0, 1000]"),
    ("[plant]\nd_1 = -0.1", "plant.d_1", "must be in [0, 1e+07]"),
    ("[initial]\nq = [0, 0, 1.6, 0, 0, 0]", "initial.q[th1]", "divergence_angle"),
    ("[initial]\nqd = [0, 0, 0, 0, 0, nan]", "initial.qd[5]", "finite"),
    ("[[reference.moves]]\nat = 0.0\ngoal = [3, 3]\nduration = [30, 0]", "reference.moves[0].duration[1]", "> 0"),
    ('[disturbance]\nkind = "white_noise"\nstddev = [8, 8, 0.4, 0.4, 0.4, -1]', "disturbance.stddev[5]", ">= 0"),
    ('[disturbance]\nkind = "white_noise"\nstddev = [1,1,1,1,1,1]\nhold_period = 0.004', "disturbance.hold_period",
     "held per control period"),
    ('[disturbance]\nkind = "harmonic"\namplitude = [1,1,1,1,1,1]', "disturbance.omega", "missing"),
    ('[disturbance]\nkind = "table"\ntimes = [1, 0]\nvalues = [[0,0,0,0,0,0],[0,0,0,0,0,0]]', "disturbance.times[1]",
     "increasing"),
    ('[disturbance]\nkind = "wind"', "disturbance.kind", "must be one of"),
    ("[gains.asmc_tde]\nLambda = [1.5, -2.5]", "gains.asmc_tde.Lambda[1]", "must be > 0"),
    ("[gains.asmc_tde]\nM_const = [0.7]", "gains.asmc_tde.M_const", "2 real numbers"),
    ('base = "scenario9"', "base", "must be one of"),
    ('name = "a/b"', "name", "letters, digits"),
    ("[plant]\nm2 = 1" + "0" * 400, "plant.m2", "must be a real number"),
    ("duration = [", "-", "not valid TOML"),
])
def test_file_errors_name_file_key_and_reason(text, key, reason):
    e = _err(text)
    assert e.path == "bad.toml"
    assert e.key == key, str(e)
    assert reason in e.reason, str(e)
    assert str(e).startswith(f"bad.toml: {key}: ")
    assert isinstance(e, ValueError)


def test_unreadable_file(tmp_path):
    with pytest.raises(ScenarioFileError, match="cannot be read"):
        load_scenario(tmp_path / "missing.toml")
    p = tmp_path / "latin1.toml"
    p.write_bytes(b'name = "\xe9"')
    with pytest.raises(ScenarioFileError, match="UTF-8"):
        load_scenario(p)


def test_deeply_nested_toml_is_a_file_error():
    e = _err("x = " + "[" * 5000 + "]" * 5000)
    assert e.key in ("-", "x")


def test_mutated_files_load_or_raise_scenario_file_error():
    """Seeded random edits of a valid file: every outcome is a Scenario or a ScenarioFileError."""
    import random

    seed_doc = scenario2().to_toml()
    rng = random.Random(20261212)
    tokens = ["-1", "0", "1e999", "nan", "inf", '"x"', "true", "[]", "[1, 2]", "{}", "99999999999999999999999",
              "1e-320", "[0, 0, 0, 0, 0, 0]", "\n[plant]\n", "\n[gains.smc_sac]\n", "=", "[", "]", ",", "#", "\n"]
    outcomes = {"ok": 0, "error": 0}
    for _ in range(400):
        text = seed_doc
        for _ in range(rng.randint(1, 4)):
            pos = rng.randrange(len(text))
            op = rng.random()
            if op < 0.4:
                text = text[:pos] + rng.choice(tokens) + text[pos:]
            elif op < 0.7:
                text = text[:pos] + text[pos + rng.randint(1, 12):]
            else:
                line_start = text.rfind("\n", 0, pos) + 1
                eq = text.find("=", line_start)
                end = text.find("\n", line_start)
                if 0 <= eq < end:
                    text = text[:eq + 1] + " " + rng.choice(tokens) + text[end:]
        try:
            scenario_from_toml(text, source="<mutant>")
            outcomes["ok"] += 1
        except ScenarioFileError:
            outcomes["error"] += 1
    assert outcomes["ok"] > 0 and outcomes["error"] > 0


# -- limits, inheritance and the file-level errors ---------------------------------------------

def test_type_names_in_messages():
    assert [_tname(v) for v in (True, 1, 1.5, "s", [1], {"a": 1})] == [
        "a boolean", "an integer", "a number", "a string", "an array", "a table"]
    assert _tname(datetime.date(2026, 12, 17)) == "date" and _tname(None) == "NoneType"


def test_limits_are_allowed_exactly():
    assert scenario_from_toml('name = "' + "n" * MAX_NAME_LENGTH + '"').name == "n" * MAX_NAME_LENGTH
    d = scenario_from_toml('description = "' + "d" * MAX_DESCRIPTION_LENGTH + '"').description
    assert len(d) == MAX_DESCRIPTION_LENGTH
    assert scenario_from_toml("duration = 0.002").samples == 2  # duration = T
    # 9 999 999 periods of 2^-7 s (exact in binary) is the most a run may have
    assert scenario_from_toml("T = 0.0078125\nduration = 78124.9921875").samples == 10_000_000
    assert scenario_from_toml(f"seed = {UINT64_MAX}").seed == UINT64_MAX
    assert scenario_from_toml("substeps = 10000\nduration = 1.0").substeps == 10000
    text = "#" * (MAX_FILE_BYTES - 9) + "\nseed = 3"
    assert len(text) == MAX_FILE_BYTES and scenario_from_toml(text).seed == 3


def test_only_the_angles_are_held_to_the_divergence_angle():
    sc = scenario_from_toml("divergence_angle = 0.5\n[initial]\nq = [2.0, -3.0, 0.49, -0.49, 0.0, 0.0]\n"
                            "qd = [1, 2, 3, 4, 5, 6]")
    assert list(sc.initial.q) == [2.0, -3.0, 0.49, -0.49, 0.0, 0.0] and list(sc.initial.qd) == [1, 2, 3, 4, 5, 6]
    assert sc.divergence_angle == 0.5


def test_moves_at_the_same_time_and_limits_with_infinity():
    sc = scenario_from_toml("[[reference.moves]]\nat = 1.0\ngoal = [2, 2]\nduration = [5, 5]\n"
                            "[[reference.moves]]\nat = 1.0\ngoal = [1, 3]\nduration = [4, 6]\n"
                            "[reference.limits]\nmax_velocity = [inf, 1.5]")
    assert [(m.at, list(m.goal), list(m.duration)) for m in sc.moves] == [(1.0, [2, 2], [5, 5]), (1.0, [1, 3], [4, 6])]
    assert math.isinf(sc.reference_limits.max_velocity[0]) and sc.reference_limits.max_velocity[1] == 1.5


def test_the_shorthand_keeps_what_it_does_not_give():
    # the one-move shorthand is gone from files; antisway migrate writes it as the move it meant
    goal_only = scenario_from_toml(migrate_text('base = "scenario2"\n[reference]\ngoal = [1, 2]')[0])
    assert list(goal_only.moves[0].goal) == [1, 2] and list(goal_only.moves[0].duration) == [30, 20]
    dur_only = scenario_from_toml(migrate_text("[reference]\nduration = [10, 12]")[0])
    assert list(dur_only.moves[0].goal) == [3, 3] and list(dur_only.moves[0].duration) == [10, 12]
    assert len(dur_only.moves) == 1 and dur_only.moves[0].at == 0.0


def test_disturbance_inherits_from_a_base_of_the_same_kind_only():
    noise = scenario_from_toml('base = "scenario2"\nseed = 7\n[disturbance]\nkind = "white_noise"')
    assert noise.disturbance.seed == 7 and list(noise.disturbance.stddev) == [8, 8, 0.4, 0.4, 0.4, 0.4]
    h = scenario_from_toml('base = "scenario1"\n[disturbance]\nphase = [0, 0, 0, 0, 0, 1]')
    want = antisway.get_scenario("scenario1").disturbance
    assert h.disturbance.kind == "harmonic" and list(h.disturbance.phase) == [0, 0, 0, 0, 0, 1]
    assert list(h.disturbance.amplitude) == list(want.amplitude) and list(h.disturbance.omega) == list(want.omega)
    with pytest.raises(ScenarioFileError, match=r"^<string>: disturbance.amplitude: missing \(required for kind "
                                                r"'harmonic'\)$"):
        scenario_from_toml('base = "scenario2"\n[disturbance]\nkind = "harmonic"\nomega = [1, 1, 1, 1, 1, 1]')
    no_phase = scenario_from_toml('[disturbance]\nkind = "harmonic"\namplitude = [1, 0, 0, 0, 0, 0]\n'
                                  'omega = [2, 0, 0, 0, 0, 0]')
    assert list(no_phase.disturbance.phase) == [0.0] * 6


def test_kind_none_replaces_the_base_disturbance():
    assert scenario_from_toml('base = "scenario2"\n[disturbance]\nkind = "none"').disturbance.kind == "none"


def test_gain_fields_of_the_actuator_limit_and_flags():
    sc = scenario_from_toml("[gains.asmc_tde.limit]\nmax_force = [inf, 50]\n[gains.shaped_pd]\ninertia_feedforward = false")
    assert list(sc.controller_config("asmc_tde").limit.max_force)[1] == 50.0
    assert sc.gains["shaped_pd"]["inertia_feedforward"] is False


@pytest.mark.parametrize("source, name", [
    ("runs/.my run!.toml", "my_run_"), ("A-b.9_c.toml", "A-b.9_c"), ("XX.toml", "XX"), ("___.toml", "scenario"),
    ("x" * 150 + ".toml", "x" * MAX_NAME_LENGTH), ("<string>", "scenario")])
def test_name_from_the_file(source, name):
    assert scenario_from_toml("", source=source).name == name


def test_name_defaults():
    assert scenario_from_toml("").name == "scenario"  # the default source is "<string>"
    assert scenario_from_toml('base = "scenario2"', source="other.toml").name == "scenario2"
    assert scenario_from_toml('name = "given"', source="other.toml").name == "given"


def test_load_scenario_file_errors(tmp_path):
    big = tmp_path / "big.toml"
    big.write_bytes(b"#" * (MAX_FILE_BYTES + 1))
    with pytest.raises(ScenarioFileError, match=rf"^{big}: -: too large: at most {MAX_FILE_BYTES} bytes$"):
        load_scenario(big)
    fits = tmp_path / "fits.toml"
    fits.write_bytes(b"#" * (MAX_FILE_BYTES - 9) + b"\nseed = 3")
    assert load_scenario(fits).seed == 3 and load_scenario(fits).name == "fits"
    missing = tmp_path / "missing.toml"
    with pytest.raises(ScenarioFileError, match=rf"^{missing}: -: cannot be read: No such file or directory$"):
        load_scenario(missing)
    latin1 = tmp_path / "latin1.toml"
    latin1.write_bytes(b'name = "\xe9"')
    with pytest.raises(ScenarioFileError, match=rf"^{latin1}: -: not UTF-8: 'utf-8' codec can't decode byte 0xe9"):
        load_scenario(latin1)


def test_get_scenario(tmp_path):
    p = tmp_path / "mine.toml"
    p.write_text("seed = 11\n")
    assert get_scenario(p).seed == 11 and get_scenario(os.fspath(p)).name == "mine"
    with pytest.raises(ValueError, match=r"^unknown scenario 'nope': not a preset \(scenario1, scenario2\) and not a "
                                         r"file$"):
        get_scenario("nope")


def test_apply_gains_file_takes_only_the_gains_tables_it_names(tmp_path):
    p = tmp_path / "tuned.toml"
    p.write_text('duration = 3.0\n[gains.asmc_tde]\nLambda = [2, 3]\n[plant]\nm2 = 9.0\n')
    base = antisway.get_scenario("scenario2").replace(gains={"smc_sac": {"K": [1.0, 2.0]}})
    out = apply_gains_file(base, p)
    assert base.gains["smc_sac"]["K"] == [1.0, 2.0]
    assert out.gains["asmc_tde"]["Lambda"] == [2.0, 3.0] and out.gains["smc_sac"] == base.gains["smc_sac"]
    assert out.duration == base.duration and out.plant == base.plant  # the rest of the file is ignored
    np.testing.assert_array_equal(out.controller_config("asmc_tde").Lambda, [2, 3])
    assert apply_gains_file(base, tmp_path / "tuned.toml").gains == out.gains
    no_gains = tmp_path / "no_gains.toml"
    no_gains.write_text("duration = 3.0\n")
    assert apply_gains_file(base, no_gains).gains == base.gains
    bad = tmp_path / "bad.toml"
    bad.write_text("[gains.asmc_tde]\nLambda = [2, -3]\n")
    with pytest.raises(ScenarioFileError, match=r"gains.asmc_tde.Lambda\[1\]|gains.asmc_tde.Lambda: "):
        apply_gains_file(base, bad)


def test_the_most_moves_a_file_may_hold(tmp_path):
    # exactly MAX_MOVES moves are read (one more is refused: test_scenario_file_messages.py)
    p = tmp_path / "many_moves.toml"
    p.write_text("[[reference.moves]]\nat = 0\ngoal = [1, 2]\nduration = [3, 4]\n" * MAX_MOVES)
    sc = load_scenario(p)
    assert len(sc.moves) == MAX_MOVES
    assert (sc.moves[-1].at, list(sc.moves[-1].goal), list(sc.moves[-1].duration)) == (0.0, [1, 2], [3, 4])


def test_the_most_rows_a_table_disturbance_may_hold(tmp_path):
    # exactly MAX_TABLE_ROWS rows are read (one more is refused: test_scenario_file_messages.py);
    # written compactly, since the file must stay within MAX_FILE_BYTES
    p = tmp_path / "long_table.toml"
    p.write_text('[disturbance]\nkind = "table"\ntimes = [' + ",".join(map(str, range(MAX_TABLE_ROWS))) + "]\n"
                 "values = [" + ",".join(["[0,0,0,0,0,0]"] * (MAX_TABLE_ROWS - 1) + ["[1,2,3,4,5,6]"]) + "]\n")
    assert p.stat().st_size <= MAX_FILE_BYTES
    d = load_scenario(p).disturbance
    assert d.kind == "table"
    np.testing.assert_array_equal(d.at(MAX_TABLE_ROWS - 1.0), [1, 2, 3, 4, 5, 6])
    np.testing.assert_array_equal(d.at(MAX_TABLE_ROWS - 1.5), [0.5, 1, 1.5, 2, 2.5, 3])


def test_lqr_weights_without_a_gain_fail_when_the_scenario_is_built_naming_the_key():
    with pytest.raises(ScenarioFileError, match=r"gains\.tde_lqr\.Q, R.*no stabilising (discrete )?LQR solution"):
        scenario_from_toml('base = "scenario1"\n[gains.tde_lqr]\nR = 1e-300\n')
    with pytest.raises(antisway.ConfigError, match="stabilising"):
        antisway.scenario1().replace(gains={"tde_lqr": {"R": 1e-300}})


@pytest.mark.parametrize("doc, key", [
    ("[plant]\nl1 = 1e308\n", "plant.l1"),
    ("[plant]\nm2 = 1e30\n", "plant.m2"),
    ("[nominal]\ng = 1e5\n", "nominal.g"),
    ("[[reference.moves]]\nat = 0.0\ngoal = [1e300, 1e300]\n", "goal"),
    ("[reference]\nstart = [5e3, 0.0]\n", "reference.start"),
    ("[initial]\nqd = [1e9, 0, 0, 0, 0, 0]\n", "initial.qd"),
])
def test_absurd_values_are_refused_with_the_documented_range(doc, key):
    with pytest.raises(ScenarioFileError, match=key.replace(".", r"\.")):
        scenario_from_toml('base = "scenario1"\n' + doc)


def test_description_file_and_table_sizes_are_capped(tmp_path):
    with pytest.raises(ScenarioFileError, match="description.*at most 10000 characters"):
        scenario_from_toml('description = "' + "x" * 20_000 + '"\n')
    with pytest.raises(ValueError, match="description: must be at most"):
        antisway.scenario1().replace(description="x" * 20_000)
    big = tmp_path / "big.toml"
    big.write_text("# " + "x" * (3 * 2**20) + "\n")
    with pytest.raises(ScenarioFileError, match="too large: at most 2097152 bytes"):
        antisway.load_scenario(big)
    with pytest.raises(ScenarioFileError, match="too large"):
        scenario_from_toml("#" * (2 * 2**20 + 1))
    n = LIMITS["max_table_rows"] + 1
    with pytest.raises(antisway.ConfigError, match=r"Disturbance\.times.*at most 100000"):
        antisway.Disturbance.table(np.arange(n, dtype=float), np.zeros((n, 6)))
    doc = "[disturbance]\nkind = 'table'\ntimes = [" + ",".join(["0"] * n) + "]\nvalues = []\n"
    with pytest.raises(ScenarioFileError, match=r"disturbance\.times.*at most 100000"):
        scenario_from_toml(doc)


@pytest.mark.parametrize(
    "text, key",
    [
        ('duration = -5.0\n', "duration"),
        ('durration = 5.0\n', "durration"),
        ('duration = "long"\n', "duration"),
        ('[plant]\nm2 = -6\n', "plant.m2"),
        ('[plant]\nmass = 6\n', "plant.mass"),
        ('[gains.asmc_tde]\nLambda = [1.5]\n', "gains.asmc_tde.Lambda"),
        ('[gains.tde_lqr]\nGamma = [1, 2]\n', "gains.tde_lqr.Gamma"),
        ('[gains.tde_lqr]\nQ = [1, 2, 3, 4, 5, -6]\n', "gains.tde_lqr.Q"),
        ('[disturbance]\nkind = "earthquake"\n', "disturbance.kind"),
        ('plant_step = 0.0007\n', "plant_step"),
    ],
)
def test_toml_files_are_refused_with_file_key_and_reason(tmp_path, text, key):
    path = tmp_path / "bad.toml"
    path.write_text(text)
    with pytest.raises(antisway.ScenarioFileError) as e:
        antisway.load_scenario(path)
    msg = str(e.value)
    assert "bad.toml" in msg and key in msg


@pytest.mark.parametrize("value, reason", [('"nosuch"', "must be one of"), ("3", "must be a string, got")])
def test_a_bad_crane_preset_is_refused_naming_plant_preset(value, reason):
    with pytest.raises(ScenarioFileError) as e:
        scenario_from_toml(f"[plant]\npreset = {value}\n", source="s.toml")
    assert e.value.key == "plant.preset" and reason in e.value.reason, str(e.value)
    assert str(e.value).startswith("s.toml: plant.preset: ")
