"""Simulation scenarios: the two of the paper (Table 1, section 4) and scenario files (TOML).

A :class:`Scenario` holds everything one closed-loop run needs apart from the controller: the
true plant, the nominal parameters the controllers are built with, the initial state, the
reference, the disturbance, the duration, the control period ``T``, the plant (RK4) step, the
seed of any random element, and the controllers' gains.

Presets
-------
``scenario1()``
    Table 1: initial angles ``th1..th4 = 0.052 rad``, ``q(0) = [0, 0, ...]``, ``qd(0) = 0``,
    50 s, quintic reference from (0, 0) to (3, 3) m in ``T_x = 30 s``, ``T_y = 20 s``, the
    harmonic disturbance of Table 1, plant = nominal = the paper's parameters (plus the
    friction and damping values the paper omits, docs/model.md).
``scenario2()``
    Scenario 1 with the true payload ``m2 = 6 kg`` and hook cable ``l1 = 1.2 m`` while the
    controllers keep the nominal ``m2 = 5 kg``, ``l1 = 1 m``, and white noise instead of the
    harmonic disturbance. The paper does not give the noise level; this project's
    interpretation: Gaussian, a new value every control sample (2 ms), standard deviation per
    coordinate equal to the Scenario 1 amplitudes ``[8, 8, 0.4, 0.4, 0.4, 0.4]``, seed 2026.
    Every part is an argument of ``scenario2()``.

Scenario files
--------------
A TOML file describes any scenario; see :func:`load_scenario` for the keys. Unknown keys,
wrong types and out-of-range values raise :class:`ScenarioFileError` naming the file, the key
and the reason.
"""

from __future__ import annotations

import dataclasses
import math
import os
import re
import sys
from dataclasses import dataclass, field
from typing import Any, Callable, Dict, List, Mapping, Optional, Sequence, Tuple, Union

import numpy as np

from antisway._core import CraneParams, Disturbance, QuinticReference, SlidingModeConfig, TdeLqrConfig

if sys.version_info >= (3, 11):  # pragma: no cover - depends on the interpreter
    import tomllib as _toml
else:  # pragma: no cover
    import tomli as _toml

__all__ = [
    "DEFAULT_GAINS",
    "DEFAULT_NOISE_SEED",
    "DEFAULT_NOISE_STDDEV",
    "PRESETS",
    "Scenario",
    "ScenarioFileError",
    "TABLE1_GAINS",
    "TABLE1_INITIAL_Q",
    "TDE_LQR_GAINS",
    "get_scenario",
    "load_scenario",
    "scenario1",
    "scenario2",
    "scenario_from_toml",
]

PathLike = Union[str, "os.PathLike[str]"]

#: Initial coordinates of Table 1: trolley at the origin, all four angles 3 deg = 0.052 rad.
TABLE1_INITIAL_Q: Tuple[float, ...] = (0.0, 0.0, 0.052, 0.052, 0.052, 0.052)
#: Start, goal [m] and travel times T_x, T_y [s] of eq. 23-24 / Table 1.
TABLE1_START: Tuple[float, float] = (0.0, 0.0)
TABLE1_GOAL: Tuple[float, float] = (3.0, 3.0)
TABLE1_TRAVEL_TIMES: Tuple[float, float] = (30.0, 20.0)
TABLE1_DURATION = 50.0
TABLE1_T = 0.002
#: Plant steps per control period by default (plant step = T / 4).
DEFAULT_SUBSTEPS = 4
#: Gains of Table 1 (ASMC-TDE) and of the SMC-SAC baseline (section 4, after eq. 25). The
#: baseline's Gamma and M_const are not given separately; they are Table 1's.
TABLE1_GAINS: Dict[str, Dict[str, Any]] = {
    "asmc_tde": {"Gamma": [12.0, 15.0], "M_const": [0.7, 0.7], "Lambda": [1.5, 2.5], "K": [5.0, 10.0]},
    "smc_sac": {"Gamma": [12.0, 15.0], "M_const": [0.7, 0.7], "Lambda": [10.0, 13.0], "K": [5.0, 10.0]},
}
#: Defaults of this project's swing-damping controller (docs/controllers.md, "TDE-LQR"): LQR
#: weights on [e_a, ed_a, th_hook, th_payload, thd_hook, thd_payload] and on the acceleration.
TDE_LQR_GAINS: Dict[str, Any] = {"Q": [400.0, 40.0, 200.0, 200.0, 20.0, 20.0], "R": 1.0, "M_const": [0.7, 0.7]}
#: Default gains of every controller family: Table 1 for the paper's, TDE_LQR_GAINS for ours.
DEFAULT_GAINS: Dict[str, Dict[str, Any]] = {**TABLE1_GAINS, "tde_lqr": TDE_LQR_GAINS}
#: Scenario 2 white-noise standard deviations (the Scenario 1 amplitudes; the paper gives none).
DEFAULT_NOISE_STDDEV: Tuple[float, ...] = (8.0, 8.0, 0.4, 0.4, 0.4, 0.4)
#: Default seed of the Scenario 2 noise.
DEFAULT_NOISE_SEED = 2026
#: Scenario 2: the true payload mass [kg] and hook cable length [m].
SCENARIO2_M2 = 6.0
SCENARIO2_L1 = 1.2

#: Controller families that take gains from a scenario (both SMC-SAC readings share "smc_sac").
GAIN_SETS: Tuple[str, ...] = ("asmc_tde", "smc_sac", "tde_lqr")
_DEFAULTS_FOR = {"asmc_tde": SlidingModeConfig.asmc_tde_defaults, "smc_sac": SlidingModeConfig.smc_sac_defaults,
                 "tde_lqr": TdeLqrConfig}

