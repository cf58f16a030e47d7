"""Type stubs of ``antisway._core``, the pybind11 module of the C++ core.

Hand-written against bindings/*.cpp; the docstrings are those of the runtime module (without
pybind11's signature line). tests/python/test_docstrings.py checks that every public name of the
runtime module is declared here (and nothing else), and that the docstrings follow the numpydoc
rule of the package.
"""

from __future__ import annotations

import enum
from typing import Any, Dict, List, Optional, Sequence, Tuple, Union, overload

import numpy as np
import numpy.typing as npt

ArrayLike = npt.ArrayLike
FloatArray = npt.NDArray[np.float64]

__version__: str

class DynamicsStatus(enum.IntEnum):
    """Outcome of a dynamics evaluation or plant step.

    Members:

      OK : Evaluated.

      SINGULAR_MASS_MATRIX : |th2| or |th4| at pi/2, where the angle chart and M(q) are singular.

      NON_FINITE : A non-finite input or result.

      INVALID_STEP : The integration step is not > 0 and finite.
    """

    OK = 0
    SINGULAR_MASS_MATRIX = 1
    NON_FINITE = 2
    INVALID_STEP = 3

class ControlStatus(enum.IntEnum):
    """Result of one controller update (ordered by severity).

    Members:

      OK : The law's force is applied.

      SATURATED : The force was clipped to max_force (see 'unclipped').

      HOLDING_FORCE : Invalid sample: the last valid force is held.

      FAULT : Too many invalid samples: zero force, latched until reset().
    """

    OK = 0
    SATURATED = 1
    HOLDING_FORCE = 2
    FAULT = 3

class MeasurementFault(enum.IntEnum):
    """Why a sample was rejected (NONE if it was accepted).

    Members:

      NONE : Accepted.

      NON_FINITE : NaN or infinity in q, qd or the time.

      OUT_OF_RANGE : Outside the plausibility bounds (max_abs_*).

      TIME_NOT_INCREASING : The time did not increase.

      NON_FINITE_FORCE : The control law produced a non-finite force.

      MODEL_SINGULAR : A model-based law met a singular matrix.

      LATCHED : A fault is latched: the sample is ignored until reset().
    """

    NONE = 0
    NON_FINITE = 1
    OUT_OF_RANGE = 2
    TIME_NOT_INCREASING = 3
    NON_FINITE_FORCE = 4
    MODEL_SINGULAR = 5
    LATCHED = 6

class SimulationStatus(enum.IntEnum):
    """How a closed-loop run ended.

    Members:

      COMPLETED : The whole duration was simulated.

      DIVERGED : A non-finite state or an angle beyond divergence_angle.

      PLANT_FAILURE : The dynamics could not be solved (singular mass matrix).
    """

    COMPLETED = 0
    DIVERGED = 1
    PLANT_FAILURE = 2

class CraneParams:
    """Physical parameters of the 6-DOF crane, immutable.

    Defaults are Table 1 of the paper plus the friction and damping values it omits (docs/model.md,
    "Assumed values"): M1 = 15, M2 = 35, m1 = m2 = 5 [kg], l1 = 1, l2 = 0.2 [m], g = 9.8 [m/s^2],
    f_rx = f_ry = 4.4 [N], eps_x = eps_y = 0.01 [m/s], k_rx = k_ry = 0.5 [N s^2/m^2],
    d_x = d_y = 0 [N s/m], d_1 = ... = d_4 = 0.05 [N m s/rad].

    Parameters
    ----------
    **kwargs : float
        Fields to set, any of M1, M2, m1, m2, l1, l2, g, f_rx, eps_x, k_rx, f_ry, eps_y, k_ry, d_x,
        d_y, d_1, d_2, d_3, d_4 (each a property of the same name; see there for its meaning and
        unit). The others keep their defaults.

    Raises
    ------
    ValueError
        If a value is not a real number or out of range: masses, lengths, g, eps_x and eps_y must be
        > 0, the friction and resistance coefficients >= 0, all finite. The message names the field,
        e.g. "CraneParams.m1".
    TypeError
        For an unknown keyword.
    """

    def __init__(self, **kwargs: float) -> None: ...
    def replace(self, **kwargs: float) -> CraneParams:
        """Return a copy with the given fields changed.

        Parameters
        ----------
        **kwargs : float
            Fields to change, validated like the constructor's.

        Returns
        -------
        CraneParams
            The new parameters; this object is unchanged.

        Raises
        ------
        ValueError
            If a value is not a real number or out of range (the message names the field).
        TypeError
            For an unknown keyword.
        """
    def to_dict(self) -> Dict[str, float]:
        """Return all fields as a dict.

        Returns
        -------
        dict of str to float
            Field name to value, in declaration order (the order of field_names()).
        """
    @staticmethod
    def field_names() -> List[str]:
        """Return the names of all fields.

        Returns
        -------
        list of str
            M1, M2, m1, m2, l1, l2, g, f_rx, eps_x, k_rx, f_ry, eps_y, k_ry, d_x, d_y, d_1, d_2, d_3,
            d_4, in declaration order.
        """
    def __eq__(self, other: object) -> bool: ...
    __hash__: None  # type: ignore[assignment]
    @property
    def M1(self) -> float:
        """Mass moving in x (the trolley) [kg], > 0."""
    @property
    def M2(self) -> float:
        """Mass moving in y (trolley and bridge) [kg], > 0."""
    @property
    def m1(self) -> float:
        """Hook mass [kg], > 0."""
    @property
    def m2(self) -> float:
        """Payload mass [kg], > 0."""
    @property
    def l1(self) -> float:
        """Hook cable length (trolley to hook) [m], > 0."""
    @property
    def l2(self) -> float:
        """Payload rigging length (hook to payload) [m], > 0."""
    @property
    def g(self) -> float:
        """Gravitational acceleration [m/s^2], > 0."""
    @property
    def f_rx(self) -> float:
        """Static friction level of the x axis, f_rx tanh(xd / eps_x) (eq. 1) [N], >= 0."""
    @property
    def eps_x(self) -> float:
        """Velocity scale of the tanh friction of the x axis [m/s], > 0."""
    @property
    def k_rx(self) -> float:
        """Quadratic drag of the x axis, k_rx |xd| xd [N s^2/m^2], >= 0."""
    @property
    def f_ry(self) -> float:
        """Static friction level of the y axis, f_ry tanh(yd / eps_y) (eq. 1) [N], >= 0."""
    @property
    def eps_y(self) -> float:
        """Velocity scale of the tanh friction of the y axis [m/s], > 0."""
    @property
    def k_ry(self) -> float:
        """Quadratic drag of the y axis, k_ry |yd| yd [N s^2/m^2], >= 0."""
    @property
    def d_x(self) -> float:
        """Linear air resistance of the trolley in x [N s/m], >= 0."""
    @property
    def d_y(self) -> float:
        """Linear air resistance of the trolley in y [N s/m], >= 0."""
    @property
    def d_1(self) -> float:
        """Linear air resistance of th1 (hook swing in x-z) [N m s/rad], >= 0."""
    @property
    def d_2(self) -> float:
        """Linear air resistance of th2 (hook swing out of x-z) [N m s/rad], >= 0."""
    @property
    def d_3(self) -> float:
        """Linear air resistance of th3 (payload swing in x-z) [N m s/rad], >= 0."""
    @property
    def d_4(self) -> float:
        """Linear air resistance of th4 (payload swing out of x-z) [N m s/rad], >= 0."""

