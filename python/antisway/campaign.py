"""Monte-Carlo robustness campaigns: many randomised scenarios, every controller, one table.

A campaign draws ``n`` scenarios from a base scenario by randomising the true plant (payload
mass, cable lengths, friction, air damping), the disturbance level and the noise seed, runs
every controller on each of them through :func:`antisway.batch.simulate_many` on any
:class:`concurrent.futures.Executor` (a local process pool by default; a ``dask.distributed``
cluster through ``client.get_executor()``), and summarises the runs: percentiles per
controller, failure counts, paired comparisons with ASMC-TDE and box plots.

The controllers keep the base scenario's *nominal* parameters (they do not know the drawn
plant) unless the configuration says ``nominal = "true"``.

Configuration file (TOML)::

    name = "robustness"            # default: the file name
    n = 1000                       # scenarios
    seed = 1                       # scenario i is drawn from numpy's Generator(SeedSequence([seed, i]))
    controllers = ["asmc_tde", "smc_sac", "tde_lqr"]
    base = "scenario2"             # a preset or a scenario file (relative to this file)
    gains = "tuned.toml"           # optional: the [gains.FAMILY] tables of this scenario file
                                   # (e.g. written by antisway tune) replace the base's
    duration = 50.0                # optional: override the base's duration [s]
    nominal = "base"               # "base": controllers keep the base's nominal; "true": the drawn plant

    [distributions]                # merged over DEFAULT_DISTRIBUTIONS; each value is one of
    m2 = {uniform = [2, 10]}       #   a number (fixed), "base" (keep the base's value),
    l1 = {uniform = [0.5, 2]}      #   {uniform = [a, b]}, {loguniform = [a, b]} (0 < a),
    damping = {loguniform = [0.01, 0.25]}   # {normal = [mean, std]}, {integers = [lo, hi]}
    noise_seed = {integers = [0, 4294967295]}  # (inclusive), {choice = [v1, v2, ...]}

    [targets]                      # thresholds of the failure counts (defaults: BEYOND_THRESHOLDS)
    transport_error_m = 0.04
    final_error_m = 0.005          # these two by default only when the base disturbance is
    settled_swing_rad = 0.005      # not white noise (false: not checked)
    settle_delay_s = 10.0

Parameters that can be drawn: every ``CraneParams`` field of the true plant (``m2``, ``l1``,
``l2``, ``M1``, ``d_1``, ...), and ``friction_scale`` (``f_rx, f_ry, k_rx, k_ry`` of the base
times the value), ``damping`` (``d_1 = d_2 = d_3 = d_4``), ``disturbance_scale`` (white-noise
standard deviation or harmonic amplitude of the base times the value) and ``noise_seed`` (the
scenario seed, which drives the white noise).
"""

from __future__ import annotations

import functools
import math
import multiprocessing
import os
import sys
import time
from concurrent.futures import Executor, ProcessPoolExecutor
from dataclasses import dataclass, field
from typing import TYPE_CHECKING, Any, Callable, Dict, List, Mapping, Optional, Sequence, Tuple, Union

import numpy as np

from antisway._core import CraneParams, Disturbance
from antisway.analysis import SETTLE_DELAY_S, run_summary
from antisway.controllers import CONTROLLER_NAMES, resolve
from antisway.scenarios import PRESETS, Scenario, ScenarioFileError, get_scenario

if sys.version_info >= (3, 11):  # pragma: no cover - depends on the interpreter
    import tomllib as _toml
else:  # pragma: no cover
    import tomli as _toml

if TYPE_CHECKING:  # pragma: no cover
    import pandas

__all__ = [
    "BOX_METRICS",
    "CampaignConfig",
    "CampaignConfigError",
    "CampaignResult",
    "DEFAULT_DISTRIBUTIONS",
    "Distribution",
    "PARAMETERS",
    "SUMMARY_METRICS",
    "campaign_config_from_toml",
    "campaign_summary",
    "draw_scenarios",
    "load_campaign_config",
    "plot_boxplots",
    "run_campaign",
    "summarise_runs",
    "summary_markdown",
    "write_campaign",
]

PathLike = Union[str, "os.PathLike[str]"]

_UINT32_MAX = 2**32 - 1
_DERIVED = ("friction_scale", "damping", "disturbance_scale", "noise_seed")
_PLANT_FIELDS = tuple(CraneParams.field_names())
#: Every key [distributions] may hold, in the order in which they are drawn.
PARAMETERS: Tuple[str, ...] = _PLANT_FIELDS + _DERIVED
_KINDS = ("uniform", "loguniform", "normal", "integers", "choice")
_TOP_KEYS = ("name", "n", "seed", "controllers", "base", "gains", "duration", "nominal")
_TARGET_KEYS = ("transport_error_m", "final_error_m", "settled_swing_rad", "settle_delay_s")
#: Metrics with percentiles in the summary, in this order.
SUMMARY_METRICS: Tuple[str, ...] = (
    "transport_error_m", "final_error_m", "settled_hook_rad", "settled_payload_rad", "residual_payload_rad",
    "max_payload_rad", "trolley_ITAE", "hook_ITAE", "payload_ITAE", "peak_force_x_N", "peak_force_y_N",
    "chattering_x_N_per_s", "chattering_y_N_per_s",
)
#: Metrics drawn as box plots (one PNG each, and all of them in ``boxplots.png``).
BOX_METRICS: Tuple[str, ...] = (
    "transport_error_m", "final_error_m", "settled_payload_rad", "residual_payload_rad", "payload_ITAE",
    "peak_force_y_N", "chattering_y_N_per_s",
)
_LABELS = {
    "transport_error_m": "max |e_a| during transport [m]", "final_error_m": "max |e_a| over the last 5 s [m]",
    "settled_hook_rad": "hook swing after arrival + 10 s [rad]",
    "settled_payload_rad": "payload swing after arrival + 10 s [rad]",
    "residual_payload_rad": "payload swing over the last 5 s [rad]", "max_payload_rad": "max payload swing [rad]",
    "trolley_ITAE": "ITAE trolley", "hook_ITAE": "ITAE hook", "payload_ITAE": "ITAE payload",
    "peak_force_x_N": "peak |F_x| [N]", "peak_force_y_N": "peak |F_y| [N]",
    "chattering_x_N_per_s": "chattering x [N/s]", "chattering_y_N_per_s": "chattering y [N/s]",
}


