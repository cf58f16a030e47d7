"""Measurements behind docs/reproduction.md and docs/beyond.md: the ``smc_sac`` alias decision,
the sweeps over what the paper leaves out (swing and trolley damping, friction, noise level and
seed), and a grid over ASMC-TDE's gains (does any gain set of the paper's form remove the
residual swing?).

Every function runs full scenarios (about 0.2 s each) and returns plain data;
``antisway analyze alias`` and ``antisway analyze sweep`` print it.
"""

from __future__ import annotations

import itertools
from typing import Any, Callable, Dict, List, Optional, Sequence, Tuple

import numpy as np

from antisway._core import CraneParams, Disturbance
from antisway.analysis import summary_run
from antisway.batch import simulate_many
from antisway.controllers import DEFAULT_CONTROLLERS, family_of
from antisway.experiments.paper import TABLES, log_distance
from antisway.presets import scenario1, scenario2
from antisway.scenario import Scenario
from antisway.simulation import simulate

__all__ = ["GAIN_GRID", "SWEEPS", "alias_distances", "choose_alias", "gain_grid", "sweep", "sweep_scenario"]

_READINGS = ("smc_sac_model", "smc_sac_plain")


def alias_distances(scenarios: Optional[Sequence[Scenario]] = None) -> Dict[str, Dict[str, float]]:
    """Distance of each SMC-SAC reading's 12 indices to the paper's baseline rows.

    Parameters
    ----------
    scenarios : sequence of Scenario, optional
        Default: the two presets (the paper does not say which scenario Tables 2-3 belong to).

    Returns
    -------
    dict
        ``[scenario name][reading] -> mean |log10(ours / paper)|`` over the 12 indices.
    """
    scs = list(scenarios) if scenarios is not None else [scenario1(), scenario2()]
    out: Dict[str, Dict[str, float]] = {}
    for sc in scs:
        out[sc.name] = {r: log_distance(simulate(sc, r).metrics().index_table(), TABLES["smc_sac"]) for r in _READINGS}
    return out


def choose_alias(distances: Dict[str, Dict[str, float]]) -> str:
    """The reading with the smaller distance averaged over the scenarios.

    Parameters
    ----------
    distances : dict
        From :func:`alias_distances`.

    Returns
    -------
    str
        ``"smc_sac_model"`` or ``"smc_sac_plain"``.
    """
    mean = {r: float(np.mean([d[r] for d in distances.values()])) for r in _READINGS}
    return min(_READINGS, key=lambda r: mean[r])


def _both(sc: Scenario, **kw: float) -> Scenario:
    return sc.replace(plant=sc.plant.replace(**kw), nominal=sc.nominal.replace(**kw))


def _damping(sc: Scenario, v: float) -> Scenario:
    return _both(sc, d_1=v, d_2=v, d_3=v, d_4=v)


def _trolley_damping(sc: Scenario, v: float) -> Scenario:
    return _both(sc, d_x=v, d_y=v)


def _friction(sc: Scenario, v: float) -> Scenario:
    d = CraneParams()
    return _both(sc, f_rx=v * d.f_rx, f_ry=v * d.f_ry, k_rx=v * d.k_rx, k_ry=v * d.k_ry)


def _noise(sc: Scenario, v: float) -> Scenario:
    d = sc.disturbance
    if d.kind == "white_noise":
        return sc.replace(disturbance=Disturbance.white_noise(v * np.asarray(d.stddev), sc.seed))
    if d.kind == "harmonic":
        return sc.replace(disturbance=Disturbance.harmonic(v * np.asarray(d.amplitude), d.omega, d.phase))
    raise ValueError(f"the noise sweep scales a harmonic or white-noise disturbance, not {d.kind!r}")


def _seed(sc: Scenario, v: float) -> Scenario:
    return sc.replace(seed=int(v))


#: Sweep name -> (description, default values, how a value changes the scenario).
SWEEPS: Dict[str, Tuple[str, Tuple[float, ...], Callable[[Scenario, float], Scenario]]] = {
    "damping": ("swing air resistance d_1 = d_2 = d_3 = d_4 [N m s/rad] (plant and nominal)",
                (0.0, 0.05, 0.2, 0.5, 1.0), _damping),
    "trolley_damping": ("trolley air resistance d_x = d_y [N s/m] (plant and nominal)",
                        (0.0, 5.0, 20.0), _trolley_damping),
    "friction": ("friction scale: f_r and k_r of eq. 1 times the value (default 4.4 N, 0.5 N s^2/m^2)",
                 (0.0, 0.5, 1.0, 2.0), _friction),
    "noise": ("disturbance level: white-noise stddev (or harmonic amplitude) times the value",
              (0.0, 0.25, 0.5, 1.0, 2.0), _noise),
    "seed": ("seed of the white noise", (2026, 1, 2, 3, 4), _seed),
}


