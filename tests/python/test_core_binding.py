"""The binding of the re-architected core (``antisway._core``), on its own (no antisway.* module).

* Every configuration class bound from a C++ field table: the bad-value cases are derived from
  ``fields()`` (a value just outside every finite bound, NaN and inf where refused), so a field
  added to a table is covered without touching this file; every one must raise ``ConfigError``
  with the right owner, field, value and rule. Round trips (to_dict, replace, pickle, __eq__).
* ``OnlineReference``: position, velocity and acceleration continuous across a new goal mid-move.
* Controllers written in Python (a plain object, a ``Controller`` subclass) in ``_simulate``; an
  exception in their update ends the run and propagates; a bad force is a fault.
* ``limits()`` agrees with the tables and the simulator enforces it.
* Every built-in controller has the same face (one template): its constructor arguments as
  properties, update() giving a ``ControlOutput`` value, copies with the state, pickles of the
  arguments; ``ControlOutput`` is an immutable value (repr, ==, pickle).
* An object made by ``Cls.__new__(Cls)`` without ``__init__`` refuses every method with a
  TypeError (the cases that crashed the interpreter run in a subprocess); ``Disturbance.sample``
  on a million times; goals beyond the range; what a Python controller may return; configuration
  vectors and times that must be real numbers.
"""

from __future__ import annotations

import copy
import inspect
import math
import pickle
import re
import subprocess
import sys
import textwrap
from typing import Any, Dict, List, Tuple

import numpy as np
import pytest

import antisway
import antisway._core as core

CONFIGS = [obj for obj in vars(core).values()
           if inspect.isclass(obj) and callable(getattr(obj, "fields", None)) and callable(getattr(obj, "members", None))]
CONFIG_IDS = [c.__name__ for c in CONFIGS]


def test_every_table_configuration_is_bound():
    assert set(CONFIG_IDS) >= {"CraneParams", "FaultPolicy", "ActuatorLimit", "SlidingModeConfig", "TdeLqrConfig",
                               "ReferenceLimits", "SimulationConfig", "Move", "RealtimeLoopConfig"}


def _contains(f: Dict[str, Any], v: float) -> bool:
    if math.isnan(v):
        return f["allow_nan"]
    if math.isinf(v) and not f["allow_inf"]:
        return False
    above = v >= f["lo"] if f["lo_closed"] else v > f["lo"]
    below = v <= f["hi"] if f["hi_closed"] else v < f["hi"]
    return above and below


def _outside(f: Dict[str, Any]) -> List[float]:
    """Values just outside each finite bound, and NaN / inf where they are refused."""
    out = []
    integer = f["kind"] == "integer"
    if math.isfinite(f["lo"]):
        out.append(f["lo"] - 1 if integer else (np.nextafter(f["lo"], -math.inf) if f["lo_closed"] else f["lo"]))
    if math.isfinite(f["hi"]):
        out.append(f["hi"] + 1 if integer else (np.nextafter(f["hi"], math.inf) if f["hi_closed"] else f["hi"]))
    if not integer:
        if not f["allow_nan"]:
            out.append(math.nan)
        if not f["allow_inf"]:
            out.append(math.inf)
    return [int(v) if integer else float(v) for v in out]


def _bad_cases() -> List[Tuple[type, Dict[str, Any], Any]]:
    cases = []
    for cls in CONFIGS:
        for f in cls.fields():
            if f["kind"] not in ("real", "integer"):
                continue
            for v in _outside(f):
                assert not _contains(f, v)
                cases.append(pytest.param(cls, f, v, id=f"{cls.__name__}.{f['name']}={v!r}"))
    return cases


def _value_for(f: Dict[str, Any], v: Any) -> Any:
    """v for a scalar field; for a vector, the default with component 0 replaced."""
    if f["size"] == 1:
        return v
    return [v] + list(f["default"][1:])


@pytest.mark.parametrize("cls,f,bad", _bad_cases())
def test_a_value_just_outside_a_bound_raises_config_error(cls, f, bad):
    for call in (lambda: cls(**{f["name"]: _value_for(f, bad)}), lambda: cls().replace(**{f["name"]: _value_for(f, bad)})):
        with pytest.raises(core.ConfigError) as info:
            call()
        e = info.value
        assert isinstance(e, ValueError)
        assert e.owner == cls.__name__
        assert e.field == (f["name"] if f["size"] == 1 else f"{f['name']}[0]")
        assert f["rule"].endswith(e.rule), (e.rule, f["rule"])
        assert (math.isnan(e.value) and math.isnan(bad)) or e.value == bad
        assert f"{cls.__name__}.{e.field}" in str(e)


@pytest.mark.parametrize("cls", CONFIGS, ids=CONFIG_IDS)
def test_wrong_types_and_unknown_keywords_raise_config_error(cls):
    for f in cls.fields():
        wrong = {"real": "abc", "integer": 1.5, "choice": "no-such-choice", "flag": 1}[f["kind"]]
        if f["size"] > 1:
            wrong = [1.0] * (f["size"] + 1)
        with pytest.raises(core.ConfigError) as info:
            cls(**{f["name"]: wrong})
        assert info.value.owner == cls.__name__ and info.value.field == f["name"]
        if f["kind"] == "integer":
            with pytest.raises(core.ConfigError, match="integer"):
                cls(**{f["name"]: True})
            assert getattr(cls(**{f["name"]: float(f["default"])}), f["name"]) == f["default"]  # integral float
    with pytest.raises(core.ConfigError) as info:
        cls(no_such_field=1)
    assert info.value.field == "no_such_field"
    assert all(f["name"] in str(info.value) for f in cls.fields())
    with pytest.raises(TypeError):
        cls(1.0)  # keywords only


