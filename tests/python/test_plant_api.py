"""The plant API of antisway._core: argument checking, CraneParams validation, Plant."""

from __future__ import annotations

import copy
import math
import pickle

import numpy as np
import pytest

import antisway

P = antisway.CraneParams()
Q = np.array([0.1, -0.2, 0.05, -0.03, 0.1, 0.02])
QD = np.array([0.3, 0.1, -0.2, 0.1, 0.05, -0.1])

BAD_SHAPES = [np.zeros(5), np.zeros(7), np.zeros((2, 3)), np.zeros((6, 1)), 3.0, "abc", [1, 2, "x", 4, 5, 6]]
NON_FINITE = [math.nan, math.inf, -math.inf]


def _with(bad_index: int, value: float, n: int = 6) -> np.ndarray:
    v = np.zeros(n)
    v[bad_index] = value
    return v


CALLS = {
    "mass_matrix.q": lambda v: antisway.mass_matrix(P, v),
    "gravity.q": lambda v: antisway.gravity(P, v),
    "coriolis.q": lambda v: antisway.coriolis(P, v, QD),
    "coriolis.qd": lambda v: antisway.coriolis(P, Q, v),
    "resistance.qd": lambda v: antisway.resistance(P, v),
    "forward_dynamics.q": lambda v: antisway.forward_dynamics(P, v, QD, [0, 0]),
    "forward_dynamics.qd": lambda v: antisway.forward_dynamics(P, Q, v, [0, 0]),
    "forward_dynamics.disturbance": lambda v: antisway.forward_dynamics(P, Q, QD, [0, 0], v),
    "total_energy.q": lambda v: antisway.total_energy(P, v, QD),
    "total_energy.qd": lambda v: antisway.total_energy(P, Q, v),
    "potential_energy.q": lambda v: antisway.potential_energy(P, v),
    "Plant.q0": lambda v: antisway.Plant(P, v, np.zeros(6)),
    "Plant.qd0": lambda v: antisway.Plant(P, np.zeros(6), v),
    "Plant.step.disturbance": lambda v: antisway.Plant(P, np.zeros(6), np.zeros(6)).step([0, 0], v, 1e-3),
}


@pytest.mark.parametrize("call", sorted(CALLS))
@pytest.mark.parametrize("bad", range(len(BAD_SHAPES)))
def test_wrong_shape_raises_value_error_naming_the_argument(call, bad):
    arg = call.rsplit(".", 1)[1]
    with pytest.raises(ValueError, match=rf"\b{arg}\b"):
        CALLS[call](BAD_SHAPES[bad])


@pytest.mark.parametrize("call", sorted(CALLS))
@pytest.mark.parametrize("value", NON_FINITE)
def test_non_finite_raises_value_error_naming_the_argument(call, value):
    arg = call.rsplit(".", 1)[1]
    with pytest.raises(ValueError, match=rf"\b{arg}\b.*finite"):
        CALLS[call](_with(3, value))


FORCE_CALLS = {
    "forward_dynamics": lambda f: antisway.forward_dynamics(P, Q, QD, f),
    "Plant.step": lambda f: antisway.Plant(P, np.zeros(6), np.zeros(6)).step(f, None, 1e-3),
}


@pytest.mark.parametrize("call", sorted(FORCE_CALLS))
@pytest.mark.parametrize("bad", [np.zeros(3), np.zeros(1), np.zeros((2, 2)), [math.nan, 0.0], [0.0, math.inf]])
def test_bad_force_raises_value_error_naming_force(call, bad):
    with pytest.raises(ValueError, match=r"\bforce\b"):
        FORCE_CALLS[call](bad)


def test_plant_step_rejects_bad_dt():
    plant = antisway.Plant(P, np.zeros(6), np.zeros(6))
    for dt in (0.0, -1e-3, math.nan, math.inf):
        with pytest.raises(ValueError, match="dt"):
            plant.step([0, 0], None, dt)
    assert plant.t == 0.0


# -- CraneParams ------------------------------------------------------------------------------

POSITIVE = ("M1", "M2", "m1", "m2", "l1", "l2", "g", "eps_x", "eps_y")
NON_NEGATIVE = ("f_rx", "k_rx", "f_ry", "k_ry", "d_x", "d_y", "d_1", "d_2", "d_3", "d_4")


def test_field_names_cover_both_rules():
    assert sorted(antisway.CraneParams.field_names()) == sorted(POSITIVE + NON_NEGATIVE)


@pytest.mark.parametrize("field", POSITIVE)
@pytest.mark.parametrize("value", [0.0, -1.0, math.nan, math.inf])
def test_positive_fields_reject_invalid_values(field, value):
    with pytest.raises(ValueError, match=rf"CraneParams\.{field}\b"):
        antisway.CraneParams(**{field: value})
    with pytest.raises(ValueError, match=rf"CraneParams\.{field}\b"):
        P.replace(**{field: value})


