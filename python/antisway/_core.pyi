"""Type stubs of ``antisway._core``, the pybind11 module of the C++ core.

Hand-written against bindings/*.cpp; tests/python/test_docstrings.py checks that every public
name of the runtime module is declared here (and nothing else), and that the docstrings follow
the numpydoc rule of the package.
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
    """Outcome of a dynamics evaluation or plant step."""

    OK = 0
    SINGULAR_MASS_MATRIX = 1
    NON_FINITE = 2
    INVALID_STEP = 3

class ControlStatus(enum.IntEnum):
    """Result of one controller update (ordered by severity)."""

    OK = 0
    SATURATED = 1
    HOLDING_FORCE = 2
    FAULT = 3

class MeasurementFault(enum.IntEnum):
    """Why a sample was rejected (``NONE`` if it was accepted)."""

    NONE = 0
    NON_FINITE = 1
    OUT_OF_RANGE = 2
    TIME_NOT_INCREASING = 3
    NON_FINITE_FORCE = 4
    MODEL_SINGULAR = 5
    LATCHED = 6

class SimulationStatus(enum.IntEnum):
    """How a closed-loop run ended."""

    COMPLETED = 0
    DIVERGED = 1
    PLANT_FAILURE = 2

class CraneParams:
    """Physical parameters of the 6-DOF crane, immutable.

    Parameters
    ----------
    **overrides : float
        Any of M1, M2, m1, m2, l1, l2, g, f_rx, eps_x, k_rx, f_ry, eps_y, k_ry, d_x, d_y,
        d_1, d_2, d_3, d_4. Defaults: Table 1 of the paper plus the assumed friction and
        damping of docs/model.md.

    Raises
    ------
    ValueError
        A value out of range; the message names the field.
    TypeError
        An unknown keyword.
    """

    def __init__(self, **overrides: float) -> None: ...
    def replace(self, **overrides: float) -> CraneParams:
        """A copy with the given fields changed.

        Parameters
        ----------
        **overrides : float
            Fields to change (validated like the constructor).

        Returns
        -------
        CraneParams
            The new parameters.
        """
    def to_dict(self) -> Dict[str, float]:
        """All fields.

        Returns
        -------
        dict
            Field name to value, in declaration order.
        """
    @staticmethod
    def field_names() -> List[str]:
        """Names of all fields.

        Returns
        -------
        list of str
            In declaration order.
        """
    def __eq__(self, other: object) -> bool: ...
    __hash__: None  # type: ignore[assignment]
    @property
    def M1(self) -> float:
        """Mass moving in x (the trolley) [kg]."""
    @property
    def M2(self) -> float:
        """Mass moving in y [kg]."""
    @property
    def m1(self) -> float:
        """Hook mass [kg]."""
    @property
    def m2(self) -> float:
        """Payload mass [kg]."""
    @property
    def l1(self) -> float:
        """Hook cable length [m]."""
    @property
    def l2(self) -> float:
        """Payload rigging length [m]."""
    @property
    def g(self) -> float:
        """Gravitational acceleration [m/s^2]."""
    @property
    def f_rx(self) -> float:
        """Static friction level, x [N]."""
    @property
    def eps_x(self) -> float:
        """Velocity scale of the tanh friction, x [m/s]."""
    @property
    def k_rx(self) -> float:
        """Quadratic drag, x [N s^2/m^2]."""
    @property
    def f_ry(self) -> float:
        """Static friction level, y [N]."""
    @property
    def eps_y(self) -> float:
        """Velocity scale of the tanh friction, y [m/s]."""
    @property
    def k_ry(self) -> float:
        """Quadratic drag, y [N s^2/m^2]."""
    @property
    def d_x(self) -> float:
        """Trolley air resistance, x [N s/m]."""
    @property
    def d_y(self) -> float:
        """Trolley air resistance, y [N s/m]."""
    @property
    def d_1(self) -> float:
        """Air resistance of th1 [N m s/rad]."""
    @property
    def d_2(self) -> float:
        """Air resistance of th2 [N m s/rad]."""
    @property
    def d_3(self) -> float:
        """Air resistance of th3 [N m s/rad]."""
    @property
    def d_4(self) -> float:
        """Air resistance of th4 [N m s/rad]."""

def mass_matrix(params: CraneParams, q: ArrayLike) -> FloatArray:
    """Inertia matrix M(q).

    Parameters
    ----------
    params : CraneParams
        The crane.
    q : array_like, shape (6,)
        Coordinates ``[x, y, th1, th2, th3, th4]``.

    Returns
    -------
    numpy.ndarray, shape (6, 6)
        Symmetric positive definite for ``|th2|, |th4| < pi/2``.
    """

def coriolis(params: CraneParams, q: ArrayLike, qd: ArrayLike) -> FloatArray:
    """Coriolis and centrifugal vector ``c = C(q, qd) qd``.

    Parameters
    ----------
    params : CraneParams
        The crane.
    q, qd : array_like, shape (6,)
        Coordinates and rates.

    Returns
    -------
    numpy.ndarray, shape (6,)
        The vector c.
    """

def gravity(params: CraneParams, q: ArrayLike) -> FloatArray:
    """Gravity vector G(q).

    Parameters
    ----------
    params : CraneParams
        The crane.
    q : array_like, shape (6,)
        Coordinates.

    Returns
    -------
    numpy.ndarray, shape (6,)
        ``dV/dq``.
    """

def resistance(params: CraneParams, qd: ArrayLike) -> FloatArray:
    """Friction and air resistance ``U_f(qd)`` (eq. 1-2).

    Parameters
    ----------
    params : CraneParams
        The crane.
    qd : array_like, shape (6,)
        Rates.

    Returns
    -------
    numpy.ndarray, shape (6,)
        ``U_f``.
    """

def forward_dynamics(
    params: CraneParams, q: ArrayLike, qd: ArrayLike, force: ArrayLike, disturbance: Optional[ArrayLike] = None
) -> FloatArray:
    """Accelerations ``qdd = M^-1 (F - c - G - D - U_f)``.

    Parameters
    ----------
    params : CraneParams
        The crane.
    q, qd : array_like, shape (6,)
        Coordinates and rates.
    force : array_like, shape (2,)
        ``[Fx, Fy]`` [N].
    disturbance : array_like, shape (6,), optional
        D (default zero).

    Returns
    -------
    numpy.ndarray, shape (6,)
        qdd.

    Raises
    ------
    ValueError
        A wrong shape or non-finite input (naming the argument), or a singular mass matrix.
    """

def total_energy(params: CraneParams, q: ArrayLike, qd: ArrayLike) -> float:
    """Kinetic plus potential energy.

    Parameters
    ----------
    params : CraneParams
        The crane.
    q, qd : array_like, shape (6,)
        Coordinates and rates.

    Returns
    -------
    float
        E [J].
    """

def potential_energy(params: CraneParams, q: ArrayLike) -> float:
    """Potential energy, zero at the trolley plane.

    Parameters
    ----------
    params : CraneParams
        The crane.
    q : array_like, shape (6,)
        Coordinates.

    Returns
    -------
    float
        V [J].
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
        ``-(m1 + m2) g l1 - m2 g l2`` [J].
    """

def zero_dynamics_matrix(params: CraneParams, l1n: Optional[float] = None, l2n: Optional[float] = None) -> FloatArray:
    """The 8x8 matrix B of eq. 16-20: swing dynamics on the sliding surface, linearised at rest.

    Parameters
    ----------
    params : CraneParams
        The true plant.
    l1n, l2n : float, optional
        The controller's nominal lengths in ``K_u`` (default: the plant's).

    Returns
    -------
    numpy.ndarray, shape (8, 8)
        ``B = [[0, I], [-H_a K_G, -H_a d]]`` for ``z = [q_u, qd_u]``.
    """

def pendulum_axis_model(params: CraneParams) -> Tuple[FloatArray, FloatArray]:
    """Linearised swing of one axis at rest driven by the trolley acceleration.

    Parameters
    ----------
    params : CraneParams
        The crane.

    Returns
    -------
    tuple of numpy.ndarray
        ``(A, B)``, shapes (6, 6) and (6,), for ``z = [e_a, ed_a, th_hook, th_payload,
        thd_hook, thd_payload]``.
    """

class Plant:
    """The simulated crane: parameters, state and time, advanced by fixed-step RK4.

    Parameters
    ----------
    params : CraneParams
        The crane.
    q0, qd0 : array_like, shape (6,)
        Initial coordinates and rates.

    Raises
    ------
    ValueError
        A wrong shape or non-finite entry; the message names q0 or qd0.
    """

    def __init__(self, params: CraneParams, q0: ArrayLike, qd0: ArrayLike) -> None: ...
    def step(self, force: ArrayLike, disturbance: Optional[ArrayLike] = None, dt: float = 1e-4) -> None:
        """Advance by ``dt`` with force and disturbance held.

        Parameters
        ----------
        force : array_like, shape (2,)
            ``[Fx, Fy]`` [N].
        disturbance : array_like, shape (6,), optional
            D (default zero).
        dt : float, optional
            Step [s], > 0.

        Raises
        ------
        ValueError
            Invalid input or a failed step (the state is unchanged).
        """
    def energy(self) -> float:
        """Total mechanical energy of the current state.

        Returns
        -------
        float
            E [J].
        """
    @property
    def q(self) -> FloatArray:
        """Coordinates, shape (6,)."""
    @property
    def qd(self) -> FloatArray:
        """Rates, shape (6,)."""
    @property
    def t(self) -> float:
        """Time [s]."""
    @property
    def params(self) -> CraneParams:
        """The crane's parameters."""

