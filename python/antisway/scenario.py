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
import re
from typing import Any, Dict, Mapping, Tuple, Union

import numpy as np

from antisway import _core
from antisway._core import (
    ActuatorConfig,
    ConfigError,
    EstimatorConfig,
    SensorConfig,
    CraneParams,
    Disturbance,
    Move,
    OnlineReference,
    QuinticReference,
    ReferenceConfig,
    ReferenceLimits,
    ShapedPdConfig,
    SimulationConfig,
    SlidingModeConfig,
    TdeLqr,
    TdeLqrConfig,
)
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
    "disturbance_dict",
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

#: Controller families that take gains from a scenario (both SMC-SAC readings share "smc_sac").
#: The input-shaping baselines' PID loop reads "shaped_pd"; ASMC-TDE fed the shaped reference
#: reads "asmc_tde" (the shaper itself is designed from the nominal plant, its kind set by the
#: controller name).
GAIN_SETS: Tuple[str, ...] = ("asmc_tde", "smc_sac", "tde_lqr", "shaped_pd")
CONFIG_FACTORIES = {"asmc_tde": SlidingModeConfig.asmc_tde_defaults, "smc_sac": SlidingModeConfig.smc_sac_defaults,
                    "tde_lqr": TdeLqrConfig, "shaped_pd": ShapedPdConfig}
_OWN_CONFIG = {"asmc_tde": SlidingModeConfig, "smc_sac": SlidingModeConfig, "tde_lqr": TdeLqrConfig,
               "shaped_pd": ShapedPdConfig}
#: Where a family's rope range sits in its configuration: the designs scheduled on the measured
#: rope length (the sliding-mode laws read the measured length directly and have none).
_ROPE_RANGE_PATH = {"tde_lqr": ("rope_range",), "shaped_pd": ("shaper", "rope_range")}


def _schedule_on_rope(family: str, data: Dict[str, Any], rope_range: Tuple[float, float]) -> None:
    """Give a family's configuration dictionary the rope range where its gains leave none ([0, 0])."""
    path = _ROPE_RANGE_PATH.get(family)
    if path is None or rope_range == (0.0, 0.0):
        return
    table = data
    for key in path[:-1]:
        table = table[key]
    if list(table[path[-1]]) == [0.0, 0.0]:
        table[path[-1]] = list(rope_range)


def _child_classes(family: str) -> Dict[str, Any]:
    """The nested configurations a ``[gains.FAMILY]`` table may hold (its limit and faults; the
    nominal plant is the scenario's), by name, from the C++ configuration tree."""
    own = _OWN_CONFIG[family]
    return {m["name"]: getattr(_core, m["type"]) for m in own.members() if m["name"] != "nominal"}


def moved_gain_key(family: str, key: str) -> Union[str, None]:
    """Where a key of a flat ``[gains.FAMILY]`` table now lives (``"faults.max_hold_samples"``),
    or None when it is not a field of one of the family's nested configurations.

    Parameters
    ----------
    family : str
        A controller family of :data:`GAIN_SETS`.
    key : str
        The key.

    Returns
    -------
    str or None
    """
    for name, cls in _child_classes(family).items():
        if any(f["name"] == key for f in cls.fields()):
            return f"{name}.{key}"
    return None


def merged(base: Mapping[str, Any], over: Mapping[str, Any]) -> Dict[str, Any]:
    """``base`` with the keys of ``over``; a nested table merges into the nested table of base.

    Parameters
    ----------
    base, over : mapping
        Plain data.

    Returns
    -------
    dict
    """
    out = dict(base)
    for k, v in over.items():
        out[k] = merged(out[k], v) if isinstance(v, Mapping) and isinstance(out.get(k), Mapping) else v
    return out


def _defaults_of(family: str, keys: Tuple[str, ...]) -> Dict[str, Any]:
    d = CONFIG_FACTORIES[family]().to_dict()
    return {k: plain(d[k]) for k in keys}