_UINT64_MAX = 2**64 - 1
_MAX_SUBSTEPS = 10_000
#: Largest number of control samples a scenario may ask for (the log holds ~330 bytes a sample).
MAX_SAMPLES = 1e7
_NAME_RE = re.compile(r"[A-Za-z0-9][A-Za-z0-9_.-]*\Z")
_HALF_PI = math.pi / 2


class ScenarioFileError(ValueError):
    """A scenario file that cannot be used.

    Parameters
    ----------
    path : str
        The file (or ``"<string>"``).
    key : str
        Dotted key of the offending entry (``"plant.m2"``), or ``"-"`` for the whole file.
    reason : str
        What is wrong.
    """

    def __init__(self, path: str, key: str, reason: str) -> None:
        self.path = str(path)
        self.key = key
        self.reason = reason
        super().__init__(f"{self.path}: {key}: {reason}")


def _vec(v: Any, n: int, name: str) -> np.ndarray:
    a = np.array(v, dtype=float)
    if a.shape != (n,):
        raise ValueError(f"Scenario.{name} must have shape ({n},), got {a.shape}")
    if not np.all(np.isfinite(a)):
        raise ValueError(f"Scenario.{name} must be finite")
    a.setflags(write=False)
    return a


def _plain(v: Any) -> Any:
    if isinstance(v, np.ndarray):
        return [float(x) for x in v.tolist()]
    if isinstance(v, (list, tuple)):
        return [_plain(x) for x in v]
    if isinstance(v, np.floating):
        return float(v)
    if isinstance(v, np.integer):
        return int(v)
    return v


def _with_seed(d: Disturbance, seed: int) -> Disturbance:
    if d.kind == "white_noise" and d.seed != seed:
        return Disturbance.white_noise(d.stddev, seed, d.hold_period)
    return d


def _disturbance_dict(d: Disturbance) -> Dict[str, Any]:
    raw = d.to_dict()
    kind = raw["kind"]
    if kind == "none":
        return {"kind": "none"}
    if kind == "harmonic":
        return {"kind": kind, "amplitude": _plain(raw["amplitude"]), "omega": _plain(raw["omega"]),
                "phase": _plain(raw["phase"])}
    if kind == "white_noise":
        return {"kind": kind, "stddev": _plain(raw["stddev"]), "hold_period": float(raw["hold_period"])}
    values = np.asarray(raw["values"], dtype=float).reshape(-1, 6)
    return {"kind": kind, "times": _plain(raw["times"]), "values": [_plain(r) for r in values]}