class QuinticReference:
    """Quintic rest-to-rest reference per trolley axis (eq. 23-24).

    Parameters
    ----------
    start, goal : array_like, shape (2,)
        Start and goal positions [m].
    duration : array_like, shape (2,)
        Travel times T_x, T_y [s], > 0.
    """

    def __init__(self, start: ArrayLike = ..., goal: ArrayLike = ..., duration: ArrayLike = ...) -> None: ...
    def sample(self, t: float) -> Tuple[FloatArray, FloatArray, FloatArray]:
        """The reference at one time.

        Parameters
        ----------
        t : float
            Time [s].

        Returns
        -------
        tuple of numpy.ndarray
            Position, velocity and acceleration, each shape (2,).
        """
    @property
    def start(self) -> FloatArray:
        """Start position [m], shape (2,)."""
    @property
    def goal(self) -> FloatArray:
        """Goal position [m], shape (2,)."""
    @property
    def duration(self) -> FloatArray:
        """Travel times T_x, T_y [s], shape (2,)."""

class SlidingModeConfig:
    """Gains and options of the sliding-mode controllers, immutable.

    Parameters
    ----------
    **overrides
        Gamma, M_const, Lambda, K, boundary_layer, max_force (2 numbers each); T (float);
        switching ('sign' | 'saturation'); acceleration ('velocity_difference' |
        'position_second_difference'); max_abs_position, max_abs_angle, max_abs_velocity,
        max_abs_rate (float); max_hold_samples (int); reference (QuinticReference); nominal
        (CraneParams). Defaults: Table 1's ASMC-TDE gains.

    Raises
    ------
    ValueError
        A value out of range; the message names the field.
    TypeError
        An unknown keyword.
    """

    def __init__(self, **overrides: Any) -> None: ...
    @staticmethod
    def asmc_tde_defaults(**overrides: Any) -> SlidingModeConfig:
        """Table 1's ASMC-TDE gains.

        Parameters
        ----------
        **overrides
            Fields to change.

        Returns
        -------
        SlidingModeConfig
            The configuration.
        """
    @staticmethod
    def smc_sac_defaults(**overrides: Any) -> SlidingModeConfig:
        """The SMC-SAC baseline's gains (Lambda_s = diag(10, 13), K_s = diag(5, 10)).

        Parameters
        ----------
        **overrides
            Fields to change.

        Returns
        -------
        SlidingModeConfig
            The configuration.
        """
    def replace(self, **overrides: Any) -> SlidingModeConfig:
        """A copy with the given fields changed.

        Parameters
        ----------
        **overrides
            Fields to change (validated like the constructor).

        Returns
        -------
        SlidingModeConfig
            The new configuration.
        """
    def to_dict(self) -> Dict[str, Any]:
        """All fields.

        Returns
        -------
        dict
            Field name to value.
        """
    @property
    def Gamma(self) -> FloatArray:
        """Sliding surface matrix (diagonal), shape (2,)."""
    @property
    def M_const(self) -> FloatArray:
        """Nominal mass matrix (diagonal), shape (2,)."""
    @property
    def Lambda(self) -> FloatArray:
        """Switching gain (diagonal), shape (2,)."""
    @property
    def K(self) -> FloatArray:
        """Linear gain (diagonal), shape (2,)."""
    @property
    def boundary_layer(self) -> FloatArray:
        """Boundary-layer width of the saturation switching, shape (2,)."""
    @property
    def T(self) -> float:
        """Sampling period [s]."""
    @property
    def switching(self) -> str:
        """'sign' or 'saturation'."""
    @property
    def acceleration(self) -> str:
        """How the TDE buffer estimates accelerations."""
    @property
    def max_force(self) -> FloatArray:
        """Actuator limit per axis [N] (inf: none), shape (2,)."""
    @property
    def max_abs_position(self) -> float:
        """Plausibility bound on |x|, |y| [m]."""
    @property
    def max_abs_angle(self) -> float:
        """Plausibility bound on the angles [rad]."""
    @property
    def max_abs_velocity(self) -> float:
        """Plausibility bound on the trolley velocity [m/s]."""
    @property
    def max_abs_rate(self) -> float:
        """Plausibility bound on the angular rates [rad/s]."""
    @property
    def max_hold_samples(self) -> int:
        """Invalid samples bridged by holding the force before the fault latches."""
    @property
    def reference(self) -> QuinticReference:
        """The trolley reference."""
    @property
    def nominal(self) -> CraneParams:
        """The controller's nominal plant."""