#: Gains of Table 1 (ASMC-TDE) and of the SMC-SAC baseline (section 4, after eq. 25), as the
#: C++ defaults hold them. The baseline's Gamma and M_const are not given separately; they are
#: Table 1's.
TABLE1_GAINS: Dict[str, Dict[str, Any]] = {}
#: Defaults of this project's swing-damping controller (docs/controllers.md, "TDE-LQR"): LQR
#: weights on [e_a, ed_a, th_hook, th_payload, thd_hook, thd_payload] and on the acceleration.
TDE_LQR_GAINS: Dict[str, Any] = {}
#: Defaults of the input-shaping baselines' PID trolley loop (docs/input_shaping.md).
SHAPED_PD_GAINS: Dict[str, Any] = {}
#: Default gains of every controller family: Table 1 for the paper's, TDE_LQR_GAINS for ours.
DEFAULT_GAINS: Dict[str, Dict[str, Any]] = {}
#: Scenario 2 white-noise standard deviations (the Scenario 1 amplitudes; the paper gives none).
DEFAULT_NOISE_STDDEV: Tuple[float, ...] = (8.0, 8.0, 0.4, 0.4, 0.4, 0.4)
#: Default seed of the Scenario 2 noise.
DEFAULT_NOISE_SEED = 2026
#: Scenario 2: the true payload mass [kg] and hook cable length [m].
SCENARIO2_M2 = 6.0
SCENARIO2_L1 = 1.2

UINT64_MAX = 2**64 - 1
_LIMITS = _core.limits()
#: Largest number of control samples of one run (the C++ cap, kMaxSamples).
MAX_SAMPLES = int(_LIMITS["max_samples"])
#: Largest number of moves of one scenario (the C++ cap, kMaxMoves).
MAX_MOVES = int(_LIMITS["max_moves"])
#: Largest number of plant steps per control period (the SimulationConfig table's range).
MAX_SUBSTEPS = int(next(f for f in SimulationConfig.fields() if f["name"] == "substeps")["hi"])
#: Longest scenario name (it names output files).
MAX_NAME_LENGTH = 100
#: Longest scenario description (it is copied into every output) [characters].
MAX_DESCRIPTION_LENGTH = 10_000
#: Largest scenario or campaign file [bytes]: TOML parsing costs about 60 bytes of memory per byte.
MAX_FILE_BYTES = 2 * 1024 * 1024
#: Rows of a table disturbance (the C++ cap, kMaxTableRows).
MAX_TABLE_ROWS = int(_LIMITS["max_table_rows"])
NAME_RE = re.compile(r"[A-Za-z0-9][A-Za-z0-9_.-]*\Z")
HALF_PI = math.pi / 2


def plain(v: Any) -> Any:
    """A value as plain Python data (numpy arrays and scalars become lists, floats and ints).

    Parameters
    ----------
    v : object
        A number, a numpy array or scalar, or a (nested) list or tuple of them.

    Returns
    -------
    object
        ``float``/``int`` scalars and lists; anything else unchanged.
    """
    if isinstance(v, np.ndarray):
        return [float(x) for x in v.tolist()]
    if isinstance(v, (list, tuple)):
        return [plain(x) for x in v]
    if isinstance(v, Mapping):
        return {k: plain(x) for k, x in v.items()}
    if isinstance(v, np.floating):
        return float(v)
    if isinstance(v, np.integer):
        return int(v)
    return v


TABLE1_GAINS.update({fam: _defaults_of(fam, ("Gamma", "M_const", "Lambda", "K")) for fam in ("asmc_tde", "smc_sac")})
TDE_LQR_GAINS.update(_defaults_of("tde_lqr", ("Q", "R", "M_const")))
SHAPED_PD_GAINS.update(_defaults_of("shaped_pd", ("Kp", "Kd", "Ki")))
DEFAULT_GAINS.update({**TABLE1_GAINS, "tde_lqr": TDE_LQR_GAINS, "shaped_pd": SHAPED_PD_GAINS})


#: SensorConfig.seed is a 32-bit integer field: the scenario's seed modulo 2**32.
SENSOR_SEED_MODULUS = 2**32


