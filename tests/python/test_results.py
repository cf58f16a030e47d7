"""antisway.simulate, SimulationResult (antisway.result, antisway._result_signals) and compare: zero-copy
logs, a GIL-free run, the result API."""

from __future__ import annotations

import threading
import time

import numpy as np
import pytest

import antisway
from antisway import _core, simulation as simulation_mod
from antisway.controllers import SMC_SAC_ALIAS, resolve
from antisway.metrics import INDICES, OUTPUTS


@pytest.fixture(scope="module")
def short():
    """Scenario 1 shortened to 6 s (the first seconds carry the whole transient)."""
    return antisway.scenario1(duration=6.0)


@pytest.fixture(scope="module")
def run(short):
    return antisway.simulate(short, "asmc_tde")


def test_result_shapes_and_summary(run, short):
    n = short.samples
    assert run.success and run.message == "completed" and run.status == antisway.SimulationStatus.COMPLETED
    assert run.samples == n and run.t_end == pytest.approx(6.0)
    assert run.time.shape == (n,) and run.time[1] == pytest.approx(0.002)
    for a, cols in ((run.q, 6), (run.qd, 6), (run.qdd, 6), (run.disturbance, 6), (run.force, 2), (run.reference, 2),
                    (run.reference_velocity, 2), (run.reference_acceleration, 2), (run.tracking_error, 2),
                    (run.sliding_surface, 2), (run.error, 2), (run.f_hat, 2)):
        assert a.shape == (n, cols)
    np.testing.assert_array_equal(run.q[0], short.initial.q)
    np.testing.assert_array_equal(run.tracking_error, run.q[:, :2] - run.reference)
    # the combined error of eq. 7 is the tracking error minus q_lu (nominal lengths)
    q_lu = np.column_stack([run.q[:, 2] + 0.2 * run.q[:, 4], run.q[:, 3] + 0.2 * run.q[:, 5]])
    np.testing.assert_allclose(run.error, run.tracking_error - q_lu, atol=1e-12)
    np.testing.assert_allclose(run.disturbance, short.disturbance.sample(run.time), atol=1e-12)
    assert run.controller_name == "asmc_tde" and run.controller_kind == "asmc_tde"
    assert "asmc_tde" in repr(run)


def test_zero_copy_arrays_are_the_simulator_arrays(short, monkeypatch):
    seen = {}
    real = _core._simulate

    def spy(*args, **kw):
        out = real(*args, **kw)
        seen["log"] = out
        return out

    monkeypatch.setattr(simulation_mod._core, "_simulate", spy)
    r = antisway.simulate(short, "smc_sac_plain")
    arrays = seen["log"]["arrays"]
    for name, attr in (("t", "time"), ("q", "q"), ("qd", "qd"), ("force", "force"), ("q_ref", "reference"),
                       ("s", "sliding_surface"), ("qdd", "qdd"), ("f_hat", "f_hat"), ("disturbance", "disturbance")):
        got = getattr(r, attr)
        assert got is arrays[name], name
        assert np.shares_memory(got, arrays[name])
        assert got.flags.owndata  # the C++ loop wrote straight into these arrays; no view, no copy
    assert r.log is seen["log"]
    assert not r.q.flags.writeable  # results are read-only


def test_gil_is_released_during_a_run():
    # Size the run to take about 0.6 s of C++ time on this machine.
    t0 = time.perf_counter()
    antisway.simulate(antisway.scenario1(duration=20.0), "asmc_tde")
    per_second = (time.perf_counter() - t0) / 20.0
    sc = antisway.scenario1(duration=float(min(5000.0, max(50.0, 0.6 / per_second))))
    done = threading.Event()
    out = {}

    def worker():
        out["r"] = antisway.simulate(sc, "asmc_tde")
        done.set()

    stamps = []
    th = threading.Thread(target=worker)
    start = time.perf_counter()
    th.start()
    while not done.is_set():
        stamps.append(time.perf_counter())
        sum(range(200))  # pure-Python work: needs the GIL
    th.join()
    total = time.perf_counter() - start
    assert out["r"].success
    gaps = np.diff([start] + stamps)
    # With the GIL held by the run, this thread would stall for (nearly) the whole run.
    assert total > 0.15, f"run too short to tell ({total:.3f} s)"
    assert gaps.max() < 0.5 * total, (gaps.max(), total)
    assert len(stamps) > 1000