class TdeLqrConfig:
    """Configuration of the TDE-LQR swing-damping controller, immutable.

    Parameters
    ----------
    **overrides
        Q (6 weights), R (float), T, M_const, acceleration, max_force, the fault-policy
        fields, reference, nominal: as for SlidingModeConfig.

    Raises
    ------
    ValueError
        A value out of range; the message names the field.
    TypeError
        An unknown keyword.
    """

    def __init__(self, **overrides: Any) -> None: ...
    def replace(self, **overrides: Any) -> TdeLqrConfig:
        """A copy with the given fields changed.

        Parameters
        ----------
        **overrides
            Fields to change (validated like the constructor).

        Returns
        -------
        TdeLqrConfig
            The new configuration.
        """
    def to_dict(self) -> Dict[str, Any]:
        """All fields.

        Returns
        -------
        dict
            Field name to value.
        """
    @property
    def Q(self) -> FloatArray:
        """State weights on [e_a, ed_a, th_hook, th_payload, thd_hook, thd_payload], shape (6,)."""
    @property
    def R(self) -> float:
        """Weight on the commanded acceleration."""
    @property
    def T(self) -> float:
        """Sampling period [s]."""
    @property
    def M_const(self) -> FloatArray:
        """Nominal mass matrix (diagonal), shape (2,)."""
    @property
    def acceleration(self) -> str:
        """How the TDE buffer estimates accelerations."""
    @property
    def max_force(self) -> FloatArray:
        """Actuator limit per axis [N], shape (2,)."""
    @property
    def max_abs_position(self) -> float:
        """Plausibility bound on |x|, |y| [m]."""
    @property
    def max_abs_angle(self) -> float:
        """Plausibility bound on the angles [rad]."""
    @property
    def max_abs_velocity(self) -> float:
        """Plausibility bound on the trolley velocity [m/s]."""
    @property
    def max_abs_rate(self) -> float:
        """Plausibility bound on the angular rates [rad/s]."""
    @property
    def max_hold_samples(self) -> int:
        """Invalid samples bridged by holding the force."""
    @property
    def reference(self) -> QuinticReference:
        """The trolley reference."""
    @property
    def nominal(self) -> CraneParams:
        """The controller's nominal plant."""