def mass_matrix(params: CraneParams, q: ArrayLike) -> FloatArray:
    """Inertia matrix M(q) of eq. 2.

    Parameters
    ----------
    params : CraneParams
        The crane.
    q : array_like, shape (6,)
        Coordinates [x, y, th1, th2, th3, th4] [m, m, rad, rad, rad, rad], finite.

    Returns
    -------
    numpy.ndarray, shape (6, 6)
        M(q) [kg, kg m, kg m^2 by entry], symmetric positive definite for |th2|, |th4| < pi/2.

    Raises
    ------
    ValueError
        If params is not a CraneParams, or an array has the wrong shape or a non-finite entry; the
        message names the argument.
    """

def coriolis(params: CraneParams, q: ArrayLike, qd: ArrayLike) -> FloatArray:
    """Coriolis and centrifugal vector c = C(q, qd) qd of eq. 2.

    Parameters
    ----------
    params : CraneParams
        The crane.
    q : array_like, shape (6,)
        Coordinates [x, y, th1, th2, th3, th4] [m, m, rad, rad, rad, rad], finite.
    qd : array_like, shape (6,)
        Rates [xd, yd, th1d, th2d, th3d, th4d] [m/s, m/s, rad/s, rad/s, rad/s, rad/s], finite.

    Returns
    -------
    numpy.ndarray, shape (6,)
        c [N, N, N m, N m, N m, N m], quadratic in qd (the matrix C is never formed).

    Raises
    ------
    ValueError
        If params is not a CraneParams, or an array has the wrong shape or a non-finite entry; the
        message names the argument.
    """

def gravity(params: CraneParams, q: ArrayLike) -> FloatArray:
    """Gravity vector G(q) = dV/dq of eq. 2.

    Parameters
    ----------
    params : CraneParams
        The crane.
    q : array_like, shape (6,)
        Coordinates [x, y, th1, th2, th3, th4] [m, m, rad, rad, rad, rad], finite.

    Returns
    -------
    numpy.ndarray, shape (6,)
        G [N, N, N m, N m, N m, N m]; the first two entries are 0.

    Raises
    ------
    ValueError
        If params is not a CraneParams, or an array has the wrong shape or a non-finite entry; the
        message names the argument.
    """

def resistance(params: CraneParams, qd: ArrayLike) -> FloatArray:
    """Friction and air resistance U_f(qd) of eq. 1-2.

    Parameters
    ----------
    params : CraneParams
        The crane.
    qd : array_like, shape (6,)
        Rates [xd, yd, th1d, th2d, th3d, th4d] [m/s, m/s, rad/s, rad/s, rad/s, rad/s], finite.

    Returns
    -------
    numpy.ndarray, shape (6,)
        U_f = [F_rx + d_x xd, F_ry + d_y yd, d_1 th1d, d_2 th2d, d_3 th3d, d_4 th4d]
        [N, N, N m, N m, N m, N m], with F_r = f_r tanh(v / eps) + k_r |v| v.

    Raises
    ------
    ValueError
        If params is not a CraneParams, or an array has the wrong shape or a non-finite entry; the
        message names the argument.
    """

def forward_dynamics(
    params: CraneParams, q: ArrayLike, qd: ArrayLike, force: ArrayLike, disturbance: Optional[ArrayLike] = None
) -> FloatArray:
    """Accelerations qdd = M^-1 (F - c - G - D - U_f) of eq. 2.

    Parameters
    ----------
    params : CraneParams
        The crane.
    q : array_like, shape (6,)
        Coordinates [x, y, th1, th2, th3, th4] [m, m, rad, rad, rad, rad], finite.
    qd : array_like, shape (6,)
        Rates [xd, yd, th1d, th2d, th3d, th4d] [m/s, m/s, rad/s, rad/s, rad/s, rad/s], finite.
    force : array_like, shape (2,)
        Trolley forces [Fx, Fy] [N], finite.
    disturbance : array_like, shape (6,), optional
        D [N, N, N m, N m, N m, N m], finite; None (the default) means zero.

    Returns
    -------
    numpy.ndarray, shape (6,)
        qdd [m/s^2, m/s^2, rad/s^2, rad/s^2, rad/s^2, rad/s^2].

    Raises
    ------
    ValueError
        If params is not a CraneParams, an array has the wrong shape or a non-finite entry (the
        message names the argument), or M(q) is singular or the result not finite.
    """