def sensing_tables(sensors: SensorConfig, estimator: EstimatorConfig, actuator: ActuatorConfig) -> Dict[str, Any]:
    """The ``[sensors]``, ``[estimator]`` and ``[actuator]`` tables of a scenario file.

    Each table is written only when it differs from the ideal default, every field explicit
    (the sensors' seed and the estimator's model come from the scenario's seed and nominal).

    Parameters
    ----------
    sensors : SensorConfig
    estimator : EstimatorConfig
    actuator : ActuatorConfig

    Returns
    -------
    dict
        Zero to three tables by name.
    """
    out: Dict[str, Any] = {}
    for key, cfg, default, skip in (("sensors", sensors, SensorConfig(), ("seed",)),
                                    ("estimator", estimator, EstimatorConfig(), ("nominal",)),
                                    ("actuator", actuator, ActuatorConfig(), ())):
        mine = {k: plain(v) for k, v in cfg.to_dict().items() if k not in skip}
        if mine != {k: plain(v) for k, v in default.to_dict().items() if k not in skip}:
            out[key] = mine
    return out


def _with_seed(d: Disturbance, seed: int) -> Disturbance:
    if d.kind == "white_noise" and d.seed != seed:
        return Disturbance.white_noise(d.stddev, seed)
    return d


def disturbance_dict(d: Disturbance) -> Dict[str, Any]:
    """A disturbance as the ``[disturbance]`` table of a scenario file.

    Parameters
    ----------
    d : Disturbance
        The disturbance.

    Returns
    -------
    dict
        ``kind`` and the keys of that kind (plain lists and floats).
    """
    raw = d.to_dict()
    kind = raw["kind"]
    if kind == "none":
        return {"kind": "none"}
    if kind == "harmonic":
        return {"kind": kind, "amplitude": plain(raw["amplitude"]), "omega": plain(raw["omega"]),
                "phase": plain(raw["phase"])}
    if kind == "white_noise":
        return {"kind": kind, "stddev": plain(raw["stddev"])}
    values = np.asarray(raw["values"], dtype=float).reshape(-1, 6)
    return {"kind": kind, "times": plain(raw["times"]), "values": [plain(r) for r in values]}


def move_dict(m: Move) -> Dict[str, Any]:
    """A move as a ``[[reference.moves]]`` entry of a scenario file.

    Parameters
    ----------
    m : Move
        The move.

    Returns
    -------
    dict
        ``at``, ``goal``, unless it is derived from the limits (NaN), ``duration``, and where the
        move has a hoist goal, ``rope_length``.
    """
    out: Dict[str, Any] = {"at": float(m.at), "goal": plain(m.goal)}
    if not np.all(np.isnan(m.duration)):
        out["duration"] = plain(m.duration)
    if not math.isnan(m.rope_length):
        out["rope_length"] = float(m.rope_length)
    return out


def _error(key: str, reason: str, value: Any = math.nan) -> ConfigError:
    """A refusal of the scenario's key ``key`` (a dotted path, as a file names it)."""
    return ConfigError(f"{key}: {reason}", "Scenario", key, float(value) if isinstance(value, (int, float)) else math.nan,
                       reason)


def reason_of(exc: ConfigError) -> str:
    """The reason of a refusal without the key it names: ``"plant.m2: must be ..."`` and
    ``"CraneParams.m2 must be ..."`` both give ``"must be ..."``.

    Parameters
    ----------
    exc : ConfigError

    Returns
    -------
    str
    """
    text = str(exc)
    for head in (f"{exc.field}: ", f"{exc.owner}.{exc.field} "):
        if text.startswith(head):
            return text[len(head):]
    return text


def _at(path: str, exc: ConfigError, keep_text: bool = False) -> ConfigError:
    """``exc`` as a refusal of the key below ``path`` (``gains.tde_lqr`` + ``R``)."""
    key = ".".join(p for p in (path, exc.field) if p and p != "-") or "-"
    return _error(key, str(exc) if keep_text else reason_of(exc), exc.value)


#: The owners of the sensing chain's configurations and their key in the tree.
_SENSING_KEYS = {"SensorConfig": "sensors", "EstimatorConfig": "estimator", "ActuatorConfig": "actuator"}
#: The scenario's own keys of a file (or of to_dict()), beside the simulation tree.
OWN_FILE_KEYS: Tuple[str, ...] = ("name", "description", "seed", "T", "nominal", "gains")
#: Keys of the tree that the scenario sets from its own (not read from a file).
DERIVED_KEYS: Dict[str, str] = {"sensors.seed": "the scenario's seed", "disturbance.seed": "the scenario's seed",
                                "estimator.nominal": "the scenario's [nominal]"}


