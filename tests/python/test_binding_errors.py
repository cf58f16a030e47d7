"""Argument errors of the pybind11 module ``antisway._core``.

The rule (bindings/convert.hpp): a bad argument *value* -- a wrong type, shape or range, or a
non-finite entry -- raises ``ValueError`` whose message names the argument (``Owner.field`` for
the fields of CraneParams, SlidingModeConfig, TdeLqrConfig, QuinticReference and the
controllers' ``config``/``reading``; ``callable: argument`` otherwise) and says what is allowed.
A configuration value out of range, of the wrong type, or an unknown keyword raises
``antisway.ConfigError`` (a ``ValueError`` with ``owner``, ``field``, ``value`` and ``rule``).
Never a bare ``RuntimeError`` ("Unable to cast ...").

One table: (call, exception type, substrings the message must contain). The keyword fields of
the three parameter classes are covered field by field: the wrong-type rows are generated from
the fields themselves (so a new field is covered automatically), the out-of-range rows are
listed by hand.
"""

from __future__ import annotations

import math
import re
from typing import Any, Callable, List, Tuple

import numpy as np
import pytest

import antisway._core as core

Case = Tuple[str, Callable[[], Any], type, Tuple[str, ...]]

Q6 = np.zeros(6)
P = core.CraneParams()


def _simulate(controller: Any = None, period: Any = None, **changes: Any) -> Any:
    kw = dict(plant=P, initial={"q": Q6, "qd": Q6}, duration=0.01, substeps=4, disturbance=core.Disturbance.none(),
              divergence_angle=math.pi / 2)
    kw.update(changes)
    return core._simulate(core.SimulationConfig(**kw), core.AsmcTde() if controller is None else controller, period)


def _hoist_reference() -> Any:
    return core.HoistReference(core.HoistParams())


def _sway_filter() -> Any:
    return core.SwayFilter(core.SwayFilterConfig(), core.CraneParams())


def _hoist_drive_name() -> str:
    return core.hoist_drive_preset_names()[0]


def _setstate(cls: type, state: Any) -> Any:
    obj = cls.__new__(cls)
    obj.__setstate__(state)
    return obj


# -- the keyword fields, one wrong-type row per field ------------------------------------------

def _wrong_type(owner: str, field: str, default: Any) -> Tuple[Any, Tuple[str, ...]]:
    """A value of the wrong type for a field, and what the message must say is allowed."""
    if isinstance(default, np.ndarray):
        return "abc", (f"{len(default)} real numbers",)
    if isinstance(default, bool):
        raise AssertionError(f"{owner}.{field}: no boolean fields expected")
    if isinstance(default, int):
        return 1.5, ("integer",)
    if isinstance(default, float):
        return "abc", ("real number",)
    if isinstance(default, str):
        return 3, ("must be one of '",)
    if isinstance(default, core.QuinticReference):
        return 5, ("QuinticReference",)
    if isinstance(default, core.CraneParams):
        return None, ("CraneParams",)
    raise AssertionError(f"{owner}.{field}: no wrong-type value for {type(default).__name__}")


def _field_cases() -> List[Case]:
    out: List[Case] = []
    for field in core.CraneParams.field_names():
        for bad in ("abc", None, True, [1.0]):
            out.append((f"CraneParams.{field}={bad!r}", lambda f=field, v=bad: core.CraneParams(**{f: v}), ValueError,
                        (f"CraneParams.{field}", "real number")))
    for cls in (core.SlidingModeConfig, core.TdeLqrConfig):
        owner = cls.__name__
        for field, default in cls().to_dict().items():
            if field in {m["name"] for m in cls.members()}:  # nested objects: test_core_binding.py covers them
                continue
            bad, allowed = _wrong_type(owner, field, default)
            out.append((f"{owner}.{field}={bad!r}", lambda c=cls, f=field, v=bad: c(**{f: v}), ValueError,
                        (f"{owner}.{field}",) + allowed))
            out.append((f"{owner}().replace({field}={bad!r})", lambda c=cls, f=field, v=bad: c().replace(**{f: v}),
                        ValueError, (f"{owner}.{field}",) + allowed))
    return out


# -- out-of-range values, unknown keywords and the other callables ------------------------------

SMC = core.SlidingModeConfig
LQR = core.TdeLqrConfig
D = core.Disturbance
REF = core.QuinticReference
RS = core.ReferenceSample()