def total_energy(params: CraneParams, q: ArrayLike, qd: ArrayLike) -> float:
    """Kinetic plus potential energy E = T + V.

    Parameters
    ----------
    params : CraneParams
        The crane.
    q : array_like, shape (6,)
        Coordinates [x, y, th1, th2, th3, th4] [m, m, rad, rad, rad, rad], finite.
    qd : array_like, shape (6,)
        Rates [xd, yd, th1d, th2d, th3d, th4d] [m/s, m/s, rad/s, rad/s, rad/s, rad/s], finite.

    Returns
    -------
    float
        E [J], potential energy measured from the trolley plane.

    Raises
    ------
    ValueError
        If params is not a CraneParams, or an array has the wrong shape or a non-finite entry; the
        message names the argument.
    """

def potential_energy(params: CraneParams, q: ArrayLike) -> float:
    """Potential energy V, zero at the trolley plane.

    Parameters
    ----------
    params : CraneParams
        The crane.
    q : array_like, shape (6,)
        Coordinates [x, y, th1, th2, th3, th4] [m, m, rad, rad, rad, rad], finite.

    Returns
    -------
    float
        V = -(m1 + m2) g l1 C1 C2 - m2 g l2 C3 C4 [J], Ci = cos(th_i).

    Raises
    ------
    ValueError
        If params is not a CraneParams, or an array has the wrong shape or a non-finite entry; the
        message names the argument.
    """

def minimum_potential_energy(params: CraneParams) -> float:
    """Potential energy with both pendulums hanging straight down.

    Parameters
    ----------
    params : CraneParams
        The crane.

    Returns
    -------
    float
        E_min = -(m1 + m2) g l1 - m2 g l2 [J] (-107.8 J for the defaults).

    Raises
    ------
    ValueError
        If params is not a CraneParams.
    """

def zero_dynamics_matrix(params: CraneParams, l1n: Optional[float] = None, l2n: Optional[float] = None) -> FloatArray:
    """Matrix B of eq. 16-20: swing dynamics on the sliding surface, linearised at rest.

    Parameters
    ----------
    params : CraneParams
        The true plant.
    l1n, l2n : float, optional
        The controller's nominal lengths [m] in K_u, > 0; None (the default) takes the plant's l1, l2.

    Returns
    -------
    numpy.ndarray, shape (8, 8)
        B = [[0, I], [-H_a K_G, -H_a d]] for z = [q_u, qd_u] = [th1..th4, th1d..th4d],
        H_a = (M_ua K_u + M_uu)^-1; its eigenvalues are the zero dynamics of ASMC-TDE.

    Raises
    ------
    ValueError
        If params is not a CraneParams, or l1n or l2n is not a real number > 0.
    """

def pendulum_axis_model(params: CraneParams) -> Tuple[FloatArray, FloatArray]:
    """Linearised swing of one axis at rest, driven by the trolley acceleration.

    zdot = A z + B a for z = [e_a, ed_a, th_hook, th_payload, thd_hook, thd_payload] and the
    trolley acceleration a: the design model of TDE-LQR. It uses the x-plane damping d_1, d_3.

    Parameters
    ----------
    params : CraneParams
        The (nominal) crane.

    Returns
    -------
    tuple of numpy.ndarray
        (A, B), shapes (6, 6) and (6,).

    Raises
    ------
    ValueError
        If params is not a CraneParams.
    """

class Plant:
    """The simulated crane: parameters, state and time, advanced by fixed-step RK4.

    The time starts at 0 and advances with each step().

    Parameters
    ----------
    params : CraneParams
        The crane.
    q0 : array_like, shape (6,)
        Initial coordinates [x, y, th1, th2, th3, th4] [m, m, rad, rad, rad, rad], finite.
    qd0 : array_like, shape (6,)
        Initial rates [m/s, m/s, rad/s, rad/s, rad/s, rad/s], finite.

    Raises
    ------
    ValueError
        If params is not a CraneParams, or q0 or qd0 has the wrong shape or a non-finite entry; the
        message names the argument.
    """

    def __init__(self, params: CraneParams, q0: ArrayLike, qd0: ArrayLike) -> None: ...
    def step(self, force: ArrayLike, disturbance: Optional[ArrayLike] = None, dt: float = 1e-4) -> None:
        """Advance the state and time by one RK4 step with force and disturbance held.

        Parameters
        ----------
        force : array_like, shape (2,)
            Trolley forces [Fx, Fy] [N], finite.
        disturbance : array_like, shape (6,), optional
            D [N, N, N m, N m, N m, N m], finite; None (the default) means zero.
        dt : float, optional
            Step [s], > 0 and finite (default 1e-4).

        Raises
        ------
        ValueError
            If an argument is invalid (the message names it) or the step fails (singular mass matrix,
            non-finite result); the state and time are then unchanged.
        """
    def energy(self) -> float:
        """Return the total mechanical energy of the current state.

        Returns
        -------
        float
            E = T + V [J] (see total_energy).
        """
    @property
    def q(self) -> FloatArray:
        """Coordinates [x, y, th1, th2, th3, th4] [m, m, rad, rad, rad, rad], shape (6,) (a copy)."""
    @property
    def qd(self) -> FloatArray:
        """Rates of q [m/s, m/s, rad/s, rad/s, rad/s, rad/s], shape (6,) (a copy)."""
    @property
    def t(self) -> float:
        """Time since construction [s]."""
    @property
    def params(self) -> CraneParams:
        """The crane's parameters (CraneParams)."""

