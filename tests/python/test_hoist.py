"""The crane with a hoist (antisway.hoist) against an independent sympy derivation
(symbolic_hoist.py), the fixed-length plant at l1d = 0, and the Pinocchio multibody engine.

Tolerance: for every compared array a (C++) and b (reference),
    max|a - b| <= RTOL * max(1, max|b|),   RTOL = 1e-10.

States: N_STATES seeded random states, trolley positions in (-5, 5) m, angles in (-1.2, 1.2)
rad, rope lengths in (0.2, 5) m, rates in (-3, 3); every second state with randomised crane
and hoist parameters. The energy balance with the hoist's work is a C++ test
(tests/cpp/test_hoist_dynamics.cpp, EnergyBalanceWithTheHoistsWork).
"""

from __future__ import annotations

import numpy as np
import pinocchio as pin
import pytest

import antisway
import symbolic_hoist as sh
from antisway import hoist

RTOL = 1e-10
N_STATES = 120
SEED = 20261224


def rel_err(a, b) -> float:
    a = np.asarray(a, dtype=float)
    b = np.asarray(b, dtype=float)
    assert a.shape == b.shape, (a.shape, b.shape)
    return float(np.max(np.abs(a - b)) / max(1.0, float(np.max(np.abs(b)))))


def random_params(rng):
    u = rng.uniform
    crane = antisway.CraneParams().replace(
        M1=u(5.0, 60.0), M2=u(10.0, 90.0), m1=u(0.5, 20.0), m2=u(0.5, 20.0), l2=u(0.1, 1.5), g=u(9.7, 9.9),
        f_rx=u(0.0, 10.0), eps_x=u(0.002, 0.1), k_rx=u(0.0, 2.0), f_ry=u(0.0, 10.0), eps_y=u(0.002, 0.1),
        k_ry=u(0.0, 2.0), d_x=u(0.0, 5.0), d_y=u(0.0, 5.0),
        d_1=u(0.0, 0.5), d_2=u(0.0, 0.5), d_3=u(0.0, 0.5), d_4=u(0.0, 0.5))
    drum = hoist.HoistParams(drum_inertia=u(0.0, 50.0), f_rh=u(0.0, 10.0), eps_h=u(0.002, 0.1), d_h=u(0.0, 20.0))
    return crane, drum


@pytest.fixture(scope="module")
def states():
    rng = np.random.default_rng(SEED)
    out = []
    for k in range(N_STATES):
        p, h = (antisway.CraneParams(), hoist.HoistParams()) if k % 2 == 0 else random_params(rng)
        q = np.concatenate([rng.uniform(-5.0, 5.0, 2), rng.uniform(-1.2, 1.2, 4), rng.uniform(0.2, 5.0, 1)])
        qd = rng.uniform(-3.0, 3.0, 7)
        if k % 8 == 1:  # rope speeds inside the tanh band of the hoist friction
            qd[6] = rng.uniform(-0.05, 0.05)
        out.append((p, h, q, qd))
    return out


# ---------------------------------------------------------------------------------------------
# The sympy derivation, and its reduction to the fixed-length plant
# ---------------------------------------------------------------------------------------------
def test_mass_matrix_coriolis_gravity_energy_match_sympy(states):
    worst = {"M": 0.0, "c": 0.0, "G": 0.0, "E": 0.0, "U_f": 0.0}
    for p, h, q, qd in states:
        worst["M"] = max(worst["M"], rel_err(hoist.mass_matrix(p, q, h), sh.mass_matrix(p, q, h)))
        worst["c"] = max(worst["c"], rel_err(hoist.coriolis(p, q, qd), sh.coriolis(p, q, qd, h)))
        worst["G"] = max(worst["G"], rel_err(hoist.gravity(p, q), sh.gravity(p, q, h)))
        worst["E"] = max(worst["E"], rel_err([hoist.total_energy(p, q, qd, h)], [sh.total_energy(p, q, qd, h)]))
        worst["U_f"] = max(worst["U_f"], rel_err(hoist.resistance(p, qd, h), sh.resistance(p, h, qd)))
    print("C++ against sympy, worst relative errors:", worst)
    assert max(worst.values()) <= RTOL, worst


