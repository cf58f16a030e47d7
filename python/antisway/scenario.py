"""A simulation scenario: :class:`Scenario` and the conditions of Table 1.

A :class:`Scenario` holds everything one closed-loop run needs apart from the controller: the
true plant, the nominal parameters the controllers are built with, the initial state, the
reference, the disturbance, the duration, the control period ``T``, the plant (RK4) step, the
seed of any random element, and the controllers' gains. It is validated on construction and
serialises to the structure of a scenario file (:meth:`Scenario.to_dict`,
:meth:`Scenario.to_toml`).

The paper's two scenarios are built in :mod:`antisway.presets`; scenario files are read by
:mod:`antisway.scenario_file`.
"""

from __future__ import annotations

import math
from typing import Any, Dict, Mapping, Tuple, Union

import numpy as np

from antisway._core import (ConfigError, CraneParams, Disturbance, Move, OnlineReference, QuinticReference,
                            ReferenceConfig, ShapedPdConfig, SimulationConfig, SlidingModeConfig, TdeLqr, TdeLqrConfig)
# the caps, the gains' tables and the records' tables are this module's public names too
from antisway._scenario_checks import (HALF_PI, MAX_DESCRIPTION_LENGTH, MAX_FILE_BYTES, MAX_MOVES,  # noqa: F401
                                       MAX_NAME_LENGTH, MAX_SAMPLES, MAX_SUBSTEPS, MAX_TABLE_ROWS, NAME_RE, UINT64_MAX,
                                       _at, _checked_description, _checked_name, _checked_seed, _checked_timing,
                                       _controller_error, _error, _tname, reason_of)
from antisway._scenario_dicts import move_dict, plain, sensing_tables
from antisway._scenario_gains import (_OWN_CONFIG, CONFIG_FACTORIES, DEFAULT_GAINS, GAIN_SETS,  # noqa: F401
                                      SHAPED_PD_GAINS, TABLE1_GAINS, TDE_LQR_GAINS, _given, _schedule_on_rope,
                                      merged, moved_gain_key)
from antisway.design import designed_gains
from antisway.io import dumps_toml

__all__ = [
    "DEFAULT_GAINS",
    "DEFAULT_NOISE_SEED",
    "DEFAULT_NOISE_STDDEV",
    "GAIN_SETS",
    "MAX_SAMPLES",
    "MAX_SUBSTEPS",
    "Scenario",
    "TABLE1_GAINS",
    "TABLE1_INITIAL_Q",
    "SHAPED_PD_GAINS",
    "TDE_LQR_GAINS",
    "sensing_tables",
    "move_dict",
    "plain",
]

#: Initial coordinates of Table 1: trolley at the origin, all four angles 3 deg = 0.052 rad.
TABLE1_INITIAL_Q: Tuple[float, ...] = (0.0, 0.0, 0.052, 0.052, 0.052, 0.052)
#: Start, goal [m] and travel times T_x, T_y [s] of eq. 23-24 / Table 1.
TABLE1_START: Tuple[float, float] = (0.0, 0.0)
TABLE1_GOAL: Tuple[float, float] = (3.0, 3.0)
TABLE1_TRAVEL_TIMES: Tuple[float, float] = (30.0, 20.0)
TABLE1_DURATION = 50.0
TABLE1_T = 0.002
#: Plant steps per control period by default (plant step = T / 4): the default of SimulationConfig.
DEFAULT_SUBSTEPS = int(SimulationConfig().substeps)

#: Scenario 2 white-noise standard deviations (the Scenario 1 amplitudes; the paper gives none).
DEFAULT_NOISE_STDDEV: Tuple[float, ...] = (8.0, 8.0, 0.4, 0.4, 0.4, 0.4)
#: Default seed of the Scenario 2 noise.
DEFAULT_NOISE_SEED = 2026
#: Scenario 2: the true payload mass [kg] and hook cable length [m].
SCENARIO2_M2 = 6.0
SCENARIO2_L1 = 1.2

#: SensorConfig.seed is a 32-bit integer field: the scenario's seed modulo 2**32.
SENSOR_SEED_MODULUS = 2**32

