"""The configuration of a Monte-Carlo campaign: :class:`CampaignConfig` and its TOML file.

A campaign (:mod:`antisway.experiments.campaign`) draws ``n`` scenarios from a base scenario by
randomising the true plant (payload mass, cable lengths, friction, air damping), the
disturbance level and the noise seed, and runs every controller on each of them.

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

Every value a distribution can draw must be in its parameter's range, checked when the file is
read: a plant field's range is its ``CraneParams`` field table's (docs/configuration.md), a
scale times each field it multiplies must be in that field's range, ``disturbance_scale`` must
be >= 0 and finite, and ``noise_seed`` must draw integers in ``[0, 2**64)``. Both ends of a
uniform, log-uniform or integer range and every choice are checked; a normal with a standard
deviation above 0 can draw any value, so it fits no parameter (all are bounded): use a uniform
or log-uniform range instead.
"""

from __future__ import annotations

import dataclasses
import os
from dataclasses import dataclass, field
from typing import Any, Dict, Mapping, Optional, Tuple

from antisway.controllers import CONTROLLER_NAMES, resolve
from antisway.experiments.campaign_distributions import (DEFAULT_DISTRIBUTIONS, PARAMETERS, PLANT_FIELDS,
                                                        CampaignConfigError, Distribution, _check_draws,
                                                        _distribution, _finite, _number, fail)
from antisway.experiments.targets import BEYOND_THRESHOLDS
from antisway.io import PathLike, TOMLDecodeError, dumps_toml, parse_toml
from antisway.presets import PRESETS
from antisway.scenario import MAX_FILE_BYTES, Scenario
from antisway.scenario_file import ScenarioFileError, apply_gains_file, get_scenario

__all__ = [
    "CampaignConfig",
    "CampaignConfigError",
    "DEFAULT_DISTRIBUTIONS",
    "Distribution",
    "PARAMETERS",
    "PLANT_FIELDS",
    "campaign_config_from_toml",
    "fail",
    "load_campaign_config",
]

#: Most scenarios of one campaign: the drawn scenarios are held in memory (a few kB each), and
#: 100,000 x 4 controllers of 50 s take about an hour at the measured hundred runs a second.
MAX_N = 100_000
_TOP_KEYS = ("name", "n", "seed", "controllers", "base", "gains", "duration", "nominal")
_TARGET_KEYS = ("transport_error_m", "final_error_m", "settled_swing_rad", "settle_delay_s")


def _default_targets(base: Scenario) -> Dict[str, Optional[float]]:
    th = BEYOND_THRESHOLDS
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
        if not isinstance(self.n, int) or isinstance(self.n, bool) or not 1 <= self.n <= MAX_N:
            raise ValueError(f"CampaignConfig.n must be an integer in [1, {MAX_N}], got {self.n!r}")
        for c in self.controllers:
            resolve(c)
        if len(set(self.controllers)) != len(self.controllers) or not self.controllers:
            raise ValueError("CampaignConfig.controllers must name each controller once, at least one")
        if self.nominal not in ("base", "true"):
            raise ValueError(f"CampaignConfig.nominal must be 'base' or 'true', got {self.nominal!r}")
        unknown = [k for k in self.distributions if k not in PARAMETERS]
        if unknown:
            raise ValueError(f"CampaignConfig.distributions: unknown parameter {unknown[0]!r}")
        for k, d in self.distributions.items():
            _check_draws("CampaignConfig", f"distributions.{k}", k, d, self.base)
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
        return dataclasses.replace(self, **changes)

    def to_toml(self) -> str:
        """The configuration as TOML that :func:`load_campaign_config` reads back equal.

        Returns
        -------
        str
            TOML text (the base as given: a preset name or a file path).
        """
        doc: Dict[str, Any] = {
            "name": self.name, "n": self.n, "seed": self.seed, "controllers": list(self.controllers),
            "base": self.base_spec if self.base_spec in PRESETS else os.path.abspath(self.base_spec),
            "duration": self.base.duration, "nominal": self.nominal,
        }
        if self.gains_spec is not None:
            doc["gains"] = os.path.abspath(self.gains_spec)
        doc["distributions"] = {k: self.distributions[k].to_plain() for k in PARAMETERS if k in self.distributions}
        doc["targets"] = {k: float(v) if v is not None else False
                          for k in _TARGET_KEYS for v in (self.targets.get(k),)}
        return dumps_toml(doc, comments=("antisway campaign configuration (python/antisway/experiments/campaign_config.py)",))