LISTED: List[Case] = [
    # CraneParams
    ("CraneParams.m1=-1", lambda: core.CraneParams(m1=-1.0), ValueError, ("CraneParams.m1", "(0, 1e+06]")),
    ("CraneParams.d_1=-1", lambda: core.CraneParams(d_1=-1.0), ValueError, ("CraneParams.d_1", "[0, 1e+07]")),
    ("CraneParams.l1=inf", lambda: core.CraneParams(l1=math.inf), ValueError, ("CraneParams.l1", "finite")),
    ("CraneParams.replace(m1='a')", lambda: P.replace(m1="a"), ValueError, ("CraneParams.m1", "real number")),
    ("CraneParams(mass=1)", lambda: core.CraneParams(mass=1.0), core.ConfigError, ("CraneParams.mass", "not a field")),
    ("CraneParams setstate", lambda: _setstate(core.CraneParams, {"m1": "a"}), ValueError, ("CraneParams.m1",)),
    # SlidingModeConfig: ranges
    ("SMC.max_hold_samples=1.5", lambda: core.FaultPolicy(max_hold_samples=1.5), ValueError,
     ("FaultPolicy.max_hold_samples", "integer")),
    ("SMC.max_hold_samples=-1", lambda: core.FaultPolicy(max_hold_samples=-1), ValueError,
     ("FaultPolicy.max_hold_samples", "an integer in [0, 1000000]")),
    ("SMC.max_hold_samples=2**40", lambda: core.FaultPolicy(max_hold_samples=2**40), ValueError,
     ("FaultPolicy.max_hold_samples", "an integer in [0, 1000000]")),
    ("SMC.max_hold_samples=True", lambda: core.FaultPolicy(max_hold_samples=True), ValueError,
     ("FaultPolicy.max_hold_samples", "integer")),
    ("SMC.max_hold_samples=array", lambda: core.FaultPolicy(max_hold_samples=np.array([1, 2])), ValueError,
     ("FaultPolicy.max_hold_samples", "integer")),
    ("SMC.switching=3", lambda: SMC(switching=3), ValueError, ("SlidingModeConfig.switching", "one of 'sign', 'saturation'")),
    ("SMC.switching='x'", lambda: SMC(switching="x"), ValueError, ("SlidingModeConfig.switching", "'saturation'")),
    ("SMC.acceleration='x'", lambda: SMC(acceleration="x"), ValueError,
     ("SlidingModeConfig.acceleration", "one of 'velocity_difference', 'position_second_difference'")),
    ("SMC.nominal=None", lambda: SMC(nominal=None), ValueError, ("SlidingModeConfig.nominal", "a CraneParams")),
    ("SMC.nominal=SMC()", lambda: SMC(nominal=SMC()), ValueError, ("SlidingModeConfig.nominal", "SlidingModeConfig")),
    ("SMC.Gamma=[1,-1]", lambda: SMC(Gamma=[1.0, -1.0]), ValueError, ("SlidingModeConfig.Gamma[1]", "> 0")),
    ("SMC.Lambda=[0,1]", lambda: SMC(Lambda=[0.0, 1.0]), ValueError, ("SlidingModeConfig.Lambda[0]", "> 0")),
    ("SMC.K=(3,)", lambda: SMC(K=np.ones(3)), ValueError, ("SlidingModeConfig.K", "shape (2,)")),
    ("SMC.boundary_layer=[1,nan]", lambda: SMC(boundary_layer=[1.0, math.nan]), ValueError,
     ("SlidingModeConfig.boundary_layer[1]", "> 0")),
    ("SMC.M_const=[-1,1]", lambda: SMC(M_const=[-1.0, 1.0]), ValueError, ("SlidingModeConfig.M_const[0]", "> 0")),
    ("SMC.T=0", lambda: SMC(T=0.0), ValueError, ("SlidingModeConfig.T", "in [1e-05, 1]")),
    ("SMC.max_force=[1,-1]", lambda: SMC(limit=core.ActuatorLimit(max_force=[1.0, -1.0])) if False else core.ActuatorLimit(max_force=[1.0, -1.0]),
     ValueError, ("ActuatorLimit.max_force[1]", "> 0", "inf")),
    ("SMC.max_abs_position=-1", lambda: SMC(faults={"max_abs_position": -1.0}), ValueError,
     ("FaultPolicy.max_abs_position", "> 0")),
    ("SMC.max_abs_angle=2", lambda: SMC(faults={"max_abs_angle": 2.0}), ValueError,
     ("FaultPolicy.max_abs_angle", "1.5707963267948966")),
    ("SMC.max_abs_velocity=0", lambda: SMC(faults={"max_abs_velocity": 0.0}), ValueError,
     ("FaultPolicy.max_abs_velocity", "> 0")),
    ("SMC.max_abs_rate=nan", lambda: SMC(faults={"max_abs_rate": math.nan}), ValueError,
     ("FaultPolicy.max_abs_rate", "> 0")),
    ("SMC.smc_sac_defaults(switching=3)", lambda: SMC.smc_sac_defaults(switching=3), ValueError,
     ("SlidingModeConfig.switching",)),
    ("SMC.asmc_tde_defaults(T='x')", lambda: SMC.asmc_tde_defaults(T="x"), ValueError,
     ("SlidingModeConfig.T", "real number")),
    ("SMC(bogus=1)", lambda: SMC(bogus=1), core.ConfigError, ("SlidingModeConfig.bogus", "not a field", "Gamma")),
    ("SMC().replace(Q=...)", lambda: SMC().replace(Q=np.ones(6)), core.ConfigError, ("SlidingModeConfig.Q", "not a field")),
    # TdeLqrConfig
    ("LQR.R='x'", lambda: LQR(R="x"), ValueError, ("TdeLqrConfig.R", "real number")),
    ("LQR.R=-1", lambda: LQR(R=-1.0), ValueError, ("TdeLqrConfig.R", "> 0")),
    ("LQR.Q=(2,)", lambda: LQR(Q=[1.0, 2.0]), ValueError, ("TdeLqrConfig.Q", "shape (6,)")),
    ("LQR.Q[5]=-6", lambda: LQR(Q=[1, 2, 3, 4, 5, -6]), ValueError, ("TdeLqrConfig.Q[5]", "> 0")),
    ("LQR.T=-1", lambda: LQR(T=-1.0), ValueError, ("TdeLqrConfig.T", "in [0.001, 0.01]")),
    ("LQR.M_const=[1,0]", lambda: LQR(M_const=[1.0, 0.0]), ValueError, ("TdeLqrConfig.M_const[1]", "> 0")),
    ("LQR.acceleration=1", lambda: LQR(acceleration=1), ValueError, ("TdeLqrConfig.acceleration", "'velocity_difference'")),
    ("LQR.max_force=[0,1]", lambda: LQR(limit={"max_force": [0.0, 1.0]}), ValueError, ("ActuatorLimit.max_force[0]", "> 0")),
    ("LQR.max_abs_angle=1.6", lambda: LQR(faults={"max_abs_angle": 1.6}), ValueError, ("FaultPolicy.max_abs_angle",)),
    ("LQR.max_hold_samples=10**7", lambda: LQR(faults={"max_hold_samples": 10**7}), ValueError,
     ("FaultPolicy.max_hold_samples", "an integer in [0, 1000000]")),
    ("LQR.nominal=1", lambda: LQR(nominal=1), ValueError, ("TdeLqrConfig.nominal", "CraneParams")),
    ("LQR(Gamma=...)", lambda: LQR(Gamma=[1.0, 1.0]), core.ConfigError, ("TdeLqrConfig.Gamma", "not a field")),
    # QuinticReference
    ("REF start (3,)", lambda: REF([0, 0, 0], [1, 1], [1, 1]), ValueError,
     ("QuinticReference.start", "shape (2,)", "(3,)")),
    ("REF goal (1, 2)", lambda: REF([0, 0], [[1, 1]], [1, 1]), ValueError, ("QuinticReference.goal", "(1, 2)")),
    ("REF duration 'ab'", lambda: REF([0, 0], [1, 1], "ab"), ValueError, ("QuinticReference.duration", "2 real numbers")),
    ("REF duration scalar", lambda: REF([0, 0], [1, 1], 5.0), ValueError, ("QuinticReference.duration", "shape (2,)")),
    ("REF duration < 0", lambda: REF([0, 0], [1, 1], [1, -1]), ValueError, ("QuinticReference.duration[1]", "> 0")),
    ("REF start nan", lambda: REF([0, math.nan], [1, 1], [1, 1]), ValueError, ("QuinticReference.start", "finite")),
    ("REF.sample('x')", lambda: REF().sample("x"), ValueError, ("QuinticReference.sample: t", "real number")),
    ("REF setstate", lambda: _setstate(REF, ([0, 0], [1, 1], [1, 0])), ValueError, ("QuinticReference.duration[1]",)),
    # Disturbance
    ("white_noise seed=-1", lambda: D.white_noise(Q6, seed=-1), ValueError,
     ("Disturbance.white_noise: seed", "integer in [0, 2**64)")),
    ("white_noise seed=2**64", lambda: D.white_noise(Q6, seed=2**64), ValueError, ("seed", "[0, 2**64)")),
    ("white_noise seed=1.5", lambda: D.white_noise(Q6, seed=1.5), ValueError, ("seed", "integer")),
    ("white_noise seed=True", lambda: D.white_noise(Q6, seed=True), ValueError, ("seed", "integer")),
    ("white_noise seed=array", lambda: D.white_noise(Q6, seed=np.array([1, 2])), ValueError, ("seed", "integer")),
    ("white_noise stddev (5,)", lambda: D.white_noise(np.ones(5), 1), ValueError,
     ("Disturbance.white_noise: stddev", "shape (6,)")),
    ("white_noise stddev < 0", lambda: D.white_noise(-np.ones(6), 1), ValueError, ("stddev[0]", ">= 0")),
    ("harmonic omega (2, 3)", lambda: D.harmonic(Q6, np.zeros((2, 3)), Q6), ValueError,
     ("Disturbance.harmonic: omega", "shape (6,)")),
    ("harmonic phase nan", lambda: D.harmonic(Q6, Q6, [0, 0, math.nan, 0, 0, 0]), ValueError, ("phase", "finite")),
    ("table values (2, 6) for 3 times", lambda: D.table([0.0, 1.0, 2.0], np.zeros((2, 6))), ValueError,
     ("Disturbance.table: values", "(len(times), 6)", "(3, 6)", "(2, 6)")),
    ("table values (2, 5)", lambda: D.table([0.0, 1.0], np.zeros((2, 5))), ValueError, ("values", "(2, 5)")),
    ("table values flat", lambda: D.table([0.0, 1.0], np.zeros(12)), ValueError, ("values", "(12,)")),
    ("table times (2, 1)", lambda: D.table([[0.0], [1.0]], np.zeros((2, 6))), ValueError,
     ("Disturbance.table: times", "shape (n,)")),
    ("table times 'ab'", lambda: D.table("ab", np.zeros((2, 6))), ValueError, ("Disturbance.table: times", "numbers")),
    ("table values 'x'", lambda: D.table([0.0], "x"), ValueError, ("Disturbance.table: values", "numbers")),
    ("table empty", lambda: D.table([], np.zeros((0, 6))), ValueError, ("times", "at least one")),
    ("table not increasing", lambda: D.table([0.0, 0.0], np.zeros((2, 6))), ValueError, ("times", "increasing")),
    ("Disturbance.at('x')", lambda: D.none().at("x"), ValueError, ("Disturbance.at: t", "real number")),
    ("Disturbance.sample('x')", lambda: D.none().sample("x"), ValueError, ("Disturbance.sample: times", "numbers")),
    ("Disturbance setstate", lambda: _setstate(D, dict(D.none().to_dict(), kind="bogus")), ValueError,
     ("Disturbance.kind", "'white_noise'")),
    # controllers
    ("AsmcTde(config=TdeLqrConfig())", lambda: core.AsmcTde(config=LQR()), ValueError,
     ("AsmcTde.config", "a SlidingModeConfig", "TdeLqrConfig")),
    ("AsmcTde(config=5)", lambda: core.AsmcTde(config=5), ValueError, ("AsmcTde.config", "SlidingModeConfig")),
    ("AsmcTde(None)", lambda: core.AsmcTde(None), ValueError, ("AsmcTde.config", "None")),
    ("SmcSac(reading=5)", lambda: core.SmcSac(reading=5), ValueError, ("SmcSac.reading", "'model' or 'plain'")),
    ("SmcSac('other')", lambda: core.SmcSac("other"), ValueError, ("SmcSac.reading", "'other'")),
    ("SmcSac(config=LQR)", lambda: core.SmcSac("model", LQR()), ValueError, ("SmcSac.config", "SlidingModeConfig")),
    ("TdeLqr(config=SMC)", lambda: core.TdeLqr(config=SMC()), ValueError, ("TdeLqr.config", "a TdeLqrConfig")),
    ("AsmcTde.update t='x'", lambda: core.AsmcTde().update(Q6, Q6, RS, "x"), ValueError, ("AsmcTde.update: t", "real number")),
    ("SmcSac.update q (5,)", lambda: core.SmcSac().update(np.zeros(5), Q6, RS, 0.0), ValueError,
     ("SmcSac.update: q", "shape (6,)")),
    ("TdeLqr.update qd 'x'", lambda: core.TdeLqr().update(Q6, "x", RS, 0.0), ValueError, ("TdeLqr.update: qd", "6 real numbers")),
    ("AsmcTde(bogus=1)", lambda: core.AsmcTde(bogus=1), TypeError, ("bogus",)),  # pybind11's own TypeError
    # _simulate
    ("_simulate controller='asmc_tde'", lambda: _simulate(controller="asmc_tde"), ValueError,
     ("_simulate: controller", "a Controller", "str")),
    ("_simulate controller=SMC()", lambda: _simulate(controller=SMC()), ValueError,
     ("_simulate: controller", "SlidingModeConfig")),
    ("SimulationConfig plant=None", lambda: _simulate(plant=None), ValueError, ("SimulationConfig.plant", "a CraneParams")),
    ("SimulationConfig disturbance=0", lambda: _simulate(disturbance=0), ValueError,
     ("SimulationConfig.disturbance", "a Disturbance")),
    ("SimulationConfig substeps=1.5", lambda: _simulate(substeps=1.5), ValueError, ("SimulationConfig.substeps", "integer")),
    ("SimulationConfig substeps=0", lambda: _simulate(substeps=0), ValueError, ("SimulationConfig.substeps", "[1, 10000]")),
    ("SimulationConfig duration='x'", lambda: _simulate(duration="x"), ValueError,
     ("SimulationConfig.duration", "real number")),
    ("SimulationConfig T=0.002", lambda: _simulate(T=0.002), core.ConfigError, ("SimulationConfig.T", "not a field")),
    ("_simulate period mismatch", lambda: _simulate(period=0.001), ValueError, ("period",)),
    ("SimulationConfig initial.q (5,)", lambda: _simulate(initial={"q": np.zeros(5)}), ValueError, ("State.q", "6 real numbers")),
    ("SimulationConfig divergence_angle='x'", lambda: _simulate(divergence_angle="x"), ValueError,
     ("SimulationConfig.divergence_angle", "real number")),
    ("_simulate object without update", lambda: _simulate(controller=object()), ValueError, ("_simulate: controller",)),
    # the plant functions and Plant
    ("mass_matrix(None, q)", lambda: core.mass_matrix(None, Q6), ValueError, ("mass_matrix: params", "a CraneParams")),
    ("forward_dynamics(SMC(), ...)", lambda: core.forward_dynamics(SMC(), Q6, Q6, [0, 0]), ValueError,
     ("forward_dynamics: params", "CraneParams")),
    ("forward_dynamics force (3,)", lambda: core.forward_dynamics(P, Q6, Q6, [0, 0, 0]), ValueError,
     ("forward_dynamics: force", "shape (2,)")),
    ("total_energy qd nan", lambda: core.total_energy(P, Q6, [math.nan] * 6), ValueError, ("total_energy: qd", "finite")),
    ("minimum_potential_energy(1)", lambda: core.minimum_potential_energy(1), ValueError,
     ("minimum_potential_energy: params", "CraneParams")),
    ("zero_dynamics_matrix l1n='x'", lambda: core.zero_dynamics_matrix(P, "x"), ValueError,
     ("zero_dynamics_matrix: l1n", "real number")),
    ("zero_dynamics_matrix l2n=-1", lambda: core.zero_dynamics_matrix(P, None, -1.0), ValueError, ("l2n", "> 0")),
    ("pendulum_axis_model(None)", lambda: core.pendulum_axis_model(None), ValueError,
     ("pendulum_axis_model: params", "CraneParams")),
    ("Plant(None, ...)", lambda: core.Plant(None, Q6, Q6), ValueError, ("Plant: params", "a CraneParams")),
    ("Plant q0 'abc'", lambda: core.Plant(P, "abc", Q6), ValueError, ("Plant: q0", "6 real numbers")),
    ("Plant.step dt='x'", lambda: core.Plant(P, Q6, Q6).step([0, 0], None, "x"), ValueError,
     ("Plant.step: dt", "real number")),
    ("Plant.step dt=0", lambda: core.Plant(P, Q6, Q6).step([0, 0], None, 0.0), ValueError, ("Plant.step: dt", "(0, 0.01]")),
    # methods and functions whose arguments are converted from the C++ signature (def_method, def_checked)
    ("OnlineReference.set_velocity (3,)", lambda: core.OnlineReference().set_velocity([0, 0, 0], 0.0), ValueError,
     ("OnlineReference.set_velocity: velocity", "shape (2,)")),
    ("OnlineReference.set_velocity t='x'", lambda: core.OnlineReference().set_velocity([0, 0], "x"), ValueError,
     ("OnlineReference.set_velocity: t", "real number")),
    ("HoistReference.set_velocity rate=True", lambda: _hoist_reference().set_velocity(True, 0.0), ValueError,
     ("HoistReference.set_velocity: rate", "real number")),
    ("SwayFilter.delay l1='x'", lambda: _sway_filter().delay("x"), ValueError, ("SwayFilter.delay: l1", "real number")),
    ("SwayFilter.reset t=None", lambda: _sway_filter().reset(None), ValueError, ("SwayFilter.reset: t", "real number")),
    ("braking_distance speed='x'", lambda: core.braking_distance("x", 1.0, 1.0), ValueError,
     ("braking_distance: speed", "real number")),
    ("braking_time max_jerk=None", lambda: core.braking_time(1.0, 1.0, None), ValueError,
     ("braking_time: max_jerk", "real number")),
    ("pendulum_modes g='x'", lambda: core.pendulum_modes(8.0, 1.0, 200.0, 5000.0, "x"), ValueError,
     ("pendulum_modes: g", "real number")),
    ("crane_sensor_preset crane=1", lambda: core.crane_sensor_preset("industrial", 1), ValueError,
     ("crane_sensor_preset: crane", "a CraneParams")),
    ("crane_hoist_drive_preset hoist=P", lambda: core.crane_hoist_drive_preset(_hoist_drive_name(), P, P), ValueError,
     ("crane_hoist_drive_preset: hoist", "a HoistParams", "CraneParams")),
]