#: The scenario's own keys of a file (or of to_dict()), beside the simulation tree.
OWN_FILE_KEYS: Tuple[str, ...] = ("name", "description", "seed", "T", "nominal", "gains")
#: Keys of the tree that the scenario sets from its own (not read from a file).
DERIVED_KEYS: Dict[str, str] = {"sensors.seed": "the scenario's seed", "disturbance.seed": "the scenario's seed",
                                "estimator.nominal": "the scenario's [nominal]"}

#: The keywords of :class:`Scenario` that are fields of its ``simulation`` tree (the C++ names).
SIMULATION_KEYS: Tuple[str, ...] = tuple(SimulationConfig.field_names())
#: The scenario's own keywords, beside the simulation tree.
SCENARIO_KEYS: Tuple[str, ...] = ("name", "description", "seed", "T", "nominal", "gains", "simulation")
#: Keywords of :class:`Scenario` that set one member of ``simulation.reference`` (a
#: ReferenceConfig): ``moves=[...]`` is ``reference={"moves": [...]}`` with the other members kept.
REFERENCE_KEYWORDS: Dict[str, str] = {"reference_start": "start", "moves": "moves", "reference_limits": "limits"}
#: Old keywords and the one that replaced each (the C++ member's name).
RENAMED: Dict[str, str] = {"q0": "initial (a State: initial={'q': [...], 'qd': [...]})",
                           "qd0": "initial (a State: initial={'q': [...], 'qd': [...]})",
                           "start": "reference_start (reference={'start': [...]}, SimulationConfig::reference.start)"}


def _refuse_renamed(keywords: Mapping[str, Any]) -> None:
    for old in keywords:
        if old in RENAMED:
            raise ValueError(f"Scenario.{old} was renamed: use {RENAMED[old]}, the name of SimulationConfig's member")


def _tree_keywords(simulation: Union[SimulationConfig, None], fields: Dict[str, Any]) -> Dict[str, Any]:
    """The keys of the simulation tree a scenario is built from: ``simulation``'s, changed by the
    keywords (those of :data:`REFERENCE_KEYWORDS` change one member of ``reference``)."""
    data = {} if simulation is None else simulation.to_dict()
    members = {REFERENCE_KEYWORDS[k]: fields.pop(k) for k in list(fields) if k in REFERENCE_KEYWORDS}
    data.update(fields)
    if members:
        ref = data.get("reference", SimulationConfig().reference)
        data["reference"] = {**(ref.to_dict() if isinstance(ref, ReferenceConfig) else dict(ref)), **members}
    return data


def _with_seed(d: Disturbance, seed: int) -> Disturbance:
    if d.kind == "white_noise" and d.seed != seed:
        return Disturbance.white_noise(d.stddev, seed)
    return d


def _seeded(sim: SimulationConfig, seed: int, nominal: CraneParams) -> SimulationConfig:
    """The tree with what the scenario states once: the seed of the noise and of the sensors, and
    the estimator's model (the nominal plant)."""
    return sim.replace(disturbance=_with_seed(sim.disturbance, seed), sensors=sim.sensors.replace(
        seed=seed % SENSOR_SEED_MODULUS), estimator=sim.estimator.replace(nominal=nominal))