def _valid_other_value(f: Dict[str, Any]) -> Any:
    """A value within the range that differs from the default."""
    if f["kind"] == "choice":
        return f["choices"][-1] if f["default"] != f["choices"][-1] else f["choices"][0]
    if f["kind"] == "flag":
        return not f["default"]
    d = f["default"][0] if f["size"] > 1 else f["default"]
    if isinstance(d, float) and math.isnan(d):  # "not given": any value in range differs from it
        d = 1.0 if _contains(f, 1.0) else f["lo"] + 1
        if _contains(f, d):
            return _value_for(f, d)
    for candidate in ((d * 1.5 if math.isfinite(d) and d != 0 else 2.0), d + 1, d - 1, (f["lo"] + f["hi"]) / 2, 0.5):
        candidate = int(candidate) if f["kind"] == "integer" else float(candidate)
        if _contains(f, candidate) and candidate != d:
            return _value_for(f, candidate)
    raise AssertionError(f"no other valid value for {f['name']}")


@pytest.mark.parametrize("cls", CONFIGS, ids=CONFIG_IDS)
def test_round_trips(cls):
    default = cls()
    assert cls(**default.to_dict()) == default
    assert pickle.loads(pickle.dumps(default)) == default
    for f in cls.fields():
        value = _valid_other_value(f)
        try:
            changed = default.replace(**{f["name"]: value})
        except core.ConfigError:  # a rule between the components (a range [shortest, longest]): v, 2v, ...
            value = [value[0] * (i + 1) for i in range(f["size"])]
            changed = default.replace(**{f["name"]: value})
        assert changed != default, f["name"]
        got = getattr(changed, f["name"])
        assert np.array_equal(got, value, equal_nan=True) if f["size"] > 1 else got == value
        assert cls(**changed.to_dict()) == changed
        assert cls(**changed.to_dict(deep=True)) == changed
        assert pickle.loads(pickle.dumps(changed)) == changed
        assert getattr(default, f["name"]) == pytest.approx(f["default"], nan_ok=True)  # unchanged: immutable
    assert repr(default).startswith(cls.__name__ + "(")


@pytest.mark.parametrize("cls", CONFIGS, ids=CONFIG_IDS)
def test_fields_describe_the_properties(cls):
    keys = {"name", "unit", "doc", "kind", "size", "default", "rule", "lo", "hi", "lo_closed", "hi_closed", "allow_inf",
            "allow_nan", "choices"}
    obj = cls()
    for f in cls.fields():
        assert set(f) == keys
        prop = getattr(cls, f["name"])
        assert f["doc"].lower()[:20] in prop.__doc__.lower() and "range: " in prop.__doc__ and "default: " in prop.__doc__
        v = getattr(obj, f["name"])
        if f["size"] > 1:
            assert isinstance(v, np.ndarray) and v.shape == (f["size"],)
            assert np.array_equal(v, f["default"], equal_nan=True)  # NaN: "not given" (Move.duration)
        else:
            same = v == f["default"] or (f["kind"] == "real" and np.isnan(v) and np.isnan(f["default"]))  # NaN: not given
            assert same and type(v) is {"real": float, "integer": int, "choice": str, "flag": bool}[f["kind"]]
        assert f"{f['name']} : " in cls.__doc__


def test_nested_members_accept_objects_and_dicts():
    cfg = core.SlidingModeConfig(faults={"max_hold_samples": 7}, limit=core.ActuatorLimit(max_force=[10, 20]))
    assert cfg.faults.max_hold_samples == 7 and cfg.limit.max_force.tolist() == [10, 20]
    with pytest.raises(core.ConfigError) as info:
        core.TdeLqrConfig(nominal={"l1": -1.0})
    assert (info.value.owner, info.value.field) == ("CraneParams", "l1")
    with pytest.raises(core.ConfigError) as info:
        core.SlidingModeConfig(nominal=5)
    assert info.value.field == "nominal"
    assert core.SlidingModeConfig.smc_sac_defaults(T=0.001).Lambda.tolist() == [10.0, 13.0]
    sim = core.SimulationConfig(initial={"q": [0, 0, 0.1, 0, 0, 0]},
                                reference={"moves": [{"at": 1.0, "goal": [1, 2]}], "limits": {"max_velocity": [0.5, 0.5]}},
                                disturbance=core.Disturbance.paper_harmonic())
    assert core.SimulationConfig(**sim.to_dict(deep=True)) == sim
    with pytest.raises(core.ConfigError) as info:
        core.SimulationConfig(initial={"q": [0, 0, 1.6, 0, 0, 0]})
    assert info.value.field == "initial.q[th1]" and "SimulationConfig.initial.q[th1]" in str(info.value)


def test_config_error_pickles_with_its_attributes():
    try:
        core.CraneParams(m1=-1.0)
    except core.ConfigError as e:
        again = pickle.loads(pickle.dumps(e))
        assert (again.owner, again.field, again.value, again.rule, str(again)) == (e.owner, e.field, e.value, e.rule, str(e))
    else:
        raise AssertionError("no ConfigError")


# -- the online reference --------------------------------------------------------------------

def test_online_reference_is_continuous_across_a_new_goal_mid_move():
    ref = core.OnlineReference(core.ReferenceLimits(max_velocity=[0.5, 0.4], max_acceleration=[0.3, 0.3]))
    ref.reset([0.0, 0.0], 0.0)
    assert ref.set_goal([3.0, 2.0], 0.0) == core.ReferenceResult.OK
    assert ref.mode(0) == "move" and ref.move_end(0) > 0
    dt = 1e-3
    t = 0.0
    prev = ref.sample(0.0)
    switched = False
    while t < 40.0:
        t = round(t + dt, 9)
        if not switched and t >= 4.0:
            before = ref.sample(t)
            assert ref.set_goal([-1.0, 1.0], t, duration=None) == core.ReferenceResult.OK
            after = ref.sample(t)
            for a, b in ((before.pos, after.pos), (before.vel, after.vel), (before.acc, after.acc)):
                np.testing.assert_allclose(a, b, atol=1e-12)
            switched = True
        cur = ref.sample(t)
        assert np.all(np.abs(cur.pos - prev.pos) <= 0.5 * dt + 1e-9)  # within the velocity limit
        assert np.all(np.abs(cur.vel - prev.vel) <= 0.3 * dt + 1e-9)  # within the acceleration limit
        prev = cur
    np.testing.assert_allclose(prev.pos, [-1.0, 1.0], atol=1e-9)
    assert ref.mode(0) in ("hold", "move")
    assert ref.set_goal([np.nan, 0.0], t) == core.ReferenceResult.NON_FINITE
    assert ref.set_goal([1.0, 1.0], t, duration=[-1.0, 1.0]) == core.ReferenceResult.BAD_DURATION
    assert core.OnlineReference().set_goal([1.0, 1.0], 0.0) == core.ReferenceResult.NO_LIMITS
    with pytest.raises(ValueError, match="OnlineReference.sample: t"):
        ref.sample(math.nan)
    with pytest.raises(ValueError, match="axis"):
        ref.mode(2)