def _controller_error(family: str, exc: ConfigError) -> ConfigError:
    """A refusal while a controller's configuration is built, at the key of the file: the nominal
    crane's (the design refused it), T (the configuration's range of it), or the family's gains."""
    if exc.owner == "CraneParams":
        return _at("nominal", exc, keep_text=True)
    if exc.field == "T":
        return _error("T", str(exc), exc.value)
    return _at(f"gains.{family}", exc)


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


def _tname(v: Any) -> str:
    return {bool: "a boolean", int: "an integer", float: "a number", str: "a string", list: "an array",
            dict: "a table"}.get(type(v), type(v).__name__)


def _checked_name(name: Any) -> str:
    if not isinstance(name, str):
        raise _error("name", f"must be a string, got {_tname(name)}")
    if not NAME_RE.match(name) or len(name) > MAX_NAME_LENGTH:
        raise _error("name", f"must be 1-{MAX_NAME_LENGTH} characters of letters, digits, '_', '.', '-' starting "
                             f"with a letter or digit (it names output files), got {name!r}")
    return name


def _checked_description(text: Any) -> str:
    if not isinstance(text, str):
        raise _error("description", f"must be a string, got {_tname(text)}")
    if len(text) > MAX_DESCRIPTION_LENGTH:
        raise _error("description", f"must be at most {MAX_DESCRIPTION_LENGTH} characters, got {len(text)}")
    return text


def _checked_seed(seed: Any) -> int:
    if isinstance(seed, bool) or not isinstance(seed, (int, np.integer)):
        raise _error("seed", f"must be an integer, got {_tname(seed)}")
    if not 0 <= int(seed) <= UINT64_MAX:
        raise _error("seed", f"must be in [0, {UINT64_MAX}] (got {seed})")
    return int(seed)


def _checked_timing(sim: SimulationConfig, T: Any) -> float:
    """T as the C++ checks it against the tree (> 0, duration >= T, the sample cap, the sensing
    chain's periods), the refusal at the key of the file."""
    if isinstance(T, bool) or not isinstance(T, (int, float, np.floating, np.integer)):
        raise _error("T", f"must be a number, got {_tname(T)}")
    try:
        sim.check_timing(T)
    except ConfigError as exc:
        raise _at(_SENSING_KEYS.get(exc.owner, ""), exc) from None
    return float(T)


def _seeded(sim: SimulationConfig, seed: int, nominal: CraneParams) -> SimulationConfig:
    """The tree with what the scenario states once: the seed of the noise and of the sensors, and
    the estimator's model (the nominal plant)."""
    return sim.replace(disturbance=_with_seed(sim.disturbance, seed), sensors=sim.sensors.replace(
        seed=seed % SENSOR_SEED_MODULUS), estimator=sim.estimator.replace(nominal=nominal))


def _given(gains: Any) -> Dict[str, Dict[str, Any]]:
    """The gains given, by family, as plain data (T and nominal are the scenario's)."""
    if not isinstance(gains, Mapping):
        raise _error("gains", f"must be a table {{family: {{field: value}}}}, got {_tname(gains)}")
    given: Dict[str, Dict[str, Any]] = {}
    for fam, over in gains.items():
        if fam not in GAIN_SETS:
            raise _error(f"gains.{fam}", f"unknown key: not a controller family (known: {', '.join(GAIN_SETS)})")
        if not isinstance(over, Mapping):
            raise _error(f"gains.{fam}", f"must be a table of configuration fields, got {_tname(over)}")
        for k in over:
            moved = moved_gain_key(fam, k)
            if k in ("T", "nominal"):
                raise _error(f"gains.{fam}.{k}", f"may not be set here: it is the scenario's {k}")
            if moved:
                raise _error(f"gains.{fam}.{k}", f"moved to gains.{fam}.{moved} (its own table "
                                                 f"[gains.{fam}.{moved.split('.')[0]}]; antisway migrate rewrites the file)")
        given[fam] = plain(over)
    return given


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
        sim["disturbance"] = disturbance_dict(self.disturbance)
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
