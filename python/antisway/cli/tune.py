"""``antisway tune``: search a controller's gains by CMA-ES; write them as a scenario file."""

from __future__ import annotations

import argparse
import contextlib
import logging
import os
from concurrent.futures import Executor
from typing import List, Optional

from antisway._executor import dask_executor
from antisway.cli._common import MAX_WORKERS, bounded, check_output_file, command_line, fail, pair_arg, writable_folder
from antisway.controllers import CONTROLLER_NAMES
from antisway.experiments.tuning import CostSpec, TuningResult, default_population, tune
from antisway.io import atomic_write_text, write_json
from antisway.scenario import Scenario
from antisway.scenario_file import get_scenario
from antisway.simulation import check_logs_budget

__all__ = ["add_parser", "main"]

log = logging.getLogger(__name__)


def add_parser(sub: "argparse._SubParsersAction[argparse.ArgumentParser]") -> None:
    """Register the verb.

    Parameters
    ----------
    sub : argparse subparsers
        The subcommands of ``antisway``.
    """
    tu = sub.add_parser("tune", help="search a controller's gains by CMA-ES; write them as a scenario file")
    tu.add_argument("controller", choices=list(CONTROLLER_NAMES))
    tu.add_argument("--scenarios", default="scenario1,scenario2",
                    help="comma-separated presets or scenario files of the cost (default scenario1,scenario2)")
    tu.add_argument("--budget", type=bounded(int, 2, 1e6), default=100,
                    help="gain sets evaluated, the start included, in [2, 1e6] and at least 1 + the population "
                         "(default 100)")
    tu.add_argument("--seed", type=bounded(int, 0, 2**32 - 1), default=0, help="seed of the search, in [0, 2^32) (default 0)")
    tu.add_argument("--out", default=None, help="output scenario file (default out/tuned_CONTROLLER.toml); "
                                                "FILE.history.csv and FILE.json beside it")
    tu.add_argument("--weights", type=pair_arg, default=(1.0, 1.0), metavar="W_HOOK,W_PAYLOAD",
                    help="weights of the hook and payload ITAE (default 1,1)")
    tu.add_argument("--force-limit", type=pair_arg, default=None, metavar="FX,FY",
                    help="peak force per axis above which the penalty starts [N] (default: the first scenario's "
                         "drive limit, else 1.5 x the start's peak force)")
    tu.add_argument("--chattering-limit", type=pair_arg, default=None, metavar="CX,CY",
                    help="chattering per axis above which a penalty starts [N/s] (default: none)")
    tu.add_argument("--duration", type=bounded(float, 0.0, 1e5, lo_open=True), default=None,
                    help="override the scenarios' duration [s], in (0, 1e5]")
    tu.add_argument("--sigma", type=bounded(float, 0.0, 10.0, lo_open=True), default=0.3,
                    help="initial CMA-ES step in log10 units, in (0, 10] (default 0.3)")
    tu.add_argument("--popsize", type=bounded(int, 4, 1000), default=None,
                    help="population per generation, in [4, 1000] (default CMA-ES's, 4 + 3 ln(dimension))")
    tu.add_argument("--workers", type=bounded(int, 1, MAX_WORKERS), default=None,
                    help=f"local worker processes, in [1, {MAX_WORKERS}] (default: one per core)")
    tu.add_argument("--scheduler", default=None, metavar="ADDRESS",
                    help="run on a dask.distributed scheduler (tcp://host:port; 'local[:N]' starts a LocalCluster)")
    tu.add_argument("--quiet", action="store_true", help="no progress messages")
    tu.set_defaults(func=main)