class QuinticReference:
    """Quintic rest-to-rest reference per trolley axis (eq. 23-24), immutable.

    x_r(t) = x0 + (xd - x0) (10 tau^3 - 15 tau^4 + 6 tau^5), tau = t / T_x, with zero velocity and
    acceleration at both ends; the start is held before t = 0, the goal after t = T_x (likewise y).

    Parameters
    ----------
    start : array_like, shape (2,), optional
        Start position [x0, y0] [m], finite (default [0, 0]).
    goal : array_like, shape (2,), optional
        Goal position [m], finite (default [3, 3]).
    duration : array_like, shape (2,), optional
        Travel times [T_x, T_y] [s], each > 0 and finite (default [30, 20]).

    Raises
    ------
    ValueError
        If an argument has the wrong shape or a value out of range; the message names it, e.g.
        "QuinticReference.start".
    """

    def __init__(self, start: ArrayLike = ..., goal: ArrayLike = ..., duration: ArrayLike = ...) -> None: ...
    def sample(self, t: float) -> Tuple[FloatArray, FloatArray, FloatArray]:
        """Evaluate the reference at one time.

        Parameters
        ----------
        t : float
            Time [s]; before 0 the start is held, after the travel time the goal (NaN: the start).

        Returns
        -------
        tuple of numpy.ndarray
            (position [m], velocity [m/s], acceleration [m/s^2]), each shape (2,).

        Raises
        ------
        ValueError
            If t is not a real number.
        """
    @property
    def start(self) -> FloatArray:
        """Start position [x0, y0] [m], shape (2,)."""
    @property
    def goal(self) -> FloatArray:
        """Goal position [m], shape (2,)."""
    @property
    def duration(self) -> FloatArray:
        """Travel times [T_x, T_y] [s], shape (2,)."""

class SlidingModeConfig:
    """Gains and options of the sliding-mode controllers, immutable.

    Used by AsmcTde and SmcSac. The defaults are Table 1's ASMC-TDE gains; smc_sac_defaults()
    gives the baseline's. Every field is also a read-only property of the same name (see there for
    its unit).

    Parameters
    ----------
    **kwargs
        Fields to set; the others keep their defaults:

        Gamma, Lambda, K, boundary_layer, M_const, max_force : array_like, shape (2,)
            Per-axis gains and limits, each > 0 (max_force may be inf). Defaults: Gamma (12, 15)
            [1/s], Lambda (1.5, 2.5) [m/s^2], K (5, 10) [1/s], boundary_layer (0.05, 0.05) [m/s],
            M_const (0.7, 0.7) [kg], max_force (inf, inf) [N].
        T : float
            Sampling period [s], > 0 (default 0.002).
        switching : {'sign', 'saturation'}
            Switching function (default 'sign').
        acceleration : {'velocity_difference', 'position_second_difference'}
            Acceleration estimate of the TDE buffer (default 'velocity_difference').
        max_abs_position, max_abs_angle, max_abs_velocity, max_abs_rate : float
            Plausibility bounds, > 0, max_abs_angle < pi/2. Defaults: 1e3 [m], 1.5 [rad],
            1e2 [m/s], 1e2 [rad/s].
        max_hold_samples : int
            Invalid samples bridged before the fault latches, in [0, 1000000] (default 5).
        reference : QuinticReference
            The trolley reference (default QuinticReference()).
        nominal : CraneParams
            The controller's nominal plant (default CraneParams()).

    Raises
    ------
    ValueError
        If a value has the wrong type or is out of range; the message names the field, e.g.
        "SlidingModeConfig.max_hold_samples", and what it allows.
    TypeError
        For an unknown keyword.
    """

    def __init__(self, **kwargs: Any) -> None: ...
    @staticmethod
    def asmc_tde_defaults(**kwargs: Any) -> SlidingModeConfig:
        """Return Table 1's ASMC-TDE gains, with overrides (the same as the constructor).

        Parameters
        ----------
        **kwargs
            Fields to change, as for the constructor.

        Returns
        -------
        SlidingModeConfig
            Gamma = (12, 15), Lambda = (1.5, 2.5), K = (5, 10), M_const = (0.7, 0.7), T = 0.002 s, with
            the overrides applied.

        Raises
        ------
        ValueError
            If a value has the wrong type or is out of range (the message names the field).
        TypeError
            For an unknown keyword.
        """
    @staticmethod
    def smc_sac_defaults(**kwargs: Any) -> SlidingModeConfig:
        """Return the SMC-SAC baseline's gains (eq. 25), with overrides.

        Parameters
        ----------
        **kwargs
            Fields to change, as for the constructor.

        Returns
        -------
        SlidingModeConfig
            Lambda_s = (10, 13), K_s = (5, 10), the other fields as for ASMC-TDE, with the overrides
            applied.

        Raises
        ------
        ValueError
            If a value has the wrong type or is out of range (the message names the field).
        TypeError
            For an unknown keyword.
        """
    def replace(self, **kwargs: Any) -> SlidingModeConfig:
        """Return a copy with the given fields changed.

        Parameters
        ----------
        **kwargs
            Fields to change, validated like the constructor's.

        Returns
        -------
        SlidingModeConfig
            The new configuration; this object is unchanged.

        Raises
        ------
        ValueError
            If a value has the wrong type or is out of range (the message names the field).
        TypeError
            For an unknown keyword.
        """
    def to_dict(self) -> Dict[str, Any]:
        """Return all fields as a dict.

        Returns
        -------
        dict
            Field name to value (numpy arrays for the vectors, str for the options, QuinticReference and
            CraneParams for reference and nominal), in the order of the properties; also the pickle state.
        """
    @property
    def Gamma(self) -> FloatArray:
        """Sliding surface matrix of s = ed + Gamma e (diagonal) [1/s], shape (2,), each > 0."""
    @property
    def M_const(self) -> FloatArray:
        """Nominal mass matrix of the trolley axes (diagonal) [kg], shape (2,), each > 0."""
    @property
    def Lambda(self) -> FloatArray:
        """Switching gain Lambda (diagonal) [m/s^2], shape (2,), each > 0."""
    @property
    def K(self) -> FloatArray:
        """Linear gain K on s (diagonal) [1/s], shape (2,), each > 0."""
    @property
    def boundary_layer(self) -> FloatArray:
        """Width phi of the 'saturation' switching sat(s / phi) [m/s], shape (2,), each > 0."""
    @property
    def T(self) -> float:
        """Sampling period, also the delay of the time-delay estimation [s], > 0."""
    @property
    def switching(self) -> str:
        """Switching function: 'sign' (the paper's) or 'saturation' (sat(s / boundary_layer))."""
    @property
    def acceleration(self) -> str:
        """Acceleration estimate of the TDE buffer: 'velocity_difference' or 'position_second_difference'."""
    @property
    def max_force(self) -> FloatArray:
        """Actuator limit per axis [N], shape (2,), each > 0; inf (the default) disables it."""
    @property
    def max_abs_position(self) -> float:
        """Plausibility bound on |x|, |y| [m], > 0; a sample beyond it is rejected."""
    @property
    def max_abs_angle(self) -> float:
        """Plausibility bound on |th1| .. |th4| [rad], in (0, pi/2); a sample beyond it is rejected."""
    @property
    def max_abs_velocity(self) -> float:
        """Plausibility bound on |xd|, |yd| [m/s], > 0; a sample beyond it is rejected."""
    @property
    def max_abs_rate(self) -> float:
        """Plausibility bound on the angular rates [rad/s], > 0; a sample beyond it is rejected."""
    @property
    def max_hold_samples(self) -> int:
        """Invalid samples in a row bridged by holding the force before the fault latches, in [0, 1000000]."""
    @property
    def reference(self) -> QuinticReference:
        """The trolley reference the controller tracks (QuinticReference)."""
    @property
    def nominal(self) -> CraneParams:
        """The controller's nominal plant (CraneParams): l1, l2 enter q_lu; SMC-SAC 'model' uses all of it."""