CASES: List[Case] = _field_cases() + LISTED


@pytest.mark.parametrize("call, exc, substrings", [c[1:] for c in CASES], ids=[c[0] for c in CASES])
def test_bad_argument_raises_a_clear_error(call, exc, substrings):
    with pytest.raises(Exception) as info:
        call()
    err = info.value
    # ConfigError (owner, field, value, rule) is the ValueError of a configuration value.
    assert isinstance(err, exc) and not isinstance(err, RuntimeError), f"{type(err).__name__}: {err}"
    message = str(err)
    for s in substrings:
        assert s in message, f"{s!r} not in {message!r}"
    assert "Unable to cast" not in message, message
    if exc is ValueError:  # not pybind11's "incompatible function arguments" in disguise
        assert "incompatible" not in message, message


# -- numbers are numbers: a real argument refuses booleans, complex numbers, strings and arrays


NOT_REALS = [True, np.True_, 1 + 0j, np.complex128(0.002), "0.002", b"0.002", None, np.array([0.002])]


@pytest.mark.parametrize("value", NOT_REALS, ids=[repr(v) for v in NOT_REALS])
@pytest.mark.parametrize("call", [
    lambda v: core.CraneParams(m1=v),
    lambda v: core.Disturbance.none().at(v),
    lambda v: core.AsmcTde().update(np.zeros(6), np.zeros(6), core.ReferenceSample(), v),
    lambda v: core.OnlineReference().sample(v),
    lambda v: core.StateEstimator(core.EstimatorConfig(kind="difference"), core.SensorConfig(), v),
    lambda v: core.SimulationConfig().num_samples(v),
    lambda v: core.tde_lqr_period_scale(v),
    lambda v: core.zero_order_hold(np.eye(2), np.ones((2, 1)), v),
    lambda v: core.Plant(core.CraneParams(), np.zeros(6), np.zeros(6)).step([0.0, 0.0], None, v),
], ids=["field", "Disturbance.at", "update", "OnlineReference.sample", "StateEstimator", "num_samples",
        "tde_lqr_period_scale", "zero_order_hold", "Plant.step"])
