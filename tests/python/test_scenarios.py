"""Scenario presets against Table 1 of the paper, the Scenario and its TOML round trip (reading
scenario files, their defaults, bases and refusals: test_scenario_file.py). The Scenario is
antisway.scenario with its parts antisway._scenario_gains (the families' gains),
antisway._scenario_checks (the refusals of its own values) and antisway._scenario_dicts (its
records as file tables)."""

from __future__ import annotations

import math
import pickle
from pathlib import Path

import numpy as np
import pytest

import antisway
from antisway.presets import CRANE_PRESETS, PRESETS, crane_scenario, scenario1, scenario2
from antisway._core import SimulationConfig
from antisway.scenario import GAIN_SETS, Scenario
from antisway.scenario_file import ScenarioFileError, get_scenario, load_scenario, scenario_from_toml

PI = math.pi


# -- presets = Table 1 ------------------------------------------------------------------------

@pytest.mark.parametrize("make", [scenario1, scenario2])
def test_common_table1_conditions(make):
    sc = make()
    assert list(sc.initial.q) == [0.0, 0.0, 0.052, 0.052, 0.052, 0.052]
    assert list(sc.initial.qd) == [0.0] * 6
    assert sc.duration == 50.0
    assert sc.T == 0.002
    assert sc.plant_step == pytest.approx(0.0005)
    assert sc.substeps == 4
    assert list(sc.reference.start) == [0.0, 0.0]
    assert list(sc.reference.goal) == [3.0, 3.0]
    assert list(sc.reference.duration) == [30.0, 20.0]  # T_x, T_y
    assert sc.arrival_time == 30.0
    assert sc.samples == 25001
    # reference is the quintic of eq. 23-24 and at rest at both ends
    for tt, pos in ((0.0, [0, 0]), (30.0, [3, 3]), (45.0, [3, 3])):
        p, v, a = sc.reference.sample(tt)
        np.testing.assert_allclose(p, pos, atol=1e-12)
        np.testing.assert_allclose(v, 0, atol=1e-12)
        np.testing.assert_allclose(a, 0, atol=1e-12)
    tau = 10.0 / 30.0
    assert sc.reference.sample(10.0)[0][0] == pytest.approx(3 * (6 * tau**5 - 15 * tau**4 + 10 * tau**3))
    # paper's parameters (section 4) as the controllers' nominal model
    n = sc.nominal
    assert (n.M1, n.M2, n.m1, n.m2, n.l1, n.l2, n.g) == (15.0, 35.0, 5.0, 5.0, 1.0, 0.2, 9.8)
    # Table 1 gains; SMC-SAC's Lambda_s, K_s after eq. 25
    a = sc.controller_config("asmc_tde")
    np.testing.assert_array_equal(a.Gamma, [12, 15])
    np.testing.assert_array_equal(a.M_const, [0.7, 0.7])
    np.testing.assert_array_equal(a.Lambda, [1.5, 2.5])
    np.testing.assert_array_equal(a.K, [5, 10])
    assert a.T == 0.002
    s = sc.controller_config("smc_sac")
    np.testing.assert_array_equal(s.Lambda, [10, 13])
    np.testing.assert_array_equal(s.K, [5, 10])
    np.testing.assert_array_equal(s.Gamma, [12, 15])


def test_scenario1_harmonic_disturbance_of_table1():
    sc = scenario1()
    assert sc.plant == sc.nominal == antisway.CraneParams()
    d = sc.disturbance
    assert d.kind == "harmonic"
    np.testing.assert_allclose(d.amplitude, [8, 8, 0.4, 0.4, 0.4, 0.4])
    np.testing.assert_allclose(d.omega, [105 * PI, 85 * PI, 85 * PI, 85 * PI, 100 * PI, 100 * PI])
    np.testing.assert_allclose(d.phase, [PI / 6, 2 * PI / 3, 0, 0, 0, 0])
    t = 0.0123
    expect = [8 * math.sin(105 * PI * t + PI / 6), 8 * math.sin(85 * PI * t + 2 * PI / 3), 0.4 * math.sin(85 * PI * t),
              0.4 * math.sin(85 * PI * t), 0.4 * math.sin(100 * PI * t), 0.4 * math.sin(100 * PI * t)]
    np.testing.assert_allclose(d.at(t), expect, rtol=1e-12, atol=1e-12)


