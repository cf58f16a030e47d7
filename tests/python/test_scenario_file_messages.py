"""The whole message of every refusal of a scenario file, pinned (antisway.scenario_file, its
scenario's refusals in antisway._scenario_checks and antisway._scenario_gains).

The message is the contract of a bad file ("clear error naming the field and the allowed
range"): ``FILE: KEY: REASON``. test_scenario_file.py checks the key and a word of the reason; here
each case's full text is compared with ``data/scenario_file_errors.json``, so a reworded, cut or
wrongly formatted reason fails (the mutation run found most of them unpinned). One case per
refusal branch of the reader, in the order of the code. Regenerate deliberately, after reading
the new messages, with ``.venv/bin/python tests/python/test_scenario_file_messages.py --update``.
"""

from __future__ import annotations

import json
import re
import sys
from pathlib import Path

import pytest

from antisway.scenario import MAX_FILE_BYTES, MAX_MOVES, MAX_TABLE_ROWS
from antisway.scenario_file import ScenarioFileError, scenario_from_toml

GOLDEN = Path(__file__).parent / "data" / "scenario_file_errors.json"
Z6 = "[0, 0, 0, 0, 0, 0]"
MOVE = "[[reference.moves]]\nat = 1.0\ngoal = [2, 2]\nduration = [5, 5]\n"

