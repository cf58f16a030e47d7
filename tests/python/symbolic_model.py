"""Independent sympy derivation of the 6-DOF double-pendulum crane (reference for the tests).

Derived from the Lagrangian alone, without looking at the C++ implementation:

* coordinates ``q = [x, y, th1, th2, th3, th4]``;
* trolley: kinetic energy ``1/2 M1 xd^2 + 1/2 M2 yd^2`` (``M1`` moves in x only, ``M2`` in y);
* hook, point mass ``m1`` at ``p1 = (x + l1 S1 C2, y + l1 S2, -l1 C1 C2)``;
* payload, point mass ``m2`` at ``p2 = p1 + (l2 S3 C4, l2 S4, -l2 C3 C4)``;
* gravity ``-g`` along z, potential energy zero at the trolley plane.

Then ``M = d^2 T / dqd^2``, ``c = d/dt(dT/dqd) - dT/dq - M qdd`` (the velocity-product terms),
``G = dV/dq``; the Christoffel-symbol matrix ``C_ij = sum_k Gamma_ijk qd_k`` with
``Gamma_ijk = 1/2 (dM_ij/dq_k + dM_ik/dq_j - dM_jk/dq_i)``; and the paper's printed M and C
(section 2 of the paper), transcribed entry by entry, for the errata.

Everything symbolic is derived once per process (``model()``, cached) and turned into plain
``math`` functions with ``sympy.lambdify``. Numeric entry points take a parameter object with
attributes ``M1 M2 m1 m2 l1 l2 g`` (e.g. ``antisway.CraneParams``, or ``Params`` below).

Run ``python symbolic_model.py`` for the errata report (exact symbolic comparison).
"""

from __future__ import annotations

import functools
from dataclasses import dataclass

import numpy as np
import sympy as sp

# --------------------------------------------------------------------------------------------
# Symbols
# --------------------------------------------------------------------------------------------
t = sp.Symbol("t", real=True)
PARAM_NAMES = ("M1", "M2", "m1", "m2", "l1", "l2", "g")
M1, M2, m1, m2, l1, l2, g = sp.symbols(" ".join(PARAM_NAMES), positive=True)
PARAMS = (M1, M2, m1, m2, l1, l2, g)

q = sp.Matrix(sp.symbols("x y th1 th2 th3 th4", real=True))
qd = sp.Matrix(sp.symbols("xd yd th1d th2d th3d th4d", real=True))
qdd = sp.Matrix(sp.symbols("xdd ydd th1dd th2dd th3dd th4dd", real=True))
x, y, th1, th2, th3, th4 = q
xd, yd, th1d, th2d, th3d, th4d = qd

S1, S2, S3, S4 = (sp.sin(a) for a in (th1, th2, th3, th4))
C1, C2, C3, C4 = (sp.cos(a) for a in (th1, th2, th3, th4))


@dataclass(frozen=True)
class Params:
    """Stand-in for antisway.CraneParams (only what the conservative model needs)."""

    M1: float = 15.0
    M2: float = 35.0
    m1: float = 5.0
    m2: float = 5.0
    l1: float = 1.0
    l2: float = 0.2
    g: float = 9.8


# --------------------------------------------------------------------------------------------
# Derivation
# --------------------------------------------------------------------------------------------
def _time_derivative(expr):
    """d/dt of an expression in (q, qd): chain rule with qdd as the symbols of the accelerations."""
    return sum(sp.diff(expr, q[k]) * qd[k] + sp.diff(expr, qd[k]) * qdd[k] for k in range(6))


def _jacobian_velocity(p):
    """Velocity of a point p(q): J(q) qd."""
    return p.jacobian(q) * qd


def positions():
    p1 = sp.Matrix([x + l1 * S1 * C2, y + l1 * S2, -l1 * C1 * C2])
    p2 = p1 + sp.Matrix([l2 * S3 * C4, l2 * S4, -l2 * C3 * C4])
    return p1, p2