class Controller:
    """Real-time controller interface (noexcept, allocation-free update)."""

    @property
    def name(self) -> str:
        """Controller name, e.g. 'asmc_tde'."""
    @property
    def period(self) -> float:
        """Sampling period T the controller was designed for [s]."""
    def reset(self) -> None:
        """Clear the history and a latched fault."""

class AsmcTde(Controller):
    """ASMC-TDE controller of the paper (eq. 7-12).

    Parameters
    ----------
    config : SlidingModeConfig, optional
        Defaults to Table 1's gains.
    """

    def __init__(self, config: SlidingModeConfig = ...) -> None: ...
    @property
    def config(self) -> SlidingModeConfig:
        """The configuration."""
    def update(self, q: ArrayLike, qd: ArrayLike, t: float) -> Dict[str, Any]:
        """One control sample.

        Parameters
        ----------
        q, qd : array_like, shape (6,)
            Measured coordinates and rates.
        t : float
            Sample time [s].

        Returns
        -------
        dict
            force, unclipped, s, e, e_a, f_hat, qdd_est, status, fault.
        """

class SmcSac(Controller):
    """SMC-SAC baseline (eq. 25) in one of its two readings.

    Parameters
    ----------
    reading : {'model', 'plain'}
        'model': f_a from the nominal model; 'plain': f_a = 0.
    config : SlidingModeConfig, optional
        Defaults to the baseline's gains.
    """

    def __init__(self, reading: str = "model", config: SlidingModeConfig = ...) -> None: ...
    @property
    def config(self) -> SlidingModeConfig:
        """The configuration."""
    @property
    def reading(self) -> str:
        """'model' or 'plain'."""
    def update(self, q: ArrayLike, qd: ArrayLike, t: float) -> Dict[str, Any]:
        """One control sample.

        Parameters
        ----------
        q, qd : array_like, shape (6,)
            Measured coordinates and rates.
        t : float
            Sample time [s].

        Returns
        -------
        dict
            force, unclipped, s, e, e_a, f_hat, qdd_est, status, fault.
        """