def test_a_real_argument_refuses_booleans_complex_strings_and_arrays(call, value):
    with pytest.raises(ValueError, match="real number"):
        call(value)


@pytest.mark.parametrize("value", [1.0, True, 1.5, "1", None])
def test_an_integer_argument_refuses_floats_booleans_and_strings(value):
    est = core.StateEstimator(core.EstimatorConfig(kind="difference"), core.SensorConfig(), 0.002)
    with pytest.raises(ValueError, match="integer"):
        est.update(np.zeros(6), value, np.zeros(2))
    with pytest.raises(ValueError, match="integer"):
        est.covariance(value, 0)


@pytest.mark.parametrize("fresh", [np.full(3, 1.5), np.array([True] * 3), np.array(["1"] * 3), np.full(3, 300),
                                   np.full(3, -1), np.full(3, 64)])
def test_the_fresh_masks_of_a_run_are_integers_in_range(fresh):
    est = core.StateEstimator(core.EstimatorConfig(kind="difference"), core.SensorConfig(), 0.002)
    with pytest.raises(ValueError, match=r"fresh must be an array of integers in \[0, 63\]"):
        est.run(np.zeros((3, 6)), fresh, np.zeros((3, 2)))


@pytest.mark.parametrize("matrix", [np.array([["1", "0"], ["0", "1"]]), np.eye(2) * (1 + 1j), np.eye(2, dtype=bool),
                                    np.full((2, 2), np.nan)])
