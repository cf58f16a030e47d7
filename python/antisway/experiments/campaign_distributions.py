"""The distributions of a Monte-Carlo campaign: how one parameter is drawn
(:class:`Distribution`), what is drawn by default, how a ``[distributions]`` entry is read, and
the check that every value a distribution can draw is in its parameter's range (the C++ field
table of ``CraneParams``). The file format is in :mod:`antisway.experiments.campaign_config`,
which re-exports these names; :class:`CampaignConfigError` is the error of any entry of the file.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Any, Dict, Optional, Tuple, Union

import numpy as np

from antisway._core import CraneParams
from antisway.scenario import Scenario
from antisway.scenario_file import ScenarioFileError

__all__ = [
    "CampaignConfigError",
    "DEFAULT_DISTRIBUTIONS",
    "Distribution",
    "PARAMETERS",
    "PLANT_FIELDS",
    "fail",
]

_UINT32_MAX = 2**32 - 1
_DERIVED = ("friction_scale", "damping", "disturbance_scale", "noise_seed")
PLANT_FIELDS = tuple(CraneParams.field_names())
#: Every key [distributions] may hold, in the order in which they are drawn.
PARAMETERS: Tuple[str, ...] = PLANT_FIELDS + _DERIVED
_KINDS = ("uniform", "loguniform", "normal", "integers", "choice")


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

    def draw(self, rng: np.random.Generator) -> Optional[Union[int, float]]:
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

    def support(self) -> Tuple[float, float]:
        """The smallest and largest value it can draw (``-inf``/``inf`` for a normal with a
        standard deviation above 0, which can draw any value).

        Returns
        -------
        tuple of 2 numbers
            ``(lo, hi)``; ``(nan, nan)`` for ``"base"``.
        """
        k, a = self.kind, self.args
        if k == "base":
            return (math.nan, math.nan)
        if k == "normal":
            return (a[0], a[0]) if a[1] == 0 else (-math.inf, math.inf)
        if k in ("fixed", "choice"):
            return (min(a), max(a))  # integers stay exact (a seed near 2**64)
        return (a[0], a[1])

    def draws_integers(self) -> bool:
        """Whether every value it can draw is an integer.

        Returns
        -------
        bool
            True for ``"integers"``, and for a fixed value or choices that are all integers.
        """
        if self.kind == "integers":
            return True
        return self.kind in ("fixed", "choice") and all(isinstance(x, int) for x in self.args)

    def to_plain(self) -> Union[str, int, float, Dict[str, list]]:
        """The value of a ``[distributions]`` entry that reads back as this distribution.

        Returns
        -------
        str or number or dict
            ``{"uniform": [2.0, 10.0]}``, ``"base"``, a number...
        """
        if self.kind == "base":
            return "base"
        if self.kind == "fixed":
            return self.args[0]
        return {self.kind: list(self.args)}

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


def fail(path: str, key: str, reason: str) -> CampaignConfigError:
    """The error for one entry of a campaign file.

    Parameters
    ----------
    path : str
        The file (or ``"<string>"``, or the campaign's name for a drawn value).
    key : str
        Dotted key, or ``"-"``.
    reason : str
        What is wrong.

    Returns
    -------
    CampaignConfigError
        To be raised.
    """
    return CampaignConfigError(path, key, reason)


def _number(v: Any) -> bool:
    return isinstance(v, (int, float)) and not isinstance(v, bool)


def _finite(v: Any) -> bool:
    """A finite number as a float (an integer beyond the float range is not)."""
    try:
        return math.isfinite(float(v))
    except OverflowError:
        return False


def _distribution(path: str, key: str, v: Any) -> Distribution:
    if isinstance(v, str):
        if v != "base":
            raise fail(path, key, f"a string value must be \"base\", got {v!r}")
        return Distribution("base")
    if _number(v):
        if not _finite(v):
            raise fail(path, key, f"must be finite (got {v!r})")
        return Distribution("fixed", (v,))
    if not isinstance(v, dict):
        raise fail(path, key, "must be a number, \"base\" or a table {uniform|loguniform|normal|integers|choice = [...]}")
    if len(v) != 1:
        raise fail(path, key, f"must hold exactly one of {', '.join(_KINDS)} (got {', '.join(v) or 'none'})")
    kind, args = next(iter(v.items()))
    k = f"{key}.{kind}"
    if kind not in _KINDS:
        raise fail(path, k, f"unknown distribution (known: {', '.join(_KINDS)})")
    if not isinstance(args, list) or not args:
        raise fail(path, k, "must be a non-empty array")
    if kind == "choice":
        if not all(_number(x) and _finite(x) for x in args):
            raise fail(path, k, "must be an array of finite numbers")
        return Distribution("choice", tuple(args))
    if len(args) != 2 or not all(_number(x) and _finite(x) for x in args):
        raise fail(path, k, "must be an array of two finite numbers")
    a, b = args
    if kind == "integers":
        if not all(isinstance(x, int) for x in args) or not 0 <= a <= b <= 2**63 - 1:
            raise fail(path, k, f"must be two integers 0 <= lo <= hi < 2**63 (got {args})")
        return Distribution("integers", (a, b))
    if kind == "normal":
        if not b >= 0:
            raise fail(path, k, f"the standard deviation must be >= 0 (got {b!r})")
        return Distribution("normal", (float(a), float(b)))
    if not a < b:
        raise fail(path, k, f"needs a < b (got {args})")
    if kind == "loguniform" and not a > 0:
        raise fail(path, k, f"needs 0 < a (got {args})")
    return Distribution(kind, (float(a), float(b)))


_FIELD_TABLE = {f["name"]: f for f in CraneParams.fields()}
_SEED_MAX = 2**64 - 1


def _in_field(name: str, v: float) -> bool:
    if not _finite(v):
        return False
    f = _FIELD_TABLE[name]
    lo_ok = v >= f["lo"] if f["lo_closed"] else v > f["lo"]
    hi_ok = v <= f["hi"] if f["hi_closed"] else v < f["hi"]
    return lo_ok and hi_ok


def _field_range(name: str) -> str:
    f = _FIELD_TABLE[name]
    return f"{'[' if f['lo_closed'] else '('}{f['lo']:g}, {f['hi']:g}{']' if f['hi_closed'] else ')'}"


def _check_draws(path: str, key: str, name: str, dist: Distribution, base: Scenario) -> None:
    """Refuse a distribution that can draw a value outside what the parameter accepts.

    Plant fields are checked against their C++ field table; a scale against the fields it
    multiplies (each scaled base value in range); ``noise_seed`` must draw integers in
    ``[0, 2**64)``. Both ends of what the distribution can draw are checked (a normal with a
    standard deviation above 0 can draw any value, so it fits no bounded field).
    """
    if dist.kind == "base":
        return
    lo, hi = dist.support()
    what = f"{dist.describe()} can draw values in [{lo:g}, {hi:g}]"
    if name == "noise_seed":
        if not dist.draws_integers() or not (0 <= lo and hi <= _SEED_MAX):
            raise fail(path, key, f"{what}: the seed must be an integer in [0, 2**64) (use integers = [lo, hi], "
                                  "a fixed integer or a choice of integers)")
        return
    if name in PLANT_FIELDS:
        targets = [(name, 1.0)]
    elif name == "damping":
        targets = [(f, 1.0) for f in ("d_1", "d_2", "d_3", "d_4")]
    elif name == "friction_scale":
        targets = [(f, float(getattr(base.plant, f))) for f in ("f_rx", "f_ry", "k_rx", "k_ry")]
    else:  # disturbance_scale: a standard deviation or amplitude times the value, >= 0 and finite
        if not (0 <= lo and _finite(hi)):
            raise fail(path, key, f"{what}: a disturbance scale must be >= 0 and finite")
        return
    for f, scale in targets:
        for v in (lo, hi):
            if not _in_field(f, v * scale if _finite(v) else v):
                times = f" times the base's {f} = {scale:g}" if name == "friction_scale" else ""
                raise fail(path, key, f"{what}{times}, outside the range of {f} {_field_range(f)}"
                                      + (" (a normal distribution can draw any value: use uniform, loguniform or a "
                                         "choice)" if dist.kind == "normal" else ""))