@dataclass(frozen=True, eq=False)
class Scenario:
    """One closed-loop experiment, without the controller.

    Immutable; derive variants with :meth:`replace`. Equality compares :meth:`to_dict`.

    Parameters
    ----------
    name : str
        Short name (used for output files and ``metrics.json``).
    plant : CraneParams
        The true plant simulated.
    nominal : CraneParams
        The parameters the controllers are built with (``q_lu`` uses its ``l1, l2``; the
        SMC-SAC model reading uses all of it).
    q0, qd0 : array_like, shape (6,)
        Initial coordinates ``[x, y, th1, th2, th3, th4]`` and rates.
    reference : QuinticReference
        The trolley reference (eq. 23-24).
    disturbance : Disturbance
        ``D(t)`` of eq. 2. A white-noise disturbance is re-seeded with ``seed``.
    duration : float
        Simulated time [s], > 0.
    T : float
        Control (and TDE) period [s], > 0.
    plant_step : float, optional
        RK4 step of the plant [s]; ``T / plant_step`` must be an integer. Default ``T / 4``.
    seed : int
        Seed of every random element (the white noise), 0 <= seed < 2**64.
    gains : dict, optional
        ``{"asmc_tde": {...}, "smc_sac": {...}}``: ``SlidingModeConfig`` overrides per
        controller family (default: Table 1). ``T``, ``reference`` and ``nominal`` come from
        the scenario and may not appear here.
    divergence_angle : float
        A run stops as diverged when an angle exceeds this [rad], in (0, pi/2].
    description : str
        Free text for reports.

    Raises
    ------
    ValueError
        A value out of range; the message names the field.
    """

    name: str
    plant: CraneParams
    nominal: CraneParams
    q0: np.ndarray
    qd0: np.ndarray
    reference: QuinticReference
    disturbance: Disturbance
    duration: float = TABLE1_DURATION
    T: float = TABLE1_T
    plant_step: Optional[float] = None
    seed: int = 0
    gains: Dict[str, Dict[str, Any]] = field(default_factory=lambda: {k: dict(v) for k, v in DEFAULT_GAINS.items()})
    divergence_angle: float = _HALF_PI
    description: str = ""

    def __post_init__(self) -> None:
        set_ = lambda k, v: object.__setattr__(self, k, v)  # noqa: E731 - frozen dataclass
        if not isinstance(self.name, str) or not _NAME_RE.match(self.name) or len(self.name) > 100:
            raise ValueError("Scenario.name must be 1-100 characters of letters, digits, '_', '.', '-' starting "
                             f"with a letter or digit (it names output files), got {self.name!r}")
        for k in ("plant", "nominal"):
            if not isinstance(getattr(self, k), CraneParams):
                raise ValueError(f"Scenario.{k} must be a CraneParams, got {type(getattr(self, k)).__name__}")
        if not isinstance(self.reference, QuinticReference):
            raise ValueError("Scenario.reference must be a QuinticReference")
        if not isinstance(self.disturbance, Disturbance):
            raise ValueError("Scenario.disturbance must be a Disturbance")
        set_("q0", _vec(self.q0, 6, "q0"))
        set_("qd0", _vec(self.qd0, 6, "qd0"))
        for k in ("duration", "T", "divergence_angle"):
            v = getattr(self, k)
            if isinstance(v, bool) or not isinstance(v, (int, float, np.floating, np.integer)):
                raise ValueError(f"Scenario.{k} must be a real number, got {v!r}")
            set_(k, float(v))
        if not (math.isfinite(self.duration) and self.duration > 0):
            raise ValueError(f"Scenario.duration must be > 0 and finite (got {self.duration!r})")
        if not (math.isfinite(self.T) and self.T > 0):
            raise ValueError(f"Scenario.T must be > 0 and finite (got {self.T!r})")
        if self.duration < self.T:
            raise ValueError(f"Scenario.duration must be >= T (got {self.duration!r} < {self.T!r})")
        if self.duration / self.T > MAX_SAMPLES:
            raise ValueError(f"Scenario.duration / T must be <= {MAX_SAMPLES:g} samples (got {self.duration / self.T:g})")
        if not (0 < self.divergence_angle <= _HALF_PI):
            raise ValueError(f"Scenario.divergence_angle must be in (0, pi/2] (got {self.divergence_angle!r})")
        step = self.T / DEFAULT_SUBSTEPS if self.plant_step is None else self.plant_step
        if isinstance(step, bool) or not isinstance(step, (int, float, np.floating, np.integer)):
            raise ValueError(f"Scenario.plant_step must be a real number, got {step!r}")
        step = float(step)
        if not (math.isfinite(step) and step > 0):
            raise ValueError(f"Scenario.plant_step must be > 0 and finite (got {step!r})")
        ratio = self.T / step
        if not math.isfinite(ratio) or ratio > _MAX_SUBSTEPS:
            raise ValueError(f"Scenario.plant_step must be at least T / {_MAX_SUBSTEPS} (T / plant_step = {ratio!r})")
        if abs(ratio - round(ratio)) > 1e-9 * max(1.0, ratio) or round(ratio) < 1:
            raise ValueError(f"Scenario.plant_step must divide T into a whole number of steps "
                             f"(T / plant_step = {ratio!r})")
        set_("plant_step", self.T / round(ratio))
        if isinstance(self.seed, bool) or not isinstance(self.seed, (int, np.integer)):
            raise ValueError(f"Scenario.seed must be an integer, got {self.seed!r}")
        if not (0 <= int(self.seed) <= _UINT64_MAX):
            raise ValueError(f"Scenario.seed must be in [0, 2**64) (got {self.seed!r})")
        set_("seed", int(self.seed))
        bad = [i for i in range(2, 6) if not abs(self.q0[i]) < self.divergence_angle]
        if bad:
            raise ValueError(f"Scenario.q0[{bad[0]}] must be smaller in magnitude than divergence_angle "
                             f"{self.divergence_angle!r} (got {self.q0[bad[0]]!r})")
        set_("disturbance", _with_seed(self.disturbance, self.seed))
        if self.disturbance.kind == "white_noise" and abs(self.disturbance.hold_period - self.T) > 1e-12 * self.T:
            raise ValueError(f"Scenario.disturbance.hold_period must equal T = {self.T!r} (the simulator draws one "
                             f"noise value per control period), got {self.disturbance.hold_period!r}")
        gains = {} if self.gains is None else self.gains
        if not isinstance(gains, Mapping):
            raise ValueError("Scenario.gains must be a mapping {family: {field: value}}")
        clean: Dict[str, Dict[str, Any]] = {k: dict(v) for k, v in DEFAULT_GAINS.items()}
        for fam, over in gains.items():
            if fam not in GAIN_SETS:
                raise ValueError(f"Scenario.gains has an unknown controller family {fam!r} (known: {', '.join(GAIN_SETS)})")
            if not isinstance(over, Mapping):
                raise ValueError(f"Scenario.gains[{fam!r}] must be a mapping of SlidingModeConfig fields")
            for k in over:
                if k in ("T", "reference", "nominal"):
                    raise ValueError(f"Scenario.gains[{fam!r}] may not set {k!r}: it comes from the scenario")
            clean[fam] = {**clean[fam], **{k: _plain(v) for k, v in over.items()}}
        set_("gains", clean)
        for fam in GAIN_SETS:  # validate now, not at the first run
            self.controller_config(fam)
        if not isinstance(self.description, str):
            raise ValueError("Scenario.description must be a string")

    # -- derived ---------------------------------------------------------------------------
    @property
    def substeps(self) -> int:
        """Plant RK4 steps per control period, ``T / plant_step``."""
        return int(round(self.T / self.plant_step))

    @property
    def samples(self) -> int:
        """Number of control samples of a complete run, ``round(duration / T) + 1``."""
        return int(round(self.duration / self.T)) + 1

    @property
    def arrival_time(self) -> float:
        """Time at which the reference reaches the goal on both axes, ``max(T_x, T_y)`` [s]."""
        return float(np.max(self.reference.duration))

    def controller_config(self, family: str) -> Union[SlidingModeConfig, TdeLqrConfig]:
        """The configuration of a controller family for this scenario.

        Parameters
        ----------
        family : {'asmc_tde', 'smc_sac', 'tde_lqr'}
            Controller family (both SMC-SAC readings use ``'smc_sac'``).

        Returns
        -------
        SlidingModeConfig or TdeLqrConfig
            The family's defaults, this scenario's gains, ``T``, reference and nominal plant.
        """
        if family not in _DEFAULTS_FOR:
            raise ValueError(f"unknown controller family {family!r} (known: {', '.join(GAIN_SETS)})")
        return _DEFAULTS_FOR[family](**self.gains.get(family, {}), T=self.T, reference=self.reference,
                                     nominal=self.nominal)

    def replace(self, **changes: Any) -> "Scenario":
        """A copy with the given fields changed (validated like the constructor).

        Parameters
        ----------
        **changes
            Any field of :class:`Scenario`. Changing ``T`` without ``plant_step`` keeps the
            number of plant steps per period, and a white noise held per period follows ``T``.

        Returns
        -------
        Scenario
            The new scenario.
        """
        if "T" in changes and "plant_step" not in changes:
            changes["plant_step"] = float(changes["T"]) / self.substeps
        d = changes.get("disturbance", self.disturbance)
        if "T" in changes and d.kind == "white_noise" and abs(d.hold_period - self.T) <= 1e-12 * self.T:
            changes["disturbance"] = Disturbance.white_noise(d.stddev, changes.get("seed", self.seed), float(changes["T"]))
        return dataclasses.replace(self, **changes)

    # -- comparison and serialisation -------------------------------------------------------
    def to_dict(self) -> Dict[str, Any]:
        """All fields as plain Python values (the structure of a scenario file).

        Returns
        -------
        dict
            Keys as in :func:`load_scenario`; every value explicit.
        """
        ref = self.reference
        return {
            "name": self.name,
            "description": self.description,
            "duration": self.duration,
            "T": self.T,
            "plant_step": self.plant_step,
            "seed": self.seed,
            "divergence_angle": self.divergence_angle,
            "plant": dict(self.plant.to_dict()),
            "nominal": dict(self.nominal.to_dict()),
            "initial": {"q": _plain(self.q0), "qd": _plain(self.qd0)},
            "reference": {"start": _plain(ref.start), "goal": _plain(ref.goal), "duration": _plain(ref.duration)},
            "disturbance": _disturbance_dict(self.disturbance),
            "gains": {fam: {k: _plain(v) for k, v in g.items()} for fam, g in self.gains.items()},
        }

    def __eq__(self, other: object) -> bool:
        if not isinstance(other, Scenario):
            return NotImplemented
        return self.to_dict() == other.to_dict()

    __hash__ = None  # type: ignore[assignment]

    def __repr__(self) -> str:
        d = self.disturbance
        return (f"Scenario(name={self.name!r}, duration={self.duration:g}, T={self.T:g}, "
                f"plant_step={self.plant_step:g}, seed={self.seed}, disturbance={d.kind!r}, "
                f"plant_differs_from_nominal={self.plant != self.nominal})")

    def to_toml(self) -> str:
        """The scenario as a TOML document that :func:`scenario_from_toml` reads back equal.

        Returns
        -------
        str
            TOML text with every value explicit.
        """
        d = self.to_dict()
        lines = [f"# antisway scenario file (docs/reproduction.md, 'Scenario files')"]
        for k in ("name", "description", "duration", "T", "plant_step", "seed", "divergence_angle"):
            lines.append(f"{k} = {_toml_value(d[k])}")
        for table in ("plant", "nominal", "initial", "reference", "disturbance"):
            lines.append("")
            lines.append(f"[{table}]")
            for k, v in d[table].items():
                lines.append(f"{k} = {_toml_value(v)}")
        for fam, g in d["gains"].items():
            lines.append("")
            lines.append(f"[gains.{fam}]")
            for k, v in g.items():
                lines.append(f"{k} = {_toml_value(v)}")
        return "\n".join(lines) + "\n"