def test_forward_dynamics_satisfies_the_sympy_equations(states):
    rng = np.random.default_rng(SEED + 1)
    for p, h, q, qd in states:
        F = rng.uniform(-100.0, 100.0, 3)
        D = rng.uniform(-5.0, 5.0, 7)
        qdd = hoist.forward_dynamics(p, q, qd, F, D, h)
        M = sh.mass_matrix(p, q, h)
        rhs = np.array([F[0], F[1], 0, 0, 0, 0, F[2]]) - sh.coriolis(p, q, qd, h) - sh.gravity(p, q, h) - D \
            - sh.resistance(p, h, qd)
        scale = max(1.0, np.max(np.abs(rhs)), np.max(np.abs(M)) * np.max(np.abs(qdd)))
        assert np.max(np.abs(M @ qdd - rhs)) <= RTOL * scale


def test_sympy_reduces_to_the_fixed_length_plant_at_zero_rope_speed(states):
    """The sympy 7-DOF terms with l1d = 0, rows and columns 1-6, against the C++ 6-DOF plant."""
    worst = 0.0
    for p, h, q, qd in states:
        qd0 = qd.copy()
        qd0[6] = 0.0
        p6 = p.replace(l1=float(q[6]))
        q6, qd6 = q[:6], qd0[:6]
        worst = max(worst, rel_err(sh.mass_matrix(p, q, h)[:6, :6], antisway.mass_matrix(p6, q6)),
                    rel_err(sh.coriolis(p, q, qd0, h)[:6], antisway.coriolis(p6, q6, qd6)),
                    rel_err(sh.gravity(p, q, h)[:6], antisway.gravity(p6, q6)),
                    rel_err([sh.total_energy(p, q, qd0, h)], [antisway.total_energy(p6, q6, qd6)]),
                    rel_err(hoist.resistance(p, qd0, h)[:6], antisway.resistance(p6, qd6)))
    assert worst <= RTOL, worst


def test_rope_speed_terms_are_the_coriolis_terms_of_docs():
    """What l1d adds to c: 2 l1d times the hook's angular momentum rates (docs/hoisting.md)."""
    import sympy as sp

    x, y, th1, th2, th3, th4, l1 = sh.q
    _, _, th1d, th2d, _, _, l1d = sh.qd
    added = sh.rope_speed_terms()
    mA = sh.m1 + sh.m2
    expected_th1 = 2 * mA * l1 * l1d * th1d * sp.cos(th2) ** 2
    expected_th2 = 2 * mA * l1 * l1d * th2d
    assert sp.simplify(added[2] - expected_th1) == 0
    assert sp.simplify(added[3] - expected_th2) == 0
    assert added[6] == 0  # the rope row has no l1d term: rope speed alone does no Coriolis work


# ---------------------------------------------------------------------------------------------
# Pinocchio: an independent multibody engine
# ---------------------------------------------------------------------------------------------
# The engine's model is a kinematic tree with revolute and prismatic joints; the crane's angles
# are absolute (th3, th4 are measured in the world, not from the hook's rope), so the tree has
# 12 joints and the crane's coordinates map into them linearly, qp = P q:
#   0 trolley_x PX, body M1      1 bridge_y PY, body M2      2 drum PX, body drum_inertia
#   (three branches from the world, horizontal: their masses do no gravity work), then one chain:
#   3 PX x, 4 PY y, 5 revolute about -y th1, 6 RX th2, 7 prismatic along -z l1, body m1 (the hook),
#   8 RX -th2, 9 RY th1 (undo the hook's rotation), 10 revolute about -y th3, 11 RX th4, body m2
#   at -l2 along z (the payload).
# With L(q, qd) = Lp(P q, P qd) and P constant: M = P^T Mp P, c + G = P^T nle_p, G = P^T g_p.
P_ROWS = [(0, 1), (1, 1), (6, 1), (0, 1), (1, 1), (2, 1), (3, 1), (6, 1), (3, -1), (2, 1), (4, 1), (5, 1)]
P = np.zeros((12, 7))
for row, (col, sign) in enumerate(P_ROWS):
    P[row, col] = sign