def test_the_riccati_solvers_refuse_what_is_not_a_real_matrix(matrix):
    with pytest.raises(ValueError, match="solve_care: A must be"):
        core.solve_care(matrix, np.ones((2, 1)), np.eye(2), np.eye(1))


NOT_NAMES = [b"industrial", bytearray(b"industrial"), 1, None, ["industrial"]]


@pytest.mark.parametrize("value", NOT_NAMES, ids=[repr(v) for v in NOT_NAMES])
@pytest.mark.parametrize("call, where", [
    (lambda v: core.crane_preset(v), "crane_preset: name"),
    (lambda v: core.crane_actuator_preset(v, core.CraneParams()), "crane_actuator_preset: name"),
    (lambda v: core.sensor_preset(v), "sensor_preset: name"),
    (lambda v: core.crane_sensor_preset(v, core.CraneParams()), "crane_sensor_preset: name"),
    (lambda v: core.actuator_preset(v), "actuator_preset: name"),
    (lambda v: core.hoist_drive_preset(v), "hoist_drive_preset: name"),
    (lambda v: core.crane_hoist_drive_preset(v, core.CraneParams()), "crane_hoist_drive_preset: name"),
    (lambda v: core.Controller(name=v), "Controller: name"),
], ids=["crane_preset", "crane_actuator_preset", "sensor_preset", "crane_sensor_preset", "actuator_preset",
        "hoist_drive_preset", "crane_hoist_drive_preset", "Controller"])
