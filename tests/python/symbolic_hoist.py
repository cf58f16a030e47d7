"""Independent sympy derivation of the crane with a hoist (reference for tests/python/test_hoist.py).

Derived from the Lagrangian alone, as symbolic_model.py is for the fixed-length crane, with the
hook rope length ``l1`` a seventh coordinate:

* coordinates ``q = [x, y, th1, th2, th3, th4, l1]``;
* trolley: ``1/2 M1 xd^2 + 1/2 M2 yd^2`` (``M1`` moves in x only, ``M2`` in y);
* hoist drum, gear and motor: ``1/2 mh l1d^2`` (``mh`` is the drum inertia reflected onto the rope);
* hook, point mass ``m1`` at ``p1 = (x + l1 S1 C2, y + l1 S2, -l1 C1 C2)``;
* payload, point mass ``m2`` at ``p2 = p1 + (l2 S3 C4, l2 S4, -l2 C3 C4)``;
* gravity ``-g`` along z, potential energy zero at the trolley plane.

``M = d^2 T / dqd^2``, ``c = d/dt(dT/dqd) - dT/dq - M qdd`` (checked free of qdd), ``G = dV/dq``.
The Euler-Lagrange expressions are formed directly from ``T`` (no Jacobian shortcut), so this is a
different route from the C++ (point-mass Jacobians). ``rope_speed_terms()`` lists what ``l1d``
adds to ``c`` (docs/hoisting.md).

Numeric entry points take a parameter object with attributes ``M1 M2 m1 m2 l2 g`` and the drum
inertia ``mh``; ``python symbolic_hoist.py`` prints the terms.
"""

from __future__ import annotations

import functools
from dataclasses import dataclass

import numpy as np
import sympy as sp

PARAM_NAMES = ("M1", "M2", "m1", "m2", "l2", "g", "mh")
M1, M2, m1, m2, l2, g, mh = sp.symbols(" ".join(PARAM_NAMES), positive=True)
PARAMS = (M1, M2, m1, m2, l2, g, mh)

q = sp.Matrix(sp.symbols("x y th1 th2 th3 th4 l1", real=True))
qd = sp.Matrix(sp.symbols("xd yd th1d th2d th3d th4d l1d", real=True))
qdd = sp.Matrix(sp.symbols("xdd ydd th1dd th2dd th3dd th4dd l1dd", real=True))
x, y, th1, th2, th3, th4, l1 = q
N = 7


@dataclass(frozen=True)
class Params:
    """Stand-in for the crane and hoist parameters (only what the conservative model needs)."""

    M1: float = 15.0
    M2: float = 35.0
    m1: float = 5.0
    m2: float = 5.0
    l2: float = 0.2
    g: float = 9.8
    mh: float = 5.0


def positions():
    S1, S2, S3, S4 = (sp.sin(a) for a in (th1, th2, th3, th4))
    C1, C2, C3, C4 = (sp.cos(a) for a in (th1, th2, th3, th4))
    p1 = sp.Matrix([x + l1 * S1 * C2, y + l1 * S2, -l1 * C1 * C2])
    p2 = p1 + sp.Matrix([l2 * S3 * C4, l2 * S4, -l2 * C3 * C4])
    return p1, p2


def _velocity(p):
    """dp/dt = sum_k dp/dq_k qd_k."""
    return sum((sp.diff(p, q[k]) * qd[k] for k in range(N)), sp.zeros(3, 1))


def _time_derivative(expr):
    return sum(sp.diff(expr, q[k]) * qd[k] + sp.diff(expr, qd[k]) * qdd[k] for k in range(N))


@dataclass(frozen=True)
class SymbolicHoist:
    T: sp.Expr
    V: sp.Expr
    M: sp.Matrix
    c: sp.Matrix
    G: sp.Matrix


