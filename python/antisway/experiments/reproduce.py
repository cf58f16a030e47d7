"""``antisway run``: run a scenario with each controller, evaluate the runs, write every file.

The three steps are separate so that each is usable alone: :func:`run_controllers` simulates,
:func:`evaluate_run` checks the claims and targets (and measures the swing decay, which runs two
more simulations), :func:`write_run` renders and writes what was computed.
"""

from __future__ import annotations

import logging
import os
import time
from dataclasses import dataclass
from typing import Dict, List, Mapping, Optional, Sequence

from antisway._progress import ProgressCallback, track
from antisway.analysis import ClosedLoopAnalysis, closed_loop_analysis
from antisway.experiments.claims import ClaimCheck, evaluate_claims
from antisway.experiments.cycle_time import DEFAULT_PERIODS_MS, cycle_time_sweep, section_5_1_claim
from antisway.experiments.report import details_document, metrics_document, render_report
from antisway.experiments.targets import TargetCheck, evaluate_targets
from antisway.io import PathLike, atomic_write_text, write_json
from antisway.loop import plot_loop
from antisway.metrics import SETTLE_BAND_M
from antisway.plotting import FIGURES, plot_results, save_figure
from antisway.presets import PRESETS
from antisway.result import SimulationResult
from antisway.scenario import Scenario
from antisway.simulation import check_log_budget, simulate

__all__ = ["RunEvaluation", "evaluate_run", "is_paper_scenario", "run_controllers", "save_series", "write_run"]

log = logging.getLogger(__name__)


def run_controllers(scenario: Scenario, controllers: Sequence[str],
                    progress: Optional[ProgressCallback] = None) -> Dict[str, SimulationResult]:
    """Run a scenario with each controller, one after the other.

    Parameters
    ----------
    scenario : Scenario
        The scenario.
    controllers : sequence of str
        Controller names; the results are keyed by them, in this order.
    progress : ProgressCallback, optional
        ``progress(done, total)`` after each run.

    Returns
    -------
    dict of str to SimulationResult
        The runs.

    Raises
    ------
    ValueError
        The logs of all the runs together exceed the memory budget
        (:func:`antisway.simulation.check_log_budget`); checked before the first run.
    """
    check_log_budget(scenario, len(controllers))
    results: Dict[str, SimulationResult] = {}
    with track(len(controllers), f"run {scenario.name}", "runs", progress) as advance:
        for k, name in enumerate(controllers, 1):
            t0 = time.perf_counter()
            r = simulate(scenario, name)
            results[name] = r
            log.info(f"[{k}/{len(controllers)}] {name}: {r.samples} samples in {time.perf_counter() - t0:.2f} s "
                     f"({r.message})")
            advance()
    return results


def is_paper_scenario(scenario: Scenario) -> bool:
    """Whether the scenario is one the paper ran: Scenario 1 or 2 exactly as the presets build it.

    Parameters
    ----------
    scenario : Scenario
        The scenario.

    Returns
    -------
    bool
        True when its TOML form equals that of the preset of its name (gains included).
    """
    return scenario.name in PRESETS and scenario.to_toml() == PRESETS[scenario.name]().to_toml()


@dataclass(frozen=True)
class RunEvaluation:
    """The claim checks of a set of runs, and the TDE-LQR targets and eigenvalues when it ran.

    Attributes
    ----------
    claims : list of ClaimCheck
        From :func:`~antisway.experiments.claims.evaluate_claims`.
    targets : list of TargetCheck or None
        From :func:`~antisway.experiments.targets.evaluate_targets`; None without a ``tde_lqr``
        run.
    closed_loop : ClosedLoopAnalysis or None
        The eigenvalues and the measured swing decay; None without a ``tde_lqr`` run.
    """

    claims: List[ClaimCheck]
    targets: Optional[List[TargetCheck]] = None
    closed_loop: Optional[ClosedLoopAnalysis] = None


def evaluate_run(scenario: Scenario, results: Dict[str, SimulationResult]) -> RunEvaluation:
    """Check the claims, and with a ``tde_lqr`` run the targets of the swing-damping controller.

    Parameters
    ----------
    scenario : Scenario
        The scenario run.
    results : dict of str to SimulationResult
        The runs by name.

    Returns
    -------
    RunEvaluation
        The checks: the claims only for a paper scenario (:func:`is_paper_scenario`). With ``tde_lqr`` among the runs, the closed-loop eigenvalues include the
        swing decay measured on the full loop for ``asmc_tde`` and ``tde_lqr`` (one extra run of
        each that was run).
    """
    # The claims C1-C15 are the paper's about its two scenarios: for any other scenario they are
    # not applicable (an empty list; the report says so).
    claims = evaluate_claims(results) if is_paper_scenario(scenario) else []
    if claims and "asmc_tde" in results:  # section 5.1: the same scenario across control periods
        swept = [c for c in ("asmc_tde", "tde_lqr") if c in results]
        claims.append(section_5_1_claim(cycle_time_sweep(scenario, swept, DEFAULT_PERIODS_MS)))
    if "tde_lqr" not in results:
        return RunEvaluation(claims)
    closed_loop = closed_loop_analysis(scenario, measure=[c for c in ("asmc_tde", "tde_lqr") if c in results])
    return RunEvaluation(claims, evaluate_targets(scenario, results, closed_loop=closed_loop), closed_loop)


