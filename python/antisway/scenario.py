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

import dataclasses
import math
import re
from dataclasses import dataclass, field
from typing import Any, Dict, Mapping, Optional, Tuple, Union

import numpy as np

from antisway._core import CraneParams, Disturbance, QuinticReference, SlidingModeConfig, TdeLqrConfig
from antisway.io import dumps_toml

__all__ = [
    "DEFAULT_GAINS",
    "DEFAULT_NOISE_SEED",
    "DEFAULT_NOISE_STDDEV",
    "GAIN_SETS",
    "MAX_SAMPLES",
    "Scenario",
    "TABLE1_GAINS",
    "TABLE1_INITIAL_Q",
    "TDE_LQR_GAINS",
    "disturbance_dict",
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
CONFIG_FACTORIES = {"asmc_tde": SlidingModeConfig.asmc_tde_defaults, "smc_sac": SlidingModeConfig.smc_sac_defaults,
                 "tde_lqr": TdeLqrConfig}

UINT64_MAX = 2**64 - 1
MAX_SUBSTEPS = 10_000
#: Largest number of control samples a scenario may ask for (the log holds ~330 bytes a sample).
MAX_SAMPLES = 1e7
NAME_RE = re.compile(r"[A-Za-z0-9][A-Za-z0-9_.-]*\Z")
HALF_PI = math.pi / 2


def _vec(v: Any, n: int, name: str) -> np.ndarray:
    a = np.array(v, dtype=float)
    if a.shape != (n,):
        raise ValueError(f"Scenario.{name} must have shape ({n},), got {a.shape}")
    if not np.all(np.isfinite(a)):
        raise ValueError(f"Scenario.{name} must be finite")
    a.setflags(write=False)
    return a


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
    if isinstance(v, np.floating):
        return float(v)
    if isinstance(v, np.integer):
        return int(v)
    return v


def _with_seed(d: Disturbance, seed: int) -> Disturbance:
    if d.kind == "white_noise" and d.seed != seed:
        return Disturbance.white_noise(d.stddev, seed, d.hold_period)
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
        return {"kind": kind, "stddev": plain(raw["stddev"]), "hold_period": float(raw["hold_period"])}
    values = np.asarray(raw["values"], dtype=float).reshape(-1, 6)
    return {"kind": kind, "times": plain(raw["times"]), "values": [plain(r) for r in values]}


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
    divergence_angle: float = HALF_PI
    description: str = ""

    def __post_init__(self) -> None:
        set_ = lambda k, v: object.__setattr__(self, k, v)  # noqa: E731 - frozen dataclass
        if not isinstance(self.name, str) or not NAME_RE.match(self.name) or len(self.name) > 100:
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
        if not (0 < self.divergence_angle <= HALF_PI):
            raise ValueError(f"Scenario.divergence_angle must be in (0, pi/2] (got {self.divergence_angle!r})")
        step = self.T / DEFAULT_SUBSTEPS if self.plant_step is None else self.plant_step
        if isinstance(step, bool) or not isinstance(step, (int, float, np.floating, np.integer)):
            raise ValueError(f"Scenario.plant_step must be a real number, got {step!r}")
        step = float(step)
        if not (math.isfinite(step) and step > 0):
            raise ValueError(f"Scenario.plant_step must be > 0 and finite (got {step!r})")
        ratio = self.T / step
        if not math.isfinite(ratio) or ratio > MAX_SUBSTEPS:
            raise ValueError(f"Scenario.plant_step must be at least T / {MAX_SUBSTEPS} (T / plant_step = {ratio!r})")
        if abs(ratio - round(ratio)) > 1e-9 * max(1.0, ratio) or round(ratio) < 1:
            raise ValueError(f"Scenario.plant_step must divide T into a whole number of steps "
                             f"(T / plant_step = {ratio!r})")
        set_("plant_step", self.T / round(ratio))
        if isinstance(self.seed, bool) or not isinstance(self.seed, (int, np.integer)):
            raise ValueError(f"Scenario.seed must be an integer, got {self.seed!r}")
        if not (0 <= int(self.seed) <= UINT64_MAX):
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
            clean[fam] = {**clean[fam], **{k: plain(v) for k, v in over.items()}}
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
        if family not in CONFIG_FACTORIES:
            raise ValueError(f"unknown controller family {family!r} (known: {', '.join(GAIN_SETS)})")
        return CONFIG_FACTORIES[family](**self.gains.get(family, {}), T=self.T, reference=self.reference,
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
            "initial": {"q": plain(self.q0), "qd": plain(self.qd0)},
            "reference": {"start": plain(ref.start), "goal": plain(ref.goal), "duration": plain(ref.duration)},
            "disturbance": disturbance_dict(self.disturbance),
            "gains": {fam: {k: plain(v) for k, v in g.items()} for fam, g in self.gains.items()},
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
        return dumps_toml(self.to_dict(), comments=("antisway scenario file (docs/reproduction.md, 'Scenario files')",))