@dataclass
class SymbolicModel:
    T: sp.Expr            # kinetic energy
    V: sp.Expr            # potential energy
    M: sp.Matrix          # inertia matrix (6x6)
    c: sp.Matrix          # Coriolis/centrifugal vector, from the Euler-Lagrange definition
    G: sp.Matrix          # gravity vector dV/dq
    C: sp.Matrix          # Christoffel-symbol matrix, C qd == c
    Gamma: list           # Gamma[i][j][k]
    paper_M: sp.Matrix    # the paper's printed M
    paper_C: sp.Matrix    # the paper's printed C (C11 = C22 = 0, see paper_C_matrix)
    paper_G: sp.Matrix    # the paper's printed G


def paper_M_matrix() -> sp.Matrix:
    """M(q) as printed in section 2 of the paper (symmetric entries given once there)."""
    mm = m1 + m2
    Mp = sp.zeros(6, 6)
    Mp[0, 0] = M1 + m1 + m2
    Mp[0, 1] = 0
    Mp[0, 2] = mm * l1 * C1 * C2
    Mp[0, 3] = -mm * l1 * S1 * S2
    Mp[0, 4] = m2 * l2 * C3 * C4
    Mp[0, 5] = -m2 * l2 * S3 * S4
    Mp[1, 1] = M2 + m1 + m2
    Mp[1, 2] = 0
    Mp[1, 3] = mm * l1 * C2
    Mp[1, 4] = 0
    Mp[1, 5] = m2 * l2 * C4
    Mp[2, 2] = mm * l1**2 * C2**2
    Mp[2, 3] = 0
    Mp[2, 4] = m2 * l1 * l2 * (C1 * C2 * C3 * C4 + S1 * C2 * S3 * C4)
    Mp[2, 5] = m2 * l1 * l2 * (S1 * C2 * C3 * S4 - C1 * C2 * S3 * S4)
    Mp[3, 3] = mm * l1**2
    Mp[3, 4] = m2 * l1 * l2 * (C1 * S2 * S3 * C4 - S1 * S2 * C3 * C4)
    Mp[3, 5] = m2 * l1 * l2 * (C2 * C4 + C1 * S2 * C3 * S4 + S1 * S2 * S3 * S4)
    Mp[4, 4] = m2 * l2**2 * C4**2
    Mp[4, 5] = 0
    Mp[5, 5] = m2 * l2**2
    for i in range(6):
        for j in range(i):
            Mp[i, j] = Mp[j, i]
    return Mp


def paper_C_matrix(include_friction: bool = False) -> sp.Matrix:
    """C(q, qd) as printed in section 2 of the paper.

    The paper prints C11 = F_rx and C22 = F_ry, i.e. the trolley friction, which U_f already
    contains. For the comparison with the Coriolis terms these are set to 0 (the default);
    ``include_friction=True`` returns them as the symbols F_rx, F_ry, as printed.
    S_{1-3} of the paper is sin(th1 - th3).
    """
    mm = m1 + m2
    L = m2 * l1 * l2
    Cp = sp.zeros(6, 6)
    if include_friction:
        Cp[0, 0] = sp.Symbol("F_rx")
        Cp[1, 1] = sp.Symbol("F_ry")
    # row 1
    Cp[0, 1] = 0
    Cp[0, 2] = -mm * l1 * (S1 * C2 * th1d + C1 * S2 * th2d)
    Cp[0, 3] = -mm * l1 * (C1 * S2 * th1d + S1 * C2 * th2d)
    Cp[0, 4] = -m2 * l2 * (S3 * C4 * th3d + C3 * S4 * th4d)
    Cp[0, 5] = -m2 * l2 * (C3 * S4 * th3d + S3 * C4 * th4d)
    # row 2
    Cp[1, 0] = 0
    Cp[1, 2] = 0
    Cp[1, 3] = -mm * l1 * S2 * th2d
    Cp[1, 4] = 0
    Cp[1, 5] = -m2 * l2 * S4 * th4d
    # row 3
    Cp[2, 0] = 0
    Cp[2, 1] = 0
    Cp[2, 2] = -mm * l1**2 * S2 * C2 * th2d
    Cp[2, 3] = -mm * l1**2 * S2 * C2 * th1d
    Cp[2, 4] = L * sp.sin(th1 - th3) * (C2 * C4 * th3d + S2 * S4 * th4d)
    Cp[2, 5] = -L * C2 * (C1 * C3 * S4 * th3d + S1 * S3 * S4 * th3d
                          + C1 * S3 * C4 * th4d - S1 * C3 * C4 * th4d)
    # row 4
    Cp[3, 0] = 0
    Cp[3, 1] = 0
    Cp[3, 2] = mm * l1**2 * S2 * C2 * th1d
    Cp[3, 3] = 0
    Cp[3, 4] = L * S2 * (C1 * C3 * C4 * th3d + S1 * S3 * C4 * th3d
                         - C1 * S3 * S4 * th4d + S1 * C3 * S4 * th4d)
    Cp[3, 5] = L * (C1 * S2 * C3 * C4 * th4d + S1 * S2 * S3 * C4 * th4d - C2 * S4 * th4d
                    - C1 * S2 * S3 * S4 * th3d + S1 * S2 * C3 * S4 * th3d)
    # row 5
    Cp[4, 0] = 0
    Cp[4, 1] = 0
    Cp[4, 2] = -L * C4 * (S1 * C2 * C3 * th1d - C1 * C2 * S3 * th1d
                          + C1 * S2 * C3 * th2d + S1 * S2 * S3 * th2d)
    Cp[4, 3] = -L * C4 * (C1 * S2 * C3 * th1d + S1 * S2 * S3 * th1d
                          - C1 * C2 * S3 * th2d + S1 * C2 * C3 * th2d)
    Cp[4, 4] = -m2 * l2**2 * S4 * C4 * th4d
    Cp[4, 5] = -m2 * l2**2 * S4 * C4 * th3d
    # row 6
    Cp[5, 0] = 0
    Cp[5, 1] = 0
    Cp[5, 2] = L * S4 * (C1 * C2 * C3 * th1d + S1 * C2 * S3 * th1d
                         + C1 * C2 * S3 * th2d - S1 * S2 * C3 * th2d)
    Cp[5, 3] = L * (C1 * C2 * C3 * S4 * th2d + S1 * C2 * S3 * S4 * th2d - S2 * C4 * th2d
                    + C1 * S2 * S3 * S4 * th1d - S1 * S2 * C3 * S4 * th1d)
    Cp[5, 4] = m2 * l2**2 * S4 * C4 * th3d
    Cp[5, 5] = 0
    return Cp