class TdeLqr(Controller):
    """TDE-LQR: the TDE inner loop of ASMC-TDE with an LQR outer loop on error and swing.

    Parameters
    ----------
    config : TdeLqrConfig, optional
        Weights and options; the gains come from the nominal model at construction.
    """

    def __init__(self, config: TdeLqrConfig = ...) -> None: ...
    @property
    def config(self) -> TdeLqrConfig:
        """The configuration."""
    @property
    def gain(self) -> FloatArray:
        """State-feedback gains, shape (2, 6)."""
    def update(self, q: ArrayLike, qd: ArrayLike, t: float) -> Dict[str, Any]:
        """One control sample.

        Parameters
        ----------
        q, qd : array_like, shape (6,)
            Measured coordinates and rates.
        t : float
            Sample time [s].

        Returns
        -------
        dict
            force, unclipped, s, e, e_a, f_hat, qdd_est, status, fault.
        """

class Disturbance:
    """External disturbance D(t) of eq. 2 (Fx, Fy [N] and four angle torques [N m]).

    Built with the static constructors; there is no public ``__init__``.
    """

    @staticmethod
    def none() -> Disturbance:
        """No disturbance.

        Returns
        -------
        Disturbance
            D = 0.
        """
    @staticmethod
    def harmonic(amplitude: ArrayLike, omega: ArrayLike, phase: ArrayLike) -> Disturbance:
        """``D_i = amplitude_i sin(omega_i t + phase_i)``.

        Parameters
        ----------
        amplitude, omega, phase : array_like, shape (6,)
            Amplitudes, angular frequencies [rad/s] and phases [rad].

        Returns
        -------
        Disturbance
            The harmonic disturbance.
        """
    @staticmethod
    def white_noise(stddev: ArrayLike, seed: int, hold_period: float = 0.002) -> Disturbance:
        """Gaussian white noise, a new value every ``hold_period``.

        Parameters
        ----------
        stddev : array_like, shape (6,)
            Standard deviation per coordinate, >= 0.
        seed : int
            Seed of the counter-based generator (same numbers on every platform).
        hold_period : float, optional
            Hold time [s]; the simulator requires it to equal T.

        Returns
        -------
        Disturbance
            The noise.
        """
    @staticmethod
    def table(times: Sequence[float], values: ArrayLike) -> Disturbance:
        """Linear interpolation of sampled values, held beyond the ends.

        Parameters
        ----------
        times : sequence of float, shape (n,)
            Increasing times [s].
        values : array_like, shape (n, 6)
            D at those times.

        Returns
        -------
        Disturbance
            The table disturbance.
        """
    @staticmethod
    def paper_harmonic() -> Disturbance:
        """The harmonic disturbance of Table 1.

        Returns
        -------
        Disturbance
            8 sin(105 pi t + pi/6), 8 sin(85 pi t + 2 pi/3), 0.4 sin(85 pi t) (x2),
            0.4 sin(100 pi t) (x2).
        """
    def at(self, t: float) -> FloatArray:
        """D at one time.

        Parameters
        ----------
        t : float
            Time [s].

        Returns
        -------
        numpy.ndarray, shape (6,)
            D(t).
        """
    def sample(self, times: ArrayLike) -> FloatArray:
        """D at many times.

        Parameters
        ----------
        times : array_like, shape (n,)
            Times [s].

        Returns
        -------
        numpy.ndarray, shape (n, 6)
            D at each time.
        """
    def to_dict(self) -> Dict[str, Any]:
        """All fields (kind, amplitude, omega, phase, stddev, seed, hold_period, times, values).

        Returns
        -------
        dict
            The state (also the pickle state).
        """
    @property
    def kind(self) -> str:
        """'none', 'harmonic', 'white_noise' or 'table'."""
    @property
    def seed(self) -> int:
        """Noise seed."""
    @property
    def stddev(self) -> FloatArray:
        """Noise standard deviations, shape (6,)."""
    @property
    def amplitude(self) -> FloatArray:
        """Harmonic amplitudes, shape (6,)."""
    @property
    def omega(self) -> FloatArray:
        """Harmonic angular frequencies [rad/s], shape (6,)."""
    @property
    def phase(self) -> FloatArray:
        """Harmonic phases [rad], shape (6,)."""
    @property
    def hold_period(self) -> float:
        """Noise hold time [s]."""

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
    """Run the closed loop in C++ with the GIL released (use ``antisway.simulate``).

    Parameters
    ----------
    plant : CraneParams
        The true plant.
    q0, qd0 : array_like, shape (6,)
        Initial state.
    duration, T : float
        Simulated time and control period [s].
    substeps : int
        RK4 steps per control period.
    disturbance : Disturbance
        D(t).
    controller : Controller
        Reset first; its period must equal T.
    divergence_angle : float, optional
        Stop when an angle exceeds this [rad].

    Returns
    -------
    dict
        ``arrays`` (t, q, qd, q_ref, qd_ref, qdd_ref, force, s, e, f_hat, disturbance, qdd,
        status, fault), ``samples``, ``status``, ``reason``, ``t_end``, ``faulty_samples``,
        ``saturated_samples``.
    """
