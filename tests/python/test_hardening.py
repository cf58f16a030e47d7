"""Issue 13 (hardening): each case of the attack, the behaviour now (docs/reliability.md, section 7).

Items 1-7 (numbers and limits) and 14-15 here; the processes, files, signals and messages
(items 8-13, 16-17) in test_hardening_cli.py.
"""

import copy
import pickle

import numpy as np
import pytest

import antisway
from antisway import _core as core
from antisway.scenario_file import ScenarioFileError, scenario_from_toml
from antisway.simulation import ScenarioMismatchWarning, check_log_budget

LIMITS = core.limits()


# -- 1. memory budget ---------------------------------------------------------------------------

def test_one_run_over_the_log_budget_is_refused_with_the_estimate():
    with pytest.raises(antisway.ConfigError, match=r"duration.*memory budget of 1024 MiB.*needs 1048 MiB") as e:
        antisway.simulate(antisway.scenario1().replace(duration=7000.0), "asmc_tde")
    assert e.value.field == "duration"


def test_runs_held_together_are_checked_against_the_same_budget():
    sc = antisway.scenario1().replace(duration=2000.0)
    check_log_budget(sc, 1)  # 300 MiB: fits
    with pytest.raises(ValueError, match=r"4 run\(s\) of 2000 s .* need 1198 MiB .* longest duration that fits is "
                                         r"1709\.\d+ s"):
        check_log_budget(sc, 4)
    assert LIMITS["log_bytes_per_sample"] == 314 and LIMITS["max_log_bytes"] == 2**30


# -- 2. total RK4 steps -------------------------------------------------------------------------

def test_total_rk4_steps_are_limited_and_the_error_states_the_estimate():
    sc = antisway.scenario1().replace(duration=1000.0, substeps=10_000)  # plant step 2e-7 s
    with pytest.raises(antisway.ConfigError, match=r"at most 1e\+09 RK4 steps .*this run needs 5e\+09"):
        antisway.simulate(sc, "asmc_tde")


def test_a_plant_step_above_the_cap_is_refused():
    # Since TDE-LQR is designed for T in [1, 10] ms (issue 11), a scenario's period is refused
    # above 10 ms before anything runs, so its plant step T / substeps cannot pass the 0.01 s
    # cap either; the C++ cap itself is held by Simulation.PlantStepIsCapped (ctest).
    with pytest.raises(antisway.ConfigError, match=r"TdeLqrConfig\.T must be in \[0\.001, 0\.01\]"):
        antisway.simulate(antisway.scenario1().replace(T=0.1, substeps=1), "asmc_tde")


def _sample(ref, t):
    pos, vel, acc = ref.sample(t)
    return antisway.ReferenceSample(pos=pos, vel=vel, acc=acc)


# -- 3. a time stamp far ahead ------------------------------------------------------------------

@pytest.mark.parametrize("ahead", [1e308, 10.0])
def test_one_time_stamp_far_ahead_is_bridged_like_any_bad_sample(ahead):
    ctrl = antisway.AsmcTde()
    ref = antisway.QuinticReference()
    q = np.zeros(6)
    t = 0.0
    for _ in range(50):
        out = ctrl.update(q, q, _sample(ref, t), t)
        t += 0.002
    held = out.force
    bad = ctrl.update(q, q, _sample(ref, t), t + ahead)
    assert bad.fault == core.MeasurementFault.TIME_JUMP and bad.status == core.ControlStatus.HOLDING_FORCE
    assert np.array_equal(bad.force, held)
    for _ in range(10):
        t += 0.002
        assert ctrl.update(q, q, _sample(ref, t), t).status == core.ControlStatus.OK


def test_max_time_step_is_a_fault_policy_field():
    f = next(x for x in core.FaultPolicy.fields() if x["name"] == "max_time_step")
    assert f["unit"] == "periods" and (f["lo"], f["hi"]) == (1.0, 1e6)
    assert core.FaultPolicy().max_time_step == 10.0
    with pytest.raises(antisway.ConfigError, match="max_time_step"):
        core.FaultPolicy(max_time_step=0.5)


# -- 4. gains validated by construction ---------------------------------------------------------

def test_lqr_weights_without_a_gain_fail_when_the_scenario_is_built_naming_the_key():
    with pytest.raises(ScenarioFileError, match=r"gains\.tde_lqr\.Q, R.*no stabilising (discrete )?LQR solution"):
        scenario_from_toml('base = "scenario1"\n[gains.tde_lqr]\nR = 1e-300\n')
    with pytest.raises(antisway.ConfigError, match="stabilising"):
        antisway.scenario1().replace(gains={"tde_lqr": {"R": 1e-300}})


# -- 5. physical ranges, the plant's chart and step -----------------------------------------------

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


def test_plant_refuses_the_singular_chart_and_caps_the_step():
    with pytest.raises(antisway.ConfigError, match=r"Plant\.q0\[2\].*pi/2"):
        antisway.Plant(antisway.CraneParams(), [0, 0, np.pi / 2, 0, 0, 0], np.zeros(6))
    p = antisway.Plant(antisway.CraneParams(), [0, 0, 0.1, 0, 0, 0], np.zeros(6))
    with pytest.raises(ValueError, match=r"Plant\.step: dt must be in \(0, 0\.01\]"):
        p.step([0, 0], None, 10.0)
    assert p.t == 0.0 and p.q[2] == 0.1
    p.step([0, 0], None, 0.01)


