"""The configuration tree (antisway/config_tree.hpp and the binder, bindings/fields.hpp).

Every configuration class is built from plain dicts and lists (what tomllib gives) by one
recursive reader, from_dict(); to_dict(deep=True) gives it back as plain data. A bad value is
named by its full path below the configuration, an unknown key with the closest known one.
"""

from __future__ import annotations

import inspect
import math
import pickle

import pytest
import tomli_w

import antisway
from antisway import _core as core
from antisway.io import parse_toml

CLASSES = [obj for obj in vars(core).values()
           if inspect.isclass(obj) and callable(getattr(obj, "fields", None)) and callable(getattr(obj, "members", None))]
MOVE = {"at": 0.0, "goal": [1.0, 1.0], "duration": [5.0, 5.0]}


@pytest.mark.parametrize("cls", CLASSES, ids=lambda c: c.__name__)
def test_every_configuration_reads_back_its_plain_dict(cls):
    value = cls()
    data = value.to_dict(deep=True)
    assert cls.from_dict(data) == value
    assert cls.from_dict({}) == value


@pytest.mark.parametrize("cls", CLASSES, ids=lambda c: c.__name__)
def test_every_configuration_survives_toml(cls):
    value = cls()
    text = tomli_w.dumps(value.to_dict(deep=True))
    assert cls.from_dict(parse_toml(text)) == value


def test_the_whole_simulation_tree_reads_from_plain_data():
    sim = core.SimulationConfig.from_dict({
        "duration": 12.0,
        "plant": {"m2": 6.0},
        "initial": {"q": [0, 0, 0.1, 0, 0, 0]},
        "reference": {"moves": [MOVE, {"at": 2.0, "goal": [2.0, 0.5], "duration": [4.0, 3.0]}],
                      "limits": {"max_velocity": [1.0, 1.0]}},
        "sensors": {"noise_std": [0.001] * 6},
        "estimator": {"kind": "kalman", "nominal": {"l1": 1.1}},
        "disturbance": {"kind": "white_noise", "stddev": [1.0] * 6},
    })
    assert sim.plant.m2 == 6.0 and sim.initial.q[2] == 0.1 and sim.reference.moves[1].at == 2.0
    assert sim.estimator.kind == "kalman" and sim.estimator.nominal.l1 == 1.1
    assert sim.disturbance.kind == "white_noise" and list(sim.reference.limits.max_velocity) == [1.0, 1.0]
    assert core.SimulationConfig.from_dict(sim.to_dict(deep=True)) == sim
    assert pickle.loads(pickle.dumps(sim)) == sim
    assert core.SimulationConfig(**sim.to_dict()) == sim


@pytest.mark.parametrize("data, message", [
    ({"reference": {"moves": [MOVE, {**MOVE, "at": 1.0, "duration": [0, 1]}]}},
     "reference.moves[1].duration[0]: must be > 0 and finite, or NaN (not given) (got 0)"),
    ({"plant": {"m22": 1.0}}, "plant.m22: unknown key; did you mean m2?"),
    ({"estimator": {"nominal": {"l11": 1.0}}}, "estimator.nominal.l11: unknown key; did you mean l1?"),
    ({"durationn": 3.0}, "durationn: unknown key; did you mean duration?"),
    ({"initial": {"q": [0, 0, 1.6, 0, 0, 0]}},
     "initial.q[th1]: must be below divergence_angle (1.5707963267948966) in magnitude (got 1.6)"),
    ({"initial": {"qd": [0, 0, 0, 0, 0, math.nan]}}, "initial.qd[5]: must be finite (got nan)"),
    ({"plant": {"m1": -1.0}}, "plant.m1: must be in (0, 1e+06] and finite (got -1)"),
    ({"plant": 3}, "plant: must be a CraneParams or a table of its fields, got 3"),
    ({"reference": {"moves": 3}}, "reference.moves: must be a sequence of Move (or of tables of its fields), got 3"),
    ({"reference": {"moves": [MOVE, 7]}}, "reference.moves[1]: must be a Move or a table of its fields, got 7"),
    ({"estimator": {"kind": "guess"}}, "estimator.kind: must be one of 'truth', 'difference', 'kalman', got 'guess'"),
    ({"duration": "long"}, "duration: must be a real number, got 'long'"),
    ({"sensors": {"noise_std": [1.0] * 6}},
     "estimator.kind: is 'truth' (the controller is given the exact state), which ignores the sensors: with "
     "sensors that are not ideal choose 'difference' or 'kalman'"),
])
def test_a_bad_value_is_named_by_its_full_path(data, message):
    with pytest.raises(antisway.ConfigError) as info:
        core.SimulationConfig.from_dict(data)
    assert str(info.value) == message
    assert info.value.owner == "SimulationConfig"
    assert info.value.field == message.split(":")[0]


def test_an_unknown_key_far_from_every_known_one_lists_them():
    with pytest.raises(antisway.ConfigError) as info:
        core.CraneParams.from_dict({"zzz": 1.0})
    assert str(info.value).startswith("zzz: unknown key (known: M1, M2, m1, m2, l1, l2, g, ")


def test_the_moves_cap_is_checked_before_any_move_is_read():
    n = core.limits()["max_moves"] + 1
    with pytest.raises(antisway.ConfigError, match=rf"^reference.moves: must hold at most {n - 1} moves \(got {n}\)$"):
        core.SimulationConfig.from_dict({"reference": {"moves": [None] * n}})