def paper_G_vector() -> sp.Matrix:
    mm = m1 + m2
    return sp.Matrix([0, 0, mm * g * l1 * S1 * C2, mm * g * l1 * C1 * S2,
                      m2 * g * l2 * S3 * C4, m2 * g * l2 * C3 * S4])


@functools.lru_cache(maxsize=None)
def model() -> SymbolicModel:
    """The symbolic model, derived once per process."""
    p1, p2 = positions()
    v1, v2 = _jacobian_velocity(p1), _jacobian_velocity(p2)
    T = (sp.Rational(1, 2) * M1 * xd**2 + sp.Rational(1, 2) * M2 * yd**2
         + sp.Rational(1, 2) * m1 * v1.dot(v1) + sp.Rational(1, 2) * m2 * v2.dot(v2))
    V = m1 * g * p1[2] + m2 * g * p2[2]

    M_raw = sp.hessian(T, list(qd))
    dT_dqd = [sp.diff(T, qd[i]) for i in range(6)]
    el = [_time_derivative(dT_dqd[i]) - sp.diff(T, q[i]) for i in range(6)]
    # d/dt(dT/dqd_i) is linear in qdd with coefficients exactly M_raw[i, k], so this cancels.
    c = sp.Matrix([sp.expand(el[i] - sum(M_raw[i, k] * qdd[k] for k in range(6)))
                   for i in range(6)])
    M = M_raw.applyfunc(lambda e: sp.factor(sp.trigsimp(sp.expand(e))))
    for i in range(6):  # c must be free of accelerations
        assert not c[i].free_symbols & set(qdd), f"c[{i}] depends on qdd"
    G = sp.Matrix([sp.diff(V, q[i]) for i in range(6)])

    dM = [M.diff(q[k]) for k in range(6)]
    Gamma = [[[sp.Rational(1, 2) * (dM[k][i, j] + dM[j][i, k] - dM[i][j, k]) for k in range(6)]
              for j in range(6)] for i in range(6)]
    C = sp.Matrix(6, 6, lambda i, j: sum(Gamma[i][j][k] * qd[k] for k in range(6)))
    return SymbolicModel(T=T, V=V, M=M, c=c, G=G, C=C, Gamma=Gamma,
                         paper_M=paper_M_matrix(), paper_C=paper_C_matrix(),
                         paper_G=paper_G_vector())