class TdeLqrConfig:
    """Configuration of the TDE-LQR swing-damping controller, immutable.

    Every field is also a read-only property of the same name (see there for its unit).

    Parameters
    ----------
    **kwargs
        Fields to set; the others keep their defaults:

        Q : array_like, shape (6,)
            LQR weights on z = [e_a, ed_a, th_hook, th_payload, thd_hook, thd_payload], each > 0
            (default (400, 40, 200, 200, 20, 20)).
        R : float
            LQR weight on the commanded trolley acceleration, > 0 (default 1).
        T, M_const, acceleration, max_force, max_abs_position, max_abs_angle, max_abs_velocity,
        max_abs_rate, max_hold_samples, reference, nominal
            As for SlidingModeConfig, with the same defaults.

    Raises
    ------
    ValueError
        If a value has the wrong type or is out of range; the message names the field, e.g.
        "TdeLqrConfig.R", and what it allows.
    TypeError
        For an unknown keyword.
    """

    def __init__(self, **kwargs: Any) -> None: ...
    def replace(self, **kwargs: Any) -> TdeLqrConfig:
        """Return a copy with the given fields changed.

        Parameters
        ----------
        **kwargs
            Fields to change, validated like the constructor's.

        Returns
        -------
        TdeLqrConfig
            The new configuration; this object is unchanged.

        Raises
        ------
        ValueError
            If a value has the wrong type or is out of range (the message names the field).
        TypeError
            For an unknown keyword.
        """
    def to_dict(self) -> Dict[str, Any]:
        """Return all fields as a dict.

        Returns
        -------
        dict
            Field name to value (numpy arrays for the vectors, str for the options, QuinticReference and
            CraneParams for reference and nominal), in the order of the properties; also the pickle state.
        """
    @property
    def Q(self) -> FloatArray:
        """LQR weights on z = [e_a, ed_a, th_hook, th_payload, thd_hook, thd_payload], each > 0."""
    @property
    def R(self) -> float:
        """LQR weight on the commanded trolley acceleration v, > 0."""
    @property
    def T(self) -> float:
        """Sampling period, also the delay of the time-delay estimation [s], > 0."""
    @property
    def M_const(self) -> FloatArray:
        """Nominal mass matrix of the trolley axes (diagonal) [kg], shape (2,), each > 0."""
    @property
    def acceleration(self) -> str:
        """Acceleration estimate of the TDE buffer: 'velocity_difference' or 'position_second_difference'."""
    @property
    def max_force(self) -> FloatArray:
        """Actuator limit per axis [N], shape (2,), each > 0; inf (the default) disables it."""
    @property
    def max_abs_position(self) -> float:
        """Plausibility bound on |x|, |y| [m], > 0; a sample beyond it is rejected."""
    @property
    def max_abs_angle(self) -> float:
        """Plausibility bound on |th1| .. |th4| [rad], in (0, pi/2); a sample beyond it is rejected."""
    @property
    def max_abs_velocity(self) -> float:
        """Plausibility bound on |xd|, |yd| [m/s], > 0; a sample beyond it is rejected."""
    @property
    def max_abs_rate(self) -> float:
        """Plausibility bound on the angular rates [rad/s], > 0; a sample beyond it is rejected."""
    @property
    def max_hold_samples(self) -> int:
        """Invalid samples in a row bridged by holding the force before the fault latches, in [0, 1000000]."""
    @property
    def reference(self) -> QuinticReference:
        """The trolley reference the controller tracks (QuinticReference)."""
    @property
    def nominal(self) -> CraneParams:
        """The controller's nominal plant (CraneParams): m1, m2, l1, l2, g, d_1 .. d_4 set the LQR gain."""

