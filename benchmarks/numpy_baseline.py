"""The closed loop of Scenario 1 in plain NumPy: the baseline a Python user would write.

This is a second, independent implementation used only to measure against (and to check that
both do the same work); the antisway package never imports it, and it imports nothing from
antisway. It follows the documents, not the C++:

* the model of docs/model.md in its point-mass Jacobian form: ``M = sum m J^T J``,
  ``c = sum m J^T (Jdot qd)``, ``G = dV/dq``, ``U_f`` (friction and air resistance), and
  ``qdd = M^-1 (F - c - G - D - U_f)`` with ``numpy.linalg.solve``;
* the ASMC-TDE law of docs/controllers.md (eq. 7-12): quintic reference, sliding surface with
  the nominal lengths, TDE by the velocity difference, first sample ``f_hat = 0``,
  ``sign`` switching, no actuator limit (the fault policy never triggers in this scenario and
  is left out);
* the simulator: controller every ``T``, zero-order hold of the force, ``substeps`` classical
  RK4 steps per period with the disturbance evaluated at every stage time.

Usage: ``simulate(params, q0, qd0, duration, T, substeps, disturbance, controller)`` with the
objects below; it returns the log as numpy arrays (t, q, qd, q_ref, force).
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Callable, Dict

import numpy as np


@dataclass
class Params:
    """Plant parameters (the defaults of docs/model.md, "Assumed values")."""

    M1: float = 15.0
    M2: float = 35.0
    m1: float = 5.0
    m2: float = 5.0
    l1: float = 1.0
    l2: float = 0.2
    g: float = 9.8
    f_rx: float = 4.4
    eps_x: float = 0.01
    k_rx: float = 0.5
    f_ry: float = 4.4
    eps_y: float = 0.01
    k_ry: float = 0.5
    d_x: float = 0.0
    d_y: float = 0.0
    d_1: float = 0.05
    d_2: float = 0.05
    d_3: float = 0.05
    d_4: float = 0.05


# ---------------------------------------------------------------------------------------------
# The model (docs/model.md)
# ---------------------------------------------------------------------------------------------
def jacobians(p: Params, q: np.ndarray):
    """The 3x6 Jacobians J1 (hook) and J2 (payload) of docs/model.md."""
    s1, c1, s2, c2 = np.sin(q[2]), np.cos(q[2]), np.sin(q[3]), np.cos(q[3])
    s3, c3, s4, c4 = np.sin(q[4]), np.cos(q[4]), np.sin(q[5]), np.cos(q[5])
    J1 = np.array([
        [1.0, 0.0, p.l1 * c1 * c2, -p.l1 * s1 * s2, 0.0, 0.0],
        [0.0, 1.0, 0.0, p.l1 * c2, 0.0, 0.0],
        [0.0, 0.0, p.l1 * s1 * c2, p.l1 * c1 * s2, 0.0, 0.0],
    ])
    J2 = J1 + np.array([
        [0.0, 0.0, 0.0, 0.0, p.l2 * c3 * c4, -p.l2 * s3 * s4],
        [0.0, 0.0, 0.0, 0.0, 0.0, p.l2 * c4],
        [0.0, 0.0, 0.0, 0.0, p.l2 * s3 * c4, p.l2 * c3 * s4],
    ])
    return J1, J2


def link_bias(l: float, ta: float, tb: float, wa: float, wb: float) -> np.ndarray:
    """Jdot qd of one link with angles (ta, tb) and rates (wa, wb) (docs/model.md)."""
    sa, ca, sb, cb = np.sin(ta), np.cos(ta), np.sin(tb), np.cos(tb)
    w2 = wa * wa + wb * wb
    return np.array([
        -l * (sa * cb * w2 + 2.0 * ca * sb * wa * wb),
        -l * sb * wb * wb,
        l * (ca * cb * w2 - 2.0 * sa * sb * wa * wb),
    ])


def mass_matrix(p: Params, q: np.ndarray) -> np.ndarray:
    J1, J2 = jacobians(p, q)
    M = np.zeros((6, 6))
    M[0, 0] = p.M1
    M[1, 1] = p.M2
    return M + p.m1 * J1.T @ J1 + p.m2 * J2.T @ J2


def coriolis(p: Params, q: np.ndarray, qd: np.ndarray) -> np.ndarray:
    J1, J2 = jacobians(p, q)
    a1 = link_bias(p.l1, q[2], q[3], qd[2], qd[3])
    a2 = a1 + link_bias(p.l2, q[4], q[5], qd[4], qd[5])
    return p.m1 * J1.T @ a1 + p.m2 * J2.T @ a2


def gravity(p: Params, q: np.ndarray) -> np.ndarray:
    s1, c1, s2, c2 = np.sin(q[2]), np.cos(q[2]), np.sin(q[3]), np.cos(q[3])
    s3, c3, s4, c4 = np.sin(q[4]), np.cos(q[4]), np.sin(q[5]), np.cos(q[5])
    mA = p.m1 + p.m2
    return np.array([0.0, 0.0, mA * p.g * p.l1 * s1 * c2, mA * p.g * p.l1 * c1 * s2,
                     p.m2 * p.g * p.l2 * s3 * c4, p.m2 * p.g * p.l2 * c3 * s4])


def resistance(p: Params, qd: np.ndarray) -> np.ndarray:
    vx, vy = qd[0], qd[1]
    frx = p.f_rx * np.tanh(vx / p.eps_x) + p.k_rx * abs(vx) * vx
    fry = p.f_ry * np.tanh(vy / p.eps_y) + p.k_ry * abs(vy) * vy
    return np.array([frx + p.d_x * vx, fry + p.d_y * vy, p.d_1 * qd[2], p.d_2 * qd[3],
                     p.d_3 * qd[4], p.d_4 * qd[5]])


def forward_dynamics(p: Params, q, qd, force, disturbance) -> np.ndarray:
    rhs = -coriolis(p, q, qd) - gravity(p, q) - disturbance - resistance(p, qd)
    rhs[0] += force[0]
    rhs[1] += force[1]
    return np.linalg.solve(mass_matrix(p, q), rhs)


def rk4_step(p: Params, q, qd, t: float, h: float, force, disturbance: Callable[[float], np.ndarray]):
    """One classical RK4 step; force held, disturbance at the stage times."""
    k1 = forward_dynamics(p, q, qd, force, disturbance(t))
    q2, qd2 = q + 0.5 * h * qd, qd + 0.5 * h * k1
    k2 = forward_dynamics(p, q2, qd2, force, disturbance(t + 0.5 * h))
    q3, qd3 = q + 0.5 * h * qd2, qd + 0.5 * h * k2
    k3 = forward_dynamics(p, q3, qd3, force, disturbance(t + 0.5 * h))
    q4, qd4 = q + h * qd3, qd + h * k3
    k4 = forward_dynamics(p, q4, qd4, force, disturbance(t + h))
    q_new = q + h / 6.0 * (qd + 2.0 * qd2 + 2.0 * qd3 + qd4)
    qd_new = qd + h / 6.0 * (k1 + 2.0 * k2 + 2.0 * k3 + k4)
    return q_new, qd_new


# ---------------------------------------------------------------------------------------------
# Disturbance, reference and the ASMC-TDE controller (docs/controllers.md)
# ---------------------------------------------------------------------------------------------
def paper_harmonic() -> Callable[[float], np.ndarray]:
    """Table 1: D_i = a_i sin(w_i t + phi_i)."""
    a = np.array([8.0, 8.0, 0.4, 0.4, 0.4, 0.4])
    w = np.array([105.0, 85.0, 85.0, 85.0, 100.0, 100.0]) * np.pi
    ph = np.array([np.pi / 6.0, 2.0 * np.pi / 3.0, 0.0, 0.0, 0.0, 0.0])
    return lambda t: a * np.sin(w * t + ph)


def quintic_reference(t: float, start, goal, duration):
    """Position, velocity and acceleration of eq. 23-24 per trolley axis (held at the ends)."""
    pos, vel, acc = np.array(start, dtype=float), np.zeros(2), np.zeros(2)
    for i in range(2):
        if t <= 0.0:
            continue
        if t >= duration[i]:
            pos[i] = goal[i]
            continue
        span, T = goal[i] - start[i], duration[i]
        tau = t / T
        pos[i] = start[i] + span * tau ** 3 * (10.0 + tau * (-15.0 + 6.0 * tau))
        vel[i] = span / T * tau ** 2 * (30.0 + tau * (-60.0 + 30.0 * tau))
        acc[i] = span / T ** 2 * tau * (60.0 + tau * (-180.0 + 120.0 * tau))
    return pos, vel, acc


@dataclass
class AsmcTde:
    """ASMC-TDE (eq. 7-12) with Table 1's gains and the velocity-difference TDE."""

    Gamma: np.ndarray = field(default_factory=lambda: np.array([12.0, 15.0]))
    M_const: np.ndarray = field(default_factory=lambda: np.array([0.7, 0.7]))
    Lambda: np.ndarray = field(default_factory=lambda: np.array([1.5, 2.5]))
    K: np.ndarray = field(default_factory=lambda: np.array([5.0, 10.0]))
    T: float = 0.002
    l1: float = 1.0  # nominal lengths (q_lu)
    l2: float = 0.2
    start: tuple = (0.0, 0.0)
    goal: tuple = (3.0, 3.0)
    duration: tuple = (30.0, 20.0)

    def __post_init__(self) -> None:
        self.reset()

    def reset(self) -> None:
        self.qd_prev = None
        self.force_prev = np.zeros(2)

    def lumped(self, v: np.ndarray) -> np.ndarray:
        return np.array([self.l1 * v[2] + self.l2 * v[4], self.l1 * v[3] + self.l2 * v[5]])

    def update(self, q: np.ndarray, qd: np.ndarray, t: float) -> np.ndarray:
        r_pos, r_vel, r_acc = quintic_reference(t, self.start, self.goal, self.duration)
        e = q[:2] - r_pos - self.lumped(q)
        ed = qd[:2] - r_vel - self.lumped(qd)
        s = ed + self.Gamma * e
        qdd = np.zeros(6) if self.qd_prev is None else (qd - self.qd_prev) / self.T
        qdd_ac = r_acc + self.lumped(qdd) - self.Gamma * ed
        f_hat = self.force_prev - self.M_const * qdd[:2]
        force = f_hat + self.M_const * (qdd_ac - self.Lambda * np.sign(s) - self.K * s)
        self.qd_prev = qd.copy()
        self.force_prev = force
        return force


def simulate(p: Params, q0, qd0, duration: float, T: float, substeps: int,
             disturbance: Callable[[float], np.ndarray], controller: AsmcTde) -> Dict[str, np.ndarray]:
    """Controller every T, force held, `substeps` RK4 steps per period; the log of every sample."""
    n = int(round(duration / T)) + 1
    h = T / substeps
    q, qd = np.array(q0, dtype=float), np.array(qd0, dtype=float)
    log = {"t": np.zeros(n), "q": np.zeros((n, 6)), "qd": np.zeros((n, 6)), "q_ref": np.zeros((n, 2)),
           "force": np.zeros((n, 2))}
    controller.reset()
    for k in range(n):
        t = k * T
        force = controller.update(q, qd, t)
        log["t"][k] = t
        log["q"][k] = q
        log["qd"][k] = qd
        log["q_ref"][k] = quintic_reference(t, controller.start, controller.goal, controller.duration)[0]
        log["force"][k] = force
        if k + 1 == n:
            break
        for j in range(substeps):
            q, qd = rk4_step(p, q, qd, t + j * h, h, force, disturbance)
    return log