class CampaignConfigError(ScenarioFileError):
    """A campaign configuration that cannot be used; the message names the file, key and reason.

    Parameters
    ----------
    path : str
        The file (or ``"<string>"``).
    key : str
        Dotted key of the offending entry, or ``"-"`` for the whole file.
    reason : str
        What is wrong.
    """


@dataclass(frozen=True)
class Distribution:
    """How one parameter is drawn.

    Parameters
    ----------
    kind : str
        ``"fixed"``, ``"base"`` (keep the base scenario's value), ``"uniform"``,
        ``"loguniform"``, ``"normal"``, ``"integers"`` (inclusive bounds) or ``"choice"``.
    args : tuple
        The value (fixed), ``(a, b)`` (uniform, loguniform, integers), ``(mean, std)``
        (normal) or the choices.
    """

    kind: str
    args: Tuple[Any, ...] = ()

    def draw(self, rng: np.random.Generator) -> Any:
        """One value.

        Parameters
        ----------
        rng : numpy.random.Generator
            The scenario's generator.

        Returns
        -------
        float or int or None
            The value (None for ``"base"``).
        """
        k, a = self.kind, self.args
        if k == "base":
            return None
        if k == "fixed":
            return a[0]
        if k == "uniform":
            return float(rng.uniform(a[0], a[1]))
        if k == "loguniform":
            return float(math.exp(rng.uniform(math.log(a[0]), math.log(a[1]))))
        if k == "normal":
            return float(rng.normal(a[0], a[1]))
        if k == "integers":
            return int(rng.integers(a[0], a[1], endpoint=True))
        return a[int(rng.integers(0, len(a)))]

    def to_toml(self) -> str:
        """The TOML value that reads back as this distribution.

        Returns
        -------
        str
            ``{uniform = [2.0, 10.0]}``, ``"base"``, a number...
        """
        if self.kind == "base":
            return '"base"'
        if self.kind == "fixed":
            return repr(self.args[0])
        return "{" + f"{self.kind} = [" + ", ".join(repr(x) for x in self.args) + "]}"

    def describe(self) -> str:
        """Short text for reports.

        Returns
        -------
        str
            E.g. ``"uniform [2, 10]"``.
        """
        if self.kind == "base":
            return "base value"
        if self.kind == "fixed":
            return f"fixed {self.args[0]:g}"
        return f"{self.kind} [" + ", ".join(f"{x:g}" for x in self.args) + "]"


#: What is drawn when [distributions] does not say otherwise.
DEFAULT_DISTRIBUTIONS: Dict[str, Distribution] = {
    "m2": Distribution("uniform", (2.0, 10.0)),
    "l1": Distribution("uniform", (0.5, 2.0)),
    "l2": Distribution("uniform", (0.1, 0.4)),
    "friction_scale": Distribution("uniform", (0.5, 2.0)),
    "damping": Distribution("loguniform", (0.01, 0.25)),
    "disturbance_scale": Distribution("uniform", (0.5, 2.0)),
    "noise_seed": Distribution("integers", (0, _UINT32_MAX)),
}


def _default_targets(base: Scenario) -> Dict[str, Optional[float]]:
    from antisway.report import BEYOND_THRESHOLDS as th

    return {
        "transport_error_m": th["transport_error_m"],
        # White noise on the payload forces a residual swing and trolley motion: there, as in
        # Scenario 2's targets, only the transport error is checked by default.
        "final_error_m": None if base.disturbance.kind == "white_noise" else th["final_error_m"],
        "settled_swing_rad": None if base.disturbance.kind == "white_noise" else th["settled_swing_rad"],
        "settle_delay_s": th["settle_delay_s"],
    }


@dataclass(frozen=True)
class CampaignConfig:
    """A Monte-Carlo campaign (see the module docstring for the file format).

    Parameters
    ----------
    name : str
        Campaign name (reports).
    n : int
        Number of scenarios.
    seed : int
        Seed of the draws.
    controllers : tuple of str
        Controller names.
    base : Scenario
        The scenario that is randomised.
    distributions : dict of str to Distribution
        Per parameter (merged over :data:`DEFAULT_DISTRIBUTIONS`).
    nominal : str
        ``"base"`` or ``"true"``.
    targets : dict
        ``transport_error_m``, ``final_error_m``, ``settled_swing_rad`` (None: not checked),
        ``settle_delay_s``.
    base_spec : str
        How ``base`` was named (a preset name, or the scenario file's path), for the
        reproduction file.
    gains_spec : str, optional
        The file whose ``[gains.FAMILY]`` tables were applied to the base, if any.
    """

    name: str
    n: int
    seed: int
    controllers: Tuple[str, ...]
    base: Scenario
    distributions: Dict[str, Distribution] = field(default_factory=lambda: dict(DEFAULT_DISTRIBUTIONS))
    nominal: str = "base"
    targets: Dict[str, Optional[float]] = field(default_factory=dict)
    base_spec: str = "scenario2"
    gains_spec: Optional[str] = None

    def __post_init__(self) -> None:
        if not isinstance(self.n, int) or isinstance(self.n, bool) or self.n < 1:
            raise ValueError(f"CampaignConfig.n must be an integer >= 1, got {self.n!r}")
        for c in self.controllers:
            resolve(c)
        if len(set(self.controllers)) != len(self.controllers) or not self.controllers:
            raise ValueError("CampaignConfig.controllers must name each controller once, at least one")
        if self.nominal not in ("base", "true"):
            raise ValueError(f"CampaignConfig.nominal must be 'base' or 'true', got {self.nominal!r}")
        unknown = [k for k in self.distributions if k not in PARAMETERS]
        if unknown:
            raise ValueError(f"CampaignConfig.distributions: unknown parameter {unknown[0]!r}")
        object.__setattr__(self, "targets", {**_default_targets(self.base), **dict(self.targets)})

    def replace(self, **changes: Any) -> "CampaignConfig":
        """A copy with fields changed.

        Parameters
        ----------
        **changes
            Any field.

        Returns
        -------
        CampaignConfig
            The new configuration.
        """
        import dataclasses

        return dataclasses.replace(self, **changes)

    def to_toml(self) -> str:
        """The configuration as TOML that :func:`load_campaign_config` reads back equal.

        Returns
        -------
        str
            TOML text (the base as given: a preset name or a file path).
        """
        from antisway.scenarios import _toml_value

        lines = ["# antisway campaign configuration (python/antisway/campaign.py)",
                 f"name = {_toml_value(self.name)}", f"n = {self.n}", f"seed = {self.seed}",
                 f"controllers = {_toml_value(list(self.controllers))}",
                 f"base = {_toml_value(self.base_spec if self.base_spec in PRESETS else os.path.abspath(self.base_spec))}",
                 f"duration = {_toml_value(self.base.duration)}", f"nominal = {_toml_value(self.nominal)}"]
        if self.gains_spec is not None:
            lines.append(f"gains = {_toml_value(os.path.abspath(self.gains_spec))}")
        lines += ["", "[distributions]"]
        for k in PARAMETERS:
            if k in self.distributions:
                lines.append(f"{k} = {self.distributions[k].to_toml()}")
        lines += ["", "[targets]"]
        for k in _TARGET_KEYS:
            v = self.targets.get(k)
            lines.append(f"{k} = {_toml_value(float(v)) if v is not None else 'false'}")
        return "\n".join(lines) + "\n"