# --------------------------------------------------------------------------------------------
# Exact comparison: normal form modulo sin^2 + cos^2 = 1
# --------------------------------------------------------------------------------------------
_s = sp.symbols("s1:5", real=True)
_c = sp.symbols("c1:5", real=True)


def normal_form(expr) -> sp.Expr:
    """Canonical form of a trigonometric polynomial in th1..th4.

    Sines and cosines (after expand_trig, so sin(th1 - th3) is expanded) become polynomial
    variables s_i, c_i, and every s_i^2 is replaced by 1 - c_i^2. The result has degree <= 1 in
    each s_i, which is a unique representative modulo the ideal (s_i^2 + c_i^2 - 1): the four
    generators have pairwise coprime leading terms s_i^2, so they are a Groebner basis. Hence
    ``normal_form(a - b) == 0`` iff a == b identically.
    """
    e = sp.expand(sp.expand_trig(sp.sympify(expr)))
    angles = (th1, th2, th3, th4)
    e = e.subs({sp.sin(a): s for a, s in zip(angles, _s)}).subs(
        {sp.cos(a): cc for a, cc in zip(angles, _c)})
    e = sp.expand(e)
    gens = list(_s) + list(_c) + list(qd) + list(PARAMS)
    poly = sp.Poly(e, *gens)
    basis = [si**2 + ci**2 - 1 for si, ci in zip(_s, _c)]
    _, rem = sp.reduced(poly.as_expr(), basis, *gens, order="lex")
    return sp.expand(rem)


def back_to_trig(expr) -> sp.Expr:
    """A normal form, factored, with s_i, c_i written back as sin(th_i), cos(th_i)."""
    e = sp.factor(expr)
    e = e.subs({s: sp.sin(a) for s, a in zip(_s, (th1, th2, th3, th4))})
    return e.subs({cc: sp.cos(a) for cc, a in zip(_c, (th1, th2, th3, th4))})


def identically_equal(a, b) -> bool:
    return normal_form(sp.sympify(a) - sp.sympify(b)) == 0


# --------------------------------------------------------------------------------------------
# Numeric functions (lambdified once)
# --------------------------------------------------------------------------------------------
_ARGS_Q = list(PARAMS) + list(q)
_ARGS_QQD = list(PARAMS) + list(q) + list(qd)


@functools.lru_cache(maxsize=None)
def _numeric():
    m = model()
    return {
        "M": sp.lambdify(_ARGS_Q, m.M.tolist(), modules="math", cse=True),
        "c": sp.lambdify(_ARGS_QQD, list(m.c), modules="math", cse=True),
        "G": sp.lambdify(_ARGS_Q, list(m.G), modules="math", cse=True),
        "C": sp.lambdify(_ARGS_QQD, m.C.tolist(), modules="math", cse=True),
        "T": sp.lambdify(_ARGS_QQD, m.T, modules="math", cse=True),
        "V": sp.lambdify(_ARGS_Q, m.V, modules="math", cse=True),
        "paper_M": sp.lambdify(_ARGS_Q, m.paper_M.tolist(), modules="math", cse=True),
        "paper_C": sp.lambdify(_ARGS_QQD, m.paper_C.tolist(), modules="math", cse=True),
        "paper_G": sp.lambdify(_ARGS_Q, list(m.paper_G), modules="math", cse=True),
        "Mdot": sp.lambdify(_ARGS_QQD,
                            m.M.applyfunc(_time_derivative).tolist(), modules="math", cse=True),
    }


def _pvals(params):
    return [float(getattr(params, n)) for n in PARAM_NAMES]


def _vals(v):
    return [float(a) for a in np.asarray(v, dtype=float).reshape(6)]


def mass_matrix(params, qv) -> np.ndarray:
    return np.array(_numeric()["M"](*_pvals(params), *_vals(qv)), dtype=float)


def coriolis(params, qv, qdv) -> np.ndarray:
    """The true c(q, qd) (velocity-product terms of Euler-Lagrange)."""
    return np.array(_numeric()["c"](*_pvals(params), *_vals(qv), *_vals(qdv)), dtype=float)


