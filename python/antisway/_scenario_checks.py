"""The refusals of a scenario's own values: the caps from the C++ limits, the error that names a
key of the scenario file, and the checks of the name, description, seed and control period.

Used by :class:`antisway.scenario.Scenario` (which re-exports the public names).
"""

from __future__ import annotations

import math
import re
from typing import Any

import numpy as np

from antisway import _core
from antisway._core import ConfigError, SimulationConfig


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


def _controller_error(family: str, exc: ConfigError) -> ConfigError:
    """A refusal while a controller's configuration is built, at the key of the file: the nominal
    crane's (the design refused it), T (the configuration's range of it), or the family's gains."""
    if exc.owner == "CraneParams":
        return _at("nominal", exc, keep_text=True)
    if exc.field == "T":
        return _error("T", str(exc), exc.value)
    return _at(f"gains.{family}", exc)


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