@pytest.mark.parametrize("name", antisway.CONTROLLER_NAMES)
def test_every_controller_name_runs(short, name):
    r = antisway.simulate(short, name)
    assert r.success
    assert r.controller_name == name
    assert r.controller_kind == resolve(name)
    assert r.controller.name == resolve(name)


def test_smc_sac_alias_is_a_reading():
    assert SMC_SAC_ALIAS in ("smc_sac_model", "smc_sac_plain")
    assert resolve("smc_sac") == SMC_SAC_ALIAS == antisway.SMC_SAC_ALIAS


def test_alias_is_the_closest_reading_to_the_paper():
    """The documented decision (docs/reproduction.md) still holds for the full scenarios."""
    from antisway.experiments.study import alias_distances, choose_alias

    d = alias_distances()
    assert set(d) == {"scenario1", "scenario2"}
    assert choose_alias(d) == SMC_SAC_ALIAS


def test_controller_object_and_period_check(short):
    ctrl = antisway.AsmcTde(short.controller_config("asmc_tde"))
    r = antisway.simulate(short, ctrl)
    assert r.success and r.controller is ctrl and r.controller_name == "asmc_tde"
    np.testing.assert_array_equal(r.q, antisway.simulate(short, "asmc_tde").q)  # deterministic, reset first
    bad = antisway.AsmcTde(short.controller_config("asmc_tde").replace(T=0.001))
    with pytest.raises(ValueError):
        antisway.simulate(short, bad)
    with pytest.raises(ValueError, match="unknown controller"):
        antisway.simulate(short, "pid")
    with pytest.raises(TypeError):
        antisway.simulate(short, 3)  # type: ignore[arg-type]


def test_simulate_accepts_names_and_files(tmp_path):
    r = antisway.simulate("scenario1", "smc_sac")
    assert r.scenario == antisway.scenario1() and r.samples == 25001
    p = tmp_path / "s.toml"
    p.write_text('base = "scenario2"\nduration = 1.0\n', encoding="utf-8")
    r2 = antisway.simulate(p)
    assert r2.scenario.name == "scenario2" and r2.t_end == pytest.approx(1.0)


def test_diverged_run_returns_views_of_the_written_rows():
    sc = antisway.scenario1(duration=20.0).replace(
        disturbance=antisway.Disturbance.harmonic([0, 0, 400, 0, 0, 0], [0, 0, 0.5, 0, 0, 0], [0, 0, 1.5708, 0, 0, 0]),
        divergence_angle=0.5)
    r = antisway.simulate(sc, "smc_sac_plain")
    assert not r.success
    assert r.status == antisway.SimulationStatus.DIVERGED
    assert r.message and r.message != "completed"
    n = r.samples
    assert n < sc.samples
    assert r.q.shape == (n, 6) and r.time[-1] == pytest.approx(r.t_end)
    assert np.shares_memory(r.q, r.log["arrays"]["q"]) and r.q.base is r.log["arrays"]["q"]
    assert r.metrics().t_end == pytest.approx(r.t_end)


def test_metrics_match_the_module_function(run):
    from antisway.metrics import compute_metrics

    m = run.metrics()
    assert m is run.metrics()  # cached
    from antisway.kinematics import crane_points

    _, _, payload = crane_points(run.q, run.scenario.plant.l1, run.scenario.plant.l2)
    m2 = compute_metrics(run.time, run.q, run.reference, run.force, payload_xy=payload[:, :2],
                         goal=run.scenario.goal, arrival_time=run.scenario.arrival_time)
    assert m.to_dict() == {**m2.to_dict(), "status": "completed", "success": True}
    assert m.max_hook_swing_rad == pytest.approx(0.052)


def test_stability_condition_of_a_run(run):
    sc = run.stability_condition()
    assert sc is not None and sc.samples == run.samples and sc.lambda_min == 1.5
    m_const = np.array([0.7, 0.7])
    xi = np.linalg.norm((run.f_hat - (run.force - m_const * run.qdd[:, :2])) / m_const, axis=1)
    assert sc.holds == int(np.count_nonzero(xi < 1.5))


def test_to_pandas(run):
    df = run.to_pandas()
    assert len(df) == run.samples and df.index.name == "t"
    for c in ("x", "y", "th1", "th4", "xd", "th4d", "xdd", "x_ref", "e_x", "e_y", "s_x", "F_x", "F_y", "f_hat_y",
              "D1", "D6", "status"):
        assert c in df.columns, c
    np.testing.assert_array_equal(df["th3"].to_numpy(), run.q[:, 4])
    np.testing.assert_array_equal(df["e_y"].to_numpy(), run.tracking_error[:, 1])