def sweep_scenario(kind: str, value: float, scenario: Scenario) -> Scenario:
    """The scenario of one sweep point.

    Parameters
    ----------
    kind : str
        A key of :data:`SWEEPS`.
    value : float
        The swept value.
    scenario : Scenario
        The base scenario.

    Returns
    -------
    Scenario
        The changed scenario.
    """
    if kind not in SWEEPS:
        raise ValueError(f"unknown sweep {kind!r} (known: {', '.join(SWEEPS)})")
    fn: Callable[[Scenario, float], Scenario] = SWEEPS[kind][2]
    return fn(scenario, value)


def sweep(
    kind: str,
    values: Optional[Sequence[float]] = None,
    scenario: Optional[Scenario] = None,
    controllers: Sequence[str] = DEFAULT_CONTROLLERS,
) -> List[Dict[str, Any]]:
    """Run every controller at every value of one sweep.

    Parameters
    ----------
    kind : str
        A key of :data:`SWEEPS`.
    values : sequence of float, optional
        The values (default: the sweep's own).
    scenario : Scenario, optional
        The base scenario (default Scenario 1; Scenario 2 for the noise and seed sweeps).
    controllers : sequence of str, optional
        Controller names.

    Returns
    -------
    list of dict
        One row per (value, controller): ``sweep``, ``value``, ``controller``, ``message``,
        ``indices`` (the 12), ``distance_to_paper``, ``max_tracking_error_m``,
        ``residual_tracking_error_m``, ``max_hook_swing_rad``, ``max_payload_swing_rad``,
        ``residual_payload_swing_rad``, ``chattering_N_per_s``, ``condition_fraction``.
    """
    if kind not in SWEEPS:
        raise ValueError(f"unknown sweep {kind!r} (known: {', '.join(SWEEPS)})")
    base = scenario if scenario is not None else (scenario2() if kind in ("noise", "seed") else scenario1())
    vals = list(values) if values is not None else list(SWEEPS[kind][1])
    rows: List[Dict[str, Any]] = []
    for v in vals:
        sc = sweep_scenario(kind, v, base)
        for c in controllers:
            r = simulate(sc, c)
            m = r.metrics()
            cond = r.stability_condition()
            row = "asmc_tde" if r.controller_kind == "asmc_tde" else "smc_sac"
            rows.append({
                "sweep": kind, "value": v, "scenario": base.name, "controller": c, "message": r.message,
                "indices": m.index_table(),
                "distance_to_paper": log_distance(m.index_table(), TABLES[row]),
                "max_tracking_error_m": list(m.max_tracking_error_m),
                "residual_tracking_error_m": list(m.residual_tracking_error_m),
                "max_hook_swing_rad": m.max_hook_swing_rad,
                "max_payload_swing_rad": m.max_payload_swing_rad,
                "residual_payload_swing_rad": m.residual_payload_swing_rad,
                "chattering_N_per_s": list(m.chattering_N_per_s),
                "condition_fraction": None if cond is None else cond.fraction,
            })
    return rows


#: The ASMC-TDE gain grid of :func:`gain_grid`: the same value on both axes, Table 1's M_const.
GAIN_GRID: Dict[str, Tuple[float, ...]] = {"Gamma": (3.0, 12.0, 30.0, 60.0), "Lambda": (0.5, 1.5, 5.0, 10.0),
                               "K": (1.0, 5.0, 20.0, 50.0)}


def gain_grid(
    scenario: Optional[Scenario] = None,
    grid: Optional[Dict[str, Sequence[float]]] = None,
    controller: str = "asmc_tde",
    workers: Optional[int] = None,
) -> List[Dict[str, Any]]:
    """Run a controller of the paper's form over a grid of ``Gamma``, ``Lambda`` and ``K``.

    Parameters
    ----------
    scenario : Scenario, optional
        Default Scenario 1.
    grid : dict, optional
        ``{"Gamma": values, "Lambda": values, "K": values}``, each value used on both axes
        (default :data:`GAIN_GRID`, 64 gain sets).
    controller : str, optional
        ``"asmc_tde"`` (default) or an SMC-SAC reading.
    workers : int, optional
        Threads for :func:`antisway.batch.simulate_many` (default one per core).

    Returns
    -------
    list of dict
        Per gain set: ``Gamma``, ``Lambda``, ``K`` and the :func:`antisway.analysis.run_summary`
        row of the run.
    """
    base = scenario if scenario is not None else scenario1()
    g = grid or GAIN_GRID
    fam = family_of(controller)
    combos = list(itertools.product(g["Gamma"], g["Lambda"], g["K"]))
    scs = [base.replace(gains={**base.gains, fam: {**base.gains[fam], "Gamma": [G, G], "Lambda": [L, L],
                                                   "K": [K, K]}}) for G, L, K in combos]
    rows = simulate_many(scs, controller, max_workers=workers, run=summary_run)
    return [{"Gamma": G, "Lambda": L, "K": K, **r} for (G, L, K), r in zip(combos, rows)]