def _figure_names(scenario: Scenario, results: Mapping[str, SimulationResult]) -> List[str]:
    """The figures of a run: disturbance for white noise, hoist for a run with a hoist."""
    hoisting = any(r.hoisting for r in results.values())
    return [f for f in FIGURES if (f != "disturbance" or scenario.disturbance.kind == "white_noise") and
            (f != "hoist" or hoisting)]


def write_run(out: PathLike, scenario: Scenario, results: Dict[str, SimulationResult], evaluation: RunEvaluation,
              command: str, figures: bool = True, settle_band: float = SETTLE_BAND_M) -> List[str]:
    """Write ``metrics.json``, ``details.json``, ``scenario.toml``, the figures and ``report.md``.

    Parameters
    ----------
    out : str or os.PathLike
        The folder (created).
    scenario : Scenario
        The scenario run.
    results : dict of str to SimulationResult
        The runs by name.
    evaluation : RunEvaluation
        From :func:`evaluate_run`.
    command : str
        The command line, quoted in the report.
    figures : bool, optional
        Also draw and write the PNG figures (the disturbance only for white noise).
    settle_band : float, optional
        Band around the goal of the settle time [m] (``--settle-band``).

    Returns
    -------
    list of str
        The file names written, in order.
    """
    d = os.fspath(out)
    os.makedirs(d, exist_ok=True)
    ev = evaluation
    write_json(os.path.join(d, "metrics.json"), metrics_document(scenario.name, results, settle_band))
    write_json(os.path.join(d, "details.json"),
               details_document(scenario, results, ev.claims, ev.targets, ev.closed_loop, settle_band))
    atomic_write_text(os.path.join(d, "scenario.toml"), scenario.to_toml())
    names = ["metrics.json", "details.json", "scenario.toml"]
    log.info("wrote metrics.json, details.json, scenario.toml")
    written: Dict[str, str] = {}
    if figures:
        which = _figure_names(scenario, results)
        for k, f in enumerate(which, 1):
            fig = plot_results(results, which=[f])[f]
            fn = f"{f}.png"
            save_figure(fig, os.path.join(d, fn))
            written[f] = fn
            names.append(fn)
            log.info(f"figure {k}/{len(which)}: {fn}")
        if "tde_lqr" in results:
            try:
                save_figure(plot_loop(scenario), os.path.join(d, "loop.png"))
            except ImportError as exc:  # python-control is optional
                log.info(f"no loop.png: {exc}")
            else:
                written["loop"] = "loop.png"
                names.append("loop.png")
                log.info("figure: loop.png (Bode and Nyquist of the TDE-LQR loop)")
    atomic_write_text(os.path.join(d, "report.md"),
                      render_report(scenario, results, ev.claims, written, command, ev.targets, ev.closed_loop,
                                    settle_band))
    names.append("report.md")
    log.info("wrote report.md")
    return names


def save_series(out: PathLike, results: Dict[str, SimulationResult], parquet: Optional[bool] = None) -> List[str]:
    """Keep every run's time series beside ``metrics.json``: ``CONTROLLER.npz`` (read back by
    :func:`antisway.load_result`) and, with pyarrow, ``CONTROLLER.parquet`` (:meth:`to_pandas`).

    Parameters
    ----------
    out : str or os.PathLike
        The run folder (created).
    results : dict of str to SimulationResult
        The runs by name.
    parquet : bool, optional
        Also write Parquet; default: when pyarrow is installed.

    Returns
    -------
    list of str
        The file names written.
    """
    d = os.fspath(out)
    os.makedirs(d, exist_ok=True)
    if parquet is None:
        try:
            import pyarrow  # noqa: F401
            parquet = True
        except ImportError:
            parquet = False
    names: List[str] = []
    for name, r in results.items():
        r.save(os.path.join(d, f"{name}.npz"))
        names.append(f"{name}.npz")
        if parquet:
            r.to_parquet(os.path.join(d, f"{name}.parquet"))
            names.append(f"{name}.parquet")
    log.info(f"saved the time series: {', '.join(names)}")
    return names
