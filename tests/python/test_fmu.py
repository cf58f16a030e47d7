"""The FMUs through a real FMI importer (FMPy): valid model descriptions, the crane FMU against
``Plant``, a co-simulation of controller FMU + crane FMU against the native Scenario 1 runs, and
bad parameters and calls out of order answered with fmi2Error and a logged message."""

from __future__ import annotations

import json
import pathlib
import zipfile

import numpy as np
import pytest

fmpy = pytest.importorskip("fmpy")
from fmpy import extract, read_model_description  # noqa: E402
from fmpy.fmi1 import FMICallException  # noqa: E402
from fmpy.fmi2 import FMU2Slave, fmi2CallbackFunctions, fmi2CallbackLoggerTYPE  # noqa: E402
from fmpy.validation import validate_fmu  # noqa: E402

import antisway  # noqa: E402
from antisway import CraneParams, Plant  # noqa: E402
from antisway.cli import main as cli_main  # noqa: E402
from antisway.fmu import export_fmu, fmu_path  # noqa: E402
from antisway.metrics import compute_metrics  # noqa: E402

T = 0.002
ROOT = pathlib.Path(__file__).resolve().parents[2]


class _Fmu:
    """One FMU instance with its variables by name and the messages it logged."""

    def __init__(self, which: str, tmp_path, name: str = "x") -> None:
        path = fmu_path(which)
        self.md = read_model_description(str(path))
        self.vr = {v.name: v.valueReference for v in self.md.modelVariables}
        self.types = {v.name: v.type for v in self.md.modelVariables}
        self.unzipped = extract(str(path), unzipdir=str(tmp_path / f"{which}_{name}"))
        self.messages: list = []

        def logger(env, instance, status, category, message):
            self.messages.append(message.decode())

        self._logger = fmi2CallbackLoggerTYPE(logger)  # kept alive as long as the instance
        self._callbacks = fmi2CallbackFunctions()
        self._callbacks.logger = self._logger
        self.slave = FMU2Slave(guid=self.md.guid, unzipDirectory=self.unzipped,
                               modelIdentifier=self.md.coSimulation.modelIdentifier, instanceName=name)
        self.slave.instantiate(callbacks=self._callbacks)

    def start(self, **reals) -> None:
        self.slave.setupExperiment(startTime=0.0)
        self.slave.enterInitializationMode()
        for k, v in reals.items():
            self.set(k, v)
        self.slave.exitInitializationMode()

    def set(self, name: str, value) -> None:
        values = np.atleast_1d(np.asarray(value, dtype=float))
        names = [name] if values.size == 1 and name in self.vr else [f"{name}[{i}]" for i in range(values.size)]
        if self.types[names[0]] == "Integer":
            self.slave.setInteger([self.vr[n] for n in names], [int(v) for v in values])
        else:
            self.slave.setReal([self.vr[n] for n in names], list(values))

    def get(self, name: str, n: int) -> np.ndarray:
        return np.array(self.slave.getReal([self.vr[f"{name}[{i}]"] for i in range(n)]))

    def close(self) -> None:
        self.slave.terminate()
        self.slave.freeInstance()


@pytest.mark.parametrize("which", ["controller", "crane"])
def test_fmpy_finds_no_problem(which):
    assert validate_fmu(str(fmu_path(which))) == []


def test_every_configuration_field_is_a_parameter():
    md = read_model_description(str(fmu_path("controller")))
    names = {v.name for v in md.modelVariables if v.causality == "parameter"}
    gamma = antisway.SlidingModeConfig().Gamma
    assert {"asmc_tde.Gamma[0]", "asmc_tde.Gamma[1]", "tde_lqr.Q[5]", "nominal.l2", "limit.max_force[1]"} <= names
    start = {v.name: v.start for v in md.modelVariables}
    assert float(start["asmc_tde.Gamma[1]"]) == gamma[1]


def test_crane_fmu_reproduces_plant_on_a_free_swing(tmp_path):
    q0 = np.array([0.0, 0.0, 0.2, -0.1, 0.15, 0.05])
    crane = _Fmu("crane", tmp_path)
    crane.start(q0=q0, substeps=1)
    plant = Plant(CraneParams(), q0, np.zeros(6))
    worst = 0.0
    for k in range(2000):
        crane.slave.doStep(currentCommunicationPoint=k * T, communicationStepSize=T)
        plant.step(np.zeros(2), np.zeros(6), T)
        worst = max(worst, float(np.max(np.abs(crane.get("q", 6) - np.asarray(plant.q)))))
    crane.close()
    assert worst <= 1e-12