class Controller:
    """Real-time controller interface (noexcept, allocation-free update).

    The base class of AsmcTde, SmcSac and TdeLqr; it has no constructor of its own.
    """

    @property
    def name(self) -> str:
        """Controller name: 'asmc_tde', 'smc_sac_model', 'smc_sac_plain' or 'tde_lqr'."""
    @property
    def period(self) -> float:
        """Sampling period T the controller was designed for [s]."""
    def reset(self) -> None:
        """Clear the history and a latched fault; the next update() is treated as the first sample."""

class AsmcTde(Controller):
    """ASMC-TDE controller of the paper (eq. 7-12).

    F = f_hat + M_const (qdd_ac - Lambda sw(s) - K s), f_hat = F(t - T) - M_const qdd_a(t - T).

    Parameters
    ----------
    config : SlidingModeConfig, optional
        Gains and options (default: Table 1's gains, SlidingModeConfig()).

    Raises
    ------
    ValueError
        If config is not a SlidingModeConfig.
    """

    def __init__(self, config: SlidingModeConfig = ...) -> None: ...
    @property
    def config(self) -> SlidingModeConfig:
        """The configuration (SlidingModeConfig)."""
    def update(self, q: ArrayLike, qd: ArrayLike, t: float) -> Dict[str, Any]:
        """Compute the force of one control sample.

        Call it once every period T with the sample's time; samples that never arrive are
        accounted for from the time stamps. An invalid sample (non-finite, outside the plausibility bounds, time not increasing)
        is handled by the fault policy (status and fault), never raised.

        Parameters
        ----------
        q : array_like, shape (6,)
            Measured coordinates [x, y, th1, th2, th3, th4] [m, m, rad, rad, rad, rad].
        qd : array_like, shape (6,)
            Measured rates [m/s, m/s, rad/s, rad/s, rad/s, rad/s].
        t : float
            Sample time [s].

        Returns
        -------
        dict
            force : numpy.ndarray, shape (2,)
                Command to apply, [Fx, Fy] [N] (after the actuator limit).
            unclipped : numpy.ndarray, shape (2,)
                The law's command before the actuator limit [N].
            s : numpy.ndarray, shape (2,)
                Sliding surface s = ed + Gamma e (eq. 8) [m/s].
            e : numpy.ndarray, shape (2,)
                Combined error e = q_a - q_r - q_lu (eq. 7) [m].
            e_a : numpy.ndarray, shape (2,)
                Tracking error q_a - q_r [m].
            f_hat : numpy.ndarray, shape (2,)
                Lumped-term estimate f_hat = F(t - T) - M_const qdd_a(t - T) (eq. 12) [N].
            qdd_est : numpy.ndarray, shape (6,)
                Acceleration estimate of the TDE buffer [m/s^2, m/s^2, rad/s^2 x 4].
            status : ControlStatus
                OK, SATURATED, HOLDING_FORCE or FAULT.
            fault : MeasurementFault
                Why the sample was rejected (NONE if it was accepted).

        Raises
        ------
        ValueError
            If q or qd does not have shape (6,), or t is not a real number.
        """

class SmcSac(Controller):
    """SMC-SAC baseline (eq. 25) in one of its two readings.

    F = f_a + M_const (qdd_ac - Lambda_s sw(s) - K_s s); the paper does not say where f_a comes
    from (docs/controllers.md).

    Parameters
    ----------
    reading : {'model', 'plain'}, optional
        'model' (the default): f_a from the nominal model, F = M_a(q) u + h_a(q, qd);
        'plain': f_a = 0, F = M_const u.
    config : SlidingModeConfig, optional
        Gains and options (default: the baseline's, SlidingModeConfig.smc_sac_defaults()).

    Raises
    ------
    ValueError
        If reading is not 'model' or 'plain', or config is not a SlidingModeConfig.
    """

    def __init__(self, reading: str = "model", config: SlidingModeConfig = ...) -> None: ...
    @property
    def config(self) -> SlidingModeConfig:
        """The configuration (SlidingModeConfig)."""
    @property
    def reading(self) -> str:
        """The reading of f_a: 'model' or 'plain'."""
    def update(self, q: ArrayLike, qd: ArrayLike, t: float) -> Dict[str, Any]:
        """Compute the force of one control sample.

        Call it once every period T with the sample's time; samples that never arrive are
        accounted for from the time stamps. An invalid sample (non-finite, outside the plausibility bounds, time not increasing)
        is handled by the fault policy (status and fault), never raised.

        Parameters
        ----------
        q : array_like, shape (6,)
            Measured coordinates [x, y, th1, th2, th3, th4] [m, m, rad, rad, rad, rad].
        qd : array_like, shape (6,)
            Measured rates [m/s, m/s, rad/s, rad/s, rad/s, rad/s].
        t : float
            Sample time [s].

        Returns
        -------
        dict
            force : numpy.ndarray, shape (2,)
                Command to apply, [Fx, Fy] [N] (after the actuator limit).
            unclipped : numpy.ndarray, shape (2,)
                The law's command before the actuator limit [N].
            s : numpy.ndarray, shape (2,)
                Sliding surface s = ed + Gamma e (eq. 8) [m/s].
            e : numpy.ndarray, shape (2,)
                Combined error e = q_a - q_r - q_lu (eq. 7) [m].
            e_a : numpy.ndarray, shape (2,)
                Tracking error q_a - q_r [m].
            f_hat : numpy.ndarray, shape (2,)
                f_a as the nominal model sees it ('model'), zero ('plain') [N].
            qdd_est : numpy.ndarray, shape (6,)
                Acceleration estimate of the TDE buffer [m/s^2, m/s^2, rad/s^2 x 4].
            status : ControlStatus
                OK, SATURATED, HOLDING_FORCE or FAULT.
            fault : MeasurementFault
                Why the sample was rejected (NONE if it was accepted).

        Raises
        ------
        ValueError
            If q or qd does not have shape (6,), or t is not a real number.
        """

