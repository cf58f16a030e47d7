"""antisway.simulation: the limits checked before a run (the log's memory budget, the total RK4
steps, the plant step) and the warning for a controller built for another nominal plant."""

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
