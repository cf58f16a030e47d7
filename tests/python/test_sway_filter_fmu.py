"""antisway_sway_filter.fmu: the sway filter as its own FMU gives what antisway.operator.SwayFilter
gives for the same parameters and inputs; fmpy finds no problem; a bad parameter names the
variable; docs/fmu_variables.md lists it."""

from __future__ import annotations

import pathlib

import numpy as np
import pytest

fmpy = pytest.importorskip("fmpy")
from fmpy import extract, read_model_description  # noqa: E402
from fmpy.fmi1 import FMICallException  # noqa: E402
from fmpy.fmi2 import FMU2Slave  # noqa: E402
from fmpy.validation import validate_fmu  # noqa: E402

import antisway  # noqa: E402
from antisway import operator  # noqa: E402
from antisway.fmu import fmu_path  # noqa: E402

ROOT = pathlib.Path(__file__).resolve().parents[2]


def _slave(tmp_path):
    path = fmu_path("sway_filter")
    md = read_model_description(str(path))
    vr = {v.name: v.valueReference for v in md.modelVariables}
    slave = FMU2Slave(guid=md.guid, unzipDirectory=extract(str(path), unzipdir=str(tmp_path / "sf")),
                      modelIdentifier=md.coSimulation.modelIdentifier, instanceName="sf")
    slave.instantiate()
    return md, vr, slave


def test_fmpy_finds_no_problem():
    assert validate_fmu(str(fmu_path("sway_filter"))) == []


def test_the_fmu_matches_the_library_filter(tmp_path):
    crane = antisway.crane_preset("overhead_10t").params
    md, vr, s = _slave(tmp_path)
    s.setupExperiment(startTime=0.0)
    s.enterInitializationMode()
    for name in ("M1", "M2", "m1", "m2", "l1", "l2"):
        s.setReal([vr[f"crane.{name}"]], [float(getattr(crane, name))])
    s.setInteger([vr["filter.mode"]], [1])  # closed loop
    s.setReal([vr["filter.max_acceleration[1]"]], [0.2])
    s.exitInitializationMode()
    same = antisway.CraneParams(M1=crane.M1, M2=crane.M2, m1=crane.m1, m2=crane.m2, l1=crane.l1, l2=crane.l2)
    ref = operator.SwayFilter(operator.SwayFilterConfig(mode="closed_loop", max_acceleration=[0.3, 0.2]), same)
    angles = [0.01, 0.0, 0.012, -0.002]
    s.setReal([vr["speed_command[0]"], vr["speed_command[1]"], vr["rope_length"]], [1.0, -0.5, 6.0])
    s.setReal([vr[f"angles[{i}]"] for i in range(4)], angles)
    T = 0.002
    for k in range(1500):
        s.doStep(currentCommunicationPoint=k * T, communicationStepSize=T)
        expected = ref.update([1.0, -0.5], k * T, rope_length=6.0, angles=angles)
        got = s.getReal([vr["speed[0]"], vr["speed[1]"]])
        assert got == list(expected["speed"]), k
    assert s.getInteger([vr["status"]]) == [int(expected["status"])]
    with pytest.raises(FMICallException):
        s.doStep(currentCommunicationPoint=1500 * T, communicationStepSize=2 * T)  # not its period
    s.freeInstance()


def test_a_bad_parameter_is_refused_and_the_docs_list_the_variables(tmp_path):
    md, vr, s = _slave(tmp_path)
    s.setupExperiment(startTime=0.0)
    s.enterInitializationMode()
    with pytest.raises(FMICallException):
        s.setReal([vr["filter.feedback_damping"]], [0.9])
    s.setReal([vr["filter.max_rope_length"]], [0.8])  # in range alone, but the lab crane's l1 is 1 m
    with pytest.raises(FMICallException):
        s.exitInitializationMode()
    s.freeInstance()
    text = (ROOT / "docs" / "fmu_variables.md").read_text()
    assert md.guid in text, "docs/fmu_variables.md is stale: run make docs-fmu"
    for v in md.modelVariables:
        assert f"| `{v.name}` | {v.causality} |" in text


def test_the_stop_input_brakes_at_the_limits_and_moves_back(tmp_path):
    # At full speed, stop = true: the output brakes at the limits (no farther than the braking
    # distance, a jog shaped to zero runs about 2.5x that), then moves back and ends at rest.
    crane = antisway.crane_preset("overhead_10t").params
    md, vr, s = _slave(tmp_path)
    s.setupExperiment(startTime=0.0)
    s.enterInitializationMode()
    for name in ("M1", "M2", "m1", "m2", "l1", "l2"):
        s.setReal([vr[f"crane.{name}"]], [float(getattr(crane, name))])
    s.exitInitializationMode()
    s.setReal([vr["speed_command[0]"], vr["speed_command[1]"]], [1.0, 0.0])
    T = 0.002
    travel, furthest = 0.0, 0.0
    for k in range(30000):
        if k == 10000:
            s.setBoolean([vr["stop"]], [True])
        s.doStep(currentCommunicationPoint=k * T, communicationStepSize=T)
        speed = s.getReal([vr["speed[0]"]])[0]
        if k >= 10000:
            travel += T * speed
            furthest = max(furthest, travel)
    s.freeInstance()
    braking = operator.braking_distance(1.0, 0.3, 0.5)
    assert furthest <= braking + T
    assert travel < furthest - 0.1  # it moved back
    assert speed == 0.0
