"""The C++ dynamics against an independent sympy derivation (symbolic_model.py), and the paper.

Tolerance: for every compared array a (C++) and b (reference),
    max|a - b| <= RTOL * max(1, max|b|),   RTOL = 1e-10,
i.e. a relative error in the max-norm with an absolute floor of RTOL for values below 1.

States: N_STATES seeded random states, angles uniform in (-1.2, 1.2) rad, rates in (-3, 3);
every second state also has randomised physical parameters (CraneParams().replace(...)).
"""

from __future__ import annotations

import numpy as np
import pytest

import antisway
import symbolic_model as sm

RTOL = 1e-10
N_STATES = 240
SEED = 20240611


def rel_err(a, b) -> float:
    a = np.asarray(a, dtype=float)
    b = np.asarray(b, dtype=float)
    assert a.shape == b.shape, (a.shape, b.shape)
    return float(np.max(np.abs(a - b)) / max(1.0, float(np.max(np.abs(b)))))


def random_params(rng) -> antisway.CraneParams:
    u = rng.uniform
    return antisway.CraneParams().replace(
        M1=u(5.0, 60.0), M2=u(10.0, 90.0), m1=u(0.5, 20.0), m2=u(0.5, 20.0),
        l1=u(0.2, 3.0), l2=u(0.1, 1.5), g=u(9.7, 9.9),
        f_rx=u(0.0, 10.0), eps_x=u(0.002, 0.1), k_rx=u(0.0, 2.0),
        f_ry=u(0.0, 10.0), eps_y=u(0.002, 0.1), k_ry=u(0.0, 2.0),
        d_x=u(0.0, 5.0), d_y=u(0.0, 5.0),
        d_1=u(0.0, 0.5), d_2=u(0.0, 0.5), d_3=u(0.0, 0.5), d_4=u(0.0, 0.5))


@pytest.fixture(scope="module")
def states():
    rng = np.random.default_rng(SEED)
    default = antisway.CraneParams()
    out = []
    for k in range(N_STATES):
        p = default if k % 2 == 0 else random_params(rng)
        q = np.concatenate([rng.uniform(-5.0, 5.0, 2), rng.uniform(-1.2, 1.2, 4)])
        qd = rng.uniform(-3.0, 3.0, 6)
        if k % 8 == 1:  # trolley rates inside the tanh region of the friction law
            qd[:2] = rng.uniform(-0.05, 0.05, 2)
        out.append((p, q, qd))
    return out


@pytest.fixture(scope="module")
def errata():
    return sm.errata_report(verbose=False, use_simplify=False)


# --------------------------------------------------------------------------------------------
# C++ against the sympy derivation
# --------------------------------------------------------------------------------------------
def test_mass_matrix_matches_sympy(states):
    worst = max(rel_err(antisway.mass_matrix(p, q), sm.mass_matrix(p, q)) for p, q, _ in states)
    assert worst <= RTOL


def test_coriolis_matches_sympy(states):
    worst = max(rel_err(antisway.coriolis(p, q, qd), sm.coriolis(p, q, qd))
                for p, q, qd in states)
    assert worst <= RTOL


def test_gravity_matches_sympy(states):
    worst = max(rel_err(antisway.gravity(p, q), sm.gravity(p, q)) for p, q, _ in states)
    assert worst <= RTOL


def test_resistance_matches_reference(states):
    worst = max(rel_err(antisway.resistance(p, qd), sm.resistance(p, qd)) for p, _, qd in states)
    assert worst <= RTOL


def test_resistance_is_dissipative(states):
    for p, _, qd in states:
        assert float(np.dot(antisway.resistance(p, qd), qd)) >= 0.0


def test_forward_dynamics_residual(states):
    """M qdd + c + G + D + U_f == F with the sympy M, c, G and the reference U_f.

    Residual scaled by max(1, max|F - c - G - D - U_f|, max|M| max|qdd|).
    """
    rng = np.random.default_rng(SEED + 1)
    worst = 0.0
    for p, q, qd in states:
        force = rng.uniform(-50.0, 50.0, 2)
        dist = rng.uniform(-8.0, 8.0, 6)
        qdd = antisway.forward_dynamics(p, q, qd, force, dist)
        M = sm.mass_matrix(p, q)
        rhs = (np.array([force[0], force[1], 0, 0, 0, 0]) - sm.coriolis(p, q, qd)
               - sm.gravity(p, q) - dist - sm.resistance(p, qd))
        scale = max(1.0, np.max(np.abs(rhs)), np.max(np.abs(M)) * np.max(np.abs(qdd)))
        worst = max(worst, float(np.max(np.abs(M @ qdd - rhs)) / scale))
    assert worst <= RTOL


def test_forward_dynamics_without_disturbance(states):
    for p, q, qd in states[:20]:
        force = np.array([3.0, -2.0])
        a = antisway.forward_dynamics(p, q, qd, force, None)
        b = antisway.forward_dynamics(p, q, qd, force, np.zeros(6))
        np.testing.assert_array_equal(a, b)


def test_total_energy_matches_sympy(states):
    worst = 0.0
    for p, q, qd in states:
        e_ref = sm.total_energy(p, q, qd)
        worst = max(worst, abs(antisway.total_energy(p, q, qd) - e_ref) / max(1.0, abs(e_ref)))
        v_ref = sm.potential_energy(p, q)
        worst = max(worst, abs(antisway.potential_energy(p, q) - v_ref) / max(1.0, abs(v_ref)))
    assert worst <= RTOL