def _toml_value(v: Any) -> str:
    if isinstance(v, bool):
        return "true" if v else "false"
    if isinstance(v, int):
        return str(v)
    if isinstance(v, float):
        if math.isnan(v):
            return "nan"
        if math.isinf(v):
            return "inf" if v > 0 else "-inf"
        r = repr(v)
        return r if ("." in r or "e" in r or "n" in r) else r + ".0"
    if isinstance(v, str):
        return '"' + v.replace("\\", "\\\\").replace('"', '\\"').replace("\n", "\\n") + '"'
    if isinstance(v, (list, tuple)):
        return "[" + ", ".join(_toml_value(x) for x in v) + "]"
    raise TypeError(f"cannot write {type(v).__name__} to TOML")


# -- presets ----------------------------------------------------------------------------------

def scenario1(
    plant: Optional[CraneParams] = None,
    nominal: Optional[CraneParams] = None,
    duration: float = TABLE1_DURATION,
    T: float = TABLE1_T,
    plant_step: Optional[float] = None,
) -> Scenario:
    """Scenario 1 of the paper: harmonic disturbance of Table 1, nominal plant.

    Parameters
    ----------
    plant : CraneParams, optional
        The true plant (default: ``CraneParams()``, the paper's parameters plus the assumed
        friction and damping of docs/model.md).
    nominal : CraneParams, optional
        The controllers' parameters (default: equal to the plant).
    duration : float, optional
        Simulated time [s] (Table 1: 50).
    T : float, optional
        Control period [s] (Table 1: 0.002).
    plant_step : float, optional
        RK4 step [s] (default ``T / 4``).

    Returns
    -------
    Scenario
        ``D = [8 sin(105 pi t + pi/6), 8 sin(85 pi t + 2 pi/3), 0.4 sin(85 pi t) (x2),
        0.4 sin(100 pi t) (x2)]``, ``q(0) = [0, 0, 0.052 x 4]``, goal (3, 3) m in
        ``T_x = 30 s``, ``T_y = 20 s``.
    """
    p = CraneParams() if plant is None else plant
    return Scenario(
        name="scenario1",
        plant=p,
        nominal=p if nominal is None else nominal,
        q0=np.array(TABLE1_INITIAL_Q),
        qd0=np.zeros(6),
        reference=QuinticReference(TABLE1_START, TABLE1_GOAL, TABLE1_TRAVEL_TIMES),
        disturbance=Disturbance.paper_harmonic(),
        duration=duration,
        T=T,
        plant_step=plant_step,
        seed=0,
        description="Paper, Scenario 1: harmonic disturbance of Table 1, nominal parameters, "
                    "initial swing 0.052 rad on all four angles.",
    )