def _cosimulate(tmp_path, controller: int, scenario) -> dict:
    """Controller FMU + crane FMU at T, Gauss-Seidel: q(t_k) -> controller step -> force ->
    crane step, as the native simulator orders one period."""
    ctl = _Fmu("controller", tmp_path, name=f"c{controller}")
    crane = _Fmu("crane", tmp_path, name=f"p{controller}")
    d = scenario.disturbance
    crane.start(q0=scenario.initial.q, qd0=scenario.initial.qd, disturbance_amplitude=d.amplitude,
                disturbance_omega=d.omega, disturbance_phase=d.phase)
    ctl.slave.setupExperiment(startTime=0.0)
    ctl.slave.enterInitializationMode()
    ctl.slave.setInteger([ctl.vr["controller"]], [controller])
    ctl.slave.exitInitializationMode()
    n = int(round(scenario.duration / T)) + 1
    t = np.arange(n) * T
    q = np.empty((n, 6))
    ref = np.empty((n, 2))
    force = np.empty((n, 2))
    goal = np.asarray(scenario.moves[0].goal)
    for k in range(n):
        q[k] = crane.get("q", 6)
        ctl.set("q", q[k])
        ctl.set("qd", crane.get("qd", 6))
        ctl.set("goal", goal)
        ctl.slave.doStep(currentCommunicationPoint=t[k], communicationStepSize=T)
        force[k] = ctl.get("force", 2)
        ref[k] = ctl.get("reference", 2)
        if k + 1 < n:
            crane.set("force", force[k])
            crane.slave.doStep(currentCommunicationPoint=t[k], communicationStepSize=T)
    ctl.close()
    crane.close()
    return {"t": t, "q": q, "reference": ref, "force": force}


@pytest.mark.parametrize("name, kind", [("asmc_tde", 0), ("tde_lqr", 3)])
def test_cosimulation_reproduces_the_native_scenario1_run(tmp_path, name, kind):
    scenario = antisway.scenario1().replace(duration=10.0)
    native = antisway.simulate(scenario, name)
    co = _cosimulate(tmp_path, kind, scenario)
    assert native.samples == len(co["t"])
    a = native.metrics().indices
    b = compute_metrics(co["t"], co["q"], co["reference"], co["force"]).indices
    for group in a:
        for key in a[group]:
            assert b[group][key] == pytest.approx(a[group][key], rel=1e-9, abs=0.0), (group, key)
    # Stronger than the tolerance: the logs are bit-identical (same operations in the same order).
    np.testing.assert_array_equal(co["q"], native.q)
    np.testing.assert_array_equal(co["force"], native.force)


def test_a_bad_parameter_is_an_error_naming_the_variable(tmp_path):
    ctl = _Fmu("controller", tmp_path)
    ctl.slave.setupExperiment(startTime=0.0)
    ctl.slave.enterInitializationMode()
    with pytest.raises(FMICallException):
        ctl.set("asmc_tde.Gamma[0]", -1.0)
    assert any("asmc_tde.Gamma[0] must be > 0" in m for m in ctl.messages), ctl.messages
    with pytest.raises(FMICallException):
        ctl.slave.setInteger([ctl.vr["controller"]], [7])
    assert any("controller must be an integer in [0, 3]" in m for m in ctl.messages), ctl.messages
    with pytest.raises(FMICallException):
        ctl.set("force[0]", 1.0)  # an output
    assert any("force[0] is an output" in m for m in ctl.messages)
    with pytest.raises(FMICallException):
        ctl.slave.setInteger([ctl.vr["asmc_tde.T"]], [1])  # a Real through SetInteger
    with pytest.raises(FMICallException):
        ctl.slave.setReal([100000], [1.0])
    assert any("value reference 100000 does not exist" in m for m in ctl.messages)
    # Within range per field but a failed construction (Riccati) is reported at initialisation.
    ctl.slave.setInteger([ctl.vr["controller"]], [3])
    ctl.set("tde_lqr.R", 1e-300)
    try:
        ctl.slave.exitInitializationMode()
    except FMICallException:
        assert any("TdeLqrConfig" in m for m in ctl.messages), ctl.messages
    ctl.slave.freeInstance()


