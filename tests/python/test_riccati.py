"""The C++ Riccati solvers against scipy.linalg on the real design models of TDE-LQR.

The 6-state continuous swing model (``pendulum_axis_model``, CARE) and the 7-state discrete
design model (``tde_lqr_axis_model``: ZOH-sampled swing with the TDE inner loop's one-sample
lag, DARE), across the control periods 1-10 ms, both axes, Scenario 2's plant and several
weight sets: solutions and gains agree with scipy to 1e-9 relative, and the residuals of ours
are at rounding level. The zero-order hold is checked against ``scipy.linalg.expm``.
"""

from __future__ import annotations

import numpy as np
import pytest

scipy_linalg = pytest.importorskip("scipy.linalg")

import antisway
from antisway import _core
from antisway.analysis import moving_mass

PERIODS = (0.001, 0.002, 0.004, 0.006, 0.008, 0.010)
WEIGHTS = (
    ((400.0, 40.0, 200.0, 200.0, 20.0, 20.0), 1.0),   # the defaults
    ((400.0, 40.0, 200.0, 20.0, 20.0, 2.0), 1.0),
    ((1.0, 1.0, 1.0, 1.0, 1.0, 1.0), 0.01),
    ((4000.0, 400.0, 2000.0, 2000.0, 200.0, 200.0), 10.0),
)
PLANTS = (("nominal", antisway.CraneParams()), ("scenario2", antisway.scenario2().plant))
REL = 1e-9


def rel(a, b) -> float:
    return float(np.linalg.norm(np.asarray(a) - np.asarray(b)) / np.linalg.norm(np.asarray(b)))


def axis_params(p, axis):
    return p if axis == 0 else p.replace(d_1=p.d_2, d_3=p.d_4)


@pytest.mark.parametrize("plant_name,plant", PLANTS)
@pytest.mark.parametrize("q,r", WEIGHTS)
def test_care_agrees_with_scipy_on_the_6_state_model(plant_name, plant, q, r):
    for axis in (0, 1):
        A, B = _core.pendulum_axis_model(axis_params(plant, axis))
        B = np.asarray(B).reshape(6, 1)
        Q, R = np.diag(q), np.array([[r]])
        ours = _core.solve_care(A, B, Q, R)
        ref = scipy_linalg.solve_continuous_are(A, B, Q, R)
        assert rel(ours, ref) < REL, (plant_name, axis)
        assert _core.care_residual(A, B, Q, R, ours) < REL  # measured <= 3e-12
        K_ours, K_ref = np.linalg.solve(R, B.T @ ours), np.linalg.solve(R, B.T @ ref)
        assert rel(K_ours, K_ref) < REL


@pytest.mark.parametrize("T", PERIODS)
@pytest.mark.parametrize("plant_name,plant", PLANTS)
@pytest.mark.parametrize("q,r", WEIGHTS)
def test_dare_agrees_with_scipy_on_the_7_state_model(T, plant_name, plant, q, r):
    inertia = 0.7 * T / 0.002
    for axis in (0, 1):
        gamma = inertia / moving_mass(plant, axis)
        Phi, G = _core.tde_lqr_axis_model(axis_params(plant, axis), T, gamma)
        Q = np.zeros((7, 7))
        Q[:6, :6] = np.diag(q)
        R = np.array([[r]])
        ours = _core.solve_dare(Phi, G, Q, R)
        ref = scipy_linalg.solve_discrete_are(Phi, G, Q, R)
        assert rel(ours, ref) < REL, (T, plant_name, axis)
        assert _core.dare_residual(Phi, G, Q, R, ours) < REL
        K_ours = np.linalg.solve(R + G.T @ ours @ G, G.T @ ours @ Phi)
        K_ref = np.linalg.solve(R + G.T @ ref @ G, G.T @ ref @ Phi)
        assert rel(K_ours, K_ref) < REL


@pytest.mark.parametrize("T", PERIODS)
def test_the_controller_holds_the_scipy_gain(T):
    sc = antisway.scenario1().replace(T=T)
    ctrl = _core.TdeLqr(sc.controller_config("tde_lqr"))
    assert np.all(np.asarray(ctrl.riccati_residual) < 1e-9)
    cfg = ctrl.config
    for axis in (0, 1):
        p = axis_params(sc.nominal, axis)
        Phi, G = _core.tde_lqr_axis_model(p, T, float(ctrl.lag_gain[axis]))
        Q = np.zeros((7, 7))
        w = design_weights(np.asarray(cfg.Q), T)
        # the position and speed weights on the payload's: e_a + l1 th_hook + l2 th_payload, its rate
        pos, vel = np.array([1.0, 0, p.l1, p.l2, 0, 0]), np.array([0, 1.0, 0, 0, p.l1, p.l2])
        Q[:6, :6] = np.diag([0.0, 0.0, *w[2:]]) + w[0] * np.outer(pos, pos) + w[1] * np.outer(vel, vel)
        R = np.array([[float(cfg.R)]])
        X = scipy_linalg.solve_discrete_are(Phi, G, Q, R)
        K = np.linalg.solve(R + G.T @ X @ G, G.T @ X @ Phi)[0]
        assert rel(np.asarray(ctrl.gain)[axis], K) < REL
        assert float(ctrl.lag_gain[axis]) == pytest.approx(float(ctrl.inertia[axis]) / moving_mass(sc.nominal, axis),
                                                           rel=1e-15)
    assert np.asarray(ctrl.inertia) == pytest.approx(np.asarray(cfg.M_const) * T / 0.002 * stiffening(T) ** 0.5,
                                                         rel=1e-15)
    assert np.asarray(ctrl.design_weights) == pytest.approx(design_weights(np.asarray(cfg.Q), T), rel=1e-15)


def stiffening(T):
    """The design rule of TDE-LQR in T, written out here: 1 up to 2 ms, (T / 2 ms)^0.75 above."""
    return max(1.0, T / 0.002) ** 0.75


def design_weights(q, T):
    w = np.array(q, dtype=float)
    w[2:] *= stiffening(T)
    return w


@pytest.mark.parametrize("T", [0.0005, 0.001, 0.0015, 0.002, 0.003, 0.004, 0.006, 0.008, 0.01])
def test_the_period_scale_is_the_documented_rule(T):
    assert _core.tde_lqr_period_scale(T) == pytest.approx(stiffening(T), rel=1e-15)
    if T <= 0.002:
        assert _core.tde_lqr_period_scale(T) == 1.0  # exactly: the 1-2 ms designs are the weights as given


@pytest.mark.parametrize("T", PERIODS)
def test_zero_order_hold_agrees_with_expm(T):
    A, B = _core.pendulum_axis_model(antisway.CraneParams())
    B = np.asarray(B).reshape(6, 1)
    Ad, Bd = _core.zero_order_hold(A, B, T)
    M = np.zeros((7, 7))
    M[:6, :6], M[:6, 6:] = A * T, B * T
    E = scipy_linalg.expm(M)
    assert rel(Ad, E[:6, :6]) < 1e-13 and rel(Bd, E[:6, 6:]) < 1e-13


def test_bad_periods_and_failed_solves_are_config_errors():
    for T in (0.0005, 0.011):
        with pytest.raises(antisway.ConfigError) as e:
            antisway.simulate(antisway.scenario1().replace(T=T, duration=0.1), "tde_lqr")
        assert e.value.field == "T" and "[0.001, 0.01]" in e.value.rule
    with pytest.raises(antisway.ConfigError) as e:
        _core.TdeLqr(_core.TdeLqrConfig(Q=[1e300] * 6, R=1e-300))
    assert "Q, R" in str(e.value)