def test_the_controller_configurations_nest_as_in_cpp():
    cfg = core.TdeLqrConfig.from_dict({"Q": [1, 1, 1, 1, 1, 1], "limit": {"max_force": [100.0, 100.0]},
                                      "faults": {"max_hold_samples": 3}})
    assert list(cfg.limit.max_force) == [100.0, 100.0] and cfg.faults.max_hold_samples == 3
    assert [m["name"] for m in core.TdeLqrConfig.members()] == ["limit", "faults", "nominal"]
    assert [m["name"] for m in core.ShapedPdConfig.members()] == ["shaper", "limit", "faults", "nominal"]
    with pytest.raises(antisway.ConfigError, match=r"^faults\.max_hold_sample: unknown key; did you mean max_hold_samples\?$"):
        core.TdeLqrConfig.from_dict({"faults": {"max_hold_sample": 3}})


def test_the_initial_state_is_a_configuration_of_its_own():
    sim = core.SimulationConfig(initial=core.State(q=[0, 0, 0.1, 0, 0, 0]))
    assert sim.initial == core.State.from_dict({"q": [0, 0, 0.1, 0, 0, 0]})
    assert [m["name"] for m in core.SimulationConfig.members()] == [
        "plant", "initial", "disturbance", "reference", "sensors", "estimator", "actuator", "hoist",
        "operator", "envelope"]


def test_the_disturbance_has_a_field_table_with_an_exact_64_bit_seed():
    table = {f["name"]: f for f in core.Disturbance.fields()}
    assert list(table) == ["kind", "amplitude", "omega", "phase", "stddev", "seed"]
    assert table["kind"]["choices"] == ["none", "harmonic", "white_noise", "table"]
    assert (table["seed"]["kind"], table["seed"]["rule"]) == ("integer", "an integer in [0, 18446744073709551615]")
    assert table["stddev"]["rule"] == "each >= 0 and finite" and table["omega"]["unit"] == "rad/s"
    top = 2**64 - 1
    cfg = core.SimulationConfig.from_dict({"disturbance": {"kind": "white_noise", "stddev": [1.0] * 6, "seed": top}})
    assert cfg.disturbance.seed == top and type(cfg.disturbance.seed) is int
    assert cfg.to_dict(deep=True)["disturbance"]["seed"] == top
    assert pickle.loads(pickle.dumps(cfg.disturbance)).seed == top
    near = core.Disturbance.white_noise([1.0] * 6, 2**53 + 1)  # not a double: a double path would give 2**53
    assert pickle.loads(pickle.dumps(near)).seed == 2**53 + 1 and near != core.Disturbance.white_noise([1.0] * 6, 2**53)


@pytest.mark.parametrize("seed, message", [
    (2**64, "disturbance.seed: must be an integer in [0, 18446744073709551615] (got 18446744073709551616)"),
    (-1, "disturbance.seed: must be an integer in [0, 18446744073709551615] (got -1)"),
    (1.5, "disturbance.seed: must be an integer (not a fraction), got 1.5"),
    ("7", "disturbance.seed: must be an integer, got '7'"),
    (True, "disturbance.seed: must be an integer, got True")])
def test_the_disturbance_seed_is_refused_at_the_door_naming_its_path(seed, message):
    with pytest.raises(core.ConfigError) as info:
        core.SimulationConfig.from_dict({"disturbance": {"kind": "white_noise", "stddev": [1.0] * 6, "seed": seed}})
    assert str(info.value) == message
    assert info.value.field == "disturbance.seed"


def test_a_disturbance_state_is_read_through_its_field_table():
    state = core.Disturbance.white_noise([1.0] * 6, 5).to_dict()
    with pytest.raises(core.ConfigError, match=r"^Disturbance\.seed must be an integer in \[0, 18446744073709551615\] "
                                               r"\(got 18446744073709551616\)$"):
        core.Disturbance.__new__(core.Disturbance).__setstate__(dict(state, seed=2**64))
    with pytest.raises(core.ConfigError, match=r"^Disturbance\.kind must be one of 'none', 'harmonic', 'white_noise', "
                                               r"'table', got 'wind'$"):
        core.Disturbance.__new__(core.Disturbance).__setstate__(dict(state, kind="wind"))
    assert core.Disturbance.harmonic([1.0] * 6, [2.0] * 6, [0.0] * 6).amplitude.tolist() == [1.0] * 6


def test_did_you_mean_is_difflibs_closest_match_for_any_key():
    import difflib
    import random

    rng = random.Random(26)
    known = core.CraneParams.field_names()
    keys = ["m22", "l_1", "Ml", "d__4", "ÿm1", "m1" * 120, "x" * 250] + [
        "".join(rng.choice("mld_12g") for _ in range(rng.randint(1, 6))) for _ in range(200)]
    picked = 0
    for key in keys:
        if key in known:
            continue
        with pytest.raises(core.ConfigError) as info:
            core.CraneParams.from_dict({key: 1.0})
        close = difflib.get_close_matches(key, known, 1, 0.6)
        expected = f"{key}: unknown key; did you mean {close[0]}?" if close else \
            f"{key}: unknown key (known: {', '.join(known)})"
        assert str(info.value) == expected
        picked += bool(close)
    assert picked > 50