def scenario2(
    seed: int = DEFAULT_NOISE_SEED,
    noise_stddev: Sequence[float] = DEFAULT_NOISE_STDDEV,
    hold_period: Optional[float] = None,
    m2: float = SCENARIO2_M2,
    l1: float = SCENARIO2_L1,
    plant: Optional[CraneParams] = None,
    nominal: Optional[CraneParams] = None,
    duration: float = TABLE1_DURATION,
    T: float = TABLE1_T,
    plant_step: Optional[float] = None,
) -> Scenario:
    """Scenario 2 of the paper: changed payload and cable, white-noise disturbance.

    The paper gives neither the noise level nor its spectrum; the defaults are this project's
    documented interpretation (docs/reproduction.md).

    Parameters
    ----------
    seed : int, optional
        Seed of the noise (default 2026).
    noise_stddev : sequence of 6 floats, optional
        Standard deviation per coordinate, N for x, y and N m for the angles (default: the
        Scenario 1 amplitudes ``[8, 8, 0.4, 0.4, 0.4, 0.4]``).
    hold_period : float, optional
        A new noise value every ``hold_period`` seconds; the simulator requires ``T`` (the
        default, one value per control sample).
    m2, l1 : float, optional
        True payload mass [kg] and hook cable length [m] (paper: 6 kg and 1.2 m).
    plant : CraneParams, optional
        Base of the true plant before ``m2`` and ``l1`` are applied (default ``CraneParams()``).
    nominal : CraneParams, optional
        The controllers' parameters (default ``CraneParams()``, i.e. ``m2 = 5``, ``l1 = 1``).
    duration, T, plant_step : float, optional
        As in :func:`scenario1`.

    Returns
    -------
    Scenario
        The scenario; its ``seed`` drives the noise.
    """
    base = CraneParams() if plant is None else plant
    hp = T if hold_period is None else hold_period
    return Scenario(
        name="scenario2",
        plant=base.replace(m2=m2, l1=l1),
        nominal=CraneParams() if nominal is None else nominal,
        q0=np.array(TABLE1_INITIAL_Q),
        qd0=np.zeros(6),
        reference=QuinticReference(TABLE1_START, TABLE1_GOAL, TABLE1_TRAVEL_TIMES),
        disturbance=Disturbance.white_noise(list(noise_stddev), seed, hp),
        duration=duration,
        T=T,
        plant_step=plant_step,
        seed=seed,
        description="Paper, Scenario 2: true m2 = 6 kg and l1 = 1.2 m (controllers keep 5 kg, 1 m); "
                    "Gaussian white noise held per 2 ms sample, standard deviation [8, 8, 0.4, 0.4, "
                    "0.4, 0.4] (level not given by the paper), seed 2026.",
    )


#: Preset scenarios by name.
PRESETS: Dict[str, Callable[[], Scenario]] = {"scenario1": scenario1, "scenario2": scenario2}


def get_scenario(spec: Union[str, "os.PathLike[str]", Scenario]) -> Scenario:
    """A scenario from a preset name, a TOML file path or a :class:`Scenario`.

    Parameters
    ----------
    spec : str, path or Scenario
        ``"scenario1"``, ``"scenario2"``, a path to a ``.toml`` file, or a scenario (returned
        as is).

    Returns
    -------
    Scenario
        The scenario.

    Raises
    ------
    ScenarioFileError
        The file is invalid.
    ValueError
        Neither a preset nor an existing file.
    """
    if isinstance(spec, Scenario):
        return spec
    s = os.fspath(spec)
    if s in PRESETS:
        return PRESETS[s]()
    if os.path.isfile(s):
        return load_scenario(s)
    raise ValueError(f"unknown scenario {s!r}: not a preset ({', '.join(PRESETS)}) and not a file")


# -- scenario files ---------------------------------------------------------------------------

_TOP_KEYS = ("base", "name", "description", "duration", "T", "plant_step", "seed", "divergence_angle")
_TABLES = ("plant", "nominal", "initial", "reference", "disturbance", "gains")
_DIST_KEYS = {
    "none": (),
    "paper_harmonic": (),
    "harmonic": ("amplitude", "omega", "phase"),
    "white_noise": ("stddev", "hold_period"),
    "table": ("times", "values"),
}
# SlidingModeConfig fields a file may set, with their TOML type.
_COMMON_GAIN_KEYS: Dict[str, str] = {
    "M_const": "vec2", "max_force": "vec2", "acceleration": "str", "max_abs_position": "real",
    "max_abs_angle": "real", "max_abs_velocity": "real", "max_abs_rate": "real", "max_hold_samples": "int",
}
_SLIDING_GAIN_KEYS: Dict[str, str] = {
    "Gamma": "vec2", "Lambda": "vec2", "K": "vec2", "boundary_layer": "vec2", "switching": "str", **_COMMON_GAIN_KEYS,
}
#: The keys a scenario file may set under [gains.FAMILY], with their kinds.
_GAIN_KEYS: Dict[str, Dict[str, str]] = {
    "asmc_tde": _SLIDING_GAIN_KEYS,
    "smc_sac": _SLIDING_GAIN_KEYS,
    "tde_lqr": {"Q": "vec6", "R": "real", **_COMMON_GAIN_KEYS},
}
_CHOICES = {"switching": ("sign", "saturation"), "acceleration": ("velocity_difference", "position_second_difference")}