def test_compare_layout(short):
    rs = {k: antisway.simulate(short, k) for k in antisway.DEFAULT_CONTROLLERS}
    df = antisway.compare(rs)
    assert list(df.columns) == list(INDICES)
    labels = df.index.get_level_values(0).unique().tolist()
    assert labels == ["Trolley position", "Hook swing angle", "Payload swing angle"]
    rows = df.loc["Trolley position"].index.tolist()
    # The default set: the paper's three rows, TDE-LQR, and the input-shaping baseline zvd_pd.
    assert rows == ["asmc_tde", "smc_sac_model", "smc_sac_plain", "tde_lqr", "zvd_pd", "asmc_tde vs smc_sac_model [%]",
                    "asmc_tde vs smc_sac_plain [%]", "asmc_tde vs tde_lqr [%]", "asmc_tde vs zvd_pd [%]"]
    for out, label in zip(OUTPUTS, labels):
        a = rs["asmc_tde"].metrics().indices[out]
        b = rs["smc_sac_plain"].metrics().indices[out]
        for i in INDICES:
            assert df.loc[(label, "asmc_tde"), i] == a[i]
            assert df.loc[(label, "asmc_tde vs smc_sac_plain [%]"), i] == pytest.approx(100 * (a[i] - b[i]) / b[i])
    # an iterable is keyed by controller name
    df2 = antisway.compare(list(rs.values()))
    assert df2.equals(df)


def test_plot_returns_figures(short):
    r = antisway.simulate(short.replace(duration=1.0), "asmc_tde")
    figs = r.plot()
    assert set(figs) == {"positions", "hook", "payload", "force"}
    from matplotlib.figure import Figure

    for f in figs.values():
        assert isinstance(f, Figure)
        assert len(f.axes) >= 2
    noise = antisway.simulate(antisway.scenario2(duration=1.0), "asmc_tde").plot(which=["disturbance"])
    assert list(noise) == ["disturbance"]
    with pytest.raises(ValueError):
        r.plot(which=["bode"])


def test_importing_antisway_does_not_import_matplotlib_or_pandas():
    import subprocess
    import sys

    code = "import sys, antisway; print('matplotlib' in sys.modules, 'pandas' in sys.modules)"
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True).stdout.split()
    assert out == ["False", "False"]


def test_signal_columns_expand_the_tables_pattern():
    from antisway.result import signal_columns

    assert signal_columns({"columns": "D{i}", "width": 6}) == ("D1", "D2", "D3", "D4", "D5", "D6")
    assert signal_columns({"columns": "{c}d", "width": 6})[2:] == ("th1d", "th2d", "th3d", "th4d")
    assert signal_columns({"columns": "F_{c}_applied", "width": 2}) == ("F_x_applied", "F_y_applied")
    assert signal_columns({"columns": "status", "width": 1}) == ("status",)
    assert signal_columns({"columns": "", "width": 2}) == ()


def test_the_log_table_describes_the_arrays_the_result_file_and_the_frame(tmp_path):
    """Every signal is one row of the C++ log table (_core.log_signals()): the run's arrays, the
    bytes per sample, the result file and to_pandas() follow from it, so a new row reaches all."""
    from antisway.result import signal_columns

    table = _core.log_signals()
    sensing = antisway.scenario1().replace(duration=0.2, **antisway.sensing_chain("industrial"))
    hoisting = sensing.replace(moves=[m.replace(rope_length=1.2) for m in sensing.moves],
                               reference_limits=sensing.reference_limits.replace(max_hoist_velocity=0.08,
                                                                                 max_hoist_acceleration=0.1))
    r = antisway.simulate(hoisting, "tde_lqr")  # a sensing chain and a hoist: every group
    assert list(r.arrays) == [s["name"] for s in table]
    ideal = antisway.simulate(antisway.scenario1().replace(duration=0.2), "tde_lqr")
    assert list(ideal.arrays) == [s["name"] for s in table if s["group"] == "always"]
    for s in table:
        a = r.arrays[s["name"]]
        assert a.dtype == np.dtype(s["dtype"]), s["name"]
        assert a.shape == ((r.samples,) if s["width"] == 1 else (r.samples, s["width"])), s["name"]
        assert s["unit"] is not None and s["doc"], s["name"]
    limits = _core.limits()
    for group, key in (("always", "log_bytes_per_sample"), ("sensing", "sensing_log_bytes_per_sample")):
        assert sum(s["width"] * np.dtype(s["dtype"]).itemsize for s in table if s["group"] == group) == limits[key]
    path = tmp_path / "run.npz"
    r.save(path)
    back = antisway.load_result(path)
    assert list(back.arrays) == [s["name"] for s in table]
    for name, a in r.arrays.items():
        np.testing.assert_array_equal(back.arrays[name], a)
    df = r.to_pandas()
    expected = [c for s in table for c in signal_columns(s)] + ["e_x", "e_y"]
    assert list(df.columns) == expected
    for s in table:
        a = r.arrays[s["name"]]
        for j, c in enumerate(signal_columns(s)):
            np.testing.assert_array_equal(df[c].to_numpy(), a if a.ndim == 1 else a[:, j])