def _fail(path: str, key: str, reason: str) -> CampaignConfigError:
    return CampaignConfigError(path, key, reason)


def _number(v: Any) -> bool:
    return isinstance(v, (int, float)) and not isinstance(v, bool)


def _distribution(path: str, key: str, v: Any) -> Distribution:
    if isinstance(v, str):
        if v != "base":
            raise _fail(path, key, f"a string value must be \"base\", got {v!r}")
        return Distribution("base")
    if _number(v):
        if not math.isfinite(float(v)):
            raise _fail(path, key, f"must be finite (got {v!r})")
        return Distribution("fixed", (v,))
    if not isinstance(v, dict):
        raise _fail(path, key, "must be a number, \"base\" or a table {uniform|loguniform|normal|integers|choice = [...]}")
    if len(v) != 1:
        raise _fail(path, key, f"must hold exactly one of {', '.join(_KINDS)} (got {', '.join(v) or 'none'})")
    kind, args = next(iter(v.items()))
    k = f"{key}.{kind}"
    if kind not in _KINDS:
        raise _fail(path, k, f"unknown distribution (known: {', '.join(_KINDS)})")
    if not isinstance(args, list) or not args:
        raise _fail(path, k, "must be a non-empty array")
    if kind == "choice":
        if not all(_number(x) and math.isfinite(float(x)) for x in args):
            raise _fail(path, k, "must be an array of finite numbers")
        return Distribution("choice", tuple(args))
    if len(args) != 2 or not all(_number(x) and math.isfinite(float(x)) for x in args):
        raise _fail(path, k, "must be an array of two finite numbers")
    a, b = args
    if kind == "integers":
        if not all(isinstance(x, int) for x in args) or not 0 <= a <= b <= 2**63 - 1:
            raise _fail(path, k, f"must be two integers 0 <= lo <= hi < 2**63 (got {args})")
        return Distribution("integers", (a, b))
    if kind == "normal":
        if not b >= 0:
            raise _fail(path, k, f"the standard deviation must be >= 0 (got {b!r})")
        return Distribution("normal", (float(a), float(b)))
    if not a < b:
        raise _fail(path, k, f"needs a < b (got {args})")
    if kind == "loguniform" and not a > 0:
        raise _fail(path, k, f"needs 0 < a (got {args})")
    return Distribution(kind, (float(a), float(b)))