class _Reader:
    """Walks a parsed TOML document; every error names the file and the dotted key."""

    def __init__(self, path: str) -> None:
        self.path = path

    def fail(self, key: str, reason: str) -> "ScenarioFileError":
        return ScenarioFileError(self.path, key, reason)

    def table(self, doc: Mapping[str, Any], key: str, allowed: Sequence[str]) -> Dict[str, Any]:
        v = doc.get(key.rsplit(".", 1)[-1], {})
        if not isinstance(v, dict):
            raise self.fail(key, f"must be a table, got {_tname(v)}")
        for k in v:
            if k not in allowed:
                raise self.fail(f"{key}.{k}", f"unknown key (known: {', '.join(allowed)})")
        return v

    def real(self, v: Any, key: str, rule: str = "any") -> float:
        if isinstance(v, bool) or not isinstance(v, (int, float)):
            raise self.fail(key, f"must be a number, got {_tname(v)}")
        try:
            x = float(v)
        except OverflowError:
            raise self.fail(key, f"is out of range (got an integer of {len(str(abs(v)))} digits)") from None
        if rule == "finite" and not math.isfinite(x):
            raise self.fail(key, f"must be finite (got {x!r})")
        if rule == "positive" and not (math.isfinite(x) and x > 0):
            raise self.fail(key, f"must be > 0 and finite (got {x!r})")
        if rule == "nonnegative" and not (math.isfinite(x) and x >= 0):
            raise self.fail(key, f"must be >= 0 and finite (got {x!r})")
        return x

    def integer(self, v: Any, key: str, lo: int, hi: int) -> int:
        if isinstance(v, bool) or not isinstance(v, int):
            raise self.fail(key, f"must be an integer, got {_tname(v)}")
        if not lo <= v <= hi:
            raise self.fail(key, f"must be in [{lo}, {hi}] (got {v})")
        return v

    def string(self, v: Any, key: str, choices: Optional[Sequence[str]] = None) -> str:
        if not isinstance(v, str):
            raise self.fail(key, f"must be a string, got {_tname(v)}")
        if choices is not None and v not in choices:
            raise self.fail(key, f"must be one of {', '.join(repr(c) for c in choices)} (got {v!r})")
        return v

    def vector(self, v: Any, key: str, n: Optional[int], rule: str = "finite") -> List[float]:
        if not isinstance(v, list):
            raise self.fail(key, f"must be an array of {n if n else 'some'} numbers, got {_tname(v)}")
        if n is not None and len(v) != n:
            raise self.fail(key, f"must have {n} entries, got {len(v)}")
        return [self.real(x, f"{key}[{i}]", rule) for i, x in enumerate(v)]


def _tname(v: Any) -> str:
    return {bool: "a boolean", int: "an integer", float: "a number", str: "a string", list: "an array",
            dict: "a table"}.get(type(v), type(v).__name__)


def _core_reason(exc: Exception) -> str:
    msg = str(exc)
    # "CraneParams.m2 must be > 0 and finite (got -1)" -> "must be > 0 and finite (got -1)"
    head, sep, tail = msg.partition(" must ")
    return ("must " + tail) if sep and " " not in head else msg