def _read_top(doc: Mapping[str, Any], path: str) -> Tuple[str, int, int, Tuple[str, ...]]:
    """The known top-level keys, then ``name``, ``n``, ``seed`` and ``controllers``."""
    for k, v in doc.items():
        if k not in _TOP_KEYS + ("distributions", "targets"):
            raise fail(path, k, f"unknown key (known: {', '.join(_TOP_KEYS + ('distributions', 'targets'))})")
        if k in ("distributions", "targets") and not isinstance(v, dict):
            raise fail(path, k, "must be a table")
    if "name" in doc:
        if not isinstance(doc["name"], str) or not doc["name"]:
            raise fail(path, "name", "must be a non-empty string")
        name = doc["name"]
    else:
        name = os.path.splitext(os.path.basename(path))[0] if path != "<string>" else "campaign"
    n = doc.get("n", 100)
    if not isinstance(n, int) or isinstance(n, bool) or not 1 <= n <= MAX_N:
        raise fail(path, "n", f"must be an integer in [1, {MAX_N}] (got {n!r})")
    seed = doc.get("seed", 0)
    if not isinstance(seed, int) or isinstance(seed, bool) or not 0 <= seed < 2**63:
        raise fail(path, "seed", f"must be an integer in [0, 2**63) (got {seed!r})")
    ctrl = doc.get("controllers", ["asmc_tde", "smc_sac", "tde_lqr"])
    if not isinstance(ctrl, list) or not ctrl or not all(isinstance(c, str) for c in ctrl):
        raise fail(path, "controllers", "must be a non-empty array of controller names")
    for i, c in enumerate(ctrl):
        if c not in CONTROLLER_NAMES:
            raise fail(path, f"controllers[{i}]", f"unknown controller {c!r} (known: {', '.join(CONTROLLER_NAMES)})")
    if len(set(ctrl)) != len(ctrl):
        raise fail(path, "controllers", "a controller is listed twice")
    return name, n, seed, tuple(ctrl)


def _read_base(doc: Mapping[str, Any], path: str, folder: str) -> Tuple[Scenario, str, Optional[str]]:
    """The base scenario (``base``, its ``gains`` file and ``duration``), its spec and the gains file."""
    spec = doc.get("base", "scenario2")
    if not isinstance(spec, str):
        raise fail(path, "base", "must be a string: a preset name or a scenario file")
    if spec not in PRESETS and not os.path.isabs(spec):
        spec = os.path.join(folder, spec)
    try:
        base = get_scenario(spec)
    except ScenarioFileError:
        raise
    except ValueError as exc:
        raise fail(path, "base", str(exc)) from None
    gains_spec = None
    if "gains" in doc:
        g = doc["gains"]
        if not isinstance(g, str):
            raise fail(path, "gains", "must be a string: a scenario file whose [gains] tables apply")
        gains_spec = os.path.normpath(g if os.path.isabs(g) else os.path.join(folder, g))
        if not os.path.isfile(gains_spec):
            raise fail(path, "gains", f"no such file {gains_spec!r}")
        base = apply_gains_file(base, gains_spec)
    if "duration" in doc:
        d = doc["duration"]
        if not _number(d) or not (_finite(d) and d > 0):
            raise fail(path, "duration", f"must be > 0 and finite (got {d!r})")
        try:
            base = base.replace(duration=float(d))
        except ValueError as exc:
            raise fail(path, "duration", str(exc)) from None
    return base, spec, gains_spec