def test_quintic_reference_refuses_nan_and_disturbance_needs_intervals():
    with pytest.raises(ValueError, match="NaN"):
        core.QuinticReference().sample(math.nan)
    noise = core.Disturbance.white_noise(np.ones(6), seed=1)
    with pytest.raises(ValueError, match="interval"):
        noise.at(0.0)
    with pytest.raises(ValueError, match="intervals"):
        noise.sample([0.0, 0.002])
    np.testing.assert_array_equal(noise.at(0.0, 3), noise.at(5.0, 3))  # a function of the interval only
    assert noise.sample([0.0, 0.002], [0, 1]).shape == (2, 6)
    assert pickle.loads(pickle.dumps(noise)) == noise


# -- controllers written in Python -----------------------------------------------------------

def _pd(q, qd, ref, kp=200.0, kd=120.0):
    return [float(-kp * (q[i] - ref.pos[i]) - kd * (qd[i] - ref.vel[i])) for i in range(2)]


class PlainPD:
    period = 0.002

    def __init__(self):
        self.calls = 0
        self.resets = 0

    def update(self, q, qd, reference, t):
        self.calls += 1
        return _pd(q, qd, reference)

    def reset(self):
        self.resets += 1


class SubclassPD(core.Controller):
    def __init__(self):
        super().__init__(period=0.002, name="sub_pd")
        self.resets = 0

    def update(self, q, qd, reference, t):
        return {"force": np.array(_pd(q, qd, reference))}

    def reset(self):
        self.resets += 1


MOVE = core.SimulationConfig(duration=30.0,
                             reference={"moves": [core.Move(at=0.5, goal=[2.0, 1.0], duration=[20.0, 15.0])]})


@pytest.mark.parametrize("make", [PlainPD, SubclassPD], ids=["plain", "subclass"])
def test_a_python_controller_runs_in_the_simulator(make):
    ctrl = make()
    out = core._simulate(MOVE, ctrl)
    assert out["summary"].status == core.SimulationStatus.COMPLETED and out["summary"].samples == MOVE.num_samples(0.002)
    assert out["summary"].moves_applied == 1 and out["summary"].period == 0.002
    np.testing.assert_allclose(out["arrays"]["q"][-1, :2], [2.0, 1.0], atol=0.05)
    assert ctrl.resets == 1 and out["summary"].faulty_samples == 0
    np.testing.assert_allclose(out["arrays"]["q_ref"][-1], [2.0, 1.0])


def test_plain_and_subclass_controllers_agree():
    a = core._simulate(MOVE.replace(duration=2.0), PlainPD())
    b = core._simulate(MOVE.replace(duration=2.0), SubclassPD())
    np.testing.assert_array_equal(a["arrays"]["force"], b["arrays"]["force"])


def test_the_period_of_a_plain_object():
    class NoPeriod:
        def update(self, q, qd, reference, t):
            return (0.0, 0.0)

    with pytest.raises(ValueError, match="period"):
        core._simulate(MOVE, NoPeriod())
    out = core._simulate(MOVE.replace(duration=0.1), NoPeriod(), period=0.01)
    assert out["summary"].samples == 11 and out["summary"].period == 0.01
    with pytest.raises(core.ConfigError) as info:  # a C++ ConfigError (check_simulation)
        core._simulate(MOVE, NoPeriod(), period=-1.0)
    assert info.value.field == "period()"
    with pytest.raises(ValueError, match="differs"):
        core._simulate(MOVE, core.TdeLqr(), period=0.001)
    with pytest.raises(ValueError, match="update"):
        core._simulate(MOVE, object())


def test_subclass_attributes_period_and_name():
    class Fast(core.Controller):
        period = 0.001
        name = "fast"

        def update(self, q, qd, reference, t):
            return [0.0, 0.0]

    c = Fast()
    assert (c.period, c.name) == (0.001, "fast")
    assert core._simulate(MOVE.replace(duration=0.01), c)["summary"].samples == 11
    c.reset()  # the run left its last sample time behind: t = 0 would not be increasing
    out = core.Controller.update(c, np.zeros(6), np.zeros(6), core.ReferenceSample(pos=[1.0, 0.0]), 0.0)
    assert out.status == core.ControlStatus.OK and out.e_a.tolist() == [-1.0, 0.0]


@pytest.mark.parametrize("kind", ["plain", "subclass"])
def test_an_exception_in_python_update_propagates_and_ends_the_run(kind):
    calls = []

    def update(self, q, qd, reference, t):
        calls.append(t)
        if t >= 1.0:
            raise KeyError(f"boom at {t}")
        return [0.0, 0.0]

    base = (object,) if kind == "plain" else (core.Controller,)
    cls = type("Boom", base, {"update": update, "period": 0.002})
    with pytest.raises(KeyError, match="boom at 1"):
        core._simulate(MOVE, cls())
    assert len(calls) == 501  # samples 0 .. 500: the run ended at the sample that raised
    with pytest.raises(KeyError):  # and from a direct update of a subclass, through the base method
        obj = cls()
        if kind == "subclass":
            core.Controller.update(obj, np.zeros(6), np.zeros(6), core.ReferenceSample(), 2.0)
        else:
            obj.update(np.zeros(6), np.zeros(6), core.ReferenceSample(), 2.0)