def scenario_from_toml(text: str, source: str = "<string>") -> Scenario:
    """Build a scenario from TOML text.

    Parameters
    ----------
    text : str
        The document (keys as in :func:`load_scenario`).
    source : str, optional
        Name used in error messages (the file path).

    Returns
    -------
    Scenario
        The scenario.

    Raises
    ------
    ScenarioFileError
        Invalid TOML, an unknown key, a wrong type or an out-of-range value.
    """
    r = _Reader(source)
    try:
        doc = _toml.loads(text)
    except _toml.TOMLDecodeError as exc:
        raise r.fail("-", f"not valid TOML: {exc}") from None
    except RecursionError:
        raise r.fail("-", "not usable TOML: nested too deeply") from None
    for k in doc:
        if k not in _TOP_KEYS and k not in _TABLES:
            raise r.fail(k, f"unknown key (known: {', '.join(_TOP_KEYS + _TABLES)})")
        if k in _TABLES and not isinstance(doc[k], dict):
            raise r.fail(k, f"must be a table, got {_tname(doc[k])}")
        if k in _TOP_KEYS and isinstance(doc[k], dict):
            raise r.fail(k, "must be a value, not a table")

    if "base" in doc:
        name = r.string(doc["base"], "base", tuple(PRESETS))
        base = PRESETS[name]()
    else:
        base = Scenario(
            name="scenario", plant=CraneParams(), nominal=CraneParams(), q0=np.array(TABLE1_INITIAL_Q),
            qd0=np.zeros(6), reference=QuinticReference(TABLE1_START, TABLE1_GOAL, TABLE1_TRAVEL_TIMES),
            disturbance=Disturbance.none())
    kw: Dict[str, Any] = {}
    if "name" in doc:
        kw["name"] = r.string(doc["name"], "name")
        if not _NAME_RE.match(kw["name"]) or len(kw["name"]) > 100:
            raise r.fail("name", "must be 1-100 characters of letters, digits, '_', '.', '-' starting with a "
                                 f"letter or digit (it names output files), got {kw['name']!r}")
    elif "base" not in doc and source != "<string>":
        stem = re.sub(r"[^A-Za-z0-9_.-]", "_", os.path.splitext(os.path.basename(source))[0]).lstrip("._-")
        kw["name"] = stem[:100] or "scenario"
    if "description" in doc:
        kw["description"] = r.string(doc["description"], "description")
    for k in ("duration", "T", "plant_step"):
        if k in doc:
            kw[k] = r.real(doc[k], k, "positive")
    T = kw.get("T", base.T)
    if "plant_step" not in kw:
        kw["plant_step"] = T / base.substeps
    ratio = T / kw["plant_step"]
    if not math.isfinite(ratio) or ratio > _MAX_SUBSTEPS:
        raise r.fail("plant_step", f"must be at least T / {_MAX_SUBSTEPS} (T / plant_step = {ratio!r})")
    if abs(ratio - round(ratio)) > 1e-9 * max(1.0, ratio) or round(ratio) < 1:
        raise r.fail("plant_step", f"must divide T = {T!r} into a whole number of steps (T / plant_step = {ratio!r})")
    if kw.get("duration", base.duration) < T:
        raise r.fail("duration", f"must be >= T = {T!r}")
    if kw.get("duration", base.duration) / T > MAX_SAMPLES:
        raise r.fail("duration", f"duration / T must be <= {MAX_SAMPLES:g} samples")
    if "seed" in doc:
        kw["seed"] = r.integer(doc["seed"], "seed", 0, _UINT64_MAX)
    if "divergence_angle" in doc:
        a = r.real(doc["divergence_angle"], "divergence_angle", "positive")
        if a > _HALF_PI:
            raise r.fail("divergence_angle", f"must be <= pi/2 (got {a!r})")
        kw["divergence_angle"] = a

    names = tuple(CraneParams.field_names())
    for table in ("plant", "nominal"):
        t = r.table(doc, table, names)
        p = getattr(base, table)
        for k, v in t.items():
            x = r.real(v, f"{table}.{k}")
            try:
                p = p.replace(**{k: x})
            except ValueError as exc:
                raise r.fail(f"{table}.{k}", _core_reason(exc)) from None
        kw[table] = p

    t = r.table(doc, "initial", ("q", "qd"))
    divergence = kw.get("divergence_angle", base.divergence_angle)
    if "q" in t:
        q = r.vector(t["q"], "initial.q", 6)
        for i in range(2, 6):
            if not abs(q[i]) < divergence:
                raise r.fail(f"initial.q[{i}]", f"angle must be smaller in magnitude than divergence_angle = "
                                               f"{divergence!r} (got {q[i]!r})")
        kw["q0"] = np.array(q)
    if "qd" in t:
        kw["qd0"] = np.array(r.vector(t["qd"], "initial.qd", 6))

    t = r.table(doc, "reference", ("start", "goal", "duration"))
    ref = base.reference
    start = r.vector(t["start"], "reference.start", 2) if "start" in t else list(ref.start)
    goal = r.vector(t["goal"], "reference.goal", 2) if "goal" in t else list(ref.goal)
    dur = r.vector(t["duration"], "reference.duration", 2, "positive") if "duration" in t else list(ref.duration)
    try:
        kw["reference"] = QuinticReference(start, goal, dur)
    except ValueError as exc:
        raise r.fail("reference", str(exc)) from None

    try:
        kw["disturbance"] = _read_disturbance(r, doc, base, kw.get("seed", base.seed), T)
    except ScenarioFileError:
        raise
    except ValueError as exc:
        raise r.fail("disturbance", str(exc)) from None

    g = r.table(doc, "gains", GAIN_SETS)
    gains = {fam: dict(v) for fam, v in base.gains.items()}
    for fam in GAIN_SETS:
        t = r.table(g, f"gains.{fam}", tuple(_GAIN_KEYS[fam]))
        for k, v in t.items():
            key = f"gains.{fam}.{k}"
            kind = _GAIN_KEYS[fam][k]
            if kind == "vec2":
                val: Any = r.vector(v, key, 2, "any")
            elif kind == "vec6":
                val = r.vector(v, key, 6, "any")
            elif kind == "real":
                val = r.real(v, key)
            elif kind == "int":
                val = r.integer(v, key, 0, 2**31 - 1)
            else:
                val = r.string(v, key, _CHOICES[k])
            try:
                _DEFAULTS_FOR[fam](**{k: val})
            except ValueError as exc:
                raise r.fail(key, _core_reason(exc)) from None
            gains[fam][k] = val
    kw["gains"] = gains
    try:
        return base.replace(**kw)
    except ValueError as exc:  # a combination no single key explains
        raise r.fail("-", str(exc)) from None