def _read_distributions(doc: Mapping[str, Any], path: str, base: Scenario) -> Dict[str, Distribution]:
    """The defaults with the file's ``[distributions]``, each checked against the base's fields."""
    dists = dict(DEFAULT_DISTRIBUTIONS)
    for k, v in doc.get("distributions", {}).items():
        if k not in PARAMETERS:
            raise fail(path, f"distributions.{k}", f"unknown parameter (known: {', '.join(PARAMETERS)})")
        dists[k] = _distribution(path, f"distributions.{k}", v)
    for k, d in dists.items():
        _check_draws(path, f"distributions.{k}", k, d, base)
    for derived, fields in (("damping", ("d_1", "d_2", "d_3", "d_4")),
                            ("friction_scale", ("f_rx", "f_ry", "k_rx", "k_ry"))):
        clash = [f for f in fields if f in dists and dists[f].kind != "base"]
        if clash and derived in dists and dists[derived].kind != "base":
            raise fail(path, f"distributions.{clash[0]}",
                        f"conflicts with distributions.{derived} (set {derived} = \"base\" to draw the fields one by one)")
    if dists.get("disturbance_scale", Distribution("base")).kind != "base" and \
            base.disturbance.kind not in ("white_noise", "harmonic", "none"):
        raise fail(path, "distributions.disturbance_scale",
                    f"scales a white-noise or harmonic disturbance, the base has {base.disturbance.kind!r}")
    return dists


def _read_targets(doc: Mapping[str, Any], path: str, base: Scenario) -> Dict[str, Optional[float]]:
    """The base's default targets with the file's ``[targets]`` (false drops one)."""
    targets = _default_targets(base)
    for k, v in doc.get("targets", {}).items():
        if k not in _TARGET_KEYS:
            raise fail(path, f"targets.{k}", f"unknown key (known: {', '.join(_TARGET_KEYS)})")
        if v is False and k != "settle_delay_s":
            targets[k] = None
            continue
        if not _number(v) or not (_finite(v) and v >= 0):
            raise fail(path, f"targets.{k}", f"must be a number >= 0{'' if k == 'settle_delay_s' else ' or false'} "
                                              f"(got {v!r})")
        targets[k] = float(v)
    return targets


def _config_from_doc(doc: Mapping[str, Any], path: str) -> CampaignConfig:
    name, n, seed, ctrl = _read_top(doc, path)
    folder = os.path.dirname(os.path.abspath(path)) if path != "<string>" else os.getcwd()
    base, spec, gains_spec = _read_base(doc, path, folder)
    nominal = doc.get("nominal", "base")
    if nominal not in ("base", "true"):
        raise fail(path, "nominal", f"must be \"base\" or \"true\" (got {nominal!r})")
    dists = _read_distributions(doc, path, base)
    targets = _read_targets(doc, path, base)
    try:
        return CampaignConfig(name=name, n=n, seed=seed, controllers=ctrl, base=base, distributions=dists,
                              nominal=nominal, targets=targets, base_spec=spec, gains_spec=gains_spec)
    except ValueError as exc:
        raise fail(path, "-", str(exc)) from None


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
            raw = fh.read(MAX_FILE_BYTES + 1)  # the size is checked before parsing
    except OSError as exc:
        raise fail(p, "-", f"cannot be read: {exc.strerror or exc}") from None
    if len(raw) > MAX_FILE_BYTES:
        raise fail(p, "-", f"too large: at most {MAX_FILE_BYTES} bytes")
    try:
        doc = parse_toml(raw.decode("utf-8"))
    except UnicodeDecodeError as exc:
        raise fail(p, "-", f"not UTF-8: {exc}") from None
    except TOMLDecodeError as exc:
        raise fail(p, "-", f"not valid TOML: {exc}") from None
    except RecursionError:
        raise fail(p, "-", "not usable TOML: nested too deeply") from None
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

    Raises
    ------
    CampaignConfigError
        Invalid TOML (or too large, or nested too deeply), an unknown key, a wrong type or an
        out-of-range value.
    """
    if len(text) > MAX_FILE_BYTES:
        raise fail(source, "-", f"too large: at most {MAX_FILE_BYTES} characters, got {len(text)}")
    try:
        doc = parse_toml(text)
    except TOMLDecodeError as exc:
        raise fail(source, "-", f"not valid TOML: {exc}") from None
    except RecursionError:
        raise fail(source, "-", "not usable TOML: nested too deeply") from None
    return _config_from_doc(doc, source)
