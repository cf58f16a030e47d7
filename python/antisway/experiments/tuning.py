"""Gain tuning by CMA-ES: search a controller's gains for the smallest stated cost.

The cost of a gain set is a sum over scenarios (default Scenarios 1 and 2, 50 s each)::

    J = sum_s [ ITAE_trolley + w_h ITAE_hook + w_p ITAE_payload
                + P_F sum_axis max(0, peak|F_axis| / F_limit,axis - 1)
                + P_C sum_axis max(0, chattering_axis / C_limit,axis - 1) ]   (if a C limit is set)

with a diverged (or faulted) run costing ``diverged_cost`` instead. The ITAE of the hook and
payload angles weighs late swing most: it is the residual swing the search is asked to remove.
``F_limit`` is the scenario's drive limit (``actuator.max_force``) where it has one, else
:data:`FORCE_LIMIT_FACTOR` times the peak force of the start on that axis.

The search runs in log10 space inside bounds that follow the crane's scale
(:func:`search_space`): :data:`SPACES` states them for the lab crane (Table 1), and on any
other crane each bound moves with the designed gain (:func:`antisway.design.designed_gains`)
by the ratio of the crane's designed value to the lab's. It is seeded, starts from the
scenario's gains of the controller's family (Table 1, the designed ones, or those given), with the
``cmaes`` package's CMA-ES. ``budget`` is the number of gain sets evaluated (the starting point
included); each evaluation runs every scenario. A generation's runs go through
:func:`antisway.batch.simulate_many` together, on any :class:`concurrent.futures.Executor`
(:func:`antisway._executor.executor_scope`).
The result is the same for every executor: the runs are deterministic and come back in order.

Families and what is searched:

``asmc_tde``, ``smc_sac`` (the paper's structure, eq. 10 and 25)
    ``Gamma``, ``Lambda``, ``K``, ``M_const`` (2 each, 8 in all).
``tde_lqr``
    The six ``Q`` weights and ``M_const`` (8 in all). ``R`` stays 1: the LQR gain depends on
    ``Q / R`` only, so searching both would add a direction that changes nothing.
``shaped_pd`` (``pd`` and the shaped PD loops, ``zv_pd``, ``zvd_pd``, ...)
    ``Kp``, ``Kd`` and, where the design gives an integral gain, ``Ki``, each within a factor
    :data:`SHAPED_PD_SPAN` of its designed value. The shaped ASMC-TDE loops read the
    ``asmc_tde`` gains and search them.
"""

from __future__ import annotations

import dataclasses
import logging
import math
import time
from concurrent.futures import Executor
from dataclasses import dataclass, field
from typing import TYPE_CHECKING, Any, Callable, Dict, List, Optional, Sequence, Union

import numpy as np

from antisway._executor import executor_scope, workers_of
from antisway._progress import ProgressCallback, track
from antisway.analysis import summary_run
from antisway.batch import simulate_many
from antisway.controllers import family_of
from antisway.experiments.tuning_cost import FORCE_LIMIT_FACTOR, CostSpec, force_limit_of
from antisway.experiments.tuning_space import SHAPED_PD_SPAN, SPACES, Param, _gains, default_population, search_space
from antisway.io import PathLike, dumps_toml
from antisway.presets import PRESETS
from antisway.scenario import Scenario
from antisway.scenario_file import get_scenario
from antisway.simulation import check_logs_budget

if TYPE_CHECKING:  # pragma: no cover - third-party types only
    import pandas

__all__ = ["CostSpec", "FORCE_LIMIT_FACTOR", "Param", "SHAPED_PD_SPAN", "SPACES", "TuningResult", "default_population",
           "family_of", "force_limit_of", "search_space", "tune"]

log = logging.getLogger(__name__)


_KEEP = ("completed", "faulty_samples", "trolley_ITAE", "hook_ITAE", "payload_ITAE", "settled_hook_rad",
         "settled_payload_rad", "residual_payload_rad", "final_error_m", "transport_error_m", "peak_force_x_N",
         "peak_force_y_N", "chattering_x_N_per_s", "chattering_y_N_per_s")