def _read_disturbance(r: _Reader, doc: Mapping[str, Any], base: Scenario, seed: int, T: float) -> Disturbance:
    if "disturbance" not in doc:
        return base.disturbance
    t = doc["disturbance"]
    base_d = _disturbance_dict(base.disturbance)
    if "kind" in t:
        kind = r.string(t["kind"], "disturbance.kind", tuple(_DIST_KEYS))
    else:
        kind = base_d["kind"]
    allowed = ("kind",) + _DIST_KEYS[kind]
    for k in t:
        if k not in allowed:
            raise r.fail(f"disturbance.{k}", f"unknown key for kind {kind!r} (known: {', '.join(allowed)})")
    inherit = base_d if base_d["kind"] == kind else {}
    vals = {k: t[k] for k in _DIST_KEYS[kind] if k in t}
    if kind == "none":
        return Disturbance.none()
    if kind == "paper_harmonic":
        return Disturbance.paper_harmonic()
    if kind == "harmonic":
        out = {}
        for k in ("amplitude", "omega", "phase"):
            if k in vals:
                out[k] = r.vector(vals[k], f"disturbance.{k}", 6)
            elif k in inherit:
                out[k] = inherit[k]
            elif k == "phase":
                out[k] = [0.0] * 6
            else:
                raise r.fail(f"disturbance.{k}", "missing (required for kind 'harmonic')")
        return Disturbance.harmonic(out["amplitude"], out["omega"], out["phase"])
    if kind == "white_noise":
        if "stddev" in vals:
            sd = r.vector(vals["stddev"], "disturbance.stddev", 6, "nonnegative")
        elif "stddev" in inherit:
            sd = inherit["stddev"]
        else:
            raise r.fail("disturbance.stddev", "missing (required for kind 'white_noise')")
        if "hold_period" in vals:
            hp = r.real(vals["hold_period"], "disturbance.hold_period", "positive")
            if abs(hp - T) > 1e-12 * T:
                raise r.fail("disturbance.hold_period", f"must equal T = {T!r} (one noise value per control period), "
                                                        f"got {hp!r}")
        else:
            hp = T
        return Disturbance.white_noise(sd, seed, hp)
    # table
    if "times" not in vals and "times" in inherit and "values" not in vals:
        return base.disturbance
    for k in ("times", "values"):
        if k not in vals:
            raise r.fail(f"disturbance.{k}", "missing (required for kind 'table')")
    times = r.vector(vals["times"], "disturbance.times", None)
    if not times:
        raise r.fail("disturbance.times", "must hold at least one time")
    if any(b <= a for a, b in zip(times, times[1:])):
        raise r.fail("disturbance.times", "must be strictly increasing")
    rows = vals["values"]
    if not isinstance(rows, list) or len(rows) != len(times):
        raise r.fail("disturbance.values", f"must be an array of {len(times)} rows (one per time) of 6 numbers")
    values = [r.vector(row, f"disturbance.values[{i}]", 6) for i, row in enumerate(rows)]
    return Disturbance.table(times, np.array(values, dtype=float))


def load_scenario(path: PathLike) -> Scenario:
    """Read a scenario file (TOML).

    Keys (all optional; without ``base`` the defaults are the Table 1 conditions with no
    disturbance and seed 0)::

        base = "scenario2"            # start from a preset, then override
        name = "my_run"               # default: the base's name, else the file name
        description = "..."
        duration = 50.0               # [s], > 0
        T = 0.002                     # control period [s], > 0
        plant_step = 0.0005           # RK4 step [s]; T / plant_step a whole number
        seed = 2026                   # 0 <= seed < 2**64, drives the white noise
        divergence_angle = 1.5707963  # (0, pi/2]

        [plant]                       # true plant: any CraneParams field
        m2 = 6.0
        [nominal]                     # the controllers' parameters
        l1 = 1.0
        [initial]
        q = [0, 0, 0.052, 0.052, 0.052, 0.052]
        qd = [0, 0, 0, 0, 0, 0]
        [reference]
        start = [0, 0]
        goal = [3, 3]
        duration = [30, 20]           # T_x, T_y [s]
        [disturbance]
        kind = "white_noise"          # none | paper_harmonic | harmonic | white_noise | table
        stddev = [8, 8, 0.4, 0.4, 0.4, 0.4]
        hold_period = 0.002           # must equal T (the default)
        # harmonic: amplitude, omega [rad/s], phase [rad] (6 each; phase default 0)
        # table: times = [...], values = [[6 numbers], ...] (one row per time)
        [gains.asmc_tde]              # SlidingModeConfig fields: Gamma, M_const, Lambda, K,
        Lambda = [1.5, 2.5]           # boundary_layer, max_force (2 numbers each), switching,
        [gains.smc_sac]               # acceleration, max_abs_position, max_abs_angle,
        Lambda = [10, 13]             # max_abs_velocity, max_abs_rate, max_hold_samples
        [gains.tde_lqr]               # TdeLqrConfig fields: Q (6 numbers), R, M_const,
        Q = [400, 40, 200, 200, 20, 20]  # max_force, acceleration and the fault-policy fields

    With ``base``, every key given replaces the base's value; inside ``[disturbance]`` keys
    merge with the base's when the kind is unchanged (or omitted).

    Parameters
    ----------
    path : str or os.PathLike
        The file.

    Returns
    -------
    Scenario
        The scenario.

    Raises
    ------
    ScenarioFileError
        The file cannot be read or parsed, or holds an unknown key, a wrong type or an
        out-of-range value; the message names the file, the key and the reason.
    """
    p = os.fspath(path)
    try:
        with open(p, "rb") as fh:
            raw = fh.read()
    except OSError as exc:
        raise ScenarioFileError(p, "-", f"cannot be read: {exc.strerror or exc}") from None
    try:
        text = raw.decode("utf-8")
    except UnicodeDecodeError as exc:
        raise ScenarioFileError(p, "-", f"not UTF-8: {exc}") from None
    return scenario_from_toml(text, source=p)