def _config_from_doc(doc: Mapping[str, Any], path: str) -> CampaignConfig:
    for k, v in doc.items():
        if k not in _TOP_KEYS + ("distributions", "targets"):
            raise _fail(path, k, f"unknown key (known: {', '.join(_TOP_KEYS + ('distributions', 'targets'))})")
        if k in ("distributions", "targets") and not isinstance(v, dict):
            raise _fail(path, k, "must be a table")
    folder = os.path.dirname(os.path.abspath(path)) if path != "<string>" else os.getcwd()
    if "name" in doc:
        if not isinstance(doc["name"], str) or not doc["name"]:
            raise _fail(path, "name", "must be a non-empty string")
        name = doc["name"]
    else:
        name = os.path.splitext(os.path.basename(path))[0] if path != "<string>" else "campaign"
    n = doc.get("n", 100)
    if not isinstance(n, int) or isinstance(n, bool) or not 1 <= n <= 10_000_000:
        raise _fail(path, "n", f"must be an integer in [1, 10000000] (got {n!r})")
    seed = doc.get("seed", 0)
    if not isinstance(seed, int) or isinstance(seed, bool) or not 0 <= seed < 2**63:
        raise _fail(path, "seed", f"must be an integer in [0, 2**63) (got {seed!r})")
    ctrl = doc.get("controllers", ["asmc_tde", "smc_sac", "tde_lqr"])
    if not isinstance(ctrl, list) or not ctrl or not all(isinstance(c, str) for c in ctrl):
        raise _fail(path, "controllers", "must be a non-empty array of controller names")
    for i, c in enumerate(ctrl):
        if c not in CONTROLLER_NAMES:
            raise _fail(path, f"controllers[{i}]", f"unknown controller {c!r} (known: {', '.join(CONTROLLER_NAMES)})")
    if len(set(ctrl)) != len(ctrl):
        raise _fail(path, "controllers", "a controller is listed twice")
    spec = doc.get("base", "scenario2")
    if not isinstance(spec, str):
        raise _fail(path, "base", "must be a string: a preset name or a scenario file")
    if spec not in PRESETS and not os.path.isabs(spec):
        spec = os.path.join(folder, spec)
    try:
        base = get_scenario(spec)
    except ScenarioFileError:
        raise
    except ValueError as exc:
        raise _fail(path, "base", str(exc)) from None
    gains_spec = None
    if "gains" in doc:
        from antisway.tuning import apply_gains_file

        g = doc["gains"]
        if not isinstance(g, str):
            raise _fail(path, "gains", "must be a string: a scenario file whose [gains] tables apply")
        gains_spec = os.path.normpath(g if os.path.isabs(g) else os.path.join(folder, g))
        if not os.path.isfile(gains_spec):
            raise _fail(path, "gains", f"no such file {gains_spec!r}")
        base = apply_gains_file(base, gains_spec)
    if "duration" in doc:
        d = doc["duration"]
        if not _number(d) or not (math.isfinite(float(d)) and d > 0):
            raise _fail(path, "duration", f"must be > 0 and finite (got {d!r})")
        try:
            base = base.replace(duration=float(d))
        except ValueError as exc:
            raise _fail(path, "duration", str(exc)) from None
    nominal = doc.get("nominal", "base")
    if nominal not in ("base", "true"):
        raise _fail(path, "nominal", f"must be \"base\" or \"true\" (got {nominal!r})")
    dists = dict(DEFAULT_DISTRIBUTIONS)
    for k, v in doc.get("distributions", {}).items():
        if k not in PARAMETERS:
            raise _fail(path, f"distributions.{k}", f"unknown parameter (known: {', '.join(PARAMETERS)})")
        dists[k] = _distribution(path, f"distributions.{k}", v)
    for derived, fields in (("damping", ("d_1", "d_2", "d_3", "d_4")),
                            ("friction_scale", ("f_rx", "f_ry", "k_rx", "k_ry"))):
        clash = [f for f in fields if f in dists and dists[f].kind != "base"]
        if clash and derived in dists and dists[derived].kind != "base":
            raise _fail(path, f"distributions.{clash[0]}",
                        f"conflicts with distributions.{derived} (set {derived} = \"base\" to draw the fields one by one)")
    if dists.get("disturbance_scale", Distribution("base")).kind != "base" and \
            base.disturbance.kind not in ("white_noise", "harmonic", "none"):
        raise _fail(path, "distributions.disturbance_scale",
                    f"scales a white-noise or harmonic disturbance, the base has {base.disturbance.kind!r}")
    targets = _default_targets(base)
    for k, v in doc.get("targets", {}).items():
        if k not in _TARGET_KEYS:
            raise _fail(path, f"targets.{k}", f"unknown key (known: {', '.join(_TARGET_KEYS)})")
        if v is False and k != "settle_delay_s":
            targets[k] = None
            continue
        if not _number(v) or not (math.isfinite(float(v)) and v >= 0):
            raise _fail(path, f"targets.{k}", f"must be a number >= 0{'' if k == 'settle_delay_s' else ' or false'} "
                                              f"(got {v!r})")
        targets[k] = float(v)
    try:
        return CampaignConfig(name=name, n=n, seed=seed, controllers=tuple(ctrl), base=base, distributions=dists,
                              nominal=nominal, targets=targets, base_spec=spec, gains_spec=gains_spec)
    except ValueError as exc:
        raise _fail(path, "-", str(exc)) from None


def load_campaign_config(path: PathLike) -> CampaignConfig:
    """Read a campaign configuration (TOML; keys in the module docstring).

    Parameters
    ----------
    path : str or os.PathLike
        The file. A relative ``base`` file is looked up next to it.

    Returns
    -------
    CampaignConfig
        The configuration.

    Raises
    ------
    CampaignConfigError
        The file cannot be read or holds an unknown key, a wrong type or an out-of-range
        value; the message names the file, the key and the reason.
    """
    p = os.fspath(path)
    try:
        with open(p, "rb") as fh:
            raw = fh.read()
    except OSError as exc:
        raise _fail(p, "-", f"cannot be read: {exc.strerror or exc}") from None
    try:
        doc = _toml.loads(raw.decode("utf-8"))
    except UnicodeDecodeError as exc:
        raise _fail(p, "-", f"not UTF-8: {exc}") from None
    except _toml.TOMLDecodeError as exc:
        raise _fail(p, "-", f"not valid TOML: {exc}") from None
    return _config_from_doc(doc, p)


def campaign_config_from_toml(text: str, source: str = "<string>") -> CampaignConfig:
    """Build a campaign configuration from TOML text.

    Parameters
    ----------
    text : str
        The document.
    source : str, optional
        Name for error messages (and the folder of a relative ``base``).

    Returns
    -------
    CampaignConfig
        The configuration.
    """
    try:
        doc = _toml.loads(text)
    except _toml.TOMLDecodeError as exc:
        raise _fail(source, "-", f"not valid TOML: {exc}") from None
    return _config_from_doc(doc, source)


# -- drawing ------------------------------------------------------------------------------------

def _scaled_disturbance(d: Disturbance, scale: float, seed: int) -> Disturbance:
    if d.kind == "white_noise":
        return Disturbance.white_noise(scale * np.asarray(d.stddev), seed, d.hold_period)
    if d.kind == "harmonic":
        return Disturbance.harmonic(scale * np.asarray(d.amplitude), d.omega, d.phase)
    return d