def test_a_name_argument_is_a_str_only(call, where, value):
    # pybind11's own string conversion takes bytes as UTF-8: b"industrial" was a preset name.
    with pytest.raises(ValueError, match=f"{where} must be a str, got"):
        call(value)


def test_a_name_argument_still_takes_a_str():
    assert core.actuator_preset("industrial") == core.actuator_preset(name="industrial")
    assert core.Controller(name="mine").name == "mine"


@pytest.mark.parametrize("value", [True, np.True_, np.complex128(0.01 + 1j), "0.01", np.array([0.01])])
def test_the_scaled_losses_fractions_refuse_what_is_not_a_real_number(value):
    with pytest.raises(ValueError, match="with_scaled_losses: friction_fraction_x must be a real number"):
        core.with_scaled_losses(core.CraneParams(), value, 0.01)


@pytest.mark.parametrize("value", [np.nan, -1.0, np.inf, 1e308])
def test_scaled_losses_that_would_make_an_invalid_crane_are_refused(value):
    with pytest.raises(core.ConfigError, match="CraneParams.f_ry"):
        core.with_scaled_losses(core.CraneParams(), 0.01, value)
    assert core.with_scaled_losses(core.CraneParams(), 0.0, 0.01).f_rx == 0.0


@pytest.mark.parametrize("table, line", [("gains.asmc_tde", "Gamma = [true, 1.0]"),
                                         ("reference.limits", "max_velocity = [true, 1]"),
                                         ("gains.tde_lqr.limit", "max_force = [true, 800]")])