def engine_model(p, h):
    model = pin.Model()
    model.gravity.linear = np.array([0.0, 0.0, -p.g])
    eye = pin.SE3.Identity()

    def joint(parent, jm, name, mass=0.0, lever=(0.0, 0.0, 0.0)):
        j = model.addJoint(parent, jm, eye, name)
        model.appendBodyToJoint(j, pin.Inertia(mass, np.array(lever, dtype=float), np.zeros((3, 3))), eye)
        return j

    joint(0, pin.JointModelPX(), "trolley_x", p.M1)
    joint(0, pin.JointModelPY(), "bridge_y", p.M2)
    joint(0, pin.JointModelPX(), "drum", h.drum_inertia)
    j = joint(0, pin.JointModelPX(), "x")
    j = joint(j, pin.JointModelPY(), "y")
    j = joint(j, pin.JointModelRevoluteUnaligned(np.array([0.0, -1.0, 0.0])), "th1")
    j = joint(j, pin.JointModelRX(), "th2")
    j = joint(j, pin.JointModelPrismaticUnaligned(np.array([0.0, 0.0, -1.0])), "l1", p.m1)
    j = joint(j, pin.JointModelRX(), "undo_th2")
    j = joint(j, pin.JointModelRY(), "undo_th1")
    j = joint(j, pin.JointModelRevoluteUnaligned(np.array([0.0, -1.0, 0.0])), "th3")
    joint(j, pin.JointModelRX(), "th4", p.m2, (0.0, 0.0, -p.l2))
    return model


def engine_terms(p, h, q, qd):
    model = engine_model(p, h)
    data = model.createData()
    qp, vp = P @ q, P @ qd
    Mp = pin.crba(model, data, qp)
    Mp = np.triu(Mp) + np.triu(Mp, 1).T  # crba fills the upper triangle
    nle = pin.nonLinearEffects(model, data, qp, vp)
    gp = pin.computeGeneralizedGravity(model, data, qp)
    return P.T @ Mp @ P, P.T @ nle, P.T @ gp


def test_the_engine_model_places_the_bodies_as_the_crane_does():
    p, h = antisway.CraneParams().replace(l2=0.37), hoist.HoistParams()
    q = np.array([0.4, -0.3, 0.5, -0.4, 0.9, 0.2, 1.7])
    model = engine_model(p, h)
    data = model.createData()
    pin.forwardKinematics(model, data, P @ q)
    th1, th2, th3, th4, l1 = q[2], q[3], q[4], q[5], q[6]
    hook = np.array([q[0], q[1], 0.0]) + l1 * np.array(
        [np.sin(th1) * np.cos(th2), np.sin(th2), -np.cos(th1) * np.cos(th2)])
    payload = hook + p.l2 * np.array([np.sin(th3) * np.cos(th4), np.sin(th4), -np.cos(th3) * np.cos(th4)])
    np.testing.assert_allclose(data.oMi[model.getJointId("l1")].translation, hook, rtol=0, atol=1e-14)
    th4_frame = data.oMi[model.getJointId("th4")]
    np.testing.assert_allclose(th4_frame.act(np.array([0.0, 0.0, -p.l2])), payload, rtol=0, atol=1e-14)


def test_mass_matrix_bias_and_forward_dynamics_match_pinocchio(states):
    rng = np.random.default_rng(SEED + 2)
    worst = {"M": 0.0, "bias": 0.0, "G": 0.0, "qdd": 0.0}
    for p, h, q, qd in states:
        M, bias, G = engine_terms(p, h, q, qd)
        worst["M"] = max(worst["M"], rel_err(hoist.mass_matrix(p, q, h), M))
        worst["bias"] = max(worst["bias"], rel_err(hoist.coriolis(p, q, qd) + hoist.gravity(p, q), bias))
        worst["G"] = max(worst["G"], rel_err(hoist.gravity(p, q), G))
        F, D = rng.uniform(-100.0, 100.0, 3), rng.uniform(-5.0, 5.0, 7)
        tau = np.array([F[0], F[1], 0, 0, 0, 0, F[2]]) - D - sh.resistance(p, h, qd)
        qdd_engine = np.linalg.solve(M, tau - bias)
        worst["qdd"] = max(worst["qdd"], rel_err(hoist.forward_dynamics(p, q, qd, F, D, h), qdd_engine))
    print("C++ against Pinocchio", pin.__version__, "worst relative errors:", worst)
    assert max(worst.values()) <= RTOL, worst