@pytest.mark.parametrize("bad", [[math.nan, 0.0], [1.0, 2.0, 3.0], None, "ab", {"no_force": 1}])
def test_a_bad_force_from_python_holds_then_latches(bad):
    class Bad:
        period = 0.002

        def update(self, q, qd, reference, t):
            return bad if t > 0.05 else [1.0, 1.0]

    out = core._simulate(MOVE.replace(duration=0.1), Bad())
    status, fault, force = out["arrays"]["status"], out["arrays"]["fault"], out["arrays"]["force"]
    first = int(np.argmax(status != 0))
    hold = core.FaultPolicy().max_hold_samples
    assert all(status[first:first + hold] == int(core.ControlStatus.HOLDING_FORCE))
    assert all(fault[first:first + hold] == int(core.MeasurementFault.NON_FINITE_FORCE))
    np.testing.assert_array_equal(force[first:first + hold], 1.0)
    assert status[first + hold] == int(core.ControlStatus.FAULT) and np.all(force[first + hold:] == 0.0)
    assert np.all(fault[first + hold + 1:] == int(core.MeasurementFault.LATCHED))
    # the run goes to its end, and a latched fault is never a success
    assert out["summary"].status == core.SimulationStatus.FAULTED and out["summary"].samples == 51
    assert out["summary"].holding_samples == hold and out["summary"].fault_latched_samples == 51 - first - hold


def test_a_builtin_controller_takes_a_reference_sample():
    c = core.TdeLqr()
    out = c.update(np.zeros(6), np.zeros(6), core.ReferenceSample(pos=[0.1, 0.0]), 0.0)
    assert set(out.to_dict()) >= {"force", "unclipped", "s", "e", "e_a", "f_hat", "qdd_est", "status", "fault"}
    out = c.update(np.zeros(6), np.zeros(6), core.ReferenceSample(pos=[math.nan, 0.0]), 0.002)
    assert out.fault == core.MeasurementFault.NON_FINITE_REFERENCE
    with pytest.raises(ValueError, match="TdeLqr.update: reference"):
        c.update(np.zeros(6), np.zeros(6), (0.0, 0.0), 0.004)
    with pytest.raises(core.ConfigError):
        core.AsmcTde(core.SlidingModeConfig(T=2.0))


# -- the shared caps -------------------------------------------------------------------------

def test_limits_agree_with_the_tables_and_are_enforced():
    caps = core.limits()
    assert set(caps) == {"max_samples", "max_moves", "min_substeps", "max_substeps", "max_table_rows",
                         "log_bytes_per_sample", "sensing_log_bytes_per_sample", "hoist_log_bytes_per_sample", "max_log_bytes", "max_plant_steps", "max_plant_step"}
    sub = next(f for f in core.SimulationConfig.fields() if f["name"] == "substeps")
    assert (caps["min_substeps"], caps["max_substeps"]) == (sub["lo"], sub["hi"])
    core.SimulationConfig(substeps=caps["max_substeps"])
    with pytest.raises(core.ConfigError):
        core.SimulationConfig(substeps=caps["max_substeps"] + 1)
    moves = [core.Move(at=float(k), goal=[0.0, 0.0], duration=[1.0, 1.0]) for k in range(caps["max_moves"])]
    assert len(core.SimulationConfig(reference={"moves": moves}).reference.moves) == caps["max_moves"]
    with pytest.raises(core.ConfigError) as info:
        core.SimulationConfig(reference={"moves": moves + moves[:1]})
    assert info.value.field == "moves"
    too_long = core.SimulationConfig(duration=caps["max_samples"] * 0.002)
    with pytest.raises(core.ConfigError) as info:  # before anything is allocated
        core._simulate(too_long, core.TdeLqr())
    assert info.value.field == "duration"


BUILTIN = [(core.AsmcTde, ("config",)), (core.SmcSac, ("reading", "config")), (core.TdeLqr, ("config",)),
           (core.ShapedPd, ("config",)), (core.ShapedAsmcTde, ("config", "shaper")),
           (core.SwayFilterController, ("config",))]


def _run_a_little(ctrl: Any, n: int = 30) -> Any:
    ref = core.QuinticReference()
    for k in range(n):
        t = k * ctrl.period
        s = ref.sample(t)
        ctrl.update(np.r_[s[0], 0.01 * math.sin(k), 0.0, 0.0, 0.0], np.full(6, 0.01 * k),
                    core.ReferenceSample(pos=s[0], vel=s[1], acc=s[2]), t)
    return ctrl


@pytest.mark.parametrize("cls, args", BUILTIN, ids=[c.__name__ for c, _ in BUILTIN])
def test_every_builtin_controller_has_the_same_face(cls, args):
    c = cls()
    assert {a: getattr(c, a) for a in args} == {a: getattr(cls(**{a: getattr(c, a) for a in args}), a) for a in args}
    assert c.period > 0 and isinstance(c.name, str)
    _run_a_little(c)
    with pytest.raises(TypeError, match="cannot pickle a controller that has run"):  # its state would be dropped
        pickle.dumps(c)
    q, qd, r, t = np.full(6, 0.02), np.full(6, -0.1), core.ReferenceSample(pos=[0.1, 0.1]), 30 * c.period
    for twin in (copy.copy(c), copy.deepcopy(c)):  # the full state comes along
        assert type(twin) is cls and twin.update(q, qd, r, t) == copy.deepcopy(c).update(q, qd, r, t)
    c.reset()
    again = pickle.loads(pickle.dumps(c))
    assert type(again) is cls and all(getattr(again, a) == getattr(c, a) for a in args)
    with pytest.raises(ValueError, match=re.escape(f"{cls.__name__}: pickle state must be ({', '.join(args)}")):
        cls.__new__(cls).__setstate__(())