def draw_scenarios(config: CampaignConfig) -> List[Tuple[Dict[str, Any], Scenario]]:
    """The campaign's scenarios, drawn deterministically from its seed.

    Scenario ``i`` uses its own generator, ``numpy.random.default_rng(SeedSequence([seed, i]))``,
    and draws the parameters in the order of ``PARAMETERS``: scenario ``i`` is the same whatever
    ``n`` is.

    Parameters
    ----------
    config : CampaignConfig
        The campaign.

    Returns
    -------
    list of (dict, Scenario)
        Per scenario the drawn values (parameter name to value; ``"base"`` entries left out)
        and the scenario, named ``"<campaign>-<i>"``.

    Raises
    ------
    CampaignConfigError
        A drawn value the plant refuses (e.g. a normal draw below zero for a mass).
    """
    base = config.base
    out: List[Tuple[Dict[str, Any], Scenario]] = []
    width = max(5, len(str(config.n - 1)))
    for i in range(config.n):
        rng = np.random.default_rng(np.random.SeedSequence([config.seed, i]))
        drawn: Dict[str, Any] = {}
        for k in PARAMETERS:
            if k in config.distributions:
                v = config.distributions[k].draw(rng)
                if v is not None:
                    drawn[k] = v
        plant = base.plant
        over = {k: float(v) for k, v in drawn.items() if k in _PLANT_FIELDS}
        if "friction_scale" in drawn:
            s = float(drawn["friction_scale"])
            over.update(f_rx=s * base.plant.f_rx, f_ry=s * base.plant.f_ry, k_rx=s * base.plant.k_rx,
                        k_ry=s * base.plant.k_ry)
        if "damping" in drawn:
            d = float(drawn["damping"])
            over.update(d_1=d, d_2=d, d_3=d, d_4=d)
        try:
            plant = plant.replace(**over)
        except ValueError as exc:
            raise _fail(config.name, "distributions", f"scenario {i}: drawn values {over} refused: {exc}") from None
        seed = int(drawn.get("noise_seed", base.seed))
        dist = base.disturbance
        if "disturbance_scale" in drawn:
            dist = _scaled_disturbance(dist, float(drawn["disturbance_scale"]), seed)
        sc = base.replace(name=f"{config.name}-{i:0{width}d}"[:100] if _ok_name(config.name) else f"campaign-{i}",
                          plant=plant, nominal=plant if config.nominal == "true" else base.nominal,
                          disturbance=dist, seed=seed)
        out.append((drawn, sc))
    return out


def _ok_name(name: str) -> bool:
    import re

    return bool(re.match(r"[A-Za-z0-9][A-Za-z0-9_.-]*\Z", name)) and len(name) <= 90


# -- running ------------------------------------------------------------------------------------

def _summary_run(scenario: Scenario, controller: str, settle_delay: float = SETTLE_DELAY_S) -> Dict[str, Any]:
    """Worker side of a campaign run: simulate, keep only the flat summary row."""
    from antisway.results import simulate

    return run_summary(simulate(scenario, controller), settle_delay=settle_delay)