def test_scenario2_parameter_change_and_noise():
    sc = scenario2()
    assert sc.plant.m2 == 6.0 and sc.plant.l1 == 1.2
    assert sc.nominal.m2 == 5.0 and sc.nominal.l1 == 1.0
    assert sc.plant.replace(m2=5.0, l1=1.0) == sc.nominal  # nothing else differs
    assert sc.controller_config("asmc_tde").nominal == sc.nominal
    d = sc.disturbance
    assert d.kind == "white_noise"
    np.testing.assert_array_equal(d.stddev, [8, 8, 0.4, 0.4, 0.4, 0.4])
    assert sc.seed == d.seed == 2026
    # one value per control period k, zero mean, the documented standard deviation
    k = np.arange(0, 20000)
    v = d.sample(k * 0.002 + 0.0007, intervals=k)
    np.testing.assert_allclose(v.std(axis=0), [8, 8, 0.4, 0.4, 0.4, 0.4], rtol=0.03)
    np.testing.assert_allclose(v.mean(axis=0) / np.array([8, 8, 0.4, 0.4, 0.4, 0.4]), 0, atol=0.03)
    np.testing.assert_array_equal(d.at(0.0101, 5), d.at(0.0119, 5))  # same control period
    assert not np.array_equal(d.at(0.0101, 5), d.at(0.0121, 6))


def test_scenario2_is_overridable():
    sc = scenario2(seed=7, noise_stddev=[1, 2, 0, 0, 0, 0.1], m2=7.0, l1=1.5)
    assert sc.seed == sc.disturbance.seed == 7
    np.testing.assert_array_equal(sc.disturbance.stddev, [1, 2, 0, 0, 0, 0.1])
    assert (sc.plant.m2, sc.plant.l1) == (7.0, 1.5)
    # the scenario seed drives the noise, also through replace()
    r = scenario2().replace(seed=11)
    assert r.disturbance.seed == 11
    assert not np.array_equal(r.disturbance.at(0.5, 250), scenario2().disturbance.at(0.5, 250))
    assert scenario2() == scenario2() and scenario2() != r


def test_replace_T_keeps_substeps_and_the_one_time_base():
    sc = scenario2().replace(T=0.001)
    assert sc.T == 0.001 and sc.substeps == 4 and sc.plant_step == pytest.approx(0.00025)
    assert sc.controller_config("asmc_tde").T == 0.001
    assert sc.controller_config("tde_lqr").T == 0.001
    # the simulator takes the period from the controller: the run has round(duration / T) + 1 rows
    r = antisway.simulate(sc.replace(duration=0.1), "asmc_tde")
    assert r.samples == 101 and r.summary.period == 0.001


@pytest.mark.parametrize("field,value,match", [
    ("duration", 0.0, "duration"),
    ("duration", math.inf, "duration"),
    ("T", -1.0, "T"),
    ("substeps", 0, "substeps"),
    ("substeps", 10_001, "substeps"),
    ("substeps", 2.5, "substeps"),
    ("seed", -1, "seed"),
    ("seed", 2**64, "seed"),
    ("seed", 1.5, "seed"),
    ("divergence_angle", 2.0, "divergence_angle"),
    ("initial", {"q": [0, 0, 0, 0, 0]}, r"initial\.q"),
    ("initial", {"q": [0, 0, 2.0, 0, 0, 0]}, r"initial\.q"),
    ("initial", {"qd": [0, 0, 0, 0, 0, math.nan]}, r"initial\.qd"),
    ("name", "../x", "name"),
    ("gains", {"asmc_tde": {"Lambda": [1, -1]}}, "Lambda"),
    ("gains", {"asmc_tde": {"T": 0.001}}, "T"),
    ("gains", {"lqr": {}}, "family"),
])
def test_scenario_validation_names_the_field(field, value, match):
    with pytest.raises(ValueError, match=match):
        scenario1().replace(**{field: value})


