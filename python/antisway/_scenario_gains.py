"""The gains of a scenario's controller families: which families a scenario configures, their
defaults (Table 1 for the paper's laws), how a ``[gains.FAMILY]`` table nests and merges into the
family's C++ configuration, and the rope range a rope-scheduled design is given.

Used by :class:`antisway.scenario.Scenario` (which re-exports the public names).
"""

from __future__ import annotations

from typing import Any, Dict, Mapping, Tuple, Union

from antisway import _core
from antisway._core import ShapedPdConfig, SlidingModeConfig, TdeLqrConfig
from antisway._scenario_checks import _error, _tname
from antisway._scenario_dicts import plain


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


TABLE1_GAINS.update({fam: _defaults_of(fam, ("Gamma", "M_const", "Lambda", "K")) for fam in ("asmc_tde", "smc_sac")})
TDE_LQR_GAINS.update(_defaults_of("tde_lqr", ("Q", "R", "M_const")))
SHAPED_PD_GAINS.update(_defaults_of("shaped_pd", ("Kp", "Kd", "Ki")))
DEFAULT_GAINS.update({**TABLE1_GAINS, "tde_lqr": TDE_LQR_GAINS, "shaped_pd": SHAPED_PD_GAINS})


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