def christoffel_C(params, qv, qdv) -> np.ndarray:
    return np.array(_numeric()["C"](*_pvals(params), *_vals(qv), *_vals(qdv)), dtype=float)


def gravity(params, qv) -> np.ndarray:
    return np.array(_numeric()["G"](*_pvals(params), *_vals(qv)), dtype=float)


def kinetic_energy(params, qv, qdv) -> float:
    return float(_numeric()["T"](*_pvals(params), *_vals(qv), *_vals(qdv)))


def potential_energy(params, qv) -> float:
    return float(_numeric()["V"](*_pvals(params), *_vals(qv)))


def total_energy(params, qv, qdv) -> float:
    return kinetic_energy(params, qv, qdv) + potential_energy(params, qv)


def mass_matrix_dot(params, qv, qdv) -> np.ndarray:
    return np.array(_numeric()["Mdot"](*_pvals(params), *_vals(qv), *_vals(qdv)), dtype=float)


def paper_mass_matrix(params, qv) -> np.ndarray:
    return np.array(_numeric()["paper_M"](*_pvals(params), *_vals(qv)), dtype=float)


def paper_C(params, qv, qdv) -> np.ndarray:
    """The paper's printed C(q, qd), with C11 = C22 = 0 (friction belongs to U_f)."""
    return np.array(_numeric()["paper_C"](*_pvals(params), *_vals(qv), *_vals(qdv)), dtype=float)


def paper_gravity(params, qv) -> np.ndarray:
    return np.array(_numeric()["paper_G"](*_pvals(params), *_vals(qv)), dtype=float)


def resistance(params, qdv) -> np.ndarray:
    """U_f of eq. 2 with the friction of eq. 1 (independent numpy implementation)."""
    v = np.asarray(qdv, dtype=float).reshape(6)
    p = params
    frx = p.f_rx * np.tanh(v[0] / p.eps_x) + p.k_rx * abs(v[0]) * v[0]
    fry = p.f_ry * np.tanh(v[1] / p.eps_y) + p.k_ry * abs(v[1]) * v[1]
    return np.array([frx + p.d_x * v[0], fry + p.d_y * v[1],
                     p.d_1 * v[2], p.d_2 * v[3], p.d_3 * v[4], p.d_4 * v[5]])


# --------------------------------------------------------------------------------------------
# Errata (exact)
# --------------------------------------------------------------------------------------------
# Rows of the paper's C qd that differ from the true c, and the entries responsible, with the
# corrected entries. Established by errata_report() below (exact normal-form comparison) and
# recorded here so that the tests fail if the derivation or the transcription changes.
#   row 3 (th1 equation): C35, printed  m2 l1 l2 S_{1-3} (C2 C4 th3d + S2 S4 th4d),
#                          correct      m2 l1 l2 C2 (S_{1-3} C4 th3d - C_{1-3} S4 th4d);
#   row 6 (th4 equation): C63, printed  ... + C1 C2 S3 th2d ...,
#                          correct      ... + C1 S2 S3 th2d ...  (C2 -> S2).
WRONG_C_ROWS = (2, 5)  # 0-based: rows 3 and 6 of the paper (th1 and th4 equations)
WRONG_C_ENTRIES = ((2, 4), (5, 2))  # 0-based: C35 and C63 of the paper


def corrected_paper_C() -> sp.Matrix:
    """The paper's C with C35 and C63 corrected; equals the Christoffel C, so C qd == c."""
    L = m2 * l1 * l2
    Cc = paper_C_matrix()
    Cc[2, 4] = L * C2 * (sp.sin(th1 - th3) * C4 * th3d - sp.cos(th1 - th3) * S4 * th4d)
    Cc[5, 2] = L * S4 * (C1 * C2 * C3 * th1d + S1 * C2 * S3 * th1d
                         + C1 * S2 * S3 * th2d - S1 * S2 * C3 * th2d)
    return Cc


def velocity_monomials(expr) -> set:
    """The pairs (j, k), j <= k (0-based), of qd_j qd_k products present in expr."""
    poly = sp.Poly(sp.expand(expr), *qd)
    pairs = set()
    for powers in poly.monoms():
        idx = [j for j, e in enumerate(powers) for _ in range(e)]
        assert len(idx) == 2, "not a quadratic form in qd"
        pairs.add(tuple(idx))
    return pairs