@pytest.mark.parametrize("old, new", [("q0", "initial"), ("qd0", "initial"), ("start", "reference_start")])
def test_a_renamed_keyword_is_refused_naming_the_new_one(old, new):
    with pytest.raises(ValueError, match=rf"Scenario\.{old} was renamed: use {new}\b"):
        scenario1().replace(**{old: [0.0] * 6})


def test_the_scenario_is_a_thin_view_of_its_simulation_tree():
    sc = scenario2()
    sim = sc.simulation
    assert isinstance(sim, SimulationConfig) and sc.simulation_config() is sim
    assert sc.plant == sim.plant and sc.initial == sim.initial and sc.duration == sim.duration
    assert list(sc.reference_start) == list(sim.reference.start) and sc.moves == tuple(sim.reference.moves)
    assert sim.estimator.nominal == sc.nominal and sim.sensors.seed == sc.seed and sim.disturbance.seed == sc.seed
    assert set(sc.controllers) == set(GAIN_SETS) and sc.controllers["tde_lqr"] == sc.controller_config("tde_lqr")
    changed = sc.replace(duration=7.0, initial={"q": [0, 0, 0.1, 0, 0, 0]})
    assert changed.simulation == sim.replace(duration=7.0, initial={"q": [0, 0, 0.1, 0, 0, 0]})


def test_scenario_is_immutable_and_picklable():
    sc = scenario2()
    with pytest.raises(Exception):
        sc.duration = 3.0  # type: ignore[misc]
    q = sc.initial.q  # a copy: writing it leaves the scenario as it was
    q[0] = 1.0
    assert sc.initial.q[0] == 0.0
    assert pickle.loads(pickle.dumps(sc)) == sc
    assert "scenario2" in repr(sc)


def test_get_scenario():
    assert get_scenario("scenario1") == scenario1()
    assert get_scenario(scenario2()) == scenario2()
    with pytest.raises(ValueError, match="unknown scenario"):
        get_scenario("scenario3")


# -- scenario files ---------------------------------------------------------------------------

@pytest.mark.parametrize("make", [scenario1, scenario2])
def test_toml_round_trip(make, tmp_path):
    sc = make()
    p = tmp_path / f"{sc.name}.toml"
    p.write_text(sc.to_toml(), encoding="utf-8")
    assert load_scenario(p) == sc


DOCS = Path(__file__).resolve().parents[2] / "docs"
PRESET_MAKERS = {**PRESETS, **{f"crane_{n}": (lambda n=n: crane_scenario(n)) for n in CRANE_PRESETS}}


@pytest.mark.parametrize("make", [*PRESET_MAKERS.values(), *(lambda p=p: load_scenario(p) for p in sorted(
    [*DOCS.glob("scenarios/*.toml"), *DOCS.glob("tuned/*.toml")]))],
    ids=[*PRESET_MAKERS, *(p.name for p in sorted([*DOCS.glob("scenarios/*.toml"), *DOCS.glob("tuned/*.toml")]))])
def test_every_preset_and_scenario_file_in_docs_reads_back_equal_from_its_toml(make):
    sc = make()
    assert scenario_from_toml(sc.to_toml()) == sc


def test_to_toml_is_written_by_tomli_w_and_parses_back_to_to_dict():
    import tomli_w

    from antisway.io import parse_toml

    table = scenario1().replace(name="tab", disturbance=antisway.Disturbance.table([0.0, 1.0], np.array(
        [[0, 0, 0, 0, 0, 0], [2.5, 0, 0, 0, 0, -1e-3]], dtype=float)))
    for sc in (scenario1(), scenario2(), table):
        text = sc.to_toml()
        assert text.startswith("# antisway scenario file")
        body = "".join(line + "\n" for line in text.splitlines() if not line.startswith("#"))
        assert body == tomli_w.dumps(sc.to_dict())  # the serialiser is tomli_w, nothing hand-written
        assert parse_toml(text) == sc.to_dict()
        assert scenario_from_toml(text) == sc


# -- a fault bound below the scenario's own positions is refused when the file is read ------------