def test_calls_out_of_order_are_errors_not_crashes(tmp_path):
    crane = _Fmu("crane", tmp_path)
    with pytest.raises(FMICallException):
        crane.slave.doStep(currentCommunicationPoint=0.0, communicationStepSize=T)  # before initialisation
    assert any("fmi2DoStep before fmi2ExitInitializationMode" in m for m in crane.messages)
    with pytest.raises(FMICallException):
        crane.slave.exitInitializationMode()  # without entering it
    crane.start()
    with pytest.raises(FMICallException):
        crane.set("plant.l1", 2.0)  # a fixed parameter after initialisation
    with pytest.raises(FMICallException):
        crane.slave.doStep(currentCommunicationPoint=0.0, communicationStepSize=-T)
    crane.slave.reset()  # back to the start values, usable again
    crane.start()
    crane.slave.doStep(currentCommunicationPoint=0.0, communicationStepSize=T)
    crane.close()


def test_the_controller_refuses_a_step_other_than_its_period(tmp_path):
    ctl = _Fmu("controller", tmp_path)
    ctl.start()
    with pytest.raises(FMICallException):
        ctl.slave.doStep(currentCommunicationPoint=0.0, communicationStepSize=2 * T)
    assert any("must equal the controller's period T = 0.002 s" in m for m in ctl.messages)
    ctl.slave.freeInstance()


def test_a_wrong_guid_is_refused(tmp_path):
    path = fmu_path("crane")
    md = read_model_description(str(path))
    unzipped = extract(str(path), unzipdir=str(tmp_path / "guid"))
    slave = FMU2Slave(guid="{not-this-one}", unzipDirectory=unzipped,
                      modelIdentifier=md.coSimulation.modelIdentifier, instanceName="g")
    with pytest.raises(Exception, match="Failed to instantiate"):
        slave.instantiate()


def test_export_writes_the_fmu_and_refuses_a_missing_folder(tmp_path):
    out = export_fmu("crane", tmp_path / "crane.fmu")
    with zipfile.ZipFile(out) as z:
        assert "modelDescription.xml" in z.namelist()
    assert cli_main(["export", "fmu", "controller", "--out", str(tmp_path / "c.fmu")]) == 0
    assert cli_main(["export", "fmu", "controller", "--out", str(tmp_path / "no" / "c.fmu")]) == 2
    assert not (tmp_path / "no").exists()
    with pytest.raises(ValueError, match="one of controller, crane"):
        fmu_path("plant")
    assert not list(tmp_path.glob(".*.fmu.*"))  # no temporary file left behind


@pytest.mark.parametrize("which", ["controller", "crane"])
def test_the_variable_table_in_docs_is_generated(which):
    """docs/fmu_variables.md is what antisway_fmu_describe writes (make docs-fmu): the guid
    hashes every variable's name and type and the version, so any change shows here."""
    text = (ROOT / "docs" / "fmu_variables.md").read_text()
    md = read_model_description(str(fmu_path(which)))
    assert md.guid in text, "docs/fmu_variables.md is stale: run make docs-fmu"
    for v in md.modelVariables:
        assert f"| `{v.name}` | {v.causality} |" in text


# -- the FMUs obey the library's own limits (docs/reliability.md, section 9, rows 5 and 6) -------

def test_a_long_crane_step_is_sub_stepped_within_the_plant_step_cap(tmp_path):
    """One doStep of 1 s with substeps 4 would be RK4 steps of 0.25 s: the FMU takes 100 of
    0.01 s instead (the library's cap), and matches 500 doSteps of 2 ms."""
    q0 = np.array([0.0, 0.0, 0.2, -0.1, 0.15, 0.05])
    long = _Fmu("crane", tmp_path, name="long")
    long.start(q0=q0, substeps=4)
    long.set("force", [5.0, -3.0])
    long.slave.doStep(currentCommunicationPoint=0.0, communicationStepSize=1.0)
    short = _Fmu("crane", tmp_path, name="short")
    short.start(q0=q0, substeps=4)
    short.set("force", [5.0, -3.0])
    for k in range(500):
        short.slave.doStep(currentCommunicationPoint=k * T, communicationStepSize=T)
    np.testing.assert_allclose(long.get("q", 6), short.get("q", 6), rtol=0.0, atol=1e-4)
    # The same 100 steps of 0.01 s through Plant, to rounding.
    plant = Plant(CraneParams(), q0, np.zeros(6))
    for _ in range(100):
        plant.step([5.0, -3.0], np.zeros(6), 0.01)
    np.testing.assert_allclose(long.get("q", 6), plant.q, rtol=0.0, atol=1e-12)
    # A step that would need more than the substeps cap (10000) of 0.01 s is an error.
    with pytest.raises(FMICallException):
        long.slave.doStep(currentCommunicationPoint=1.0, communicationStepSize=101.0)
    assert any("at most 100 s" in m for m in long.messages), long.messages
    long.slave.freeInstance()
    short.close()