def test_a_scenario_file_vector_holding_a_boolean_is_refused(table, line):
    from antisway.scenario_file import ScenarioFileError, scenario_from_toml

    with pytest.raises(ScenarioFileError, match=re.escape(f"{table}.{line.split(' ')[0]}")):
        scenario_from_toml(f'name = "x"\nbase = "scenario1"\n[{table}]\n{line}\n')


_BOOLEAN_ITEM_CALLS = [
    ("ReferenceLimits.max_velocity", lambda v: core.ReferenceLimits(max_velocity=v)),
    ("OperatorCommand.velocity", lambda v: core.OperatorCommand(at=1.0, velocity=v)),
    ("SlidingModeConfig.Gamma", lambda v: core.SlidingModeConfig(Gamma=v)),
    ("SwayFilter.update: speed", lambda v: core.SwayFilter(core.SwayFilterConfig(), core.CraneParams()).update(v, 0.0)),
]


@pytest.mark.parametrize("value", [[True, 1.0], (1.0, np.True_), [0, False]], ids=["list", "tuple", "ints"])
@pytest.mark.parametrize("name, call", _BOOLEAN_ITEM_CALLS, ids=[n for n, _ in _BOOLEAN_ITEM_CALLS])
def test_a_vector_that_mixes_a_boolean_with_numbers_is_refused(name, call, value):
    """numpy turns [True, 1.0] into floats: a boolean item was taken as 1 m/s, a gain of 1."""
    with pytest.raises(ValueError, match=re.escape(name) + ".* real numbers"):
        call(value)
    call([0.5, 1.0])