@pytest.mark.parametrize("text, keys", [
    ('[gains.tde_lqr.faults]\nmax_abs_position = 1\n[[reference.moves]]\nat = 0.0\ngoal = [5, 0]\n'
     'duration = [30, 20]\n',
     ("gains.tde_lqr.faults.max_abs_position", "reference.moves[0].goal")),
    ('[gains.asmc_tde.faults]\nmax_abs_position = 2\n[[reference.moves]]\nat = 0\ngoal = [1, 1]\nduration = [5, 5]\n'
     '[[reference.moves]]\nat = 10\ngoal = [1, 3]\nduration = [5, 5]\n',
     ("gains.asmc_tde.faults.max_abs_position", "reference.moves[1].goal")),
    ('[reference]\nstart = [2, 0]\n[gains.tde_lqr.faults]\nmax_abs_position = 1\n[[reference.moves]]\n'
     'at = 0.0\ngoal = [0.5, 0]\nduration = [30, 20]\n', ("gains.tde_lqr.faults.max_abs_position", "reference.start")),
    ('[gains.smc_sac.faults]\nmax_abs_angle = 0.04\n', ("gains.smc_sac.faults.max_abs_angle", "initial.q[2]")),
    ('[gains.shaped_pd.faults]\nmax_abs_velocity = 0.5\n[initial]\nqd = [1, 0, 0, 0, 0, 0]\n',
     ("gains.shaped_pd.faults.max_abs_velocity", "initial.qd[0]")),
])
def test_a_fault_bound_below_the_scenarios_own_state_is_refused_naming_both_keys(text, keys):
    with pytest.raises(ScenarioFileError) as e:
        scenario_from_toml('base = "scenario1"\n' + text, "s.toml")
    assert all(k in str(e.value) for k in keys), str(e.value)


def test_a_fault_bound_at_the_goal_is_accepted():
    sc = scenario_from_toml('base = "scenario1"\n[gains.tde_lqr.faults]\nmax_abs_position = 3\n', "s.toml")
    assert sc.controller_config("tde_lqr").faults.max_abs_position == 3.0


@pytest.mark.parametrize("bad", [["1e3", "2", "0", "0", "0", "0"], [b"1", b"2", b"0", b"0", b"0", b"0"],
                                 [True, False, True, False, True, False], [1 + 2j, 0, 0, 0, 0, 0],
                                 np.array(["0"] * 6), [None] * 6])
def test_initial_vectors_refuse_what_is_not_a_real_number(bad):
    with pytest.raises(ValueError, match=r"initial\.qd"):
        scenario1().replace(initial={"qd": bad})


def test_scenario_file_header_cites_what_exists():
    import os
    import re

    repo = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
    header = antisway.scenario1().to_toml().splitlines()[0]
    for path in re.findall(r"docs/[\w./-]+\.md", header):
        assert os.path.exists(os.path.join(repo, path)), path
    assert "load_scenario" in header and antisway.load_scenario.__doc__


@pytest.mark.parametrize(
    "build, field",
    [
        (lambda: antisway.scenario1().replace(duration=0.0), "duration"),
        (lambda: antisway.scenario1().replace(duration=-1.0), "duration"),
        (lambda: antisway.scenario1().replace(T=float("nan")), "T"),
        (lambda: antisway.scenario1().replace(substeps=0), "substeps"),
        (lambda: antisway.scenario1().replace(substeps=2.5), "substeps"),
        (lambda: antisway.scenario1().replace(seed=-1), "seed"),
        (lambda: antisway.scenario1().replace(initial={"q": [0, 0, 0, 0, 0]}), "initial.q"),
        (lambda: antisway.scenario1().replace(initial={"q": [0, 0, 2.0, 0, 0, 0]}), "initial.q"),
        (lambda: antisway.scenario1().replace(gains={"asmc_tde": {"Lambda": [-1, 2]}}), "Lambda"),
        (lambda: antisway.scenario1().replace(gains={"tde_lqr": {"R": 0.0}}), "R"),
        (lambda: antisway.scenario1().replace(gains={"nope": {}}), "nope"),
        (lambda: antisway.scenario1().replace(gains={"asmc_tde": {"T": 0.001}}), "T"),
        (lambda: antisway.scenario2(noise_stddev=[1, 1, 1, 1, 1, -1]), "stddev"),
        (lambda: antisway.scenario1().replace(plant=antisway.CraneParams(l1=1.0).replace(l1=0.0)), "l1"),
    ],
)
def test_scenario_layer_refuses_bad_input_naming_the_field(build, field):
    with pytest.raises(ValueError) as e:
        build()
    assert field in str(e.value)