@pytest.mark.parametrize("name, value, rule", [
    ("q0[2]", 2.0, "in (-1.5707963267948966, 1.5707963267948966)"), ("q0[3]", np.pi / 2, "in (-1.5707963267948966, 1.5707963267948966)"),
    ("q0[5]", -np.pi / 2, "in (-1.5707963267948966, 1.5707963267948966)"), ("q0[0]", 5000.0, "in [-1000, 1000]"),
    ("qd0[4]", 1e3, "in [-100, 100]"), ("q0[1]", 1e300, "in [-1000, 1000]")])
def test_the_crane_refuses_an_initial_state_plant_refuses(tmp_path, name, value, rule):
    crane = _Fmu("crane", tmp_path)
    crane.slave.setupExperiment(startTime=0.0)
    crane.slave.enterInitializationMode()
    with pytest.raises(FMICallException):
        crane.slave.setReal([crane.vr[name]], [value])
    assert any(name in m and rule in m for m in crane.messages), crane.messages
    crane.slave.freeInstance()
    state = {"q0": np.zeros(6), "qd0": np.zeros(6)}
    state[name[:name.index("[")]][int(name[-2])] = value
    with pytest.raises(antisway.ConfigError):  # the same ranges as Plant's
        Plant(CraneParams(), state["q0"], state["qd0"])


def test_the_controller_refuses_a_start_beyond_the_scenario_range(tmp_path):
    ctl = _Fmu("controller", tmp_path)
    ctl.slave.setupExperiment(startTime=0.0)
    ctl.slave.enterInitializationMode()
    with pytest.raises(FMICallException):
        ctl.set("start[0]", 1e300)
    assert any("start[0] must be in [-1000, 1000]" in m for m in ctl.messages), ctl.messages
    ctl.slave.freeInstance()


@pytest.mark.parametrize("kind", [0, 3])
@pytest.mark.parametrize("wild", [[1e300, 0.0], [5000.0, 0.0], [0.0, float("nan")]])
def test_a_wild_goal_input_is_refused_with_a_warning_and_the_plan_kept(tmp_path, kind, wild):
    ctl = _Fmu("controller", tmp_path)
    ctl.slave.setupExperiment(startTime=0.0)
    ctl.slave.enterInitializationMode()
    ctl.slave.setInteger([ctl.vr["controller"]], [kind])
    ctl.slave.exitInitializationMode()
    forces = []
    for k in range(5):
        ctl.set("q", np.zeros(6))
        ctl.set("qd", np.zeros(6))
        ctl.set("goal", wild if k >= 2 else [0.0, 0.0])
        status = ctl.slave.fmi2DoStep(ctl.slave.component, k * T, T, 1)  # doStep() drops the status
        assert status == (1 if k >= 2 else 0)  # fmi2Warning while the goal input is refused
        forces.append(ctl.get("force", 2))
        assert ctl.get("reference", 2).tolist() == [0.0, 0.0]
        assert ctl.slave.getInteger([ctl.vr["status"]])[0] == 0
    assert np.all(np.abs(forces) < 1e3), forces
    assert any("refused" in m and "keeps its plan" in m for m in ctl.messages), ctl.messages
    ctl.set("goal", [1.0, 0.0])  # an accepted goal ends the warnings
    assert ctl.slave.fmi2DoStep(ctl.slave.component, 5 * T, T, 1) == 0
    ctl.close()


def test_the_value_references_are_pinned():
    """Every variable keeps the value reference it was given (data/fmu_value_references.json: the
    references of all three FMUs when they were fixed); a new variable gets a number of its own,
    never one in use or retired."""
    pinned = json.loads((pathlib.Path(__file__).parent / "data" / "fmu_value_references.json").read_text())
    for which in ("controller", "crane", "sway_filter"):
        md = read_model_description(str(fmu_path(which)))
        refs = {v.name: v.valueReference for v in md.modelVariables}
        old = pinned[f"antisway_{which}.fmu"]
        assert {n: refs.get(n) for n in old} == old, which
        new = {n: r for n, r in refs.items() if n not in old}
        assert all(r > max(old.values()) for r in new.values()), (which, new)
        assert len(set(refs.values())) == len(refs), which