CASES = [
    # top level
    "base = 3", 'base = "scenario9"', "name = 1", 'name = "a/b"', 'name = "' + "n" * 101 + '"',
    'description = "' + "d" * 10_001 + '"', "description = []", "duration = -1", "duration = inf", "T = 0",
    'T = "fast"', "duration = 0.001", "duration = 1e9", "substeps = 0", "substeps = 2.5", "substeps = true",
    "seed = -3", "seed = 18446744073709551616", "seed = 1.5", "divergence_angle = 3.0", "divergence_angle = 0",
    "plant_step = 0.0003", "durration = 5", "plant = 3", "[base]\nx = 1", "initial = [1]",
    # [plant], [nominal]
    "[plant]\nmass = 3", "[plant]\nm2 = -6", "[plant]\nm2 = [6]", "[plant]\nm2 = true", "[nominal]\nl1 = 0",
    "[plant]\nd_1 = -0.1", "[plant]\nm2 = 1" + "0" * 400, "[plant]\nm2 = nan",
    # [initial]
    "[initial]\nspeed = 1", "[initial]\nq = [0, 0, 0.1]", '[initial]\nq = [0, 0, 0, 0, "a", 0]',
    "[initial]\nq = [0, 0, 1.6, 0, 0, 0]", "divergence_angle = 0.5\n[initial]\nq = [0, 0, 0, 0, 0, -0.5]",
    "[initial]\nqd = [0, 0, 0, 0, 0, nan]", "[initial]\nqd = 3", '[initial]\nq = "up"',
    # the keys renamed or retired: each refused naming the key that replaced it
    "[reference]\nspeed = 1", "reference_start = [0, 0]", "[reference]\ngoal = [1, 1]",
    "[reference]\nduration = [30, 20]", "[[moves]]\nat = 1.0\ngoal = [2, 2]", "[reference_limits]\nmax_jerk = [1, 1]",
    # [reference] start, [[reference.moves]], [reference.limits]: SimulationConfig::reference
    "[reference]\nstart = [0, 0, 0]", "[reference]\nstart = [0, inf]", "[reference]\nstart = [2000, 0]",
    "[[reference.moves]]\nat = 0.0\ngoal = [1]", "[[reference.moves]]\nat = 0.0\ngoal = [3, 3]\nduration = [30, 0]",
    "[[reference.moves]]\nat = 0.0\ngoal = [3, 3]\nduration = [30, -1]",
    "[[reference.moves]]\nat = 0.0\ngoal = [3, 3]\nduration = [30]",
    "[reference]\nmoves = 3", "[reference]\nmoves = [1, 2]",
    "[[reference.moves]]\nat = 0.0\ngoal = [2000, 0]\nduration = [1, 1]", "[reference]\nlimits = 2",
    "[reference.limits]\nmax_speed = [1, 1]", "[reference.limits]\nmax_jerk = [1, -1]",
    "[reference.limits]\nmax_velocity = [1]", "[reference.limits]\nmax_velocity = 1",
    MOVE * (MAX_MOVES + 1), MOVE + "speed = 3", "[[reference.moves]]\ngoal = [2, 2]", "[[reference.moves]]\nat = 1.0",
    "[[reference.moves]]\nat = -1.0\ngoal = [2, 2]",
    '[[reference.moves]]\nat = "soon"\ngoal = [2, 2]', "[[reference.moves]]\nat = -1.0\ngoal = [2]",
    "[[reference.moves]]\nat = inf\ngoal = [2, 2]", "[[reference.moves]]\nat = 1.0\ngoal = [2, 2]",
    '[[reference.moves]]\nat = 1.0\ngoal = "far"', "[[reference.moves]]\nat = 1.0\ngoal = [2]",
    "[[reference.moves]]\nat = 1.0\ngoal = [2, 2]\nduration = [5]",
    '[[reference.moves]]\nat = 1.0\ngoal = [2, 2]\nduration = "long"',
    "[[reference.moves]]\nat = 5.0\ngoal = [2, 2]\nduration = [1, 1]\n" + MOVE,
    "[[reference.moves]]\nat = 1.0\ngoal = [2, 2]\nduration = [1, 0]",
    "[[reference.moves]]\nat = 1.0\ngoal = [5000, 2]\nduration = [1, 1]",
    # [disturbance]
    "disturbance = 1", '[disturbance]\nkind = "wind"', "[disturbance]\nkind = 1",
    '[disturbance]\nkind = "white_noise"\nstddev = [1,1,1,1,1,1]\nhold_period = 0.004',
    '[disturbance]\nkind = "white_noise"\nstddev = [1,1,1,1,1,1]\namplitude = [1,1,1,1,1,1]',
    '[disturbance]\nkind = "none"\nstddev = 1', '[disturbance]\nkind = "paper_harmonic"\nomega = 1',
    '[disturbance]\nkind = "harmonic"\nomega = ' + Z6, '[disturbance]\nkind = "harmonic"\namplitude = ' + Z6,
    '[disturbance]\nkind = "harmonic"\namplitude = [1]\nomega = ' + Z6,
    '[disturbance]\nkind = "white_noise"', '[disturbance]\nkind = "white_noise"\nstddev = [8, 8, 0.4, 0.4, 0.4, -1]',
    '[disturbance]\nkind = "white_noise"\nstddev = [1, 1, 1, 1, 1, inf]',
    '[disturbance]\nkind = "table"\nvalues = [' + Z6 + "]", '[disturbance]\nkind = "table"\ntimes = [0]',
    '[disturbance]\nkind = "table"\ntimes = []\nvalues = []', '[disturbance]\nkind = "table"\ntimes = 0\nvalues = []',
    '[disturbance]\nkind = "table"\ntimes = [1, 0]\nvalues = [' + Z6 + ", " + Z6 + "]",
    '[disturbance]\nkind = "table"\ntimes = [0, 0]\nvalues = [' + Z6 + ", " + Z6 + "]",
    '[disturbance]\nkind = "table"\ntimes = [0, 1]\nvalues = [' + Z6 + "]",
    '[disturbance]\nkind = "table"\ntimes = [0, 1]\nvalues = 3',
    '[disturbance]\nkind = "table"\ntimes = [0, 1]\nvalues = [' + Z6 + ", [1, 2]]",
    '[disturbance]\nkind = "table"\ntimes = [' + ", ".join(map(str, range(MAX_TABLE_ROWS + 1))) + "]\nvalues = []",
    # [gains]
    "gains = 1", "[gains.tde]\nLambda = [1, 2]", "[gains.asmc_tde]\nLamda = [1, 2]",
    "[gains.asmc_tde]\nLambda = [1.5, -2.5]", "[gains.asmc_tde]\nM_const = [0.7]", "[gains.asmc_tde]\nLambda = 2",
    "[gains.smc_sac.faults]\nmax_hold_samples = 2.5", "[gains.smc_sac.faults]\nmax_hold_samples = -1",
    "[gains.smc_sac]\nmax_hold_samples = 2", "[gains.smc_sac]\nfaults = 2", "[gains.smc_sac.faults]\nmax_hold = 2",
    '[gains.smc_sac]\nswitching = "smooth"', "[gains.smc_sac]\nswitching = 1",
    "[gains.tde_lqr]\nR = 0", "[gains.tde_lqr]\nQ = [0, 0, 0, 0, 0, 0]", '[gains.tde_lqr]\nR = "x"',
    '[disturbance]\nkind = "white_noise"\nstddev = [1, 1, 1, 1, 1]',
    "[gains.asmc_tde.limit]\nmax_force = [-1, 1.0]", "[gains.asmc_tde.faults]\nmax_abs_position = -1",
    "[gains.shaped_pd]\ninertia_feedforward = 1", '[gains.shaped_pd]\nfriction_feedforward = "yes"',
    # [sensors], [estimator], [actuator]: a range the C++ field check refuses (names the file's key)
    "[sensors]\nlatency = [0, 0, 0, 0, 0, 2]", "[estimator]\nmax_coast = 11.0", "[actuator]\nlag = [0, -1]",
    # combinations only the whole configuration refuses
    "[[reference.moves]]\nat = 1.0\ngoal = [2, 2]\n[reference.limits]\nmax_velocity = [1, inf]",
    "T = 0.01\nduration = 0.005", "T = 0.0078125\nduration = 78125.0", "T = 0.02", "T = 2.0",
    "T = 5e-6\nduration = 1.0",
    "[nominal]\nm1 = 1e-300", "divergence_angle = 0.5\n[initial]\nq = [0, 0, 0, 0.5, 0, 0]",
    "[initial]\nqd = [0, 0, 0, 0, 0]", '[disturbance]\nkind = "table"',
]