def test_a_matrix_row_holding_a_boolean_is_refused():
    with pytest.raises(ValueError, match="solve_care: A must be"):
        core.solve_care([[True, 0.0], [0.0, 1.0]], [[1.0], [1.0]], np.eye(2), np.eye(1))


# -- arguments converted from the C++ signature (def_init, def_method_as, def_checked): a bound
# class, a flag or a name of the wrong type is a ValueError naming it, not pybind11's TypeError


def _axis() -> Any:
    return core.MotionAxis(core.ReferenceLimits(max_velocity=[1.0, 1.0], max_acceleration=[1.0, 1.0],
                                                max_jerk=[5.0, 5.0]), 0)


SIGNATURE_CASES: List[Case] = [
    ("with_scaled_losses params=None", lambda: core.with_scaled_losses(None, 0.01, 0.01),
     ("with_scaled_losses: params", "a CraneParams", "None")),
    ("crane_actuator_preset crane=1", lambda: core.crane_actuator_preset("industrial", 1),
     ("crane_actuator_preset: crane", "a CraneParams", "int")),
    ("McMoveAbsolute axis=None", lambda: core.McMoveAbsolute()(None, True, 1.0, 1.0, 1.0, 5.0, 0.0),
     ("McMoveAbsolute: axis", "a MotionAxis")),
    ("McMoveVelocity execute='x'", lambda: core.McMoveVelocity()(_axis(), "x", 0.5, 0.0),
     ("McMoveVelocity: execute", "a bool", "'x'")),
    ("McStop t='x'", lambda: core.McStop()(_axis(), True, "x"), ("McStop: t", "real number")),
    ("StateEstimator sensors=config", lambda: core.StateEstimator(core.EstimatorConfig(), core.EstimatorConfig(), 0.002),
     ("StateEstimator: sensors", "a SensorConfig", "EstimatorConfig")),
    ("EnvelopePlanner hoist_limits=None", lambda: core.EnvelopePlanner({}, 1.0, core.ReferenceLimits(), None, 0.002),
     ("EnvelopePlanner: hoist_limits", "a HoistLimits", "None")),
]


@pytest.mark.parametrize("call, substrings", [c[1:] for c in SIGNATURE_CASES], ids=[c[0] for c in SIGNATURE_CASES])
def test_an_argument_converted_from_the_signature_is_a_value_error_naming_it(call, substrings):
    with pytest.raises(ValueError) as info:
        call()
    for s in substrings:
        assert s in str(info.value), f"{s!r} not in {str(info.value)!r}"
    assert "incompatible" not in str(info.value)


def test_the_motion_blocks_still_take_their_flags_and_numbers():
    axis, block = _axis(), core.McMoveAbsolute()
    out = block(axis, True, 0.5, 1.0, 1.0, 5.0, 0.0)
    assert out.busy and not out.error and block(axis, True, 0.5, 1.0, 1.0, 5.0, 0.002).busy
    assert not core.McStop()(axis, False, 0.004).error