# ---------------------------------------------------------------------------------------------
# The Python API
# ---------------------------------------------------------------------------------------------
def test_defaults_and_held_load():
    p = antisway.CraneParams()
    q = np.array([0, 0, 0, 0, 0, 0, 1.3])
    qdd = hoist.forward_dynamics(p, q, np.zeros(7), [0.0, 0.0, -(p.m1 + p.m2) * p.g])
    np.testing.assert_allclose(qdd, 0.0, atol=1e-12)
    M = hoist.mass_matrix(p, q)
    assert M[6, 6] == p.m1 + p.m2 + hoist.HoistParams().drum_inertia
    assert hoist.mass_matrix(p, q, hoist.HoistParams(drum_inertia=0.0))[6, 6] == p.m1 + p.m2
    assert hoist.gravity(p, q)[6] == pytest.approx(-(p.m1 + p.m2) * p.g)


@pytest.mark.parametrize("call, message", [
    (lambda p: hoist.mass_matrix(p, np.zeros(6)), "hoist_mass_matrix: q must have shape (7,), got (6,)"),
    (lambda p: hoist.coriolis(p, np.ones(7), np.zeros(6)), "hoist_coriolis: qd must have shape (7,), got (6,)"),
    (lambda p: hoist.gravity(p, [1, 2, 3, 4, 5, 6, np.nan]), "hoist_gravity: q must be finite"),
    (lambda p: hoist.forward_dynamics(p, np.ones(7), np.zeros(7), [1.0, 2.0]),
     "hoist_forward_dynamics: force must have shape (3,), got (2,)"),
    (lambda p: hoist.forward_dynamics(p, np.ones(7), np.zeros(7), np.zeros(3), np.zeros(6)),
     "hoist_forward_dynamics: disturbance must have shape (7,), got (6,)"),
    (lambda p: hoist.forward_dynamics(p, np.zeros(7), np.zeros(7), np.zeros(3)),
     "hoist_forward_dynamics: singular mass matrix"),
    (lambda p: hoist.total_energy(p, np.ones(7), np.zeros(7), hoist=p), "hoist_total_energy: hoist must be a HoistParams"),
    (lambda p: hoist.mass_matrix(None, np.ones(7)), "hoist_mass_matrix: params must be a CraneParams, got None"),
])
def test_bad_arguments_are_named(call, message):
    with pytest.raises(ValueError) as err:
        call(antisway.CraneParams())
    assert message in str(err.value)


def test_hoist_params_are_checked():
    with pytest.raises(antisway.ConfigError, match=r"HoistParams.min_rope_length must be < max_rope_length \(2 m\)"):
        hoist.HoistParams(min_rope_length=2.5)
    with pytest.raises(antisway.ConfigError, match="HoistParams.drum_inertia"):
        hoist.HoistParams(drum_inertia=-1.0)
    h = hoist.HoistParams(min_rope_length=1.0, max_rope_length=50.0)
    assert hoist.HoistParams.from_dict(h.to_dict()) == h


def test_drive_presets_and_a_step():
    assert hoist.drive_preset_names() == ["ideal", "industrial", "industrial_speed"]
    assert hoist.drive_preset("ideal") == hoist.HoistDriveConfig()
    lab = hoist.drive_preset("industrial")
    p = antisway.CraneParams()
    assert lab.brake_force == pytest.approx(1.6 * (p.m1 + p.m2) * p.g)
    assert hoist.crane_drive_preset("industrial", p) == lab
    big = p.replace(m1=500.0, m2=1500.0)
    assert hoist.crane_drive_preset("industrial", big).brake_force == pytest.approx(200 * lab.brake_force)
    with pytest.raises(antisway.ConfigError, match="'ideal', 'industrial', 'industrial_speed'"):
        hoist.drive_preset("strong")
    drive = hoist.HoistDrive(lab, 0.002, 4)
    drive.reset(1.0, True)
    assert drive.brake_state == hoist.BrakeState.HOLDING
    drive.command(-50.0, 0.0)
    assert drive.step(1.0, 0.0) == pytest.approx(0.0)  # held: the brake at its anchor, the motor off
    with pytest.raises(antisway.ConfigError, match="HoistDriveConfig.lag"):
        hoist.HoistDriveConfig(lag=5.0)
    with pytest.raises(ValueError, match="HoistDrive: substeps must be an integer"):
        hoist.HoistDrive(lab, 0.002, 0)