def errata_report(verbose: bool = True, use_simplify: bool = True) -> dict:
    """Exact comparison of the paper's M, C, G with the derivation. Returns the findings.

    Method: every difference (paper - derived) is reduced to the normal form of
    ``normal_form`` (exact, canonical); with ``use_simplify`` the C-row differences are also
    passed through ``sympy.simplify`` and both methods must agree on which rows vanish.
    """
    m = model()
    out = {"M": [], "G": [], "C_rows": {}, "C_entries_vs_christoffel": [], "skew": None,
           "C_row_candidates": {}}
    for i in range(6):
        for j in range(6):
            d = normal_form(m.paper_M[i, j] - m.M[i, j])
            if d != 0:
                out["M"].append((i + 1, j + 1, back_to_trig(d)))
    for i in range(6):
        d = normal_form(m.paper_G[i] - m.G[i])
        if d != 0:
            out["G"].append((i + 1, back_to_trig(d)))
    pc = m.paper_C * qd
    out["C_rows_simplify"] = {}
    for i in range(6):
        d = normal_form(pc[i] - m.c[i])
        if d != 0:
            out["C_rows"][i + 1] = back_to_trig(d)
        # Second, independent check of the same question with sympy.simplify.
        if use_simplify:
            out["C_rows_simplify"][i + 1] = sp.simplify(pc[i] - m.c[i])
            assert (out["C_rows_simplify"][i + 1] == 0) == (d == 0), f"row {i + 1}: disagree"
        if d != 0:
            # A wrong qd_j qd_k term of row i can only sit in C_ij (times qd_j) or C_ik.
            out["C_row_candidates"][i + 1] = sorted(
                {(i + 1, a + 1) for pair in velocity_monomials(d) for a in pair})
    # The printed C11 = F_rx, C22 = F_ry: the row adds F_rx xd (a power, not a force) on top of
    # the F_rx that U_f already contains.
    pf = paper_C_matrix(include_friction=True) * qd
    out["friction_rows"] = [back_to_trig(normal_form(pf[i] - pc[i])) for i in (0, 1)]
    for i in range(6):
        for j in range(6):
            d = normal_form(m.paper_C[i, j] - m.C[i, j])
            if d != 0:
                out["C_entries_vs_christoffel"].append((i + 1, j + 1, back_to_trig(d)))
    # Skew symmetry of Mdot - 2 C_paper: N + N^T == 0 ?
    Md = sp.Matrix(6, 6, lambda i, j: _time_derivative(m.M[i, j]))
    N = Md - 2 * m.paper_C
    skew_bad = []
    for i in range(6):
        for j in range(i, 6):
            d = normal_form(N[i, j] + N[j, i])
            if d != 0:
                skew_bad.append((i + 1, j + 1, back_to_trig(d)))
    out["skew"] = skew_bad
    # The corrections: corrected C qd == c, corrected C == Christoffel C, Mdot - 2 C skew.
    Cc = corrected_paper_C()
    out["corrected_ok"] = (
        all(normal_form((Cc * qd)[i] - m.c[i]) == 0 for i in range(6))
        and all(normal_form(Cc[i, j] - m.C[i, j]) == 0 for i in range(6) for j in range(6))
        and all(normal_form(Md[i, j] - 2 * Cc[i, j] + Md[j, i] - 2 * Cc[j, i]) == 0
                for i in range(6) for j in range(i, 6)))
    # Christoffel C reproduces c (sanity of the two derivations).
    out["christoffel_ok"] = all(normal_form((m.C * qd)[i] - m.c[i]) == 0 for i in range(6))
    if verbose:
        print("M: paper - derived, nonzero entries:", out["M"] or "none")
        print("G: paper - derived, nonzero entries:", out["G"] or "none")
        print("C qd: paper row - true c row, nonzero rows:")
        for r, d in out["C_rows"].items():
            print(f"  row {r}: {d}")
            cands = out["C_row_candidates"][r]
            print(f"    entries that can carry these velocity products: {cands}")
        print("rows 1, 2 with the printed C11 = F_rx, C22 = F_ry: extra", out["friction_rows"])
        print("C entries that differ from the Christoffel C:")
        for i, j, d in out["C_entries_vs_christoffel"]:
            print(f"  C{i}{j}: paper - Christoffel = {d}")
        print("(Mdot - 2 C_paper) + its transpose, nonzero entries:")
        for i, j, d in out["skew"]:
            print(f"  ({i},{j}): {d}")
        print("Christoffel C qd == c:", out["christoffel_ok"])
        print("corrected C35, C63: C qd == c, C == Christoffel, Mdot - 2C skew:",
              out["corrected_ok"])
    return out


