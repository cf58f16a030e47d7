"""Issue 30 (hardening, second round), the core half: each case of the attack on the bindings,
the reference generator and the controllers, the behaviour now (docs/reliability.md, section 9).

The FMU cases (rows 5 and 6 through the FMUs) are in test_fmu.py, the C ABI's in
tests/cpp/test_c_api.cpp, the property-based test of every bound class in test_core_fuzz.py.
Cases that crashed the interpreter run in a subprocess, so that a crash is a failed test.
"""

import subprocess
import sys
import textwrap

import numpy as np
import pytest

from antisway import _core as core


def _run_python(source: str) -> subprocess.CompletedProcess:
    return subprocess.run([sys.executable, "-c", textwrap.dedent(source)], capture_output=True, text=True,
                          timeout=300)


def bound_classes() -> list:
    """Every class of antisway._core that pybind11 binds (not the enums, not ConfigError)."""
    meta = type(core.CraneParams)
    return sorted((v for v in vars(core).values() if isinstance(v, type) and type(v) is meta),
                  key=lambda c: c.__name__)


# -- row 1: Disturbance.sample on large inputs ---------------------------------------------------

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


# -- row 2: Cls.__new__(Cls) without __init__ ------------------------------------------------------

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


# -- row 5: goals, starts and velocities at run time ------------------------------------------------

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


@pytest.mark.parametrize("make", [core.TdeLqr, core.AsmcTde, core.SmcSac, core.ShapedPd, core.ShapedAsmcTde])
@pytest.mark.parametrize("wild", [{"pos": [1e300, 0.0]}, {"pos": [0.0, 5000.0]}, {"vel": [0.0, 1e200]},
                                  {"acc": [3e294, 0.0]}])
def test_a_wild_reference_sample_is_a_fault_not_a_wild_force(make, wild):
    c = make()
    assert c.update(np.zeros(6), np.zeros(6), core.ReferenceSample(), 0.0).status == core.ControlStatus.OK
    out = c.update(np.zeros(6), np.zeros(6), core.ReferenceSample(**wild), 0.002)
    assert out.status == core.ControlStatus.HOLDING_FORCE
    assert out.fault == core.MeasurementFault.OUT_OF_RANGE
    assert np.all(np.abs(out.force) < 1e3)


def test_the_reported_sequence_gives_a_bounded_force():
    ref = core.OnlineReference()
    ref.reset([0.0, 0.0], 0.0)
    ref.set_goal([1e300, 0.0], 0.0, [30.0, 30.0])
    c = core.TdeLqr()
    for k in range(10):
        out = c.update(np.zeros(6), np.zeros(6), ref.sample(k * 0.002), k * 0.002)
        assert out.status == core.ControlStatus.OK and np.all(np.abs(out.force) < 1e3)


# -- row 11 and deliverable 3: numbers are numbers ----------------------------------------------------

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


def test_a_subclass_period_that_is_not_a_real_number_is_refused():
    class BoolPeriod(core.Controller):
        period = True

        def update(self, q, qd, reference, t):
            return [0.0, 0.0]

    with pytest.raises(core.ConfigError, match="period"):  # the C++ side reads it as not a number
        core._simulate(core.SimulationConfig(duration=0.1), BoolPeriod())