def _label(text: str) -> str:
    """The case's key in the golden file: the text itself, or its start and length when long."""
    return text if len(text) <= 200 else f"{text[:60]}... ({len(text)} characters)"


def _message(text: str) -> str:
    with pytest.raises(ScenarioFileError) as info:
        scenario_from_toml(text, source="bad.toml")
    e = info.value
    assert str(e) == f"bad.toml: {e.key}: {e.reason}" and e.path == "bad.toml"
    return str(e)


def _golden() -> dict:
    return {_label(text): _message(text) for text in CASES}


def test_cases_are_distinct():
    assert len({_label(t) for t in CASES}) == len(CASES)


#: test ids: plain characters only (mutmut hands them back to pytest on a command line)
IDS = [f"{i:03d}-" + re.sub(r"[^A-Za-z0-9_.=-]+", "_", t)[:40] for i, t in enumerate(CASES)]


@pytest.mark.parametrize("text", CASES, ids=IDS)
def test_refusal_message_is_pinned(text):
    assert _message(text) == json.loads(GOLDEN.read_text())[_label(text)]


def test_size_and_parse_errors():
    with pytest.raises(ScenarioFileError, match=rf"^bad.toml: -: too large: at most {MAX_FILE_BYTES} characters, "
                                                rf"got {MAX_FILE_BYTES + 1}$"):
        scenario_from_toml("#" * (MAX_FILE_BYTES + 1), source="bad.toml")
    with pytest.raises(ScenarioFileError, match=r"^bad.toml: -: not valid TOML: "):
        scenario_from_toml("duration = [", source="bad.toml")
    with pytest.raises(ScenarioFileError, match=r"^<string>: -: not usable TOML: nested too deeply$"):
        scenario_from_toml("x = " + "[" * 5000 + "]" * 5000)


if __name__ == "__main__" and sys.argv[1:] == ["--update"]:
    GOLDEN.write_text(json.dumps(_golden(), indent=1) + "\n")