def main(args: argparse.Namespace) -> int:
    """Tune, then write the scenario file, its history (CSV) and a JSON summary.

    Parameters
    ----------
    args : argparse.Namespace
        The parsed arguments of ``antisway tune``.

    Returns
    -------
    int
        0, or 2 for invalid input or an output file that cannot be written (``--out``, its
        ``.history.csv`` and ``.json``: all checked before the search).
    """
    try:
        scenarios = [get_scenario(s.strip()) for s in args.scenarios.split(",") if s.strip()]
    except ValueError as exc:
        return fail("tune", exc)
    population = args.popsize or default_population(args.controller, scenarios[0] if scenarios else None)
    if args.budget < 1 + population:  # below one generation nothing would be searched
        return fail("tune", f"--budget must be at least 1 + the population ({1 + population}: the start and one "
                            f"generation), got {args.budget}")
    try:
        if args.duration is not None:
            scenarios = [s.replace(duration=args.duration) for s in scenarios]
        cost = CostSpec(hook_weight=args.weights[0], payload_weight=args.weights[1], force_limit=args.force_limit,
                        chattering_limit=args.chattering_limit)
        check_logs_budget(scenarios, args.workers or os.cpu_count() or 1, "tune")
    except ValueError as exc:
        return fail("tune", exc)
    out = args.out or os.path.join("out", f"tuned_{args.controller}.toml")
    stem = out[:-5] if out.endswith(".toml") else out
    try:  # before the search: an unusable --out fails now
        writable_folder(os.path.dirname(os.path.abspath(out)))
    except OSError as exc:
        return fail("tune", f"--out {out}: cannot write there ({exc.strerror or exc})")
    try:  # ... and so does any of the three files it writes
        check_output_file(out, f"--out {out}")
        check_output_file(stem + ".history.csv", f"the history {stem}.history.csv (beside --out)")
        check_output_file(stem + ".json", f"the summary {stem}.json (beside --out)")
    except OSError as exc:
        return fail("tune", exc)
    try:
        res = _search(args, scenarios, cost)
    except ValueError as exc:
        return fail("tune", exc)
    res.command = command_line(args.argv)
    atomic_write_text(out, res.to_toml())
    atomic_write_text(stem + ".history.csv", res.history_frame().to_csv(index=False))
    write_json(stem + ".json", res.to_dict())
    log.info(f"wrote {out}, {stem}.history.csv, {stem}.json")
    _print_result(args.controller, res)
    print(f"run it: antisway run {out}")
    return 0


def _search(args: argparse.Namespace, scenarios: List[Scenario], cost: CostSpec) -> TuningResult:
    """The search, on a dask scheduler with ``--scheduler`` (closed after it), else on local workers."""
    with contextlib.ExitStack() as stack:
        executor: Optional[Executor] = None
        workers = args.workers
        if args.scheduler:
            executor = stack.enter_context(dask_executor(args.scheduler, args.workers)).executor
            workers = None
        return tune(args.controller, scenarios, budget=args.budget, seed=args.seed, cost=cost, executor=executor,
                    workers=workers, sigma0=args.sigma, population_size=args.popsize)


def _print_result(controller: str, res: TuningResult) -> None:
    """The best cost, the tuned gains and each scenario's measures, beside the start's."""
    print(f"{controller}: best cost {res.best_cost:.6g} (start {res.start_cost:.6g}) at evaluation "
          f"{res.best_evaluation} of {len(res.history)}, {res.wall_time_s:.1f} s")
    for k, v in res.tuned_gains().items():
        print(f"  {k} = [{', '.join(f'{x:.5g}' for x in v)}]   (start {res.start_gains[k]})")
    start_rows = res.to_dict()["start_rows"]
    for name, row in res.best_rows().items():
        s0 = start_rows[name]
        print(f"  {name}: settled hook/payload {row['settled_hook_rad']:.3g}/{row['settled_payload_rad']:.3g} rad "
              f"(start {s0['settled_hook_rad']:.3g}/{s0['settled_payload_rad']:.3g}), residual payload "
              f"{row['residual_payload_rad']:.3g} rad (start {s0['residual_payload_rad']:.3g}), peak F "
              f"{row['peak_force_x_N']:.3g}/{row['peak_force_y_N']:.3g} N, chattering "
              f"{row['chattering_x_N_per_s']:.4g}/{row['chattering_y_N_per_s']:.4g} N/s")
