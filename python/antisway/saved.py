"""Reading a saved run back: :func:`load_result` (the inverse of
:meth:`SimulationResult.save <antisway.result.SimulationResult.save>`).

The result is a :class:`~antisway.result.SimulationResult` like the one that was saved: the
same scenario (from its TOML), the same arrays bit for bit, the same summary, and the
controller rebuilt from its stored class and configuration (None for a controller written in
Python, which cannot be rebuilt from data).
"""

from __future__ import annotations

from typing import Any, Dict, Optional

from antisway import _core
from antisway._core import Controller, SimulationSummary
from antisway._result_file import SENSING_SIGNALS, ResultFileError, read_result_file
from antisway.io import PathLike
from antisway.result import SimulationResult
from antisway.scenario_file import scenario_from_toml
from antisway.sensing import uses_sensing

__all__ = ["ResultFileError", "load_result"]

# The classes whose configuration rebuilds them, and how.
_CONFIG_CLASS = {"AsmcTde": "SlidingModeConfig", "SmcSac": "SlidingModeConfig", "TdeLqr": "TdeLqrConfig",
                 "ShapedPd": "ShapedPdConfig", "ShapedAsmcTde": "SlidingModeConfig"}


def _rebuild(desc: Dict[str, Any]) -> Optional[Controller]:
    cls, cfg = desc.get("class"), desc.get("config")
    if cls not in _CONFIG_CLASS or not isinstance(cfg, dict):
        return None
    config = getattr(_core, _CONFIG_CLASS[cls])(**cfg)
    if cls == "SmcSac":
        return _core.SmcSac(desc.get("reading", "model"), config)
    if cls == "ShapedAsmcTde":
        return _core.ShapedAsmcTde(config, _core.ShaperConfig(**desc.get("shaper", {})))
    return getattr(_core, cls)(config)


def load_result(path: PathLike) -> SimulationResult:
    """Read a run written by :meth:`SimulationResult.save`.

    Parameters
    ----------
    path : str or os.PathLike
        The ``.npz`` file.

    Returns
    -------
    SimulationResult
        The run: scenario, controller name, the rebuilt controller (None for a Python one),
        the summary and the arrays as they were written.

    Raises
    ------
    FileNotFoundError
        If the file does not exist.
    ResultFileError
        A truncated or foreign file, one from a newer antisway, or one whose scenario or
        controller configuration this version cannot read; the message names the file.
    """
    meta, toml_text, arrays = read_result_file(path)
    try:
        scenario = scenario_from_toml(toml_text)
        controller = _rebuild(meta.get("controller", {}))
        log = {"summary": SimulationSummary.from_dict(meta["log"])}
    except (ValueError, KeyError, TypeError, AttributeError, OverflowError, RecursionError) as exc:
        raise ResultFileError(f"{path}: written by antisway {str(meta.get('package_version', '?'))[:40]}, its "
                              f"scenario or controller cannot be read by this version ({type(exc).__name__}: "
                              f"{str(exc)[:300]})") from None
    sensing = [k for k in SENSING_SIGNALS if k in arrays]
    if uses_sensing(scenario) != bool(sensing):
        raise ResultFileError(f"{path}: its scenario {'has' if uses_sensing(scenario) else 'has no'} sensing chain "
                              f"but the file holds {'the' if sensing else 'none of the'} sensing signals "
                              f"({', '.join(SENSING_SIGNALS)}): the run cannot be shown as it ran")
    log["arrays"] = arrays
    return SimulationResult(scenario, str(meta.get("controller_name", "")), controller, log)
