"""
C++ core of antisway: crane dynamics, controllers and the closed-loop simulator.
"""
from __future__ import annotations
import collections.abc
import enum
import numpy
import numpy.typing
import typing
__all__: list[str] = ['ActuatorConfig', 'ActuatorLimit', 'AsmcTde', 'BrakeState', 'ConfigError', 'ControlOutput', 'ControlStatus', 'Controller', 'ControllerDesign', 'CraneParams', 'CranePreset', 'DesignRule', 'Disturbance', 'DynamicsStatus', 'EnvelopeConfig', 'EnvelopePhase', 'EnvelopePlan', 'EnvelopePlanner', 'EnvelopeResult', 'EnvelopeSample', 'EnvelopeZone', 'Estimate', 'EstimatorConfig', 'EstimatorStatus', 'FaultPolicy', 'HoistDrive', 'HoistDriveConfig', 'HoistLimits', 'HoistLoopConfig', 'HoistParams', 'HoistReference', 'HoistReferenceResult', 'HoistSample', 'McError', 'McMoveAbsolute', 'McMoveVelocity', 'McOutputs', 'McStop', 'MeasurementFault', 'MotionAxis', 'Move', 'OnlineReference', 'OperatorCommand', 'OperatorConfig', 'Plant', 'QuinticReference', 'RealtimeLoopConfig', 'ReferenceConfig', 'ReferenceLimits', 'ReferenceResult', 'ReferenceSample', 'RunLog', 'SensorConfig', 'ShapedAsmcTde', 'ShapedPd', 'ShapedPdConfig', 'ShaperConfig', 'SimulationConfig', 'SimulationHoist', 'SimulationStatus', 'SimulationSummary', 'SlidingModeConfig', 'SmcSac', 'State', 'StateEstimator', 'StopPrediction', 'SwayFilter', 'SwayFilterConfig', 'SwayFilterController', 'SwayFilterControllerConfig', 'SwayFilterOutput', 'SwayFilterStatus', 'TdeLqr', 'TdeLqrConfig', 'actuator_preset', 'actuator_preset_names', 'braking_distance', 'braking_time', 'care_residual', 'controlled_stop', 'coriolis', 'crane_actuator_preset', 'crane_hoist_drive_preset', 'crane_preset', 'crane_preset_names', 'crane_sensor_preset', 'dare_residual', 'design_controllers', 'disturbance_keys', 'forward_dynamics', 'gravity', 'hoist_coriolis', 'hoist_drive_preset', 'hoist_drive_preset_names', 'hoist_forward_dynamics', 'hoist_gravity', 'hoist_mass_matrix', 'hoist_resistance', 'hoist_total_energy', 'limits', 'log_signals', 'mass_matrix', 'minimum_potential_energy', 'pendulum_axis_model', 'pendulum_modes', 'potential_energy', 'predict_stop', 'residual_vibration', 'resistance', 'sensor_preset', 'sensor_preset_names', 'slow_swing_frequency', 'solve_care', 'solve_dare', 'swing_modes', 'tde_lqr_axis_model', 'tde_lqr_period_scale', 'total_energy', 'with_designed_noise', 'with_scaled_losses', 'zero_dynamics_matrix', 'zero_order_hold']
class ConfigError(ValueError):
    """
    A configuration value out of range, of the wrong type, or an unknown field.
    
    Raised by the keyword constructors and replace() of every configuration class and by the
    constructors that take a configuration (the controllers, OnlineReference, _simulate). It is
    a ValueError whose message states the rule, e.g. "CraneParams.m1 must be > 0 and finite
    (got -1)".
    
    Parameters
    ----------
    message : str
        The message.
    owner : str, optional
        The configuration type, e.g. 'CraneParams' (default '').
    field : str, optional
        The field, with the component for a vector, e.g. 'Gamma[1]' (default '').
    value : float, optional
        The offending value; NaN when it is not a number (default NaN).
    rule : str, optional
        What the field allows, e.g. '> 0 and finite' (default '').
    
    Attributes
    ----------
    owner, field, value, rule
        As given.
    """
    def __init__(self, message: str, owner: str = '', field: str = '', value: float = ..., rule: str = '') -> None:
        ...
    def __reduce__(self):
        ...
class State:
    """
    The state of the plant: coordinates [x, y, th1, th2, th3, th4] and their rates.
    
    The initial state of a run (SimulationConfig.initial); the simulator checks its
    positions and angles against the run's limits.
    
    An immutable value: replace() returns a changed copy; every field is also a read-only
    property (see there for its unit and range).
    
    Parameters
    ----------
    q : array_like, shape (6,), optional
        Coordinates [x, y, th1, th2, th3, th4] [m, m, rad x 4]; range: each finite; default: [0.0,
        0.0, 0.0, 0.0, 0.0, 0.0].
    qd : array_like, shape (6,), optional
        Rates of the coordinates [m/s, m/s, rad/s x 4]; range: each finite; default: [0.0, 0.0, 0.0,
        0.0, 0.0, 0.0].
    
    Raises
    ------
    ConfigError
        If a value is out of range or of the wrong type, or for an unknown keyword; its owner,
        field, value and rule say which (e.g. owner 'CraneParams', field 'm1', rule '> 0 and
        finite').
    """
    __hash__: typing.ClassVar[None] = None
    @staticmethod
    def field_names() -> list:
        """
        Return the names of every keyword: the fields of the table, then the other members.
        
        Returns
        -------
        list of str
            The keywords of the constructor, in the order of to_dict().
        """
    @staticmethod
    def fields() -> list:
        """
        Return the field table of this configuration.
        
        Returns
        -------
        list of dict
            One dict per field, in order: name, unit, doc, kind ('real', 'integer', 'choice' or
            'flag'), size (components), default, rule (as an error states it), lo, hi, lo_closed,
            hi_closed, allow_inf (the allowed range of every component) and choices (names, for a
            choice). The members beyond the table are listed by members().
        """
    @staticmethod
    def from_dict(data: typing.Any) -> State:
        """
        Build the configuration from plain data (what tomllib or to_dict(deep=True) gives).
        
        Every key is a field or a child of this configuration; a nested table or a list of tables is
        read the same way, from the defaults of its type. The keys not given keep the defaults.
        
        Parameters
        ----------
        data : dict
            Field and child names to values: numbers, booleans, strings (a choice), lists (a vector,
            a list of records) and dicts (a nested configuration).
        
        Returns
        -------
        State
            The configuration, checked as the constructor checks it.
        
        Raises
        ------
        ConfigError
            Naming the full path of the bad value, e.g. "reference.moves[1].duration[0]: must be > 0 and finite
            (got 0)", or of an unknown key with the closest known one, e.g. "plant.m22: unknown key;
            did you mean m2?" (its field is the path).
        """
    @staticmethod
    def members() -> list:
        """
        Return the members beyond the field table (nested configurations and the like).
        
        Returns
        -------
        list of dict
            One dict per member: name, type (numpydoc type) and doc.
        """
    def __eq__(self, arg0: typing.Any) -> typing.Any:
        ...
    def __getstate__(self) -> dict:
        ...
    def __init__(self, *, q: numpy.typing.ArrayLike = ..., qd: numpy.typing.ArrayLike = ...) -> None:
        """
        Build the configuration from keyword fields.
        
        Parameters
        ----------
        **kwargs
            Any of the fields (see the class docstring); the others keep their defaults.
        
        Raises
        ------
        ConfigError
            If a value is out of range or of the wrong type, or for an unknown keyword; its owner,
            field, value and rule say which (e.g. owner 'CraneParams', field 'm1', rule '> 0 and
            finite').
        """
    def __repr__(self) -> str:
        ...
    def __setstate__(self, arg0: dict) -> None:
        ...
    def replace(self, *, q: numpy.typing.ArrayLike = ..., qd: numpy.typing.ArrayLike = ...) -> State:
        """
        Return a copy with the given fields changed.
        
        Parameters
        ----------
        **kwargs
            Fields to change, validated like the constructor's.
        
        Returns
        -------
        State
            The new configuration; this object is unchanged.
        
        Raises
        ------
        ConfigError
            If a value is out of range or of the wrong type, or for an unknown keyword; its owner,
            field, value and rule say which (e.g. owner 'CraneParams', field 'm1', rule '> 0 and
            finite').
        """
    def to_dict(self, deep: bool = False) -> dict:
        """
        Return every field as a dict (the keyword arguments that rebuild this object).
        
        Parameters
        ----------
        deep : bool, optional
            Plain data all the way down (default False): the nested configurations and lists of them
            as dicts and lists, the vectors as lists; what from_dict() reads and a TOML writer writes.
        
        Returns
        -------
        dict
            Field name to value: float, int, bool, str (a choice) or numpy.ndarray (a vector, a list
            when deep), then the children (nested configurations, or their dicts when deep).
        """
    @property
    def q(self) -> numpy.typing.NDArray[numpy.float64]:
        """
        Coordinates [x, y, th1, th2, th3, th4] [m, m, rad x 4]; range: each finite; default: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0].
        """
    @property
    def qd(self) -> numpy.typing.NDArray[numpy.float64]:
        """
        Rates of the coordinates [m/s, m/s, rad/s x 4]; range: each finite; default: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0].
        """
class CraneParams:
    """
    Physical parameters of the crane (Table 1 plus the friction and damping the paper omits).
    
    Defaults are Table 1 of the paper plus the friction and damping values it omits
    (docs/model.md, "Assumed values").
    
    An immutable value: replace() returns a changed copy; every field is also a read-only
    property (see there for its unit and range).
    
    Parameters
    ----------
    M1 : float, optional
        Trolley mass moved along x [kg]; range: in (0, 1e+06] and finite; default: 15.0.
    M2 : float, optional
        Trolley + bridge mass moved along y [kg]; range: in (0, 1e+06] and finite; default: 35.0.
    m1 : float, optional
        Hook mass [kg]; range: in (0, 1e+06] and finite; default: 5.0.
    m2 : float, optional
        Payload mass [kg]; range: in (0, 1e+06] and finite; default: 5.0.
    l1 : float, optional
        Hook cable length [m]; range: in (0, 1000] and finite; default: 1.0.
    l2 : float, optional
        Payload rigging length [m]; range: in (0, 1000] and finite; default: 0.2.
    g : float, optional
        Gravitational acceleration [m/s^2]; range: in (0, 100] and finite; default: 9.8.
    f_rx : float, optional
        Coulomb friction of the x trolley (f_r tanh(v / eps)) [N]; range: in [0, 1e+07] and finite;
        default: 4.4.
    eps_x : float, optional
        Velocity scale of the smooth Coulomb friction, x [m/s]; range: in (0, 1000] and finite;
        default: 0.01.
    k_rx : float, optional
        Quadratic friction k_r |v| v, x [N s^2/m^2]; range: in [0, 1e+07] and finite; default: 0.5.
    f_ry : float, optional
        Coulomb friction of the y trolley [N]; range: in [0, 1e+07] and finite; default: 4.4.
    eps_y : float, optional
        Velocity scale of the smooth Coulomb friction, y [m/s]; range: in (0, 1000] and finite;
        default: 0.01.
    k_ry : float, optional
        Quadratic friction, y [N s^2/m^2]; range: in [0, 1e+07] and finite; default: 0.5.
    d_x : float, optional
        Viscous damping of x [N s/m]; range: in [0, 1e+07] and finite; default: 0.0.
    d_y : float, optional
        Viscous damping of y [N s/m]; range: in [0, 1e+07] and finite; default: 0.0.
    d_1 : float, optional
        Air damping of th1 (hook, in the x-z plane) [N m s/rad]; range: in [0, 1e+07] and finite;
        default: 0.05.
    d_2 : float, optional
        Air damping of th2 (hook, out of the plane) [N m s/rad]; range: in [0, 1e+07] and finite;
        default: 0.05.
    d_3 : float, optional
        Air damping of th3 (payload, in the x-z plane) [N m s/rad]; range: in [0, 1e+07] and finite;
        default: 0.05.
    d_4 : float, optional
        Air damping of th4 (payload, out of the plane) [N m s/rad]; range: in [0, 1e+07] and finite;
        default: 0.05.
    
    Raises
    ------
    ConfigError
        If a value is out of range or of the wrong type, or for an unknown keyword; its owner,
        field, value and rule say which (e.g. owner 'CraneParams', field 'm1', rule '> 0 and
        finite').
    """
    __hash__: typing.ClassVar[None] = None
    @staticmethod
    def field_names() -> list:
        """
        Return the names of every keyword: the fields of the table, then the other members.
        
        Returns
        -------
        list of str
            The keywords of the constructor, in the order of to_dict().
        """
    @staticmethod
    def fields() -> list:
        """
        Return the field table of this configuration.
        
        Returns
        -------
        list of dict
            One dict per field, in order: name, unit, doc, kind ('real', 'integer', 'choice' or
            'flag'), size (components), default, rule (as an error states it), lo, hi, lo_closed,
            hi_closed, allow_inf (the allowed range of every component) and choices (names, for a
            choice). The members beyond the table are listed by members().
        """
    @staticmethod
    def from_dict(data: typing.Any) -> CraneParams:
        """
        Build the configuration from plain data (what tomllib or to_dict(deep=True) gives).
        
        Every key is a field or a child of this configuration; a nested table or a list of tables is
        read the same way, from the defaults of its type. The keys not given keep the defaults.
        
        Parameters
        ----------
        data : dict
            Field and child names to values: numbers, booleans, strings (a choice), lists (a vector,
            a list of records) and dicts (a nested configuration).
        
        Returns
        -------
        CraneParams
            The configuration, checked as the constructor checks it.
        
        Raises
        ------
        ConfigError
            Naming the full path of the bad value, e.g. "reference.moves[1].duration[0]: must be > 0 and finite
            (got 0)", or of an unknown key with the closest known one, e.g. "plant.m22: unknown key;
            did you mean m2?" (its field is the path).
        """
    @staticmethod
    def members() -> list:
        """
        Return the members beyond the field table (nested configurations and the like).
        
        Returns
        -------
        list of dict
            One dict per member: name, type (numpydoc type) and doc.
        """
    def __eq__(self, arg0: typing.Any) -> typing.Any:
        ...
    def __getstate__(self) -> dict:
        ...
    def __init__(self, *, M1: float = 15.0, M2: float = 35.0, m1: float = 5.0, m2: float = 5.0, l1: float = 1.0, l2: float = 0.2, g: float = 9.8, f_rx: float = 4.4, eps_x: float = 0.01, k_rx: float = 0.5, f_ry: float = 4.4, eps_y: float = 0.01, k_ry: float = 0.5, d_x: float = 0.0, d_y: float = 0.0, d_1: float = 0.05, d_2: float = 0.05, d_3: float = 0.05, d_4: float = 0.05) -> None:
        """
        Build the configuration from keyword fields.
        
        Parameters
        ----------
        **kwargs
            Any of the fields (see the class docstring); the others keep their defaults.
        
        Raises
        ------
        ConfigError
            If a value is out of range or of the wrong type, or for an unknown keyword; its owner,
            field, value and rule say which (e.g. owner 'CraneParams', field 'm1', rule '> 0 and
            finite').
        """
    def __repr__(self) -> str:
        ...
    def __setstate__(self, arg0: dict) -> None:
        ...
    def replace(self, *, M1: float = ..., M2: float = ..., m1: float = ..., m2: float = ..., l1: float = ..., l2: float = ..., g: float = ..., f_rx: float = ..., eps_x: float = ..., k_rx: float = ..., f_ry: float = ..., eps_y: float = ..., k_ry: float = ..., d_x: float = ..., d_y: float = ..., d_1: float = ..., d_2: float = ..., d_3: float = ..., d_4: float = ...) -> CraneParams:
        """
        Return a copy with the given fields changed.
        
        Parameters
        ----------
        **kwargs
            Fields to change, validated like the constructor's.
        
        Returns
        -------
        CraneParams
            The new configuration; this object is unchanged.
        
        Raises
        ------
        ConfigError
            If a value is out of range or of the wrong type, or for an unknown keyword; its owner,
            field, value and rule say which (e.g. owner 'CraneParams', field 'm1', rule '> 0 and
            finite').
        """
    def to_dict(self, deep: bool = False) -> dict:
        """
        Return every field as a dict (the keyword arguments that rebuild this object).
        
        Parameters
        ----------
        deep : bool, optional
            Plain data all the way down (default False): the nested configurations and lists of them
            as dicts and lists, the vectors as lists; what from_dict() reads and a TOML writer writes.
        
        Returns
        -------
        dict
            Field name to value: float, int, bool, str (a choice) or numpy.ndarray (a vector, a list
            when deep), then the children (nested configurations, or their dicts when deep).
        """
    @property
    def M1(self) -> float:
        """
        Trolley mass moved along x [kg]; range: in (0, 1e+06] and finite; default: 15.0.
        """
    @property
    def M2(self) -> float:
        """
        Trolley + bridge mass moved along y [kg]; range: in (0, 1e+06] and finite; default: 35.0.
        """
    @property
    def d_1(self) -> float:
        """
        Air damping of th1 (hook, in the x-z plane) [N m s/rad]; range: in [0, 1e+07] and finite; default: 0.05.
        """
    @property
    def d_2(self) -> float:
        """
        Air damping of th2 (hook, out of the plane) [N m s/rad]; range: in [0, 1e+07] and finite; default: 0.05.
        """
    @property
    def d_3(self) -> float:
        """
        Air damping of th3 (payload, in the x-z plane) [N m s/rad]; range: in [0, 1e+07] and finite; default: 0.05.
        """
    @property
    def d_4(self) -> float:
        """
        Air damping of th4 (payload, out of the plane) [N m s/rad]; range: in [0, 1e+07] and finite; default: 0.05.
        """
    @property
    def d_x(self) -> float:
        """
        Viscous damping of x [N s/m]; range: in [0, 1e+07] and finite; default: 0.0.
        """
    @property
    def d_y(self) -> float:
        """
        Viscous damping of y [N s/m]; range: in [0, 1e+07] and finite; default: 0.0.
        """
    @property
    def eps_x(self) -> float:
        """
        Velocity scale of the smooth Coulomb friction, x [m/s]; range: in (0, 1000] and finite; default: 0.01.
        """
    @property
    def eps_y(self) -> float:
        """
        Velocity scale of the smooth Coulomb friction, y [m/s]; range: in (0, 1000] and finite; default: 0.01.
        """
    @property
    def f_rx(self) -> float:
        """
        Coulomb friction of the x trolley (f_r tanh(v / eps)) [N]; range: in [0, 1e+07] and finite; default: 4.4.
        """
    @property
    def f_ry(self) -> float:
        """
        Coulomb friction of the y trolley [N]; range: in [0, 1e+07] and finite; default: 4.4.
        """
    @property
    def g(self) -> float:
        """
        Gravitational acceleration [m/s^2]; range: in (0, 100] and finite; default: 9.8.
        """
    @property
    def k_rx(self) -> float:
        """
        Quadratic friction k_r |v| v, x [N s^2/m^2]; range: in [0, 1e+07] and finite; default: 0.5.
        """
    @property
    def k_ry(self) -> float:
        """
        Quadratic friction, y [N s^2/m^2]; range: in [0, 1e+07] and finite; default: 0.5.
        """
    @property
    def l1(self) -> float:
        """
        Hook cable length [m]; range: in (0, 1000] and finite; default: 1.0.
        """
    @property
    def l2(self) -> float:
        """
        Payload rigging length [m]; range: in (0, 1000] and finite; default: 0.2.
        """
    @property
    def m1(self) -> float:
        """
        Hook mass [kg]; range: in (0, 1e+06] and finite; default: 5.0.
        """
    @property
    def m2(self) -> float:
        """
        Payload mass [kg]; range: in (0, 1e+06] and finite; default: 5.0.
        """
class FaultPolicy:
    """
    Plausibility bounds of a measurement and of the reference, and the hold-then-latch policy for invalid samples.
    
    An invalid sample (non-finite, out of these bounds, time not increasing or jumping ahead, a
    non-finite reference or law output) does not enter the TDE history and is bridged by holding
    the last valid force for up to max_hold_samples consecutive samples (status HOLDING_FORCE);
    one more and the controller commands zero force and latches a fault until reset().
    
    An immutable value: replace() returns a changed copy; every field is also a read-only
    property (see there for its unit and range).
    
    Parameters
    ----------
    max_abs_position : float, optional
        Largest plausible |x|, |y|, also of the reference position [m]; range: > 0 and finite;
        default: 1000.0.
    max_abs_angle : float, optional
        Largest plausible |th_i| (the angle chart is singular at pi/2) [rad]; range: in (0,
        1.5707963267948966) and finite; default: 1.5.
    max_abs_velocity : float, optional
        Largest plausible |xd|, |yd|, also of the reference velocity (and, per period T, of its
        acceleration) [m/s]; range: > 0 and finite; default: 100.0.
    max_abs_rate : float, optional
        Largest plausible |d th_i / dt| [rad/s]; range: > 0 and finite; default: 100.0.
    max_hold_samples : int, optional
        Invalid samples in a row that hold the last force before the fault latches [samples]; range:
        an integer in [0, 1000000]; default: 5.
    max_time_step : float, optional
        Largest forward step of the sample time beyond the samples held since the last accepted one
        [periods]; range: in [1, 1e+06] and finite; default: 10.0.
    
    Raises
    ------
    ConfigError
        If a value is out of range or of the wrong type, or for an unknown keyword; its owner,
        field, value and rule say which (e.g. owner 'CraneParams', field 'm1', rule '> 0 and
        finite').
    """
    __hash__: typing.ClassVar[None] = None
    @staticmethod
    def field_names() -> list:
        """
        Return the names of every keyword: the fields of the table, then the other members.
        
        Returns
        -------
        list of str
            The keywords of the constructor, in the order of to_dict().
        """
    @staticmethod
    def fields() -> list:
        """
        Return the field table of this configuration.
        
        Returns
        -------
        list of dict
            One dict per field, in order: name, unit, doc, kind ('real', 'integer', 'choice' or
            'flag'), size (components), default, rule (as an error states it), lo, hi, lo_closed,
            hi_closed, allow_inf (the allowed range of every component) and choices (names, for a
            choice). The members beyond the table are listed by members().
        """
    @staticmethod
    def from_dict(data: typing.Any) -> FaultPolicy:
        """
        Build the configuration from plain data (what tomllib or to_dict(deep=True) gives).
        
        Every key is a field or a child of this configuration; a nested table or a list of tables is
        read the same way, from the defaults of its type. The keys not given keep the defaults.
        
        Parameters
        ----------
        data : dict
            Field and child names to values: numbers, booleans, strings (a choice), lists (a vector,
            a list of records) and dicts (a nested configuration).
        
        Returns
        -------
        FaultPolicy
            The configuration, checked as the constructor checks it.
        
        Raises
        ------
        ConfigError
            Naming the full path of the bad value, e.g. "reference.moves[1].duration[0]: must be > 0 and finite
            (got 0)", or of an unknown key with the closest known one, e.g. "plant.m22: unknown key;
            did you mean m2?" (its field is the path).
        """
    @staticmethod
    def members() -> list:
        """
        Return the members beyond the field table (nested configurations and the like).
        
        Returns
        -------
        list of dict
            One dict per member: name, type (numpydoc type) and doc.
        """
    def __eq__(self, arg0: typing.Any) -> typing.Any:
        ...
    def __getstate__(self) -> dict:
        ...
    def __init__(self, *, max_abs_position: float = 1000.0, max_abs_angle: float = 1.5, max_abs_velocity: float = 100.0, max_abs_rate: float = 100.0, max_hold_samples: int = 5, max_time_step: float = 10.0) -> None:
        """
        Build the configuration from keyword fields.
        
        Parameters
        ----------
        **kwargs
            Any of the fields (see the class docstring); the others keep their defaults.
        
        Raises
        ------
        ConfigError
            If a value is out of range or of the wrong type, or for an unknown keyword; its owner,
            field, value and rule say which (e.g. owner 'CraneParams', field 'm1', rule '> 0 and
            finite').
        """
    def __repr__(self) -> str:
        ...
    def __setstate__(self, arg0: dict) -> None:
        ...
    def replace(self, *, max_abs_position: float = ..., max_abs_angle: float = ..., max_abs_velocity: float = ..., max_abs_rate: float = ..., max_hold_samples: int = ..., max_time_step: float = ...) -> FaultPolicy:
        """
        Return a copy with the given fields changed.
        
        Parameters
        ----------
        **kwargs
            Fields to change, validated like the constructor's.
        
        Returns
        -------
        FaultPolicy
            The new configuration; this object is unchanged.
        
        Raises
        ------
        ConfigError
            If a value is out of range or of the wrong type, or for an unknown keyword; its owner,
            field, value and rule say which (e.g. owner 'CraneParams', field 'm1', rule '> 0 and
            finite').
        """
    def to_dict(self, deep: bool = False) -> dict:
        """
        Return every field as a dict (the keyword arguments that rebuild this object).
        
        Parameters
        ----------
        deep : bool, optional
            Plain data all the way down (default False): the nested configurations and lists of them
            as dicts and lists, the vectors as lists; what from_dict() reads and a TOML writer writes.
        
        Returns
        -------
        dict
            Field name to value: float, int, bool, str (a choice) or numpy.ndarray (a vector, a list
            when deep), then the children (nested configurations, or their dicts when deep).
        """
    @property
    def max_abs_angle(self) -> float:
        """
        Largest plausible |th_i| (the angle chart is singular at pi/2) [rad]; range: in (0, 1.5707963267948966) and finite; default: 1.5.
        """
    @property
    def max_abs_position(self) -> float:
        """
        Largest plausible |x|, |y|, also of the reference position [m]; range: > 0 and finite; default: 1000.0.
        """
    @property
    def max_abs_rate(self) -> float:
        """
        Largest plausible |d th_i / dt| [rad/s]; range: > 0 and finite; default: 100.0.
        """
    @property
    def max_abs_velocity(self) -> float:
        """
        Largest plausible |xd|, |yd|, also of the reference velocity (and, per period T, of its acceleration) [m/s]; range: > 0 and finite; default: 100.0.
        """
    @property
    def max_hold_samples(self) -> int:
        """
        Invalid samples in a row that hold the last force before the fault latches [samples]; range: an integer in [0, 1000000]; default: 5.
        """
    @property
    def max_time_step(self) -> float:
        """
        Largest forward step of the sample time beyond the samples held since the last accepted one [periods]; range: in [1, 1e+06] and finite; default: 10.0.
        """
class ActuatorLimit:
    """
    The drive per trolley axis as the controller knows it: its force limit (the command is clipped), rate limit and lag (modelled); +inf and 0, the paper's case, disable them.
    
    inf (the default, as in the paper) disables the limit of that axis.
    
    An immutable value: replace() returns a changed copy; every field is also a read-only
    property (see there for its unit and range).
    
    Parameters
    ----------
    max_force : array_like, shape (2,), optional
        Largest |F| the drive applies; the command is clipped and reported [N]; range: each > 0 (inf
        allowed); default: [inf, inf].
    rate_limit : array_like, shape (2,), optional
        The drive's rate limit as the TDE-based laws model it (inf: none) [N/s]; range: each > 0
        (inf allowed); default: [inf, inf].
    lag : array_like, shape (2,), optional
        The drive's lag as the TDE-based laws model it (0: none) [s]; range: each in [0, 1] and
        finite; default: [0.0, 0.0].
    
    Raises
    ------
    ConfigError
        If a value is out of range or of the wrong type, or for an unknown keyword; its owner,
        field, value and rule say which (e.g. owner 'CraneParams', field 'm1', rule '> 0 and
        finite').
    """
    __hash__: typing.ClassVar[None] = None
    @staticmethod
    def field_names() -> list:
        """
        Return the names of every keyword: the fields of the table, then the other members.
        
        Returns
        -------
        list of str
            The keywords of the constructor, in the order of to_dict().
        """
    @staticmethod
    def fields() -> list:
        """
        Return the field table of this configuration.
        
        Returns
        -------
        list of dict
            One dict per field, in order: name, unit, doc, kind ('real', 'integer', 'choice' or
            'flag'), size (components), default, rule (as an error states it), lo, hi, lo_closed,
            hi_closed, allow_inf (the allowed range of every component) and choices (names, for a
            choice). The members beyond the table are listed by members().
        """
    @staticmethod
    def from_dict(data: typing.Any) -> ActuatorLimit:
        """
        Build the configuration from plain data (what tomllib or to_dict(deep=True) gives).
        
        Every key is a field or a child of this configuration; a nested table or a list of tables is
        read the same way, from the defaults of its type. The keys not given keep the defaults.
        
        Parameters
        ----------
        data : dict
            Field and child names to values: numbers, booleans, strings (a choice), lists (a vector,
            a list of records) and dicts (a nested configuration).
        
        Returns
        -------
        ActuatorLimit
            The configuration, checked as the constructor checks it.
        
        Raises
        ------
        ConfigError
            Naming the full path of the bad value, e.g. "reference.moves[1].duration[0]: must be > 0 and finite
            (got 0)", or of an unknown key with the closest known one, e.g. "plant.m22: unknown key;
            did you mean m2?" (its field is the path).
        """
    @staticmethod
    def members() -> list:
        """
        Return the members beyond the field table (nested configurations and the like).
        
        Returns
        -------
        list of dict
            One dict per member: name, type (numpydoc type) and doc.
        """
    def __eq__(self, arg0: typing.Any) -> typing.Any:
        ...
    def __getstate__(self) -> dict:
        ...
    def __init__(self, *, max_force: numpy.typing.ArrayLike = ..., rate_limit: numpy.typing.ArrayLike = ..., lag: numpy.typing.ArrayLike = ...) -> None:
        """
        Build the configuration from keyword fields.
        
        Parameters
        ----------
        **kwargs
            Any of the fields (see the class docstring); the others keep their defaults.
        
        Raises
        ------
        ConfigError
            If a value is out of range or of the wrong type, or for an unknown keyword; its owner,
            field, value and rule say which (e.g. owner 'CraneParams', field 'm1', rule '> 0 and
            finite').
        """
    def __repr__(self) -> str:
        ...
    def __setstate__(self, arg0: dict) -> None:
        ...
    def replace(self, *, max_force: numpy.typing.ArrayLike = ..., rate_limit: numpy.typing.ArrayLike = ..., lag: numpy.typing.ArrayLike = ...) -> ActuatorLimit:
        """
        Return a copy with the given fields changed.
        
        Parameters
        ----------
        **kwargs
            Fields to change, validated like the constructor's.
        
        Returns
        -------
        ActuatorLimit
            The new configuration; this object is unchanged.
        
        Raises
        ------
        ConfigError
            If a value is out of range or of the wrong type, or for an unknown keyword; its owner,
            field, value and rule say which (e.g. owner 'CraneParams', field 'm1', rule '> 0 and
            finite').
        """
    def to_dict(self, deep: bool = False) -> dict:
        """
        Return every field as a dict (the keyword arguments that rebuild this object).
        
        Parameters
        ----------
        deep : bool, optional
            Plain data all the way down (default False): the nested configurations and lists of them
            as dicts and lists, the vectors as lists; what from_dict() reads and a TOML writer writes.
        
        Returns
        -------
        dict
            Field name to value: float, int, bool, str (a choice) or numpy.ndarray (a vector, a list
            when deep), then the children (nested configurations, or their dicts when deep).
        """
    @property
    def lag(self) -> numpy.typing.NDArray[numpy.float64]:
        """
        The drive's lag as the TDE-based laws model it (0: none) [s]; range: each in [0, 1] and finite; default: [0.0, 0.0].
        """
    @property
    def max_force(self) -> numpy.typing.NDArray[numpy.float64]:
        """
        Largest |F| the drive applies; the command is clipped and reported [N]; range: each > 0 (inf allowed); default: [inf, inf].
        """
    @property
    def rate_limit(self) -> numpy.typing.NDArray[numpy.float64]:
        """
        The drive's rate limit as the TDE-based laws model it (inf: none) [N/s]; range: each > 0 (inf allowed); default: [inf, inf].
        """
class ReferenceLimits:
    """
    Limits of the online reference generator per trolley axis and of the hoist's rope length (+inf: unlimited).
    
    inf means unlimited. A move whose duration is derived (not given) needs a finite velocity or
    acceleration limit; a jog needs finite acceleration and jerk limits.
    
    An immutable value: replace() returns a changed copy; every field is also a read-only
    property (see there for its unit and range).
    
    Parameters
    ----------
    max_velocity : array_like, shape (2,), optional
        Speed limit of derived moves and of a jog [m/s]; range: each > 0 (inf allowed); default:
        [inf, inf].
    max_acceleration : array_like, shape (2,), optional
        Acceleration limit of derived moves and of a jog [m/s^2]; range: each > 0 (inf allowed);
        default: [inf, inf].
    max_jerk : array_like, shape (2,), optional
        Jerk limit of a jog [m/s^3]; range: each > 0 (inf allowed); default: [inf, inf].
    max_hoist_velocity : float, optional
        Rope speed limit of derived hoist moves and of a hoist jog [m/s]; range: > 0 (inf allowed);
        default: inf.
    max_hoist_acceleration : float, optional
        Rope acceleration limit of derived hoist moves and of a hoist jog [m/s^2]; range: > 0 (inf
        allowed); default: inf.
    
    Raises
    ------
    ConfigError
        If a value is out of range or of the wrong type, or for an unknown keyword; its owner,
        field, value and rule say which (e.g. owner 'CraneParams', field 'm1', rule '> 0 and
        finite').
    """
    __hash__: typing.ClassVar[None] = None
    @staticmethod
    def field_names() -> list:
        """
        Return the names of every keyword: the fields of the table, then the other members.
        
        Returns
        -------
        list of str
            The keywords of the constructor, in the order of to_dict().
        """
    @staticmethod
    def fields() -> list:
        """
        Return the field table of this configuration.
        
        Returns
        -------
        list of dict
            One dict per field, in order: name, unit, doc, kind ('real', 'integer', 'choice' or
            'flag'), size (components), default, rule (as an error states it), lo, hi, lo_closed,
            hi_closed, allow_inf (the allowed range of every component) and choices (names, for a
            choice). The members beyond the table are listed by members().
        """
    @staticmethod
    def from_dict(data: typing.Any) -> ReferenceLimits:
        """
        Build the configuration from plain data (what tomllib or to_dict(deep=True) gives).
        
        Every key is a field or a child of this configuration; a nested table or a list of tables is
        read the same way, from the defaults of its type. The keys not given keep the defaults.
        
        Parameters
        ----------
        data : dict
            Field and child names to values: numbers, booleans, strings (a choice), lists (a vector,
            a list of records) and dicts (a nested configuration).
        
        Returns
        -------
        ReferenceLimits
            The configuration, checked as the constructor checks it.
        
        Raises
        ------
        ConfigError
            Naming the full path of the bad value, e.g. "reference.moves[1].duration[0]: must be > 0 and finite
            (got 0)", or of an unknown key with the closest known one, e.g. "plant.m22: unknown key;
            did you mean m2?" (its field is the path).
        """
    @staticmethod
    def members() -> list:
        """
        Return the members beyond the field table (nested configurations and the like).
        
        Returns
        -------
        list of dict
            One dict per member: name, type (numpydoc type) and doc.
        """
    def __eq__(self, arg0: typing.Any) -> typing.Any:
        ...
    def __getstate__(self) -> dict:
        ...
    def __init__(self, *, max_velocity: numpy.typing.ArrayLike = ..., max_acceleration: numpy.typing.ArrayLike = ..., max_jerk: numpy.typing.ArrayLike = ..., max_hoist_velocity: float = ..., max_hoist_acceleration: float = ...) -> None:
        """
        Build the configuration from keyword fields.
        
        Parameters
        ----------
        **kwargs
            Any of the fields (see the class docstring); the others keep their defaults.
        
        Raises
        ------
        ConfigError
            If a value is out of range or of the wrong type, or for an unknown keyword; its owner,
            field, value and rule say which (e.g. owner 'CraneParams', field 'm1', rule '> 0 and
            finite').
        """
    def __repr__(self) -> str:
        ...
    def __setstate__(self, arg0: dict) -> None:
        ...
    def replace(self, *, max_velocity: numpy.typing.ArrayLike = ..., max_acceleration: numpy.typing.ArrayLike = ..., max_jerk: numpy.typing.ArrayLike = ..., max_hoist_velocity: float = ..., max_hoist_acceleration: float = ...) -> ReferenceLimits:
        """
        Return a copy with the given fields changed.
        
        Parameters
        ----------
        **kwargs
            Fields to change, validated like the constructor's.
        
        Returns
        -------
        ReferenceLimits
            The new configuration; this object is unchanged.
        
        Raises
        ------
        ConfigError
            If a value is out of range or of the wrong type, or for an unknown keyword; its owner,
            field, value and rule say which (e.g. owner 'CraneParams', field 'm1', rule '> 0 and
            finite').
        """
    def to_dict(self, deep: bool = False) -> dict:
        """
        Return every field as a dict (the keyword arguments that rebuild this object).
        
        Parameters
        ----------
        deep : bool, optional
            Plain data all the way down (default False): the nested configurations and lists of them
            as dicts and lists, the vectors as lists; what from_dict() reads and a TOML writer writes.
        
        Returns
        -------
        dict
            Field name to value: float, int, bool, str (a choice) or numpy.ndarray (a vector, a list
            when deep), then the children (nested configurations, or their dicts when deep).
        """
    @property
    def max_acceleration(self) -> numpy.typing.NDArray[numpy.float64]:
        """
        Acceleration limit of derived moves and of a jog [m/s^2]; range: each > 0 (inf allowed); default: [inf, inf].
        """
    @property
    def max_hoist_acceleration(self) -> float:
        """
        Rope acceleration limit of derived hoist moves and of a hoist jog [m/s^2]; range: > 0 (inf allowed); default: inf.
        """
    @property
    def max_hoist_velocity(self) -> float:
        """
        Rope speed limit of derived hoist moves and of a hoist jog [m/s]; range: > 0 (inf allowed); default: inf.
        """
    @property
    def max_jerk(self) -> numpy.typing.NDArray[numpy.float64]:
        """
        Jerk limit of a jog [m/s^3]; range: each > 0 (inf allowed); default: [inf, inf].
        """
    @property
    def max_velocity(self) -> numpy.typing.NDArray[numpy.float64]:
        """
        Speed limit of derived moves and of a jog [m/s]; range: each > 0 (inf allowed); default: [inf, inf].
        """
class RealtimeLoopConfig:
    """
    The fixed-rate host loop: period, privileges asked for, and its latency histograms.
    
    The configuration of the fixed-rate host loop (rt/realtime_loop.hpp).
    
    An immutable value: replace() returns a changed copy; every field is also a read-only
    property (see there for its unit and range).
    
    Parameters
    ----------
    period_s : float, optional
        Period of the loop [s]; range: in [1e-05, 10] and finite; default: 0.002.
    fifo_priority : int, optional
        SCHED_FIFO priority; 0 = do not ask; range: an integer in [0, 99]; default: 0.
    cpu : int, optional
        CPU to pin the loop to; -1 = do not pin; range: an integer in [-1, 1023]; default: -1.
    lock_memory : bool, optional
        Mlockall(MCL_CURRENT | MCL_FUTURE) and prefault the stack; range: true or false; default:
        False.
    max_cycles : int, optional
        Body calls before run() returns; 0 = until the body returns false; range: an integer in [0,
        9000000000000000]; default: 0.
    latency_histogram_bins : int, optional
        Bins of the latency and body-time histograms; range: an integer in [1, 10000000]; default:
        20000.
    latency_bin_us : float, optional
        Width of one histogram bin [us]; range: in (0, 1e+06] and finite; default: 1.0.
    
    Raises
    ------
    ConfigError
        If a value is out of range or of the wrong type, or for an unknown keyword; its owner,
        field, value and rule say which (e.g. owner 'CraneParams', field 'm1', rule '> 0 and
        finite').
    """
    __hash__: typing.ClassVar[None] = None
    @staticmethod
    def field_names() -> list:
        """
        Return the names of every keyword: the fields of the table, then the other members.
        
        Returns
        -------
        list of str
            The keywords of the constructor, in the order of to_dict().
        """
    @staticmethod
    def fields() -> list:
        """
        Return the field table of this configuration.
        
        Returns
        -------
        list of dict
            One dict per field, in order: name, unit, doc, kind ('real', 'integer', 'choice' or
            'flag'), size (components), default, rule (as an error states it), lo, hi, lo_closed,
            hi_closed, allow_inf (the allowed range of every component) and choices (names, for a
            choice). The members beyond the table are listed by members().
        """
    @staticmethod
    def from_dict(data: typing.Any) -> RealtimeLoopConfig:
        """
        Build the configuration from plain data (what tomllib or to_dict(deep=True) gives).
        
        Every key is a field or a child of this configuration; a nested table or a list of tables is
        read the same way, from the defaults of its type. The keys not given keep the defaults.
        
        Parameters
        ----------
        data : dict
            Field and child names to values: numbers, booleans, strings (a choice), lists (a vector,
            a list of records) and dicts (a nested configuration).
        
        Returns
        -------
        RealtimeLoopConfig
            The configuration, checked as the constructor checks it.
        
        Raises
        ------
        ConfigError
            Naming the full path of the bad value, e.g. "reference.moves[1].duration[0]: must be > 0 and finite
            (got 0)", or of an unknown key with the closest known one, e.g. "plant.m22: unknown key;
            did you mean m2?" (its field is the path).
        """
    @staticmethod
    def members() -> list:
        """
        Return the members beyond the field table (nested configurations and the like).
        
        Returns
        -------
        list of dict
            One dict per member: name, type (numpydoc type) and doc.
        """
    def __eq__(self, arg0: typing.Any) -> typing.Any:
        ...
    def __getstate__(self) -> dict:
        ...
    def __init__(self, *, period_s: float = 0.002, fifo_priority: int = 0, cpu: int = -1, lock_memory: bool = False, max_cycles: int = 0, latency_histogram_bins: int = 20000, latency_bin_us: float = 1.0) -> None:
        """
        Build the configuration from keyword fields.
        
        Parameters
        ----------
        **kwargs
            Any of the fields (see the class docstring); the others keep their defaults.
        
        Raises
        ------
        ConfigError
            If a value is out of range or of the wrong type, or for an unknown keyword; its owner,
            field, value and rule say which (e.g. owner 'CraneParams', field 'm1', rule '> 0 and
            finite').
        """
    def __repr__(self) -> str:
        ...
    def __setstate__(self, arg0: dict) -> None:
        ...
    def replace(self, *, period_s: float = ..., fifo_priority: int = ..., cpu: int = ..., lock_memory: bool = ..., max_cycles: int = ..., latency_histogram_bins: int = ..., latency_bin_us: float = ...) -> RealtimeLoopConfig:
        """
        Return a copy with the given fields changed.
        
        Parameters
        ----------
        **kwargs
            Fields to change, validated like the constructor's.
        
        Returns
        -------
        RealtimeLoopConfig
            The new configuration; this object is unchanged.
        
        Raises
        ------
        ConfigError
            If a value is out of range or of the wrong type, or for an unknown keyword; its owner,
            field, value and rule say which (e.g. owner 'CraneParams', field 'm1', rule '> 0 and
            finite').
        """
    def to_dict(self, deep: bool = False) -> dict:
        """
        Return every field as a dict (the keyword arguments that rebuild this object).
        
        Parameters
        ----------
        deep : bool, optional
            Plain data all the way down (default False): the nested configurations and lists of them
            as dicts and lists, the vectors as lists; what from_dict() reads and a TOML writer writes.
        
        Returns
        -------
        dict
            Field name to value: float, int, bool, str (a choice) or numpy.ndarray (a vector, a list
            when deep), then the children (nested configurations, or their dicts when deep).
        """
    @property
    def cpu(self) -> int:
        """
        CPU to pin the loop to; -1 = do not pin; range: an integer in [-1, 1023]; default: -1.
        """
    @property
    def fifo_priority(self) -> int:
        """
        SCHED_FIFO priority; 0 = do not ask; range: an integer in [0, 99]; default: 0.
        """
    @property
    def latency_bin_us(self) -> float:
        """
        Width of one histogram bin [us]; range: in (0, 1e+06] and finite; default: 1.0.
        """
    @property
    def latency_histogram_bins(self) -> int:
        """
        Bins of the latency and body-time histograms; range: an integer in [1, 10000000]; default: 20000.
        """
    @property
    def lock_memory(self) -> bool:
        """
        Mlockall(MCL_CURRENT | MCL_FUTURE) and prefault the stack; range: true or false; default: False.
        """
    @property
    def max_cycles(self) -> int:
        """
        Body calls before run() returns; 0 = until the body returns false; range: an integer in [0, 9000000000000000]; default: 0.
        """
    @property
    def period_s(self) -> float:
        """
        Period of the loop [s]; range: in [1e-05, 10] and finite; default: 0.002.
        """
class SlidingModeConfig:
    """
    Gains of ASMC-TDE (eq. 10) and of the SMC-SAC baseline (eq. 25); the defaults are Table 1's ASMC-TDE gains.
    
    Used by AsmcTde and SmcSac; smc_sac_defaults() gives the baseline's gains.
    
    An immutable value: replace() returns a changed copy; every field is also a read-only
    property (see there for its unit and range).
    
    Parameters
    ----------
    Gamma : array_like, shape (2,), optional
        Sliding surface slope per axis (eq. 8) [1/s]; range: each > 0 and finite; default: [12.0,
        15.0].
    M_const : array_like, shape (2,), optional
        Nominal inertia of the actuated subsystem (TDE, eq. 12) [kg]; range: each > 0 and finite;
        default: [0.7, 0.7].
    Lambda : array_like, shape (2,), optional
        Switching gain per axis [m/s^2]; range: each > 0 and finite; default: [1.5, 2.5].
    K : array_like, shape (2,), optional
        Linear gain on s per axis [1/s]; range: each > 0 and finite; default: [5.0, 10.0].
    T : float, optional
        Control period the controller is designed for [s]; range: in [1e-05, 1] and finite; default:
        0.002.
    switching : {'sign', 'saturation'}, optional
        Switching function: sign(s) as in the paper, or sat(s / phi); range: one of 'sign',
        'saturation'; default: 'sign'.
    boundary_layer : array_like, shape (2,), optional
        Phi of sat(s / phi), used with saturation [m/s]; range: each > 0 and finite; default: [0.05,
        0.05].
    acceleration : {'velocity_difference', 'position_second_difference'}, optional
        How the TDE estimates the accelerations it cannot measure; range: one of
        'velocity_difference', 'position_second_difference'; default: 'velocity_difference'.
    limit : ActuatorLimit, optional
        Actuator limit per axis; default: ActuatorLimit().
    faults : FaultPolicy, optional
        Plausibility bounds and the hold-then-latch policy; default: FaultPolicy().
    nominal : CraneParams, optional
        The controller's nominal plant: l1, l2 enter q_lu; SMC-SAC 'model' uses all of it; default:
        CraneParams().
    
    Raises
    ------
    ConfigError
        If a value is out of range or of the wrong type, or for an unknown keyword; its owner,
        field, value and rule say which (e.g. owner 'CraneParams', field 'm1', rule '> 0 and
        finite').
    """
    __hash__: typing.ClassVar[None] = None
    @staticmethod
    def asmc_tde_defaults(**kwargs) -> SlidingModeConfig:
        """
        Return Table 1's ASMC-TDE gains, with overrides (the same as the constructor).
        
        C++ takes no overrides: it returns the gains.
        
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
        ConfigError
            If a value is out of range or of the wrong type, or for an unknown keyword.
        """
    @staticmethod
    def field_names() -> list:
        """
        Return the names of every keyword: the fields of the table, then the other members.
        
        Returns
        -------
        list of str
            The keywords of the constructor, in the order of to_dict().
        """
    @staticmethod
    def fields() -> list:
        """
        Return the field table of this configuration.
        
        Returns
        -------
        list of dict
            One dict per field, in order: name, unit, doc, kind ('real', 'integer', 'choice' or
            'flag'), size (components), default, rule (as an error states it), lo, hi, lo_closed,
            hi_closed, allow_inf (the allowed range of every component) and choices (names, for a
            choice). The members beyond the table are listed by members().
        """
    @staticmethod
    def from_dict(data: typing.Any) -> SlidingModeConfig:
        """
        Build the configuration from plain data (what tomllib or to_dict(deep=True) gives).
        
        Every key is a field or a child of this configuration; a nested table or a list of tables is
        read the same way, from the defaults of its type. The keys not given keep the defaults.
        
        Parameters
        ----------
        data : dict
            Field and child names to values: numbers, booleans, strings (a choice), lists (a vector,
            a list of records) and dicts (a nested configuration).
        
        Returns
        -------
        SlidingModeConfig
            The configuration, checked as the constructor checks it.
        
        Raises
        ------
        ConfigError
            Naming the full path of the bad value, e.g. "reference.moves[1].duration[0]: must be > 0 and finite
            (got 0)", or of an unknown key with the closest known one, e.g. "plant.m22: unknown key;
            did you mean m2?" (its field is the path).
        """
    @staticmethod
    def members() -> list:
        """
        Return the members beyond the field table (nested configurations and the like).
        
        Returns
        -------
        list of dict
            One dict per member: name, type (numpydoc type) and doc.
        """
    @staticmethod
    def smc_sac_defaults(**kwargs) -> SlidingModeConfig:
        """
        Return the SMC-SAC baseline's gains (eq. 25), with overrides.
        
        C++ takes no overrides: it returns the gains.
        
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
        ConfigError
            If a value is out of range or of the wrong type, or for an unknown keyword.
        """
    def __eq__(self, arg0: typing.Any) -> typing.Any:
        ...
    def __getstate__(self) -> dict:
        ...
    def __init__(self, *, Gamma: numpy.typing.ArrayLike = ..., M_const: numpy.typing.ArrayLike = ..., Lambda: numpy.typing.ArrayLike = ..., K: numpy.typing.ArrayLike = ..., T: float = 0.002, switching: typing.Literal['sign', 'saturation'] = 'sign', boundary_layer: numpy.typing.ArrayLike = ..., acceleration: typing.Literal['velocity_difference', 'position_second_difference'] = 'velocity_difference', limit: ActuatorLimit | dict = ..., faults: FaultPolicy | dict = ..., nominal: CraneParams | dict = ...) -> None:
        """
        Build the configuration from keyword fields.
        
        Parameters
        ----------
        **kwargs
            Any of the fields (see the class docstring); the others keep their defaults.
        
        Raises
        ------
        ConfigError
            If a value is out of range or of the wrong type, or for an unknown keyword; its owner,
            field, value and rule say which (e.g. owner 'CraneParams', field 'm1', rule '> 0 and
            finite').
        """
    def __repr__(self) -> str:
        ...
    def __setstate__(self, arg0: dict) -> None:
        ...
    def replace(self, *, Gamma: numpy.typing.ArrayLike = ..., M_const: numpy.typing.ArrayLike = ..., Lambda: numpy.typing.ArrayLike = ..., K: numpy.typing.ArrayLike = ..., T: float = ..., switching: typing.Literal['sign', 'saturation'] = ..., boundary_layer: numpy.typing.ArrayLike = ..., acceleration: typing.Literal['velocity_difference', 'position_second_difference'] = ..., limit: ActuatorLimit | dict = ..., faults: FaultPolicy | dict = ..., nominal: CraneParams | dict = ...) -> SlidingModeConfig:
        """
        Return a copy with the given fields changed.
        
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
        ConfigError
            If a value is out of range or of the wrong type, or for an unknown keyword; its owner,
            field, value and rule say which (e.g. owner 'CraneParams', field 'm1', rule '> 0 and
            finite').
        """
    def to_dict(self, deep: bool = False) -> dict:
        """
        Return every field as a dict (the keyword arguments that rebuild this object).
        
        Parameters
        ----------
        deep : bool, optional
            Plain data all the way down (default False): the nested configurations and lists of them
            as dicts and lists, the vectors as lists; what from_dict() reads and a TOML writer writes.
        
        Returns
        -------
        dict
            Field name to value: float, int, bool, str (a choice) or numpy.ndarray (a vector, a list
            when deep), then the children (nested configurations, or their dicts when deep).
        """
    @property
    def Gamma(self) -> numpy.typing.NDArray[numpy.float64]:
        """
        Sliding surface slope per axis (eq. 8) [1/s]; range: each > 0 and finite; default: [12.0, 15.0].
        """
    @property
    def K(self) -> numpy.typing.NDArray[numpy.float64]:
        """
        Linear gain on s per axis [1/s]; range: each > 0 and finite; default: [5.0, 10.0].
        """
    @property
    def Lambda(self) -> numpy.typing.NDArray[numpy.float64]:
        """
        Switching gain per axis [m/s^2]; range: each > 0 and finite; default: [1.5, 2.5].
        """
    @property
    def M_const(self) -> numpy.typing.NDArray[numpy.float64]:
        """
        Nominal inertia of the actuated subsystem (TDE, eq. 12) [kg]; range: each > 0 and finite; default: [0.7, 0.7].
        """
    @property
    def T(self) -> float:
        """
        Control period the controller is designed for [s]; range: in [1e-05, 1] and finite; default: 0.002.
        """
    @property
    def acceleration(self) -> str:
        """
        How the TDE estimates the accelerations it cannot measure; range: one of 'velocity_difference', 'position_second_difference'; default: 'velocity_difference'.
        """
    @property
    def boundary_layer(self) -> numpy.typing.NDArray[numpy.float64]:
        """
        Phi of sat(s / phi), used with saturation [m/s]; range: each > 0 and finite; default: [0.05, 0.05].
        """
    @property
    def faults(self) -> FaultPolicy:
        """
        Plausibility bounds and the hold-then-latch policy; default: FaultPolicy().
        """
    @property
    def limit(self) -> ActuatorLimit:
        """
        Actuator limit per axis; default: ActuatorLimit().
        """
    @property
    def nominal(self) -> CraneParams:
        """
        The controller's nominal plant: l1, l2 enter q_lu; SMC-SAC 'model' uses all of it; default: CraneParams().
        """
    @property
    def switching(self) -> str:
        """
        Switching function: sign(s) as in the paper, or sat(s / phi); range: one of 'sign', 'saturation'; default: 'sign'.
        """
class TdeLqrConfig:
    """
    TDE-LQR: the TDE inner loop of ASMC-TDE under an LQR outer loop on the linearised swing.
    
    The TDE inner loop of ASMC-TDE with an LQR outer loop on the tracking error and the swing
    (docs/controllers.md, "TDE-LQR").
    
    An immutable value: replace() returns a changed copy; every field is also a read-only
    property (see there for its unit and range).
    
    Parameters
    ----------
    T : float, optional
        Control period the controller is designed for (DARE at this T) [s]; range: in [0.001, 0.01]
        and finite; default: 0.002.
    M_const : array_like, shape (2,), optional
        Nominal inertia of the TDE inner loop at T = 2 ms; at T it is M_const (T / 2 ms) sqrt(s(T)),
        s = tde_lqr_period_scale [kg]; range: each > 0 and finite; default: [0.7, 0.7].
    Q : array_like, shape (6,), optional
        LQR weights per sample on [payload position error e_a + l1 th_hook + l2 th_payload, its
        rate, th_hook, th_payload, thd_hook, thd_payload] at T = 2 ms; at T the four swing weights
        are times s(T) = tde_lqr_period_scale(T); range: each > 0 and finite; default: [400.0, 40.0,
        200.0, 200.0, 20.0, 20.0].
    R : float, optional
        LQR weight per sample on the commanded acceleration; range: > 0 and finite; default: 1.0.
    acceleration : {'velocity_difference', 'position_second_difference'}, optional
        How the TDE estimates the accelerations it cannot measure; range: one of
        'velocity_difference', 'position_second_difference'; default: 'velocity_difference'.
    rope_range : array_like, shape (2,), optional
        [shortest, longest] hook rope the gain is designed for (a grid of designs, interpolated at
        the measured length), 0 < shortest < longest; [0, 0]: no range, the single design at nominal
        l1 [m]; range: each >= 0 and finite; default: [0.0, 0.0].
    limit : ActuatorLimit, optional
        Actuator limit per axis; default: ActuatorLimit().
    faults : FaultPolicy, optional
        Plausibility bounds and the hold-then-latch policy; default: FaultPolicy().
    nominal : CraneParams, optional
        The controller's nominal plant: m1, m2, l1, l2, g, d_1 .. d_4 set the LQR gain; default:
        CraneParams().
    
    Raises
    ------
    ConfigError
        If a value is out of range or of the wrong type, or for an unknown keyword; its owner,
        field, value and rule say which (e.g. owner 'CraneParams', field 'm1', rule '> 0 and
        finite').
    """
    __hash__: typing.ClassVar[None] = None
    @staticmethod
    def field_names() -> list:
        """
        Return the names of every keyword: the fields of the table, then the other members.
        
        Returns
        -------
        list of str
            The keywords of the constructor, in the order of to_dict().
        """
    @staticmethod
    def fields() -> list:
        """
        Return the field table of this configuration.
        
        Returns
        -------
        list of dict
            One dict per field, in order: name, unit, doc, kind ('real', 'integer', 'choice' or
            'flag'), size (components), default, rule (as an error states it), lo, hi, lo_closed,
            hi_closed, allow_inf (the allowed range of every component) and choices (names, for a
            choice). The members beyond the table are listed by members().
        """
    @staticmethod
    def from_dict(data: typing.Any) -> TdeLqrConfig:
        """
        Build the configuration from plain data (what tomllib or to_dict(deep=True) gives).
        
        Every key is a field or a child of this configuration; a nested table or a list of tables is
        read the same way, from the defaults of its type. The keys not given keep the defaults.
        
        Parameters
        ----------
        data : dict
            Field and child names to values: numbers, booleans, strings (a choice), lists (a vector,
            a list of records) and dicts (a nested configuration).
        
        Returns
        -------
        TdeLqrConfig
            The configuration, checked as the constructor checks it.
        
        Raises
        ------
        ConfigError
            Naming the full path of the bad value, e.g. "reference.moves[1].duration[0]: must be > 0 and finite
            (got 0)", or of an unknown key with the closest known one, e.g. "plant.m22: unknown key;
            did you mean m2?" (its field is the path).
        """
    @staticmethod
    def members() -> list:
        """
        Return the members beyond the field table (nested configurations and the like).
        
        Returns
        -------
        list of dict
            One dict per member: name, type (numpydoc type) and doc.
        """
    def __eq__(self, arg0: typing.Any) -> typing.Any:
        ...
    def __getstate__(self) -> dict:
        ...
    def __init__(self, *, T: float = 0.002, M_const: numpy.typing.ArrayLike = ..., Q: numpy.typing.ArrayLike = ..., R: float = 1.0, acceleration: typing.Literal['velocity_difference', 'position_second_difference'] = 'velocity_difference', rope_range: numpy.typing.ArrayLike = ..., limit: ActuatorLimit | dict = ..., faults: FaultPolicy | dict = ..., nominal: CraneParams | dict = ...) -> None:
        """
        Build the configuration from keyword fields.
        
        Parameters
        ----------
        **kwargs
            Any of the fields (see the class docstring); the others keep their defaults.
        
        Raises
        ------
        ConfigError
            If a value is out of range or of the wrong type, or for an unknown keyword; its owner,
            field, value and rule say which (e.g. owner 'CraneParams', field 'm1', rule '> 0 and
            finite').
        """
    def __repr__(self) -> str:
        ...
    def __setstate__(self, arg0: dict) -> None:
        ...
    def replace(self, *, T: float = ..., M_const: numpy.typing.ArrayLike = ..., Q: numpy.typing.ArrayLike = ..., R: float = ..., acceleration: typing.Literal['velocity_difference', 'position_second_difference'] = ..., rope_range: numpy.typing.ArrayLike = ..., limit: ActuatorLimit | dict = ..., faults: FaultPolicy | dict = ..., nominal: CraneParams | dict = ...) -> TdeLqrConfig:
        """
        Return a copy with the given fields changed.
        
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
        ConfigError
            If a value is out of range or of the wrong type, or for an unknown keyword; its owner,
            field, value and rule say which (e.g. owner 'CraneParams', field 'm1', rule '> 0 and
            finite').
        """
    def to_dict(self, deep: bool = False) -> dict:
        """
        Return every field as a dict (the keyword arguments that rebuild this object).
        
        Parameters
        ----------
        deep : bool, optional
            Plain data all the way down (default False): the nested configurations and lists of them
            as dicts and lists, the vectors as lists; what from_dict() reads and a TOML writer writes.
        
        Returns
        -------
        dict
            Field name to value: float, int, bool, str (a choice) or numpy.ndarray (a vector, a list
            when deep), then the children (nested configurations, or their dicts when deep).
        """
    @property
    def M_const(self) -> numpy.typing.NDArray[numpy.float64]:
        """
        Nominal inertia of the TDE inner loop at T = 2 ms; at T it is M_const (T / 2 ms) sqrt(s(T)), s = tde_lqr_period_scale [kg]; range: each > 0 and finite; default: [0.7, 0.7].
        """
    @property
    def Q(self) -> numpy.typing.NDArray[numpy.float64]:
        """
        LQR weights per sample on [payload position error e_a + l1 th_hook + l2 th_payload, its rate, th_hook, th_payload, thd_hook, thd_payload] at T = 2 ms; at T the four swing weights are times s(T) = tde_lqr_period_scale(T); range: each > 0 and finite; default: [400.0, 40.0, 200.0, 200.0, 20.0, 20.0].
        """
    @property
    def R(self) -> float:
        """
        LQR weight per sample on the commanded acceleration; range: > 0 and finite; default: 1.0.
        """
    @property
    def T(self) -> float:
        """
        Control period the controller is designed for (DARE at this T) [s]; range: in [0.001, 0.01] and finite; default: 0.002.
        """
    @property
    def acceleration(self) -> str:
        """
        How the TDE estimates the accelerations it cannot measure; range: one of 'velocity_difference', 'position_second_difference'; default: 'velocity_difference'.
        """
    @property
    def faults(self) -> FaultPolicy:
        """
        Plausibility bounds and the hold-then-latch policy; default: FaultPolicy().
        """
    @property
    def limit(self) -> ActuatorLimit:
        """
        Actuator limit per axis; default: ActuatorLimit().
        """
    @property
    def nominal(self) -> CraneParams:
        """
        The controller's nominal plant: m1, m2, l1, l2, g, d_1 .. d_4 set the LQR gain; default: CraneParams().
        """
    @property
    def rope_range(self) -> numpy.typing.NDArray[numpy.float64]:
        """
        [shortest, longest] hook rope the gain is designed for (a grid of designs, interpolated at the measured length), 0 < shortest < longest; [0, 0]: no range, the single design at nominal l1 [m]; range: each >= 0 and finite; default: [0.0, 0.0].
        """
class ShaperConfig:
    """
    Input shaper on the reference: ZV, ZVD or EI per swing mode, the two modes convolved.
    
    Designed on the two swing modes of the nominal double pendulum at construction
    (docs/input_shaping.md).
    
    An immutable value: replace() returns a changed copy; every field is also a read-only
    property (see there for its unit and range).
    
    Parameters
    ----------
    kind : {'zv', 'zvd', 'ei', 'none'}, optional
        The shaper of each swing mode (zero vibration, and derivative, extra insensitive, or none);
        range: one of 'zv', 'zvd', 'ei', 'none'; default: 'zvd'.
    ei_tolerance : float, optional
        Residual vibration the EI shaper accepts at the nominal frequency (fraction); range: in (0,
        0.5] and finite; default: 0.05.
    rope_range : array_like, shape (2,), optional
        [shortest, longest] hook rope the shaper is designed for (impulses re-timed from the
        measured length), 0 < shortest < longest; [0, 0]: no range, the single shaper at nominal l1
        [m]; range: each >= 0 and finite; default: [0.0, 0.0].
    
    Raises
    ------
    ConfigError
        If a value is out of range or of the wrong type, or for an unknown keyword; its owner,
        field, value and rule say which (e.g. owner 'CraneParams', field 'm1', rule '> 0 and
        finite').
    """
    __hash__: typing.ClassVar[None] = None
    @staticmethod
    def field_names() -> list:
        """
        Return the names of every keyword: the fields of the table, then the other members.
        
        Returns
        -------
        list of str
            The keywords of the constructor, in the order of to_dict().
        """
    @staticmethod
    def fields() -> list:
        """
        Return the field table of this configuration.
        
        Returns
        -------
        list of dict
            One dict per field, in order: name, unit, doc, kind ('real', 'integer', 'choice' or
            'flag'), size (components), default, rule (as an error states it), lo, hi, lo_closed,
            hi_closed, allow_inf (the allowed range of every component) and choices (names, for a
            choice). The members beyond the table are listed by members().
        """
    @staticmethod
    def from_dict(data: typing.Any) -> ShaperConfig:
        """
        Build the configuration from plain data (what tomllib or to_dict(deep=True) gives).
        
        Every key is a field or a child of this configuration; a nested table or a list of tables is
        read the same way, from the defaults of its type. The keys not given keep the defaults.
        
        Parameters
        ----------
        data : dict
            Field and child names to values: numbers, booleans, strings (a choice), lists (a vector,
            a list of records) and dicts (a nested configuration).
        
        Returns
        -------
        ShaperConfig
            The configuration, checked as the constructor checks it.
        
        Raises
        ------
        ConfigError
            Naming the full path of the bad value, e.g. "reference.moves[1].duration[0]: must be > 0 and finite
            (got 0)", or of an unknown key with the closest known one, e.g. "plant.m22: unknown key;
            did you mean m2?" (its field is the path).
        """
    @staticmethod
    def members() -> list:
        """
        Return the members beyond the field table (nested configurations and the like).
        
        Returns
        -------
        list of dict
            One dict per member: name, type (numpydoc type) and doc.
        """
    def __eq__(self, arg0: typing.Any) -> typing.Any:
        ...
    def __getstate__(self) -> dict:
        ...
    def __init__(self, *, kind: typing.Literal['zv', 'zvd', 'ei', 'none'] = 'zvd', ei_tolerance: float = 0.05, rope_range: numpy.typing.ArrayLike = ...) -> None:
        """
        Build the configuration from keyword fields.
        
        Parameters
        ----------
        **kwargs
            Any of the fields (see the class docstring); the others keep their defaults.
        
        Raises
        ------
        ConfigError
            If a value is out of range or of the wrong type, or for an unknown keyword; its owner,
            field, value and rule say which (e.g. owner 'CraneParams', field 'm1', rule '> 0 and
            finite').
        """
    def __repr__(self) -> str:
        ...
    def __setstate__(self, arg0: dict) -> None:
        ...
    def replace(self, *, kind: typing.Literal['zv', 'zvd', 'ei', 'none'] = ..., ei_tolerance: float = ..., rope_range: numpy.typing.ArrayLike = ...) -> ShaperConfig:
        """
        Return a copy with the given fields changed.
        
        Parameters
        ----------
        **kwargs
            Fields to change, validated like the constructor's.
        
        Returns
        -------
        ShaperConfig
            The new configuration; this object is unchanged.
        
        Raises
        ------
        ConfigError
            If a value is out of range or of the wrong type, or for an unknown keyword; its owner,
            field, value and rule say which (e.g. owner 'CraneParams', field 'm1', rule '> 0 and
            finite').
        """
    def to_dict(self, deep: bool = False) -> dict:
        """
        Return every field as a dict (the keyword arguments that rebuild this object).
        
        Parameters
        ----------
        deep : bool, optional
            Plain data all the way down (default False): the nested configurations and lists of them
            as dicts and lists, the vectors as lists; what from_dict() reads and a TOML writer writes.
        
        Returns
        -------
        dict
            Field name to value: float, int, bool, str (a choice) or numpy.ndarray (a vector, a list
            when deep), then the children (nested configurations, or their dicts when deep).
        """
    @property
    def ei_tolerance(self) -> float:
        """
        Residual vibration the EI shaper accepts at the nominal frequency (fraction); range: in (0, 0.5] and finite; default: 0.05.
        """
    @property
    def kind(self) -> str:
        """
        The shaper of each swing mode (zero vibration, and derivative, extra insensitive, or none); range: one of 'zv', 'zvd', 'ei', 'none'; default: 'zvd'.
        """
    @property
    def rope_range(self) -> numpy.typing.NDArray[numpy.float64]:
        """
        [shortest, longest] hook rope the shaper is designed for (impulses re-timed from the measured length), 0 < shortest < longest; [0, 0]: no range, the single shaper at nominal l1 [m]; range: each >= 0 and finite; default: [0.0, 0.0].
        """
class ShapedPdConfig:
    """
    Input-shaping baseline: the shaped reference tracked by a PID trolley loop with feed-forward.
    
    The industrial baseline: the shaped reference tracked by a PID trolley loop with friction and
    inertia feed-forward (docs/input_shaping.md).
    
    An immutable value: replace() returns a changed copy; every field is also a read-only
    property (see there for its unit and range).
    
    Parameters
    ----------
    T : float, optional
        Control period the controller is designed for [s]; range: in [1e-05, 1] and finite; default:
        0.002.
    Kp : array_like, shape (2,), optional
        Proportional gain on the shaped position error [N/m]; range: each >= 0 and finite; default:
        [625.0, 1125.0].
    Kd : array_like, shape (2,), optional
        Derivative gain on the shaped velocity error [N s/m]; range: each >= 0 and finite; default:
        [225.0, 405.0].
    Ki : array_like, shape (2,), optional
        Integral gain on the shaped position error [N/(m s)]; range: each >= 0 and finite; default:
        [500.0, 900.0].
    friction_feedforward : bool, optional
        Add the nominal friction of eq. 1 at the shaped velocity; range: true or false; default:
        True.
    inertia_feedforward : bool, optional
        Add (M + m1 + m2) times the shaped acceleration; range: true or false; default: True.
    shaper : ShaperConfig, optional
        The input shaper on the reference; default: ShaperConfig().
    limit : ActuatorLimit, optional
        Actuator limit per axis; default: ActuatorLimit().
    faults : FaultPolicy, optional
        Plausibility bounds and the hold-then-latch policy; default: FaultPolicy().
    nominal : CraneParams, optional
        The controller's nominal plant: l1, l2, m1, m2, d_1 .. d_4 set the shaper, the masses and
        friction the feed-forward; default: CraneParams().
    
    Raises
    ------
    ConfigError
        If a value is out of range or of the wrong type, or for an unknown keyword; its owner,
        field, value and rule say which (e.g. owner 'CraneParams', field 'm1', rule '> 0 and
        finite').
    """
    __hash__: typing.ClassVar[None] = None
    @staticmethod
    def field_names() -> list:
        """
        Return the names of every keyword: the fields of the table, then the other members.
        
        Returns
        -------
        list of str
            The keywords of the constructor, in the order of to_dict().
        """
    @staticmethod
    def fields() -> list:
        """
        Return the field table of this configuration.
        
        Returns
        -------
        list of dict
            One dict per field, in order: name, unit, doc, kind ('real', 'integer', 'choice' or
            'flag'), size (components), default, rule (as an error states it), lo, hi, lo_closed,
            hi_closed, allow_inf (the allowed range of every component) and choices (names, for a
            choice). The members beyond the table are listed by members().
        """
    @staticmethod
    def from_dict(data: typing.Any) -> ShapedPdConfig:
        """
        Build the configuration from plain data (what tomllib or to_dict(deep=True) gives).
        
        Every key is a field or a child of this configuration; a nested table or a list of tables is
        read the same way, from the defaults of its type. The keys not given keep the defaults.
        
        Parameters
        ----------
        data : dict
            Field and child names to values: numbers, booleans, strings (a choice), lists (a vector,
            a list of records) and dicts (a nested configuration).
        
        Returns
        -------
        ShapedPdConfig
            The configuration, checked as the constructor checks it.
        
        Raises
        ------
        ConfigError
            Naming the full path of the bad value, e.g. "reference.moves[1].duration[0]: must be > 0 and finite
            (got 0)", or of an unknown key with the closest known one, e.g. "plant.m22: unknown key;
            did you mean m2?" (its field is the path).
        """
    @staticmethod
    def members() -> list:
        """
        Return the members beyond the field table (nested configurations and the like).
        
        Returns
        -------
        list of dict
            One dict per member: name, type (numpydoc type) and doc.
        """
    def __eq__(self, arg0: typing.Any) -> typing.Any:
        ...
    def __getstate__(self) -> dict:
        ...
    def __init__(self, *, T: float = 0.002, Kp: numpy.typing.ArrayLike = ..., Kd: numpy.typing.ArrayLike = ..., Ki: numpy.typing.ArrayLike = ..., friction_feedforward: bool = True, inertia_feedforward: bool = True, shaper: ShaperConfig | dict = ..., limit: ActuatorLimit | dict = ..., faults: FaultPolicy | dict = ..., nominal: CraneParams | dict = ...) -> None:
        """
        Build the configuration from keyword fields.
        
        Parameters
        ----------
        **kwargs
            Any of the fields (see the class docstring); the others keep their defaults.
        
        Raises
        ------
        ConfigError
            If a value is out of range or of the wrong type, or for an unknown keyword; its owner,
            field, value and rule say which (e.g. owner 'CraneParams', field 'm1', rule '> 0 and
            finite').
        """
    def __repr__(self) -> str:
        ...
    def __setstate__(self, arg0: dict) -> None:
        ...
    def replace(self, *, T: float = ..., Kp: numpy.typing.ArrayLike = ..., Kd: numpy.typing.ArrayLike = ..., Ki: numpy.typing.ArrayLike = ..., friction_feedforward: bool = ..., inertia_feedforward: bool = ..., shaper: ShaperConfig | dict = ..., limit: ActuatorLimit | dict = ..., faults: FaultPolicy | dict = ..., nominal: CraneParams | dict = ...) -> ShapedPdConfig:
        """
        Return a copy with the given fields changed.
        
        Parameters
        ----------
        **kwargs
            Fields to change, validated like the constructor's.
        
        Returns
        -------
        ShapedPdConfig
            The new configuration; this object is unchanged.
        
        Raises
        ------
        ConfigError
            If a value is out of range or of the wrong type, or for an unknown keyword; its owner,
            field, value and rule say which (e.g. owner 'CraneParams', field 'm1', rule '> 0 and
            finite').
        """
    def to_dict(self, deep: bool = False) -> dict:
        """
        Return every field as a dict (the keyword arguments that rebuild this object).
        
        Parameters
        ----------
        deep : bool, optional
            Plain data all the way down (default False): the nested configurations and lists of them
            as dicts and lists, the vectors as lists; what from_dict() reads and a TOML writer writes.
        
        Returns
        -------
        dict
            Field name to value: float, int, bool, str (a choice) or numpy.ndarray (a vector, a list
            when deep), then the children (nested configurations, or their dicts when deep).
        """
    @property
    def Kd(self) -> numpy.typing.NDArray[numpy.float64]:
        """
        Derivative gain on the shaped velocity error [N s/m]; range: each >= 0 and finite; default: [225.0, 405.0].
        """
    @property
    def Ki(self) -> numpy.typing.NDArray[numpy.float64]:
        """
        Integral gain on the shaped position error [N/(m s)]; range: each >= 0 and finite; default: [500.0, 900.0].
        """
    @property
    def Kp(self) -> numpy.typing.NDArray[numpy.float64]:
        """
        Proportional gain on the shaped position error [N/m]; range: each >= 0 and finite; default: [625.0, 1125.0].
        """
    @property
    def T(self) -> float:
        """
        Control period the controller is designed for [s]; range: in [1e-05, 1] and finite; default: 0.002.
        """
    @property
    def faults(self) -> FaultPolicy:
        """
        Plausibility bounds and the hold-then-latch policy; default: FaultPolicy().
        """
    @property
    def friction_feedforward(self) -> bool:
        """
        Add the nominal friction of eq. 1 at the shaped velocity; range: true or false; default: True.
        """
    @property
    def inertia_feedforward(self) -> bool:
        """
        Add (M + m1 + m2) times the shaped acceleration; range: true or false; default: True.
        """
    @property
    def limit(self) -> ActuatorLimit:
        """
        Actuator limit per axis; default: ActuatorLimit().
        """
    @property
    def nominal(self) -> CraneParams:
        """
        The controller's nominal plant: l1, l2, m1, m2, d_1 .. d_4 set the shaper, the masses and friction the feed-forward; default: CraneParams().
        """
    @property
    def shaper(self) -> ShaperConfig:
        """
        The input shaper on the reference; default: ShaperConfig().
        """
class DynamicsStatus(enum.IntEnum):
    """
    Outcome of a dynamics evaluation or plant step.
    """
    INVALID_STEP: typing.ClassVar[DynamicsStatus]
    NON_FINITE: typing.ClassVar[DynamicsStatus]
    OK: typing.ClassVar[DynamicsStatus]
    SINGULAR_MASS_MATRIX: typing.ClassVar[DynamicsStatus]
    @classmethod
    def __new__(cls, value):
        ...
    def __format__(self, format_spec):
        ...
class Plant:
    """
    The simulated crane: parameters, state and time, advanced by fixed-step RK4.
    
    The time starts at 0 and advances with each step().
    
    Parameters
    ----------
    params : CraneParams
        The crane.
    q0 : array_like, shape (6,)
        Initial coordinates [x, y, th1, th2, th3, th4] [m, m, rad, rad, rad, rad], finite; x, y in
        [-1000, 1000], the swing angles below pi/2 in magnitude (a scenario's ranges).
    qd0 : array_like, shape (6,)
        Initial rates [m/s, m/s, rad/s, rad/s, rad/s, rad/s], finite, each in [-100, 100].
    
    Raises
    ------
    ValueError
        If params is not a CraneParams, or q0 or qd0 has the wrong shape or a non-finite entry, or
        a swing angle of q0 is not below pi/2 in magnitude; the message names the argument.
    ConfigError
        If x, y or a rate is out of its range (e.g. "Plant.qd0[4] must be in [-100, 100]").
    
    Notes
    -----
    A Plant pickles and copies with its parameters, state and time.
    """
    def __copy__(self) -> Plant:
        """
        A copy (parameters, state, time).
        """
    def __deepcopy__(self, memo: dict) -> Plant:
        """
        A copy (parameters, state, time).
        """
    def __getstate__(self) -> tuple[CraneParams, numpy.typing.NDArray[numpy.float64], numpy.typing.NDArray[numpy.float64], float]:
        ...
    def __init__(self, params: CraneParams, q0: typing.Any, qd0: typing.Any) -> None:
        ...
    def __setstate__(self, arg0: tuple) -> None:
        ...
    def energy(self) -> float:
        """
        Return the total mechanical energy of the current state.
        
        Returns
        -------
        float
            E = T + V [J] (see total_energy).
        """
    def step(self, force: typing.Any, disturbance: typing.Any = None, dt: typing.SupportsFloat | typing.SupportsIndex = 0.0001) -> None:
        """
        Advance the state and time by one RK4 step with force and disturbance held.
        
        A dt outside (0, kMaxPlantStep] returns kInvalidStep; on any failure the state and time are
        unchanged.
        
        Parameters
        ----------
        force : array_like, shape (2,)
            Trolley forces [Fx, Fy] [N], finite.
        disturbance : array_like, shape (6,), optional
            D [N, N, N m, N m, N m, N m], finite; None (the default) means zero.
        dt : float, optional
            Step [s], in (0, 0.01] (default 1e-4; longer steps miss the swing).
        
        Raises
        ------
        ValueError
            If an argument is invalid (the message names it) or the step fails (singular mass matrix,
            non-finite result); the state and time are then unchanged.
        """
    @property
    def params(self) -> CraneParams:
        """
        The crane's parameters (CraneParams).
        """
    @property
    def q(self) -> numpy.typing.NDArray[numpy.float64]:
        """
        Coordinates [x, y, th1, th2, th3, th4] [m, m, rad, rad, rad, rad], shape (6,) (a copy).
        """
    @property
    def qd(self) -> numpy.typing.NDArray[numpy.float64]:
        """
        Rates of q [m/s, m/s, rad/s, rad/s, rad/s, rad/s], shape (6,) (a copy).
        """
    @property
    def t(self) -> float:
        """
        Time since construction [s].
        """
class Disturbance:
    """
    External disturbance D(t) of eq. 2, immutable.
    
    D has 6 entries, like q: forces on x, y [N] and generalised torques on th1 .. th4 [N m]. Build
    one with the static constructors none(), harmonic(), white_noise(), table() or
    paper_harmonic() (Table 1); Python has no public constructor.
    """
    __hash__: typing.ClassVar[None] = None
    @staticmethod
    def fields() -> list:
        """
        Return the field table of a disturbance: its fixed fields.
        
        Returns
        -------
        list of dict
            One dict per field (kind, amplitude, omega, phase, stddev, seed), as
            CraneParams.fields() lists them; a table's times and values are columns beside them.
        """
    @staticmethod
    def harmonic(amplitude: typing.Any, omega: typing.Any, phase: typing.Any) -> Disturbance:
        """
        Return a harmonic disturbance D_i = amplitude_i sin(omega_i t + phase_i).
        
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
    def none() -> Disturbance:
        """
        Return the zero disturbance.
        
        Returns
        -------
        Disturbance
            D(t) = 0, kind 'none'.
        """
    @staticmethod
    def paper_harmonic() -> Disturbance:
        """
        Return the harmonic disturbance of Table 1 of the paper.
        
        Returns
        -------
        Disturbance
            D = [8 sin(105 pi t + pi/6), 8 sin(85 pi t + 2 pi/3), 0.4 sin(85 pi t), 0.4 sin(85 pi t),
            0.4 sin(100 pi t), 0.4 sin(100 pi t)] [N, N, N m, N m, N m, N m].
        """
    @staticmethod
    def table(times: collections.abc.Sequence[typing.SupportsFloat | typing.SupportsIndex], values: typing.Annotated[numpy.typing.ArrayLike, numpy.float64]) -> Disturbance:
        """
        Return a sampled disturbance, linearly interpolated and held beyond the ends.
        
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
    def white_noise(stddev: typing.Any, seed: typing.SupportsInt | typing.SupportsIndex) -> Disturbance:
        """
        Return Gaussian white noise, one value per control period.
        
        The value of control period k (the simulator's sample index: t in [k T, (k + 1) T)) is
        N(0, stddev_i^2) from a seeded counter-based generator: the same seed gives the same numbers
        on every platform, whatever T. Evaluate it with at(t, interval) or sample(times, intervals).
        
        Parameters
        ----------
        stddev : array_like, shape (6,)
            Standard deviation per coordinate [N, N, N m, N m, N m, N m], each >= 0 and finite.
        seed : int
            Seed of the generator, in [0, 2**64).
        
        Returns
        -------
        Disturbance
            Kind 'white_noise'.
        
        Raises
        ------
        ValueError
            If an argument has the wrong type or shape (the message names it).
        ConfigError
            If a standard deviation is negative or not finite.
        """
    def __eq__(self, arg0: typing.Any) -> typing.Any:
        ...
    def __getstate__(self) -> dict:
        ...
    def __repr__(self) -> str:
        ...
    def __setstate__(self, arg0: dict) -> None:
        ...
    def at(self, t: typing.SupportsFloat | typing.SupportsIndex, interval: typing.Any = None) -> numpy.typing.NDArray[numpy.float64]:
        """
        Evaluate D at one time.
        
        Parameters
        ----------
        t : float
            Time [s].
        interval : int, optional
            The control period the time falls in (the simulator's sample index k, t in
            [k T, (k + 1) T)), in [0, 2**62]. Required for white noise, which is a function of it
            only, so every RK4 stage of one control period sees that period's value; the other
            kinds are functions of t only and ignore it (default None).
        
        Returns
        -------
        numpy.ndarray, shape (6,)
            D [N, N, N m, N m, N m, N m].
        
        Raises
        ------
        ValueError
            If t is not a finite real number, or interval is missing (white noise) or not an integer in
            range.
        """
    def sample(self, times: typing.Annotated[numpy.typing.ArrayLike, numpy.float64], intervals: typing.Any = None) -> numpy.typing.NDArray[numpy.float64]:
        """
        Evaluate D at many times.
        
        Parameters
        ----------
        times : array_like, shape (n,)
            Times [s] (an array of another shape is read in C order).
        intervals : array_like of int, shape (n,), optional
            The control period of each time (see at()); required for white noise (default None).
        
        Returns
        -------
        numpy.ndarray, shape (n, 6)
            D at each time [N, N, N m, N m, N m, N m].
        
        Raises
        ------
        ValueError
            If times is not an array of numbers, or intervals is missing (white noise), of another
            length or not integers in [0, 2**62].
        """
    def to_dict(self) -> dict:
        """
        Return all fields as a dict (also the pickle state).
        
        Returns
        -------
        dict
            kind (str), amplitude, omega, phase, stddev (numpy.ndarray, shape (6,)), seed (int),
            times (list of float, n) and values (list of float, 6 n, row by row).
        """
    @property
    def amplitude(self) -> numpy.typing.NDArray[numpy.float64]:
        """
        Harmonic amplitudes [N, N, N m, N m, N m, N m]; range: each finite; default: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0].
        """
    @property
    def kind(self) -> str:
        """
        Which constructor built it; range: one of 'none', 'harmonic', 'white_noise', 'table'; default: 'none'.
        """
    @property
    def omega(self) -> numpy.typing.NDArray[numpy.float64]:
        """
        Harmonic angular frequencies [rad/s]; range: each finite; default: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0].
        """
    @property
    def phase(self) -> numpy.typing.NDArray[numpy.float64]:
        """
        Harmonic phases [rad]; range: each finite; default: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0].
        """
    @property
    def seed(self) -> int:
        """
        Seed of the white noise's generator (0 for other kinds); range: an integer in [0, 18446744073709551615]; default: 0.
        """
    @property
    def stddev(self) -> numpy.typing.NDArray[numpy.float64]:
        """
        Standard deviations of the white noise [N, N, N m, N m, N m, N m]; range: each >= 0 and finite; default: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0].
        """
class ReferenceResult(enum.IntEnum):
    """
    Outcome of an OnlineReference command (OK and LIMITED took effect).
    """
    BAD_DURATION: typing.ClassVar[ReferenceResult]
    LIMITED: typing.ClassVar[ReferenceResult]
    NON_FINITE: typing.ClassVar[ReferenceResult]
    NO_LIMITS: typing.ClassVar[ReferenceResult]
    OK: typing.ClassVar[ReferenceResult]
    OUT_OF_RANGE: typing.ClassVar[ReferenceResult]
    @classmethod
    def __new__(cls, value):
        ...
    def __format__(self, format_spec):
        ...
class ReferenceSample:
    """
    The reference of the two trolley axes at one instant, immutable.
    
    The input of every controller's update(); OnlineReference.sample() returns one.
    
    Parameters
    ----------
    pos : array_like, shape (2,), optional
        Position [x_r, y_r] [m] (default [0, 0]).
    vel : array_like, shape (2,), optional
        Velocity [m/s] (default [0, 0]).
    acc : array_like, shape (2,), optional
        Acceleration [m/s^2] (default [0, 0]).
    
    Non-finite entries are accepted: a controller given one rejects that sample
    (MeasurementFault.NON_FINITE_REFERENCE).
    
    Raises
    ------
    ValueError
        If an argument does not have shape (2,) (the message names it).
    
    Attributes
    ----------
    pos : numpy.ndarray, shape (2,)
        Position [x_r, y_r] [m], shape (2,) (a copy).
    vel : numpy.ndarray, shape (2,)
        Velocity [m/s], shape (2,) (a copy).
    acc : numpy.ndarray, shape (2,)
        Acceleration [m/s^2], shape (2,) (a copy).
    """
    __hash__: typing.ClassVar[None] = None
    def __eq__(self, arg0: typing.Any) -> typing.Any:
        ...
    def __getitem__(self, key: str) -> typing.Any:
        """
        The field `key`, as to_dict()[key].
        """
    def __getstate__(self) -> dict:
        ...
    def __init__(self, *, pos: typing.Any = [0.0, 0.0], vel: typing.Any = [0.0, 0.0], acc: typing.Any = [0.0, 0.0]) -> None:
        ...
    def __repr__(self) -> str:
        ...
    def __setstate__(self, arg0: dict) -> None:
        ...
    def to_dict(self) -> dict:
        """
        Return the fields as a dict (also the pickle state).
        
        Returns
        -------
        dict
            One entry per field, by name.
        """
    @property
    def acc(self) -> numpy.typing.NDArray[numpy.float64]:
        """
        Acceleration [m/s^2], shape (2,) (a copy).
        """
    @property
    def pos(self) -> numpy.typing.NDArray[numpy.float64]:
        """
        Position [x_r, y_r] [m], shape (2,) (a copy).
        """
    @property
    def vel(self) -> numpy.typing.NDArray[numpy.float64]:
        """
        Velocity [m/s], shape (2,) (a copy).
        """
class QuinticReference:
    """
    Quintic rest-to-rest reference per trolley axis (eq. 23-24), immutable.
    
    x_r(t) = x0 + (xd - x0) (10 tau^3 - 15 tau^4 + 6 tau^5), tau = t / T_x, with zero velocity and
    acceleration at both ends; the start is held before t = 0, the goal after t = T_x (likewise y).
    OnlineReference plans the same polynomial, and this closed form is its independent check.
    
    Parameters
    ----------
    start : array_like, shape (2,), optional
        Start position [x0, y0] [m], each in [-1000, 1000] (default [0, 0]).
    goal : array_like, shape (2,), optional
        Goal position [m], each in [-1000, 1000] (default [3, 3]).
    duration : array_like, shape (2,), optional
        Travel times [T_x, T_y] [s], each > 0 and finite (default [30, 20]).
    
    Raises
    ------
    ValueError
        If an argument has the wrong shape; the message names it, e.g. "QuinticReference.start".
    ConfigError
        If a value is out of range (owner 'QuinticReference').
    """
    __hash__: typing.ClassVar[None] = None
    def __eq__(self, arg0: typing.Any) -> typing.Any:
        ...
    def __getstate__(self) -> tuple[numpy.typing.NDArray[numpy.float64], numpy.typing.NDArray[numpy.float64], numpy.typing.NDArray[numpy.float64]]:
        ...
    def __init__(self, start: typing.Any = [0.0, 0.0], goal: typing.Any = [3.0, 3.0], duration: typing.Any = [30.0, 20.0]) -> None:
        ...
    def __repr__(self) -> str:
        ...
    def __setstate__(self, arg0: tuple) -> None:
        ...
    def sample(self, t: typing.SupportsFloat | typing.SupportsIndex) -> tuple[numpy.typing.NDArray[numpy.float64], numpy.typing.NDArray[numpy.float64], numpy.typing.NDArray[numpy.float64]]:
        """
        Evaluate the reference at one time.
        
        Parameters
        ----------
        t : float
            Time [s], not NaN; before 0 the start is held, after the travel time the goal.
        
        Returns
        -------
        tuple of numpy.ndarray
            (position [m], velocity [m/s], acceleration [m/s^2]), each shape (2,).
        
        Raises
        ------
        ValueError
            If t is not a real number or is NaN.
        """
    @property
    def duration(self) -> numpy.typing.NDArray[numpy.float64]:
        """
        Travel times [T_x, T_y] [s], shape (2,).
        """
    @property
    def goal(self) -> numpy.typing.NDArray[numpy.float64]:
        """
        Goal position [m], shape (2,).
        """
    @property
    def start(self) -> numpy.typing.NDArray[numpy.float64]:
        """
        Start position [x0, y0] [m], shape (2,).
        """
class OnlineReference:
    """
    The online reference generator of the two trolley axes.
    
    Per axis it holds a position, plans the paper's quintic move (eq. 23-24) to a goal, or follows
    a jog velocity with acceleration and jerk limits. A new command may come at any time, in the
    middle of a move or a jog: the new plan starts from the current position, velocity and
    acceleration, so all three stay continuous. A refused command leaves the plan as it was and
    says why (ReferenceResult); only a wrong argument type or shape raises.
    
    Parameters
    ----------
    limits : ReferenceLimits, optional
        Limits of the generated motion (default ReferenceLimits(): unlimited, so every move needs
        a duration).
    
    Raises
    ------
    ValueError
        If limits is not a ReferenceLimits.
    """
    def __init__(self, limits: ReferenceLimits = ...) -> None:
        ...
    def mode(self, axis: typing.Any) -> str:
        """
        Return what an axis is doing.
        
        Parameters
        ----------
        axis : int
            0 (x) or 1 (y).
        
        Returns
        -------
        str
            'hold', 'move' or 'jog'.
        
        Raises
        ------
        ValueError
            If axis is not 0 or 1.
        """
    def move_end(self, axis: typing.Any) -> float:
        """
        Return when the current move of an axis ends.
        
        Parameters
        ----------
        axis : int
            0 (x) or 1 (y).
        
        Returns
        -------
        float
            The time the move was planned plus its duration [s]; -inf when holding, +inf when jogging.
        
        Raises
        ------
        ValueError
            If axis is not 0 or 1.
        """
    def reset(self, position: typing.Any, t: typing.SupportsFloat | typing.SupportsIndex) -> None:
        """
        Hold `position` from time t on (both axes at rest).
        
        A non-finite position or time, or a position beyond kMaxAbsPosition, is refused
        (NON_FINITE, OUT_OF_RANGE: the state is unchanged); Python raises ValueError instead.
        
        Parameters
        ----------
        position : array_like, shape (2,)
            [x, y] [m], finite, each in [-1000, 1000] (a scenario's range).
        t : float
            Time [s], finite.
        
        Raises
        ------
        ValueError
            If position does not have shape (2,), is not finite or out of range, or t is not finite.
        """
    def sample(self, t: typing.SupportsFloat | typing.SupportsIndex) -> ReferenceSample:
        """
        Return the reference at time t.
        
        Call it with non-decreasing t (once per control period); an earlier t returns the state at
        the latest time seen.
        
        Parameters
        ----------
        t : float
            Time [s], finite.
        
        Returns
        -------
        ReferenceSample
            Position, velocity and acceleration of both axes.
        
        Raises
        ------
        ValueError
            If t is not a finite real number.
        """
    def set_goal(self, goal: typing.Any, t: typing.SupportsFloat | typing.SupportsIndex, duration: typing.Any = None) -> ReferenceResult:
        """
        Plan a quintic move to `goal` from the reference's state at time t.
        
        Parameters
        ----------
        goal : array_like, shape (2,)
            [x, y] [m], each in [-1000, 1000] (a scenario's range; beyond, OUT_OF_RANGE).
        t : float
            Time the move starts [s] (at or after the latest sample time).
        duration : float or array_like of shape (2,), optional
            Duration of each axis' move [s]; a float serves both axes. None (the default) or a NaN
            entry derives the shortest duration within max_velocity and max_acceleration.
        
        Returns
        -------
        ReferenceResult
            OK or LIMITED when the command took effect; NON_FINITE, BAD_DURATION, NO_LIMITS or
            OUT_OF_RANGE when it was refused (the plan is then unchanged).
        
        Raises
        ------
        ValueError
            If goal or duration has the wrong shape, or t is not a real number.
        """
    def set_velocity(self, velocity: typing.Annotated[numpy.typing.ArrayLike, numpy.float64], t: typing.SupportsFloat | typing.SupportsIndex) -> ReferenceResult:
        """
        Jog: reach `velocity` with the acceleration and jerk limits, then hold it.
        
        Parameters
        ----------
        velocity : array_like, shape (2,)
            [xd, yd] [m/s]; beyond max_velocity it is commanded at max_velocity (LIMITED); beyond
            100 m/s it is refused (OUT_OF_RANGE).
        t : float
            Time the jog starts [s].
        
        Returns
        -------
        ReferenceResult
            OK or LIMITED when the command took effect; NON_FINITE, BAD_DURATION, NO_LIMITS or
            OUT_OF_RANGE when it was refused (the plan is then unchanged).
        
        Raises
        ------
        ValueError
            If velocity does not have shape (2,), or t is not a real number.
        """
    @property
    def limits(self) -> ReferenceLimits:
        """
        The limits of the generated motion (ReferenceLimits).
        """
class ControlStatus(enum.IntEnum):
    """
    Result of one controller update (ordered by severity).
    """
    FAULT: typing.ClassVar[ControlStatus]
    HOLDING_FORCE: typing.ClassVar[ControlStatus]
    OK: typing.ClassVar[ControlStatus]
    SATURATED: typing.ClassVar[ControlStatus]
    @classmethod
    def __new__(cls, value):
        ...
    def __format__(self, format_spec):
        ...
class MeasurementFault(enum.IntEnum):
    """
    Why a sample was rejected (NONE if it was accepted).
    """
    LATCHED: typing.ClassVar[MeasurementFault]
    MODEL_SINGULAR: typing.ClassVar[MeasurementFault]
    NONE: typing.ClassVar[MeasurementFault]
    NON_FINITE: typing.ClassVar[MeasurementFault]
    NON_FINITE_FORCE: typing.ClassVar[MeasurementFault]
    NON_FINITE_REFERENCE: typing.ClassVar[MeasurementFault]
    OUT_OF_RANGE: typing.ClassVar[MeasurementFault]
    TIME_JUMP: typing.ClassVar[MeasurementFault]
    TIME_NOT_INCREASING: typing.ClassVar[MeasurementFault]
    @classmethod
    def __new__(cls, value):
        ...
    def __format__(self, format_spec):
        ...
class ControlOutput:
    """
    What one update() of a controller gives, immutable.
    
    Caller-owned in C++, so the real-time path never allocates.
    
    On a rejected sample (status HOLDING_FORCE or FAULT) only force, status, fault and reference
    are meaningful: s, e, e_a, f_hat and qdd_est are NaN (not computed) and unclipped = force.
    What s, e and f_hat hold depends on the controller (see its update()).
    
    Attributes
    ----------
    force : numpy.ndarray, shape (2,)
        Command to apply, [Fx, Fy] [N] (after the actuator limit).
    unclipped : numpy.ndarray, shape (2,)
        The law's command before the actuator limit [N].
    s : numpy.ndarray, shape (2,)
        Sliding surface (the controller's update() says what it holds).
    e : numpy.ndarray, shape (2,)
        Combined error (the controller's update() says what it holds).
    e_a : numpy.ndarray, shape (2,)
        Tracking error q_a - q_r [m].
    f_hat : numpy.ndarray, shape (2,)
        Lumped-term estimate [N] (see the controller's update()).
    qdd_est : numpy.ndarray, shape (6,)
        Acceleration estimate of the TDE buffer, shape (6,).
    speed : numpy.ndarray, shape (2,)
        Trolley speed command [m/s]; NaN from a force-only controller.
    reference : ReferenceSample
        The reference sample update() was given.
    status : ControlStatus
        OK, SATURATED, HOLDING_FORCE or FAULT.
    fault : MeasurementFault
        Why the sample was rejected (NONE if it was accepted).
    """
    __hash__: typing.ClassVar[None] = None
    def __eq__(self, arg0: typing.Any) -> typing.Any:
        ...
    def __getitem__(self, key: str) -> typing.Any:
        """
        The field `key`, as to_dict()[key].
        """
    def __getstate__(self) -> dict:
        ...
    def __repr__(self) -> str:
        ...
    def __setstate__(self, arg0: dict) -> None:
        ...
    def to_dict(self) -> dict:
        """
        Return the fields as a dict (also the pickle state).
        
        Returns
        -------
        dict
            One entry per field, by name.
        """
    @property
    def e(self) -> numpy.typing.NDArray[numpy.float64]:
        """
        Combined error (the controller's update() says what it holds).
        """
    @property
    def e_a(self) -> numpy.typing.NDArray[numpy.float64]:
        """
        Tracking error q_a - q_r [m].
        """
    @property
    def f_hat(self) -> numpy.typing.NDArray[numpy.float64]:
        """
        Lumped-term estimate [N] (see the controller's update()).
        """
    @property
    def fault(self) -> MeasurementFault:
        """
        Why the sample was rejected (NONE if it was accepted).
        """
    @property
    def force(self) -> numpy.typing.NDArray[numpy.float64]:
        """
        Command to apply, [Fx, Fy] [N] (after the actuator limit).
        """
    @property
    def qdd_est(self) -> numpy.typing.NDArray[numpy.float64]:
        """
        Acceleration estimate of the TDE buffer, shape (6,).
        """
    @property
    def reference(self) -> ReferenceSample:
        """
        The reference sample update() was given.
        """
    @property
    def s(self) -> numpy.typing.NDArray[numpy.float64]:
        """
        Sliding surface (the controller's update() says what it holds).
        """
    @property
    def speed(self) -> numpy.typing.NDArray[numpy.float64]:
        """
        Trolley speed command [m/s]; NaN from a force-only controller.
        """
    @property
    def status(self) -> ControlStatus:
        """
        OK, SATURATED, HOLDING_FORCE or FAULT.
        """
    @property
    def unclipped(self) -> numpy.typing.NDArray[numpy.float64]:
        """
        The law's command before the actuator limit [N].
        """
class Controller:
    """
    Real-time controller interface; subclass it to write a controller in Python.
    
    The base class of AsmcTde, SmcSac and TdeLqr. A Python subclass defines
    update(self, q, qd, reference, t) returning the force [Fx, Fy] [N] (a length-2 sequence, or a
    dict with key "force"), optionally reset(self), and its period (here, or as a class attribute
    or property `period`); it then runs in _simulate like the built-in controllers, behind the same
    fault policy: an invalid measurement or a non-finite force holds the last force, then latches
    zero force; an exception in update stops the run and is raised by _simulate.
    
    update() is noexcept, allocates nothing, takes no lock and runs in bounded time; configuration
    errors are caught at construction, never there. A C++ controller derives from it the same way
    and runs in the simulator like the built-in ones (examples/custom_controller/).
    
    Parameters
    ----------
    period : float, optional
        Sampling period T [s] (default None: the subclass defines `period`).
    name : str, optional
        Name of the controller (default 'python'; a subclass may define `name` instead).
    faults : FaultPolicy, optional
        Plausibility bounds and the hold-then-latch policy (default FaultPolicy()).
    limit : ActuatorLimit, optional
        Actuator limit applied to the force returned by update (default ActuatorLimit(): none).
    
    Raises
    ------
    ValueError
        If an argument has the wrong type.
    """
    def __init__(self, period: typing.Any = None, name: str = 'python', faults: FaultPolicy = ..., limit: ActuatorLimit = ...) -> None:
        ...
    def reset(self) -> None:
        """
        Clear the history and a latched fault; the next update() is treated as the first sample.
        """
    def update(self, q: typing.Annotated[numpy.typing.ArrayLike, numpy.float64], qd: typing.Annotated[numpy.typing.ArrayLike, numpy.float64], reference: ReferenceSample, t: typing.SupportsFloat | typing.SupportsIndex, applied_force: typing.Any = None) -> ControlOutput:
        """
        Compute the force of one control sample.
        
        Call it once every period T with the sample's time; samples that never arrive are
        accounted for from the time stamps. An invalid sample (non-finite, outside the plausibility bounds, time not increasing,
        a non-finite reference) is handled by the fault policy (status and fault), never raised.
        In C++ the measurement m (q, qd, the applied force) is the one taken at `time`; update()
        writes `out` and returns its status.
        
        Parameters
        ----------
        q : array_like, shape (6,)
            Measured coordinates [x, y, th1, th2, th3, th4] [m, m, rad, rad, rad, rad].
        qd : array_like, shape (6,)
            Measured rates [m/s, m/s, rad/s, rad/s, rad/s, rad/s].
        reference : ReferenceSample
            The reference of this instant (e.g. OnlineReference.sample(t)); a non-finite entry is
            rejected as NON_FINITE_REFERENCE.
        t : float
            Sample time [s].
        applied_force : array_like, shape (2,), optional
            The force the drives report they applied, per axis the mean over the last period [N]; NaN
            (or omitted) where not reported: the TDE-based laws then use the force they commanded.
        
        Returns
        -------
        ControlOutput
            force, unclipped, e_a, qdd_est, status and fault as ControlOutput describes them; here
            s is NaN for a controller without a sliding surface.
            e is NaN if not computed.
            f_hat is NaN if not computed.
        
        Raises
        ------
        ValueError
            If q or qd does not have shape (6,), reference is not a ReferenceSample, or t is not a real
            number.
        """
    @property
    def name(self) -> str:
        """
        Controller name: 'asmc_tde', 'smc_sac_model', 'smc_sac_plain', 'tde_lqr' or a subclass's.
        """
    @property
    def period(self) -> float:
        """
        Sampling period T the controller was designed for [s].
        """
class AsmcTde(Controller):
    """
    ASMC-TDE controller of the paper (eq. 7-12).
    
    F = f_hat + M_const (qdd_ac - Lambda sw(s) - K s), f_hat = F(t - T) - M_const qdd_a(t - T).
    
    Parameters
    ----------
    config : SlidingModeConfig, optional
        Gains of ASMC-TDE (eq. 10) and of the SMC-SAC baseline (eq. 25); the defaults are Table 1's
        ASMC-TDE gains. Default: Table 1's gains, SlidingModeConfig().
    
    Raises
    ------
    ValueError
        If config is not a SlidingModeConfig.
    ConfigError
        If the configuration is invalid.
    """
    def __copy__(self) -> AsmcTde:
        """
        A copy with the full state (its TDE history and fault state).
        """
    def __deepcopy__(self, memo: dict) -> AsmcTde:
        """
        A copy with the full state (its TDE history and fault state).
        """
    def __getstate__(self) -> tuple:
        ...
    def __init__(self, config: SlidingModeConfig = ...) -> None:
        ...
    def __setstate__(self, arg0: tuple) -> None:
        ...
    def update(self, q: typing.Annotated[numpy.typing.ArrayLike, numpy.float64], qd: typing.Annotated[numpy.typing.ArrayLike, numpy.float64], reference: ReferenceSample, t: typing.SupportsFloat | typing.SupportsIndex, applied_force: typing.Any = None) -> ControlOutput:
        """
        Compute the force of one control sample.
        
        Call it once every period T with the sample's time; samples that never arrive are
        accounted for from the time stamps. An invalid sample (non-finite, outside the plausibility bounds, time not increasing,
        a non-finite reference) is handled by the fault policy (status and fault), never raised.
        In C++ the measurement m (q, qd, the applied force) is the one taken at `time`; update()
        writes `out` and returns its status.
        
        Parameters
        ----------
        q : array_like, shape (6,)
            Measured coordinates [x, y, th1, th2, th3, th4] [m, m, rad, rad, rad, rad].
        qd : array_like, shape (6,)
            Measured rates [m/s, m/s, rad/s, rad/s, rad/s, rad/s].
        reference : ReferenceSample
            The reference of this instant (e.g. OnlineReference.sample(t)); a non-finite entry is
            rejected as NON_FINITE_REFERENCE.
        t : float
            Sample time [s].
        applied_force : array_like, shape (2,), optional
            The force the drives report they applied, per axis the mean over the last period [N]; NaN
            (or omitted) where not reported: the TDE-based laws then use the force they commanded.
        
        Returns
        -------
        ControlOutput
            force, unclipped, e_a, qdd_est, status and fault as ControlOutput describes them; here
            s is the sliding surface s = ed + Gamma e (eq. 8) [m/s].
            e is the combined error e = q_a - q_r - q_lu (eq. 7) [m].
            f_hat is the lumped-term estimate f_hat = F(t - T) - M_const qdd_a(t - T) (eq. 12) [N].
        
        Raises
        ------
        ValueError
            If q or qd does not have shape (6,), reference is not a ReferenceSample, or t is not a real
            number.
        """
    @property
    def config(self) -> SlidingModeConfig:
        """
        The config it was built with.
        """
class SmcSac(Controller):
    """
    SMC-SAC baseline (eq. 25) in one of its two readings.
    
    F = f_a + M_const (qdd_ac - Lambda_s sw(s) - K_s s); the paper does not say where f_a comes
    from (docs/controllers.md).
    
    Parameters
    ----------
    reading : {'model', 'plain'}, optional
        'model' (the default): f_a from the nominal model, F = M_a(q) u + h_a(q, qd);
        'plain': f_a = 0, F = M_const u.
    config : SlidingModeConfig, optional
        Gains of ASMC-TDE (eq. 10) and of the SMC-SAC baseline (eq. 25); the defaults are Table 1's
        ASMC-TDE gains. Default: the baseline's gains, SlidingModeConfig.smc_sac_defaults().
    
    Raises
    ------
    ValueError
        If reading is not one of its values, or config is not a SlidingModeConfig.
    ConfigError
        If the configuration is invalid.
    """
    def __copy__(self) -> SmcSac:
        """
        A copy with the full state (its TDE history and fault state).
        """
    def __deepcopy__(self, memo: dict) -> SmcSac:
        """
        A copy with the full state (its TDE history and fault state).
        """
    def __getstate__(self) -> tuple:
        ...
    def __init__(self, reading: str = 'model', config: SlidingModeConfig = ...) -> None:
        ...
    def __setstate__(self, arg0: tuple) -> None:
        ...
    def update(self, q: typing.Annotated[numpy.typing.ArrayLike, numpy.float64], qd: typing.Annotated[numpy.typing.ArrayLike, numpy.float64], reference: ReferenceSample, t: typing.SupportsFloat | typing.SupportsIndex, applied_force: typing.Any = None) -> ControlOutput:
        """
        Compute the force of one control sample.
        
        Call it once every period T with the sample's time; samples that never arrive are
        accounted for from the time stamps. An invalid sample (non-finite, outside the plausibility bounds, time not increasing,
        a non-finite reference) is handled by the fault policy (status and fault), never raised.
        In C++ the measurement m (q, qd, the applied force) is the one taken at `time`; update()
        writes `out` and returns its status.
        
        Parameters
        ----------
        q : array_like, shape (6,)
            Measured coordinates [x, y, th1, th2, th3, th4] [m, m, rad, rad, rad, rad].
        qd : array_like, shape (6,)
            Measured rates [m/s, m/s, rad/s, rad/s, rad/s, rad/s].
        reference : ReferenceSample
            The reference of this instant (e.g. OnlineReference.sample(t)); a non-finite entry is
            rejected as NON_FINITE_REFERENCE.
        t : float
            Sample time [s].
        applied_force : array_like, shape (2,), optional
            The force the drives report they applied, per axis the mean over the last period [N]; NaN
            (or omitted) where not reported: the TDE-based laws then use the force they commanded.
        
        Returns
        -------
        ControlOutput
            force, unclipped, e_a, qdd_est, status and fault as ControlOutput describes them; here
            s is the sliding surface s = ed + Gamma e (eq. 8) [m/s].
            e is the combined error e = q_a - q_r - q_lu (eq. 7) [m].
            f_hat is f_a as the nominal model sees it ('model'), zero ('plain') [N].
        
        Raises
        ------
        ValueError
            If q or qd does not have shape (6,), reference is not a ReferenceSample, or t is not a real
            number.
        """
    @property
    def config(self) -> SlidingModeConfig:
        """
        The config it was built with.
        """
    @property
    def reading(self) -> str:
        """
        The reading it was built with.
        """
class TdeLqr(Controller):
    """
    TDE-LQR: the TDE inner loop of ASMC-TDE with an LQR outer loop on error and swing.
    
    F = f_hat + M_const v, v = qdd_r - K z per axis, z = [e_a, ed_a, th_hook, th_payload,
    thd_hook, thd_payload] (docs/controllers.md, "TDE-LQR").
    
    Parameters
    ----------
    config : TdeLqrConfig, optional
        TDE-LQR: the TDE inner loop of ASMC-TDE under an LQR outer loop on the linearised swing.
        Default: TdeLqrConfig(); the gains are computed from the nominal model at construction.
    
    Raises
    ------
    ValueError
        If config is not a TdeLqrConfig.
    ConfigError
        If the configuration is invalid, or no stabilising LQR gain exists for it.
    """
    def __copy__(self) -> TdeLqr:
        """
        A copy with the full state (its TDE history and fault state).
        """
    def __deepcopy__(self, memo: dict) -> TdeLqr:
        """
        A copy with the full state (its TDE history and fault state).
        """
    def __getstate__(self) -> tuple:
        ...
    def __init__(self, config: TdeLqrConfig = ...) -> None:
        ...
    def __setstate__(self, arg0: tuple) -> None:
        ...
    def update(self, q: typing.Annotated[numpy.typing.ArrayLike, numpy.float64], qd: typing.Annotated[numpy.typing.ArrayLike, numpy.float64], reference: ReferenceSample, t: typing.SupportsFloat | typing.SupportsIndex, applied_force: typing.Any = None) -> ControlOutput:
        """
        Compute the force of one control sample.
        
        Call it once every period T with the sample's time; samples that never arrive are
        accounted for from the time stamps. An invalid sample (non-finite, outside the plausibility bounds, time not increasing,
        a non-finite reference) is handled by the fault policy (status and fault), never raised.
        In C++ the measurement m (q, qd, the applied force) is the one taken at `time`; update()
        writes `out` and returns its status.
        
        Parameters
        ----------
        q : array_like, shape (6,)
            Measured coordinates [x, y, th1, th2, th3, th4] [m, m, rad, rad, rad, rad].
        qd : array_like, shape (6,)
            Measured rates [m/s, m/s, rad/s, rad/s, rad/s, rad/s].
        reference : ReferenceSample
            The reference of this instant (e.g. OnlineReference.sample(t)); a non-finite entry is
            rejected as NON_FINITE_REFERENCE.
        t : float
            Sample time [s].
        applied_force : array_like, shape (2,), optional
            The force the drives report they applied, per axis the mean over the last period [N]; NaN
            (or omitted) where not reported: the TDE-based laws then use the force they commanded.
        
        Returns
        -------
        ControlOutput
            force, unclipped, e_a, qdd_est, status and fault as ControlOutput describes them; here
            s is the outer loop's correction K z, logged in place of a surface [m/s^2].
            e is the tracking error q_a - q_r, as e_a [m].
            f_hat is the lumped-term estimate f_hat = F(t - T) - M_const qdd_a(t - T) (eq. 12) [N].
        
        Raises
        ------
        ValueError
            If q or qd does not have shape (6,), reference is not a ReferenceSample, or t is not a real
            number.
        """
    @property
    def config(self) -> TdeLqrConfig:
        """
        The config it was built with.
        """
    @property
    def design_weights(self) -> numpy.typing.NDArray[numpy.float64]:
        """
        The weights on z the DARE was solved with at T: TdeLqrConfig.Q with its four swing entries times tde_lqr_period_scale(T), shape (6,).
        """
    @property
    def gain(self) -> numpy.typing.NDArray[numpy.float64]:
        """
        Discrete state-feedback gains K, shape (2, 7): rows x, y; columns the entries of z (see TdeLqrConfig.Q), then w = qdd_est_a - qdd_r.
        """
    @property
    def inertia(self) -> numpy.typing.NDArray[numpy.float64]:
        """
        The TDE's nominal inertia at T, M_const (T / 2 ms) tde_lqr_period_scale(T) [kg], shape (2,).
        """
    @property
    def lag_gain(self) -> numpy.typing.NDArray[numpy.float64]:
        """
        Lag gain gamma = inertia / moving mass of the inner-loop model, shape (2,).
        """
    @property
    def riccati_residual(self) -> numpy.typing.NDArray[numpy.float64]:
        """
        Relative DARE residual of each axis' solve (checked <= 1e-9 at construction), shape (2,).
        """
class ShapedPd(Controller):
    """
    Input-shaping baseline: the shaped reference tracked by a PID trolley loop.
    
    F = m_a a_s + F_r(v_s) + Kp (x_s - x) + Kd (v_s - xd) + Ki int (x_s - x) dt per axis, where
    (x_s, v_s, a_s) is the cycle's reference through a ZV, ZVD or EI shaper designed on the two
    swing modes of the nominal double pendulum (docs/input_shaping.md).
    
    Parameters
    ----------
    config : ShapedPdConfig, optional
        Input-shaping baseline: the shaped reference tracked by a PID trolley loop with
        feed-forward. Default: ShapedPdConfig(); the shaper is designed at construction.
    
    Raises
    ------
    ValueError
        If config is not a ShapedPdConfig.
    ConfigError
        If the configuration is invalid, or the nominal plant has no two under-damped swing modes.
    """
    def __copy__(self) -> ShapedPd:
        """
        A copy with the full state (its TDE history and fault state).
        """
    def __deepcopy__(self, memo: dict) -> ShapedPd:
        """
        A copy with the full state (its TDE history and fault state).
        """
    def __getstate__(self) -> tuple:
        ...
    def __init__(self, config: ShapedPdConfig = ...) -> None:
        ...
    def __setstate__(self, arg0: tuple) -> None:
        ...
    def update(self, q: typing.Annotated[numpy.typing.ArrayLike, numpy.float64], qd: typing.Annotated[numpy.typing.ArrayLike, numpy.float64], reference: ReferenceSample, t: typing.SupportsFloat | typing.SupportsIndex, applied_force: typing.Any = None) -> ControlOutput:
        """
        Compute the force of one control sample.
        
        Call it once every period T with the sample's time; samples that never arrive are
        accounted for from the time stamps. An invalid sample (non-finite, outside the plausibility bounds, time not increasing,
        a non-finite reference) is handled by the fault policy (status and fault), never raised.
        In C++ the measurement m (q, qd, the applied force) is the one taken at `time`; update()
        writes `out` and returns its status.
        
        Parameters
        ----------
        q : array_like, shape (6,)
            Measured coordinates [x, y, th1, th2, th3, th4] [m, m, rad, rad, rad, rad].
        qd : array_like, shape (6,)
            Measured rates [m/s, m/s, rad/s, rad/s, rad/s, rad/s].
        reference : ReferenceSample
            The reference of this instant (e.g. OnlineReference.sample(t)); a non-finite entry is
            rejected as NON_FINITE_REFERENCE.
        t : float
            Sample time [s].
        applied_force : array_like, shape (2,), optional
            The force the drives report they applied, per axis the mean over the last period [N]; NaN
            (or omitted) where not reported: the TDE-based laws then use the force they commanded.
        
        Returns
        -------
        ControlOutput
            force, unclipped, e_a, qdd_est, status and fault as ControlOutput describes them; here
            s is NaN (no sliding surface).
            e is the tracking error against the shaped reference, q_a - q_s [m].
            f_hat is NaN (no estimate).
        
        Raises
        ------
        ValueError
            If q or qd does not have shape (6,), reference is not a ReferenceSample, or t is not a real
            number.
        """
    @property
    def config(self) -> ShapedPdConfig:
        """
        The config it was built with.
        """
    @property
    def delay(self) -> float:
        """
        The shaper's delay, its last impulse time over both axes [s].
        """
    @property
    def impulses(self) -> dict:
        """
        The impulse sequence of each axis: {'x': (times [s], amplitudes), 'y': ...}, the two modes' shapers convolved.
        """
    @property
    def modes(self) -> numpy.typing.NDArray[numpy.float64]:
        """
        The swing modes the shaper was designed on, shape (2, 2, 2): [axis x/y][mode slow/fast][omega rad/s, zeta].
        """
class ShapedAsmcTde(Controller):
    """
    ASMC-TDE fed the shaped reference: input shaping into the paper's controller.
    
    The cycle's reference goes through a ZV, ZVD or EI shaper designed on the two swing modes of
    the nominal double pendulum (docs/input_shaping.md), then into AsmcTde unchanged.
    
    Parameters
    ----------
    config : SlidingModeConfig, optional
        Gains of ASMC-TDE (eq. 10) and of the SMC-SAC baseline (eq. 25); the defaults are Table 1's
        ASMC-TDE gains. Default: Table 1's, SlidingModeConfig.asmc_tde_defaults().
    shaper : ShaperConfig, optional
        Input shaper on the reference: ZV, ZVD or EI per swing mode, the two modes convolved.
        Default: ShaperConfig(): ZVD.
    
    Raises
    ------
    ValueError
        If config is not a SlidingModeConfig, or shaper is not a ShaperConfig.
    ConfigError
        If a configuration is invalid.
    """
    def __copy__(self) -> ShapedAsmcTde:
        """
        A copy with the full state (its TDE history and fault state).
        """
    def __deepcopy__(self, memo: dict) -> ShapedAsmcTde:
        """
        A copy with the full state (its TDE history and fault state).
        """
    def __getstate__(self) -> tuple:
        ...
    def __init__(self, config: SlidingModeConfig = ..., shaper: ShaperConfig = ...) -> None:
        ...
    def __setstate__(self, arg0: tuple) -> None:
        ...
    def update(self, q: typing.Annotated[numpy.typing.ArrayLike, numpy.float64], qd: typing.Annotated[numpy.typing.ArrayLike, numpy.float64], reference: ReferenceSample, t: typing.SupportsFloat | typing.SupportsIndex, applied_force: typing.Any = None) -> ControlOutput:
        """
        Compute the force of one control sample.
        
        Call it once every period T with the sample's time; samples that never arrive are
        accounted for from the time stamps. An invalid sample (non-finite, outside the plausibility bounds, time not increasing,
        a non-finite reference) is handled by the fault policy (status and fault), never raised.
        In C++ the measurement m (q, qd, the applied force) is the one taken at `time`; update()
        writes `out` and returns its status.
        
        Parameters
        ----------
        q : array_like, shape (6,)
            Measured coordinates [x, y, th1, th2, th3, th4] [m, m, rad, rad, rad, rad].
        qd : array_like, shape (6,)
            Measured rates [m/s, m/s, rad/s, rad/s, rad/s, rad/s].
        reference : ReferenceSample
            The reference of this instant (e.g. OnlineReference.sample(t)); a non-finite entry is
            rejected as NON_FINITE_REFERENCE.
        t : float
            Sample time [s].
        applied_force : array_like, shape (2,), optional
            The force the drives report they applied, per axis the mean over the last period [N]; NaN
            (or omitted) where not reported: the TDE-based laws then use the force they commanded.
        
        Returns
        -------
        ControlOutput
            force, unclipped, e_a, qdd_est, status and fault as ControlOutput describes them; here
            s is the sliding surface s = ed + Gamma e (eq. 8) [m/s].
            e is the combined error e = q_a - q_r - q_lu (eq. 7) [m].
            f_hat is the lumped-term estimate f_hat = F(t - T) - M_const qdd_a(t - T) (eq. 12) [N].
        
        Raises
        ------
        ValueError
            If q or qd does not have shape (6,), reference is not a ReferenceSample, or t is not a real
            number.
        """
    @property
    def config(self) -> SlidingModeConfig:
        """
        The config it was built with.
        """
    @property
    def delay(self) -> float:
        """
        The shaper's delay, its last impulse time over both axes [s].
        """
    @property
    def impulses(self) -> dict:
        """
        The impulse sequence of each axis: {'x': (times [s], amplitudes), 'y': ...}, the two modes' shapers convolved.
        """
    @property
    def modes(self) -> numpy.typing.NDArray[numpy.float64]:
        """
        The swing modes the shaper was designed on, shape (2, 2, 2): [axis x/y][mode slow/fast][omega rad/s, zeta].
        """
    @property
    def shaper(self) -> ShaperConfig:
        """
        The shaper it was built with.
        """
class SensorConfig:
    """
    The measurement chain per channel [x, y, th1, th2, th3, th4]: what the controller's host reads of the plant.
    
    Per channel [x, y, th1, th2, th3, th4]; velocities are never measured. The defaults
    are the ideal sensors (docs/sensing.md).
    
    An immutable value: replace() returns a changed copy; every field is also a read-only
    property (see there for its unit and range).
    
    Parameters
    ----------
    measured : array_like, shape (6,), optional
        1 if the channel is measured, 0 if not; range: each in [0, 1] and finite; default: [1.0,
        1.0, 1.0, 1.0, 1.0, 1.0].
    resolution : array_like, shape (6,), optional
        Quantisation step (0: none) [m, rad]; range: each in [0, 1] and finite; default: [0.0, 0.0,
        0.0, 0.0, 0.0, 0.0].
    noise_std : array_like, shape (6,), optional
        Standard deviation of the Gaussian noise of each sample [m, rad]; range: each in [0, 1] and
        finite; default: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0].
    bias : array_like, shape (6,), optional
        Constant offset of the reading [m, rad]; range: each in [-1, 1] and finite; default: [0.0,
        0.0, 0.0, 0.0, 0.0, 0.0].
    latency : array_like, shape (6,), optional
        Delay of the reading, whole control periods [s]; range: each in [0, 1] and finite; default:
        [0.0, 0.0, 0.0, 0.0, 0.0, 0.0].
    period : array_like, shape (6,), optional
        Sample period, a whole number of control periods (0: every control period) [s]; range: each
        in [0, 1] and finite; default: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0].
    dropout_fraction : array_like, shape (6,), optional
        Expected fraction of the channel's samples that read NaN; range: each in [0, 0.5] and
        finite; default: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0].
    dropout_length : int, optional
        Sensor samples per dropout burst; range: an integer in [1, 1000]; default: 1.
    seed : int, optional
        Seed of the noise and dropout streams; range: an integer in [0, 4294967295]; default: 1.
    force_measured : array_like, shape (2,), optional
        1 if the drive of the axis [x, y] reports the force it applied, 0 if not; range: each in [0,
        1] and finite; default: [1.0, 1.0].
    force_resolution : array_like, shape (2,), optional
        Quantisation step of the applied-force report (0: none) [N]; range: each in [0, 1e+07] and
        finite; default: [0.0, 0.0].
    force_noise_std : array_like, shape (2,), optional
        Standard deviation of the Gaussian noise of the applied-force report [N]; range: each in [0,
        1e+07] and finite; default: [0.0, 0.0].
    force_latency : array_like, shape (2,), optional
        Delay of the applied-force report, whole control periods [s]; range: each in [0, 1] and
        finite; default: [0.0, 0.0].
    rope_resolution : float, optional
        Quantisation step of the hoist encoder's rope length (0: none) [m]; range: in [0, 1] and
        finite; default: 0.0.
    rope_latency : float, optional
        Delay of the hoist encoder's reading, whole control periods [s]; range: in [0, 1] and
        finite; default: 0.0.
    rope_dropout_fraction : float, optional
        Expected fraction of the hoist encoder's samples that read NaN; range: in [0, 0.5] and
        finite; default: 0.0.
    
    Raises
    ------
    ConfigError
        If a value is out of range or of the wrong type, or for an unknown keyword; its owner,
        field, value and rule say which (e.g. owner 'CraneParams', field 'm1', rule '> 0 and
        finite').
    """
    __hash__: typing.ClassVar[None] = None
    @staticmethod
    def field_names() -> list:
        """
        Return the names of every keyword: the fields of the table, then the other members.
        
        Returns
        -------
        list of str
            The keywords of the constructor, in the order of to_dict().
        """
    @staticmethod
    def fields() -> list:
        """
        Return the field table of this configuration.
        
        Returns
        -------
        list of dict
            One dict per field, in order: name, unit, doc, kind ('real', 'integer', 'choice' or
            'flag'), size (components), default, rule (as an error states it), lo, hi, lo_closed,
            hi_closed, allow_inf (the allowed range of every component) and choices (names, for a
            choice). The members beyond the table are listed by members().
        """
    @staticmethod
    def from_dict(data: typing.Any) -> SensorConfig:
        """
        Build the configuration from plain data (what tomllib or to_dict(deep=True) gives).
        
        Every key is a field or a child of this configuration; a nested table or a list of tables is
        read the same way, from the defaults of its type. The keys not given keep the defaults.
        
        Parameters
        ----------
        data : dict
            Field and child names to values: numbers, booleans, strings (a choice), lists (a vector,
            a list of records) and dicts (a nested configuration).
        
        Returns
        -------
        SensorConfig
            The configuration, checked as the constructor checks it.
        
        Raises
        ------
        ConfigError
            Naming the full path of the bad value, e.g. "reference.moves[1].duration[0]: must be > 0 and finite
            (got 0)", or of an unknown key with the closest known one, e.g. "plant.m22: unknown key;
            did you mean m2?" (its field is the path).
        """
    @staticmethod
    def members() -> list:
        """
        Return the members beyond the field table (nested configurations and the like).
        
        Returns
        -------
        list of dict
            One dict per member: name, type (numpydoc type) and doc.
        """
    def __eq__(self, arg0: typing.Any) -> typing.Any:
        ...
    def __getstate__(self) -> dict:
        ...
    def __init__(self, *, measured: numpy.typing.ArrayLike = ..., resolution: numpy.typing.ArrayLike = ..., noise_std: numpy.typing.ArrayLike = ..., bias: numpy.typing.ArrayLike = ..., latency: numpy.typing.ArrayLike = ..., period: numpy.typing.ArrayLike = ..., dropout_fraction: numpy.typing.ArrayLike = ..., dropout_length: int = 1, seed: int = 1, force_measured: numpy.typing.ArrayLike = ..., force_resolution: numpy.typing.ArrayLike = ..., force_noise_std: numpy.typing.ArrayLike = ..., force_latency: numpy.typing.ArrayLike = ..., rope_resolution: float = 0.0, rope_latency: float = 0.0, rope_dropout_fraction: float = 0.0) -> None:
        """
        Build the configuration from keyword fields.
        
        Parameters
        ----------
        **kwargs
            Any of the fields (see the class docstring); the others keep their defaults.
        
        Raises
        ------
        ConfigError
            If a value is out of range or of the wrong type, or for an unknown keyword; its owner,
            field, value and rule say which (e.g. owner 'CraneParams', field 'm1', rule '> 0 and
            finite').
        """
    def __repr__(self) -> str:
        ...
    def __setstate__(self, arg0: dict) -> None:
        ...
    def replace(self, *, measured: numpy.typing.ArrayLike = ..., resolution: numpy.typing.ArrayLike = ..., noise_std: numpy.typing.ArrayLike = ..., bias: numpy.typing.ArrayLike = ..., latency: numpy.typing.ArrayLike = ..., period: numpy.typing.ArrayLike = ..., dropout_fraction: numpy.typing.ArrayLike = ..., dropout_length: int = ..., seed: int = ..., force_measured: numpy.typing.ArrayLike = ..., force_resolution: numpy.typing.ArrayLike = ..., force_noise_std: numpy.typing.ArrayLike = ..., force_latency: numpy.typing.ArrayLike = ..., rope_resolution: float = ..., rope_latency: float = ..., rope_dropout_fraction: float = ...) -> SensorConfig:
        """
        Return a copy with the given fields changed.
        
        Parameters
        ----------
        **kwargs
            Fields to change, validated like the constructor's.
        
        Returns
        -------
        SensorConfig
            The new configuration; this object is unchanged.
        
        Raises
        ------
        ConfigError
            If a value is out of range or of the wrong type, or for an unknown keyword; its owner,
            field, value and rule say which (e.g. owner 'CraneParams', field 'm1', rule '> 0 and
            finite').
        """
    def to_dict(self, deep: bool = False) -> dict:
        """
        Return every field as a dict (the keyword arguments that rebuild this object).
        
        Parameters
        ----------
        deep : bool, optional
            Plain data all the way down (default False): the nested configurations and lists of them
            as dicts and lists, the vectors as lists; what from_dict() reads and a TOML writer writes.
        
        Returns
        -------
        dict
            Field name to value: float, int, bool, str (a choice) or numpy.ndarray (a vector, a list
            when deep), then the children (nested configurations, or their dicts when deep).
        """
    @property
    def bias(self) -> numpy.typing.NDArray[numpy.float64]:
        """
        Constant offset of the reading [m, rad]; range: each in [-1, 1] and finite; default: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0].
        """
    @property
    def dropout_fraction(self) -> numpy.typing.NDArray[numpy.float64]:
        """
        Expected fraction of the channel's samples that read NaN; range: each in [0, 0.5] and finite; default: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0].
        """
    @property
    def dropout_length(self) -> int:
        """
        Sensor samples per dropout burst; range: an integer in [1, 1000]; default: 1.
        """
    @property
    def force_latency(self) -> numpy.typing.NDArray[numpy.float64]:
        """
        Delay of the applied-force report, whole control periods [s]; range: each in [0, 1] and finite; default: [0.0, 0.0].
        """
    @property
    def force_measured(self) -> numpy.typing.NDArray[numpy.float64]:
        """
        1 if the drive of the axis [x, y] reports the force it applied, 0 if not; range: each in [0, 1] and finite; default: [1.0, 1.0].
        """
    @property
    def force_noise_std(self) -> numpy.typing.NDArray[numpy.float64]:
        """
        Standard deviation of the Gaussian noise of the applied-force report [N]; range: each in [0, 1e+07] and finite; default: [0.0, 0.0].
        """
    @property
    def force_resolution(self) -> numpy.typing.NDArray[numpy.float64]:
        """
        Quantisation step of the applied-force report (0: none) [N]; range: each in [0, 1e+07] and finite; default: [0.0, 0.0].
        """
    @property
    def latency(self) -> numpy.typing.NDArray[numpy.float64]:
        """
        Delay of the reading, whole control periods [s]; range: each in [0, 1] and finite; default: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0].
        """
    @property
    def measured(self) -> numpy.typing.NDArray[numpy.float64]:
        """
        1 if the channel is measured, 0 if not; range: each in [0, 1] and finite; default: [1.0, 1.0, 1.0, 1.0, 1.0, 1.0].
        """
    @property
    def noise_std(self) -> numpy.typing.NDArray[numpy.float64]:
        """
        Standard deviation of the Gaussian noise of each sample [m, rad]; range: each in [0, 1] and finite; default: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0].
        """
    @property
    def period(self) -> numpy.typing.NDArray[numpy.float64]:
        """
        Sample period, a whole number of control periods (0: every control period) [s]; range: each in [0, 1] and finite; default: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0].
        """
    @property
    def resolution(self) -> numpy.typing.NDArray[numpy.float64]:
        """
        Quantisation step (0: none) [m, rad]; range: each in [0, 1] and finite; default: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0].
        """
    @property
    def rope_dropout_fraction(self) -> float:
        """
        Expected fraction of the hoist encoder's samples that read NaN; range: in [0, 0.5] and finite; default: 0.0.
        """
    @property
    def rope_latency(self) -> float:
        """
        Delay of the hoist encoder's reading, whole control periods [s]; range: in [0, 1] and finite; default: 0.0.
        """
    @property
    def rope_resolution(self) -> float:
        """
        Quantisation step of the hoist encoder's rope length (0: none) [m]; range: in [0, 1] and finite; default: 0.0.
        """
    @property
    def seed(self) -> int:
        """
        Seed of the noise and dropout streams; range: an integer in [0, 4294967295]; default: 1.
        """
class ActuatorConfig:
    """
    The drives per axis [x, y]: dead time, force or speed command, force limit, lag and rate limit.
    
    The defaults are the ideal drive: the command reaches the plant unchanged
    (docs/sensing.md).
    
    An immutable value: replace() returns a changed copy; every field is also a read-only
    property (see there for its unit and range).
    
    Parameters
    ----------
    mode : {'force', 'speed'}, optional
        What the controller commands: a force, or a trolley speed for the drive's speed loop; range:
        one of 'force', 'speed'; default: 'force'.
    max_force : array_like, shape (2,), optional
        The drive's force limit [N]; range: each > 0 (inf allowed); default: [inf, inf].
    rate_limit : array_like, shape (2,), optional
        Largest rate of change of the force [N/s]; range: each > 0 (inf allowed); default: [inf,
        inf].
    lag : array_like, shape (2,), optional
        Time constant of the force response (0: none) [s]; range: each in [0, 1] and finite;
        default: [0.0, 0.0].
    dead_time : float, optional
        Delay of the command, whole control periods [s]; range: in [0, 1] and finite; default: 0.0.
    speed_gain : array_like, shape (2,), optional
        Speed mode: gain of the drive's proportional speed loop [N s/m]; range: each > 0 and finite;
        default: [1250.0, 2250.0].
    max_speed : array_like, shape (2,), optional
        Speed mode: speed reference limit [m/s]; range: each > 0 (inf allowed); default: [inf, inf].
    
    Raises
    ------
    ConfigError
        If a value is out of range or of the wrong type, or for an unknown keyword; its owner,
        field, value and rule say which (e.g. owner 'CraneParams', field 'm1', rule '> 0 and
        finite').
    """
    __hash__: typing.ClassVar[None] = None
    @staticmethod
    def field_names() -> list:
        """
        Return the names of every keyword: the fields of the table, then the other members.
        
        Returns
        -------
        list of str
            The keywords of the constructor, in the order of to_dict().
        """
    @staticmethod
    def fields() -> list:
        """
        Return the field table of this configuration.
        
        Returns
        -------
        list of dict
            One dict per field, in order: name, unit, doc, kind ('real', 'integer', 'choice' or
            'flag'), size (components), default, rule (as an error states it), lo, hi, lo_closed,
            hi_closed, allow_inf (the allowed range of every component) and choices (names, for a
            choice). The members beyond the table are listed by members().
        """
    @staticmethod
    def from_dict(data: typing.Any) -> ActuatorConfig:
        """
        Build the configuration from plain data (what tomllib or to_dict(deep=True) gives).
        
        Every key is a field or a child of this configuration; a nested table or a list of tables is
        read the same way, from the defaults of its type. The keys not given keep the defaults.
        
        Parameters
        ----------
        data : dict
            Field and child names to values: numbers, booleans, strings (a choice), lists (a vector,
            a list of records) and dicts (a nested configuration).
        
        Returns
        -------
        ActuatorConfig
            The configuration, checked as the constructor checks it.
        
        Raises
        ------
        ConfigError
            Naming the full path of the bad value, e.g. "reference.moves[1].duration[0]: must be > 0 and finite
            (got 0)", or of an unknown key with the closest known one, e.g. "plant.m22: unknown key;
            did you mean m2?" (its field is the path).
        """
    @staticmethod
    def members() -> list:
        """
        Return the members beyond the field table (nested configurations and the like).
        
        Returns
        -------
        list of dict
            One dict per member: name, type (numpydoc type) and doc.
        """
    def __eq__(self, arg0: typing.Any) -> typing.Any:
        ...
    def __getstate__(self) -> dict:
        ...
    def __init__(self, *, mode: typing.Literal['force', 'speed'] = 'force', max_force: numpy.typing.ArrayLike = ..., rate_limit: numpy.typing.ArrayLike = ..., lag: numpy.typing.ArrayLike = ..., dead_time: float = 0.0, speed_gain: numpy.typing.ArrayLike = ..., max_speed: numpy.typing.ArrayLike = ...) -> None:
        """
        Build the configuration from keyword fields.
        
        Parameters
        ----------
        **kwargs
            Any of the fields (see the class docstring); the others keep their defaults.
        
        Raises
        ------
        ConfigError
            If a value is out of range or of the wrong type, or for an unknown keyword; its owner,
            field, value and rule say which (e.g. owner 'CraneParams', field 'm1', rule '> 0 and
            finite').
        """
    def __repr__(self) -> str:
        ...
    def __setstate__(self, arg0: dict) -> None:
        ...
    def replace(self, *, mode: typing.Literal['force', 'speed'] = ..., max_force: numpy.typing.ArrayLike = ..., rate_limit: numpy.typing.ArrayLike = ..., lag: numpy.typing.ArrayLike = ..., dead_time: float = ..., speed_gain: numpy.typing.ArrayLike = ..., max_speed: numpy.typing.ArrayLike = ...) -> ActuatorConfig:
        """
        Return a copy with the given fields changed.
        
        Parameters
        ----------
        **kwargs
            Fields to change, validated like the constructor's.
        
        Returns
        -------
        ActuatorConfig
            The new configuration; this object is unchanged.
        
        Raises
        ------
        ConfigError
            If a value is out of range or of the wrong type, or for an unknown keyword; its owner,
            field, value and rule say which (e.g. owner 'CraneParams', field 'm1', rule '> 0 and
            finite').
        """
    def to_dict(self, deep: bool = False) -> dict:
        """
        Return every field as a dict (the keyword arguments that rebuild this object).
        
        Parameters
        ----------
        deep : bool, optional
            Plain data all the way down (default False): the nested configurations and lists of them
            as dicts and lists, the vectors as lists; what from_dict() reads and a TOML writer writes.
        
        Returns
        -------
        dict
            Field name to value: float, int, bool, str (a choice) or numpy.ndarray (a vector, a list
            when deep), then the children (nested configurations, or their dicts when deep).
        """
    @property
    def dead_time(self) -> float:
        """
        Delay of the command, whole control periods [s]; range: in [0, 1] and finite; default: 0.0.
        """
    @property
    def lag(self) -> numpy.typing.NDArray[numpy.float64]:
        """
        Time constant of the force response (0: none) [s]; range: each in [0, 1] and finite; default: [0.0, 0.0].
        """
    @property
    def max_force(self) -> numpy.typing.NDArray[numpy.float64]:
        """
        The drive's force limit [N]; range: each > 0 (inf allowed); default: [inf, inf].
        """
    @property
    def max_speed(self) -> numpy.typing.NDArray[numpy.float64]:
        """
        Speed mode: speed reference limit [m/s]; range: each > 0 (inf allowed); default: [inf, inf].
        """
    @property
    def mode(self) -> str:
        """
        What the controller commands: a force, or a trolley speed for the drive's speed loop; range: one of 'force', 'speed'; default: 'force'.
        """
    @property
    def rate_limit(self) -> numpy.typing.NDArray[numpy.float64]:
        """
        Largest rate of change of the force [N/s]; range: each > 0 (inf allowed); default: [inf, inf].
        """
    @property
    def speed_gain(self) -> numpy.typing.NDArray[numpy.float64]:
        """
        Speed mode: gain of the drive's proportional speed loop [N s/m]; range: each > 0 and finite; default: [1250.0, 2250.0].
        """
class EstimatorConfig:
    """
    The state estimator between the sensors and the controller: q and qd from what is measured.
    
    kind 'truth' is the simulator's exact state; 'difference' and 'kalman' are StateEstimator
    (docs/sensing.md).
    
    An immutable value: replace() returns a changed copy; every field is also a read-only
    property (see there for its unit and range).
    
    Parameters
    ----------
    kind : {'truth', 'difference', 'kalman'}, optional
        Truth: the exact state (ideal sensors only); difference: held readings and filtered
        differences; kalman: the steady-state Kalman filter per axis; range: one of 'truth',
        'difference', 'kalman'; default: 'truth'.
    input : {'force', 'none'}, optional
        Kalman: what drives the model: the applied force (the drive's report, else the command), or
        none (a speed drive that does not report its force); range: one of 'force', 'none'; default:
        'force'.
    filter_time_constant : float, optional
        Difference: time constant of the low-pass on the differences [s]; range: in [0, 1] and
        finite; default: 0.01.
    acceleration_noise : float, optional
        Kalman: process noise density on the trolley acceleration [m/s^2/sqrt(Hz)]; range: > 0 and
        finite; default: 0.01.
    angular_noise : float, optional
        Kalman: process noise density on the angular accelerations [rad/s^2/sqrt(Hz)]; range: > 0
        and finite; default: 0.02.
    force_noise : float, optional
        Kalman: density of the rate of the unknown force (its random walk) [N/s/sqrt(Hz)]; range: >
        0 and finite; default: 10.0.
    min_variance : float, optional
        Kalman: floor of a channel's measurement variance [m^2, rad^2]; range: > 0 and finite;
        default: 1e-12.
    max_coast : float, optional
        Longest time a channel may go without a valid sample [s]; range: in [0, 10] and finite;
        default: 0.1.
    rope_range : array_like, shape (2,), optional
        Kalman: [shortest, longest] hook rope the filter is designed for (a grid of models and
        gains, interpolated at the measured length), 0 < shortest < longest; [0, 0]: no range, the
        single design at nominal l1 [m]; range: each >= 0 and finite; default: [0.0, 0.0].
    nominal : CraneParams, optional
        The plant model the Kalman filter is built on; default: CraneParams().
    
    Raises
    ------
    ConfigError
        If a value is out of range or of the wrong type, or for an unknown keyword; its owner,
        field, value and rule say which (e.g. owner 'CraneParams', field 'm1', rule '> 0 and
        finite').
    """
    __hash__: typing.ClassVar[None] = None
    @staticmethod
    def field_names() -> list:
        """
        Return the names of every keyword: the fields of the table, then the other members.
        
        Returns
        -------
        list of str
            The keywords of the constructor, in the order of to_dict().
        """
    @staticmethod
    def fields() -> list:
        """
        Return the field table of this configuration.
        
        Returns
        -------
        list of dict
            One dict per field, in order: name, unit, doc, kind ('real', 'integer', 'choice' or
            'flag'), size (components), default, rule (as an error states it), lo, hi, lo_closed,
            hi_closed, allow_inf (the allowed range of every component) and choices (names, for a
            choice). The members beyond the table are listed by members().
        """
    @staticmethod
    def from_dict(data: typing.Any) -> EstimatorConfig:
        """
        Build the configuration from plain data (what tomllib or to_dict(deep=True) gives).
        
        Every key is a field or a child of this configuration; a nested table or a list of tables is
        read the same way, from the defaults of its type. The keys not given keep the defaults.
        
        Parameters
        ----------
        data : dict
            Field and child names to values: numbers, booleans, strings (a choice), lists (a vector,
            a list of records) and dicts (a nested configuration).
        
        Returns
        -------
        EstimatorConfig
            The configuration, checked as the constructor checks it.
        
        Raises
        ------
        ConfigError
            Naming the full path of the bad value, e.g. "reference.moves[1].duration[0]: must be > 0 and finite
            (got 0)", or of an unknown key with the closest known one, e.g. "plant.m22: unknown key;
            did you mean m2?" (its field is the path).
        """
    @staticmethod
    def members() -> list:
        """
        Return the members beyond the field table (nested configurations and the like).
        
        Returns
        -------
        list of dict
            One dict per member: name, type (numpydoc type) and doc.
        """
    def __eq__(self, arg0: typing.Any) -> typing.Any:
        ...
    def __getstate__(self) -> dict:
        ...
    def __init__(self, *, kind: typing.Literal['truth', 'difference', 'kalman'] = 'truth', input: typing.Literal['force', 'none'] = 'force', filter_time_constant: float = 0.01, acceleration_noise: float = 0.01, angular_noise: float = 0.02, force_noise: float = 10.0, min_variance: float = 1e-12, max_coast: float = 0.1, rope_range: numpy.typing.ArrayLike = ..., nominal: CraneParams | dict = ...) -> None:
        """
        Build the configuration from keyword fields.
        
        Parameters
        ----------
        **kwargs
            Any of the fields (see the class docstring); the others keep their defaults.
        
        Raises
        ------
        ConfigError
            If a value is out of range or of the wrong type, or for an unknown keyword; its owner,
            field, value and rule say which (e.g. owner 'CraneParams', field 'm1', rule '> 0 and
            finite').
        """
    def __repr__(self) -> str:
        ...
    def __setstate__(self, arg0: dict) -> None:
        ...
    def replace(self, *, kind: typing.Literal['truth', 'difference', 'kalman'] = ..., input: typing.Literal['force', 'none'] = ..., filter_time_constant: float = ..., acceleration_noise: float = ..., angular_noise: float = ..., force_noise: float = ..., min_variance: float = ..., max_coast: float = ..., rope_range: numpy.typing.ArrayLike = ..., nominal: CraneParams | dict = ...) -> EstimatorConfig:
        """
        Return a copy with the given fields changed.
        
        Parameters
        ----------
        **kwargs
            Fields to change, validated like the constructor's.
        
        Returns
        -------
        EstimatorConfig
            The new configuration; this object is unchanged.
        
        Raises
        ------
        ConfigError
            If a value is out of range or of the wrong type, or for an unknown keyword; its owner,
            field, value and rule say which (e.g. owner 'CraneParams', field 'm1', rule '> 0 and
            finite').
        """
    def to_dict(self, deep: bool = False) -> dict:
        """
        Return every field as a dict (the keyword arguments that rebuild this object).
        
        Parameters
        ----------
        deep : bool, optional
            Plain data all the way down (default False): the nested configurations and lists of them
            as dicts and lists, the vectors as lists; what from_dict() reads and a TOML writer writes.
        
        Returns
        -------
        dict
            Field name to value: float, int, bool, str (a choice) or numpy.ndarray (a vector, a list
            when deep), then the children (nested configurations, or their dicts when deep).
        """
    @property
    def acceleration_noise(self) -> float:
        """
        Kalman: process noise density on the trolley acceleration [m/s^2/sqrt(Hz)]; range: > 0 and finite; default: 0.01.
        """
    @property
    def angular_noise(self) -> float:
        """
        Kalman: process noise density on the angular accelerations [rad/s^2/sqrt(Hz)]; range: > 0 and finite; default: 0.02.
        """
    @property
    def filter_time_constant(self) -> float:
        """
        Difference: time constant of the low-pass on the differences [s]; range: in [0, 1] and finite; default: 0.01.
        """
    @property
    def force_noise(self) -> float:
        """
        Kalman: density of the rate of the unknown force (its random walk) [N/s/sqrt(Hz)]; range: > 0 and finite; default: 10.0.
        """
    @property
    def input(self) -> str:
        """
        Kalman: what drives the model: the applied force (the drive's report, else the command), or none (a speed drive that does not report its force); range: one of 'force', 'none'; default: 'force'.
        """
    @property
    def kind(self) -> str:
        """
        Truth: the exact state (ideal sensors only); difference: held readings and filtered differences; kalman: the steady-state Kalman filter per axis; range: one of 'truth', 'difference', 'kalman'; default: 'truth'.
        """
    @property
    def max_coast(self) -> float:
        """
        Longest time a channel may go without a valid sample [s]; range: in [0, 10] and finite; default: 0.1.
        """
    @property
    def min_variance(self) -> float:
        """
        Kalman: floor of a channel's measurement variance [m^2, rad^2]; range: > 0 and finite; default: 1e-12.
        """
    @property
    def nominal(self) -> CraneParams:
        """
        The plant model the Kalman filter is built on; default: CraneParams().
        """
    @property
    def rope_range(self) -> numpy.typing.NDArray[numpy.float64]:
        """
        Kalman: [shortest, longest] hook rope the filter is designed for (a grid of models and gains, interpolated at the measured length), 0 < shortest < longest; [0, 0]: no range, the single design at nominal l1 [m]; range: each >= 0 and finite; default: [0.0, 0.0].
        """
class EstimatorStatus(enum.IntEnum):
    """
    Result of one estimator update.
    """
    COASTING: typing.ClassVar[EstimatorStatus]
    FAULT: typing.ClassVar[EstimatorStatus]
    OK: typing.ClassVar[EstimatorStatus]
    @classmethod
    def __new__(cls, value):
        ...
    def __format__(self, format_spec):
        ...
class Estimate:
    """
    What one StateEstimator.update() gives, immutable.
    
    Attributes
    ----------
    q : numpy.ndarray, shape (6,)
        Estimated coordinates [x, y, th1, th2, th3, th4] [m, rad].
    qd : numpy.ndarray, shape (6,)
        Estimated rates [m/s, rad/s].
    force : numpy.ndarray, shape (2,)
        kalman: the unknown force per axis [N]; difference: NaN.
    status : EstimatorStatus
        OK, COASTING or FAULT (EstimatorStatus).
    stale : int
        Bit i set: channel i is stale (no valid sample within max_coast).
    """
    __hash__: typing.ClassVar[None] = None
    def __eq__(self, arg0: typing.Any) -> typing.Any:
        ...
    def __getitem__(self, key: str) -> typing.Any:
        """
        The field `key`, as to_dict()[key].
        """
    def __getstate__(self) -> dict:
        ...
    def __repr__(self) -> str:
        ...
    def __setstate__(self, arg0: dict) -> None:
        ...
    def to_dict(self) -> dict:
        """
        Return the fields as a dict (also the pickle state).
        
        Returns
        -------
        dict
            One entry per field, by name.
        """
    @property
    def force(self) -> numpy.typing.NDArray[numpy.float64]:
        """
        kalman: the unknown force per axis [N]; difference: NaN.
        """
    @property
    def q(self) -> numpy.typing.NDArray[numpy.float64]:
        """
        Estimated coordinates [x, y, th1, th2, th3, th4] [m, rad].
        """
    @property
    def qd(self) -> numpy.typing.NDArray[numpy.float64]:
        """
        Estimated rates [m/s, rad/s].
        """
    @property
    def stale(self) -> int:
        """
        Bit i set: channel i is stale (no valid sample within max_coast).
        """
    @property
    def status(self) -> EstimatorStatus:
        """
        OK, COASTING or FAULT (EstimatorStatus).
        """
class StateEstimator:
    """
    The real-time state estimator (docs/sensing.md).
    
    Parameters
    ----------
    config : EstimatorConfig
        kind 'difference' or 'kalman'.
    sensors : SensorConfig
        What is measured, how often, how late and how noisy.
    T : float
        The control period [s].
    
    Raises
    ------
    ConfigError
        A field out of range, kind 'truth', a sensor schedule that does not fit T, an axis without
        its trolley channel or any angle (kalman), a channel not measured (difference), or a
        Riccati iteration that does not converge.
    """
    def __init__(self, config: EstimatorConfig, sensors: SensorConfig, T: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    def covariance(self, axis: typing.SupportsInt | typing.SupportsIndex, phase: typing.SupportsInt | typing.SupportsIndex) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, n]"]:
        """
        Return the Kalman filter's steady-state error covariance after an update.
        
        The periodic steady state of the physical states of an axis after the update at schedule
        phase `phase` (kind 'kalman').
        
        Parameters
        ----------
        axis : int
            0 (x, th1, th3) or 1 (y, th2, th4).
        phase : int
            Phase in the sampling schedule, 0 .. schedule_length - 1.
        
        Returns
        -------
        numpy.ndarray
            (7, 7) over [p, th_hook, th_payload, p', th_hook', th_payload', unknown force]; (0, 0)
            for kind 'difference'.
        
        Raises
        ------
        ValueError
            An axis other than 0 or 1, or a phase outside the schedule.
        """
    def reset(self) -> None:
        """
        Forget the history; the next update() starts again.
        """
    def run(self, readings: typing.Any, fresh: typing.Any, forces: typing.Any) -> dict:
        """
        Run update() over arrays of samples (the GIL released).
        
        Parameters
        ----------
        readings : array_like, shape (n, 6)
            Held readings per control sample.
        fresh : array_like of uint8, shape (n,)
            Fresh-sample bit masks.
        forces : array_like, shape (n, 2)
            The force commanded over the period before each sample [N].
        
        Returns
        -------
        dict
            q, qd (n, 6), force (n, 2), status (n,) uint8 EstimatorStatus codes.
        """
    def update(self, value: typing.Any, fresh: typing.SupportsInt | typing.SupportsIndex, force: typing.Any) -> Estimate:
        """
        Estimate the state from one control sample.
        
        Parameters
        ----------
        value : array_like, shape (6,)
            The held readings [x, y, th1, th2, th3, th4]; NaN where dropped or not measured.
        fresh : int
            Bit i set when channel i delivers a new sample now.
        force : array_like, shape (2,)
            The force commanded over the last period [N]: the filter's input (input 'force'; ignored
            for 'none') where the drive's report reading.force is not finite.
        
        Returns
        -------
        Estimate
            q, qd, force (the Kalman filter's unknown force), status and stale (the bit mask of the
            stale channels).
        """
    @property
    def period(self) -> float:
        """
        The control period T [s].
        """
    @property
    def schedule_length(self) -> int:
        """
        Control periods of the sensors' sampling schedule (the gains' period).
        """
class HoistParams:
    """
    The hoist of the crane with a variable rope length: reflected drum inertia, friction, rope-length limits.
    
    With CraneParams, the parameters of the crane with a hoist (docs/hoisting.md).
    The defaults are assumptions for the lab crane of Table 1.
    
    An immutable value: replace() returns a changed copy; every field is also a read-only
    property (see there for its unit and range).
    
    Parameters
    ----------
    drum_inertia : float, optional
        Drum, gear and motor inertia reflected onto the rope [kg]; range: in [0, 1e+06] and finite;
        default: 5.0.
    f_rh : float, optional
        Coulomb friction of the hoist (f_rh tanh(l1d / eps_h)) [N]; range: in [0, 1e+07] and finite;
        default: 2.0.
    eps_h : float, optional
        Velocity scale of the hoist's smooth Coulomb friction [m/s]; range: in (0, 1000] and finite;
        default: 0.01.
    d_h : float, optional
        Viscous friction of the hoist [N s/m]; range: in [0, 1e+07] and finite; default: 5.0.
    min_rope_length : float, optional
        Shortest hook rope length (upper limit), < max_rope_length [m]; range: in (0, 1000] and
        finite; default: 0.2.
    max_rope_length : float, optional
        Longest hook rope length (lower limit) [m]; range: in (0, 1000] and finite; default: 2.0.
    
    Raises
    ------
    ConfigError
        If a value is out of range or of the wrong type, or for an unknown keyword; its owner,
        field, value and rule say which (e.g. owner 'CraneParams', field 'm1', rule '> 0 and
        finite').
    """
    __hash__: typing.ClassVar[None] = None
    @staticmethod
    def field_names() -> list:
        """
        Return the names of every keyword: the fields of the table, then the other members.
        
        Returns
        -------
        list of str
            The keywords of the constructor, in the order of to_dict().
        """
    @staticmethod
    def fields() -> list:
        """
        Return the field table of this configuration.
        
        Returns
        -------
        list of dict
            One dict per field, in order: name, unit, doc, kind ('real', 'integer', 'choice' or
            'flag'), size (components), default, rule (as an error states it), lo, hi, lo_closed,
            hi_closed, allow_inf (the allowed range of every component) and choices (names, for a
            choice). The members beyond the table are listed by members().
        """
    @staticmethod
    def from_dict(data: typing.Any) -> HoistParams:
        """
        Build the configuration from plain data (what tomllib or to_dict(deep=True) gives).
        
        Every key is a field or a child of this configuration; a nested table or a list of tables is
        read the same way, from the defaults of its type. The keys not given keep the defaults.
        
        Parameters
        ----------
        data : dict
            Field and child names to values: numbers, booleans, strings (a choice), lists (a vector,
            a list of records) and dicts (a nested configuration).
        
        Returns
        -------
        HoistParams
            The configuration, checked as the constructor checks it.
        
        Raises
        ------
        ConfigError
            Naming the full path of the bad value, e.g. "reference.moves[1].duration[0]: must be > 0 and finite
            (got 0)", or of an unknown key with the closest known one, e.g. "plant.m22: unknown key;
            did you mean m2?" (its field is the path).
        """
    @staticmethod
    def members() -> list:
        """
        Return the members beyond the field table (nested configurations and the like).
        
        Returns
        -------
        list of dict
            One dict per member: name, type (numpydoc type) and doc.
        """
    def __eq__(self, arg0: typing.Any) -> typing.Any:
        ...
    def __getstate__(self) -> dict:
        ...
    def __init__(self, *, drum_inertia: float = 5.0, f_rh: float = 2.0, eps_h: float = 0.01, d_h: float = 5.0, min_rope_length: float = 0.2, max_rope_length: float = 2.0) -> None:
        """
        Build the configuration from keyword fields.
        
        Parameters
        ----------
        **kwargs
            Any of the fields (see the class docstring); the others keep their defaults.
        
        Raises
        ------
        ConfigError
            If a value is out of range or of the wrong type, or for an unknown keyword; its owner,
            field, value and rule say which (e.g. owner 'CraneParams', field 'm1', rule '> 0 and
            finite').
        """
    def __repr__(self) -> str:
        ...
    def __setstate__(self, arg0: dict) -> None:
        ...
    def replace(self, *, drum_inertia: float = ..., f_rh: float = ..., eps_h: float = ..., d_h: float = ..., min_rope_length: float = ..., max_rope_length: float = ...) -> HoistParams:
        """
        Return a copy with the given fields changed.
        
        Parameters
        ----------
        **kwargs
            Fields to change, validated like the constructor's.
        
        Returns
        -------
        HoistParams
            The new configuration; this object is unchanged.
        
        Raises
        ------
        ConfigError
            If a value is out of range or of the wrong type, or for an unknown keyword; its owner,
            field, value and rule say which (e.g. owner 'CraneParams', field 'm1', rule '> 0 and
            finite').
        """
    def to_dict(self, deep: bool = False) -> dict:
        """
        Return every field as a dict (the keyword arguments that rebuild this object).
        
        Parameters
        ----------
        deep : bool, optional
            Plain data all the way down (default False): the nested configurations and lists of them
            as dicts and lists, the vectors as lists; what from_dict() reads and a TOML writer writes.
        
        Returns
        -------
        dict
            Field name to value: float, int, bool, str (a choice) or numpy.ndarray (a vector, a list
            when deep), then the children (nested configurations, or their dicts when deep).
        """
    @property
    def d_h(self) -> float:
        """
        Viscous friction of the hoist [N s/m]; range: in [0, 1e+07] and finite; default: 5.0.
        """
    @property
    def drum_inertia(self) -> float:
        """
        Drum, gear and motor inertia reflected onto the rope [kg]; range: in [0, 1e+06] and finite; default: 5.0.
        """
    @property
    def eps_h(self) -> float:
        """
        Velocity scale of the hoist's smooth Coulomb friction [m/s]; range: in (0, 1000] and finite; default: 0.01.
        """
    @property
    def f_rh(self) -> float:
        """
        Coulomb friction of the hoist (f_rh tanh(l1d / eps_h)) [N]; range: in [0, 1e+07] and finite; default: 2.0.
        """
    @property
    def max_rope_length(self) -> float:
        """
        Longest hook rope length (lower limit) [m]; range: in (0, 1000] and finite; default: 2.0.
        """
    @property
    def min_rope_length(self) -> float:
        """
        Shortest hook rope length (upper limit), < max_rope_length [m]; range: in (0, 1000] and finite; default: 0.2.
        """
class HoistDriveConfig:
    """
    The hoist drive: dead time, force or speed command, force limit, lag, rate limit and the holding brake.
    
    The defaults are the ideal drive without a brake (docs/hoisting.md).
    
    An immutable value: replace() returns a changed copy; every field is also a read-only
    property (see there for its unit and range).
    
    Parameters
    ----------
    mode : {'force', 'speed'}, optional
        What the controller commands: a hoist force, or a rope speed for the drive's speed loop;
        range: one of 'force', 'speed'; default: 'force'.
    max_force : float, optional
        The motor's force limit [N]; range: > 0 (inf allowed); default: inf.
    rate_limit : float, optional
        Largest rate of change of the force [N/s]; range: > 0 (inf allowed); default: inf.
    lag : float, optional
        Time constant of the force response (0: none) [s]; range: in [0, 1] and finite; default:
        0.0.
    dead_time : float, optional
        Delay of the command, whole control periods [s]; range: in [0, 1] and finite; default: 0.0.
    speed_gain : float, optional
        Speed mode: gain of the PI speed loop [N s/m]; range: > 0 and finite; default: 750.0.
    speed_integral_time : float, optional
        Speed mode: integral time of the speed loop [s]; range: in (0, 10] and finite; default: 0.1.
    max_speed : float, optional
        Speed mode: rope speed reference limit [m/s]; range: > 0 (inf allowed); default: inf.
    brake_force : float, optional
        Holding force of the brake (0: no brake) [N]; range: in [0, 1e+09] and finite; default: 0.0.
    idle_speed : float, optional
        Commanded and rope speed within which the hoist is idle [m/s]; range: in (0, 1] and finite;
        default: 0.005.
    brake_delay : float, optional
        Idle time before the brake holds [s]; range: in [0, 10] and finite; default: 0.2.
    release_time : float, optional
        The motor takes the load over before the brake opens [s]; range: in [0, 10] and finite;
        default: 0.1.
    brake_stiffness : float, optional
        Stiffness of the closed brake, referred to the rope [N/m]; range: > 0 and finite; default:
        60000.0.
    brake_damping : float, optional
        Damping of the closed brake [N s/m]; range: >= 0 and finite; default: 1800.0.
    
    Raises
    ------
    ConfigError
        If a value is out of range or of the wrong type, or for an unknown keyword; its owner,
        field, value and rule say which (e.g. owner 'CraneParams', field 'm1', rule '> 0 and
        finite').
    """
    __hash__: typing.ClassVar[None] = None
    @staticmethod
    def field_names() -> list:
        """
        Return the names of every keyword: the fields of the table, then the other members.
        
        Returns
        -------
        list of str
            The keywords of the constructor, in the order of to_dict().
        """
    @staticmethod
    def fields() -> list:
        """
        Return the field table of this configuration.
        
        Returns
        -------
        list of dict
            One dict per field, in order: name, unit, doc, kind ('real', 'integer', 'choice' or
            'flag'), size (components), default, rule (as an error states it), lo, hi, lo_closed,
            hi_closed, allow_inf (the allowed range of every component) and choices (names, for a
            choice). The members beyond the table are listed by members().
        """
    @staticmethod
    def from_dict(data: typing.Any) -> HoistDriveConfig:
        """
        Build the configuration from plain data (what tomllib or to_dict(deep=True) gives).
        
        Every key is a field or a child of this configuration; a nested table or a list of tables is
        read the same way, from the defaults of its type. The keys not given keep the defaults.
        
        Parameters
        ----------
        data : dict
            Field and child names to values: numbers, booleans, strings (a choice), lists (a vector,
            a list of records) and dicts (a nested configuration).
        
        Returns
        -------
        HoistDriveConfig
            The configuration, checked as the constructor checks it.
        
        Raises
        ------
        ConfigError
            Naming the full path of the bad value, e.g. "reference.moves[1].duration[0]: must be > 0 and finite
            (got 0)", or of an unknown key with the closest known one, e.g. "plant.m22: unknown key;
            did you mean m2?" (its field is the path).
        """
    @staticmethod
    def members() -> list:
        """
        Return the members beyond the field table (nested configurations and the like).
        
        Returns
        -------
        list of dict
            One dict per member: name, type (numpydoc type) and doc.
        """
    def __eq__(self, arg0: typing.Any) -> typing.Any:
        ...
    def __getstate__(self) -> dict:
        ...
    def __init__(self, *, mode: typing.Literal['force', 'speed'] = 'force', max_force: float = ..., rate_limit: float = ..., lag: float = 0.0, dead_time: float = 0.0, speed_gain: float = 750.0, speed_integral_time: float = 0.1, max_speed: float = ..., brake_force: float = 0.0, idle_speed: float = 0.005, brake_delay: float = 0.2, release_time: float = 0.1, brake_stiffness: float = 60000.0, brake_damping: float = 1800.0) -> None:
        """
        Build the configuration from keyword fields.
        
        Parameters
        ----------
        **kwargs
            Any of the fields (see the class docstring); the others keep their defaults.
        
        Raises
        ------
        ConfigError
            If a value is out of range or of the wrong type, or for an unknown keyword; its owner,
            field, value and rule say which (e.g. owner 'CraneParams', field 'm1', rule '> 0 and
            finite').
        """
    def __repr__(self) -> str:
        ...
    def __setstate__(self, arg0: dict) -> None:
        ...
    def replace(self, *, mode: typing.Literal['force', 'speed'] = ..., max_force: float = ..., rate_limit: float = ..., lag: float = ..., dead_time: float = ..., speed_gain: float = ..., speed_integral_time: float = ..., max_speed: float = ..., brake_force: float = ..., idle_speed: float = ..., brake_delay: float = ..., release_time: float = ..., brake_stiffness: float = ..., brake_damping: float = ...) -> HoistDriveConfig:
        """
        Return a copy with the given fields changed.
        
        Parameters
        ----------
        **kwargs
            Fields to change, validated like the constructor's.
        
        Returns
        -------
        HoistDriveConfig
            The new configuration; this object is unchanged.
        
        Raises
        ------
        ConfigError
            If a value is out of range or of the wrong type, or for an unknown keyword; its owner,
            field, value and rule say which (e.g. owner 'CraneParams', field 'm1', rule '> 0 and
            finite').
        """
    def to_dict(self, deep: bool = False) -> dict:
        """
        Return every field as a dict (the keyword arguments that rebuild this object).
        
        Parameters
        ----------
        deep : bool, optional
            Plain data all the way down (default False): the nested configurations and lists of them
            as dicts and lists, the vectors as lists; what from_dict() reads and a TOML writer writes.
        
        Returns
        -------
        dict
            Field name to value: float, int, bool, str (a choice) or numpy.ndarray (a vector, a list
            when deep), then the children (nested configurations, or their dicts when deep).
        """
    @property
    def brake_damping(self) -> float:
        """
        Damping of the closed brake [N s/m]; range: >= 0 and finite; default: 1800.0.
        """
    @property
    def brake_delay(self) -> float:
        """
        Idle time before the brake holds [s]; range: in [0, 10] and finite; default: 0.2.
        """
    @property
    def brake_force(self) -> float:
        """
        Holding force of the brake (0: no brake) [N]; range: in [0, 1e+09] and finite; default: 0.0.
        """
    @property
    def brake_stiffness(self) -> float:
        """
        Stiffness of the closed brake, referred to the rope [N/m]; range: > 0 and finite; default: 60000.0.
        """
    @property
    def dead_time(self) -> float:
        """
        Delay of the command, whole control periods [s]; range: in [0, 1] and finite; default: 0.0.
        """
    @property
    def idle_speed(self) -> float:
        """
        Commanded and rope speed within which the hoist is idle [m/s]; range: in (0, 1] and finite; default: 0.005.
        """
    @property
    def lag(self) -> float:
        """
        Time constant of the force response (0: none) [s]; range: in [0, 1] and finite; default: 0.0.
        """
    @property
    def max_force(self) -> float:
        """
        The motor's force limit [N]; range: > 0 (inf allowed); default: inf.
        """
    @property
    def max_speed(self) -> float:
        """
        Speed mode: rope speed reference limit [m/s]; range: > 0 (inf allowed); default: inf.
        """
    @property
    def mode(self) -> str:
        """
        What the controller commands: a hoist force, or a rope speed for the drive's speed loop; range: one of 'force', 'speed'; default: 'force'.
        """
    @property
    def rate_limit(self) -> float:
        """
        Largest rate of change of the force [N/s]; range: > 0 (inf allowed); default: inf.
        """
    @property
    def release_time(self) -> float:
        """
        The motor takes the load over before the brake opens [s]; range: in [0, 10] and finite; default: 0.1.
        """
    @property
    def speed_gain(self) -> float:
        """
        Speed mode: gain of the PI speed loop [N s/m]; range: > 0 and finite; default: 750.0.
        """
    @property
    def speed_integral_time(self) -> float:
        """
        Speed mode: integral time of the speed loop [s]; range: in (0, 10] and finite; default: 0.1.
        """
class HoistLoopConfig:
    """
    The hoist position loop: rope-length reference fed forward, the measured length fed back.
    
    Force mode: a PID on the rope length with the load's weight and the reference
    acceleration fed forward; speed mode: the reference rate plus a proportional
    correction (docs/hoisting.md).
    
    An immutable value: replace() returns a changed copy; every field is also a read-only
    property (see there for its unit and range).
    
    Parameters
    ----------
    bandwidth : float, optional
        The loop's poles (force mode: a triple pole near -bandwidth) [rad/s]; range: in (0, 1000]
        and finite; default: 10.0.
    damping : float, optional
        Damping ratio of the force mode's PD part; range: in (0, 10] and finite; default: 1.0.
    
    Raises
    ------
    ConfigError
        If a value is out of range or of the wrong type, or for an unknown keyword; its owner,
        field, value and rule say which (e.g. owner 'CraneParams', field 'm1', rule '> 0 and
        finite').
    """
    __hash__: typing.ClassVar[None] = None
    @staticmethod
    def field_names() -> list:
        """
        Return the names of every keyword: the fields of the table, then the other members.
        
        Returns
        -------
        list of str
            The keywords of the constructor, in the order of to_dict().
        """
    @staticmethod
    def fields() -> list:
        """
        Return the field table of this configuration.
        
        Returns
        -------
        list of dict
            One dict per field, in order: name, unit, doc, kind ('real', 'integer', 'choice' or
            'flag'), size (components), default, rule (as an error states it), lo, hi, lo_closed,
            hi_closed, allow_inf (the allowed range of every component) and choices (names, for a
            choice). The members beyond the table are listed by members().
        """
    @staticmethod
    def from_dict(data: typing.Any) -> HoistLoopConfig:
        """
        Build the configuration from plain data (what tomllib or to_dict(deep=True) gives).
        
        Every key is a field or a child of this configuration; a nested table or a list of tables is
        read the same way, from the defaults of its type. The keys not given keep the defaults.
        
        Parameters
        ----------
        data : dict
            Field and child names to values: numbers, booleans, strings (a choice), lists (a vector,
            a list of records) and dicts (a nested configuration).
        
        Returns
        -------
        HoistLoopConfig
            The configuration, checked as the constructor checks it.
        
        Raises
        ------
        ConfigError
            Naming the full path of the bad value, e.g. "reference.moves[1].duration[0]: must be > 0 and finite
            (got 0)", or of an unknown key with the closest known one, e.g. "plant.m22: unknown key;
            did you mean m2?" (its field is the path).
        """
    @staticmethod
    def members() -> list:
        """
        Return the members beyond the field table (nested configurations and the like).
        
        Returns
        -------
        list of dict
            One dict per member: name, type (numpydoc type) and doc.
        """
    def __eq__(self, arg0: typing.Any) -> typing.Any:
        ...
    def __getstate__(self) -> dict:
        ...
    def __init__(self, *, bandwidth: float = 10.0, damping: float = 1.0) -> None:
        """
        Build the configuration from keyword fields.
        
        Parameters
        ----------
        **kwargs
            Any of the fields (see the class docstring); the others keep their defaults.
        
        Raises
        ------
        ConfigError
            If a value is out of range or of the wrong type, or for an unknown keyword; its owner,
            field, value and rule say which (e.g. owner 'CraneParams', field 'm1', rule '> 0 and
            finite').
        """
    def __repr__(self) -> str:
        ...
    def __setstate__(self, arg0: dict) -> None:
        ...
    def replace(self, *, bandwidth: float = ..., damping: float = ...) -> HoistLoopConfig:
        """
        Return a copy with the given fields changed.
        
        Parameters
        ----------
        **kwargs
            Fields to change, validated like the constructor's.
        
        Returns
        -------
        HoistLoopConfig
            The new configuration; this object is unchanged.
        
        Raises
        ------
        ConfigError
            If a value is out of range or of the wrong type, or for an unknown keyword; its owner,
            field, value and rule say which (e.g. owner 'CraneParams', field 'm1', rule '> 0 and
            finite').
        """
    def to_dict(self, deep: bool = False) -> dict:
        """
        Return every field as a dict (the keyword arguments that rebuild this object).
        
        Parameters
        ----------
        deep : bool, optional
            Plain data all the way down (default False): the nested configurations and lists of them
            as dicts and lists, the vectors as lists; what from_dict() reads and a TOML writer writes.
        
        Returns
        -------
        dict
            Field name to value: float, int, bool, str (a choice) or numpy.ndarray (a vector, a list
            when deep), then the children (nested configurations, or their dicts when deep).
        """
    @property
    def bandwidth(self) -> float:
        """
        The loop's poles (force mode: a triple pole near -bandwidth) [rad/s]; range: in (0, 1000] and finite; default: 10.0.
        """
    @property
    def damping(self) -> float:
        """
        Damping ratio of the force mode's PD part; range: in (0, 10] and finite; default: 1.0.
        """
class SimulationHoist:
    """
    The hoist of a run: used when enabled or when a move carries a rope_length (the 7-DOF plant).
    
    A run hoists when enabled or when a move carries a rope_length; the rope starts
    at rest at plant.l1 (docs/hoisting.md).
    
    An immutable value: replace() returns a changed copy; every field is also a read-only
    property (see there for its unit and range).
    
    Parameters
    ----------
    enabled : bool, optional
        Simulate the hoist even without a move's rope_length; range: true or false; default: False.
    params : HoistParams, optional
        Drum inertia, friction and the rope-length range; default: HoistParams().
    drive : HoistDriveConfig, optional
        What the hoist drive makes of the loop's command (default: ideal); default:
        HoistDriveConfig().
    loop : HoistLoopConfig, optional
        The hoist position loop; default: HoistLoopConfig(bandwidth=10.0, damping=1.0).
    
    Raises
    ------
    ConfigError
        If a value is out of range or of the wrong type, or for an unknown keyword; its owner,
        field, value and rule say which (e.g. owner 'CraneParams', field 'm1', rule '> 0 and
        finite').
    """
    __hash__: typing.ClassVar[None] = None
    @staticmethod
    def field_names() -> list:
        """
        Return the names of every keyword: the fields of the table, then the other members.
        
        Returns
        -------
        list of str
            The keywords of the constructor, in the order of to_dict().
        """
    @staticmethod
    def fields() -> list:
        """
        Return the field table of this configuration.
        
        Returns
        -------
        list of dict
            One dict per field, in order: name, unit, doc, kind ('real', 'integer', 'choice' or
            'flag'), size (components), default, rule (as an error states it), lo, hi, lo_closed,
            hi_closed, allow_inf (the allowed range of every component) and choices (names, for a
            choice). The members beyond the table are listed by members().
        """
    @staticmethod
    def from_dict(data: typing.Any) -> SimulationHoist:
        """
        Build the configuration from plain data (what tomllib or to_dict(deep=True) gives).
        
        Every key is a field or a child of this configuration; a nested table or a list of tables is
        read the same way, from the defaults of its type. The keys not given keep the defaults.
        
        Parameters
        ----------
        data : dict
            Field and child names to values: numbers, booleans, strings (a choice), lists (a vector,
            a list of records) and dicts (a nested configuration).
        
        Returns
        -------
        SimulationHoist
            The configuration, checked as the constructor checks it.
        
        Raises
        ------
        ConfigError
            Naming the full path of the bad value, e.g. "reference.moves[1].duration[0]: must be > 0 and finite
            (got 0)", or of an unknown key with the closest known one, e.g. "plant.m22: unknown key;
            did you mean m2?" (its field is the path).
        """
    @staticmethod
    def members() -> list:
        """
        Return the members beyond the field table (nested configurations and the like).
        
        Returns
        -------
        list of dict
            One dict per member: name, type (numpydoc type) and doc.
        """
    def __eq__(self, arg0: typing.Any) -> typing.Any:
        ...
    def __getstate__(self) -> dict:
        ...
    def __init__(self, *, enabled: bool = False, params: HoistParams | dict = ..., drive: HoistDriveConfig | dict = ..., loop: HoistLoopConfig | dict = ...) -> None:
        """
        Build the configuration from keyword fields.
        
        Parameters
        ----------
        **kwargs
            Any of the fields (see the class docstring); the others keep their defaults.
        
        Raises
        ------
        ConfigError
            If a value is out of range or of the wrong type, or for an unknown keyword; its owner,
            field, value and rule say which (e.g. owner 'CraneParams', field 'm1', rule '> 0 and
            finite').
        """
    def __repr__(self) -> str:
        ...
    def __setstate__(self, arg0: dict) -> None:
        ...
    def replace(self, *, enabled: bool = ..., params: HoistParams | dict = ..., drive: HoistDriveConfig | dict = ..., loop: HoistLoopConfig | dict = ...) -> SimulationHoist:
        """
        Return a copy with the given fields changed.
        
        Parameters
        ----------
        **kwargs
            Fields to change, validated like the constructor's.
        
        Returns
        -------
        SimulationHoist
            The new configuration; this object is unchanged.
        
        Raises
        ------
        ConfigError
            If a value is out of range or of the wrong type, or for an unknown keyword; its owner,
            field, value and rule say which (e.g. owner 'CraneParams', field 'm1', rule '> 0 and
            finite').
        """
    def to_dict(self, deep: bool = False) -> dict:
        """
        Return every field as a dict (the keyword arguments that rebuild this object).
        
        Parameters
        ----------
        deep : bool, optional
            Plain data all the way down (default False): the nested configurations and lists of them
            as dicts and lists, the vectors as lists; what from_dict() reads and a TOML writer writes.
        
        Returns
        -------
        dict
            Field name to value: float, int, bool, str (a choice) or numpy.ndarray (a vector, a list
            when deep), then the children (nested configurations, or their dicts when deep).
        """
    @property
    def drive(self) -> HoistDriveConfig:
        """
        What the hoist drive makes of the loop's command (default: ideal); default: HoistDriveConfig().
        """
    @property
    def enabled(self) -> bool:
        """
        Simulate the hoist even without a move's rope_length; range: true or false; default: False.
        """
    @property
    def loop(self) -> HoistLoopConfig:
        """
        The hoist position loop; default: HoistLoopConfig(bandwidth=10.0, damping=1.0).
        """
    @property
    def params(self) -> HoistParams:
        """
        Drum inertia, friction and the rope-length range; default: HoistParams().
        """
class EnvelopeZone:
    """
    A no-go zone: x in [a, b], y in [c, d], everything below z_top (z up, rail at 0).
    
    A no-go zone: x in [a, b], y in [c, d] and everything below z_top (z up, the
    trolley rail at 0); the payload stays above it with the envelope's margin.
    
    An immutable value: replace() returns a changed copy; every field is also a read-only
    property (see there for its unit and range).
    
    Parameters
    ----------
    x : array_like, shape (2,), optional
        [a, b] of the zone along x, a < b [m]; range: each in [-1000, 1000] and finite; default:
        [-1.0, 1.0].
    y : array_like, shape (2,), optional
        [c, d] of the zone along y, c < d [m]; range: each in [-1000, 1000] and finite; default:
        [-1.0, 1.0].
    z_top : float, optional
        Top of the zone (z up, the rail at 0) [m]; range: in [-1000, 1000] and finite; default:
        -1.0.
    
    Raises
    ------
    ConfigError
        If a value is out of range or of the wrong type, or for an unknown keyword; its owner,
        field, value and rule say which (e.g. owner 'CraneParams', field 'm1', rule '> 0 and
        finite').
    """
    __hash__: typing.ClassVar[None] = None
    @staticmethod
    def field_names() -> list:
        """
        Return the names of every keyword: the fields of the table, then the other members.
        
        Returns
        -------
        list of str
            The keywords of the constructor, in the order of to_dict().
        """
    @staticmethod
    def fields() -> list:
        """
        Return the field table of this configuration.
        
        Returns
        -------
        list of dict
            One dict per field, in order: name, unit, doc, kind ('real', 'integer', 'choice' or
            'flag'), size (components), default, rule (as an error states it), lo, hi, lo_closed,
            hi_closed, allow_inf (the allowed range of every component) and choices (names, for a
            choice). The members beyond the table are listed by members().
        """
    @staticmethod
    def from_dict(data: typing.Any) -> EnvelopeZone:
        """
        Build the configuration from plain data (what tomllib or to_dict(deep=True) gives).
        
        Every key is a field or a child of this configuration; a nested table or a list of tables is
        read the same way, from the defaults of its type. The keys not given keep the defaults.
        
        Parameters
        ----------
        data : dict
            Field and child names to values: numbers, booleans, strings (a choice), lists (a vector,
            a list of records) and dicts (a nested configuration).
        
        Returns
        -------
        EnvelopeZone
            The configuration, checked as the constructor checks it.
        
        Raises
        ------
        ConfigError
            Naming the full path of the bad value, e.g. "reference.moves[1].duration[0]: must be > 0 and finite
            (got 0)", or of an unknown key with the closest known one, e.g. "plant.m22: unknown key;
            did you mean m2?" (its field is the path).
        """
    @staticmethod
    def members() -> list:
        """
        Return the members beyond the field table (nested configurations and the like).
        
        Returns
        -------
        list of dict
            One dict per member: name, type (numpydoc type) and doc.
        """
    def __eq__(self, arg0: typing.Any) -> typing.Any:
        ...
    def __getstate__(self) -> dict:
        ...
    def __init__(self, *, x: numpy.typing.ArrayLike = ..., y: numpy.typing.ArrayLike = ..., z_top: float = -1.0) -> None:
        """
        Build the configuration from keyword fields.
        
        Parameters
        ----------
        **kwargs
            Any of the fields (see the class docstring); the others keep their defaults.
        
        Raises
        ------
        ConfigError
            If a value is out of range or of the wrong type, or for an unknown keyword; its owner,
            field, value and rule say which (e.g. owner 'CraneParams', field 'm1', rule '> 0 and
            finite').
        """
    def __repr__(self) -> str:
        ...
    def __setstate__(self, arg0: dict) -> None:
        ...
    def replace(self, *, x: numpy.typing.ArrayLike = ..., y: numpy.typing.ArrayLike = ..., z_top: float = ...) -> EnvelopeZone:
        """
        Return a copy with the given fields changed.
        
        Parameters
        ----------
        **kwargs
            Fields to change, validated like the constructor's.
        
        Returns
        -------
        EnvelopeZone
            The new configuration; this object is unchanged.
        
        Raises
        ------
        ConfigError
            If a value is out of range or of the wrong type, or for an unknown keyword; its owner,
            field, value and rule say which (e.g. owner 'CraneParams', field 'm1', rule '> 0 and
            finite').
        """
    def to_dict(self, deep: bool = False) -> dict:
        """
        Return every field as a dict (the keyword arguments that rebuild this object).
        
        Parameters
        ----------
        deep : bool, optional
            Plain data all the way down (default False): the nested configurations and lists of them
            as dicts and lists, the vectors as lists; what from_dict() reads and a TOML writer writes.
        
        Returns
        -------
        dict
            Field name to value: float, int, bool, str (a choice) or numpy.ndarray (a vector, a list
            when deep), then the children (nested configurations, or their dicts when deep).
        """
    @property
    def x(self) -> numpy.typing.NDArray[numpy.float64]:
        """
        [a, b] of the zone along x, a < b [m]; range: each in [-1000, 1000] and finite; default: [-1.0, 1.0].
        """
    @property
    def y(self) -> numpy.typing.NDArray[numpy.float64]:
        """
        [c, d] of the zone along y, c < d [m]; range: each in [-1000, 1000] and finite; default: [-1.0, 1.0].
        """
    @property
    def z_top(self) -> float:
        """
        Top of the zone (z up, the rail at 0) [m]; range: in [-1000, 1000] and finite; default: -1.0.
        """
class EnvelopeConfig:
    """
    The crane's envelope: travel limits, rope range, clearance and swing allowance of the no-go zones.
    
    Travel limits of the trolley, the rope range and up to 16 no-go zones. The default
    is not in use; with a zone or a narrower range the run's moves go through the
    envelope planner (docs/operator.md).
    
    An immutable value: replace() returns a changed copy; every field is also a read-only
    property (see there for its unit and range).
    
    Parameters
    ----------
    x : array_like, shape (2,), optional
        Travel limits [min, max] along x [m]; range: each in [-1000, 1000] and finite; default:
        [-1000.0, 1000.0].
    y : array_like, shape (2,), optional
        Travel limits [min, max] along y [m]; range: each in [-1000, 1000] and finite; default:
        [-1000.0, 1000.0].
    rope_length : array_like, shape (2,), optional
        Hook rope range [min, max] [m]; range: each in (0, 1000] and finite; default: [0.5, 30.0].
    margin : float, optional
        Clearance kept from every zone [m]; range: in [0, 100] and finite; default: 0.3.
    swing_allowance : float, optional
        Swing angle allowed for beside a zone [rad]; range: in [0, 0.5] and finite; default: 0.05.
    zones : sequence of EnvelopeZone, optional
        No-go zones the payload stays above; default: [].
    
    Raises
    ------
    ConfigError
        If a value is out of range or of the wrong type, or for an unknown keyword; its owner,
        field, value and rule say which (e.g. owner 'CraneParams', field 'm1', rule '> 0 and
        finite').
    """
    __hash__: typing.ClassVar[None] = None
    @staticmethod
    def field_names() -> list:
        """
        Return the names of every keyword: the fields of the table, then the other members.
        
        Returns
        -------
        list of str
            The keywords of the constructor, in the order of to_dict().
        """
    @staticmethod
    def fields() -> list:
        """
        Return the field table of this configuration.
        
        Returns
        -------
        list of dict
            One dict per field, in order: name, unit, doc, kind ('real', 'integer', 'choice' or
            'flag'), size (components), default, rule (as an error states it), lo, hi, lo_closed,
            hi_closed, allow_inf (the allowed range of every component) and choices (names, for a
            choice). The members beyond the table are listed by members().
        """
    @staticmethod
    def from_dict(data: typing.Any) -> EnvelopeConfig:
        """
        Build the configuration from plain data (what tomllib or to_dict(deep=True) gives).
        
        Every key is a field or a child of this configuration; a nested table or a list of tables is
        read the same way, from the defaults of its type. The keys not given keep the defaults.
        
        Parameters
        ----------
        data : dict
            Field and child names to values: numbers, booleans, strings (a choice), lists (a vector,
            a list of records) and dicts (a nested configuration).
        
        Returns
        -------
        EnvelopeConfig
            The configuration, checked as the constructor checks it.
        
        Raises
        ------
        ConfigError
            Naming the full path of the bad value, e.g. "reference.moves[1].duration[0]: must be > 0 and finite
            (got 0)", or of an unknown key with the closest known one, e.g. "plant.m22: unknown key;
            did you mean m2?" (its field is the path).
        """
    @staticmethod
    def members() -> list:
        """
        Return the members beyond the field table (nested configurations and the like).
        
        Returns
        -------
        list of dict
            One dict per member: name, type (numpydoc type) and doc.
        """
    def __eq__(self, arg0: typing.Any) -> typing.Any:
        ...
    def __getstate__(self) -> dict:
        ...
    def __init__(self, *, x: numpy.typing.ArrayLike = ..., y: numpy.typing.ArrayLike = ..., rope_length: numpy.typing.ArrayLike = ..., margin: float = 0.3, swing_allowance: float = 0.05, zones: typing.Sequence[EnvelopeZone | dict] = ...) -> None:
        """
        Build the configuration from keyword fields.
        
        Parameters
        ----------
        **kwargs
            Any of the fields (see the class docstring); the others keep their defaults.
        
        Raises
        ------
        ConfigError
            If a value is out of range or of the wrong type, or for an unknown keyword; its owner,
            field, value and rule say which (e.g. owner 'CraneParams', field 'm1', rule '> 0 and
            finite').
        """
    def __repr__(self) -> str:
        ...
    def __setstate__(self, arg0: dict) -> None:
        ...
    def replace(self, *, x: numpy.typing.ArrayLike = ..., y: numpy.typing.ArrayLike = ..., rope_length: numpy.typing.ArrayLike = ..., margin: float = ..., swing_allowance: float = ..., zones: typing.Sequence[EnvelopeZone | dict] = ...) -> EnvelopeConfig:
        """
        Return a copy with the given fields changed.
        
        Parameters
        ----------
        **kwargs
            Fields to change, validated like the constructor's.
        
        Returns
        -------
        EnvelopeConfig
            The new configuration; this object is unchanged.
        
        Raises
        ------
        ConfigError
            If a value is out of range or of the wrong type, or for an unknown keyword; its owner,
            field, value and rule say which (e.g. owner 'CraneParams', field 'm1', rule '> 0 and
            finite').
        """
    def to_dict(self, deep: bool = False) -> dict:
        """
        Return every field as a dict (the keyword arguments that rebuild this object).
        
        Parameters
        ----------
        deep : bool, optional
            Plain data all the way down (default False): the nested configurations and lists of them
            as dicts and lists, the vectors as lists; what from_dict() reads and a TOML writer writes.
        
        Returns
        -------
        dict
            Field name to value: float, int, bool, str (a choice) or numpy.ndarray (a vector, a list
            when deep), then the children (nested configurations, or their dicts when deep).
        """
    @property
    def margin(self) -> float:
        """
        Clearance kept from every zone [m]; range: in [0, 100] and finite; default: 0.3.
        """
    @property
    def rope_length(self) -> numpy.typing.NDArray[numpy.float64]:
        """
        Hook rope range [min, max] [m]; range: each in (0, 1000] and finite; default: [0.5, 30.0].
        """
    @property
    def swing_allowance(self) -> float:
        """
        Swing angle allowed for beside a zone [rad]; range: in [0, 0.5] and finite; default: 0.05.
        """
    @property
    def x(self) -> numpy.typing.NDArray[numpy.float64]:
        """
        Travel limits [min, max] along x [m]; range: each in [-1000, 1000] and finite; default: [-1000.0, 1000.0].
        """
    @property
    def y(self) -> numpy.typing.NDArray[numpy.float64]:
        """
        Travel limits [min, max] along y [m]; range: each in [-1000, 1000] and finite; default: [-1000.0, 1000.0].
        """
    @property
    def zones(self) -> list[EnvelopeZone]:
        """
        No-go zones the payload stays above; default: [].
        """
class SimulationStatus(enum.IntEnum):
    """
    How a closed-loop run ended.
    """
    COMPLETED: typing.ClassVar[SimulationStatus]
    COMPLETED_WITH_FAULTS: typing.ClassVar[SimulationStatus]
    DIVERGED: typing.ClassVar[SimulationStatus]
    FAULTED: typing.ClassVar[SimulationStatus]
    INTERRUPTED: typing.ClassVar[SimulationStatus]
    PLANT_FAILURE: typing.ClassVar[SimulationStatus]
    @classmethod
    def __new__(cls, value):
        ...
    def __format__(self, format_spec):
        ...
class Move:
    """
    A new goal for the reference generator, given at the first control sample t_k >= at.
    
    From the reference's state then (continuous position, velocity and acceleration), a quintic
    move to goal taking duration per axis.
    
    An immutable value: replace() returns a changed copy; every field is also a read-only
    property (see there for its unit and range).
    
    Parameters
    ----------
    at : float, optional
        Time the goal is given [s]; range: >= 0 and finite; default: 0.0.
    goal : array_like, shape (2,), optional
        Goal position [x, y] [m]; range: each in [-1000, 1000] and finite; default: [0.0, 0.0].
    duration : array_like, shape (2,), optional
        Duration of the move per axis; NaN derives the shortest one within
        SimulationConfig.reference.limits [s]; range: each > 0 and finite, or NaN (not given);
        default: [nan, nan].
    rope_length : float, optional
        Hook rope length at the end of the hoist's move; NaN: no hoist goal [m]; range: > 0 and
        finite, or NaN (not given); default: nan.
    
    Raises
    ------
    ConfigError
        If a value is out of range or of the wrong type, or for an unknown keyword; its owner,
        field, value and rule say which (e.g. owner 'CraneParams', field 'm1', rule '> 0 and
        finite').
    """
    __hash__: typing.ClassVar[None] = None
    @staticmethod
    def field_names() -> list:
        """
        Return the names of every keyword: the fields of the table, then the other members.
        
        Returns
        -------
        list of str
            The keywords of the constructor, in the order of to_dict().
        """
    @staticmethod
    def fields() -> list:
        """
        Return the field table of this configuration.
        
        Returns
        -------
        list of dict
            One dict per field, in order: name, unit, doc, kind ('real', 'integer', 'choice' or
            'flag'), size (components), default, rule (as an error states it), lo, hi, lo_closed,
            hi_closed, allow_inf (the allowed range of every component) and choices (names, for a
            choice). The members beyond the table are listed by members().
        """
    @staticmethod
    def from_dict(data: typing.Any) -> Move:
        """
        Build the configuration from plain data (what tomllib or to_dict(deep=True) gives).
        
        Every key is a field or a child of this configuration; a nested table or a list of tables is
        read the same way, from the defaults of its type. The keys not given keep the defaults.
        
        Parameters
        ----------
        data : dict
            Field and child names to values: numbers, booleans, strings (a choice), lists (a vector,
            a list of records) and dicts (a nested configuration).
        
        Returns
        -------
        Move
            The configuration, checked as the constructor checks it.
        
        Raises
        ------
        ConfigError
            Naming the full path of the bad value, e.g. "reference.moves[1].duration[0]: must be > 0 and finite
            (got 0)", or of an unknown key with the closest known one, e.g. "plant.m22: unknown key;
            did you mean m2?" (its field is the path).
        """
    @staticmethod
    def members() -> list:
        """
        Return the members beyond the field table (nested configurations and the like).
        
        Returns
        -------
        list of dict
            One dict per member: name, type (numpydoc type) and doc.
        """
    def __eq__(self, arg0: typing.Any) -> typing.Any:
        ...
    def __getstate__(self) -> dict:
        ...
    def __init__(self, *, at: float = 0.0, goal: numpy.typing.ArrayLike = ..., duration: numpy.typing.ArrayLike = ..., rope_length: float = ...) -> None:
        """
        Build the configuration from keyword fields.
        
        Parameters
        ----------
        **kwargs
            Any of the fields (see the class docstring); the others keep their defaults.
        
        Raises
        ------
        ConfigError
            If a value is out of range or of the wrong type, or for an unknown keyword; its owner,
            field, value and rule say which (e.g. owner 'CraneParams', field 'm1', rule '> 0 and
            finite').
        """
    def __repr__(self) -> str:
        ...
    def __setstate__(self, arg0: dict) -> None:
        ...
    def replace(self, *, at: float = ..., goal: numpy.typing.ArrayLike = ..., duration: numpy.typing.ArrayLike = ..., rope_length: float = ...) -> Move:
        """
        Return a copy with the given fields changed.
        
        Parameters
        ----------
        **kwargs
            Fields to change, validated like the constructor's.
        
        Returns
        -------
        Move
            The new configuration; this object is unchanged.
        
        Raises
        ------
        ConfigError
            If a value is out of range or of the wrong type, or for an unknown keyword; its owner,
            field, value and rule say which (e.g. owner 'CraneParams', field 'm1', rule '> 0 and
            finite').
        """
    def to_dict(self, deep: bool = False) -> dict:
        """
        Return every field as a dict (the keyword arguments that rebuild this object).
        
        Parameters
        ----------
        deep : bool, optional
            Plain data all the way down (default False): the nested configurations and lists of them
            as dicts and lists, the vectors as lists; what from_dict() reads and a TOML writer writes.
        
        Returns
        -------
        dict
            Field name to value: float, int, bool, str (a choice) or numpy.ndarray (a vector, a list
            when deep), then the children (nested configurations, or their dicts when deep).
        """
    @property
    def at(self) -> float:
        """
        Time the goal is given [s]; range: >= 0 and finite; default: 0.0.
        """
    @property
    def duration(self) -> numpy.typing.NDArray[numpy.float64]:
        """
        Duration of the move per axis; NaN derives the shortest one within SimulationConfig.reference.limits [s]; range: each > 0 and finite, or NaN (not given); default: [nan, nan].
        """
    @property
    def goal(self) -> numpy.typing.NDArray[numpy.float64]:
        """
        Goal position [x, y] [m]; range: each in [-1000, 1000] and finite; default: [0.0, 0.0].
        """
    @property
    def rope_length(self) -> float:
        """
        Hook rope length at the end of the hoist's move; NaN: no hoist goal [m]; range: > 0 and finite, or NaN (not given); default: nan.
        """
class ReferenceConfig:
    """
    What the reference generator is given: its start, the moves and the limits of derived durations.
    
    SimulationConfig.reference: the reference holds at start until the first move; a move
    without a duration derives it within limits.
    
    An immutable value: replace() returns a changed copy; every field is also a read-only
    property (see there for its unit and range).
    
    Parameters
    ----------
    start : array_like, shape (2,), optional
        The reference holds here until the first move [m]; range: each in [-1000, 1000] and finite;
        default: [0.0, 0.0].
    moves : sequence of Move, optional
        Goals for the reference generator, in order of their time; default: [].
    limits : ReferenceLimits, optional
        Limits for the moves whose duration is derived; default: ReferenceLimits().
    
    Raises
    ------
    ConfigError
        If a value is out of range or of the wrong type, or for an unknown keyword; its owner,
        field, value and rule say which (e.g. owner 'CraneParams', field 'm1', rule '> 0 and
        finite').
    """
    __hash__: typing.ClassVar[None] = None
    @staticmethod
    def field_names() -> list:
        """
        Return the names of every keyword: the fields of the table, then the other members.
        
        Returns
        -------
        list of str
            The keywords of the constructor, in the order of to_dict().
        """
    @staticmethod
    def fields() -> list:
        """
        Return the field table of this configuration.
        
        Returns
        -------
        list of dict
            One dict per field, in order: name, unit, doc, kind ('real', 'integer', 'choice' or
            'flag'), size (components), default, rule (as an error states it), lo, hi, lo_closed,
            hi_closed, allow_inf (the allowed range of every component) and choices (names, for a
            choice). The members beyond the table are listed by members().
        """
    @staticmethod
    def from_dict(data: typing.Any) -> ReferenceConfig:
        """
        Build the configuration from plain data (what tomllib or to_dict(deep=True) gives).
        
        Every key is a field or a child of this configuration; a nested table or a list of tables is
        read the same way, from the defaults of its type. The keys not given keep the defaults.
        
        Parameters
        ----------
        data : dict
            Field and child names to values: numbers, booleans, strings (a choice), lists (a vector,
            a list of records) and dicts (a nested configuration).
        
        Returns
        -------
        ReferenceConfig
            The configuration, checked as the constructor checks it.
        
        Raises
        ------
        ConfigError
            Naming the full path of the bad value, e.g. "reference.moves[1].duration[0]: must be > 0 and finite
            (got 0)", or of an unknown key with the closest known one, e.g. "plant.m22: unknown key;
            did you mean m2?" (its field is the path).
        """
    @staticmethod
    def members() -> list:
        """
        Return the members beyond the field table (nested configurations and the like).
        
        Returns
        -------
        list of dict
            One dict per member: name, type (numpydoc type) and doc.
        """
    def __eq__(self, arg0: typing.Any) -> typing.Any:
        ...
    def __getstate__(self) -> dict:
        ...
    def __init__(self, *, start: numpy.typing.ArrayLike = ..., moves: typing.Sequence[Move | dict] = ..., limits: ReferenceLimits | dict = ...) -> None:
        """
        Build the configuration from keyword fields.
        
        Parameters
        ----------
        **kwargs
            Any of the fields (see the class docstring); the others keep their defaults.
        
        Raises
        ------
        ConfigError
            If a value is out of range or of the wrong type, or for an unknown keyword; its owner,
            field, value and rule say which (e.g. owner 'CraneParams', field 'm1', rule '> 0 and
            finite').
        """
    def __repr__(self) -> str:
        ...
    def __setstate__(self, arg0: dict) -> None:
        ...
    def replace(self, *, start: numpy.typing.ArrayLike = ..., moves: typing.Sequence[Move | dict] = ..., limits: ReferenceLimits | dict = ...) -> ReferenceConfig:
        """
        Return a copy with the given fields changed.
        
        Parameters
        ----------
        **kwargs
            Fields to change, validated like the constructor's.
        
        Returns
        -------
        ReferenceConfig
            The new configuration; this object is unchanged.
        
        Raises
        ------
        ConfigError
            If a value is out of range or of the wrong type, or for an unknown keyword; its owner,
            field, value and rule say which (e.g. owner 'CraneParams', field 'm1', rule '> 0 and
            finite').
        """
    def to_dict(self, deep: bool = False) -> dict:
        """
        Return every field as a dict (the keyword arguments that rebuild this object).
        
        Parameters
        ----------
        deep : bool, optional
            Plain data all the way down (default False): the nested configurations and lists of them
            as dicts and lists, the vectors as lists; what from_dict() reads and a TOML writer writes.
        
        Returns
        -------
        dict
            Field name to value: float, int, bool, str (a choice) or numpy.ndarray (a vector, a list
            when deep), then the children (nested configurations, or their dicts when deep).
        """
    @property
    def limits(self) -> ReferenceLimits:
        """
        Limits for the moves whose duration is derived; default: ReferenceLimits().
        """
    @property
    def moves(self) -> list[Move]:
        """
        Goals for the reference generator, in order of their time; default: [].
        """
    @property
    def start(self) -> numpy.typing.NDArray[numpy.float64]:
        """
        The reference holds here until the first move [m]; range: each in [-1000, 1000] and finite; default: [0.0, 0.0].
        """
class OperatorCommand:
    """
    One command of the operator, given at the first control sample t_k >= at (after a move due then).
    
    At the first control sample t_k >= at: a joystick speed, micro-speed, an inching, the
    mode or a stop; each switch bumpless (from the reference's state then).
    
    An immutable value: replace() returns a changed copy; every field is also a read-only
    property (see there for its unit and range).
    
    Parameters
    ----------
    at : float, optional
        Time the command is given [s]; range: >= 0 and finite; default: 0.0.
    velocity : array_like, shape (2,), optional
        Joystick speed per trolley axis before the micro-speed scale; NaN: none [m/s]; range: each
        in [-100, 100] and finite, or NaN (not given); default: [nan, nan].
    hoist_velocity : float, optional
        Joystick speed of the rope (positive lowers); NaN: none [m/s]; range: in [-100, 100] and
        finite, or NaN (not given); default: nan.
    mode : {'implied', 'manual', 'automatic'}, optional
        Implied: a speed, an inching or a stop switches to manual; automatic resumes the last move's
        goal from the current motion; range: one of 'implied', 'manual', 'automatic'; default:
        'implied'.
    micro_speed : float, optional
        Scale of the operator's speeds from this command on; NaN: unchanged; range: in (0, 1] and
        finite, or NaN (not given); default: nan.
    inching : array_like, shape (2,), optional
        A short move by this distance per axis from the reference's position; NaN: none [m]; range:
        each in [-1000, 1000] and finite, or NaN (not given); default: [nan, nan].
    stop : bool, optional
        Ramp the reference to rest within its limits (manual mode); range: true or false; default:
        False.
    emergency_stop : bool, optional
        Drives off, trolley brakes on, to the end of the run; range: true or false; default: False.
    
    Raises
    ------
    ConfigError
        If a value is out of range or of the wrong type, or for an unknown keyword; its owner,
        field, value and rule say which (e.g. owner 'CraneParams', field 'm1', rule '> 0 and
        finite').
    """
    __hash__: typing.ClassVar[None] = None
    @staticmethod
    def field_names() -> list:
        """
        Return the names of every keyword: the fields of the table, then the other members.
        
        Returns
        -------
        list of str
            The keywords of the constructor, in the order of to_dict().
        """
    @staticmethod
    def fields() -> list:
        """
        Return the field table of this configuration.
        
        Returns
        -------
        list of dict
            One dict per field, in order: name, unit, doc, kind ('real', 'integer', 'choice' or
            'flag'), size (components), default, rule (as an error states it), lo, hi, lo_closed,
            hi_closed, allow_inf (the allowed range of every component) and choices (names, for a
            choice). The members beyond the table are listed by members().
        """
    @staticmethod
    def from_dict(data: typing.Any) -> OperatorCommand:
        """
        Build the configuration from plain data (what tomllib or to_dict(deep=True) gives).
        
        Every key is a field or a child of this configuration; a nested table or a list of tables is
        read the same way, from the defaults of its type. The keys not given keep the defaults.
        
        Parameters
        ----------
        data : dict
            Field and child names to values: numbers, booleans, strings (a choice), lists (a vector,
            a list of records) and dicts (a nested configuration).
        
        Returns
        -------
        OperatorCommand
            The configuration, checked as the constructor checks it.
        
        Raises
        ------
        ConfigError
            Naming the full path of the bad value, e.g. "reference.moves[1].duration[0]: must be > 0 and finite
            (got 0)", or of an unknown key with the closest known one, e.g. "plant.m22: unknown key;
            did you mean m2?" (its field is the path).
        """
    @staticmethod
    def members() -> list:
        """
        Return the members beyond the field table (nested configurations and the like).
        
        Returns
        -------
        list of dict
            One dict per member: name, type (numpydoc type) and doc.
        """
    def __eq__(self, arg0: typing.Any) -> typing.Any:
        ...
    def __getstate__(self) -> dict:
        ...
    def __init__(self, *, at: float = 0.0, velocity: numpy.typing.ArrayLike = ..., hoist_velocity: float = ..., mode: typing.Literal['implied', 'manual', 'automatic'] = 'implied', micro_speed: float = ..., inching: numpy.typing.ArrayLike = ..., stop: bool = False, emergency_stop: bool = False) -> None:
        """
        Build the configuration from keyword fields.
        
        Parameters
        ----------
        **kwargs
            Any of the fields (see the class docstring); the others keep their defaults.
        
        Raises
        ------
        ConfigError
            If a value is out of range or of the wrong type, or for an unknown keyword; its owner,
            field, value and rule say which (e.g. owner 'CraneParams', field 'm1', rule '> 0 and
            finite').
        """
    def __repr__(self) -> str:
        ...
    def __setstate__(self, arg0: dict) -> None:
        ...
    def replace(self, *, at: float = ..., velocity: numpy.typing.ArrayLike = ..., hoist_velocity: float = ..., mode: typing.Literal['implied', 'manual', 'automatic'] = ..., micro_speed: float = ..., inching: numpy.typing.ArrayLike = ..., stop: bool = ..., emergency_stop: bool = ...) -> OperatorCommand:
        """
        Return a copy with the given fields changed.
        
        Parameters
        ----------
        **kwargs
            Fields to change, validated like the constructor's.
        
        Returns
        -------
        OperatorCommand
            The new configuration; this object is unchanged.
        
        Raises
        ------
        ConfigError
            If a value is out of range or of the wrong type, or for an unknown keyword; its owner,
            field, value and rule say which (e.g. owner 'CraneParams', field 'm1', rule '> 0 and
            finite').
        """
    def to_dict(self, deep: bool = False) -> dict:
        """
        Return every field as a dict (the keyword arguments that rebuild this object).
        
        Parameters
        ----------
        deep : bool, optional
            Plain data all the way down (default False): the nested configurations and lists of them
            as dicts and lists, the vectors as lists; what from_dict() reads and a TOML writer writes.
        
        Returns
        -------
        dict
            Field name to value: float, int, bool, str (a choice) or numpy.ndarray (a vector, a list
            when deep), then the children (nested configurations, or their dicts when deep).
        """
    @property
    def at(self) -> float:
        """
        Time the command is given [s]; range: >= 0 and finite; default: 0.0.
        """
    @property
    def emergency_stop(self) -> bool:
        """
        Drives off, trolley brakes on, to the end of the run; range: true or false; default: False.
        """
    @property
    def hoist_velocity(self) -> float:
        """
        Joystick speed of the rope (positive lowers); NaN: none [m/s]; range: in [-100, 100] and finite, or NaN (not given); default: nan.
        """
    @property
    def inching(self) -> numpy.typing.NDArray[numpy.float64]:
        """
        A short move by this distance per axis from the reference's position; NaN: none [m]; range: each in [-1000, 1000] and finite, or NaN (not given); default: [nan, nan].
        """
    @property
    def micro_speed(self) -> float:
        """
        Scale of the operator's speeds from this command on; NaN: unchanged; range: in (0, 1] and finite, or NaN (not given); default: nan.
        """
    @property
    def mode(self) -> str:
        """
        Implied: a speed, an inching or a stop switches to manual; automatic resumes the last move's goal from the current motion; range: one of 'implied', 'manual', 'automatic'; default: 'implied'.
        """
    @property
    def stop(self) -> bool:
        """
        Ramp the reference to rest within its limits (manual mode); range: true or false; default: False.
        """
    @property
    def velocity(self) -> numpy.typing.NDArray[numpy.float64]:
        """
        Joystick speed per trolley axis before the micro-speed scale; NaN: none [m/s]; range: each in [-100, 100] and finite, or NaN (not given); default: [nan, nan].
        """
class OperatorConfig:
    """
    The operator's commands and the crane's reaction to a controller fault.
    
    SimulationConfig.operator: the operator's commands and the reaction to a controller fault.
    
    An immutable value: replace() returns a changed copy; every field is also a read-only
    property (see there for its unit and range).
    
    Parameters
    ----------
    reaction : {'auto', 'hold_then_zero', 'controlled_stop'}, optional
        Fault reaction; auto: controlled_stop with a drive that is not ideal and finite reference
        acceleration and jerk limits, else hold_then_zero; range: one of 'auto', 'hold_then_zero',
        'controlled_stop'; default: 'auto'.
    brake_deceleration : float, optional
        Deceleration the trolley brakes of an emergency stop give the moving mass [m/s^2]; range: >
        0 and finite; default: 1.0.
    brake_time_constant : float, optional
        Speed within which the brakes reach their force, as a time [s]; range: > 0 and finite;
        default: 0.01.
    commands : sequence of OperatorCommand, optional
        Joystick speeds, micro-speed, inching, the mode and the stops, in order of their time;
        default: [].
    
    Raises
    ------
    ConfigError
        If a value is out of range or of the wrong type, or for an unknown keyword; its owner,
        field, value and rule say which (e.g. owner 'CraneParams', field 'm1', rule '> 0 and
        finite').
    """
    __hash__: typing.ClassVar[None] = None
    @staticmethod
    def field_names() -> list:
        """
        Return the names of every keyword: the fields of the table, then the other members.
        
        Returns
        -------
        list of str
            The keywords of the constructor, in the order of to_dict().
        """
    @staticmethod
    def fields() -> list:
        """
        Return the field table of this configuration.
        
        Returns
        -------
        list of dict
            One dict per field, in order: name, unit, doc, kind ('real', 'integer', 'choice' or
            'flag'), size (components), default, rule (as an error states it), lo, hi, lo_closed,
            hi_closed, allow_inf (the allowed range of every component) and choices (names, for a
            choice). The members beyond the table are listed by members().
        """
    @staticmethod
    def from_dict(data: typing.Any) -> OperatorConfig:
        """
        Build the configuration from plain data (what tomllib or to_dict(deep=True) gives).
        
        Every key is a field or a child of this configuration; a nested table or a list of tables is
        read the same way, from the defaults of its type. The keys not given keep the defaults.
        
        Parameters
        ----------
        data : dict
            Field and child names to values: numbers, booleans, strings (a choice), lists (a vector,
            a list of records) and dicts (a nested configuration).
        
        Returns
        -------
        OperatorConfig
            The configuration, checked as the constructor checks it.
        
        Raises
        ------
        ConfigError
            Naming the full path of the bad value, e.g. "reference.moves[1].duration[0]: must be > 0 and finite
            (got 0)", or of an unknown key with the closest known one, e.g. "plant.m22: unknown key;
            did you mean m2?" (its field is the path).
        """
    @staticmethod
    def members() -> list:
        """
        Return the members beyond the field table (nested configurations and the like).
        
        Returns
        -------
        list of dict
            One dict per member: name, type (numpydoc type) and doc.
        """
    def __eq__(self, arg0: typing.Any) -> typing.Any:
        ...
    def __getstate__(self) -> dict:
        ...
    def __init__(self, *, reaction: typing.Literal['auto', 'hold_then_zero', 'controlled_stop'] = 'auto', brake_deceleration: float = 1.0, brake_time_constant: float = 0.01, commands: typing.Sequence[OperatorCommand | dict] = ...) -> None:
        """
        Build the configuration from keyword fields.
        
        Parameters
        ----------
        **kwargs
            Any of the fields (see the class docstring); the others keep their defaults.
        
        Raises
        ------
        ConfigError
            If a value is out of range or of the wrong type, or for an unknown keyword; its owner,
            field, value and rule say which (e.g. owner 'CraneParams', field 'm1', rule '> 0 and
            finite').
        """
    def __repr__(self) -> str:
        ...
    def __setstate__(self, arg0: dict) -> None:
        ...
    def replace(self, *, reaction: typing.Literal['auto', 'hold_then_zero', 'controlled_stop'] = ..., brake_deceleration: float = ..., brake_time_constant: float = ..., commands: typing.Sequence[OperatorCommand | dict] = ...) -> OperatorConfig:
        """
        Return a copy with the given fields changed.
        
        Parameters
        ----------
        **kwargs
            Fields to change, validated like the constructor's.
        
        Returns
        -------
        OperatorConfig
            The new configuration; this object is unchanged.
        
        Raises
        ------
        ConfigError
            If a value is out of range or of the wrong type, or for an unknown keyword; its owner,
            field, value and rule say which (e.g. owner 'CraneParams', field 'm1', rule '> 0 and
            finite').
        """
    def to_dict(self, deep: bool = False) -> dict:
        """
        Return every field as a dict (the keyword arguments that rebuild this object).
        
        Parameters
        ----------
        deep : bool, optional
            Plain data all the way down (default False): the nested configurations and lists of them
            as dicts and lists, the vectors as lists; what from_dict() reads and a TOML writer writes.
        
        Returns
        -------
        dict
            Field name to value: float, int, bool, str (a choice) or numpy.ndarray (a vector, a list
            when deep), then the children (nested configurations, or their dicts when deep).
        """
    @property
    def brake_deceleration(self) -> float:
        """
        Deceleration the trolley brakes of an emergency stop give the moving mass [m/s^2]; range: > 0 and finite; default: 1.0.
        """
    @property
    def brake_time_constant(self) -> float:
        """
        Speed within which the brakes reach their force, as a time [s]; range: > 0 and finite; default: 0.01.
        """
    @property
    def commands(self) -> list[OperatorCommand]:
        """
        Joystick speeds, micro-speed, inching, the mode and the stops, in order of their time; default: [].
        """
    @property
    def reaction(self) -> str:
        """
        Fault reaction; auto: controlled_stop with a drive that is not ideal and finite reference acceleration and jerk limits, else hold_then_zero; range: one of 'auto', 'hold_then_zero', 'controlled_stop'; default: 'auto'.
        """
class SimulationConfig:
    """
    The closed-loop run: duration, plant integration and when a run counts as diverged.
    
    The control period is the controller's own (controller.period): _simulate(config, controller)
    samples it at t_k = k T, k = 0 .. round(duration / T).
    
    An immutable value: replace() returns a changed copy; every field is also a read-only
    property (see there for its unit and range).
    
    Parameters
    ----------
    duration : float, optional
        Simulated time [s]; range: > 0 and finite; default: 50.0.
    substeps : int, optional
        RK4 steps per control period (plant step = T / substeps); range: an integer in [1, 10000];
        default: 4.
    divergence_angle : float, optional
        A swing angle beyond this stops the run as diverged [rad]; range: in (0, 1.5707963267948966]
        and finite; default: 1.5707963267948966.
    plant : CraneParams, optional
        The true plant (may differ from the controller's nominal one); default: CraneParams().
    initial : State, optional
        The initial state of the plant (angles below divergence_angle); default: State().
    disturbance : Disturbance, optional
        External disturbance D(t) (a dict is read as Disturbance.to_dict() gives it); default:
        Disturbance().
    reference : ReferenceConfig, optional
        The reference generator's start, moves and limits; default: ReferenceConfig().
    sensors : SensorConfig, optional
        What the sensors read of the plant (default: ideal); default: SensorConfig().
    estimator : EstimatorConfig, optional
        What turns the readings into the controller's q, qd (default: truth); default:
        EstimatorConfig().
    actuator : ActuatorConfig, optional
        What the drives make of the command (default: ideal); default: ActuatorConfig().
    hoist : SimulationHoist, optional
        The hoist: its parameters, drive and position loop; default: SimulationHoist().
    operator : OperatorConfig, optional
        The operator's commands and the fault reaction; default: OperatorConfig().
    envelope : EnvelopeConfig, optional
        Travel limits, rope range and no-go zones (default: not in use); default: EnvelopeConfig().
    
    Raises
    ------
    ConfigError
        If a value is out of range or of the wrong type, or for an unknown keyword; its owner,
        field, value and rule say which (e.g. owner 'CraneParams', field 'm1', rule '> 0 and
        finite').
    """
    __hash__: typing.ClassVar[None] = None
    @staticmethod
    def field_names() -> list:
        """
        Return the names of every keyword: the fields of the table, then the other members.
        
        Returns
        -------
        list of str
            The keywords of the constructor, in the order of to_dict().
        """
    @staticmethod
    def fields() -> list:
        """
        Return the field table of this configuration.
        
        Returns
        -------
        list of dict
            One dict per field, in order: name, unit, doc, kind ('real', 'integer', 'choice' or
            'flag'), size (components), default, rule (as an error states it), lo, hi, lo_closed,
            hi_closed, allow_inf (the allowed range of every component) and choices (names, for a
            choice). The members beyond the table are listed by members().
        """
    @staticmethod
    def from_dict(data: typing.Any) -> SimulationConfig:
        """
        Build the configuration from plain data (what tomllib or to_dict(deep=True) gives).
        
        Every key is a field or a child of this configuration; a nested table or a list of tables is
        read the same way, from the defaults of its type. The keys not given keep the defaults.
        
        Parameters
        ----------
        data : dict
            Field and child names to values: numbers, booleans, strings (a choice), lists (a vector,
            a list of records) and dicts (a nested configuration).
        
        Returns
        -------
        SimulationConfig
            The configuration, checked as the constructor checks it.
        
        Raises
        ------
        ConfigError
            Naming the full path of the bad value, e.g. "reference.moves[1].duration[0]: must be > 0 and finite
            (got 0)", or of an unknown key with the closest known one, e.g. "plant.m22: unknown key;
            did you mean m2?" (its field is the path).
        """
    @staticmethod
    def members() -> list:
        """
        Return the members beyond the field table (nested configurations and the like).
        
        Returns
        -------
        list of dict
            One dict per member: name, type (numpydoc type) and doc.
        """
    def __eq__(self, arg0: typing.Any) -> typing.Any:
        ...
    def __getstate__(self) -> dict:
        ...
    def __init__(self, *, duration: float = 50.0, substeps: int = 4, divergence_angle: float = 1.5707963267948966, plant: CraneParams | dict = ..., initial: State | dict = ..., disturbance: Disturbance | dict = ..., reference: ReferenceConfig | dict = ..., sensors: SensorConfig | dict = ..., estimator: EstimatorConfig | dict = ..., actuator: ActuatorConfig | dict = ..., hoist: SimulationHoist | dict = ..., operator: OperatorConfig | dict = ..., envelope: EnvelopeConfig | dict = ...) -> None:
        """
        Build the configuration from keyword fields.
        
        Parameters
        ----------
        **kwargs
            Any of the fields (see the class docstring); the others keep their defaults.
        
        Raises
        ------
        ConfigError
            If a value is out of range or of the wrong type, or for an unknown keyword; its owner,
            field, value and rule say which (e.g. owner 'CraneParams', field 'm1', rule '> 0 and
            finite').
        """
    def __repr__(self) -> str:
        ...
    def __setstate__(self, arg0: dict) -> None:
        ...
    def check_sensing(self, T: typing.SupportsFloat | typing.SupportsIndex) -> None:
        """
        Check the sensing chain at control period T (the simulator checks it again).
        
        Parameters
        ----------
        T : float
            Control period [s], > 0 and finite.
        
        Raises
        ------
        ConfigError
            A sensor latency or period, or the drive's dead time, that is not whole control periods, or
            an estimator that cannot be built on these sensors (naming the field and the rule).
        ValueError
            If T is not > 0 and finite.
        """
    def check_timing(self, T: typing.SupportsFloat | typing.SupportsIndex) -> None:
        """
        Check what a scenario needs of its control period T (the simulator checks it again).
        
        Parameters
        ----------
        T : float
            Control period [s].
        
        Raises
        ------
        ConfigError
            T not > 0 and finite, a duration shorter than T or longer than the sample cap (duration / T),
            or what check_sensing(T) refuses (naming the field and the rule). The budgets of one run into
            one log (RK4 steps, plant step, memory) are the simulator's.
        """
    def num_samples(self, T: typing.SupportsFloat | typing.SupportsIndex) -> int:
        """
        Return the number of control samples of a run at period T.
        
        Parameters
        ----------
        T : float
            Control period [s], > 0 and finite.
        
        Returns
        -------
        int
            round(duration / T) + 1.
        
        Raises
        ------
        ValueError
            If T is not > 0 and finite.
        """
    def replace(self, *, duration: float = ..., substeps: int = ..., divergence_angle: float = ..., plant: CraneParams | dict = ..., initial: State | dict = ..., disturbance: Disturbance | dict = ..., reference: ReferenceConfig | dict = ..., sensors: SensorConfig | dict = ..., estimator: EstimatorConfig | dict = ..., actuator: ActuatorConfig | dict = ..., hoist: SimulationHoist | dict = ..., operator: OperatorConfig | dict = ..., envelope: EnvelopeConfig | dict = ...) -> SimulationConfig:
        """
        Return a copy with the given fields changed.
        
        Parameters
        ----------
        **kwargs
            Fields to change, validated like the constructor's.
        
        Returns
        -------
        SimulationConfig
            The new configuration; this object is unchanged.
        
        Raises
        ------
        ConfigError
            If a value is out of range or of the wrong type, or for an unknown keyword; its owner,
            field, value and rule say which (e.g. owner 'CraneParams', field 'm1', rule '> 0 and
            finite').
        """
    def to_dict(self, deep: bool = False) -> dict:
        """
        Return every field as a dict (the keyword arguments that rebuild this object).
        
        Parameters
        ----------
        deep : bool, optional
            Plain data all the way down (default False): the nested configurations and lists of them
            as dicts and lists, the vectors as lists; what from_dict() reads and a TOML writer writes.
        
        Returns
        -------
        dict
            Field name to value: float, int, bool, str (a choice) or numpy.ndarray (a vector, a list
            when deep), then the children (nested configurations, or their dicts when deep).
        """
    @property
    def actuator(self) -> ActuatorConfig:
        """
        What the drives make of the command (default: ideal); default: ActuatorConfig().
        """
    @property
    def disturbance(self) -> Disturbance:
        """
        External disturbance D(t) (a dict is read as Disturbance.to_dict() gives it); default: Disturbance().
        """
    @property
    def divergence_angle(self) -> float:
        """
        A swing angle beyond this stops the run as diverged [rad]; range: in (0, 1.5707963267948966] and finite; default: 1.5707963267948966.
        """
    @property
    def duration(self) -> float:
        """
        Simulated time [s]; range: > 0 and finite; default: 50.0.
        """
    @property
    def envelope(self) -> EnvelopeConfig:
        """
        Travel limits, rope range and no-go zones (default: not in use); default: EnvelopeConfig().
        """
    @property
    def estimator(self) -> EstimatorConfig:
        """
        What turns the readings into the controller's q, qd (default: truth); default: EstimatorConfig().
        """
    @property
    def hoist(self) -> SimulationHoist:
        """
        The hoist: its parameters, drive and position loop; default: SimulationHoist().
        """
    @property
    def initial(self) -> State:
        """
        The initial state of the plant (angles below divergence_angle); default: State().
        """
    @property
    def operator(self) -> OperatorConfig:
        """
        The operator's commands and the fault reaction; default: OperatorConfig().
        """
    @property
    def plant(self) -> CraneParams:
        """
        The true plant (may differ from the controller's nominal one); default: CraneParams().
        """
    @property
    def reference(self) -> ReferenceConfig:
        """
        The reference generator's start, moves and limits; default: ReferenceConfig().
        """
    @property
    def sensors(self) -> SensorConfig:
        """
        What the sensors read of the plant (default: ideal); default: SensorConfig().
        """
    @property
    def substeps(self) -> int:
        """
        RK4 steps per control period (plant step = T / substeps); range: an integer in [1, 10000]; default: 4.
        """
class SimulationSummary:
    """
    How one closed-loop run ended, immutable: what _simulate returns beside the log.
    
    Attributes
    ----------
    samples : int
        Rows written.
    status : SimulationStatus
        How the run ended.
    reason : str
        Why the run stopped early, or which faults it had (empty when completed).
    t_end : float
        Time of the last row [s].
    faulty_samples : int
        Rows whose controller status was neither OK nor SATURATED.
    saturated_samples : int
        Rows whose force was clipped.
    moves_applied : int
        Moves given to the reference generator.
    moves_limited : int
        Of the moves, derived durations that could not meet a limit.
    dropped_readings : int
        Sensor samples that read NaN (all channels).
    estimator_coasting : int
        Rows whose EstimatorStatus was COASTING.
    estimator_faults : int
        Rows whose EstimatorStatus was FAULT.
    actuator_limited : int
        RK4 steps in which a drive limit (force, rate, speed) acted.
    holding_samples : int
        Of the faulty rows, those whose controller status was HOLDING_FORCE.
    fault_latched_samples : int
        Of the faulty rows, those whose controller status was FAULT.
    hoist_moves_refused : int
        Rope-length goals the hoist reference refused (they would leave the rope range).
    hoist_limited : int
        RK4 steps in which a hoist drive limit (force, rate, speed) acted.
    brake_slips : int
        RK4 steps in which the hoist's brake slipped.
    operator_commands_applied : int
        Operator commands applied.
    commands_ignored : int
        Moves and operator commands ignored after an emergency stop or the fault reaction's stop.
    controller_rearms : int
        Times a latched controller was re-armed during the fault reaction's stop.
    fault_latched_at : float
        Time of the first row whose controller status was FAULT [s] (NaN if none).
    stop_at : float
        Time of the run's first stop (operator, emergency or fault reaction) [s] (NaN if none).
    stop_kind : str
        How the first stop came: 'none', 'operator stop', 'emergency stop' or 'fault reaction'.
    period : float
        The control period T of the run [s].
    """
    __hash__: typing.ClassVar[None] = None
    @staticmethod
    def from_dict(d: dict) -> SimulationSummary:
        """
        Build a summary from to_dict()'s keys.
        
        A key left out keeps its default (0, COMPLETED, '', a NaN period and fault_latched_at).
        
        Parameters
        ----------
        d : dict
            As to_dict() gives it (status as a SimulationStatus or its int).
        
        Returns
        -------
        SimulationSummary
        
        Raises
        ------
        ValueError
            An unknown key, or a value of the wrong type or range (named).
        """
    def __eq__(self, arg0: typing.Any) -> typing.Any:
        ...
    def __getitem__(self, key: str) -> typing.Any:
        """
        The field `key`, as to_dict()[key].
        """
    def __getstate__(self) -> dict:
        ...
    def __repr__(self) -> str:
        ...
    def __setstate__(self, arg0: dict) -> None:
        ...
    def to_dict(self) -> dict:
        """
        Return the fields as a dict (also the pickle state).
        
        Returns
        -------
        dict
            One entry per field, by name.
        """
    @property
    def actuator_limited(self) -> int:
        """
        RK4 steps in which a drive limit (force, rate, speed) acted.
        """
    @property
    def brake_slips(self) -> int:
        """
        RK4 steps in which the hoist's brake slipped.
        """
    @property
    def commands_ignored(self) -> int:
        """
        Moves and operator commands ignored after an emergency stop or the fault reaction's stop.
        """
    @property
    def controller_rearms(self) -> int:
        """
        Times a latched controller was re-armed during the fault reaction's stop.
        """
    @property
    def dropped_readings(self) -> int:
        """
        Sensor samples that read NaN (all channels).
        """
    @property
    def estimator_coasting(self) -> int:
        """
        Rows whose EstimatorStatus was COASTING.
        """
    @property
    def estimator_faults(self) -> int:
        """
        Rows whose EstimatorStatus was FAULT.
        """
    @property
    def fault_latched_at(self) -> float:
        """
        Time of the first row whose controller status was FAULT [s] (NaN if none).
        """
    @property
    def fault_latched_samples(self) -> int:
        """
        Of the faulty rows, those whose controller status was FAULT.
        """
    @property
    def faulty_samples(self) -> int:
        """
        Rows whose controller status was neither OK nor SATURATED.
        """
    @property
    def hoist_limited(self) -> int:
        """
        RK4 steps in which a hoist drive limit (force, rate, speed) acted.
        """
    @property
    def hoist_moves_refused(self) -> int:
        """
        Rope-length goals the hoist reference refused (they would leave the rope range).
        """
    @property
    def holding_samples(self) -> int:
        """
        Of the faulty rows, those whose controller status was HOLDING_FORCE.
        """
    @property
    def moves_applied(self) -> int:
        """
        Moves given to the reference generator.
        """
    @property
    def moves_limited(self) -> int:
        """
        Of the moves, derived durations that could not meet a limit.
        """
    @property
    def operator_commands_applied(self) -> int:
        """
        Operator commands applied.
        """
    @property
    def period(self) -> float:
        """
        The control period T of the run [s].
        """
    @property
    def reason(self) -> str:
        """
        Why the run stopped early, or which faults it had (empty when completed).
        """
    @property
    def samples(self) -> int:
        """
        Rows written.
        """
    @property
    def saturated_samples(self) -> int:
        """
        Rows whose force was clipped.
        """
    @property
    def status(self) -> SimulationStatus:
        """
        How the run ended.
        """
    @property
    def stop_at(self) -> float:
        """
        Time of the run's first stop (operator, emergency or fault reaction) [s] (NaN if none).
        """
    @property
    def stop_kind(self) -> str:
        """
        How the first stop came: 'none', 'operator stop', 'emergency stop' or 'fault reaction'.
        """
    @property
    def t_end(self) -> float:
        """
        Time of the last row [s].
        """
class RunLog:
    """
    The log of one closed-loop run, as _simulate returns it, read-only.
    
    One property per signal of log_signals() (the numpy array the C++ loop wrote into, one row per
    control sample; None for a signal of a group the run did not log), the summary, and to_dict()
    with the keys arrays and summary (also as log["arrays"], log["summary"]).
    
    Parameters
    ----------
    arrays : dict of numpy.ndarray
        Arrays named after signals of log_signals(), taken as they are (no copy).
    summary : SimulationSummary
        How the run ended.
    
    Raises
    ------
    ValueError
        A name that is not a signal of log_signals().
    TypeError
        A value that is not a numpy.ndarray, or a summary that is not a SimulationSummary.
    """
    def __getitem__(self, key: str) -> typing.Any:
        """
        to_dict()[key]: 'arrays' or 'summary'.
        """
    def __getstate__(self) -> dict:
        ...
    def __init__(self, arrays: dict, summary: SimulationSummary) -> None:
        """
        Wrap arrays named after signals of log_signals() and a SimulationSummary (no copy).
        """
    def __repr__(self) -> str:
        ...
    def __setstate__(self, arg0: dict) -> None:
        ...
    def to_dict(self) -> dict:
        """
        Return the log as a dict (also the pickle state).
        
        Returns
        -------
        dict
            arrays (dict of numpy.ndarray, the arrays themselves) and summary (SimulationSummary).
        """
    @property
    def applied(self) -> numpy.ndarray | None:
        """
        The drive's force over the first RK4 step of period k [N], float64 array of shape (n, 2). None without a sensing chain.
        """
    @property
    def applied_report(self) -> numpy.ndarray | None:
        """
        The drive's report of its mean force over the last period, as the controller was given it (NaN: none) [N], float64 array of shape (n, 2). None without a sensing chain.
        """
    @property
    def arrays(self) -> dict:
        """
        dict of numpy.ndarray: every logged signal by its name (the same arrays as the properties).
        """
    @property
    def brake_state(self) -> numpy.ndarray | None:
        """
        BrakeState code of the hoist, uint8 array of shape (n,). None for a run without a hoist.
        """
    @property
    def disturbance(self) -> numpy.ndarray | None:
        """
        Disturbance D(t_k) [N, N m], float64 array of shape (n, 6).
        """
    @property
    def e(self) -> numpy.ndarray | None:
        """
        Combined error e = q_a - q_r - q_lu [m], float64 array of shape (n, 2).
        """
    @property
    def estimator_status(self) -> numpy.ndarray | None:
        """
        EstimatorStatus code, uint8 array of shape (n,). None without a sensing chain.
        """
    @property
    def f_hat(self) -> numpy.ndarray | None:
        """
        Lumped-term estimate [N], float64 array of shape (n, 2).
        """
    @property
    def fault(self) -> numpy.ndarray | None:
        """
        MeasurementFault code, uint8 array of shape (n,).
        """
    @property
    def force(self) -> numpy.ndarray | None:
        """
        Commanded force F_k (held until t_{k+1}) [N], float64 array of shape (n, 2).
        """
    @property
    def hoist_command(self) -> numpy.ndarray | None:
        """
        The hoist loop's command: a force (force mode) or a rope speed (speed mode) [N, m/s], float64 array of shape (n,). None for a run without a hoist.
        """
    @property
    def hoist_force(self) -> numpy.ndarray | None:
        """
        The hoist force over the first RK4 step (motor and brake) [N], float64 array of shape (n,). None for a run without a hoist.
        """
    @property
    def q(self) -> numpy.ndarray | None:
        """
        True plant coordinates at t_k [m, rad], float64 array of shape (n, 6).
        """
    @property
    def q_est(self) -> numpy.ndarray | None:
        """
        The coordinates the controller was given [m, rad], float64 array of shape (n, 6). None without a sensing chain.
        """
    @property
    def q_ref(self) -> numpy.ndarray | None:
        """
        Reference position [m], float64 array of shape (n, 2).
        """
    @property
    def qd(self) -> numpy.ndarray | None:
        """
        True plant rates at t_k [m/s, rad/s], float64 array of shape (n, 6).
        """
    @property
    def qd_est(self) -> numpy.ndarray | None:
        """
        The rates the controller was given [m/s, rad/s], float64 array of shape (n, 6). None without a sensing chain.
        """
    @property
    def qd_ref(self) -> numpy.ndarray | None:
        """
        Reference velocity [m/s], float64 array of shape (n, 2).
        """
    @property
    def qdd(self) -> numpy.ndarray | None:
        """
        True plant acceleration at t_k under the applied force and D(t_k) (NaN where the dynamics could not be solved) [m/s^2, rad/s^2], float64 array of shape (n, 6).
        """
    @property
    def qdd_ref(self) -> numpy.ndarray | None:
        """
        Reference acceleration [m/s^2], float64 array of shape (n, 2).
        """
    @property
    def reading(self) -> numpy.ndarray | None:
        """
        The sensors' readings (NaN: dropped, not measured) [m, rad], float64 array of shape (n, 6). None without a sensing chain.
        """
    @property
    def rope_length(self) -> numpy.ndarray | None:
        """
        True hook rope length l1 [m], float64 array of shape (n,). None for a run without a hoist.
        """
    @property
    def rope_length_meas(self) -> numpy.ndarray | None:
        """
        The rope length the controller was given (hoist encoder) [m], float64 array of shape (n,). None for a run without a hoist.
        """
    @property
    def rope_length_ref(self) -> numpy.ndarray | None:
        """
        Rope-length reference [m], float64 array of shape (n,). None for a run without a hoist.
        """
    @property
    def rope_rate(self) -> numpy.ndarray | None:
        """
        True rope rate (positive lowers) [m/s], float64 array of shape (n,). None for a run without a hoist.
        """
    @property
    def rope_rate_meas(self) -> numpy.ndarray | None:
        """
        The rope rate the controller was given [m/s], float64 array of shape (n,). None for a run without a hoist.
        """
    @property
    def rope_rate_ref(self) -> numpy.ndarray | None:
        """
        Rope-rate reference [m/s], float64 array of shape (n,). None for a run without a hoist.
        """
    @property
    def s(self) -> numpy.ndarray | None:
        """
        Sliding surface s = ed + Gamma e [m/s], float64 array of shape (n, 2).
        """
    @property
    def status(self) -> numpy.ndarray | None:
        """
        ControlStatus code, uint8 array of shape (n,).
        """
    @property
    def summary(self) -> SimulationSummary:
        """
        SimulationSummary: how the run ended (samples, status, reason, fault counts, period).
        """
    @property
    def t(self) -> numpy.ndarray | None:
        """
        Control-sample time t_k = k T [s], float64 array of shape (n,).
        """
class CranePreset:
    """
    A named crane with its standard move and reference limits.
    
    Attributes
    ----------
    name, description : str
    params : CraneParams
        The crane (plant and, by default, nominal).
    start, goal : numpy.ndarray
        The standard move [m], from rest at q0 at t = 0.
    travel_time : numpy.ndarray
        Its durations T_x, T_y [s]; NaN: derived from the limits.
    q0 : numpy.ndarray
        Initial coordinates of the standard experiment.
    duration : float
        Simulated time of the standard experiment [s].
    max_velocity, max_acceleration, max_jerk : numpy.ndarray
        Reference limits per axis [m/s, m/s^2, m/s^3].
    rated_load : float
        [kg].
    rated_force : numpy.ndarray
        The drive's rated force per axis, 1.5 (moving mass x max_acceleration + Coulomb friction) [N].
    """
    def __repr__(self) -> str:
        ...
    @property
    def description(self) -> str:
        """
        One line on the crane.
        """
    @property
    def duration(self) -> float:
        """
        Simulated time of the standard experiment [s].
        """
    @property
    def goal(self) -> numpy.typing.NDArray[numpy.float64]:
        """
        Goal of the standard move [m].
        """
    @property
    def max_acceleration(self) -> numpy.typing.NDArray[numpy.float64]:
        """
        Reference acceleration limit per axis [m/s^2].
        """
    @property
    def max_jerk(self) -> numpy.typing.NDArray[numpy.float64]:
        """
        Reference jerk limit per axis [m/s^3].
        """
    @property
    def max_velocity(self) -> numpy.typing.NDArray[numpy.float64]:
        """
        Reference speed limit per axis [m/s].
        """
    @property
    def name(self) -> str:
        """
        The preset's name.
        """
    @property
    def params(self) -> CraneParams:
        """
        The crane (CraneParams): the plant and, by default, the nominal.
        """
    @property
    def q0(self) -> numpy.typing.NDArray[numpy.float64]:
        """
        Initial coordinates of the standard experiment.
        """
    @property
    def rated_force(self) -> numpy.typing.NDArray[numpy.float64]:
        """
        The drive's rated force per axis [N]: 1.5 (moving mass x max_acceleration + Coulomb friction).
        """
    @property
    def rated_load(self) -> float:
        """
        Rated load [kg].
        """
    @property
    def start(self) -> numpy.typing.NDArray[numpy.float64]:
        """
        Start of the standard move [m].
        """
    @property
    def travel_time(self) -> numpy.typing.NDArray[numpy.float64]:
        """
        Durations T_x, T_y of the standard move [s]; NaN: derived from the limits.
        """
class DesignRule:
    """
    One designed gain and the rule behind it.
    
    Attributes
    ----------
    family : str
        'asmc_tde', 'smc_sac', 'tde_lqr', 'shaped_pd' or 'estimator'.
    field : str
        The configuration field it sets.
    value : list of float
    rule : str
        The rule, as a sentence with its numbers.
    """
    def __repr__(self) -> str:
        ...
    @property
    def family(self) -> str:
        """
        The configuration family: asmc_tde, smc_sac, tde_lqr, shaped_pd or estimator.
        """
    @property
    def field(self) -> str:
        """
        The field it sets.
        """
    @property
    def rule(self) -> str:
        """
        The rule, as a sentence with its numbers.
        """
    @property
    def value(self) -> list[float]:
        """
        The designed value (per axis or per weight).
        """
class ControllerDesign:
    """
    Every controller's configuration designed from a nominal crane.
    
    Attributes
    ----------
    frequency_ratio : float
        rho = w / w_lab, w the slow swing frequency of the undamped nominal pendulum.
    mass_ratio : float
        mu = min(m_x, m_y) / 25 kg.
    slow_frequency : float
        w [rad/s].
    asmc_tde, smc_sac : SlidingModeConfig
    tde_lqr : TdeLqrConfig
    shaped_pd : ShapedPdConfig
    acceleration_noise, angular_noise, force_noise : float
        The Kalman filter's designed process noise densities.
    rules : list of DesignRule
    """
    @property
    def acceleration_noise(self) -> float:
        """
        The Kalman filter's trolley acceleration noise density [m/s^2/sqrt(Hz)].
        """
    @property
    def angular_noise(self) -> float:
        """
        The Kalman filter's angular acceleration noise density [rad/s^2/sqrt(Hz)].
        """
    @property
    def asmc_tde(self) -> SlidingModeConfig:
        """
        ASMC-TDE's configuration (SlidingModeConfig).
        """
    @property
    def force_noise(self) -> float:
        """
        The Kalman filter's force rate noise density [N/s/sqrt(Hz)].
        """
    @property
    def frequency_ratio(self) -> float:
        """
        rho = w / w_lab.
        """
    @property
    def mass_ratio(self) -> float:
        """
        mu = min(m_x, m_y) / 25 kg.
        """
    @property
    def rules(self) -> list[DesignRule]:
        """
        Every designed value with its rule (list of DesignRule).
        """
    @property
    def shaped_pd(self) -> ShapedPdConfig:
        """
        The shaped loops' configuration (ShapedPdConfig).
        """
    @property
    def slow_frequency(self) -> float:
        """
        w, the slow swing frequency of the undamped nominal pendulum [rad/s].
        """
    @property
    def smc_sac(self) -> SlidingModeConfig:
        """
        SMC-SAC's configuration (SlidingModeConfig).
        """
    @property
    def tde_lqr(self) -> TdeLqrConfig:
        """
        TDE-LQR's configuration (TdeLqrConfig).
        """
class BrakeState(enum.IntEnum):
    """
    The hoist brake's state.
    """
    HOLDING: typing.ClassVar[BrakeState]
    OPEN: typing.ClassVar[BrakeState]
    RELEASING: typing.ClassVar[BrakeState]
    @classmethod
    def __new__(cls, value):
        ...
    def __format__(self, format_spec):
        ...
class HoistDrive:
    """
    The hoist drive: dead time, force or speed command, lag, rate and force limits, brake.
    
    Parameters
    ----------
    config : HoistDriveConfig
        The drive.
    T : float
        The control period [s].
    substeps : int
        RK4 steps of the plant per control period (step() is called once per RK4 step).
    
    Raises
    ------
    ConfigError
        A field out of range, a dead time that is not whole control periods, substeps < 1.
    """
    def __init__(self, config: typing.Any, T: typing.SupportsFloat | typing.SupportsIndex, substeps: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    def command(self, force: typing.SupportsFloat | typing.SupportsIndex, speed: typing.SupportsFloat | typing.SupportsIndex) -> None:
        """
        Set this control period's command.
        
        Parameters
        ----------
        force : float
            Force mode: the hoist force [N] (positive lengthens the rope).
        speed : float
            Speed mode: the rope speed reference [m/s]; force mode: the intended rope speed (0: idle),
            which only decides whether the hoist is idle.
        """
    def reset(self, rope_length: typing.SupportsFloat | typing.SupportsIndex = 0.0, hold: bool = False) -> None:
        """
        Zero force, brake open, counters cleared; with hold and a brake, the brake closed at rope_length.
        
        The dead-time line is filled with zero commands.
        
        Parameters
        ----------
        rope_length : float, optional
            [m] (default 0).
        hold : bool, optional
            Start with the brake holding (default False).
        """
    def step(self, rope_length: typing.SupportsFloat | typing.SupportsIndex, rope_speed: typing.SupportsFloat | typing.SupportsIndex) -> float:
        """
        Return the hoist force over the next RK4 step (of T / substeps).
        
        Parameters
        ----------
        rope_length : float
            [m] at the step's start.
        rope_speed : float
            [m/s] at the step's start.
        
        Returns
        -------
        float
            Fh = motor + brake [N].
        """
    @property
    def brake_force(self) -> float:
        """
        The brake's force [N].
        """
    @property
    def brake_state(self) -> BrakeState:
        """
        The brake's state (BrakeState).
        """
    @property
    def config(self) -> HoistDriveConfig:
        """
        The drive's configuration (HoistDriveConfig).
        """
    @property
    def force(self) -> float:
        """
        Motor plus brake force [N].
        """
    @property
    def limited_steps(self) -> int:
        """
        RK4 steps in which a limit acted.
        """
    @property
    def motor_force(self) -> float:
        """
        The motor's force [N].
        """
    @property
    def slip_steps(self) -> int:
        """
        RK4 steps in which the brake slipped.
        """
class HoistLimits:
    """
    Limits of the rope-length reference (+inf: unlimited).
    
    inf means unlimited. A hoist move whose duration is derived needs a finite velocity
    or acceleration limit; a hoist jog needs a finite acceleration limit.
    
    An immutable value: replace() returns a changed copy; every field is also a read-only
    property (see there for its unit and range).
    
    Parameters
    ----------
    max_hoist_velocity : float, optional
        Rope speed limit of derived hoist moves and of a hoist jog [m/s]; range: > 0 (inf allowed);
        default: inf.
    max_hoist_acceleration : float, optional
        Rope acceleration limit of derived hoist moves and of a hoist jog [m/s^2]; range: > 0 (inf
        allowed); default: inf.
    
    Raises
    ------
    ConfigError
        If a value is out of range or of the wrong type, or for an unknown keyword; its owner,
        field, value and rule say which (e.g. owner 'CraneParams', field 'm1', rule '> 0 and
        finite').
    """
    __hash__: typing.ClassVar[None] = None
    @staticmethod
    def field_names() -> list:
        """
        Return the names of every keyword: the fields of the table, then the other members.
        
        Returns
        -------
        list of str
            The keywords of the constructor, in the order of to_dict().
        """
    @staticmethod
    def fields() -> list:
        """
        Return the field table of this configuration.
        
        Returns
        -------
        list of dict
            One dict per field, in order: name, unit, doc, kind ('real', 'integer', 'choice' or
            'flag'), size (components), default, rule (as an error states it), lo, hi, lo_closed,
            hi_closed, allow_inf (the allowed range of every component) and choices (names, for a
            choice). The members beyond the table are listed by members().
        """
    @staticmethod
    def from_dict(data: typing.Any) -> HoistLimits:
        """
        Build the configuration from plain data (what tomllib or to_dict(deep=True) gives).
        
        Every key is a field or a child of this configuration; a nested table or a list of tables is
        read the same way, from the defaults of its type. The keys not given keep the defaults.
        
        Parameters
        ----------
        data : dict
            Field and child names to values: numbers, booleans, strings (a choice), lists (a vector,
            a list of records) and dicts (a nested configuration).
        
        Returns
        -------
        HoistLimits
            The configuration, checked as the constructor checks it.
        
        Raises
        ------
        ConfigError
            Naming the full path of the bad value, e.g. "reference.moves[1].duration[0]: must be > 0 and finite
            (got 0)", or of an unknown key with the closest known one, e.g. "plant.m22: unknown key;
            did you mean m2?" (its field is the path).
        """
    @staticmethod
    def members() -> list:
        """
        Return the members beyond the field table (nested configurations and the like).
        
        Returns
        -------
        list of dict
            One dict per member: name, type (numpydoc type) and doc.
        """
    def __eq__(self, arg0: typing.Any) -> typing.Any:
        ...
    def __getstate__(self) -> dict:
        ...
    def __init__(self, *, max_hoist_velocity: float = ..., max_hoist_acceleration: float = ...) -> None:
        """
        Build the configuration from keyword fields.
        
        Parameters
        ----------
        **kwargs
            Any of the fields (see the class docstring); the others keep their defaults.
        
        Raises
        ------
        ConfigError
            If a value is out of range or of the wrong type, or for an unknown keyword; its owner,
            field, value and rule say which (e.g. owner 'CraneParams', field 'm1', rule '> 0 and
            finite').
        """
    def __repr__(self) -> str:
        ...
    def __setstate__(self, arg0: dict) -> None:
        ...
    def replace(self, *, max_hoist_velocity: float = ..., max_hoist_acceleration: float = ...) -> HoistLimits:
        """
        Return a copy with the given fields changed.
        
        Parameters
        ----------
        **kwargs
            Fields to change, validated like the constructor's.
        
        Returns
        -------
        HoistLimits
            The new configuration; this object is unchanged.
        
        Raises
        ------
        ConfigError
            If a value is out of range or of the wrong type, or for an unknown keyword; its owner,
            field, value and rule say which (e.g. owner 'CraneParams', field 'm1', rule '> 0 and
            finite').
        """
    def to_dict(self, deep: bool = False) -> dict:
        """
        Return every field as a dict (the keyword arguments that rebuild this object).
        
        Parameters
        ----------
        deep : bool, optional
            Plain data all the way down (default False): the nested configurations and lists of them
            as dicts and lists, the vectors as lists; what from_dict() reads and a TOML writer writes.
        
        Returns
        -------
        dict
            Field name to value: float, int, bool, str (a choice) or numpy.ndarray (a vector, a list
            when deep), then the children (nested configurations, or their dicts when deep).
        """
    @property
    def max_hoist_acceleration(self) -> float:
        """
        Rope acceleration limit of derived hoist moves and of a hoist jog [m/s^2]; range: > 0 (inf allowed); default: inf.
        """
    @property
    def max_hoist_velocity(self) -> float:
        """
        Rope speed limit of derived hoist moves and of a hoist jog [m/s]; range: > 0 (inf allowed); default: inf.
        """
class HoistReferenceResult(enum.IntEnum):
    """
    Outcome of a HoistReference command (OK and LIMITED took effect).
    """
    BAD_DURATION: typing.ClassVar[HoistReferenceResult]
    LEAVES_RANGE: typing.ClassVar[HoistReferenceResult]
    LIMITED: typing.ClassVar[HoistReferenceResult]
    NON_FINITE: typing.ClassVar[HoistReferenceResult]
    NO_LIMITS: typing.ClassVar[HoistReferenceResult]
    OK: typing.ClassVar[HoistReferenceResult]
    OUT_OF_RANGE: typing.ClassVar[HoistReferenceResult]
    @classmethod
    def __new__(cls, value):
        ...
    def __format__(self, format_spec):
        ...
class HoistSample:
    """
    The rope-length reference at one instant, immutable.
    
    Attributes
    ----------
    length : float
        Rope length [m].
    rate : float
        Rope speed [m/s] (positive lowers).
    acc : float
        Rope acceleration [m/s^2].
    """
    __hash__: typing.ClassVar[None] = None
    def __eq__(self, arg0: typing.Any) -> typing.Any:
        ...
    def __getitem__(self, key: str) -> typing.Any:
        """
        The field `key`, as to_dict()[key].
        """
    def __getstate__(self) -> dict:
        ...
    def __repr__(self) -> str:
        ...
    def __setstate__(self, arg0: dict) -> None:
        ...
    def to_dict(self) -> dict:
        """
        Return the fields as a dict (also the pickle state).
        
        Returns
        -------
        dict
            One entry per field, by name.
        """
    @property
    def acc(self) -> float:
        """
        Rope acceleration [m/s^2].
        """
    @property
    def length(self) -> float:
        """
        Rope length [m].
        """
    @property
    def rate(self) -> float:
        """
        Rope speed [m/s] (positive lowers).
        """
class HoistReference:
    """
    The rope-length reference: the hoist's motion plan, independent of the trolley's.
    
    It holds a rope length, plans a quintic from the current length, speed and acceleration to a
    goal length at rest (set_goal), or follows a jog speed (set_velocity) that changes with at most
    max_hoist_acceleration and brakes to rest at the rope limit ahead. Every command starts from
    the current motion, so length, speed and acceleration stay continuous; its start time and
    duration are its own, so hoisting may overlap the travel. A refused command leaves the plan as
    it was and says why (HoistReferenceResult); a goal outside [min_rope_length, max_rope_length]
    is refused, never clipped.
    
    Parameters
    ----------
    hoist : HoistParams
        The hoist; its min_rope_length and max_rope_length bound every goal and jog.
    limits : HoistLimits, optional
        max_hoist_velocity and max_hoist_acceleration (default HoistLimits(): unlimited, so every
        move needs a duration and a jog is refused).
    
    Raises
    ------
    ValueError
        If hoist is not a HoistParams or limits not a HoistLimits.
    ConfigError
        If hoist is invalid.
    """
    def __init__(self, hoist: typing.Any, limits: typing.Any = None) -> None:
        ...
    def reset(self, length: typing.Any, t: typing.Any) -> None:
        """
        Hold `length` [m] at rest from time t on.
        
        Parameters
        ----------
        length : float
            [m], in [min_rope_length, max_rope_length].
        t : float
            Time [s], finite.
        
        Raises
        ------
        ValueError
            If length is outside the rope range or not finite, or t not finite.
        """
    def sample(self, t: typing.Any) -> HoistSample:
        """
        Return the reference at time t (non-decreasing; an earlier t returns the latest state).
        
        Parameters
        ----------
        t : float
            Time [s], finite.
        
        Returns
        -------
        HoistSample
        """
    def set_goal(self, rope_length: typing.Any, t: typing.Any, duration: typing.Any = None) -> HoistReferenceResult:
        """
        Plan a quintic to rest at `rope_length` from the reference's state at time t.
        
        Parameters
        ----------
        rope_length : float
            Goal [m], in [min_rope_length, max_rope_length] (outside, OUT_OF_RANGE).
        t : float
            Time the move starts [s] (at or after the latest sample time).
        duration : float, optional
            [s], > 0; None (the default) derives the shortest within the limits.
        
        Returns
        -------
        HoistReferenceResult
            OK or LIMITED when the command took effect; NON_FINITE, BAD_DURATION, NO_LIMITS,
            OUT_OF_RANGE or LEAVES_RANGE when it was refused (the plan is then unchanged).
        """
    def set_velocity(self, rate: typing.SupportsFloat | typing.SupportsIndex, t: typing.SupportsFloat | typing.SupportsIndex) -> HoistReferenceResult:
        """
        Jog the hoist at `rate` from time t on.
        
        The speed changes as a cubic in time with the acceleration at most max_hoist_acceleration,
        so the acceleration stays continuous, is held, and brakes to rest at the rope limit ahead
        (reached with the acceleration limit, no overshoot). A rate beyond max_hoist_velocity is
        commanded at it (LIMITED); a jog into a limit with no room to reach its speed becomes a move to
        the limit (LIMITED).
        
        Parameters
        ----------
        rate : float
            Rope speed [m/s], positive lowers, |rate| <= 100.
        t : float
            Time the jog starts [s].
        
        Returns
        -------
        HoistReferenceResult
            OK or LIMITED when the command took effect; NON_FINITE, BAD_DURATION, NO_LIMITS,
            OUT_OF_RANGE or LEAVES_RANGE when it was refused (the plan is then unchanged).
        """
    @property
    def limits(self) -> HoistLimits:
        """
        The limits (HoistLimits).
        """
    @property
    def mode(self) -> str:
        """
        'hold', 'move' or 'jog'.
        """
    @property
    def move_end(self) -> float:
        """
        When the current move ends [s]; -inf when holding, +inf when jogging.
        """
class SwayFilterConfig:
    """
    Sway filter of a speed-controlled crane: operator speed in, sway-free speed reference out.
    
    min_rope_length < max_rope_length, and the range holds the crane's l1.
    
    An immutable value: replace() returns a changed copy; every field is also a read-only
    property (see there for its unit and range).
    
    Parameters
    ----------
    period : float, optional
        The filter's period T [s]; range: in (0, 1] and finite; default: 0.002.
    mode : {'open_loop', 'closed_loop'}, optional
        Shaping alone, or shaping and the measured swing fed back; range: one of 'open_loop',
        'closed_loop'; default: 'open_loop'.
    shaper : {'zv', 'zvd', 'ei', 'none'}, optional
        The shaper of each swing mode; range: one of 'zv', 'zvd', 'ei', 'none'; default: 'zvd'.
    ei_tolerance : float, optional
        Residual vibration the EI shaper accepts at the nominal frequency; range: in (0, 0.5] and
        finite; default: 0.05.
    min_rope_length : float, optional
        Shortest hook rope length served [m]; range: in (0, 1000] and finite; default: 0.5.
    max_rope_length : float, optional
        Longest hook rope length served (sizes the buffer) [m]; range: in (0, 1000] and finite;
        default: 30.0.
    feedback_damping : float, optional
        Damping ratio the closed loop adds to the slow swing mode; range: in [0, 0.45] and finite;
        default: 0.1.
    max_velocity : array_like, shape (2,), optional
        Speed limit per axis [m/s]; range: each in (0, 100] and finite; default: [1.0, 1.0].
    max_acceleration : array_like, shape (2,), optional
        Acceleration limit of the ramped operator speed [m/s^2]; range: each in (0, 1000] and
        finite; default: [0.3, 0.3].
    max_jerk : array_like, shape (2,), optional
        Jerk limit of the ramped operator speed [m/s^3]; range: each in (0, 10000] and finite;
        default: [0.5, 0.5].
    
    Raises
    ------
    ConfigError
        If a value is out of range or of the wrong type, or for an unknown keyword; its owner,
        field, value and rule say which (e.g. owner 'CraneParams', field 'm1', rule '> 0 and
        finite').
    """
    __hash__: typing.ClassVar[None] = None
    @staticmethod
    def field_names() -> list:
        """
        Return the names of every keyword: the fields of the table, then the other members.
        
        Returns
        -------
        list of str
            The keywords of the constructor, in the order of to_dict().
        """
    @staticmethod
    def fields() -> list:
        """
        Return the field table of this configuration.
        
        Returns
        -------
        list of dict
            One dict per field, in order: name, unit, doc, kind ('real', 'integer', 'choice' or
            'flag'), size (components), default, rule (as an error states it), lo, hi, lo_closed,
            hi_closed, allow_inf (the allowed range of every component) and choices (names, for a
            choice). The members beyond the table are listed by members().
        """
    @staticmethod
    def from_dict(data: typing.Any) -> SwayFilterConfig:
        """
        Build the configuration from plain data (what tomllib or to_dict(deep=True) gives).
        
        Every key is a field or a child of this configuration; a nested table or a list of tables is
        read the same way, from the defaults of its type. The keys not given keep the defaults.
        
        Parameters
        ----------
        data : dict
            Field and child names to values: numbers, booleans, strings (a choice), lists (a vector,
            a list of records) and dicts (a nested configuration).
        
        Returns
        -------
        SwayFilterConfig
            The configuration, checked as the constructor checks it.
        
        Raises
        ------
        ConfigError
            Naming the full path of the bad value, e.g. "reference.moves[1].duration[0]: must be > 0 and finite
            (got 0)", or of an unknown key with the closest known one, e.g. "plant.m22: unknown key;
            did you mean m2?" (its field is the path).
        """
    @staticmethod
    def members() -> list:
        """
        Return the members beyond the field table (nested configurations and the like).
        
        Returns
        -------
        list of dict
            One dict per member: name, type (numpydoc type) and doc.
        """
    def __eq__(self, arg0: typing.Any) -> typing.Any:
        ...
    def __getstate__(self) -> dict:
        ...
    def __init__(self, *, period: float = 0.002, mode: typing.Literal['open_loop', 'closed_loop'] = 'open_loop', shaper: typing.Literal['zv', 'zvd', 'ei', 'none'] = 'zvd', ei_tolerance: float = 0.05, min_rope_length: float = 0.5, max_rope_length: float = 30.0, feedback_damping: float = 0.1, max_velocity: numpy.typing.ArrayLike = ..., max_acceleration: numpy.typing.ArrayLike = ..., max_jerk: numpy.typing.ArrayLike = ...) -> None:
        """
        Build the configuration from keyword fields.
        
        Parameters
        ----------
        **kwargs
            Any of the fields (see the class docstring); the others keep their defaults.
        
        Raises
        ------
        ConfigError
            If a value is out of range or of the wrong type, or for an unknown keyword; its owner,
            field, value and rule say which (e.g. owner 'CraneParams', field 'm1', rule '> 0 and
            finite').
        """
    def __repr__(self) -> str:
        ...
    def __setstate__(self, arg0: dict) -> None:
        ...
    def replace(self, *, period: float = ..., mode: typing.Literal['open_loop', 'closed_loop'] = ..., shaper: typing.Literal['zv', 'zvd', 'ei', 'none'] = ..., ei_tolerance: float = ..., min_rope_length: float = ..., max_rope_length: float = ..., feedback_damping: float = ..., max_velocity: numpy.typing.ArrayLike = ..., max_acceleration: numpy.typing.ArrayLike = ..., max_jerk: numpy.typing.ArrayLike = ...) -> SwayFilterConfig:
        """
        Return a copy with the given fields changed.
        
        Parameters
        ----------
        **kwargs
            Fields to change, validated like the constructor's.
        
        Returns
        -------
        SwayFilterConfig
            The new configuration; this object is unchanged.
        
        Raises
        ------
        ConfigError
            If a value is out of range or of the wrong type, or for an unknown keyword; its owner,
            field, value and rule say which (e.g. owner 'CraneParams', field 'm1', rule '> 0 and
            finite').
        """
    def to_dict(self, deep: bool = False) -> dict:
        """
        Return every field as a dict (the keyword arguments that rebuild this object).
        
        Parameters
        ----------
        deep : bool, optional
            Plain data all the way down (default False): the nested configurations and lists of them
            as dicts and lists, the vectors as lists; what from_dict() reads and a TOML writer writes.
        
        Returns
        -------
        dict
            Field name to value: float, int, bool, str (a choice) or numpy.ndarray (a vector, a list
            when deep), then the children (nested configurations, or their dicts when deep).
        """
    @property
    def ei_tolerance(self) -> float:
        """
        Residual vibration the EI shaper accepts at the nominal frequency; range: in (0, 0.5] and finite; default: 0.05.
        """
    @property
    def feedback_damping(self) -> float:
        """
        Damping ratio the closed loop adds to the slow swing mode; range: in [0, 0.45] and finite; default: 0.1.
        """
    @property
    def max_acceleration(self) -> numpy.typing.NDArray[numpy.float64]:
        """
        Acceleration limit of the ramped operator speed [m/s^2]; range: each in (0, 1000] and finite; default: [0.3, 0.3].
        """
    @property
    def max_jerk(self) -> numpy.typing.NDArray[numpy.float64]:
        """
        Jerk limit of the ramped operator speed [m/s^3]; range: each in (0, 10000] and finite; default: [0.5, 0.5].
        """
    @property
    def max_rope_length(self) -> float:
        """
        Longest hook rope length served (sizes the buffer) [m]; range: in (0, 1000] and finite; default: 30.0.
        """
    @property
    def max_velocity(self) -> numpy.typing.NDArray[numpy.float64]:
        """
        Speed limit per axis [m/s]; range: each in (0, 100] and finite; default: [1.0, 1.0].
        """
    @property
    def min_rope_length(self) -> float:
        """
        Shortest hook rope length served [m]; range: in (0, 1000] and finite; default: 0.5.
        """
    @property
    def mode(self) -> str:
        """
        Shaping alone, or shaping and the measured swing fed back; range: one of 'open_loop', 'closed_loop'; default: 'open_loop'.
        """
    @property
    def period(self) -> float:
        """
        The filter's period T [s]; range: in (0, 1] and finite; default: 0.002.
        """
    @property
    def shaper(self) -> str:
        """
        The shaper of each swing mode; range: one of 'zv', 'zvd', 'ei', 'none'; default: 'zvd'.
        """
class SwayFilterStatus(enum.IntEnum):
    """
    Outcome of one SwayFilter.update(), the most severe condition of the call.
    """
    NON_FINITE_SPEED: typing.ClassVar[SwayFilterStatus]
    NO_ANGLES: typing.ClassVar[SwayFilterStatus]
    OK: typing.ClassVar[SwayFilterStatus]
    ROPE_OUT_OF_RANGE: typing.ClassVar[SwayFilterStatus]
    SPEED_LIMITED: typing.ClassVar[SwayFilterStatus]
    @classmethod
    def __new__(cls, value):
        ...
    def __format__(self, format_spec):
        ...
class SwayFilterOutput:
    """
    What one SwayFilter.update() gives, immutable.
    
    Attributes
    ----------
    speed : numpy.ndarray, shape (2,)
        The speed reference for the drives [m/s], shape (2,).
    ramped : numpy.ndarray, shape (2,)
        The operator speed after the jog ramp [m/s], shape (2,).
    shaped : numpy.ndarray, shape (2,)
        The ramped speed after the shaper [m/s], shape (2,).
    correction : numpy.ndarray, shape (2,)
        The swing feedback [m/s], shape (2,) (zero open loop).
    rope_length : float
        The rope length the filter was timed for [m].
    omega : tuple
        The two swing frequencies at that length [rad/s], slow first.
    status : SwayFilterStatus
        The most severe condition of the call (SwayFilterStatus).
    """
    __hash__: typing.ClassVar[None] = None
    def __eq__(self, arg0: typing.Any) -> typing.Any:
        ...
    def __getitem__(self, key: str) -> typing.Any:
        """
        The field `key`, as to_dict()[key].
        """
    def __getstate__(self) -> dict:
        ...
    def __repr__(self) -> str:
        ...
    def __setstate__(self, arg0: dict) -> None:
        ...
    def to_dict(self) -> dict:
        """
        Return the fields as a dict (also the pickle state).
        
        Returns
        -------
        dict
            One entry per field, by name.
        """
    @property
    def correction(self) -> numpy.typing.NDArray[numpy.float64]:
        """
        The swing feedback [m/s], shape (2,) (zero open loop).
        """
    @property
    def omega(self) -> tuple[float, float]:
        """
        The two swing frequencies at that length [rad/s], slow first.
        """
    @property
    def ramped(self) -> numpy.typing.NDArray[numpy.float64]:
        """
        The operator speed after the jog ramp [m/s], shape (2,).
        """
    @property
    def rope_length(self) -> float:
        """
        The rope length the filter was timed for [m].
        """
    @property
    def shaped(self) -> numpy.typing.NDArray[numpy.float64]:
        """
        The ramped speed after the shaper [m/s], shape (2,).
        """
    @property
    def speed(self) -> numpy.typing.NDArray[numpy.float64]:
        """
        The speed reference for the drives [m/s], shape (2,).
        """
    @property
    def status(self) -> SwayFilterStatus:
        """
        The most severe condition of the call (SwayFilterStatus).
        """
class SwayFilter:
    """
    The sway filter: the operator's speed in, a sway-free speed reference out.
    
    The speed is ramped within max_acceleration and max_jerk, shaped for both swing modes at the
    current rope length (the impulses re-timed each call from the same buffer), and in closed loop
    the payload's measured offset from the trolley is fed back as a speed (docs/operator.md).
    
    Parameters
    ----------
    config : SwayFilterConfig
        Period, mode, shaper, rope range, feedback damping and the speed limits.
    crane : CraneParams
        The crane: its hook and payload masses, rigging length l2, g and damping set the swing modes;
        its l1 is the rope length when update() is given none.
    
    Raises
    ------
    ConfigError
        If the configuration or the crane is invalid, or the rope range does not hold the crane's l1.
    """
    def __init__(self, config: SwayFilterConfig, crane: CraneParams) -> None:
        ...
    def delay(self, l1: typing.SupportsFloat | typing.SupportsIndex) -> float:
        """
        The shaper's duration at rope length l1, the longer axis' [s].
        
        Parameters
        ----------
        l1 : float
            Hook rope length [m].
        
        Returns
        -------
        float
            How long after its ramp the reference still moves [s].
        """
    def reset(self, t: typing.SupportsFloat | typing.SupportsIndex = 0.0) -> None:
        """
        At rest: the buffer filled with zero speed, the ramp at rest from time t.
        
        Parameters
        ----------
        t : float, optional
            Time [s] (default 0).
        """
    def update(self, speed: typing.Any, t: typing.SupportsFloat | typing.SupportsIndex, rope_length: typing.SupportsFloat | typing.SupportsIndex | None = None, angles: typing.Any = None, stop: bool = False) -> SwayFilterOutput:
        """
        One period of the filter at time t (called once per period, t increasing).
        
        In C++ it writes `out` and returns its status.
        
        Parameters
        ----------
        speed : array_like, shape (2,)
            The operator's speed command per trolley axis [m/s].
        t : float
            Time [s].
        rope_length : float, optional
            The current hook rope length l1 [m]; None: the crane's l1.
        angles : array_like, shape (4,), optional
            The measured swing angles th1 .. th4 [rad]; None: no sway sensor (closed loop then runs open
            loop for this call and says so in the status).
        stop : bool, optional
            The operator stop, held while true: the output brakes at the limits unshaped from this
            period's motion, then moves back so that the braking's slow swing cancels; when it falls, the
            filter carries on from the stop's speed.
        
        Returns
        -------
        SwayFilterOutput
            speed (the reference for the drives), ramped, shaped and correction (numpy arrays [m/s]),
            rope_length (the length it was timed for [m]), omega (the two swing frequencies [rad/s]) and
            status (SwayFilterStatus); out["speed"] reads a field by name, as from a dict.
        """
    @property
    def capacity(self) -> int:
        """
        Periods the ring buffer holds.
        """
    @property
    def config(self) -> SwayFilterConfig:
        """
        The configuration (SwayFilterConfig).
        """
class SwayFilterControllerConfig:
    """
    The sway filter as a controller: operator speed (or the reference's velocity) in, speed reference out.
    
    The filter's period is the controller's; its rope range must hold the nominal crane's l1.
    
    An immutable value: replace() returns a changed copy; every field is also a read-only
    property (see there for its unit and range).
    
    Parameters
    ----------
    speed_loop_time : float, optional
        Time constant of the speed loop the controller closes on a force drive [s]; range: in (0,
        10] and finite; default: 0.02.
    filter : SwayFilterConfig, optional
        The sway filter: its period, mode, shaper, rope range and speed limits; default:
        SwayFilterConfig().
    limit : ActuatorLimit, optional
        Actuator limit per axis; default: ActuatorLimit().
    faults : FaultPolicy, optional
        Plausibility bounds and the hold-then-latch policy; default: FaultPolicy().
    nominal : CraneParams, optional
        The filter's crane: m1, m2, l2, g, d_1 .. d_4 set the swing modes, the masses and friction
        the force-drive speed loop; default: CraneParams().
    
    Raises
    ------
    ConfigError
        If a value is out of range or of the wrong type, or for an unknown keyword; its owner,
        field, value and rule say which (e.g. owner 'CraneParams', field 'm1', rule '> 0 and
        finite').
    """
    __hash__: typing.ClassVar[None] = None
    @staticmethod
    def field_names() -> list:
        """
        Return the names of every keyword: the fields of the table, then the other members.
        
        Returns
        -------
        list of str
            The keywords of the constructor, in the order of to_dict().
        """
    @staticmethod
    def fields() -> list:
        """
        Return the field table of this configuration.
        
        Returns
        -------
        list of dict
            One dict per field, in order: name, unit, doc, kind ('real', 'integer', 'choice' or
            'flag'), size (components), default, rule (as an error states it), lo, hi, lo_closed,
            hi_closed, allow_inf (the allowed range of every component) and choices (names, for a
            choice). The members beyond the table are listed by members().
        """
    @staticmethod
    def from_dict(data: typing.Any) -> SwayFilterControllerConfig:
        """
        Build the configuration from plain data (what tomllib or to_dict(deep=True) gives).
        
        Every key is a field or a child of this configuration; a nested table or a list of tables is
        read the same way, from the defaults of its type. The keys not given keep the defaults.
        
        Parameters
        ----------
        data : dict
            Field and child names to values: numbers, booleans, strings (a choice), lists (a vector,
            a list of records) and dicts (a nested configuration).
        
        Returns
        -------
        SwayFilterControllerConfig
            The configuration, checked as the constructor checks it.
        
        Raises
        ------
        ConfigError
            Naming the full path of the bad value, e.g. "reference.moves[1].duration[0]: must be > 0 and finite
            (got 0)", or of an unknown key with the closest known one, e.g. "plant.m22: unknown key;
            did you mean m2?" (its field is the path).
        """
    @staticmethod
    def members() -> list:
        """
        Return the members beyond the field table (nested configurations and the like).
        
        Returns
        -------
        list of dict
            One dict per member: name, type (numpydoc type) and doc.
        """
    def __eq__(self, arg0: typing.Any) -> typing.Any:
        ...
    def __getstate__(self) -> dict:
        ...
    def __init__(self, *, speed_loop_time: float = 0.02, filter: SwayFilterConfig | dict = ..., limit: ActuatorLimit | dict = ..., faults: FaultPolicy | dict = ..., nominal: CraneParams | dict = ...) -> None:
        """
        Build the configuration from keyword fields.
        
        Parameters
        ----------
        **kwargs
            Any of the fields (see the class docstring); the others keep their defaults.
        
        Raises
        ------
        ConfigError
            If a value is out of range or of the wrong type, or for an unknown keyword; its owner,
            field, value and rule say which (e.g. owner 'CraneParams', field 'm1', rule '> 0 and
            finite').
        """
    def __repr__(self) -> str:
        ...
    def __setstate__(self, arg0: dict) -> None:
        ...
    def replace(self, *, speed_loop_time: float = ..., filter: SwayFilterConfig | dict = ..., limit: ActuatorLimit | dict = ..., faults: FaultPolicy | dict = ..., nominal: CraneParams | dict = ...) -> SwayFilterControllerConfig:
        """
        Return a copy with the given fields changed.
        
        Parameters
        ----------
        **kwargs
            Fields to change, validated like the constructor's.
        
        Returns
        -------
        SwayFilterControllerConfig
            The new configuration; this object is unchanged.
        
        Raises
        ------
        ConfigError
            If a value is out of range or of the wrong type, or for an unknown keyword; its owner,
            field, value and rule say which (e.g. owner 'CraneParams', field 'm1', rule '> 0 and
            finite').
        """
    def to_dict(self, deep: bool = False) -> dict:
        """
        Return every field as a dict (the keyword arguments that rebuild this object).
        
        Parameters
        ----------
        deep : bool, optional
            Plain data all the way down (default False): the nested configurations and lists of them
            as dicts and lists, the vectors as lists; what from_dict() reads and a TOML writer writes.
        
        Returns
        -------
        dict
            Field name to value: float, int, bool, str (a choice) or numpy.ndarray (a vector, a list
            when deep), then the children (nested configurations, or their dicts when deep).
        """
    @property
    def faults(self) -> FaultPolicy:
        """
        Plausibility bounds and the hold-then-latch policy; default: FaultPolicy().
        """
    @property
    def filter(self) -> SwayFilterConfig:
        """
        The sway filter: its period, mode, shaper, rope range and speed limits; default: SwayFilterConfig().
        """
    @property
    def limit(self) -> ActuatorLimit:
        """
        Actuator limit per axis; default: ActuatorLimit().
        """
    @property
    def nominal(self) -> CraneParams:
        """
        The filter's crane: m1, m2, l2, g, d_1 .. d_4 set the swing modes, the masses and friction the force-drive speed loop; default: CraneParams().
        """
    @property
    def speed_loop_time(self) -> float:
        """
        Time constant of the speed loop the controller closes on a force drive [s]; range: in (0, 10] and finite; default: 0.02.
        """
class SwayFilterController(Controller):
    """
    The sway filter as a controller ("sway_filter"): a speed reference for the drives.
    
    Each update() filters the reference's operator_speed per axis (manual mode), or its velocity
    where that is NaN (automatic mode), with the measured rope length and, closed loop, the measured
    angles; ControlOutput.speed is the filter's output. On a force drive the controller closes the
    speed loop itself: force = m_a (speed - xd) / speed_loop_time plus the nominal friction at that
    speed. A rejected sample holds the last speed, a latched fault commands zero speed.
    
    Parameters
    ----------
    config : SwayFilterControllerConfig, optional
        The sway filter as a controller: operator speed (or the reference's velocity) in, speed
        reference out. Default: SwayFilterControllerConfig().
    
    Raises
    ------
    ValueError
        If config is not a SwayFilterControllerConfig.
    ConfigError
        If the configuration is invalid or the filter's rope range does not hold the crane's l1.
    
    Parameters
    ----------
    config : SwayFilterControllerConfig, optional
        The sway filter as a controller: operator speed (or the reference's velocity) in, speed
        reference out. Default: SwayFilterControllerConfig().
    
    Raises
    ------
    ValueError
        If config is not a SwayFilterControllerConfig.
    ConfigError
        If the configuration is invalid or the filter's rope range does not hold the crane's l1.
    """
    def __copy__(self) -> SwayFilterController:
        """
        A copy with the full state (its filter's buffer and ramp, held speed and latch).
        """
    def __deepcopy__(self, memo: dict) -> SwayFilterController:
        """
        A copy with the full state (its filter's buffer and ramp, held speed and latch).
        """
    def __getstate__(self) -> tuple:
        ...
    def __init__(self, config: SwayFilterControllerConfig = ...) -> None:
        ...
    def __setstate__(self, arg0: tuple) -> None:
        ...
    def update(self, q: typing.Annotated[numpy.typing.ArrayLike, numpy.float64], qd: typing.Annotated[numpy.typing.ArrayLike, numpy.float64], reference: ReferenceSample, t: typing.SupportsFloat | typing.SupportsIndex, applied_force: typing.Any = None) -> ControlOutput:
        """
        Compute the force of one control sample.
        
        Call it once every period T with the sample's time; samples that never arrive are
        accounted for from the time stamps. An invalid sample (non-finite, outside the plausibility bounds, time not increasing,
        a non-finite reference) is handled by the fault policy (status and fault), never raised.
        In C++ the measurement m (q, qd, the applied force) is the one taken at `time`; update()
        writes `out` and returns its status.
        
        Parameters
        ----------
        q : array_like, shape (6,)
            Measured coordinates [x, y, th1, th2, th3, th4] [m, m, rad, rad, rad, rad].
        qd : array_like, shape (6,)
            Measured rates [m/s, m/s, rad/s, rad/s, rad/s, rad/s].
        reference : ReferenceSample
            The reference of this instant (e.g. OnlineReference.sample(t)); a non-finite entry is
            rejected as NON_FINITE_REFERENCE.
        t : float
            Sample time [s].
        applied_force : array_like, shape (2,), optional
            The force the drives report they applied, per axis the mean over the last period [N]; NaN
            (or omitted) where not reported: the TDE-based laws then use the force they commanded.
        
        Returns
        -------
        ControlOutput
            force, unclipped, e_a, qdd_est, status and fault as ControlOutput describes them; here
            s is NaN (no sliding surface).
            e is the tracking error q_a - q_r, as e_a [m].
            f_hat is NaN (no estimate).
        
        Raises
        ------
        ValueError
            If q or qd does not have shape (6,), reference is not a ReferenceSample, or t is not a real
            number.
        """
    @property
    def commands_speed(self) -> bool:
        """
        True: ControlOutput.speed is the speed reference for a speed drive.
        """
    @property
    def config(self) -> SwayFilterControllerConfig:
        """
        The config it was built with.
        """
    @property
    def filter_status(self) -> SwayFilterStatus:
        """
        The filter's status of the last accepted sample (SwayFilterStatus).
        """
class StopPrediction:
    """
    Where a controlled stop would bring a reference to rest (predict_stop), immutable.
    
    Attributes
    ----------
    rest : numpy.ndarray, shape (2,)
        Where each axis comes to rest [m] (NaN without finite limits).
    distance : numpy.ndarray, shape (2,)
        rest minus the position at t, signed [m].
    low : numpy.ndarray, shape (2,)
        The lowest position each axis passes on its way to rest [m].
    high : numpy.ndarray, shape (2,)
        The highest position each axis passes on its way to rest [m].
    """
    __hash__: typing.ClassVar[None] = None
    def __eq__(self, arg0: typing.Any) -> typing.Any:
        ...
    def __getitem__(self, key: str) -> typing.Any:
        """
        The field `key`, as to_dict()[key].
        """
    def __getstate__(self) -> dict:
        ...
    def __repr__(self) -> str:
        ...
    def __setstate__(self, arg0: dict) -> None:
        ...
    def to_dict(self) -> dict:
        """
        Return the fields as a dict (also the pickle state).
        
        Returns
        -------
        dict
            One entry per field, by name.
        """
    @property
    def distance(self) -> numpy.typing.NDArray[numpy.float64]:
        """
        rest minus the position at t, signed [m].
        """
    @property
    def high(self) -> numpy.typing.NDArray[numpy.float64]:
        """
        The highest position each axis passes on its way to rest [m].
        """
    @property
    def low(self) -> numpy.typing.NDArray[numpy.float64]:
        """
        The lowest position each axis passes on its way to rest [m].
        """
    @property
    def rest(self) -> numpy.typing.NDArray[numpy.float64]:
        """
        Where each axis comes to rest [m] (NaN without finite limits).
        """
class EnvelopeResult(enum.IntEnum):
    """
    Outcome of an EnvelopePlanner command: OK took effect, anything else was refused.
    """
    CANNOT_CLEAR: typing.ClassVar[EnvelopeResult]
    GENERATOR_REFUSED: typing.ClassVar[EnvelopeResult]
    GOAL_IN_ZONE: typing.ClassVar[EnvelopeResult]
    HOIST_MOVING: typing.ClassVar[EnvelopeResult]
    NON_FINITE: typing.ClassVar[EnvelopeResult]
    NOT_AT_REST: typing.ClassVar[EnvelopeResult]
    OK: typing.ClassVar[EnvelopeResult]
    OUTSIDE_ROPE: typing.ClassVar[EnvelopeResult]
    OUTSIDE_TRAVEL: typing.ClassVar[EnvelopeResult]
    @classmethod
    def __new__(cls, value):
        ...
    def __format__(self, format_spec):
        ...
class EnvelopePhase(enum.IntEnum):
    """
    What the envelope planner is doing.
    """
    IDLE: typing.ClassVar[EnvelopePhase]
    JOG: typing.ClassVar[EnvelopePhase]
    LIFT: typing.ClassVar[EnvelopePhase]
    LOWER: typing.ClassVar[EnvelopePhase]
    STOPPING: typing.ClassVar[EnvelopePhase]
    TRAVEL: typing.ClassVar[EnvelopePhase]
    @classmethod
    def __new__(cls, value):
        ...
    def __format__(self, format_spec):
        ...
class EnvelopePlan:
    """
    What EnvelopePlanner.move_to() planned, immutable.
    
    Attributes
    ----------
    result : EnvelopeResult
        OK, or why the move was refused (EnvelopeResult).
    zone : int
        The zone behind a refusal, or the highest one lifted over; -1 if none.
    rope_length : float
        The rope length the travel runs at (for CANNOT_CLEAR the one the zone would need) [m].
    """
    __hash__: typing.ClassVar[None] = None
    def __eq__(self, arg0: typing.Any) -> typing.Any:
        ...
    def __getitem__(self, key: str) -> typing.Any:
        """
        The field `key`, as to_dict()[key].
        """
    def __getstate__(self) -> dict:
        ...
    def __repr__(self) -> str:
        ...
    def __setstate__(self, arg0: dict) -> None:
        ...
    def to_dict(self) -> dict:
        """
        Return the fields as a dict (also the pickle state).
        
        Returns
        -------
        dict
            One entry per field, by name.
        """
    @property
    def result(self) -> EnvelopeResult:
        """
        OK, or why the move was refused (EnvelopeResult).
        """
    @property
    def rope_length(self) -> float:
        """
        The rope length the travel runs at (for CANNOT_CLEAR the one the zone would need) [m].
        """
    @property
    def zone(self) -> int:
        """
        The zone behind a refusal, or the highest one lifted over; -1 if none.
        """
class EnvelopeSample:
    """
    One period of EnvelopePlanner.sample(), immutable.
    
    Attributes
    ----------
    trolley : ReferenceSample
        The trolley's reference (ReferenceSample).
    hoist : HoistSample
        The rope length's reference (HoistSample).
    phase : EnvelopePhase
        What the planner is doing (EnvelopePhase).
    guard_stop : bool
        The guard stopped the reference in this call.
    """
    __hash__: typing.ClassVar[None] = None
    def __eq__(self, arg0: typing.Any) -> typing.Any:
        ...
    def __getitem__(self, key: str) -> typing.Any:
        """
        The field `key`, as to_dict()[key].
        """
    def __getstate__(self) -> dict:
        ...
    def __repr__(self) -> str:
        ...
    def __setstate__(self, arg0: dict) -> None:
        ...
    def to_dict(self) -> dict:
        """
        Return the fields as a dict (also the pickle state).
        
        Returns
        -------
        dict
            One entry per field, by name.
        """
    @property
    def guard_stop(self) -> bool:
        """
        The guard stopped the reference in this call.
        """
    @property
    def hoist(self) -> HoistSample:
        """
        The rope length's reference (HoistSample).
        """
    @property
    def phase(self) -> EnvelopePhase:
        """
        What the planner is doing (EnvelopePhase).
        """
    @property
    def trolley(self) -> ReferenceSample:
        """
        The trolley's reference (ReferenceSample).
        """
class EnvelopePlanner:
    """
    The envelope planner: the reference kept inside travel limits, a rope range and no-go zones.
    
    A move lifts over a zone its payload would cross (lift, travel, lower) or is refused with the
    reason before it starts; every sample() the guard stops the reference when a controlled stop
    from one period ahead would leave the travel limits or come within a zone's margin
    (docs/operator.md, "The envelope planner").
    
    Parameters
    ----------
    envelope : dict
        EnvelopeConfig's keys: x, y, rope_length ([min, max] each), margin, swing_allowance and zones
        (a list of {'x': [a, b], 'y': [c, d], 'z_top': h}); or an object whose to_dict(deep=True) is
        such a dict.
    rigging : float
        The rigging length l2 below the hook [m].
    trolley_limits : ReferenceLimits
        Finite velocity, acceleration and jerk limits of the trolley axes.
    hoist_limits : HoistLimits
        Finite velocity and acceleration limits of the rope length.
    period : float
        The sample period [s].
    
    Raises
    ------
    ConfigError
        A value out of range (the message names it, e.g. envelope.zones[1].x) or a limit missing.
    """
    def __init__(self, envelope: typing.Any, rigging: typing.SupportsFloat | typing.SupportsIndex, trolley_limits: ReferenceLimits, hoist_limits: HoistLimits, period: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    def jog(self, velocity: typing.Annotated[numpy.typing.ArrayLike, numpy.float64], t: typing.SupportsFloat | typing.SupportsIndex) -> EnvelopeResult:
        """
        Follow the operator's speed under the guard.
        
        Parameters
        ----------
        velocity : array_like, shape (2,)
            [m/s].
        t : float
            Time [s].
        
        Returns
        -------
        EnvelopeResult
            OK, or why it was refused.
        """
    def move_to(self, goal: typing.Any, t: typing.SupportsFloat | typing.SupportsIndex, rope_length: typing.Any = None) -> EnvelopePlan:
        """
        Plan the move to goal, lifting over a zone the payload would cross.
        
        Parameters
        ----------
        goal : array_like, shape (2,)
            Trolley goal [m].
        t : float
            Time [s].
        rope_length : float, optional
            The rope length at the goal [m]; None: as it is now.
        
        Returns
        -------
        EnvelopePlan
            result, zone and rope_length.
        """
    def reset(self, position: typing.Annotated[numpy.typing.ArrayLike, numpy.float64], rope_length: typing.SupportsFloat | typing.SupportsIndex, t: typing.SupportsFloat | typing.SupportsIndex = 0.0) -> EnvelopeResult:
        """
        At rest at position with rope_length from t.
        
        Parameters
        ----------
        position : array_like, shape (2,)
            Trolley position [m].
        rope_length : float
            Hook rope length l1 [m].
        t : float, optional
            Time [s].
        
        Returns
        -------
        EnvelopeResult
            OK, or why it was refused (outside the ranges, non-finite).
        """
    def sample(self, t: typing.SupportsFloat | typing.SupportsIndex) -> EnvelopeSample:
        """
        One period: the phases advance and the guard runs.
        
        Parameters
        ----------
        t : float
            Time [s], increasing by the period.
        
        Returns
        -------
        EnvelopeSample
            trolley, hoist, phase and guard_stop.
        """
    def stop(self, t: typing.SupportsFloat | typing.SupportsIndex) -> EnvelopeResult:
        """
        A controlled stop of the trolley (a lift or lowering in progress finishes).
        
        Parameters
        ----------
        t : float
            Time [s].
        
        Returns
        -------
        EnvelopeResult
            OK, or why it was refused.
        """
    def zone_at(self, trolley: typing.Annotated[numpy.typing.ArrayLike, numpy.float64], rope_length: typing.SupportsFloat | typing.SupportsIndex, clearance: typing.SupportsFloat | typing.SupportsIndex) -> int:
        """
        The first zone whose clearance the payload would be in.
        
        Parameters
        ----------
        trolley : array_like, shape (2,)
            Trolley position [m].
        rope_length : float
            Hook rope length [m].
        clearance : float
            [m].
        
        Returns
        -------
        int
            The zone's index, or -1.
        """
    @property
    def envelope(self) -> dict:
        """
        The envelope it keeps, as a dict of EnvelopeConfig's keys.
        """
    @property
    def guard_stops(self) -> int:
        """
        Stops the guard made since construction.
        """
    @property
    def phase(self) -> EnvelopePhase:
        """
        What the planner is doing (EnvelopePhase).
        """
class McError(enum.IntEnum):
    """
    ErrorID of a motion block.
    """
    AXIS_STOPPING: typing.ClassVar[McError]
    EXCEEDS_AXIS_LIMIT: typing.ClassVar[McError]
    INVALID_PARAMETER: typing.ClassVar[McError]
    NONE: typing.ClassVar[McError]
    OUT_OF_RANGE: typing.ClassVar[McError]
    REFUSED: typing.ClassVar[McError]
    @classmethod
    def __new__(cls, value):
        ...
    def __format__(self, format_spec):
        ...
class McOutputs:
    """
    The outputs of a motion block after a call, immutable.
    """
    def __repr__(self) -> str:
        ...
    @property
    def active(self) -> bool:
        """
        Active: the block has control of the axis.
        """
    @property
    def busy(self) -> bool:
        """
        Busy: the block has not finished.
        """
    @property
    def command_aborted(self) -> bool:
        """
        CommandAborted: a later block took over.
        """
    @property
    def done(self) -> bool:
        """
        Done: the command completed.
        """
    @property
    def error(self) -> bool:
        """
        Error: the command was refused (see error_id).
        """
    @property
    def error_id(self) -> McError:
        """
        ErrorID (McError).
        """
    @property
    def in_velocity(self) -> bool:
        """
        InVelocity (MC_MoveVelocity): at the commanded speed.
        """
class MotionAxis:
    """
    One trolley axis of the reference, commanded by the motion blocks.
    
    Parameters
    ----------
    limits : ReferenceLimits
        Its component `component` gives the axis' velocity, acceleration and jerk limits (finite, > 0).
    component : int
        0: x (trolley), 1: y (bridge).
    start : float, optional
        The position it rests at from t0 [m] (default 0).
    t0 : float, optional
        [s] (default 0).
    
    Raises
    ------
    ConfigError
        A limit that is not finite and > 0 (the message names it).
    """
    def __init__(self, limits: typing.Any, component: typing.Any, start: typing.SupportsFloat | typing.SupportsIndex = 0.0, t0: typing.SupportsFloat | typing.SupportsIndex = 0.0) -> None:
        ...
    def sample(self, t: typing.SupportsFloat | typing.SupportsIndex) -> tuple[float, float, float]:
        """
        The axis at time t, once per cycle after its blocks.
        
        With the rope length and rate last given (a shaped jog).
        
        Parameters
        ----------
        t : float
            [s], non-decreasing.
        
        Returns
        -------
        tuple of float
            (position [m], velocity [m/s], acceleration [m/s^2]).
        """
    @property
    def max_acceleration(self) -> float:
        """
        The axis' acceleration limit [m/s^2].
        """
    @property
    def max_jerk(self) -> float:
        """
        The axis' jerk limit [m/s^3].
        """
    @property
    def max_velocity(self) -> float:
        """
        The axis' velocity limit [m/s].
        """
class McMoveAbsolute:
    """
    MC_MoveAbsolute: automatic positioning of an axis to a goal.
    """
    def __call__(self, axis: MotionAxis, execute: bool, position: typing.SupportsFloat | typing.SupportsIndex, velocity: typing.SupportsFloat | typing.SupportsIndex, acceleration: typing.SupportsFloat | typing.SupportsIndex, jerk: typing.SupportsFloat | typing.SupportsIndex, t: typing.SupportsFloat | typing.SupportsIndex) -> McOutputs:
        """
        One cycle of MC_MoveAbsolute.
        
        Parameters
        ----------
        axis : MotionAxis
            The axis it commands.
        execute : bool
            Execute.
        position : float
            [m].
        velocity : float
            [m/s].
        acceleration : float
            [m/s^2].
        jerk : float
            [m/s^3], the peaks of the move within them.
        t : float
            The cycle's time [s].
        
        Call it once per cycle, before MotionAxis.sample(t) of that cycle; it acts on the rising edge
        of execute, and a later block on the same axis takes over (this one then reports
        command_aborted).
        
        Returns
        -------
        McOutputs
            done (in_velocity for MC_MoveVelocity), busy, active, command_aborted, error, error_id.
        """
    def __init__(self) -> None:
        ...
    @property
    def outputs(self) -> McOutputs:
        """
        The outputs of the last call (McOutputs).
        """
class McMoveVelocity:
    """
    MC_MoveVelocity: the axis at a speed (manual assist).
    """
    def __call__(self, axis: MotionAxis, execute: bool, velocity: typing.SupportsFloat | typing.SupportsIndex, t: typing.SupportsFloat | typing.SupportsIndex) -> McOutputs:
        """
        One cycle of MC_MoveVelocity (the axis' acceleration and jerk).
        
        Parameters
        ----------
        axis : MotionAxis
            The axis it commands.
        execute : bool
            Execute.
        velocity : float
            [m/s], signed.
        t : float
            The cycle's time [s].
        
        Call it once per cycle, before MotionAxis.sample(t) of that cycle; it acts on the rising edge
        of execute, and a later block on the same axis takes over (this one then reports
        command_aborted).
        
        Returns
        -------
        McOutputs
            done (in_velocity for MC_MoveVelocity), busy, active, command_aborted, error, error_id.
        """
    def __init__(self) -> None:
        ...
    @property
    def outputs(self) -> McOutputs:
        """
        The outputs of the last call (McOutputs).
        """
class McStop:
    """
    MC_Stop: a controlled stop of the axis; it holds the axis while Execute is TRUE.
    """
    def __call__(self, axis: MotionAxis, execute: bool, t: typing.SupportsFloat | typing.SupportsIndex) -> McOutputs:
        """
        One cycle of MC_Stop.
        
        Parameters
        ----------
        axis : MotionAxis
            The axis it commands.
        execute : bool
            Execute.
        t : float
            The cycle's time [s].
        
        Call it once per cycle, before MotionAxis.sample(t) of that cycle; it acts on the rising edge
        of execute, and a later block on the same axis takes over (this one then reports
        command_aborted).
        
        Returns
        -------
        McOutputs
            done (in_velocity for MC_MoveVelocity), busy, active, command_aborted, error, error_id.
        """
    def __init__(self) -> None:
        ...
    @property
    def outputs(self) -> McOutputs:
        """
        The outputs of the last call (McOutputs).
        """
def _simulate(config: SimulationConfig, controller: typing.Any, period: typing.SupportsFloat | typing.SupportsIndex | None = None) -> RunLog:
    """
    Run the closed loop in C++; use antisway.simulate() instead.
    
    The controller is reset and then sampled at t_k = k T, T its period; the reference generator
    is fed config.reference.moves; the plant is integrated by RK4 with config.substeps steps per period, the
    force held over each period. The GIL is released for the built-in controllers.
    
    Parameters
    ----------
    config : SimulationConfig
        The run.
    controller : Controller or object
        AsmcTde, SmcSac, TdeLqr, a Python subclass of Controller, or any object with a method
        update(q, qd, reference, t) returning the force [Fx, Fy] [N] (a length-2 sequence, or a
        dict with key "force") and optionally reset(). Python controllers run with the GIL held,
        behind the fault policy of the built-in ones (FaultPolicy() for a plain object): a
        non-finite or wrongly shaped force holds the last force, then latches zero force.
    period : float, optional
        The control period [s] of a plain object (else its `period` attribute is used); for a
        Controller it must be None or equal to controller.period (default None).
    
    Returns
    -------
    RunLog
        One array per signal of log_signals() (its attribute, and arrays[name]): one row per
        control sample k, shape (n,) for a signal of width 1, else (n, width). The signals of
        group 'sensing' only when the sensing is not ideal (config.estimator.kind not 'truth', or
        config.actuator not ideal), those of group 'hoist' only when the run hoists
        (config.hoists()); the others are None. summary: how the run ended (samples written,
        status, reason, the fault and limit counts, period).
    
    Raises
    ------
    ConfigError
        If the configuration does not fit the controller's period (e.g. more than
        limits()['max_samples'] samples) or the controller's period is not > 0 and finite.
    ValueError
        If an argument has the wrong type, or period is missing for a plain object.
    Exception
        Whatever the update (or reset) of a Python controller raised: the run ends at that sample.
    """
def actuator_preset(name: str) -> ActuatorConfig:
    """
    Return a named drive.
    
    Parameters
    ----------
    name : str
        'ideal', 'industrial' (force command, 20 ms lag, 2,000 N/s) or 'industrial_speed' (the same
        drive commanded by speed).
    
    Returns
    -------
    ActuatorConfig
    
    Raises
    ------
    ConfigError
        If the name is not a preset.
    """
def actuator_preset_names() -> list[str]:
    """
    Return the names of the drive presets.
    
    Returns
    -------
    list of str
    """
def braking_distance(speed: typing.SupportsFloat | typing.SupportsIndex, max_acceleration: typing.SupportsFloat | typing.SupportsIndex, max_jerk: typing.SupportsFloat | typing.SupportsIndex) -> float:
    """
    The distance of the time-optimal stop from speed |v| at the acceleration and jerk limits.
    
    From zero acceleration, with the acceleration at most A and the jerk at most J: for
    |v| >= A^2 / J the jerk goes to -A, a plateau, and back to 0; otherwise the acceleration is a
    triangle of peak sqrt(|v| J). The average speed of a profile symmetric in time is |v| / 2, times
    its duration. +inf for a limit that is not > 0; NaN for a non-finite speed.
    
    Parameters
    ----------
    speed : float
        [m/s].
    max_acceleration : float
        [m/s^2].
    max_jerk : float
        [m/s^3].
    
    Returns
    -------
    float
        [m]: |v| (|v|/A + A/J)/2 for |v| >= A^2/J, else |v| sqrt(|v|/J).
    """
def braking_time(speed: typing.SupportsFloat | typing.SupportsIndex, max_acceleration: typing.SupportsFloat | typing.SupportsIndex, max_jerk: typing.SupportsFloat | typing.SupportsIndex) -> float:
    """
    The duration of that stop.
    
    |v| / A + A / J, or 2 sqrt(|v| / J).
    
    Parameters
    ----------
    speed : float
        [m/s].
    max_acceleration : float
        [m/s^2].
    max_jerk : float
        [m/s^3].
    
    Returns
    -------
    float
        [s].
    """
def care_residual(A: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[m, n]"], B: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[m, n]"], Q: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[m, n]"], R: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[m, n]"], X: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[m, n]"]) -> float:
    """
    Relative residual of a CARE solution: ||res||_F over the sum of its terms' norms.
    
    The norms are Frobenius norms, so 1e-15 means "exact to rounding" whatever the scaling of the
    weights.
    
    Parameters
    ----------
    A : numpy.ndarray
        State matrix, shape (n, n).
    B : numpy.ndarray
        Input matrix, shape (n, m).
    Q : numpy.ndarray
        State weight, shape (n, n), symmetric positive semi-definite.
    R : numpy.ndarray
        Input weight, shape (m, m), symmetric positive definite.
    X : numpy.ndarray
        The solution, shape (n, n).
    
    Returns
    -------
    float
        The relative residual.
    """
def controlled_stop(reference: OnlineReference, t: typing.SupportsFloat | typing.SupportsIndex) -> ReferenceResult:
    """
    Start the controlled stop: the reference ramps to rest from its state at t within its limits.
    
    It is set_velocity(0) of the reference.
    
    Parameters
    ----------
    reference : OnlineReference
        The reference generator (changed).
    t : float
        Time [s].
    
    Returns
    -------
    ReferenceResult
        OK or LIMITED when the stop took effect; NO_LIMITS without finite acceleration and jerk limits.
    """
def coriolis(params: CraneParams, q: typing.Annotated[numpy.typing.ArrayLike, numpy.float64], qd: typing.Annotated[numpy.typing.ArrayLike, numpy.float64]) -> numpy.typing.NDArray[numpy.float64]:
    """
    Coriolis and centrifugal vector c = C(q, qd) qd of eq. 2.
    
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
def crane_actuator_preset(name: str, crane: CraneParams) -> ActuatorConfig:
    """
    Return a named drive sized for a crane (docs/cranes.md).
    
    The same class of drive on another crane: the rate limit and the speed loop's gain of each axis
    are the preset's per kg of Table 1's moving mass of that axis (25 kg x, 45 kg y) times the
    crane's, so the drive builds the same acceleration per second and closes its speed loop at the
    same 20 ms on every crane; lag and dead time are times and stay. On the lab crane it equals
    actuator_preset(name) exactly.
    
    Parameters
    ----------
    name : str
        'ideal', 'industrial' or 'industrial_speed'.
    crane : CraneParams
        The crane the drive moves (the plant).
    
    Returns
    -------
    ActuatorConfig
    
    Raises
    ------
    ConfigError
        If the name is not a preset.
    """
def crane_hoist_drive_preset(name: str, crane: CraneParams, hoist: HoistParams | None = None) -> HoistDriveConfig:
    """
    Return a named hoist drive sized for a crane.
    
    Forces (rate limit, brake force, force limit), the speed gain and the brake's stiffness and
    damping scale with the hoisted mass m1 + m2 + drum_inertia against the lab crane's (15 kg;
    force limit 2 and brake 1.6 times the load's weight), so the drive accelerates the load alike,
    closes its speed loop at the same 20 ms and the brake holds it at the same frequency; times and
    speeds stay. On the lab crane with the default HoistParams it is hoist_drive_preset(name)
    exactly.
    
    Parameters
    ----------
    name : str
        As for hoist_drive_preset.
    crane : CraneParams
        The crane.
    hoist : HoistParams, optional
        The hoist; None (the default) means HoistParams().
    
    Returns
    -------
    HoistDriveConfig
    
    Raises
    ------
    ConfigError
        If the name is not a preset, or crane or hoist is invalid.
    """
def crane_preset(name: str) -> CranePreset:
    """
    Return a named crane (docs/cranes.md).
    
    Parameters
    ----------
    name : str
        'lab' (Table 1), 'overhead_10t' or 'gantry_40t'.
    
    Returns
    -------
    CranePreset
    
    Raises
    ------
    ConfigError
        If the name is not a preset (the message lists the known ones).
    """
def crane_preset_names() -> list[str]:
    """
    Return the names of the crane presets.
    
    Returns
    -------
    list of str
    """
def crane_sensor_preset(name: str, crane: CraneParams) -> SensorConfig:
    """
    Return a sensor preset for another crane.
    
    The applied-force report's resolution and noise are the preset's per kg of Table 1's moving
    mass of each axis (25 kg x, 45 kg y) times the crane's (a drive's torque estimate resolves and
    errs by a fraction of its rating, and the drive is sized with the moving mass); the other
    channels are lengths, angles and times and stay. On the lab crane
    it is sensor_preset(name) exactly (docs/sensing.md).
    
    Parameters
    ----------
    name : str
        'ideal', 'lab' or 'industrial'.
    crane : CraneParams
        The crane.
    
    Returns
    -------
    SensorConfig
    
    Raises
    ------
    ConfigError
        An unknown preset name, or a crane outside its ranges.
    """
def dare_residual(A: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[m, n]"], B: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[m, n]"], Q: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[m, n]"], R: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[m, n]"], X: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[m, n]"]) -> float:
    """
    Relative residual of a DARE solution: ||res||_F over the sum of its terms' norms.
    
    Parameters
    ----------
    A : numpy.ndarray
        State matrix, shape (n, n).
    B : numpy.ndarray
        Input matrix, shape (n, m).
    Q : numpy.ndarray
        State weight, shape (n, n), symmetric positive semi-definite.
    R : numpy.ndarray
        Input weight, shape (m, m), symmetric positive definite.
    X : numpy.ndarray
        The solution, shape (n, n).
    
    Returns
    -------
    float
        The relative residual.
    """
def design_controllers(nominal: CraneParams, T: typing.SupportsFloat | typing.SupportsIndex = 0.002, max_force: typing.Any = None, actuator: typing.Any = None) -> ControllerDesign:
    """
    Design every controller from the nominal crane (docs/controllers.md, "Design from the crane").
    
    Parameters
    ----------
    nominal : CraneParams
        The crane the controllers are built for.
    T : float, optional
        Control period [s].
    max_force : sequence of 2 floats, optional
        The drive's force limit per axis [N] (default: none).
    actuator : ActuatorConfig, optional
        The drive: every controller's limit is its max_force, rate_limit and lag (the model of the
        drive the TDE laws predict the applied force from). Not together with ``max_force``.
    
    Returns
    -------
    ControllerDesign
        On the lab crane (CraneParams()) the configurations equal Table 1 and this project's defaults.
    
    Raises
    ------
    ConfigError
        A value out of range (nominal, T, max_force not > 0; inf is no limit), or a design a
        controller refuses (e.g. TDE-LQR's Riccati check).
    """
def disturbance_keys() -> dict:
    """
    Return the keys of a disturbance table per kind (what from_dict reads).
    
    Returns
    -------
    dict
        kind name -> (list of keys, number of them that are required: the first ones).
    """
def forward_dynamics(params: CraneParams, q: typing.Annotated[numpy.typing.ArrayLike, numpy.float64], qd: typing.Annotated[numpy.typing.ArrayLike, numpy.float64], force: typing.Annotated[numpy.typing.ArrayLike, numpy.float64], disturbance: typing.Annotated[numpy.typing.ArrayLike, numpy.float64] | None = None) -> numpy.typing.NDArray[numpy.float64]:
    """
    Accelerations qdd = M^-1 (F - c - G - D - U_f) of eq. 2.
    
    Solved with a fixed-size Cholesky factorisation; on failure (a DynamicsStatus other than kOk)
    qdd is left untouched.
    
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
def gravity(params: CraneParams, q: typing.Annotated[numpy.typing.ArrayLike, numpy.float64]) -> numpy.typing.NDArray[numpy.float64]:
    """
    Gravity vector G(q) = dV/dq of eq. 2.
    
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
def hoist_coriolis(params: CraneParams, q: typing.Annotated[numpy.typing.ArrayLike, numpy.float64], qd: typing.Annotated[numpy.typing.ArrayLike, numpy.float64]) -> numpy.typing.NDArray[numpy.float64]:
    """
    Coriolis and centrifugal vector c = C(q, qd) qd, with the rope-speed terms.
    
    Parameters
    ----------
    params : CraneParams
        The crane (its l1 is not read: the rope length is q[6]).
    q : array_like, shape (7,)
        Coordinates [x, y, th1, th2, th3, th4, l1] [m, m, rad, rad, rad, rad, m], finite.
    qd : array_like, shape (7,)
        Rates [xd, yd, th1d, th2d, th3d, th4d, l1d] (l1d > 0 lowers), finite.
    
    Returns
    -------
    numpy.ndarray, shape (7,)
        c [N, N, N m, N m, N m, N m, N].
    
    Raises
    ------
    ValueError
        If params is not a CraneParams, hoist not a HoistParams, or an array has the wrong shape or
        a non-finite entry; the message names the argument.
    """
def hoist_drive_preset(name: str) -> HoistDriveConfig:
    """
    Return a named hoist drive for the lab crane (Table 1, default HoistParams; docs/hoisting.md).
    
    Parameters
    ----------
    name : str
        'ideal' (the command reaches the plant unchanged, no brake), 'industrial' (force command,
        20 ms lag, 1,200 N/s, 196 N force limit, 157 N holding brake) or 'industrial_speed' (the same
        drive commanded by rope speed).
    
    Returns
    -------
    HoistDriveConfig
    
    Raises
    ------
    ConfigError
        If the name is not a preset.
    """
def hoist_drive_preset_names() -> list[str]:
    """
    Return the names of the hoist drive presets.
    
    Returns
    -------
    list of str
    """
def hoist_forward_dynamics(params: CraneParams, q: typing.Annotated[numpy.typing.ArrayLike, numpy.float64], qd: typing.Annotated[numpy.typing.ArrayLike, numpy.float64], force: typing.Annotated[numpy.typing.ArrayLike, numpy.float64], disturbance: typing.Annotated[numpy.typing.ArrayLike, numpy.float64] | None = None, hoist: HoistParams | None = None) -> numpy.typing.NDArray[numpy.float64]:
    """
    Accelerations qdd = M^-1 (F - c - G - D - U_f) of the crane with a hoist.
    
    F = [Fx, Fy, Fh] is placed on rows x, y, l1. A rope length l1 <= 0 or |th2|, |th4| at pi/2
    returns kSingularMassMatrix, a non-finite input or result kNonFinite; qdd is then left
    untouched (Python raises ValueError).
    
    Parameters
    ----------
    params : CraneParams
        The crane (its l1 is not read: the rope length is q[6]).
    q : array_like, shape (7,)
        Coordinates [x, y, th1, th2, th3, th4, l1] [m, m, rad, rad, rad, rad, m], finite.
    qd : array_like, shape (7,)
        Rates [xd, yd, th1d, th2d, th3d, th4d, l1d] (l1d > 0 lowers), finite.
    force : array_like, shape (3,)
        [Fx, Fy, Fh] [N]: the trolley forces and the hoist's force along l1 (positive lengthens
        the rope; the drum's pull that holds the load is negative), finite.
    disturbance : array_like, shape (7,), optional
        D [N, N, N m, N m, N m, N m, N], finite; None (the default) means zero.
    hoist : HoistParams, optional
        The hoist; None (the default) means HoistParams().
    
    Returns
    -------
    numpy.ndarray, shape (7,)
        qdd.
    
    Raises
    ------
    ValueError
        As the other functions, or if M(q) is singular (l1 <= 0, |th2| or |th4| at pi/2) or the
        result not finite.
    """
def hoist_gravity(params: CraneParams, q: typing.Annotated[numpy.typing.ArrayLike, numpy.float64]) -> numpy.typing.NDArray[numpy.float64]:
    """
    Gravity vector G(q) = dV/dq.
    
    Parameters
    ----------
    params : CraneParams
        The crane (its l1 is not read: the rope length is q[6]).
    q : array_like, shape (7,)
        Coordinates [x, y, th1, th2, th3, th4, l1] [m, m, rad, rad, rad, rad, m], finite.
    
    Returns
    -------
    numpy.ndarray, shape (7,)
        G; G[6] = -(m1 + m2) g C1 C2.
    
    Raises
    ------
    ValueError
        If params is not a CraneParams, hoist not a HoistParams, or an array has the wrong shape or
        a non-finite entry; the message names the argument.
    """
def hoist_mass_matrix(params: CraneParams, q: typing.Annotated[numpy.typing.ArrayLike, numpy.float64], hoist: HoistParams | None = None) -> numpy.typing.NDArray[numpy.float64]:
    """
    Inertia matrix M(q) of the crane with a hoist.
    
    Parameters
    ----------
    params : CraneParams
        The crane (its l1 is not read: the rope length is q[6]).
    q : array_like, shape (7,)
        Coordinates [x, y, th1, th2, th3, th4, l1] [m, m, rad, rad, rad, rad, m], finite.
    hoist : HoistParams, optional
        The hoist; None (the default) means HoistParams().
    
    Returns
    -------
    numpy.ndarray, shape (7, 7)
        Symmetric positive definite for l1 > 0, |th2|, |th4| < pi/2.
    
    Raises
    ------
    ValueError
        If params is not a CraneParams, hoist not a HoistParams, or an array has the wrong shape or
        a non-finite entry; the message names the argument.
    """
def hoist_resistance(params: CraneParams, qd: typing.Annotated[numpy.typing.ArrayLike, numpy.float64], hoist: HoistParams | None = None) -> numpy.typing.NDArray[numpy.float64]:
    """
    Friction and air resistance U_f(qd): the fixed-length plant's, and the hoist's on row 7.
    
    Parameters
    ----------
    params : CraneParams
        The crane.
    qd : array_like, shape (7,)
        Rates [xd, yd, th1d, th2d, th3d, th4d, l1d] (l1d > 0 lowers), finite.
    hoist : HoistParams, optional
        The hoist; None (the default) means HoistParams().
    
    Returns
    -------
    numpy.ndarray, shape (7,)
        U_f; U_f[6] = f_rh tanh(l1d / eps_h) + d_h l1d [N].
    
    Raises
    ------
    ValueError
        If params is not a CraneParams, hoist not a HoistParams, or an array has the wrong shape or
        a non-finite entry; the message names the argument.
    """
def hoist_total_energy(params: CraneParams, q: typing.Annotated[numpy.typing.ArrayLike, numpy.float64], qd: typing.Annotated[numpy.typing.ArrayLike, numpy.float64], hoist: HoistParams | None = None) -> float:
    """
    Kinetic (with the drum's) plus potential energy E = T + V.
    
    Parameters
    ----------
    params : CraneParams
        The crane (its l1 is not read: the rope length is q[6]).
    q : array_like, shape (7,)
        Coordinates [x, y, th1, th2, th3, th4, l1] [m, m, rad, rad, rad, rad, m], finite.
    qd : array_like, shape (7,)
        Rates [xd, yd, th1d, th2d, th3d, th4d, l1d] (l1d > 0 lowers), finite.
    hoist : HoistParams, optional
        The hoist; None (the default) means HoistParams().
    
    Returns
    -------
    float
        E [J], potential energy measured from the trolley plane.
    
    Raises
    ------
    ValueError
        If params is not a CraneParams, hoist not a HoistParams, or an array has the wrong shape or
        a non-finite entry; the message names the argument.
    """
def limits() -> dict:
    """
    Return the caps every layer shares (the C++ core, the Python package, the TOML files).
    
    Returns
    -------
    dict
        max_samples : int
            Control samples of one run (kMaxSamples): duration / T must stay below it.
        max_moves : int
            Moves of one scenario (kMaxMoves).
        min_substeps : int
            The least SimulationConfig.substeps (its field table).
        max_substeps : int
            The most SimulationConfig.substeps (its field table).
        max_table_rows : int
            Rows of a table disturbance (kMaxTableRows).
        log_bytes_per_sample : int
            Bytes of one logged sample with every signal but the sensing ones (kLogBytesPerSample).
        sensing_log_bytes_per_sample : int
            Bytes a sensing chain adds to a logged sample (kSensingLogBytesPerSample).
        hoist_log_bytes_per_sample : int
            Bytes a hoist adds to a logged sample (kHoistLogBytesPerSample).
        max_log_bytes : int
            The memory budget of the logs held at once (kMaxLogBytes): one run in the simulator, the
            runs of one ``antisway run`` together.
        max_plant_steps : float
            RK4 steps of one run, (samples - 1) x substeps (kMaxPlantSteps).
        max_plant_step : float
            Largest plant step T / substeps, also of Plant.step [s] (kMaxPlantStep).
    """
def log_signals() -> list:
    """
    The signals a run logs, in log order (the C++ table of sim/log_signals.hpp).
    
    Returns
    -------
    list of dict
        One dict per signal: name (its attribute of RunLog and key of RunLog.arrays), width (values per row),
        dtype (numpy dtype string, '<f8' or '|u1'), group ('always'; 'sensing': logged only
        with a sensing chain; 'hoist': only by a run with a hoist), unit, columns (the to_pandas() column pattern: '{c}' the
        coordinate, '{i}' the 1-based index; empty: not a column) and doc.
    """
def mass_matrix(params: CraneParams, q: typing.Annotated[numpy.typing.ArrayLike, numpy.float64]) -> numpy.typing.NDArray[numpy.float64]:
    """
    Inertia matrix M(q) of eq. 2.
    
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
def minimum_potential_energy(params: CraneParams) -> float:
    """
    Potential energy with both pendulums hanging straight down.
    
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
def pendulum_axis_model(params: CraneParams) -> tuple[numpy.typing.NDArray[numpy.float64], numpy.typing.NDArray[numpy.float64]]:
    """
    Linearised swing of one axis at rest, driven by the trolley acceleration.
    
    zdot = A z + B a for z = [e_a, ed_a, th_hook, th_payload, thd_hook, thd_payload] and the
    trolley acceleration a: the design model of TDE-LQR. It uses the x-plane damping d_1, d_3 (at
    rest the two axes, x with th1, th3 and y with th2, th4, have the same model).
    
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
def pendulum_modes(l1: typing.SupportsFloat | typing.SupportsIndex, l2: typing.SupportsFloat | typing.SupportsIndex, m1: typing.SupportsFloat | typing.SupportsIndex, m2: typing.SupportsFloat | typing.SupportsIndex, g: typing.SupportsFloat | typing.SupportsIndex) -> tuple[float, float]:
    """
    The two swing frequencies of the double pendulum under an imposed trolley motion, slow first.
    
    The undamped double pendulum, hook m1 on l1 and payload m2 on l2 below it:
    w^2 = g ((m1 + m2)(l1 + l2) -+ sqrt((m1 + m2)^2 (l1 + l2)^2 - 4 m1 (m1 + m2) l1 l2)) / (2 m1 l1 l2),
    the slow one from the product of both (g^2 (m1 + m2) / (m1 l1 l2)) to avoid cancellation.
    
    Parameters
    ----------
    l1, l2 : float
        Hook rope and rigging lengths [m].
    m1, m2 : float
        Hook and payload masses [kg].
    g : float
        Gravity [m/s^2].
    
    Returns
    -------
    tuple of float
        (slow, fast) [rad/s]; NaN for an input that is not > 0 and finite.
    """
def potential_energy(params: CraneParams, q: typing.Annotated[numpy.typing.ArrayLike, numpy.float64]) -> float:
    """
    Potential energy V, zero at the trolley plane.
    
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
def predict_stop(reference: OnlineReference, t: typing.SupportsFloat | typing.SupportsIndex) -> StopPrediction:
    """
    Where a controlled stop at t would bring the reference to rest (the reference is unchanged).
    
    The reference is copied; no allocation.
    
    Parameters
    ----------
    reference : OnlineReference
        The reference generator.
    t : float
        Time [s].
    
    Returns
    -------
    StopPrediction
        rest, distance, and the span of positions passed (low, high), per axis [m]; NaN without finite
        acceleration and jerk limits or without a finite t.
    """
def residual_vibration(times: typing.Annotated[numpy.typing.ArrayLike, numpy.float64], amplitudes: typing.Annotated[numpy.typing.ArrayLike, numpy.float64], omega: typing.SupportsFloat | typing.SupportsIndex, zeta: typing.SupportsFloat | typing.SupportsIndex) -> float:
    """
    Residual vibration of a damped mode after an impulse sequence, relative to one unit impulse.
    
    exp(-zeta omega t_N) |sum_i A_i exp(zeta omega t_i) exp(j omega_d t_i)|, omega_d =
    omega sqrt(1 - zeta^2): 0 for a ZV or ZVD shaper at its design frequency.
    
    Parameters
    ----------
    times, amplitudes : array_like, shape (n,)
        Impulse times [s] (increasing, the last t_N) and amplitudes, 1 <= n <= 9.
    omega : float
        Natural frequency of the mode [rad/s].
    zeta : float
        Damping ratio of the mode, in [0, 1).
    
    Returns
    -------
    float
        The residual vibration (1 for a single unit impulse).
    
    Raises
    ------
    ValueError
        If the arrays have different or unsupported lengths, or omega, zeta are not numbers.
    """
def resistance(params: CraneParams, qd: typing.Annotated[numpy.typing.ArrayLike, numpy.float64]) -> numpy.typing.NDArray[numpy.float64]:
    """
    Friction and air resistance U_f(qd) of eq. 1-2.
    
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
def sensor_preset(name: str) -> SensorConfig:
    """
    Return a named set of sensors.
    
    Parameters
    ----------
    name : str
        'ideal', 'lab' or 'industrial' (docs/sensing.md gives each number's reason).
    
    Returns
    -------
    SensorConfig
    
    Raises
    ------
    ConfigError
        If the name is not a preset.
    """
def sensor_preset_names() -> list[str]:
    """
    Return the names of the sensor presets.
    
    Returns
    -------
    list of str
    """
def slow_swing_frequency(nominal: CraneParams) -> float:
    """
    Return the slow swing mode's natural frequency of the undamped pendulum [rad/s] (axis x).
    
    Parameters
    ----------
    nominal : CraneParams
    
    Returns
    -------
    float
    """
def solve_care(A: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[m, n]"], B: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[m, n]"], Q: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[m, n]"], R: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[m, n]"]) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, n]"]:
    """
    Stabilising solution X of A'X + XA - X B R^-1 B'X + Q = 0 (Hamiltonian eigenvectors).
    
    Needs Q >= 0, R > 0, (A, B) stabilisable and (A, Q) detectable. C++ throws
    std::invalid_argument where Python raises ValueError (also for a non-finite entry).
    
    Parameters
    ----------
    A : numpy.ndarray
        State matrix, shape (n, n).
    B : numpy.ndarray
        Input matrix, shape (n, m).
    Q : numpy.ndarray
        State weight, shape (n, n), symmetric positive semi-definite.
    R : numpy.ndarray
        Input weight, shape (m, m), symmetric positive definite.
    
    Returns
    -------
    numpy.ndarray
        X, shape (n, n).
    
    Raises
    ------
    ValueError
        If the shapes disagree or no stabilising solution exists.
    """
def solve_dare(A: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[m, n]"], B: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[m, n]"], Q: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[m, n]"], R: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[m, n]"]) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, n]"]:
    """
    Stabilising solution X of X = A'XA - A'XB (R + B'XB)^-1 B'XA + Q (doubling algorithm).
    
    The structure-preserving doubling algorithm converges quadratically and needs no inverse of A,
    so a singular A (an augmented delay state) is fine; it fails when it does not converge to a
    finite solution within 100 doublings. C++ throws std::invalid_argument where Python raises
    ValueError (also for a non-finite entry).
    
    Parameters
    ----------
    A : numpy.ndarray
        State matrix, shape (n, n).
    B : numpy.ndarray
        Input matrix, shape (n, m).
    Q : numpy.ndarray
        State weight, shape (n, n), symmetric positive semi-definite.
    R : numpy.ndarray
        Input weight, shape (m, m), symmetric positive definite.
    
    Returns
    -------
    numpy.ndarray
        X, shape (n, n).
    
    Raises
    ------
    ValueError
        If the shapes disagree or the doubling does not converge.
    """
def swing_modes(params: CraneParams) -> numpy.typing.NDArray[numpy.float64]:
    """
    The two swing modes of each axis of the linearised double pendulum at rest.
    
    The eigenvalues of the swing part of pendulum_axis_model (trolley acceleration as input), x
    with d_1, d_3 and y with d_2, d_4: what the input shapers are designed on. In C++ one axis per
    call (0 = x: th1, th3; 1 = y: th2, th4), slow mode first.
    
    Parameters
    ----------
    params : CraneParams
        The (nominal) crane.
    
    Returns
    -------
    numpy.ndarray, shape (2, 2, 2)
        [axis x/y][mode slow/fast][natural frequency omega rad/s, damping ratio zeta].
    
    Raises
    ------
    ValueError
        If params is not a CraneParams.
    ConfigError
        If the parameters give no two under-damped swing modes.
    """
def tde_lqr_axis_model(params: CraneParams, T: typing.SupportsFloat | typing.SupportsIndex, gamma: typing.SupportsFloat | typing.SupportsIndex) -> tuple[typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, n]"], typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, n]"]]:
    """
    The discrete 7-state design model of one TDE-LQR axis.
    
    x_{k+1} = Phi x_k + G v_k for x = [e_a, ed_a, th_hook, th_payload, thd_hook, thd_payload, w]:
    pendulum_axis_model sampled with a zero-order hold at T, augmented with the inner loop's lag
    a_k = (1 - gamma) a_{k-1} + gamma v_k. It uses the x-plane damping d_1, d_3. Configuration
    time: allocates.
    
    Parameters
    ----------
    params : CraneParams
        The (nominal) crane.
    T : float
        Sample period [s].
    gamma : float
        Lag gain of the TDE inner loop, M / m_axis.
    
    Returns
    -------
    tuple of numpy.ndarray
        (Phi, G), shapes (7, 7) and (7, 1).
    
    Raises
    ------
    ValueError
        If params is not a CraneParams or T is not positive.
    """
def tde_lqr_period_scale(T: typing.SupportsFloat | typing.SupportsIndex) -> float:
    """
    TDE-LQR's stiffening at period T: s(T) = max(1, T / 2 ms)^0.75.
    
    At T the TDE's nominal inertia is M_const (T / 2 ms) sqrt(s(T)) and the four swing weights of
    TdeLqrConfig.Q are multiplied by s(T); at 1-2 ms s is exactly 1 (docs/beyond.md, "Across
    control periods").
    
    Parameters
    ----------
    T : float
        Control period [s].
    
    Returns
    -------
    float
        s(T), at least 1.
    """
def total_energy(params: CraneParams, q: typing.Annotated[numpy.typing.ArrayLike, numpy.float64], qd: typing.Annotated[numpy.typing.ArrayLike, numpy.float64]) -> float:
    """
    Kinetic plus potential energy E = T + V.
    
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
def with_designed_noise(config: EstimatorConfig) -> EstimatorConfig:
    """
    Return the estimator configuration with the process noise densities designed for its nominal
    crane (the rest kept).
    
    Parameters
    ----------
    config : EstimatorConfig
    
    Returns
    -------
    EstimatorConfig
    """
def with_scaled_losses(params: CraneParams, friction_fraction_x: typing.SupportsFloat | typing.SupportsIndex, friction_fraction_y: typing.SupportsFloat | typing.SupportsIndex) -> CraneParams:
    """
    Return a crane with the losses of an industrial one, from its masses and lengths.
    
    Coulomb friction a fraction of each axis' moving weight (eps kept), the quadratic friction at
    Table 1's value per kg of moving mass, the air damping of each stage at Table 1's ratio
    d / (I sqrt(g / l)) (I the stage's inertia, l its length): the lab's damping ratios
    (docs/cranes.md).
    
    Parameters
    ----------
    params : CraneParams
    friction_fraction_x, friction_fraction_y : float
        Coulomb friction over the moving weight per axis (0.01: steel wheels on rails).
    
    Returns
    -------
    CraneParams
    
    Raises
    ------
    ConfigError
        If the resulting crane is invalid (a fraction that is negative or not finite, say).
    """
def zero_dynamics_matrix(params: CraneParams, l1n: typing.SupportsFloat | typing.SupportsIndex | None = None, l2n: typing.SupportsFloat | typing.SupportsIndex | None = None) -> numpy.typing.NDArray[numpy.float64]:
    """
    Matrix B of eq. 16-20: swing dynamics on the sliding surface, linearised at rest.
    
    On s = 0 with e = 0, qdd_a = K_u qdd_u and the swing obeys
    (M_ua K_u + M_uu) qdd_u + (C_ua K_u + C_uu + d) qd_u + K_G q_u = 0, linearised at rest
    (C_ua = C_uu = 0 there). K_u uses the controller's nominal lengths (l1n, l2n); the rest is
    the plant's.
    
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
def zero_order_hold(A: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[m, n]"], B: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[m, n]"], T: typing.SupportsFloat | typing.SupportsIndex) -> tuple[typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, n]"], typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, n]"]]:
    """
    Zero-order-hold discretisation of xdot = A x + B u.
    
    u is held over T; from the exponential of [[A, B], [0, 0]] T (Pade with scaling and squaring).
    
    Parameters
    ----------
    A : numpy.ndarray
        State matrix, shape (n, n).
    B : numpy.ndarray
        Input matrix, shape (n, m).
    T : float
        Sample period [s], > 0.
    
    Returns
    -------
    tuple of numpy.ndarray
        (Ad, Bd) with x_{k+1} = Ad x_k + Bd u_k.
    
    Raises
    ------
    ValueError
        If the shapes disagree or T is not positive.
    """
__version__: str = '0.2.0'