class Scenario:
    """One closed-loop experiment, without the controller: a name, a description, a seed, the
    control period ``T``, the controllers' nominal plant and gains, and ``simulation``, the C++
    :class:`SimulationConfig` tree (plant, initial state, reference, disturbance, sensing chain).

    Immutable; derive variants with :meth:`replace`. Equality compares :meth:`to_dict`. Every
    value is checked where the C++ tables state its range: by the tree (``SimulationConfig``), by
    ``simulation.check_timing(T)`` and by each controller's configuration.

    Parameters
    ----------
    name : str
        Short name (used for output files and ``metrics.json``).
    nominal : CraneParams, optional
        The parameters the controllers and the estimator are built with (default: the plant).
    simulation : SimulationConfig, optional
        The tree; any of its fields may also be given as a keyword (``plant``, ``initial``,
        ``duration``, ``substeps``, ``divergence_angle``, ``reference``, ``disturbance``,
        ``sensors``, ``estimator``, ``actuator``), which changes it; ``reference_start``,
        ``moves`` and ``reference_limits`` change one member of ``reference`` (its ``start``,
        ``moves``, ``limits``). A white-noise disturbance and the sensors are re-seeded with ``seed``; the
        estimator's model is ``nominal``.
    T : float
        Control (and TDE) period [s]: the one time base, stated here once.
    seed : int
        Seed of every random element (the white noise, the sensors), 0 <= seed < 2**64.
    gains : dict, optional
        ``{"asmc_tde": {...}, "smc_sac": {...}, "tde_lqr": {...}, "shaped_pd": {...}}``:
        configuration fields per controller family, nested as the configuration nests them
        (``{"Q": [...], "faults": {"max_hold_samples": 3}}``). The fields not given are designed
        from ``nominal``, ``T`` and ``actuator`` (:func:`antisway.design.designed_gains`); after
        construction this attribute holds both, :attr:`given_gains` what was given.
    description : str
        Free text for reports.

    Raises
    ------
    ValueError
        A value out of range; the message names the field (``antisway.ConfigError`` with
        ``owner``, ``field``, ``value`` and ``rule`` when a C++ check refused it).
    """

    name: str
    description: str
    seed: int
    T: float
    nominal: CraneParams
    simulation: SimulationConfig
    gains: Dict[str, Dict[str, Any]]

    def __init__(self, name: str, nominal: Union[CraneParams, None] = None, *,
                 simulation: Union[SimulationConfig, None] = None, T: float = TABLE1_T, seed: int = 0,
                 description: str = "", gains: Union[Mapping[str, Any], None] = None, **fields: Any) -> None:
        _refuse_renamed(fields)
        for k in fields:
            if k not in SIMULATION_KEYS and k not in REFERENCE_KEYWORDS:
                raise TypeError(f"Scenario() got an unknown keyword {k!r} (known: "
                                f"{', '.join(SCENARIO_KEYS + SIMULATION_KEYS + tuple(REFERENCE_KEYWORDS))})")
        if simulation is not None and not isinstance(simulation, SimulationConfig):
            raise ValueError(f"Scenario.simulation must be a SimulationConfig, got {type(simulation).__name__}")
        # the tree's reader: an error names the full path (initial.qd[5])
        sim = SimulationConfig.from_dict(_tree_keywords(simulation, dict(fields)))
        nominal = sim.plant if nominal is None else nominal
        if not isinstance(nominal, CraneParams):
            raise ValueError(f"Scenario.nominal must be a CraneParams, got {type(nominal).__name__}")
        own = {"name": _checked_name(name), "description": _checked_description(description),
               "seed": _checked_seed(seed), "nominal": nominal}
        sim = _seeded(sim, own["seed"], nominal)
        own.update(T=_checked_timing(sim, T), simulation=sim, _given_gains=_given({} if gains is None else gains))
        self.__dict__.update(own)
        try:  # the gains not given are designed from the nominal crane, the period and the drive
            designed = designed_gains(nominal, own["T"], sim.actuator)
        except ConfigError as exc:
            raise _controller_error("", exc) from None
        self.__dict__["gains"] = {fam: merged(g, own["_given_gains"].get(fam, {})) for fam, g in designed.items()}
        self._check_controllers()

    def __setattr__(self, key: str, value: Any) -> None:
        raise AttributeError(f"Scenario is immutable: use replace({key}=...)")

    def _check_controllers(self) -> None:
        """Every family's configuration, built now (the C++ reader names the key), the LQR design of
        TDE-LQR (weights such as R = 1e-300 pass every range and have no gain), and the fault
        bounds against the scenario's own positions."""
        for fam in GAIN_SETS:
            try:
                self.controller_config(fam)
                if fam == "tde_lqr":
                    TdeLqr(self.controller_config(fam))
            except ConfigError as exc:
                raise _controller_error(fam, exc) from None
        self._check_fault_bounds()

    def _check_fault_bounds(self) -> None:
        """Refuse gains whose fault policy would refuse the scenario's own state: a goal, the
        start or the initial state beyond what ``max_abs_position`` (``_angle``, ``_velocity``,
        ``_rate``) calls plausible would latch a fault in every run."""
        q, qd = self.initial.q, self.initial.qd
        where = [("reference.start", float(np.max(np.abs(self.reference_start))), "max_abs_position", "m")]
        where += [(f"reference.moves[{i}].goal", float(np.max(np.abs(m.goal))), "max_abs_position", "m")
                  for i, m in enumerate(self.moves)]
        where += [(f"initial.q[{i}]", abs(float(q[i])), "max_abs_position" if i < 2 else "max_abs_angle",
                   "m" if i < 2 else "rad") for i in range(6)]
        where += [(f"initial.qd[{i}]", abs(float(qd[i])), "max_abs_velocity" if i < 2 else "max_abs_rate",
                   "m/s" if i < 2 else "rad/s") for i in range(6)]
        for fam in GAIN_SETS:
            faults = self.controller_config(fam).faults
            for key, value, bound, unit in where:
                lim = float(getattr(faults, bound))
                if value > lim:
                    raise ValueError(f"gains.{fam}.faults.{bound} = {lim:g} {unit} is below {key} (magnitude "
                                     f"{value:g} {unit}): the {fam} controller would refuse every sample beyond it "
                                     f"and latch a fault; raise {bound} or change {key}")

    # -- views of the simulation tree (read-only) --------------------------------------------
    plant = property(lambda self: self.simulation.plant, doc="The true plant simulated (``simulation.plant``).")
    initial = property(lambda self: self.simulation.initial,
                       doc="The initial state ``q = [x, y, th1 .. th4]``, ``qd`` (``simulation.initial``).")
    duration = property(lambda self: float(self.simulation.duration), doc="Simulated time [s].")
    substeps = property(lambda self: int(self.simulation.substeps), doc="RK4 steps of the plant per control period.")
    divergence_angle = property(lambda self: float(self.simulation.divergence_angle),
                                doc="A run stops as diverged when an angle exceeds this [rad].")
    reference_start = property(lambda self: self.simulation.reference.start,
                               doc="Where the reference holds until the first move [m] (``simulation.reference.start``).")
    moves = property(lambda self: tuple(self.simulation.reference.moves),
                     doc="The goals of the reference generator, in order (``simulation.reference.moves``).")
    reference_limits = property(lambda self: self.simulation.reference.limits,
                                doc="Limits of derived move durations (``simulation.reference.limits``).")
    disturbance = property(lambda self: self.simulation.disturbance, doc="``D(t)`` of eq. 2, seeded with ``seed``.")
    sensors = property(lambda self: self.simulation.sensors, doc="What the sensors read (seeded with ``seed``).")
    estimator = property(lambda self: self.simulation.estimator, doc="What turns readings into ``q, qd``.")
    actuator = property(lambda self: self.simulation.actuator, doc="What the drives make of the command.")

    @property
    def given_gains(self) -> Dict[str, Dict[str, Any]]:
        """The gains this scenario was given; :attr:`gains` adds the designed ones to them."""
        return {fam: dict(g) for fam, g in self._given_gains.items()}  # type: ignore[attr-defined]

    @property
    def controllers(self) -> Dict[str, Union[SlidingModeConfig, TdeLqrConfig, ShapedPdConfig]]:
        """Every controller family's configuration for this scenario (:meth:`controller_config`)."""
        return {fam: self.controller_config(fam) for fam in GAIN_SETS}

    @property
    def plant_step(self) -> float:
        """RK4 step of the plant, ``T / substeps`` [s] (derived: the scenario states ``substeps``)."""
        return self.T / self.substeps

    @property
    def samples(self) -> int:
        """Number of control samples of a complete run, ``round(duration / T) + 1``."""
        return int(self.simulation.num_samples(self.T))

    @property
    def reference(self) -> QuinticReference:
        """The single move from rest at ``t = 0`` as the closed form of eq. 23-24 (the tree's
        record of the reference generator is ``simulation.reference``).

        Raises
        ------
        ValueError
            When the scenario is not the one-move shorthand (several moves, a move later than
            0 or a derived duration).
        """
        moves = self.moves
        if len(moves) != 1 or moves[0].at != 0.0 or np.any(np.isnan(moves[0].duration)):
            raise ValueError(f"Scenario {self.name!r} has {len(moves)} moves: it is not one quintic from rest at "
                             "t = 0 (use .moves)")
        return QuinticReference(self.reference_start, moves[0].goal, moves[0].duration)

    @property
    def goal(self) -> np.ndarray:
        """Where the reference ends: the goal of the last move (``reference_start`` without moves) [m]."""
        return np.array(self.moves[-1].goal if self.moves else self.reference_start)

    @property
    def arrival_time(self) -> float:
        """When the reference arrives at its final goal on both axes [s], as the simulator's
        reference generator plans it (each move given at the first control sample at or after
        its time)."""
        ref = OnlineReference(self.reference_limits)
        ref.reset(self.reference_start, 0.0)
        end = 0.0
        for m in self.moves:
            t = math.ceil(m.at / self.T - 1e-9) * self.T
            ref.sample(t)
            ref.set_goal(m.goal, t, m.duration)  # NaN derives it
            end = max([t] + [e for e in (ref.move_end(0), ref.move_end(1)) if math.isfinite(e)])
        return float(end)

    def simulation_config(self) -> SimulationConfig:
        """The C++ simulator's configuration of this scenario (:attr:`simulation`).

        Returns
        -------
        SimulationConfig
            Everything but the controller.
        """
        return self.simulation

    def rope_range(self) -> Tuple[float, float]:
        """The hook rope lengths the controllers are designed over [m].

        The rope goes where the run's rope reference takes it: from the plant's ``l1`` through
        each move's ``rope_length``. An operator's hoist jog, or an envelope in use (it lifts the
        load over its zones), can take it anywhere between the hoist's limits.

        Returns
        -------
        tuple of float
            When the run hoists (a move carries a ``rope_length`` or ``hoist.enabled``): the
            span of ``l1`` and the moves' rope lengths, or the hoist's ``(min_rope_length,
            max_rope_length)`` with a hoist jog or an envelope; TDE-LQR and the shapers are
            designed over it and scheduled on the measured length (a length beyond it takes
            the nearest end's design). ``(0, 0)``, no range (the designs at the nominal length,
            as without a hoist), when the run does not hoist or its rope never moves.
        """
        sim = self.simulation
        goals = [float(m.rope_length) for m in sim.reference.moves if not math.isnan(m.rope_length)]
        if not (sim.hoist.enabled or goals):
            return (0.0, 0.0)
        jogs = any(not math.isnan(c.hoist_velocity) for c in sim.operator.commands)
        if jogs or sim.envelope != type(sim.envelope)():
            params = sim.hoist.params
            return (float(params.min_rope_length), float(params.max_rope_length))
        lengths = [float(sim.plant.l1)] + goals
        return (min(lengths), max(lengths)) if max(lengths) > min(lengths) else (0.0, 0.0)

    def controller_config(self, family: str) -> Union[SlidingModeConfig, TdeLqrConfig, ShapedPdConfig]:
        """The configuration of a controller family for this scenario.

        Parameters
        ----------
        family : {'asmc_tde', 'smc_sac', 'tde_lqr', 'shaped_pd'}
            Controller family (both SMC-SAC readings use ``'smc_sac'``, the shaped PID loops
            ``'shaped_pd'``, ASMC-TDE with a shaped reference ``'asmc_tde'``).

        Returns
        -------
        SlidingModeConfig, TdeLqrConfig or ShapedPdConfig
            The family's defaults, this scenario's gains, ``T`` and nominal plant; TDE-LQR and
            the shaper of the shaped loops with :meth:`rope_range` where the gains give none.
        """
        if family not in CONFIG_FACTORIES:
            raise ValueError(f"unknown controller family {family!r} (known: {', '.join(GAIN_SETS)})")
        data = merged(CONFIG_FACTORIES[family]().to_dict(deep=True), self.gains.get(family, {}))
        data.update(T=self.T, nominal=self.nominal)
        _schedule_on_rope(family, data, self.rope_range())
        return _OWN_CONFIG[family].from_dict(data)

    def replace(self, **changes: Any) -> "Scenario":
        """A copy with the given fields changed (validated like the constructor).

        Parameters
        ----------
        **changes
            Any keyword of :class:`Scenario` (its own fields or a field of the simulation tree).
            ``reference=QuinticReference(...)`` is the one-move shorthand: it sets
            ``reference.start`` and a single move at ``t = 0`` (a ReferenceConfig or a dict
            of its keys is the tree's ``reference``).

        Returns
        -------
        Scenario
            The new scenario (the gains not given designed again).
        """
        if isinstance(changes.get("reference"), QuinticReference):
            ref = changes.pop("reference")
            changes.update(reference_start=ref.start, moves=[Move(at=0.0, goal=ref.goal, duration=ref.duration)])
        _refuse_renamed(changes)
        own: Dict[str, Any] = {"name": self.name, "description": self.description, "seed": self.seed, "T": self.T,
                               "nominal": self.nominal, "gains": self.given_gains, "simulation": self.simulation}
        own.update({k: changes.pop(k) for k in SCENARIO_KEYS if k in changes})
        return Scenario(**own, **changes)

    # -- comparison and serialisation -------------------------------------------------------
    def to_dict(self) -> Dict[str, Any]:
        """All fields as plain Python values: the keys of a scenario file.

        Returns
        -------
        dict
            The scenario's own keys (name, description, seed, T, nominal, gains) and the
            simulation tree's (``simulation.to_dict(deep=True)``) but those the scenario sets
            (the seeds, the estimator's model); every value explicit. :meth:`from_dict` reads it
            back equal, also through TOML.
        """
        sim = self.simulation.to_dict(deep=True)
        del sim["sensors"]["seed"], sim["estimator"]["nominal"]
        sim["disturbance"].pop("seed", None)  # white noise: the scenario's seed
        sim["reference"]["moves"] = [move_dict(m) for m in self.moves]
        own = {"name": self.name, "description": self.description, "seed": self.seed, "T": self.T}
        return {**own, **sim, "nominal": self.nominal.to_dict(deep=True),
                "gains": {fam: plain(g) for fam, g in self.gains.items()}}

    @classmethod
    def from_dict(cls, data: Mapping[str, Any]) -> "Scenario":
        """A scenario from plain data (what :meth:`to_dict` or ``tomllib`` gives).

        Parameters
        ----------
        data : mapping
            The keys of :meth:`to_dict`, all optional (the defaults are those of
            :class:`SimulationConfig`, no gains given, name ``"scenario"``).

        Returns
        -------
        Scenario

        Raises
        ------
        ConfigError
            Its ``field`` the full path of the bad key (``reference.moves[1].duration[0]``, ``plant.m22``,
            ``gains.tde_lqr.R``), the message the reason.
        """
        if not isinstance(data, Mapping):
            raise _error("-", f"must be a table of a scenario's keys, got {_tname(data)}")
        nominal = data.get("nominal")
        if nominal is not None and not isinstance(nominal, Mapping):
            raise _error("nominal", f"must be a table of CraneParams fields, got {_tname(nominal)}")
        try:
            nominal = None if nominal is None else CraneParams.from_dict(nominal)
        except ConfigError as exc:
            raise _at("nominal", exc) from None
        sim = SimulationConfig.from_dict({k: v for k, v in data.items() if k not in OWN_FILE_KEYS})
        for key, owner in DERIVED_KEYS.items():  # keys of the tree the scenario sets itself
            table, name = key.split(".")
            if isinstance(data.get(table), Mapping) and name in data[table]:
                raise _error(key, f"unknown key in a scenario: it is {owner}")
        own = {k: data[k] for k in ("description", "seed", "T", "gains") if k in data}
        return cls(data.get("name", "scenario"), nominal, simulation=sim, **own)

    def __eq__(self, other: object) -> bool:
        if not isinstance(other, Scenario):
            return NotImplemented
        return self.to_dict() == other.to_dict()

    __hash__ = None  # type: ignore[assignment]

    def __repr__(self) -> str:
        return (f"Scenario(name={self.name!r}, duration={self.duration:g}, T={self.T:g}, "
                f"substeps={self.substeps}, moves={len(self.moves)}, seed={self.seed}, "
                f"disturbance={self.disturbance.kind!r}, plant_differs_from_nominal={self.plant != self.nominal})")

    def to_toml(self) -> str:
        """The scenario as a TOML document that :func:`load_scenario` reads back equal.

        Returns
        -------
        str
            TOML text with every value explicit.
        """
        return dumps_toml(self.to_dict(), comments=(
            "antisway scenario file, read by antisway.load_scenario: the keys in help(antisway.scenario_file), "
            "every field's range in docs/configuration.md",))