def test_control_output_is_an_immutable_value():
    c = core.TdeLqr()
    out = c.update(np.zeros(6), np.zeros(6), core.ReferenceSample(pos=[0.1, 0.0]), 0.0)
    assert isinstance(out, core.ControlOutput) and out.status == core.ControlStatus.OK
    assert out.force.shape == (2,) and out.qdd_est.shape == (6,) and out.reference == core.ReferenceSample(pos=[0.1, 0.0])
    assert repr(out).startswith("ControlOutput(force=[") and "status=<ControlStatus.OK: 0>" in repr(out)
    assert out == pickle.loads(pickle.dumps(out)) == copy.deepcopy(out)
    rejected = c.update(np.full(6, math.nan), np.zeros(6), core.ReferenceSample(), 0.002)
    assert np.isnan(rejected.s).all() and rejected == pickle.loads(pickle.dumps(rejected))  # NaN equals NaN here
    assert rejected != out and out != out.to_dict()
    with pytest.raises(AttributeError):
        out.force = np.zeros(2)
    with pytest.raises(TypeError):
        hash(out)


def test_a_python_controller_may_return_a_wrapped_controllers_output():
    class Wrapper(core.Controller):
        def __init__(self):
            super().__init__(period=0.002)
            self.inner = core.AsmcTde()

        def update(self, q, qd, reference, t):
            return self.inner.update(q, qd, reference, t)

    out = core.Controller.update(Wrapper(), np.zeros(6), np.zeros(6), core.ReferenceSample(pos=[0.5, 0.0]), 0.0)
    want = core.AsmcTde().update(np.zeros(6), np.zeros(6), core.ReferenceSample(pos=[0.5, 0.0]), 0.0)
    assert out.status == core.ControlStatus.OK and out.force.tolist() == want.force.tolist() != [0.0, 0.0]


def test_simulation_summary_is_an_immutable_value_read_back_from_its_dict():
    s = core._simulate(MOVE.replace(duration=0.1), core.TdeLqr())["summary"]
    assert isinstance(s, core.SimulationSummary) and s.status == core.SimulationStatus.COMPLETED
    assert (s.samples, s.period, s.reason, s.faulty_samples) == (51, 0.002, "", 0) and s.t_end == pytest.approx(0.1)
    assert list(s.to_dict()) == ["samples", "status", "reason", "t_end", "faulty_samples", "saturated_samples",
                                 "moves_applied", "moves_limited", "dropped_readings", "estimator_coasting",
                                 "estimator_faults", "actuator_limited", "holding_samples", "fault_latched_samples",
                                 "hoist_moves_refused", "hoist_limited", "brake_slips", "operator_commands_applied",
                                 "commands_ignored", "controller_rearms", "fault_latched_at", "stop_at", "stop_kind",
                                 "period"]
    plain = dict(s.to_dict(), status=int(s.status))  # as a result file holds it
    assert core.SimulationSummary.from_dict(plain) == s == pickle.loads(pickle.dumps(s))
    assert repr(s).startswith("SimulationSummary(samples=51, status=<SimulationStatus.COMPLETED: 0>, reason=''")
    assert core.SimulationSummary.from_dict({"samples": 3}) != s
    assert math.isnan(core.SimulationSummary.from_dict({}).period)
    with pytest.raises(ValueError, match="SimulationSummary: unknown key 'sample'"):
        core.SimulationSummary.from_dict({"sample": 3})
    with pytest.raises(ValueError, match=r"SimulationSummary.status must be an integer in \[0, 5\]"):
        core.SimulationSummary.from_dict({"status": 7})
    with pytest.raises(AttributeError):
        s.samples = 2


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


# -- objects made without __init__ (a TypeError, never a crash: the crashing cases run in a subprocess),
# Disturbance.sample on large inputs, goals beyond the range, and what a Python controller may return


def _run_python(source: str) -> subprocess.CompletedProcess:
    return subprocess.run([sys.executable, "-c", textwrap.dedent(source)], capture_output=True, text=True,
                          timeout=300)


def bound_classes() -> list:
    """Every class of antisway._core that pybind11 binds (not the enums, not ConfigError)."""
    meta = type(core.CraneParams)
    return sorted((v for v in vars(core).values() if isinstance(v, type) and type(v) is meta),
                  key=lambda c: c.__name__)


def test_sampling_a_million_times_does_not_read_past_the_intervals():
    run = _run_python("""
        import numpy as np
        from antisway._core import Disturbance
        t = np.linspace(0.0, 1.0, 10**6)
        for d in (Disturbance.paper_harmonic(), Disturbance.none()):
            v = d.sample(t)
            assert v.shape == (10**6, 6)
            for k in (0, 1, 123456, 10**6 - 1):
                assert (v[k] == d.at(t[k])).all(), k
        print("ok")
        """)
    assert run.returncode == 0 and run.stdout.strip() == "ok", (run.returncode, run.stderr[-2000:])


def test_white_noise_samples_each_given_interval():
    d = core.Disturbance.white_noise(np.ones(6), 7)
    t = np.linspace(0.0, 1.0, 2001)
    k = np.arange(2001)
    v = d.sample(t, k)
    for i in (0, 1000, 2000):
        np.testing.assert_array_equal(v[i], d.at(t[i], int(k[i])))
    with pytest.raises(ValueError, match="intervals must be integers"):
        d.sample(t, k + 0.5)


def test_the_bound_classes_are_the_ones_the_property_test_covers():
    names = {c.__name__ for c in bound_classes()}
    assert {"CraneParams", "Plant", "AsmcTde", "SmcSac", "TdeLqr", "ShapedPd", "ShapedAsmcTde", "Controller",
            "Disturbance", "OnlineReference", "StateEstimator", "SimulationConfig"} <= names


def test_an_object_made_by_new_without_init_refuses_every_method_and_property():
    """Every public method, property and dunder of every bound class, on an object that
    Cls.__new__(Cls) made: a TypeError saying so, never a segfault or uninitialised memory."""
    run = _run_python("""
        from antisway import _core as core
        meta = type(core.CraneParams)
        skip = {"__init__", "__new__", "__setstate__", "__doc__", "__module__", "__hash__", "__dict__",
                "__weakref__", "__annotations__", "__firstlineno__", "__static_attributes__"}
        refused = {}
        for cls in [v for v in vars(core).values() if isinstance(v, type) and type(v) is meta]:
            obj = cls.__new__(cls)
            refused[cls.__name__] = 0
            for name, attr in vars(cls).items():
                if name in skip or isinstance(attr, staticmethod) or type(attr).__name__ == "builtin_function_or_method":
                    continue
                calls = [lambda: getattr(obj, name)] if isinstance(attr, property) else [
                    (lambda n: lambda: getattr(obj, name)(*([None] * n)))(n) for n in range(7)]
                for call in calls:
                    try:
                        call()
                    except TypeError as e:
                        if "without __init__()" in str(e):
                            refused[cls.__name__] += 1
                        elif isinstance(attr, property):
                            raise
                    else:
                        raise AssertionError(f"{cls.__name__}.{name} ran on an uninitialised object")
        assert all(refused.values()), refused
        print(sum(refused.values()))
        """)
    assert run.returncode == 0, (run.returncode, run.stderr[-3000:])
    assert int(run.stdout.strip()) > 100