# -- to_dict() through TOML reads back equal: every preset and every file in docs/ and examples/ ----

ROOT = Path(__file__).resolve().parents[2]
#: TOML files of docs/ that are not scenario files: the campaigns (their base scenario is checked
#: instead) and the list of equivalent mutants.
_NOT_SCENARIOS = ("mutation_equivalent.toml",)


def _roundtrip_sources():
    files = sorted((ROOT / "docs").rglob("*.toml")) + sorted((ROOT / "examples").rglob("*.toml"))
    return list(PRESETS) + list(CRANE_PRESETS) + [f for f in files if f.name not in _NOT_SCENARIOS]


def _scenario_of(source):
    if isinstance(source, str):
        return PRESETS[source]() if source in PRESETS else crane_scenario(source)
    if source.parent.name == "campaigns" and "distributions" in source.read_text():
        from antisway.experiments.campaign_config import load_campaign_config

        return load_campaign_config(source).base
    return load_scenario(source)


@pytest.mark.parametrize("source", _roundtrip_sources(), ids=lambda s: s if isinstance(s, str) else s.name)
def test_to_dict_written_with_tomli_w_reads_back_an_equal_scenario(source):
    import tomli_w

    from antisway.io import parse_toml

    sc = _scenario_of(source)
    back = Scenario.from_dict(parse_toml(tomli_w.dumps(sc.to_dict())))
    assert back == sc
    assert back.simulation == sc.simulation and back.nominal == sc.nominal and back.T == sc.T
    assert back.controllers == sc.controllers and back.seed == sc.seed and back.name == sc.name


def test_from_dict_names_the_full_path_of_a_bad_key():
    with pytest.raises(antisway.ConfigError) as info:
        Scenario.from_dict({"reference": {"moves": [{"at": 0.0, "goal": [1, 1], "duration": [0, 1]}]}})
    assert info.value.field == "reference.moves[0].duration[0]"
    with pytest.raises(antisway.ConfigError, match=r"^gains\.tde_lqr\.R: must be > 0"):
        Scenario.from_dict({"gains": {"tde_lqr": {"R": 0.0}}})
    with pytest.raises(antisway.ConfigError, match=r"^plant\.m22: unknown key; did you mean m2\?$"):
        Scenario.from_dict({"plant": {"m22": 1.0}})
    with pytest.raises(antisway.ConfigError, match=r"^sensors\.seed: unknown key in a scenario: it is the scenario's seed$"):
        Scenario.from_dict({"sensors": {"seed": 3}})


DISTURBANCES = {"none": antisway.Disturbance.none(), "paper_harmonic": antisway.Disturbance.paper_harmonic(),
                "harmonic": antisway.Disturbance.harmonic([1.0, 2.0, 0.0, 0.0, 0.1, 0.0], [3.0] * 6, [0.5] * 6),
                "white_noise": antisway.Disturbance.white_noise([2.0, 1.0, 0.0, 0.0, 0.0, 0.0], 0),
                "table": antisway.Disturbance.table([0.0, 1.5, 4.0], [[0.0] * 6, [5.0, -2.0, 0, 0, 0, 0], [0.0] * 6])}


@pytest.mark.parametrize("kind", sorted(DISTURBANCES))
def test_a_scenarios_disturbance_table_is_the_configuration_trees_and_reads_back_from_toml(kind):
    """to_dict()'s [disturbance] is SimulationConfig.to_dict(deep=True)'s, less the white noise's
    seed (the scenario's own); written to TOML and read back, the scenario is equal."""
    sc = scenario2().replace(disturbance=DISTURBANCES[kind], seed=7)
    tree = sc.simulation.to_dict(deep=True)["disturbance"]
    tree.pop("seed", None)
    assert sc.to_dict()["disturbance"] == tree
    assert "seed" not in sc.to_dict()["disturbance"]
    back = scenario_from_toml(sc.to_toml())
    assert back == sc and back.disturbance == sc.disturbance