def _lab_reference():
    h = hoist.HoistParams(min_rope_length=0.3, max_rope_length=1.6)
    ref = hoist.HoistReference(h, hoist.HoistLimits(max_hoist_velocity=0.08, max_hoist_acceleration=0.1))
    ref.reset(0.6, 0.0)
    return ref


def test_hoist_reference_lowers_within_the_limits_and_replans_continuously():
    ref = _lab_reference()
    assert ref.set_goal(1.4, 0.0) == hoist.HoistReferenceResult.OK
    assert ref.move_end == pytest.approx(1.875 * 0.8 / 0.08)  # the speed limit sets the duration
    first = hoist.profile(ref, np.arange(0.0, 5.0, 1e-3))
    before = ref.sample(5.0)
    assert ref.set_goal(0.9, 5.0) in (hoist.HoistReferenceResult.OK, hoist.HoistReferenceResult.LIMITED)
    after = ref.sample(5.0)
    assert (after.length, after.rate, after.acc) == pytest.approx((before.length, before.rate, before.acc), abs=1e-12)
    rest = hoist.profile(ref, np.arange(5.0, 40.0, 1e-3))
    path = np.vstack([first, rest])
    assert np.max(np.abs(path[:, 1])) <= 0.08 * (1 + 1e-9)
    assert np.max(np.abs(path[:, 2])) <= 0.1 * (1 + 1e-9)
    assert np.max(np.abs(np.diff(path[:, 2]))) < 1e-3  # no step in the acceleration
    assert rest[-1] == pytest.approx([0.9, 0.0, 0.0], abs=1e-12)
    assert ref.mode == "hold"


def test_hoist_reference_refuses_goals_outside_the_rope_range_and_jogs_to_the_limit():
    ref = _lab_reference()
    assert ref.set_goal(1.7, 0.0) == hoist.HoistReferenceResult.OUT_OF_RANGE
    assert ref.set_goal(0.2, 0.0) == hoist.HoistReferenceResult.OUT_OF_RANGE
    assert ref.mode == "hold"
    with pytest.raises(ValueError, match=r"HoistReference.reset: length must be .*\[min_rope_length"):
        ref.reset(5.0, 0.0)
    assert ref.set_velocity(0.05, 0.0) == hoist.HoistReferenceResult.OK
    path = hoist.profile(ref, np.arange(0.0, 40.0, 1e-2))
    assert path[:, 0].max() <= 1.6 + 1e-12
    assert path[-1] == pytest.approx([1.6, 0.0, 0.0], abs=1e-12)
    with pytest.raises(antisway.ConfigError, match="HoistLimits.max_hoist_velocity"):
        hoist.HoistLimits(max_hoist_velocity=-1.0)
    unlimited = hoist.HoistReference(hoist.HoistParams())
    assert unlimited.set_velocity(0.1, 0.0) == hoist.HoistReferenceResult.NO_LIMITS


def test_hoist_reference_refuses_a_reversal_that_would_pass_the_rope_limit():
    results = []
    for tc in np.arange(10.0, 12.45, 0.1):
        ref = _lab_reference()
        ref.set_velocity(0.08, 0.0)
        results.append(ref.set_velocity(-0.08, float(tc)))
        path = hoist.profile(ref, np.arange(float(tc), tc + 30.0, 1e-2))
        assert path[:, 0].max() <= 1.6 + 1e-12
    assert hoist.HoistReferenceResult.LEAVES_RANGE in results  # late: refused, the jog brakes at 1.6 m
    assert results[0] == hoist.HoistReferenceResult.OK  # early enough: reversed