# -- 6. input sizes ------------------------------------------------------------------------------

def test_description_file_and_table_sizes_are_capped(tmp_path):
    with pytest.raises(ScenarioFileError, match="description.*at most 10000 characters"):
        scenario_from_toml('description = "' + "x" * 20_000 + '"\n')
    with pytest.raises(ValueError, match="description must be at most"):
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


# -- 7. type coercion and NaN --------------------------------------------------------------------

@pytest.mark.parametrize("bad", [["0"] * 6, "000000", np.zeros(6, dtype=complex), [1j, 0, 0, 0, 0, 0],
                                 np.array([None] * 6)])
def test_arrays_must_hold_real_numbers(bad):
    with pytest.raises(ValueError, match=r"forward_dynamics: q must be a sequence of 6 real numbers"):
        antisway.forward_dynamics(antisway.CraneParams(), bad, np.zeros(6), [0, 0])


def test_configuration_vectors_must_hold_real_numbers():
    with pytest.raises(ValueError, match=r"SlidingModeConfig\.Gamma must be a sequence of 2 real numbers"):
        antisway.SlidingModeConfig(Gamma=np.array([1 + 1j, 1.0]))
    with pytest.raises(ValueError, match=r"State\.q must be a sequence of 6 real numbers"):
        core.SimulationConfig(initial={"q": ["0"] * 6})


def test_nan_times_are_refused_everywhere():
    with pytest.raises(ValueError, match=r"Disturbance\.at: t must be finite"):
        antisway.Disturbance.paper_harmonic().at(float("nan"))
    with pytest.raises(ValueError, match=r"Disturbance\.sample: times must be finite"):
        antisway.Disturbance.paper_harmonic().sample([0.0, float("nan")])
    with pytest.raises(ValueError, match=r"QuinticReference\.sample: t must not be NaN"):
        antisway.QuinticReference().sample(float("nan"))


# -- 14. copies and pickles ----------------------------------------------------------------------

def _ran(ctrl, n=40):
    ref = antisway.QuinticReference()
    rng = np.random.default_rng(1)
    for k in range(n):
        q = np.r_[ref.sample(k * 0.002)[0], 0.01 * rng.standard_normal(4)]
        ctrl.update(q, 0.1 * rng.standard_normal(6), _sample(ref, k * 0.002), k * 0.002)
    return ctrl


@pytest.mark.parametrize("make, tde", [(antisway.AsmcTde, True), (lambda: antisway.SmcSac("model"), False),
                                       (antisway.TdeLqr, True)])
def test_copies_keep_the_full_state_and_pickle_refuses_a_used_controller(make, tde):
    a = _ran(make())
    b, c, fresh = copy.deepcopy(a), copy.copy(a), make()
    q, qd = np.full(6, 0.02), np.full(6, -0.3)
    r = antisway.ReferenceSample(pos=[0.1, 0.1])
    t = 40 * 0.002
    want = a.update(q, qd, r, t).force
    assert np.array_equal(b.update(q, qd, r, t).force, want)  # the TDE history came along
    assert np.array_equal(c.update(q, qd, r, t).force, want)
    if tde:  # SMC-SAC has no history to lose: only its fault state
        assert not np.array_equal(fresh.update(q, qd, r, t).force, want)  # what a config-only copy gives
    with pytest.raises(TypeError, match="cannot pickle a controller that has run"):
        pickle.dumps(a)
    a.reset()
    assert type(pickle.loads(pickle.dumps(a))) is type(a)


def test_plant_pickles_and_copies_with_state_and_time():
    p = antisway.Plant(antisway.CraneParams(m2=6.0), [0, 0, 0.1, 0, 0.2, 0], np.zeros(6))
    for _ in range(10):
        p.step([1.0, 2.0], None, 0.001)
    for b in (pickle.loads(pickle.dumps(p)), copy.deepcopy(p), copy.copy(p)):
        assert np.array_equal(b.q, p.q) and np.array_equal(b.qd, p.qd) and b.t == p.t and b.params == p.params
        b.step([1.0, 2.0], None, 0.001)
    assert p.t == pytest.approx(0.01)


# -- 15. a controller object for another plant ---------------------------------------------------

def test_a_controller_for_another_nominal_plant_warns():
    sc = antisway.scenario1().replace(duration=0.1)
    other = sc.replace(nominal=sc.nominal.replace(m2=7.0))
    with pytest.warns(ScenarioMismatchWarning, match="nominal plant differs"):
        antisway.simulate(other, antisway.AsmcTde())
    antisway.simulate(sc, antisway.AsmcTde(sc.controller_config("asmc_tde")))  # the same plant: no warning


def test_a_used_controller_still_runs_in_a_process_pool():
    from concurrent.futures import ProcessPoolExecutor

    used = _ran(antisway.AsmcTde())
    sc = antisway.scenario1().replace(duration=0.2)
    with ProcessPoolExecutor(1) as ex:  # simulate_many hands each run a reset copy, which pickles
        got = antisway.simulate_many([sc], used, executor=ex)
    assert got[0].samples == antisway.simulate(sc, antisway.AsmcTde()).samples