@pytest.mark.parametrize("field", NON_NEGATIVE)
@pytest.mark.parametrize("value", [-1e-9, -3.0, math.nan, math.inf])
def test_non_negative_fields_reject_invalid_values(field, value):
    with pytest.raises(ValueError, match=rf"CraneParams\.{field}\b"):
        antisway.CraneParams(**{field: value})
    assert antisway.CraneParams(**{field: 0.0}).to_dict()[field] == 0.0


@pytest.mark.parametrize("value", ["heavy", None, [1.0], {"a": 1}])
def test_non_numbers_raise_value_error_naming_the_field(value):
    with pytest.raises(ValueError, match=r"CraneParams\.m2\b"):
        antisway.CraneParams(m2=value)


def test_unknown_keyword_is_a_config_error_naming_it():
    with pytest.raises(antisway.ConfigError, match="mass") as e:
        antisway.CraneParams(mass=3.0)
    assert e.value.owner == "CraneParams" and e.value.field == "mass"
    with pytest.raises(antisway.ConfigError, match="l3"):
        P.replace(l3=1.0)


def test_repr_is_readable_and_complete():
    r = repr(antisway.CraneParams(m2=6.5, l1=1.25))
    assert r.startswith("CraneParams(") and r.endswith(")")
    for name in antisway.CraneParams.field_names():
        assert f"{name}=" in r
    assert "m2=6.5" in r and "l1=1.25" in r
    assert "object at 0x" not in r


def test_replace_returns_a_new_object():
    q = P.replace(m2=6.0)
    assert q is not P
    assert q.m2 == 6.0 and P.m2 == 5.0
    assert q == antisway.CraneParams(m2=6.0)
    assert q != P
    assert P.replace() == P and P.replace() is not P


def test_params_are_immutable_and_picklable():
    with pytest.raises(AttributeError):
        P.m2 = 3.0  # type: ignore[misc]
    q = P.replace(d_1=0.3)
    assert pickle.loads(pickle.dumps(q)) == q
    assert q.to_dict()["d_1"] == 0.3


# -- Plant ------------------------------------------------------------------------------------

def test_plant_step_advances_time_and_state():
    plant = antisway.Plant(P, Q, np.zeros(6))
    assert plant.t == 0.0
    np.testing.assert_array_equal(plant.q, Q)
    plant.step([1.0, 0.0], None, 1e-3)
    assert plant.t == pytest.approx(1e-3)
    for _ in range(9):
        plant.step([1.0, 0.0], np.zeros(6), 1e-3)
    assert plant.t == pytest.approx(1e-2)
    assert not np.array_equal(plant.q, Q)
    assert plant.params == P
    assert math.isfinite(plant.energy())


def test_plant_step_matches_forward_dynamics_for_a_tiny_step():
    plant = antisway.Plant(P, Q, QD)
    dt = 1e-6
    plant.step([2.0, -1.0], None, dt)
    qdd = antisway.forward_dynamics(P, Q, QD, [2.0, -1.0])
    np.testing.assert_allclose((plant.qd - QD) / dt, qdd, rtol=1e-4, atol=1e-6)


def test_plant_refuses_the_singular_chart_and_caps_the_step():
    with pytest.raises(antisway.ConfigError, match=r"Plant\.q0\[2\].*pi/2"):
        antisway.Plant(antisway.CraneParams(), [0, 0, np.pi / 2, 0, 0, 0], np.zeros(6))
    p = antisway.Plant(antisway.CraneParams(), [0, 0, 0.1, 0, 0, 0], np.zeros(6))
    with pytest.raises(ValueError, match=r"Plant\.step: dt must be in \(0, 0\.01\]"):
        p.step([0, 0], None, 10.0)
    assert p.t == 0.0 and p.q[2] == 0.1
    p.step([0, 0], None, 0.01)


@pytest.mark.parametrize("bad", [["0"] * 6, "000000", np.zeros(6, dtype=complex), [1j, 0, 0, 0, 0, 0],
                                 np.array([None] * 6)])
def test_arrays_must_hold_real_numbers(bad):
    with pytest.raises(ValueError, match=r"forward_dynamics: q must be a sequence of 6 real numbers"):
        antisway.forward_dynamics(antisway.CraneParams(), bad, np.zeros(6), [0, 0])


def test_plant_pickles_and_copies_with_state_and_time():
    p = antisway.Plant(antisway.CraneParams(m2=6.0), [0, 0, 0.1, 0, 0.2, 0], np.zeros(6))
    for _ in range(10):
        p.step([1.0, 2.0], None, 0.001)
    for b in (pickle.loads(pickle.dumps(p)), copy.deepcopy(p), copy.copy(p)):
        assert np.array_equal(b.q, p.q) and np.array_equal(b.qd, p.qd) and b.t == p.t and b.params == p.params
        b.step([1.0, 2.0], None, 0.001)
    assert p.t == pytest.approx(0.01)
