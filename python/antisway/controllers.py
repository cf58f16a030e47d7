"""Controller names, and building a controller for a scenario.

Names accepted by :func:`antisway.simulate` and ``antisway run --controllers``:

``asmc_tde``
    The paper's controller (eq. 10-12), ``AsmcTde``.
``smc_sac_model``
    The SMC-SAC baseline (eq. 25) with ``f_a`` from the nominal model, ``SmcSac('model')``.
``smc_sac_plain``
    The SMC-SAC baseline with ``f_a = 0``, ``SmcSac('plain')``.
``tde_lqr``
    This project's swing-damping controller (docs/controllers.md, "TDE-LQR"): the TDE inner
    loop of ASMC-TDE with an LQR outer loop on tracking error and swing, ``TdeLqr``.
``zv_pd``, ``zvd_pd``, ``ei_pd``
    The input-shaping baselines of industry (docs/input_shaping.md): the reference through a
    ZV, ZVD or EI shaper designed on the nominal double pendulum's two swing modes, tracked by
    a PID trolley loop with friction and inertia feed-forward, ``ShapedPd``.
``pd``
    The same PID loop on the raw reference (no shaper): what the shapers are measured against.
``zv_asmc_tde``, ``zvd_asmc_tde``, ``ei_asmc_tde``
    The paper's ASMC-TDE fed the shaped reference, ``ShapedAsmcTde``.
``sway_filter``
    The sway filter of a speed-controlled crane as a controller (docs/operator.md): the
    operator's speed, or the automatic reference's velocity, shaped for both swing modes at the
    measured rope length, the measured swing fed back; no gains (the crane and the reference
    limits set it: :func:`antisway.operator.sway_filter_config`), ``SwayFilterController``.
``smc_sac``
    An alias of one of the two readings, :data:`SMC_SAC_ALIAS`. The paper does not say where
    the ``f_a`` of eq. 25 comes from; the alias was decided by measurement: the reading whose
    12 indices (Tables 2-3) lie closer to the paper's baseline rows, by the mean
    ``|log10(ours / paper)|``, over both scenarios (docs/reproduction.md, "Which SMC-SAC";
    reproduce with ``antisway analyze alias``).
"""

from __future__ import annotations

from typing import Dict, Tuple

from antisway._core import AsmcTde, Controller, ShapedAsmcTde, ShapedPd, ShaperConfig, SmcSac, SwayFilterController, TdeLqr
from antisway.operator import sway_filter_config
from antisway.scenario import Scenario

__all__ = ["CONTROLLER_NAMES", "DEFAULT_CONTROLLERS", "SHAPED_CONTROLLERS", "SHAPERS", "SMC_SAC_ALIAS", "family_of",
           "make_controller", "resolve"]

#: The reading ``"smc_sac"`` stands for. Measured (``antisway analyze alias``, default
#: scenarios): mean |log10(ours/paper)| over the 12 baseline indices of Tables 2-3 is 0.169
#: (Scenario 1) and 0.053 (Scenario 2) for the plain reading, 0.288 and 0.362 for the model
#: reading; the plain reading is closer in both.
SMC_SAC_ALIAS = "smc_sac_plain"

#: Every accepted controller name.
#: The input shapers, by the prefix of a shaped controller's name.
SHAPERS: Tuple[str, ...] = ("zv", "zvd", "ei")
#: The input-shaping baselines (PID loop) and ASMC-TDE with a shaped reference.
SHAPED_CONTROLLERS: Tuple[str, ...] = tuple(f"{k}_pd" for k in SHAPERS) + tuple(f"{k}_asmc_tde" for k in SHAPERS)
CONTROLLER_NAMES: Tuple[str, ...] = ("asmc_tde", "smc_sac", "smc_sac_model", "smc_sac_plain", "tde_lqr", "pd"
                                     ) + SHAPED_CONTROLLERS + ("sway_filter",)
#: What ``antisway run`` runs by default: the paper's controller, both baseline readings,
#: this project's swing-damping controller and the best input-shaping baseline (ZVD with the
#: PID loop: docs/input_shaping.md, "Which shaper").
DEFAULT_CONTROLLERS: Tuple[str, ...] = ("asmc_tde", "smc_sac_model", "smc_sac_plain", "tde_lqr", "zvd_pd")

_FAMILY: Dict[str, str] = {"asmc_tde": "asmc_tde", "smc_sac_model": "smc_sac", "smc_sac_plain": "smc_sac",
                           "tde_lqr": "tde_lqr", "pd": "shaped_pd", **{f"{k}_pd": "shaped_pd" for k in SHAPERS},
                           **{f"{k}_asmc_tde": "asmc_tde" for k in SHAPERS}, "sway_filter": "sway_filter"}


def resolve(name: str) -> str:
    """The concrete controller a name stands for (``"smc_sac"`` -> :data:`SMC_SAC_ALIAS`).

    Parameters
    ----------
    name : str
        One of :data:`CONTROLLER_NAMES`.

    Returns
    -------
    str
        ``"asmc_tde"``, ``"smc_sac_model"``, ``"smc_sac_plain"``, ``"tde_lqr"`` or a shaped
        controller (:data:`SHAPED_CONTROLLERS`).

    Raises
    ------
    ValueError
        For an unknown name.
    """
    if name == "smc_sac":
        return SMC_SAC_ALIAS
    if name not in _FAMILY:
        raise ValueError(f"unknown controller {name!r} (known: {', '.join(CONTROLLER_NAMES)})")
    return name


def family_of(controller: str) -> str:
    """The gains family of a controller name (the ``[gains.FAMILY]`` table it reads).

    Parameters
    ----------
    controller : str
        One of :data:`CONTROLLER_NAMES` (``"smc_sac"`` resolves to its reading).

    Returns
    -------
    str
        ``"asmc_tde"``, ``"smc_sac"``, ``"tde_lqr"`` or ``"shaped_pd"``.

    Raises
    ------
    ValueError
        For an unknown name, and for ``"sway_filter"``, which has no gains.
    """
    family = _FAMILY[resolve(controller)]
    if family == "sway_filter":
        raise ValueError("sway_filter has no gains family: the crane and the reference limits set it "
                         "(antisway.operator.sway_filter_config)")
    return family


def make_controller(name: str, scenario: Scenario) -> Controller:
    """Build a named controller with a scenario's gains, period and nominal plant.

    Parameters
    ----------
    name : str
        One of :data:`CONTROLLER_NAMES`.
    scenario : Scenario
        Supplies ``controller_config()``.

    Returns
    -------
    Controller
        A fresh ``AsmcTde``, ``SmcSac``, ``TdeLqr``, ``ShapedPd`` or ``ShapedAsmcTde`` (the
        shaper's kind from the name's prefix, its design from the scenario's nominal plant), or
        ``SwayFilterController``.
    """
    concrete = resolve(name)
    if concrete == "sway_filter":
        return SwayFilterController(sway_filter_config(scenario))
    cfg = scenario.controller_config(_FAMILY[concrete])
    if concrete == "asmc_tde":
        return AsmcTde(cfg)
    if concrete == "tde_lqr":
        return TdeLqr(cfg)
    if concrete == "pd":
        return ShapedPd(cfg.replace(shaper=cfg.shaper.replace(kind="none")))
    if concrete in SHAPED_CONTROLLERS:
        kind, loop = concrete.split("_", 1)
        if loop == "pd":
            return ShapedPd(cfg.replace(shaper=cfg.shaper.replace(kind=kind)))
        return ShapedAsmcTde(cfg, ShaperConfig(kind=kind))
    return SmcSac("model" if concrete == "smc_sac_model" else "plain", cfg)