def test_minimum_potential_energy(states):
    for p, _, _ in states[:10]:
        e_min = -(p.m1 + p.m2) * p.g * p.l1 - p.m2 * p.g * p.l2
        assert antisway.minimum_potential_energy(p) == pytest.approx(e_min, rel=RTOL)
        assert sm.potential_energy(p, np.zeros(6)) == pytest.approx(e_min, rel=RTOL)


def test_mass_matrix_symmetric_positive_definite(states):
    for p, q, _ in states:
        M = antisway.mass_matrix(p, q)
        assert rel_err(M, M.T) <= 1e-15
        np.linalg.cholesky(M)  # raises LinAlgError if not positive definite
        assert np.min(np.linalg.eigvalsh(M)) > 0.0


def test_linearisation_at_rest():
    """M(0) and dG/dq(0) (central differences of the C++ gravity) vs the symbolic M0, K."""
    p = antisway.CraneParams()
    M0, K = sm.linearisation()
    sub = {sym: getattr(p, n) for sym, n in zip(sm.PARAMS, sm.PARAM_NAMES)}
    M0n = np.array(M0.subs(sub).tolist(), dtype=float)
    Kn = np.array(K.subs(sub).tolist(), dtype=float)
    assert rel_err(antisway.mass_matrix(p, np.zeros(6)), M0n) <= RTOL
    h = 1e-6
    K_fd = np.column_stack([(antisway.gravity(p, h * e) - antisway.gravity(p, -h * e)) / (2 * h)
                            for e in np.eye(6)])
    assert rel_err(K_fd, Kn) <= 1e-8
    w = sm.linearised_frequencies(sm.Params(**{n: getattr(p, n) for n in sm.PARAM_NAMES}))
    # clamped trolley: the double pendulum of each plane, closed form
    a, b = p.m1 * p.l1 * p.l2, (p.m1 + p.m2) * p.g * (p.l1 + p.l2)
    disc = np.sqrt(b * b - 4 * a * (p.m1 + p.m2) * p.g**2)
    closed = np.sqrt(np.array([(b - disc) / (2 * a), (b + disc) / (2 * a)]))
    np.testing.assert_allclose(w["clamped"], np.repeat(closed, 2), rtol=1e-12)


# --------------------------------------------------------------------------------------------
# The reference itself
# --------------------------------------------------------------------------------------------
def test_reference_consistency(states):
    """Christoffel C qd == c, Mdot - 2C skew, power balance qd.c == 1/2 qd.Mdot.qd."""
    for p, q, qd in states[:60]:
        c = sm.coriolis(p, q, qd)
        C = sm.christoffel_C(p, q, qd)
        Md = sm.mass_matrix_dot(p, q, qd)
        assert rel_err(C @ qd, c) <= RTOL
        N = Md - 2.0 * C
        assert rel_err(N, -N.T) <= RTOL
        assert abs(qd @ c - 0.5 * qd @ Md @ qd) <= RTOL * max(1.0, abs(qd @ c))


def test_jacobian_form_equals_euler_lagrange():
    assert sm.jacobian_form_agrees()


# --------------------------------------------------------------------------------------------
# The paper (section 2) and its errata
# --------------------------------------------------------------------------------------------
def test_paper_mass_matrix_exact(errata):
    assert errata["M"] == []  # every printed entry is identically the derived one


def test_paper_gravity_exact(errata):
    assert errata["G"] == []


def test_cpp_mass_matrix_equals_paper_entry_by_entry(states):
    for p, q, _ in states:
        a, b = antisway.mass_matrix(p, q), sm.paper_mass_matrix(p, q)
        assert np.all(np.abs(a - b) <= RTOL * np.maximum(1.0, np.abs(b)))
        assert rel_err(antisway.gravity(p, q), sm.paper_gravity(p, q)) <= RTOL


def test_paper_coriolis_errata_exact(errata):
    """Exactly rows 3 and 6 of the paper's C qd are wrong, because of C35 and C63."""
    assert sorted(errata["C_rows"]) == [r + 1 for r in sm.WRONG_C_ROWS]
    assert sorted((i, j) for i, j, _ in errata["C_entries_vs_christoffel"]) == sorted(
        (i + 1, j + 1) for i, j in sm.WRONG_C_ENTRIES)
    # Mdot - 2 C_paper is not skew exactly at the pairs of the wrong entries.
    assert sorted((i, j) for i, j, _ in errata["skew"]) == [(3, 5), (3, 6)]
    assert errata["corrected_ok"] and errata["christoffel_ok"]
    # the printed C11 = F_rx, C22 = F_ry add F_rx xd, F_ry yd on top of U_f
    assert [str(e) for e in errata["friction_rows"]] == ["F_rx*xd", "F_ry*yd"]


def test_paper_coriolis_errata_numeric(states):
    """At the random states the paper's C qd matches the C++ c except in rows 3 and 6."""
    wrong = np.zeros(6, dtype=bool)
    for p, q, qd in states:
        c_cpp = antisway.coriolis(p, q, qd)
        d = np.abs(sm.paper_C(p, q, qd) @ qd - c_cpp) / max(1.0, np.max(np.abs(c_cpp)))
        wrong |= d > 1e-6
        ok_rows = [i for i in range(6) if i not in sm.WRONG_C_ROWS]
        assert np.all(d[ok_rows] <= RTOL)
    assert sorted(np.flatnonzero(wrong)) == list(sm.WRONG_C_ROWS)