# --------------------------------------------------------------------------------------------
# Second derivation: point-mass Jacobian form (the form the C++ core uses)
# --------------------------------------------------------------------------------------------
def jacobian_form():
    """M = sum_b m_b J_b^T J_b and c = sum_b m_b J_b^T (Jdot_b qd), b = trolley, hook, payload.

    The trolley is split into a point moving in x (mass M1) and one moving in y (mass M2).
    """
    p1, p2 = positions()
    J1, J2 = p1.jacobian(q), p2.jacobian(q)
    Jx = sp.Matrix([[1, 0, 0, 0, 0, 0]])
    Jy = sp.Matrix([[0, 1, 0, 0, 0, 0]])
    M = M1 * Jx.T * Jx + M2 * Jy.T * Jy + m1 * J1.T * J1 + m2 * J2.T * J2
    a1 = J1.applyfunc(_time_derivative) * qd  # Jdot qd (Jdot has no qdd terms)
    a2 = J2.applyfunc(_time_derivative) * qd
    c = m1 * J1.T * a1 + m2 * J2.T * a2
    return M, c


def jacobian_form_agrees() -> bool:
    """Exact check that the Jacobian form equals the Euler-Lagrange derivation."""
    m = model()
    Mj, cj = jacobian_form()
    return (all(normal_form(Mj[i, j] - m.M[i, j]) == 0 for i in range(6) for j in range(6))
            and all(normal_form(cj[i] - m.c[i]) == 0 for i in range(6)))


# --------------------------------------------------------------------------------------------
# Small-angle linearisation at q = 0
# --------------------------------------------------------------------------------------------
def linearisation():
    """(M0, K): M0 = M(0), K = d^2 V / dq^2 at q = 0 (symbolic); c is quadratic in qd, so drops."""
    m = model()
    at0 = {a: 0 for a in q}
    M0 = m.M.subs(at0)
    K = sp.hessian(m.V, list(q)).subs(at0)
    return sp.simplify(M0), sp.simplify(K)


def linearised_frequencies(params=None) -> dict:
    """Natural frequencies [rad/s] of the linearised undamped crane, sorted ascending.

    ``free``: square roots of the nonzero eigenvalues of M0^-1 K with the trolley free (F = 0;
    the two zero rigid-body eigenvalues dropped); ``free_x``/``free_y``: the same for the x
    block (x, th1, th3) and the y block (y, th2, th4), which decouple at q = 0; ``clamped``:
    M0_uu^-1 K_uu with the trolley held still (a position-controlled trolley).
    """
    params = params or Params()
    M0, K = linearisation()
    sub = {sym: getattr(params, n) for sym, n in zip(PARAMS, PARAM_NAMES)}
    M0n = np.array(M0.subs(sub).tolist(), dtype=float)
    Kn = np.array(K.subs(sub).tolist(), dtype=float)

    def omegas(idx, drop_zero):
        ix = np.ix_(idx, idx)
        lam = np.sort(np.linalg.eigvals(np.linalg.solve(M0n[ix], Kn[ix])).real)
        if drop_zero:
            lam = lam[np.abs(lam) > 1e-9 * np.abs(lam).max()]
        return np.sqrt(lam)

    return {"free": omegas(list(range(6)), True), "free_x": omegas([0, 2, 4], True),
            "free_y": omegas([1, 3, 5], True), "clamped": omegas([2, 3, 4, 5], False)}


if __name__ == "__main__":
    import sys

    if "--linear" in sys.argv:
        M0, K = linearisation()
        sp.pprint(M0)
        sp.pprint(K)
        np.set_printoptions(precision=6)
        for key, w in linearised_frequencies().items():
            print(f"{key:8s} omega [rad/s] = {w}   f [Hz] = {w / (2 * np.pi)}")
    else:
        errata_report()
        print("Jacobian form == Euler-Lagrange:", jacobian_form_agrees())