@dataclass
class TuningResult:
    """What :func:`tune` found.

    Attributes
    ----------
    controller, family : str
        The controller tuned and its gains family.
    scenarios : list of Scenario
        The scenarios of the cost (with their original gains).
    cost : CostSpec
        The cost.
    space : list of Param
        What was searched.
    start_gains, best_gains : dict
        The family's gains at the start and of the best evaluation (complete dicts).
    start_cost, best_cost : float
        Their costs.
    best_evaluation : int
        Index of the best evaluation (0 = the start).
    history : list of dict
        Per evaluation: ``evaluation``, ``generation`` (-1 for the start), ``cost``, the searched
        values by label, and per scenario ``<scenario>.<metric>`` for the summary metrics kept.
    budget, seed : int
        The settings.
    wall_time_s : float
        Time the search took [s].
    command : str
        The command line, when run from the CLI.
    """

    controller: str
    family: str
    scenarios: List[Scenario]
    cost: CostSpec
    space: List[Param]
    start_gains: Dict[str, Any]
    best_gains: Dict[str, Any]
    start_cost: float
    best_cost: float
    best_evaluation: int
    history: List[Dict[str, Any]] = field(default_factory=list)
    budget: int = 0
    seed: int = 0
    wall_time_s: float = 0.0
    command: str = ""

    def tuned_gains(self) -> Dict[str, Any]:
        """Only the searched fields of the best gains.

        Returns
        -------
        dict
            Field name to value (vectors as lists).
        """
        keys = []
        for p in self.space:
            if p.key not in keys:
                keys.append(p.key)
        return {k: [float(v) for v in self.best_gains[k]] for k in keys}

    def history_frame(self) -> "pandas.DataFrame":
        """The history as a DataFrame.

        Returns
        -------
        pandas.DataFrame
            One row per evaluation.
        """
        import pandas as pd

        return pd.DataFrame.from_records(self.history)

    def best_rows(self) -> Dict[str, Dict[str, Any]]:
        """Per scenario, the kept summary metrics of the best evaluation.

        Returns
        -------
        dict
            Scenario name to ``{metric: value}``.
        """
        h = self.history[self.best_evaluation]
        return {s.name: {k: h[f"{s.name}.{k}"] for k in _KEEP} for s in self.scenarios}

    def to_toml(self) -> str:
        """A scenario file with the best gains, which ``antisway run`` accepts.

        The first scenario is the base (``base = "scenario1"`` for a preset, else the whole
        scenario). ``antisway run FILE`` runs it with the tuned gains;
        ``antisway run scenario2 --gains FILE`` applies them to another scenario.

        Returns
        -------
        str
            TOML text.
        """
        first = self.scenarios[0]
        head = ["antisway tune: the best gains found (docs/beyond.md, 'Gain tuning')"]
        if self.command:
            head.append(f"command: {self.command}")
        head += [f"controller {self.controller} (family {self.family}); scenarios: "
                 + ", ".join(s.name for s in self.scenarios),
                 f"cost: {self.cost.describe()}",
                 f"best cost {self.best_cost:.6g} at evaluation {self.best_evaluation} of "
                 f"{len(self.history)} (start {self.start_cost:.6g}); seed {self.seed}",
                 "searched in log10 space: " + ", ".join(f"{p.label} in [{p.lo:g}, {p.hi:g}]" for p in self.space)]
        for name, row in self.best_rows().items():
            head.append(f"{name}: settled hook / payload swing {row['settled_hook_rad']:.3g} / "
                        f"{row['settled_payload_rad']:.3g} rad, residual payload {row['residual_payload_rad']:.3g} "
                        f"rad, peak F {row['peak_force_x_N']:.3g} / {row['peak_force_y_N']:.3g} N, chattering "
                        f"{row['chattering_x_N_per_s']:.4g} / {row['chattering_y_N_per_s']:.4g} N/s")
        preset = next((k for k, f in PRESETS.items() if f() == first), None)
        gains = self.tuned_gains()
        if preset is not None:
            return dumps_toml({"base": preset, "name": f"{preset}_tuned_{self.controller}",
                               "gains": {self.family: gains}}, comments=head)
        sc = first.replace(gains={**first.gains, self.family: {**first.gains[self.family], **gains}})
        return dumps_toml({}, comments=head) + sc.to_toml()

    def to_dict(self) -> Dict[str, Any]:
        """Summary as plain data (no history).

        Returns
        -------
        dict
            Controller, family, scenarios, cost formula, space, start and best gains and costs,
            the best evaluation's metrics, budget, seed, wall time.
        """
        return {"controller": self.controller, "family": self.family,
                "scenarios": [s.name for s in self.scenarios], "cost": self.cost.describe(),
                "space": [{"param": p.label, "lo": p.lo, "hi": p.hi} for p in self.space],
                "start_gains": self.start_gains, "best_gains": self.best_gains, "tuned": self.tuned_gains(),
                "start_cost": self.start_cost, "best_cost": self.best_cost, "best_evaluation": self.best_evaluation,
                "evaluations": len(self.history), "start_rows": self._rows(0), "best_rows": self.best_rows(),
                "budget": self.budget, "seed": self.seed, "wall_time_s": self.wall_time_s, "command": self.command}

    def _rows(self, k: int) -> Dict[str, Dict[str, Any]]:
        h = self.history[k]
        return {s.name: {m: h[f"{s.name}.{m}"] for m in _KEEP} for s in self.scenarios}