@pytest.mark.parametrize("call", [
    "core.AsmcTde.__new__(core.AsmcTde).reset()",
    "core.TdeLqr.__new__(core.TdeLqr).update(np.zeros(6), np.zeros(6), core.ReferenceSample(), 0.0)",
    "core._simulate(core.SimulationConfig(duration=0.1), core.TdeLqr.__new__(core.TdeLqr))",
    "core.AsmcTde(core.SlidingModeConfig.__new__(core.SlidingModeConfig))",
    "core.Plant(core.CraneParams.__new__(core.CraneParams), np.zeros(6), np.zeros(6))",
    "core.CraneParams.__new__(core.CraneParams).m1",
    "core.Plant.__new__(core.Plant).q",
])
def test_the_reported_uninitialised_calls_are_type_errors(call):
    run = _run_python(f"""
        import numpy as np
        from antisway import _core as core
        try:
            {call}
        except TypeError as e:
            assert "without __init__()" in str(e), str(e)
            print("refused")
        """)
    assert run.returncode == 0 and run.stdout.strip() == "refused", (run.returncode, run.stdout, run.stderr[-2000:])


def test_pickle_and_copy_still_build_their_objects():
    import copy
    import pickle

    for obj in (core.CraneParams(m1=5.0), core.Disturbance.paper_harmonic(), core.TdeLqr(),
                core.Plant(core.CraneParams(), np.zeros(6), np.zeros(6))):
        assert type(pickle.loads(pickle.dumps(obj))) is type(obj)
        assert type(copy.deepcopy(obj)) is type(obj)
    assert pickle.loads(pickle.dumps(core.CraneParams(m1=5.0))).m1 == 5.0


def test_a_python_subclass_that_skips_super_init_is_refused():
    class Forgot(core.Controller):
        def __init__(self):  # no super().__init__()
            pass

        def update(self, q, qd, reference, t):
            return [0.0, 0.0]

    with pytest.raises(TypeError):
        Forgot()


def test_a_goal_beyond_the_scenario_range_is_refused_and_the_reference_kept():
    ref = core.OnlineReference()
    ref.reset([0.0, 0.0], 0.0)
    R = core.ReferenceResult
    assert ref.set_goal([1e300, 0.0], 0.0, [30.0, 30.0]) == R.OUT_OF_RANGE
    assert ref.set_goal([5000.0, 0.0], 0.0, 30.0) == R.OUT_OF_RANGE
    assert ref.set_goal([0.0, -1000.0000001], 0.0, 30.0) == R.OUT_OF_RANGE
    assert ref.mode(0) == "hold" and ref.sample(1.0).pos.tolist() == [0.0, 0.0]
    assert ref.set_goal([1000.0, -1000.0], 0.0, 30.0) == R.OK
    jog = core.OnlineReference(core.ReferenceLimits(max_acceleration=[1.0, 1.0], max_jerk=[1.0, 1.0]))
    assert jog.set_velocity([0.0, 1e300], 0.0) == R.OUT_OF_RANGE
    assert jog.set_velocity([101.0, 0.0], 0.0) == R.OUT_OF_RANGE
    with pytest.raises(ValueError, match=r"position must be in \[-1000, 1000\]"):
        ref.reset([1e300, 0.0], 0.0)
    with pytest.raises(core.ConfigError, match=r"QuinticReference.goal\[0\] must be in \[-1000, 1000\]"):
        core.QuinticReference(goal=[5000.0, 0.0])


WRONG_FORCES = [np.array(["1e3", "2"]), np.array([b"1", b"2"]), ["1e3", 2.0], [b"1", 2.0], "12", b"12",
                np.array([1 + 1j, 2]), [1 + 0j, 2.0], [np.complex128(1000.0), 2.0], np.array([True, False]),
                [True, 1.0], [np.True_, 2.0], {"force": np.array(["1000", "2"])}, np.array([1.0, 2.0], dtype=object)]


@pytest.mark.parametrize("force", WRONG_FORCES, ids=[repr(f)[:40] for f in WRONG_FORCES])
def test_a_python_controller_returning_what_is_not_two_reals_is_refused(force):
    class Wrong(core.Controller):
        def __init__(self):
            super().__init__(period=0.002)

        def update(self, q, qd, reference, t):
            return force

    out = core.Controller.update(Wrong(), np.zeros(6), np.zeros(6), core.ReferenceSample(), 0.0)
    assert out.status == core.ControlStatus.HOLDING_FORCE
    assert out.fault == core.MeasurementFault.NON_FINITE_FORCE
    assert out.force.tolist() == [0.0, 0.0]


@pytest.mark.parametrize("force", [[1000.0, 2], (np.float32(1.5), np.int64(2)), np.array([1, 2], dtype=np.int8),
                                   {"force": np.array([3.0, 4.0])}])
def test_a_python_controller_returning_two_reals_is_applied(force):
    class Right(core.Controller):
        def __init__(self):
            super().__init__(period=0.002)

        def update(self, q, qd, reference, t):
            return force

    out = core.Controller.update(Right(), np.zeros(6), np.zeros(6), core.ReferenceSample(), 0.0)
    assert out.status == core.ControlStatus.OK
    f = force["force"] if isinstance(force, dict) else force
    assert out.force.tolist() == [float(f[0]), float(f[1])]


