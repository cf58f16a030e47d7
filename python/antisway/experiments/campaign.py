"""Monte-Carlo robustness campaigns: many randomised scenarios, every controller, one table.

A campaign (configured by :class:`~antisway.experiments.campaign_config.CampaignConfig`) draws
``n`` scenarios from a base scenario (:func:`draw_scenarios`), runs every controller on each of
them through :func:`antisway.batch.simulate_many` on any :class:`concurrent.futures.Executor`
(a local process pool by default; a ``dask.distributed`` cluster through
``client.get_executor()``), and summarises the runs (:func:`campaign_summary`): percentiles per
controller, failure counts, paired comparisons with ASMC-TDE. The files are written by
:mod:`antisway.experiments.campaign_report`.
"""

from __future__ import annotations

import functools
import logging
import math
import os
import re
import time
from concurrent.futures import Executor
from dataclasses import dataclass
from typing import TYPE_CHECKING, Any, Callable, Dict, List, Mapping, Optional, Sequence, Tuple

import numpy as np

from antisway._core import Disturbance
from antisway._executor import executor_scope, workers_of
from antisway._progress import ProgressCallback, track
from antisway.analysis import SETTLE_DELAY_S, summary_run
from antisway.batch import simulate_many
from antisway.experiments.campaign_config import PARAMETERS, PLANT_FIELDS, CampaignConfig, fail
from antisway.experiments.campaign_journal import CampaignJournal
from antisway.experiments.targets import BEYOND_THRESHOLDS
from antisway.scenario import Scenario
from antisway.simulation import check_logs_budget

if TYPE_CHECKING:  # pragma: no cover - third-party types only
    import pandas

__all__ = ["SUMMARY_METRICS", "CampaignResult", "campaign_summary", "draw_scenarios", "run_campaign", "summarise_runs"]

log = logging.getLogger(__name__)

#: Metrics with percentiles in the summary, in this order.
SUMMARY_METRICS: Tuple[str, ...] = (
    "transport_error_m", "final_error_m", "settled_hook_rad", "settled_payload_rad", "residual_payload_rad",
    "max_payload_rad", "trolley_ITAE", "hook_ITAE", "payload_ITAE", "peak_force_x_N", "peak_force_y_N",
    "chattering_x_N_per_s", "chattering_y_N_per_s",
)


# -- drawing ------------------------------------------------------------------------------------

def _scaled_disturbance(d: Disturbance, scale: float, seed: int) -> Disturbance:
    if d.kind == "white_noise":
        return Disturbance.white_noise(scale * np.asarray(d.stddev), seed)
    if d.kind == "harmonic":
        return Disturbance.harmonic(scale * np.asarray(d.amplitude), d.omega, d.phase)
    return d


def draw_scenarios(config: CampaignConfig) -> List[Tuple[Dict[str, Any], Scenario]]:
    """The campaign's scenarios, drawn deterministically from its seed.

    Scenario ``i`` uses its own generator, ``numpy.random.default_rng(SeedSequence([seed, i]))``,
    and draws the parameters in the order of ``PARAMETERS``: scenario ``i`` is the same whatever
    ``n`` is.

    Parameters
    ----------
    config : CampaignConfig
        The campaign.

    Returns
    -------
    list of (dict, Scenario)
        Per scenario the drawn values (parameter name to value; ``"base"`` entries left out)
        and the scenario, named ``"<campaign>-<i>"``.

    Raises
    ------
    CampaignConfigError
        A drawn value the plant refuses (e.g. a normal draw below zero for a mass).
    """
    base = config.base
    out: List[Tuple[Dict[str, Any], Scenario]] = []
    width = max(5, len(str(config.n - 1)))
    for i in range(config.n):
        rng = np.random.default_rng(np.random.SeedSequence([config.seed, i]))
        drawn: Dict[str, Any] = {}
        for k in PARAMETERS:
            if k in config.distributions:
                v = config.distributions[k].draw(rng)
                if v is not None:
                    drawn[k] = v
        plant = base.plant
        over = {k: float(v) for k, v in drawn.items() if k in PLANT_FIELDS}
        if "friction_scale" in drawn:
            s = float(drawn["friction_scale"])
            over.update(f_rx=s * base.plant.f_rx, f_ry=s * base.plant.f_ry, k_rx=s * base.plant.k_rx,
                        k_ry=s * base.plant.k_ry)
        if "damping" in drawn:
            d = float(drawn["damping"])
            over.update(d_1=d, d_2=d, d_3=d, d_4=d)
        try:
            plant = plant.replace(**over)
        except ValueError as exc:
            raise fail(config.name, "distributions", f"scenario {i}: drawn values {over} refused: {exc}") from None
        seed = int(drawn.get("noise_seed", base.seed))
        dist = base.disturbance
        if "disturbance_scale" in drawn:
            dist = _scaled_disturbance(dist, float(drawn["disturbance_scale"]), seed)
        sc = base.replace(name=f"{config.name}-{i:0{width}d}"[:100] if _ok_name(config.name) else f"campaign-{i}",
                          plant=plant, nominal=plant if config.nominal == "true" else base.nominal,
                          disturbance=dist, seed=seed)
        out.append((drawn, sc))
    return out