def tune(controller: str, scenarios: Sequence[Union[Scenario, PathLike]] = ("scenario1", "scenario2"),
         budget: int = 100, seed: int = 0, cost: Optional[CostSpec] = None, executor: Optional[Executor] = None,
         workers: Optional[int] = None, progress: Optional[ProgressCallback] = None, sigma0: float = 0.3,
         population_size: Optional[int] = None) -> TuningResult:
    """Search a controller's gains by CMA-ES for the smallest cost over a set of scenarios.

    Parameters
    ----------
    controller : str
        ``asmc_tde``, ``tde_lqr``, ``smc_sac``, ``smc_sac_model`` or ``smc_sac_plain``.
    scenarios : sequence, optional
        Scenarios, preset names or scenario files (default Scenarios 1 and 2). The search starts
        from the first one's gains of the controller's family.
    budget : int, optional
        Number of gain sets evaluated, the starting point included (>= 1).
    seed : int, optional
        Seed of the search (the runs themselves are deterministic).
    cost : CostSpec, optional
        The cost (default ``CostSpec()``).
    executor : concurrent.futures.Executor, optional
        Where the runs go (left running). Default: a local process pool of ``workers``.
    workers : int, optional
        Size of the default pool (default ``os.cpu_count()``); 1 runs in this process.
    progress : ProgressCallback, optional
        ``progress(done, budget)`` in evaluations, after the start and after each generation.
        Messages go to the module's logger; a progress bar is drawn when the application shows
        progress.
    sigma0 : float, optional
        Initial step of CMA-ES in log10 units (0.3 = a factor of 2).
    population_size : int, optional
        Gain sets per generation (default: CMA-ES's, 4 + 3 ln(dimension) = 10 for 8).

    Returns
    -------
    TuningResult
        The best gains, their cost and the whole history.
    """
    from cmaes import CMA  # imported when tuning: the package does not need it otherwise

    _check_search_arguments(budget, sigma0, population_size)
    search = _Search(controller, scenarios, cost or CostSpec())
    opt = CMA(mean=search.x0, sigma=sigma0, bounds=search.bounds, seed=seed, population_size=population_size)
    with executor_scope(executor, workers, processes=True, owner="tune") as ex, \
            track(budget, f"tuning {controller}", "evaluations", progress) as advance:
        search.run(ex, opt, budget, seed, advance)
    return search.result(budget, seed)


def _check_search_arguments(budget: int, sigma0: float, population_size: Optional[int]) -> None:
    if isinstance(budget, bool) or not isinstance(budget, int) or budget < 1:
        raise ValueError(f"tune: budget must be an integer >= 1, got {budget!r}")
    if not (isinstance(sigma0, (int, float)) and math.isfinite(sigma0) and sigma0 > 0):
        raise ValueError(f"tune: sigma0 must be a number > 0 and finite, got {sigma0!r}")
    if population_size is not None and (isinstance(population_size, bool) or not isinstance(population_size, int)
                                        or population_size < 4):
        raise ValueError(f"tune: population_size must be an integer >= 4 (below, CMA-ES's recombination weights "
                         f"divide by zero), got {population_size!r}")