def test_a_subclass_period_that_is_not_a_real_number_is_refused():
    class BoolPeriod(core.Controller):
        period = True

        def update(self, q, qd, reference, t):
            return [0.0, 0.0]

    with pytest.raises(core.ConfigError, match="period"):  # the C++ side reads it as not a number
        core._simulate(core.SimulationConfig(duration=0.1), BoolPeriod())


def test_the_sway_filter_returns_an_immutable_typed_output():
    f = core.SwayFilter(core.SwayFilterConfig(), core.CraneParams())
    out = f.update([0.5, 0.0], 0.0)
    assert isinstance(out, core.SwayFilterOutput) and out.status == core.SwayFilterStatus.OK
    assert list(out.to_dict()) == ["speed", "ramped", "shaped", "correction", "rope_length", "omega", "status"]
    assert out.speed.shape == (2,) and len(out.omega) == 2 and out.rope_length == core.CraneParams().l1
    assert np.array_equal(out["speed"], out.speed) and out["status"] is out.status  # read by key, as the dict was
    with pytest.raises(KeyError):
        out["force"]
    assert out == pickle.loads(pickle.dumps(out)) == copy.deepcopy(out)
    assert repr(out).startswith("SwayFilterOutput(speed=[")
    with pytest.raises(AttributeError):
        out.speed = np.zeros(2)


def _stop_limits():
    return core.ReferenceLimits(max_velocity=[1.0, 1.0], max_acceleration=[0.3, 0.3], max_jerk=[0.5, 0.5])


def _envelope_planner():
    envelope = {"x": [-5.0, 20.0], "y": [-5.0, 5.0], "rope_length": [1.0, 10.0],
                "zones": [{"x": [4.0, 6.0], "y": [-1000.0, 1000.0], "z_top": -3.0}]}
    hoist = core.HoistLimits(max_hoist_velocity=0.5, max_hoist_acceleration=0.3)
    p = core.EnvelopePlanner(envelope, 1.0, _stop_limits(), hoist, 0.002)
    assert p.reset([0.0, 0.0], 6.0) == core.EnvelopeResult.OK
    return p


def _check_typed_result(out, cls, keys):
    """A typed result: its class, its fields by attribute and by key (as the dict it replaced was
    read), to_dict() with exactly those keys, immutable, equal to its pickle and deep copy."""
    assert isinstance(out, cls) and list(out.to_dict()) == keys
    for k in keys:
        a, b = getattr(out, k), out[k]
        assert np.array_equal(a, b) if isinstance(a, np.ndarray) else a == b, k
    with pytest.raises(KeyError):
        out["no_such_field"]
    with pytest.raises(AttributeError):
        setattr(out, keys[0], getattr(out, keys[0]))
    assert out == pickle.loads(pickle.dumps(out)) == copy.deepcopy(out)
    assert repr(out).startswith(cls.__name__ + "(" + keys[0] + "=")


def test_predict_stop_returns_a_typed_stop_prediction():
    ref = core.OnlineReference(_stop_limits())
    ref.set_velocity([1.0, 0.5], 0.0)
    p = core.predict_stop(ref, 10.0)
    _check_typed_result(p, core.StopPrediction, ["rest", "distance", "low", "high"])
    np.testing.assert_allclose(p.distance, p.rest - ref.sample(10.0).pos, atol=1e-12)
    assert p.distance[0] == pytest.approx(core.braking_distance(1.0, 0.3, 0.5), abs=1e-9)
    assert (p.low <= p.rest).all() and (p.rest <= p.high).all()


def test_the_envelope_planner_returns_a_typed_plan_and_samples():
    p = _envelope_planner()
    plan = p.move_to([10.0, 0.0], t=0.0)
    _check_typed_result(plan, core.EnvelopePlan, ["result", "zone", "rope_length"])
    assert plan.result == core.EnvelopeResult.OK and plan.zone == 0 and 1.0 < plan.rope_length < 6.0
    s = p.sample(0.002)
    _check_typed_result(s, core.EnvelopeSample, ["trolley", "hoist", "phase", "guard_stop"])
    assert isinstance(s.trolley, core.ReferenceSample) and isinstance(s.hoist, core.HoistSample)
    assert s.phase == core.EnvelopePhase.LIFT and s.guard_stop is False
    assert s.hoist.length == pytest.approx(6.0, abs=1e-3)


def test_the_state_estimator_returns_a_typed_estimate():
    est = core.StateEstimator(core.EstimatorConfig(kind="kalman"), core.SensorConfig(), 0.002)
    q = np.array([0.5, -0.2, 0.01, 0.0, 0.02, 0.0])
    e = est.update(q, 63, [0.0, 0.0])
    _check_typed_result(e, core.Estimate, ["q", "qd", "force", "status", "stale"])
    assert e.q.shape == (6,) and e.qd.shape == (6,) and e.force.shape == (2,)
    assert e.status == core.EstimatorStatus.OK and e.stale == 0
    est.reset()
    assert est.update(q, 63, [0.0, 0.0]) == e  # the same first sample after reset() gives the same estimate


@pytest.mark.parametrize("cls", ["ControlOutput", "SimulationSummary", "ReferenceSample", "SwayFilterOutput",
                                 "HoistSample", "StopPrediction", "EnvelopePlan", "EnvelopeSample", "Estimate"])
def test_a_value_types_docstring_lists_every_field_with_its_type_and_doc(cls):
    """The Attributes section is generated from the fields the properties come from: one entry
    per field, its Python type (an array's shape) and the property's own docstring."""
    c = getattr(core, cls)
    doc = c.__doc__
    assert "\nAttributes\n----------\n" in doc
    attributes = doc.split("\nAttributes\n----------\n", 1)[1]
    names = [k for k, v in vars(c).items() if isinstance(v, property)]
    assert names
    for name in names:
        entry = re.search(rf"^{name} : (.+)\n    (.+)$", attributes, re.M)
        assert entry, (cls, name)
        assert entry.group(2) == getattr(c, name).__doc__, (cls, name)