# -- a fault is never a success ---------------------------------------------------------------

def _fault_scenario(max_abs_rate, duration=3.0):
    sc = antisway.scenario1(duration=duration)
    return sc.replace(gains={**sc.gains, "tde_lqr": {**sc.gains["tde_lqr"], "faults": {"max_abs_rate": max_abs_rate}}})


def test_a_run_whose_fault_latched_is_faulted_and_no_success():
    # TDE-LQR calls every swing rate above 0.01 rad/s implausible: 5 samples held, then latched
    r = antisway.simulate(_fault_scenario(0.01), "tde_lqr")
    assert r.status == antisway.SimulationStatus.FAULTED and r.status_name == "faulted"
    assert not r.success and r.completed and r.samples == r.scenario.samples
    status = r.control_status
    latched = np.nonzero(status == int(antisway.ControlStatus.FAULT))[0]
    held = np.sum(status == int(antisway.ControlStatus.HOLDING_FORCE))
    assert r.fault_latched_samples == latched.size > 0 and r.holding_samples == held > 0
    assert r.faulty_samples == latched.size + held
    assert r.fault_latched_at == pytest.approx(r.time[latched[0]])
    assert r.message.startswith(f"controller fault latched at t = {r.fault_latched_at:.6f} s; ")
    m = r.metrics()
    assert m.status == "faulted" and m.success is False
    from antisway.analysis import run_summary

    row = run_summary(r)
    assert row["status"] == "FAULTED" and row["completed"] and not row["success"]
    assert row["fault_latched_samples"] == latched.size and row["holding_samples"] == held


def test_a_runaway_without_a_fault_did_not_arrive_and_is_no_success():
    # The lab's 2,000 N/s drive on a 10 t crane: TDE-LQR's y axis rings up without any fault and
    # the trolley ends tens of metres off; the trolley farther from the reference than the
    # pendulum's length l1 + l2 is no swing, so the run is diverged, not completed.
    from antisway.presets import crane_scenario

    base = crane_scenario("overhead_10t")
    sc = base.replace(**antisway.sensing_chain("industrial", crane=base.plant))
    r = antisway.simulate(sc.replace(actuator=antisway.actuator_preset("industrial")), "tde_lqr")
    assert r.faulty_samples == 0 and r.samples == r.scenario.samples  # the whole duration, no fault
    gap = float(np.hypot(*(r.q[-1, :2] - r.reference[-1])))
    reach = sc.plant.l1 + sc.plant.l2
    assert gap > reach
    assert r.status == antisway.SimulationStatus.DIVERGED and not r.success and not r.completed
    assert r.message == (f"did not arrive: the trolley ended {gap:.3f} m from the reference's position, "
                         f"beyond the pendulum's {reach:.3f} m")
    assert r.metrics().status == "diverged"


def test_a_run_with_held_samples_only_is_completed_with_faults(monkeypatch):
    # the summary decides the status; a result read back from a file keeps it
    r = antisway.simulate(antisway.scenario1(duration=0.1), "tde_lqr")
    d = dict(r.summary.to_dict(), status=int(antisway.SimulationStatus.COMPLETED_WITH_FAULTS), faulty_samples=3,
             holding_samples=3, reason="completed with 3 of 51 samples holding the last valid force")
    held = _core.SimulationSummary.from_dict(d)
    monkeypatch.setattr(r, "summary", held)
    assert r.status_name == "completed_with_faults" and not r.success and r.completed
    assert r.holding_samples == 3 and r.message == d["reason"]
    assert _core.SimulationSummary.from_dict(held.to_dict()) == held  # NaN fault time equal to itself
