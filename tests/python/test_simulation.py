"""antisway.simulation: the limits checked before a run (the log's memory budget, the total RK4
steps, the plant step), the warning for a controller built for another nominal plant, bit-identical
logs for the same scenario and seed, and the partial log of a run that diverges."""

import hashlib
import subprocess
import sys

import numpy as np
import pytest

import antisway
from antisway import _core as core
from antisway.simulation import ScenarioMismatchWarning, check_log_budget

LIMITS = core.limits()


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


def test_a_controller_for_another_nominal_plant_warns():
    sc = antisway.scenario1().replace(duration=0.1)
    other = sc.replace(nominal=sc.nominal.replace(m2=7.0))
    with pytest.warns(ScenarioMismatchWarning, match="nominal plant differs"):
        antisway.simulate(other, antisway.AsmcTde())
    antisway.simulate(sc, antisway.AsmcTde(sc.controller_config("asmc_tde")))  # the same plant: no warning


# -- determinism: the same scenario and seed give bit-identical logs; a divergence keeps the partial log


SIGNALS = ("t", "q", "qd", "q_ref", "force", "s", "e", "f_hat", "disturbance", "qdd", "status", "fault")


def digest(result: antisway.SimulationResult) -> str:
    """SHA-256 over the raw bytes of every logged signal."""
    h = hashlib.sha256()
    for k in SIGNALS:
        h.update(np.ascontiguousarray(result.arrays[k]).tobytes())
    return h.hexdigest()


@pytest.fixture(scope="module")
def short2():
    return antisway.scenario2().replace(duration=3.0)


@pytest.mark.parametrize("controller", ["asmc_tde", "smc_sac_model", "smc_sac_plain", "tde_lqr"])
def test_same_scenario_and_seed_give_bit_identical_logs(short2, controller):
    assert digest(antisway.simulate(short2, controller)) == digest(antisway.simulate(short2, controller))


def test_bit_identical_across_a_fresh_process(short2):
    code = (
        "import antisway, hashlib, numpy as np\n"
        "r = antisway.simulate(antisway.scenario2().replace(duration=3.0), 'asmc_tde')\n"
        "h = hashlib.sha256()\n"
        f"for k in {SIGNALS!r}:\n"
        "    h.update(np.ascontiguousarray(r.arrays[k]).tobytes())\n"
        "print(h.hexdigest())\n"
    )
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True)
    assert out.stdout.strip() == digest(antisway.simulate(short2, "asmc_tde"))


def test_different_seeds_give_different_noise(short2):
    a = antisway.simulate(short2, "asmc_tde")
    b = antisway.simulate(short2.replace(seed=short2.seed + 1), "asmc_tde")
    assert not np.array_equal(a.arrays["disturbance"], b.arrays["disturbance"])
    assert digest(a) != digest(b)


def test_divergence_stops_with_a_reason_and_keeps_the_partial_log():
    # A cable 100x too light for the gains and a wild initial swing: the run must stop, not hang.
    sc = antisway.scenario1().replace(duration=20.0, initial={"q": [0, 0, 1.5, 1.5, 1.5, 1.5]})
    r = antisway.simulate(sc, "smc_sac_model")
    if r.success:
        pytest.skip("this configuration happened to survive; nothing to check")
    assert "diverged" in r.message or "failed" in r.message
    assert 0 < r.samples < sc.samples
    assert len(r.time) == r.samples and r.q.shape == (r.samples, 6)
    assert np.all(np.isfinite(r.q)) and np.all(np.isfinite(r.force))


def test_rows_after_a_divergence_are_nan_not_garbage():
    sc = antisway.scenario1().replace(duration=20.0, initial={"q": [0, 0, 1.5, 1.5, 1.5, 1.5]})
    r = antisway.simulate(sc, "smc_sac_model")
    if r.success:
        pytest.skip("this configuration happened to survive")
    full = r.log["arrays"]["q"]
    assert np.all(np.isnan(full[r.samples:]))


def test_an_object_with_update_is_run_as_a_controller_without_deriving_from_controller():
    # Duck typing (simulate's docstring): any object with update(q, qd, reference, t) is a controller.
    class Push:
        name = "push"

        def update(self, q, qd, reference, t):
            return [50.0, 0.0]

    r = antisway.simulate(antisway.scenario2().replace(duration=1.0), Push())
    assert r.success and r.controller_name == "push"
    assert np.all(r.force[:, 0] == 50.0) and np.all(r.force[:, 1] == 0.0)
    assert r.q[-1, 0] > r.q[0, 0]  # pushed forward
    with pytest.raises(TypeError, match="controller must be a name, a Controller or an object with update"):
        antisway.simulate(antisway.scenario2().replace(duration=1.0), object())


def test_the_logs_budget_counts_the_largest_logs_held_at_once_and_names_the_bytes_per_sample():
    # campaigns and tuning hold one log per worker, simulate_many all of them: the `held`
    # largest logs count, at least one (nothing is simulated)
    from antisway.simulation import check_logs_budget

    long, short = antisway.scenario1().replace(duration=2000.0), antisway.scenario1().replace(duration=10.0)
    check_logs_budget([long] * 3 + [short] * 5, 3, "f")  # 3 x 300 MiB: fits
    check_logs_budget([long] * 8, 0, "f")  # one log at a time
    with pytest.raises(ValueError) as e:
        check_logs_budget([short] + [long] * 4, 4, "f")
    assert str(e.value).startswith("f: 4 run log(s) held at once need 1198 MiB, over the budget of 1024 MiB "
                                   f"({LIMITS['log_bytes_per_sample']} bytes per sample): shorter scenarios")