@pytest.mark.parametrize("cls", ["AsmcTde", "SmcSac", "TdeLqr", "ShapedPd", "ShapedAsmcTde", "SwayFilterController"])
def test_a_controllers_parameters_are_documented_from_its_configurations_field_table(cls):
    """Each constructor argument has its Parameters entry; a configuration's names its class and
    carries its table's own doc (what fields() of the class is generated from)."""
    c = getattr(core, cls)
    params = c.__doc__.split("\nParameters\n----------\n", 1)[1].split("\nRaises\n------\n", 1)[0]
    flat = " ".join(params.split())
    for name in re.findall(r"^(\w+) : ", params, re.M):
        default = getattr(c(), name)
        if hasattr(type(default), "fields"):
            assert re.search(rf"^{name} : {type(default).__name__}, optional$", params, re.M), (cls, name)
            table_doc = inspect.getdoc(type(default)).split("\n\n", 1)[0]
            assert " ".join(table_doc.split()) in flat, (cls, name)
    args = [n for n in ("reading", "config", "shaper") if hasattr(c, n)]
    assert re.findall(r"^(\w+) : ", params, re.M) == args


# -- the log of a run: a RunLog, one property per signal of log_signals() ---------------------------

SENSING_MOVE = MOVE.replace(duration=0.1, estimator={"kind": "kalman"})


def test_simulate_returns_a_run_log_whose_properties_are_the_signals_of_the_log_table():
    """Every signal of the table is a property: the very array the loop wrote (the same object
    as arrays[name]) for a logged group, None for a group the run did not log."""
    log = core._simulate(MOVE.replace(duration=0.1), core.TdeLqr())
    assert isinstance(log, core.RunLog)
    signals = core.log_signals()
    assert {s["name"] for s in signals} <= set(dir(core.RunLog))
    for s in signals:
        got = getattr(log, s["name"])
        if s["group"] == "always":
            assert got is log.arrays[s["name"]], s["name"]
            assert got.dtype == np.dtype(s["dtype"]) and got.shape[1:] == (() if s["width"] == 1 else (s["width"],))
        else:
            assert got is None and s["name"] not in log.arrays, s["name"]
    sensed = core._simulate(SENSING_MOVE, core.TdeLqr())
    assert all(getattr(sensed, s["name"]) is sensed.arrays[s["name"]] for s in signals if s["group"] != "hoist")


def test_a_run_logs_signal_properties_are_documented_from_the_log_table():
    for s in core.log_signals():
        doc = getattr(core.RunLog, s["name"]).__doc__
        assert doc.startswith(s["doc"][0].upper() + s["doc"][1:]) and (not s["unit"] or f"[{s['unit']}]" in doc), s["name"]
        assert ("(n,)" if s["width"] == 1 else f"(n, {s['width']})") in doc, s["name"]


def test_a_run_log_keeps_the_keys_arrays_and_summary_and_pickles():
    log = core._simulate(MOVE.replace(duration=0.1), core.TdeLqr())
    assert set(log.to_dict()) == {"arrays", "summary"}
    assert log["arrays"] is log.arrays and log["summary"] == log.summary and log.to_dict()["arrays"] is log.arrays
    assert isinstance(log.summary, core.SimulationSummary) and log.summary.samples == 51
    with pytest.raises(KeyError):
        log["q"]
    back = pickle.loads(pickle.dumps(log))
    assert back.summary == log.summary and set(back.arrays) == set(log.arrays)
    for name, a in log.arrays.items():
        np.testing.assert_array_equal(back.arrays[name], a)
    assert "RunLog(signals=['t', 'q'," in repr(log)


def test_a_run_log_is_built_from_signals_of_the_table_and_a_summary_only():
    log = core._simulate(MOVE.replace(duration=0.1), core.TdeLqr())
    again = core.RunLog(**log.to_dict())
    assert again.q is log.q and again.summary == log.summary
    with pytest.raises(ValueError, match=r"arrays\['speed'\] is not a signal of log_signals\(\)"):
        core.RunLog(arrays={"speed": np.zeros(3)}, summary=log.summary)
    with pytest.raises(TypeError, match=r"arrays\['q'\] must be a numpy.ndarray, got list"):
        core.RunLog(arrays={"q": [1.0]}, summary=log.summary)
    with pytest.raises(TypeError, match="SimulationSummary"):  # pybind11's own: the signature names the type
        core.RunLog(arrays={}, summary=log.summary.to_dict())


def test_a_disturbance_of_every_kind_pickles_equal_and_equality_sees_every_vector():
    D = core.Disturbance
    kinds = {"none": D.none(), "harmonic": D.harmonic([1.0] * 6, [2.0] * 6, [0.5] * 6),
             "white_noise": D.white_noise([0.5] * 6, 3), "table": D.table([0.0, 1.0], np.ones((2, 6)))}
    for kind, d in kinds.items():
        back = pickle.loads(pickle.dumps(d))
        assert back == d and back.kind == d.kind == kind
        for name in ("amplitude", "omega", "phase", "stddev"):
            np.testing.assert_array_equal(getattr(back, name), getattr(d, name))
    base = [1.0] * 6
    for changed in range(3):  # amplitude, omega, phase in turn
        args = [base, base, base]
        args[changed] = [1.0] * 5 + [2.0]
        assert D.harmonic(*args) != D.harmonic(base, base, base), changed
    assert D.white_noise([0.5] * 6, 3) != D.white_noise([0.5] * 5 + [0.6], 3)


def test_a_disturbance_tables_refusal_by_its_own_checks_names_the_path_value_and_rule():
    with pytest.raises(core.ConfigError) as info:
        core.SimulationConfig.from_dict({"disturbance": {"kind": "white_noise", "stddev": [1, 1, 1, 1, 1, -1]}})
    e = info.value
    assert str(e) == "disturbance.stddev[5]: must be >= 0 and finite (got -1)"
    assert (e.field, e.value, e.rule) == ("disturbance.stddev[5]", -1.0, ">= 0 and finite")
    with pytest.raises(core.ConfigError) as info:
        core.SimulationConfig.from_dict({"disturbance": {"kind": "table", "times": [0.0, 0.0], "values": [[0] * 6] * 2}})
    assert (info.value.field, info.value.value) == ("disturbance.times[1]", 0.0)