class TdeLqr(Controller):
    """TDE-LQR: the TDE inner loop of ASMC-TDE with an LQR outer loop on error and swing.

    F = f_hat + M_const v, v = qdd_r - K z per axis, z = [e_a, ed_a, th_hook, th_payload,
    thd_hook, thd_payload] (docs/controllers.md, "TDE-LQR").

    Parameters
    ----------
    config : TdeLqrConfig, optional
        Weights and options (default TdeLqrConfig()); the gains are computed from the nominal
        model at construction.

    Raises
    ------
    ValueError
        If config is not a TdeLqrConfig, or no stabilising LQR gain exists for it.
    """

    def __init__(self, config: TdeLqrConfig = ...) -> None: ...
    @property
    def config(self) -> TdeLqrConfig:
        """The configuration (TdeLqrConfig)."""
    @property
    def gain(self) -> FloatArray:
        """State-feedback gains K, shape (2, 6): rows x, y; columns the entries of z (see TdeLqrConfig.Q)."""
    def update(self, q: ArrayLike, qd: ArrayLike, t: float) -> Dict[str, Any]:
        """Compute the force of one control sample.

        Call it once every period T with the sample's time; samples that never arrive are
        accounted for from the time stamps. An invalid sample (non-finite, outside the plausibility bounds, time not increasing)
        is handled by the fault policy (status and fault), never raised.

        Parameters
        ----------
        q : array_like, shape (6,)
            Measured coordinates [x, y, th1, th2, th3, th4] [m, m, rad, rad, rad, rad].
        qd : array_like, shape (6,)
            Measured rates [m/s, m/s, rad/s, rad/s, rad/s, rad/s].
        t : float
            Sample time [s].

        Returns
        -------
        dict
            force : numpy.ndarray, shape (2,)
                Command to apply, [Fx, Fy] [N] (after the actuator limit).
            unclipped : numpy.ndarray, shape (2,)
                The law's command before the actuator limit [N].
            s : numpy.ndarray, shape (2,)
                The outer loop's correction K z, logged in place of a surface [m/s^2].
            e : numpy.ndarray, shape (2,)
                Tracking error q_a - q_r, as e_a [m].
            e_a : numpy.ndarray, shape (2,)
                Tracking error q_a - q_r [m].
            f_hat : numpy.ndarray, shape (2,)
                Lumped-term estimate f_hat = F(t - T) - M_const qdd_a(t - T) (eq. 12) [N].
            qdd_est : numpy.ndarray, shape (6,)
                Acceleration estimate of the TDE buffer [m/s^2, m/s^2, rad/s^2 x 4].
            status : ControlStatus
                OK, SATURATED, HOLDING_FORCE or FAULT.
            fault : MeasurementFault
                Why the sample was rejected (NONE if it was accepted).

        Raises
        ------
        ValueError
            If q or qd does not have shape (6,), or t is not a real number.
        """

