"""Every controller's gains designed from the nominal crane (docs/controllers.md, "Design from
the crane"): the rules are the C++ ``design_controllers``; this module turns its outcome into the
``[gains.FAMILY]`` tables of a scenario and into text.

A :class:`~antisway.scenario.Scenario` whose gains are not given gets :func:`designed_gains` of
its nominal crane, period and drive; on the lab crane (Table 1) they are Table 1's exactly.
"""

from __future__ import annotations

from typing import Any, Dict, List, Optional, Sequence, Tuple

from antisway._core import (
    ActuatorConfig,
    ActuatorLimit,
    ControllerDesign,
    CraneParams,
    EstimatorConfig,
    ShapedPdConfig,
    SlidingModeConfig,
    TdeLqrConfig,
    design_controllers,
)

__all__ = ["DESIGNED_FIELDS", "ESTIMATOR_NOISE_FIELDS", "design", "design_rules", "designed_gains",
           "designed_noise", "format_design"]

#: The fields each family's design sets, beside ``limit.max_force``, ``limit.rate_limit`` and
#: ``limit.lag`` (the drive's, where it has them).
DESIGNED_FIELDS: Dict[str, Tuple[str, ...]] = {
    "asmc_tde": ("Gamma", "M_const", "Lambda", "K", "boundary_layer"),
    "smc_sac": ("Gamma", "M_const", "Lambda", "K", "boundary_layer"),
    "tde_lqr": ("Q", "R", "M_const"),
    "shaped_pd": ("Kp", "Kd", "Ki"),
}
#: The estimator's process noise densities the design sets.
ESTIMATOR_NOISE_FIELDS: Tuple[str, ...] = ("acceleration_noise", "angular_noise", "force_noise")
_DEFAULTS = {"asmc_tde": SlidingModeConfig.asmc_tde_defaults(), "smc_sac": SlidingModeConfig.smc_sac_defaults(),
             "tde_lqr": TdeLqrConfig(), "shaped_pd": ShapedPdConfig()}
#: Fields written into a scenario's gains only where the design moves them off the default (so
#: that the lab crane's tables are those of Table 1, key for key).
_ONLY_WHEN_CHANGED = ("boundary_layer",)


def _plain(v: Any) -> Any:
    try:
        return [float(x) for x in v]
    except TypeError:
        return float(v)


_IDEAL_LIMIT = ActuatorLimit()


def _limit_table(limit: ActuatorLimit) -> Dict[str, List[float]]:
    """The designed ``limit`` table: the ``ActuatorLimit`` fields that are not the ideal drive's
    default (the C++ ``drive_limit`` fills them from the scenario's actuator)."""
    out: Dict[str, List[float]] = {}
    for k in ("max_force", "rate_limit", "lag"):
        v = [float(x) for x in getattr(limit, k)]
        if v != [float(x) for x in getattr(_IDEAL_LIMIT, k)]:
            out[k] = v
    return out


def design(nominal: CraneParams, T: float = 0.002, actuator: Optional[ActuatorConfig] = None) -> ControllerDesign:
    """The C++ design for a nominal crane, period and drive.

    Parameters
    ----------
    nominal : CraneParams
        The crane the controllers are built for.
    T : float, optional
        Control period [s].
    actuator : ActuatorConfig, optional
        The drive; every controller's ``limit`` is its ``max_force``, ``rate_limit`` and ``lag``
        (the C++ ``drive_limit``: the drive the TDE laws model, docs/controllers.md, "TDE on the
        applied force").

    Returns
    -------
    ControllerDesign
        Configurations per family, the estimator's noise densities and the rules.
    """
    if actuator is None:
        return design_controllers(nominal, T)
    return design_controllers(nominal, T, actuator=actuator)


def designed_gains(nominal: CraneParams, T: float = 0.002,
                   actuator: Optional[ActuatorConfig] = None) -> Dict[str, Dict[str, Any]]:
    """The designed ``[gains.FAMILY]`` tables (plain lists and floats).

    Parameters
    ----------
    nominal, T, actuator
        As in :func:`design`.

    Returns
    -------
    dict
        ``{family: {field: value}}`` for ``asmc_tde``, ``smc_sac``, ``tde_lqr``, ``shaped_pd``.
    """
    d = design(nominal, T, actuator)
    out: Dict[str, Dict[str, Any]] = {}
    for fam, fields in DESIGNED_FIELDS.items():
        cfg, default = getattr(d, fam), _DEFAULTS[fam]
        table = {}
        for k in fields:
            v = _plain(getattr(cfg, k))
            if k in _ONLY_WHEN_CHANGED and v == _plain(getattr(default, k)):
                continue
            table[k] = v
        limit = _limit_table(cfg.limit)
        if limit:
            table["limit"] = limit
        out[fam] = table
    return out


def designed_noise(nominal: CraneParams) -> Dict[str, float]:
    """The estimator's designed process noise densities for a nominal crane.

    Parameters
    ----------
    nominal : CraneParams

    Returns
    -------
    dict
        ``acceleration_noise``, ``angular_noise``, ``force_noise`` (EstimatorConfig fields).
    """
    d = design(nominal)
    return {k: float(getattr(d, k)) for k in ESTIMATOR_NOISE_FIELDS}


def design_rules(nominal: CraneParams, T: float = 0.002,
                 actuator: Optional[ActuatorConfig] = None) -> List[Tuple[str, str, List[float], str]]:
    """Every designed value with its rule: ``(family, field, value, rule)``.

    Parameters
    ----------
    nominal, T, actuator
        As in :func:`design`.

    Returns
    -------
    list of tuple
    """
    return [(r.family, r.field, list(r.value), r.rule) for r in design(nominal, T, actuator).rules]


def _fmt(v: Sequence[float]) -> str:
    return ", ".join(f"{x:.6g}" for x in v)


def format_design(nominal: CraneParams, T: float = 0.002, actuator: Optional[ActuatorConfig] = None) -> str:
    """The design as text: the scales, then per family each gain with the rule behind it.

    Parameters
    ----------
    nominal, T, actuator
        As in :func:`design`.

    Returns
    -------
    str
    """
    d = design(nominal, T, actuator)
    lines = [f"slow swing frequency w = {d.slow_frequency:.6g} rad/s; rho = w / w_lab = {d.frequency_ratio:.6g}; "
             f"mu = min(m_x, m_y) / 25 kg = {d.mass_ratio:.6g}; T = {T:g} s"]
    family = None
    for r in d.rules:
        if r.family != family:
            family = r.family
            lines.append(f"[{family}]")
        lines.append(f"  {r.field} = [{_fmt(r.value)}]")
        lines.append(f"      {r.rule}")
    return "\n".join(lines)