@functools.lru_cache(maxsize=None)
def model() -> SymbolicHoist:
    p1, p2 = positions()
    v1, v2 = _velocity(p1), _velocity(p2)
    T = (M1 * qd[0] ** 2 + M2 * qd[1] ** 2 + mh * qd[6] ** 2 + m1 * v1.dot(v1) + m2 * v2.dot(v2)) / 2
    V = g * (m1 * p1[2] + m2 * p2[2])
    M = sp.hessian(T, list(qd))
    dT_dqd = [sp.diff(T, v) for v in qd]
    lagrange = sp.Matrix([_time_derivative(dT_dqd[i]) - sp.diff(T, q[i]) for i in range(N)])
    c = sp.expand(lagrange - M * qdd)
    if any(sp.diff(ci, a) != 0 for ci in c for a in qdd):
        raise AssertionError("c depends on qdd: the derivation is wrong")
    G = sp.Matrix([sp.diff(V, a) for a in q])
    return SymbolicHoist(T=T, V=V, M=M, c=c, G=G)


def rope_speed_terms() -> sp.Matrix:
    """The part of c that l1d adds: c - c|_{l1d = 0}, simplified."""
    m = model()
    return sp.simplify(m.c - m.c.subs(qd[6], 0))


_ARGS_Q = (*PARAMS, *q)
_ARGS_QQD = (*PARAMS, *q, *qd)


@functools.lru_cache(maxsize=None)
def _numeric():
    m = model()
    return {
        "M": sp.lambdify(_ARGS_Q, m.M.tolist(), modules="math", cse=True),
        "c": sp.lambdify(_ARGS_QQD, list(m.c), modules="math", cse=True),
        "G": sp.lambdify(_ARGS_Q, list(m.G), modules="math", cse=True),
        "T": sp.lambdify(_ARGS_QQD, m.T, modules="math", cse=True),
        "V": sp.lambdify(_ARGS_Q, m.V, modules="math", cse=True),
    }


def _pvals(params, hoist):
    return (params.M1, params.M2, params.m1, params.m2, params.l2, params.g,
            hoist.drum_inertia if hoist is not None else params.mh)


def _vals(v):
    return tuple(float(a) for a in np.asarray(v, dtype=float))


def mass_matrix(params, qv, hoist=None) -> np.ndarray:
    return np.array(_numeric()["M"](*_pvals(params, hoist), *_vals(qv)), dtype=float)


def coriolis(params, qv, qdv, hoist=None) -> np.ndarray:
    return np.array(_numeric()["c"](*_pvals(params, hoist), *_vals(qv), *_vals(qdv)), dtype=float)


def gravity(params, qv, hoist=None) -> np.ndarray:
    return np.array(_numeric()["G"](*_pvals(params, hoist), *_vals(qv)), dtype=float)


def total_energy(params, qv, qdv, hoist=None) -> float:
    pv = _pvals(params, hoist)
    return float(_numeric()["T"](*pv, *_vals(qv), *_vals(qdv)) + _numeric()["V"](*pv, *_vals(qv)))


def resistance(params, hoist, qdv) -> np.ndarray:
    """U_f: the fixed-length plant's friction and damping on rows 1-6, the hoist's on row 7."""
    v = np.asarray(qdv, dtype=float)
    p, h = params, hoist
    fx = p.f_rx * np.tanh(v[0] / p.eps_x) + p.k_rx * abs(v[0]) * v[0] + p.d_x * v[0]
    fy = p.f_ry * np.tanh(v[1] / p.eps_y) + p.k_ry * abs(v[1]) * v[1] + p.d_y * v[1]
    fh = h.f_rh * np.tanh(v[6] / h.eps_h) + h.d_h * v[6]
    return np.array([fx, fy, p.d_1 * v[2], p.d_2 * v[3], p.d_3 * v[4], p.d_4 * v[5], fh])


def main() -> None:
    m = model()
    print("M(l1, :) =", sp.simplify(m.M.row(6)))
    print("G =", sp.simplify(m.G.T))
    print("terms that l1d adds to c:")
    for name, term in zip([str(a) for a in q], rope_speed_terms()):
        print(f"  c[{name}] +=", sp.factor(term))


if __name__ == "__main__":
    main()