class Disturbance:
    """External disturbance D(t) of eq. 2, immutable.

    D has 6 entries, like q: forces on x, y [N] and generalised torques on th1 .. th4 [N m]. Build
    one with the static constructors none(), harmonic(), white_noise(), table() or
    paper_harmonic() (Table 1); there is no public constructor.
    """

    @staticmethod
    def none() -> Disturbance:
        """Return the zero disturbance.

        Returns
        -------
        Disturbance
            D(t) = 0, kind 'none'.
        """
    @staticmethod
    def harmonic(amplitude: ArrayLike, omega: ArrayLike, phase: ArrayLike) -> Disturbance:
        """Return a harmonic disturbance D_i = amplitude_i sin(omega_i t + phase_i).

        Parameters
        ----------
        amplitude : array_like, shape (6,)
            Amplitudes [N, N, N m, N m, N m, N m], finite.
        omega : array_like, shape (6,)
            Angular frequencies [rad/s], finite.
        phase : array_like, shape (6,)
            Phases [rad], finite.

        Returns
        -------
        Disturbance
            Kind 'harmonic'.

        Raises
        ------
        ValueError
            If an argument does not have shape (6,) or has a non-finite entry (the message names it).
        """
    @staticmethod
    def white_noise(stddev: ArrayLike, seed: int, hold_period: float = 0.002) -> Disturbance:
        """Return Gaussian white noise, a new value every hold_period.

        The value of hold interval k = floor(t / hold_period) is N(0, stddev_i^2) from a seeded
        counter-based generator: the same seed gives the same numbers on every platform.

        Parameters
        ----------
        stddev : array_like, shape (6,)
            Standard deviation per coordinate [N, N, N m, N m, N m, N m], each >= 0 and finite.
        seed : int
            Seed of the generator, in [0, 2**64).
        hold_period : float, optional
            Hold time [s], > 0 (default 0.002); the simulator requires it to equal the control period T.

        Returns
        -------
        Disturbance
            Kind 'white_noise'.

        Raises
        ------
        ValueError
            If an argument has the wrong type, shape or range (the message names it).
        """
    @staticmethod
    def table(times: Sequence[float], values: ArrayLike) -> Disturbance:
        """Return a sampled disturbance, linearly interpolated and held beyond the ends.

        Parameters
        ----------
        times : sequence of float, shape (n,)
            Sample times [s], strictly increasing and finite, n >= 1.
        values : array_like, shape (n, 6)
            D at those times [N, N, N m, N m, N m, N m], finite.

        Returns
        -------
        Disturbance
            Kind 'table'.

        Raises
        ------
        ValueError
            If times is not 1-D, values does not have shape (len(times), 6), times is empty or not
            increasing, or an entry is not finite (the message names the argument).
        """
    @staticmethod
    def paper_harmonic() -> Disturbance:
        """Return the harmonic disturbance of Table 1 of the paper.

        Returns
        -------
        Disturbance
            D = [8 sin(105 pi t + pi/6), 8 sin(85 pi t + 2 pi/3), 0.4 sin(85 pi t), 0.4 sin(85 pi t),
            0.4 sin(100 pi t), 0.4 sin(100 pi t)] [N, N, N m, N m, N m, N m].
        """
    def at(self, t: float) -> FloatArray:
        """Evaluate D at one time.

        Parameters
        ----------
        t : float
            Time [s].

        Returns
        -------
        numpy.ndarray, shape (6,)
            D(t) [N, N, N m, N m, N m, N m].

        Raises
        ------
        ValueError
            If t is not a real number.
        """
    def sample(self, times: ArrayLike) -> FloatArray:
        """Evaluate D at many times.

        Parameters
        ----------
        times : array_like, shape (n,)
            Times [s] (an array of another shape is read in C order).

        Returns
        -------
        numpy.ndarray, shape (n, 6)
            D at each time [N, N, N m, N m, N m, N m].

        Raises
        ------
        ValueError
            If times is not an array of numbers.
        """
    def to_dict(self) -> Dict[str, Any]:
        """Return all fields as a dict (also the pickle state).

        Returns
        -------
        dict
            kind (str), amplitude, omega, phase, stddev (numpy.ndarray, shape (6,)), seed (int),
            hold_period (float), times (list of float, n) and values (list of float, 6 n, row by row).
        """
    @property
    def kind(self) -> str:
        """Which constructor built it: 'none', 'harmonic', 'white_noise' or 'table'."""
    @property
    def seed(self) -> int:
        """Seed of the white noise (0 for other kinds)."""
    @property
    def stddev(self) -> FloatArray:
        """Standard deviations of the white noise [N, N, N m, N m, N m, N m], shape (6,)."""
    @property
    def amplitude(self) -> FloatArray:
        """Harmonic amplitudes [N, N, N m, N m, N m, N m], shape (6,)."""
    @property
    def omega(self) -> FloatArray:
        """Harmonic angular frequencies [rad/s], shape (6,)."""
    @property
    def phase(self) -> FloatArray:
        """Harmonic phases [rad], shape (6,)."""
    @property
    def hold_period(self) -> float:
        """Hold time of the white noise [s]."""

def _simulate(
    plant: CraneParams,
    q0: ArrayLike,
    qd0: ArrayLike,
    duration: float,
    T: float,
    substeps: int,
    disturbance: Disturbance,
    controller: Controller,
    divergence_angle: float = 1.5707963267948966,
) -> Dict[str, Any]:
    """Run the closed loop in C++ (GIL released); use antisway.simulate() instead.

    The controller is reset and then sampled at t_k = k T; the plant is integrated by RK4 with
    substeps steps per period, the force held over each period.

    Parameters
    ----------
    plant : CraneParams
        The true plant (may differ from the controller's nominal one).
    q0 : array_like, shape (6,)
        Initial coordinates [m, m, rad, rad, rad, rad], finite; angles below divergence_angle.
    qd0 : array_like, shape (6,)
        Initial rates [m/s, m/s, rad/s, rad/s, rad/s, rad/s], finite.
    duration : float
        Simulated time [s], > 0, at most 1e9 T.
    T : float
        Control period [s], > 0; must equal the controller's period.
    substeps : int
        RK4 steps per control period, in [1, 100000].
    disturbance : Disturbance
        D(t); white noise must have hold_period equal to T.
    controller : Controller
        AsmcTde, SmcSac or TdeLqr.
    divergence_angle : float, optional
        The run stops when an angle exceeds this [rad], in (0, pi/2] (default pi/2).

    Returns
    -------
    dict
        arrays : dict of numpy.ndarray
            One row per control sample k: t (n,) [s]; q, qd (n, 6); q_ref, qd_ref, qdd_ref, force,
            s, e, f_hat (n, 2); disturbance (n, 6), D(t_k); qdd (n, 6), the true plant acceleration
            under F_k; status, fault (n,), uint8 codes of ControlStatus and MeasurementFault.
        samples : int
            Rows written (fewer than the arrays hold if the run stopped early).
        status : SimulationStatus
            How the run ended.
        reason : str
            Why it stopped early (empty when completed).
        t_end : float
            Time of the last row [s].
        faulty_samples : int
            Rows whose controller status was neither OK nor SATURATED.
        saturated_samples : int
            Rows whose force was clipped.

    Raises
    ------
    ValueError
        If an argument has the wrong type or value (the message names it) or the configuration is
        inconsistent (T differs from the controller's period, noise hold period, initial angles).
    """