def _ok_name(name: str) -> bool:
    return bool(re.match(r"[A-Za-z0-9][A-Za-z0-9_.-]*\Z", name)) and len(name) <= 90


# -- running ------------------------------------------------------------------------------------

def summarise_runs(scenarios: Sequence[Scenario], controllers: Sequence[str], executor: Optional[Executor] = None,
                   workers: Optional[int] = None, progress: Optional[ProgressCallback] = None,
                   settle_delay: float = SETTLE_DELAY_S, chunk: Optional[int] = None,
                   journal: Optional[CampaignJournal] = None) -> Dict[str, List[Dict[str, Any]]]:
    """Run every controller on every scenario and keep each run's summary row.

    The runs go through :func:`antisway.batch.simulate_many` with a worker-side ``run`` that
    returns the :func:`antisway.analysis.run_summary` row only (:func:`antisway.analysis.summary_run` (a full 50 s log is about 8 MB; a row
    is about 1 kB)), in chunks so that progress can be shown.

    Parameters
    ----------
    scenarios : sequence of Scenario
        The scenarios.
    controllers : sequence of str
        Controller names.
    executor : concurrent.futures.Executor, optional
        Where to run (e.g. ``dask.distributed.Client(...).get_executor()``); left running.
        Default: a local process pool of ``workers`` processes, created and shut down here.
    workers : int, optional
        Size of the default pool (default ``os.cpu_count()``); 1 runs everything in this
        process, one run after the other (the serial loop). Not allowed with ``executor``.
    progress : ProgressCallback, optional
        ``progress(done, total)`` after each chunk (a progress bar is drawn as well when the
        application shows progress, see :mod:`antisway._progress`).
    settle_delay : float, optional
        Passed to :func:`run_summary`.
    chunk : int, optional
        Scenarios per call of ``simulate_many`` (default: 4 % of them, at least 8 per
        worker).
    journal : CampaignJournal, optional
        Runs already in it are not run again; every finished chunk is appended to it (so an
        interrupted campaign keeps its finished runs). The rows returned are the journal's.

    Returns
    -------
    dict of str to list of dict
        Controller name to one row per scenario, in the order of ``scenarios``.
    """
    scs = list(scenarios)
    total = len(scs) * len(controllers)
    done: Dict[Tuple[str, int], Dict[str, Any]] = journal.done if journal is not None else {}
    run = functools.partial(summary_run, settle_delay=float(settle_delay))
    with executor_scope(executor, workers, processes=True, tasks=total, owner="summarise_runs") as ex, \
            track(total, "campaign", "runs", progress) as advance:
        n_workers = workers_of(executor) if executor is not None else (workers or os.cpu_count() or 1)
        # Each simulate_many call waits for its slowest run, so a chunk must be long against one
        # run per worker; 25 chunks give progress every 4 %.
        step = chunk or max(8 * n_workers, len(scs) // 25, 1)
        check_logs_budget(scs, n_workers, "campaign")  # one log per worker in flight, before any run
        for start in range(0, len(scs), step):
            part = range(start, min(start + step, len(scs)))
            for c in controllers:
                _run_part(ex, scs, part, c, run, done, journal)
                advance(len(part))
    return {c: [done[(c, i)] for i in range(len(scs))] for c in controllers}


def _run_part(ex: Executor, scs: List[Scenario], part: range, controller: str, run: Callable[..., Dict[str, Any]],
              done: Dict[Tuple[str, int], Dict[str, Any]], journal: Optional[CampaignJournal]) -> None:
    """Run ``controller`` on the scenarios of ``part`` not yet ``done``; their rows go into ``done``."""
    todo = [i for i in part if (controller, i) not in done]
    if not todo:
        return
    got = simulate_many([scs[i] for i in todo], controller, executor=ex, run=run)
    for g in got:
        g["controller"] = controller
    if journal is not None:
        journal.append(controller, todo, got)  # fills journal.done, which is `done`
    else:
        done.update({(controller, i): g for i, g in zip(todo, got)})


@dataclass
class CampaignResult:
    """What :func:`run_campaign` measured.

    Attributes
    ----------
    config : CampaignConfig
        The campaign.
    table : pandas.DataFrame
        One row per (scenario, controller): ``scenario`` (index i), ``controller``, the drawn
        parameters, every field of :func:`antisway.analysis.run_summary` and the target flags
        ``ok_completed``, ``ok_transport``, ``ok_final``, ``ok_settled``, ``ok_all``.
    summary : dict
        From :func:`campaign_summary`.
    wall_time_s : float
        Time the runs took (drawing and summary excluded) [s].
    executor : str
        What ran them.
    """

    config: CampaignConfig
    table: "pandas.DataFrame"
    summary: Dict[str, Any]
    wall_time_s: float
    executor: str


def _flags(row: Dict[str, Any], targets: Mapping[str, Optional[float]]) -> Dict[str, Optional[bool]]:
    ok = {"ok_completed": bool(row["completed"] and row["faulty_samples"] == 0)}
    for flag, metric, key in (("ok_transport", "transport_error_m", "transport_error_m"),
                              ("ok_final", "final_error_m", "final_error_m")):
        lim = targets.get(key)
        ok[flag] = None if lim is None else bool(row["completed"] and row[metric] < lim)
    lim = targets.get("settled_swing_rad")
    ok["ok_settled"] = None if lim is None else bool(
        row["completed"] and row["settled_hook_rad"] < lim and row["settled_payload_rad"] < lim)
    ok["ok_all"] = all(v for v in ok.values() if v is not None)
    return ok


def run_campaign(config: CampaignConfig, executor: Optional[Executor] = None, workers: Optional[int] = None,
                 progress: Optional[ProgressCallback] = None, journal: Optional[CampaignJournal] = None,
                 drawn: Optional[List[Tuple[Dict[str, Any], Scenario]]] = None) -> CampaignResult:
    """Draw the scenarios, run every controller on each, and summarise.

    Parameters
    ----------
    config : CampaignConfig
        The campaign.
    executor : concurrent.futures.Executor, optional
        Where to run; default a local process pool (see :func:`summarise_runs`).
    workers : int, optional
        Size of the default pool; 1 = the serial loop in this process.
    progress : ProgressCallback, optional
        ``progress(done, total)`` in runs, after each chunk. Messages go to the module's
        logger; a progress bar is drawn when the application shows progress.
    journal : CampaignJournal, optional
        Record every finished run there and skip those it holds (``antisway campaign``
        keeps one beside ``--out``; ``--resume`` continues from it).
    drawn : list, optional
        What :func:`draw_scenarios` returned for ``config`` (drawn here when not given;
        ``antisway campaign`` draws them before it writes anything, so that a value the plant
        refuses fails first).

    Returns
    -------
    CampaignResult
        The table of every run, the summary and the wall time.
    """
    if drawn is None:
        drawn = draw_scenarios(config)
    elif len(drawn) != config.n:
        raise ValueError(f"run_campaign: drawn holds {len(drawn)} scenarios, the campaign {config.n}")
    scs = [s for _, s in drawn]
    total = len(scs) * len(config.controllers)
    kind = (type(executor).__name__ if executor is not None else
            ("serial loop" if (workers == 1 or total == 1) else f"local process pool, {workers or os.cpu_count()} workers"))
    log.info(f"campaign {config.name}: {config.n} scenarios x {len(config.controllers)} controllers = {total} runs "
        f"({config.base.duration:g} s each) on {kind}")
    t0 = time.perf_counter()

    if journal is not None and journal.done:
        log.info(f"resuming: {len(journal.done)} of {total} runs are in {journal.path}")
    rows = summarise_runs(scs, config.controllers, executor=executor, workers=workers, progress=progress,
                          settle_delay=float(config.targets.get("settle_delay_s") or SETTLE_DELAY_S), journal=journal)
    wall = time.perf_counter() - t0
    table = _campaign_table(config, drawn, rows)
    summary = campaign_summary(config, table)
    summary["wall_time_s"] = wall
    summary["executor"] = kind
    summary["runs_per_second"] = total / wall if wall > 0 else math.nan
    log.info(f"{total} runs in {wall:.1f} s ({total / wall:.1f} runs/s)")
    return CampaignResult(config=config, table=table, summary=summary, wall_time_s=wall, executor=kind)


def _campaign_table(config: CampaignConfig, drawn: List[Tuple[Dict[str, Any], Scenario]],
                    rows: Dict[str, List[Dict[str, Any]]]) -> "pandas.DataFrame":
    """One row per run: the scenario's index and draws, the controller, the summary and the target flags."""
    import pandas as pd

    records: List[Dict[str, Any]] = []
    for c in config.controllers:
        for i, ((d, _), r) in enumerate(zip(drawn, rows[c])):
            rec: Dict[str, Any] = {"scenario": i}
            rec.update({"controller": c})
            rec.update({k: d.get(k, math.nan) for k in _drawn_keys(config)})
            rec.update({k: v for k, v in r.items() if k != "controller"})
            rec.update(_flags(r, config.targets))
            records.append(rec)
    table = pd.DataFrame.from_records(records)
    return table.sort_values(["scenario", "controller"], kind="stable",
                             key=lambda s: s.map({c: j for j, c in enumerate(config.controllers)})
                             if s.name == "controller" else s).reset_index(drop=True)


def _drawn_keys(config: CampaignConfig) -> List[str]:
    return [k for k in PARAMETERS if k in config.distributions and config.distributions[k].kind != "base"]


def _pct(x: np.ndarray) -> Dict[str, float]:
    x = x[np.isfinite(x)]
    if not x.size:
        return {"p5": math.nan, "p50": math.nan, "p95": math.nan, "max": math.nan, "mean": math.nan}
    p5, p50, p95 = np.percentile(x, [5, 50, 95])
    return {"p5": float(p5), "p50": float(p50), "p95": float(p95), "max": float(np.max(x)), "mean": float(np.mean(x))}


def campaign_summary(config: CampaignConfig, table: "pandas.DataFrame") -> Dict[str, Any]:
    """Percentiles, failure counts and paired comparisons with ASMC-TDE.

    Parameters
    ----------
    config : CampaignConfig
        The campaign.
    table : pandas.DataFrame
        :attr:`CampaignResult.table`.

    Returns
    -------
    dict
        ``controllers[name]``: ``runs``, ``failures`` (``diverged`` = not completed,
        ``faulty``, ``transport``, ``final``, ``settled`` (None when not checked), ``any``),
        ``percentiles[metric]`` (p5, p50, p95, max, mean over the completed runs); ``paired
        [name]`` against ``asmc_tde`` in the same scenario (when both ran): how many scenarios
        meet the relative targets (residual payload swing <= 0.5 x, peak force per axis <= 1.5 x,
        chattering per axis <= 1 x ASMC-TDE's) and have a smaller payload ITAE;
        ``by_parameter[p]``: per drawn parameter its quartile ``edges`` and per controller the
        ``runs``, ``failed`` and ``diverged`` counts in each quartile; plus the configuration
        (distributions as text, targets).
    """
    out: Dict[str, Any] = {"name": config.name, "n": config.n, "seed": config.seed,
                           "base": config.base_spec, "duration_s": config.base.duration, "nominal": config.nominal,
                           "distributions": {k: d.describe() for k, d in config.distributions.items()},
                           "targets": dict(config.targets), "controllers": {}, "paired": {}}
    for c in config.controllers:
        out["controllers"][c] = _controller_summary(table[table["controller"] == c])
    out["by_parameter"] = _by_parameter(config, table)
    if "asmc_tde" in config.controllers:
        ref = table[table["controller"] == "asmc_tde"].set_index("scenario")
        for c in config.controllers:
            if c != "asmc_tde":
                out["paired"][c] = _paired(table[table["controller"] == c].set_index("scenario"), ref)
    return out


def _controller_summary(t: "pandas.DataFrame") -> Dict[str, Any]:
    """One controller's runs: their number, the failure counts and the percentiles of the completed ones."""
    ok_done = t["completed"].to_numpy(dtype=bool)
    fails: Dict[str, Optional[int]] = {"diverged": int(np.sum(~ok_done)),
                                       "faulty": int(np.sum(t["faulty_samples"].to_numpy() > 0))}
    for flag, key in (("ok_transport", "transport"), ("ok_final", "final"), ("ok_settled", "settled")):
        col = t[flag]
        fails[key] = None if col.isna().all() else int(np.sum(col.to_numpy() == False))  # noqa: E712
    fails["any"] = int(np.sum(~t["ok_all"].to_numpy(dtype=bool)))
    done = t[ok_done]
    return {"runs": int(len(t)), "failures": fails,
            "percentiles": {m: _pct(done[m].to_numpy(dtype=float)) for m in SUMMARY_METRICS}}


def _by_parameter(config: CampaignConfig, table: "pandas.DataFrame") -> Dict[str, Any]:
    """Where the failures are: per drawn parameter, the runs split into quartiles of its value."""
    by: Dict[str, Any] = {}
    for k in _drawn_keys(config):
        if k == "noise_seed" or config.distributions[k].kind == "fixed":
            continue
        vals = table[table["controller"] == config.controllers[0]][k].to_numpy(dtype=float)
        if not np.all(np.isfinite(vals)) or np.ptp(vals) == 0:
            continue
        edges = [float(e) for e in np.percentile(vals, [0, 25, 50, 75, 100])]
        entry: Dict[str, Any] = {"edges": edges}
        for c in config.controllers:
            t = table[table["controller"] == c]
            b = np.clip(np.searchsorted(edges, t[k].to_numpy(dtype=float), side="right") - 1, 0, 3)
            ok = t["ok_all"].to_numpy(dtype=bool)
            div = ~t["completed"].to_numpy(dtype=bool)
            entry[c] = {"runs": [int(np.sum(b == j)) for j in range(4)],
                        "failed": [int(np.sum((b == j) & ~ok)) for j in range(4)],
                        "diverged": [int(np.sum((b == j) & div)) for j in range(4)]}
        by[k] = entry
    return by


def _paired(t: "pandas.DataFrame", ref: "pandas.DataFrame") -> Dict[str, Any]:
    """A controller against ASMC-TDE in the scenarios both completed (both indexed by scenario)."""
    th = BEYOND_THRESHOLDS
    both = t["completed"].astype(bool) & ref["completed"].astype(bool)
    tt, rr = t[both], ref[both]
    res = tt["residual_payload_rad"] <= th["residual_payload_ratio"] * rr["residual_payload_rad"]
    peak = ((tt["peak_force_x_N"] <= th["peak_force_ratio"] * rr["peak_force_x_N"]) &
            (tt["peak_force_y_N"] <= th["peak_force_ratio"] * rr["peak_force_y_N"]))
    chat = ((tt["chattering_x_N_per_s"] <= th["chattering_ratio"] * rr["chattering_x_N_per_s"]) &
            (tt["chattering_y_N_per_s"] <= th["chattering_ratio"] * rr["chattering_y_N_per_s"]))
    itae = tt["payload_ITAE"] < rr["payload_ITAE"]
    ratio = (tt["residual_payload_rad"] / rr["residual_payload_rad"]).to_numpy(dtype=float)
    return {"scenarios": int(both.sum()), "residual_payload_half": int(res.sum()),
            "peak_force_1_5x": int(peak.sum()), "chattering_no_higher": int(chat.sum()),
            "all_three": int((res & peak & chat).sum()), "smaller_payload_ITAE": int(itae.sum()),
            "residual_payload_ratio": _pct(ratio)}