class _Search:
    """One CMA-ES search of a family's gains: the scenarios, the start, and every evaluation so far."""

    def __init__(self, controller: str, scenarios: Sequence[Union[Scenario, PathLike]], spec: CostSpec) -> None:
        self.controller, self.fam, self.spec = controller, family_of(controller), spec
        self.scs = [get_scenario(s) for s in scenarios]
        if not self.scs:
            raise ValueError("tune: no scenario")
        self.names = [s.name for s in self.scs]
        if len(set(self.names)) != len(self.names):
            raise ValueError(f"tune: two scenarios have the same name ({', '.join(self.names)})")
        self.space = search_space(self.fam, self.scs[0])
        self.start = dict(self.scs[0].gains[self.fam])
        self.x0 = np.array([math.log10(min(max(float(self.start[p.key][p.index]), p.lo), p.hi)) for p in self.space])
        self.bounds = np.array([[math.log10(p.lo), math.log10(p.hi)] for p in self.space])
        self.history: List[Dict[str, Any]] = []
        self.evaluated: List[Dict[str, Any]] = []  # the gains of each evaluation, exactly as run
        self.t0 = time.perf_counter()

    def evaluate(self, ex: Executor, xs: List[np.ndarray], generation: int,
                 exact: Optional[List[Dict[str, Any]]] = None) -> List[float]:
        """Run every scenario with each gain set (``exact``, else the points ``xs``); their costs."""
        gains = exact if exact is not None else [_gains(self.fam, self.start, self.space, x) for x in xs]
        self.evaluated.extend(gains)
        items = [s.replace(gains={**s.gains, self.fam: g}) for g in gains for s in self.scs]
        rows = simulate_many(items, self.controller, executor=ex, run=summary_run)
        if self.spec.force_limit is None:  # the start's run, the first evaluated, gives it
            self.spec = dataclasses.replace(self.spec, force_limit=force_limit_of(self.scs[0], rows[0]))
            log.info(f"force limit of the cost: {self.spec.force_limit[0]:.4g} / {self.spec.force_limit[1]:.4g} N")
        return [self._record(g, rows[k * len(self.scs):(k + 1) * len(self.scs)], generation)
                for k, g in enumerate(gains)]

    def _record(self, g: Dict[str, Any], rows: List[Dict[str, Any]], generation: int) -> float:
        """One evaluation's history record (cost per scenario, kept measures, the gains); its cost."""
        rec: Dict[str, Any] = {"evaluation": len(self.history), "generation": generation}
        total = 0.0
        for s, row in zip(self.scs, rows):
            terms = self.spec.scenario_cost(row)
            total += terms["total"]
            rec[f"{s.name}.cost"] = terms["total"]
            for m in _KEEP:
                rec[f"{s.name}.{m}"] = row[m]
        rec["cost"] = total
        for p in self.space:
            rec[p.label] = float(g[p.key][p.index])
        self.history.append(rec)
        return total

    def run(self, ex: Executor, opt: Any, budget: int, seed: int, advance: Callable[..., None]) -> None:
        """The start, then generations until the budget is spent or CMA-ES has converged."""
        log.info(f"tuning {self.controller} (family {self.fam}): {len(self.space)} gains in log10 space, budget "
                 f"{budget} evaluations x {len(self.scs)} scenarios ({', '.join(self.names)}), population "
                 f"{opt.population_size}, seed {seed}")
        if budget < 1 + opt.population_size:  # allowed (budget 1 = the start itself), but said
            log.warning(f"budget {budget} is below one generation (1 + population {opt.population_size}): the start "
                        f"and {budget - 1} draws around it are evaluated, CMA-ES never adapts")
        # a generation's runs, one log per worker in flight: checked before the first run
        check_logs_budget(self.scs * opt.population_size, workers_of(ex), "tune")
        self.evaluate(ex, [self.x0], -1, exact=[_plain(self.start)])  # the start exactly as given (no log10 round trip)
        log.info(f"start (the scenario's gains): cost {self.history[0]['cost']:.6g}")
        advance(1, note=f"best cost {self.history[0]['cost']:.6g}")
        while len(self.history) < budget and self._generation(ex, opt, budget, advance):
            pass

    def _generation(self, ex: Executor, opt: Any, budget: int, advance: Callable[..., None]) -> bool:
        """One generation (the last one partial, evaluated and not told); whether to go on."""
        left = budget - len(self.history)
        xs = [opt.ask() for _ in range(opt.population_size)]
        if left < opt.population_size:
            self.evaluate(ex, xs[:left], opt.generation)
            advance(left, note=f"best cost {min(h['cost'] for h in self.history):.6g}")
            return False
        costs = self.evaluate(ex, xs, opt.generation)
        opt.tell(list(zip(xs, costs)))
        best = min(h["cost"] for h in self.history)
        log.debug(f"generation {opt.generation}: {len(self.history)}/{budget} evaluations, best cost {best:.6g} "
                  f"(this generation {min(costs):.6g}), {time.perf_counter() - self.t0:.1f} s")
        advance(len(xs), note=f"best cost {best:.6g}")
        if opt.should_stop():
            log.info("CMA-ES converged (should_stop); stopping before the budget")
            return False
        return True

    def result(self, budget: int, seed: int) -> TuningResult:
        history = self.history
        k_best = int(np.argmin([h["cost"] for h in history]))
        return TuningResult(
            controller=self.controller, family=self.fam, scenarios=self.scs, cost=self.spec, space=list(self.space),
            start_gains=_plain(self.start), best_gains=_plain(self.evaluated[k_best]),
            start_cost=float(history[0]["cost"]), best_cost=float(history[k_best]["cost"]), best_evaluation=k_best,
            history=history, budget=budget, seed=seed, wall_time_s=time.perf_counter() - self.t0)


def _plain(g: Dict[str, Any]) -> Dict[str, Any]:
    out: Dict[str, Any] = {}
    for k, v in g.items():
        if isinstance(v, (list, tuple, np.ndarray)):
            out[k] = [float(x) for x in v]
        elif isinstance(v, (np.floating,)):
            out[k] = float(v)
        else:
            out[k] = v
    return out