def summarise_runs(
    scenarios: Sequence[Scenario],
    controllers: Sequence[str],
    executor: Optional[Executor] = None,
    workers: Optional[int] = None,
    progress: Optional[Callable[[int, int], None]] = None,
    settle_delay: float = SETTLE_DELAY_S,
    chunk: Optional[int] = None,
) -> Dict[str, List[Dict[str, Any]]]:
    """Run every controller on every scenario and keep each run's summary row.

    The runs go through :func:`antisway.batch.simulate_many` with a worker-side ``run`` that
    returns :func:`antisway.analysis.run_summary` only (a full 50 s log is about 8 MB; a row
    is about 1 kB), in chunks so that progress can be shown.

    Parameters
    ----------
    scenarios : sequence of Scenario
        The scenarios.
    controllers : sequence of str
        Controller names.
    executor : concurrent.futures.Executor, optional
        Where to run (e.g. ``dask.distributed.Client(...).get_executor()``); left running.
        Default: a local process pool of ``workers`` processes, created and shut down here.
    workers : int, optional
        Size of the default pool (default ``os.cpu_count()``); 1 runs everything in this
        process, one run after the other (the serial loop). Not allowed with ``executor``.
    progress : callable, optional
        ``progress(done, total)`` after each chunk.
    settle_delay : float, optional
        Passed to :func:`run_summary`.
    chunk : int, optional
        Scenarios per call of ``simulate_many`` (default: 4 % of them, at least 8 per
        worker).

    Returns
    -------
    dict of str to list of dict
        Controller name to one row per scenario, in the order of ``scenarios``.
    """
    from antisway.batch import simulate_many

    if executor is not None and workers is not None:
        raise TypeError("summarise_runs: pass either executor or workers, not both")
    scs = list(scenarios)
    total = len(scs) * len(controllers)
    own: Optional[Executor] = None
    if executor is None:
        nw = workers or os.cpu_count() or 1
        if nw > 1 and total > 1:
            method = "forkserver" if "forkserver" in multiprocessing.get_all_start_methods() else "spawn"
            own = ProcessPoolExecutor(max_workers=nw, mp_context=multiprocessing.get_context(method))
        n_workers = nw
    else:
        n_workers = int(getattr(executor, "_max_workers", 0) or os.cpu_count() or 1)
    ex = executor if executor is not None else own
    # Each simulate_many call waits for its slowest run, so a chunk must be long against one
    # run per worker; 25 chunks give progress every 4 %.
    step = chunk or max(8 * n_workers, len(scs) // 25, 1)
    rows: Dict[str, List[Dict[str, Any]]] = {c: [] for c in controllers}
    done = 0
    run = functools.partial(_summary_run, settle_delay=float(settle_delay))
    try:
        for start in range(0, len(scs), step):
            part = scs[start:start + step]
            for c in controllers:
                if ex is None:
                    got = simulate_many(part, c, max_workers=1, run=run)
                else:
                    got = simulate_many(part, c, executor=ex, run=run)
                for g in got:
                    g["controller"] = c
                rows[c].extend(got)
                done += len(part)
                if progress is not None:
                    progress(done, total)
    finally:
        if own is not None:
            own.shutdown(wait=True, cancel_futures=True)
    return rows


@dataclass
class CampaignResult:
    """What :func:`run_campaign` measured.

    Attributes
    ----------
    config : CampaignConfig
        The campaign.
    table : pandas.DataFrame
        One row per (scenario, controller): ``scenario`` (index i), ``controller``, the drawn
        parameters, every field of :func:`antisway.analysis.run_summary` and the target flags
        ``ok_completed``, ``ok_transport``, ``ok_final``, ``ok_settled``, ``ok_all``.
    summary : dict
        From :func:`campaign_summary`.
    wall_time_s : float
        Time the runs took (drawing and summary excluded) [s].
    executor : str
        What ran them.
    """

    config: CampaignConfig
    table: "pandas.DataFrame"
    summary: Dict[str, Any]
    wall_time_s: float
    executor: str


def _flags(row: Dict[str, Any], targets: Mapping[str, Optional[float]]) -> Dict[str, Optional[bool]]:
    ok = {"ok_completed": bool(row["completed"] and row["faulty_samples"] == 0)}
    for flag, metric, key in (("ok_transport", "transport_error_m", "transport_error_m"),
                              ("ok_final", "final_error_m", "final_error_m")):
        lim = targets.get(key)
        ok[flag] = None if lim is None else bool(row["completed"] and row[metric] < lim)
    lim = targets.get("settled_swing_rad")
    ok["ok_settled"] = None if lim is None else bool(
        row["completed"] and row["settled_hook_rad"] < lim and row["settled_payload_rad"] < lim)
    ok["ok_all"] = all(v for v in ok.values() if v is not None)
    return ok


def run_campaign(
    config: CampaignConfig,
    executor: Optional[Executor] = None,
    workers: Optional[int] = None,
    progress: Optional[Callable[[str], None]] = None,
) -> CampaignResult:
    """Draw the scenarios, run every controller on each, and summarise.

    Parameters
    ----------
    config : CampaignConfig
        The campaign.
    executor : concurrent.futures.Executor, optional
        Where to run; default a local process pool (see :func:`summarise_runs`).
    workers : int, optional
        Size of the default pool; 1 = the serial loop in this process.
    progress : callable, optional
        Receives progress messages (text).

    Returns
    -------
    CampaignResult
        The table of every run, the summary and the wall time.
    """
    import pandas as pd

    say = progress or (lambda msg: None)
    drawn = draw_scenarios(config)
    scs = [s for _, s in drawn]
    total = len(scs) * len(config.controllers)
    kind = (type(executor).__name__ if executor is not None else
            ("serial loop" if (workers == 1 or total == 1) else f"local process pool, {workers or os.cpu_count()} workers"))
    say(f"campaign {config.name}: {config.n} scenarios x {len(config.controllers)} controllers = {total} runs "
        f"({config.base.duration:g} s each) on {kind}")
    t0 = time.perf_counter()

    def tick(done: int, tot: int) -> None:
        el = time.perf_counter() - t0
        eta = el / done * (tot - done) if done else math.nan
        say(f"{done}/{tot} runs, {el:.1f} s elapsed, about {eta:.0f} s left")

    rows = summarise_runs(scs, config.controllers, executor=executor, workers=workers, progress=tick,
                          settle_delay=float(config.targets.get("settle_delay_s") or SETTLE_DELAY_S))
    wall = time.perf_counter() - t0
    records: List[Dict[str, Any]] = []
    for c in config.controllers:
        for i, ((d, _), r) in enumerate(zip(drawn, rows[c])):
            rec: Dict[str, Any] = {"scenario": i}
            rec.update({"controller": c})
            rec.update({k: d.get(k, math.nan) for k in _drawn_keys(config)})
            rec.update({k: v for k, v in r.items() if k != "controller"})
            rec.update(_flags(r, config.targets))
            records.append(rec)
    table = pd.DataFrame.from_records(records)
    table = table.sort_values(["scenario", "controller"], kind="stable",
                              key=lambda s: s.map({c: j for j, c in enumerate(config.controllers)})
                              if s.name == "controller" else s).reset_index(drop=True)
    summary = campaign_summary(config, table)
    summary["wall_time_s"] = wall
    summary["executor"] = kind
    summary["runs_per_second"] = total / wall if wall > 0 else math.nan
    say(f"{total} runs in {wall:.1f} s ({total / wall:.1f} runs/s)")
    return CampaignResult(config=config, table=table, summary=summary, wall_time_s=wall, executor=kind)


def _drawn_keys(config: CampaignConfig) -> List[str]:
    return [k for k in PARAMETERS if k in config.distributions and config.distributions[k].kind != "base"]


def _pct(x: np.ndarray) -> Dict[str, float]:
    x = x[np.isfinite(x)]
    if not x.size:
        return {"p5": math.nan, "p50": math.nan, "p95": math.nan, "max": math.nan, "mean": math.nan}
    p5, p50, p95 = np.percentile(x, [5, 50, 95])
    return {"p5": float(p5), "p50": float(p50), "p95": float(p95), "max": float(np.max(x)), "mean": float(np.mean(x))}


def campaign_summary(config: CampaignConfig, table: "pandas.DataFrame") -> Dict[str, Any]:
    """Percentiles, failure counts and paired comparisons with ASMC-TDE.

    Parameters
    ----------
    config : CampaignConfig
        The campaign.
    table : pandas.DataFrame
        :attr:`CampaignResult.table`.

    Returns
    -------
    dict
        ``controllers[name]``: ``runs``, ``failures`` (``diverged`` = not completed,
        ``faulty``, ``transport``, ``final``, ``settled`` (None when not checked), ``any``),
        ``percentiles[metric]`` (p5, p50, p95, max, mean over the completed runs); ``paired
        [name]`` against ``asmc_tde`` in the same scenario (when both ran): how many scenarios
        meet the relative targets (residual payload swing <= 0.5 x, peak force per axis <= 1.5 x,
        chattering per axis <= 1 x ASMC-TDE's) and have a smaller payload ITAE;
        ``by_parameter[p]``: per drawn parameter its quartile ``edges`` and per controller the
        ``runs``, ``failed`` and ``diverged`` counts in each quartile; plus the configuration
        (distributions as text, targets).
    """
    from antisway.report import BEYOND_THRESHOLDS as th

    out: Dict[str, Any] = {"name": config.name, "n": config.n, "seed": config.seed,
                           "base": config.base_spec, "duration_s": config.base.duration, "nominal": config.nominal,
                           "distributions": {k: d.describe() for k, d in config.distributions.items()},
                           "targets": dict(config.targets), "controllers": {}, "paired": {}}
    for c in config.controllers:
        t = table[table["controller"] == c]
        ok_done = t["completed"].to_numpy(dtype=bool)
        fails: Dict[str, Optional[int]] = {"diverged": int(np.sum(~ok_done)),
                                           "faulty": int(np.sum(t["faulty_samples"].to_numpy() > 0))}
        for flag, key in (("ok_transport", "transport"), ("ok_final", "final"), ("ok_settled", "settled")):
            col = t[flag]
            fails[key] = None if col.isna().all() else int(np.sum(col.to_numpy() == False))  # noqa: E712
        fails["any"] = int(np.sum(~t["ok_all"].to_numpy(dtype=bool)))
        done = t[ok_done]
        out["controllers"][c] = {"runs": int(len(t)), "failures": fails,
                                 "percentiles": {m: _pct(done[m].to_numpy(dtype=float)) for m in SUMMARY_METRICS}}
    # Where the failures are: per drawn parameter, the runs split into quartiles of its value.
    out["by_parameter"] = {}
    for k in _drawn_keys(config):
        if k == "noise_seed" or config.distributions[k].kind == "fixed":
            continue
        vals = table[table["controller"] == config.controllers[0]][k].to_numpy(dtype=float)
        if not np.all(np.isfinite(vals)) or np.ptp(vals) == 0:
            continue
        edges = [float(e) for e in np.percentile(vals, [0, 25, 50, 75, 100])]
        entry: Dict[str, Any] = {"edges": edges}
        for c in config.controllers:
            t = table[table["controller"] == c]
            b = np.clip(np.searchsorted(edges, t[k].to_numpy(dtype=float), side="right") - 1, 0, 3)
            ok = t["ok_all"].to_numpy(dtype=bool)
            div = ~t["completed"].to_numpy(dtype=bool)
            entry[c] = {"runs": [int(np.sum(b == j)) for j in range(4)],
                        "failed": [int(np.sum((b == j) & ~ok)) for j in range(4)],
                        "diverged": [int(np.sum((b == j) & div)) for j in range(4)]}
        out["by_parameter"][k] = entry
    if "asmc_tde" in config.controllers:
        ref = table[table["controller"] == "asmc_tde"].set_index("scenario")
        for c in config.controllers:
            if c == "asmc_tde":
                continue
            t = table[table["controller"] == c].set_index("scenario")
            both = t["completed"].astype(bool) & ref["completed"].astype(bool)
            tt, rr = t[both], ref[both]
            res = tt["residual_payload_rad"] <= th["residual_payload_ratio"] * rr["residual_payload_rad"]
            peak = ((tt["peak_force_x_N"] <= th["peak_force_ratio"] * rr["peak_force_x_N"]) &
                    (tt["peak_force_y_N"] <= th["peak_force_ratio"] * rr["peak_force_y_N"]))
            chat = ((tt["chattering_x_N_per_s"] <= th["chattering_ratio"] * rr["chattering_x_N_per_s"]) &
                    (tt["chattering_y_N_per_s"] <= th["chattering_ratio"] * rr["chattering_y_N_per_s"]))
            itae = tt["payload_ITAE"] < rr["payload_ITAE"]
            ratio = (tt["residual_payload_rad"] / rr["residual_payload_rad"]).to_numpy(dtype=float)
            out["paired"][c] = {"scenarios": int(both.sum()), "residual_payload_half": int(res.sum()),
                                "peak_force_1_5x": int(peak.sum()), "chattering_no_higher": int(chat.sum()),
                                "all_three": int((res & peak & chat).sum()), "smaller_payload_ITAE": int(itae.sum()),
                                "residual_payload_ratio": _pct(ratio)}
    return out


def _fmt(v: float) -> str:
    if v is None or not math.isfinite(v):
        return "n/a"
    return f"{v:.3g}"


def summary_markdown(result: CampaignResult, command: str = "") -> str:
    """The ``summary.md`` text of a campaign.

    Parameters
    ----------
    result : CampaignResult
        The campaign.
    command : str, optional
        The command line that produced it.

    Returns
    -------
    str
        Markdown.
    """
    s = result.summary
    cfg = result.config
    L = [f"# Campaign {cfg.name}", ""]
    if command:
        L += [f"Reproduce: `{command}`", ""]
    gains = f" with the gains of `{cfg.gains_spec}`" if cfg.gains_spec else ""
    L.append(f"{cfg.n} scenarios drawn from `{cfg.base_spec}`{gains} ({cfg.base.duration:g} s each, seed {cfg.seed}) x "
             f"{len(cfg.controllers)} controllers = {cfg.n * len(cfg.controllers)} runs in "
             f"{result.wall_time_s:.1f} s on {result.executor}. Controllers keep "
             f"{'the base nominal parameters' if cfg.nominal == 'base' else 'the drawn plant as nominal'}.")
    L.append("")
    L.append("| parameter | distribution |")
    L.append("|---|---|")
    for k, d in s["distributions"].items():
        L.append(f"| {k} | {d} |")
    L.append("")
    t = cfg.targets
    checks = ["completed without divergence or controller fault",
              f"transport error < {t['transport_error_m']:g} m" if t.get("transport_error_m") is not None else None,
              f"final error (last 5 s) < {t['final_error_m']:g} m" if t.get("final_error_m") is not None else None,
              (f"hook and payload swing < {t['settled_swing_rad']:g} rad from arrival + {t['settle_delay_s']:g} s"
               if t.get("settled_swing_rad") is not None else None)]
    L.append("Targets of the failure counts: " + "; ".join(c for c in checks if c) + ".")
    L.append("")
    L.append("## Failures")
    L.append("")
    L.append("| controller | runs | diverged | faulty | transport | final | settled | any |")
    L.append("|---|---|---|---|---|---|---|---|")
    for c, d in s["controllers"].items():
        f = d["failures"]
        L.append(f"| {c} | {d['runs']} | {f['diverged']} | {f['faulty']} | "
                 + " | ".join("-" if f[k] is None else str(f[k]) for k in ("transport", "final", "settled"))
                 + f" | {f['any']} |")
    L.append("")
    L.append("## Percentiles over the completed runs (p5 / p50 / p95, max)")
    L.append("")
    names = list(s["controllers"])
    L.append("| metric | " + " | ".join(names) + " |")
    L.append("|---|" + "---|" * len(names))
    for m in SUMMARY_METRICS:
        cells = []
        for c in names:
            p = s["controllers"][c]["percentiles"][m]
            cells.append(f"{_fmt(p['p5'])} / {_fmt(p['p50'])} / {_fmt(p['p95'])}, {_fmt(p['max'])}")
        L.append(f"| {_LABELS.get(m, m)} | " + " | ".join(cells) + " |")
    L.append("")
    if s["paired"]:
        L.append("## Paired with ASMC-TDE (same scenario, both completed)")
        L.append("")
        L.append("| controller | scenarios | residual payload <= 0.5 x | peak F <= 1.5 x (both axes) | chattering <= "
                 "(both axes) | all three | smaller payload ITAE | residual payload ratio p5 / p50 / p95 |")
        L.append("|---|---|---|---|---|---|---|---|")
        for c, p in s["paired"].items():
            r = p["residual_payload_ratio"]
            L.append(f"| {c} | {p['scenarios']} | {p['residual_payload_half']} | {p['peak_force_1_5x']} | "
                     f"{p['chattering_no_higher']} | {p['all_three']} | {p['smaller_payload_ITAE']} | "
                     f"{_fmt(r['p5'])} / {_fmt(r['p50'])} / {_fmt(r['p95'])} |")
        L.append("")
    if s.get("by_parameter"):
        L.append("## Failures by drawn parameter (quartiles of its value; failed / runs, diverged in brackets)")
        L.append("")
        L.append("| parameter | controller | Q1 | Q2 | Q3 | Q4 |")
        L.append("|---|---|---|---|---|---|")
        for k, e in s["by_parameter"].items():
            ed = e["edges"]
            rng = [f"{ed[j]:.3g}-{ed[j + 1]:.3g}" for j in range(4)]
            L.append(f"| {k} | (range) | " + " | ".join(rng) + " |")
            for c in names:
                d = e[c]
                L.append(f"| {k} | {c} | " + " | ".join(
                    f"{d['failed'][j]}/{d['runs'][j]}" + (f" ({d['diverged'][j]})" if d["diverged"][j] else "")
                    for j in range(4)) + " |")
        L.append("")
    L.append("Files: `runs.csv` (every run), `summary.json`, `boxplot_*.png`, `boxplots.png`, `campaign.toml` "
             "(the configuration, to rerun).")
    L.append("")
    return "\n".join(L)


def plot_boxplots(result: CampaignResult, metrics: Sequence[str] = BOX_METRICS) -> Dict[str, Any]:
    """Box plots of the completed runs per controller, one figure per metric and one of all.

    Parameters
    ----------
    result : CampaignResult
        The campaign.
    metrics : sequence of str, optional
        Columns of the table.

    Returns
    -------
    dict
        ``metric -> Figure`` and ``"boxplots" -> Figure`` (all metrics).
    """
    from matplotlib.backends.backend_agg import FigureCanvasAgg
    from matplotlib.figure import Figure

    table = result.table
    names = list(result.config.controllers)
    data = {m: [table[(table["controller"] == c) & table["completed"].astype(bool)][m].to_numpy(dtype=float)
                for c in names] for m in metrics}

    def draw(ax: Any, m: str) -> None:
        vals = [v[np.isfinite(v)] for v in data[m]]
        ax.boxplot(vals, whis=(5, 95), showfliers=True, flierprops={"markersize": 2, "alpha": 0.4})
        ax.set_xticks(range(1, len(names) + 1), names)
        ax.set_title(_LABELS.get(m, m), fontsize="small")
        pos = np.concatenate([v[v > 0] for v in vals if v.size]) if any(v.size for v in vals) else np.array([])
        if pos.size and pos.max() / max(pos.min(), 1e-300) > 100:
            ax.set_yscale("log")
        lim = {"transport_error_m": result.config.targets.get("transport_error_m"),
               "final_error_m": result.config.targets.get("final_error_m"),
               "settled_payload_rad": result.config.targets.get("settled_swing_rad")}.get(m)
        if lim:
            ax.axhline(lim, color="C3", linewidth=0.8, linestyle="--")
        ax.grid(True, alpha=0.3)

    figs: Dict[str, Any] = {}
    for m in metrics:
        fig = Figure(figsize=(5.0, 3.6), layout="constrained")
        FigureCanvasAgg(fig)
        draw(fig.add_subplot(1, 1, 1), m)
        fig.suptitle(f"{result.config.name}: {result.config.n} scenarios (whiskers p5-p95)", fontsize="small")
        figs[m] = fig
    cols = 4 if len(metrics) > 4 else len(metrics)
    rows = int(math.ceil(len(metrics) / cols))
    fig = Figure(figsize=(3.3 * cols, 2.9 * rows), layout="constrained")
    FigureCanvasAgg(fig)
    for k, m in enumerate(metrics):
        draw(fig.add_subplot(rows, cols, k + 1), m)
    fig.suptitle(f"Campaign {result.config.name}: {result.config.n} scenarios from {result.config.base_spec}, "
                 "completed runs (whiskers p5-p95, dashed: target)", fontsize="medium")
    figs["boxplots"] = fig
    return figs


def write_campaign(result: CampaignResult, out: PathLike, command: str = "", figures: bool = True) -> List[str]:
    """Write a campaign's files into a folder (atomically, file by file).

    Parameters
    ----------
    result : CampaignResult
        The campaign.
    out : str or os.PathLike
        The folder (created).
    command : str, optional
        The command line, for ``summary.md``.
    figures : bool, optional
        Also write the box plots.

    Returns
    -------
    list of str
        The file names written.
    """
    from antisway.plotting import save_figure
    from antisway.report import atomic_write_text, write_json

    d = os.fspath(out)
    os.makedirs(d, exist_ok=True)
    names = ["runs.csv", "summary.json", "summary.md", "campaign.toml"]
    atomic_write_text(os.path.join(d, "runs.csv"), result.table.to_csv(index=False))
    write_json(os.path.join(d, "summary.json"), result.summary)
    atomic_write_text(os.path.join(d, "summary.md"), summary_markdown(result, command))
    atomic_write_text(os.path.join(d, "campaign.toml"), result.config.to_toml())
    if figures:
        for m, fig in plot_boxplots(result).items():
            fn = "boxplots.png" if m == "boxplots" else f"boxplot_{m}.png"
            save_figure(fig, os.path.join(d, fn), dpi=90)
            names.append(fn)
    return names
