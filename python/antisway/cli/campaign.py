"""``antisway campaign``: a Monte-Carlo robustness campaign from a configuration file."""

from __future__ import annotations

import argparse
import contextlib
import logging
import os
from concurrent.futures import Executor
from typing import Optional

from antisway._executor import dask_executor
from antisway.cli._common import command_line, fail
from antisway.experiments.campaign import run_campaign
from antisway.experiments.campaign_config import load_campaign_config
from antisway.experiments.campaign_report import write_campaign

__all__ = ["add_parser", "main"]

log = logging.getLogger(__name__)


def add_parser(sub: "argparse._SubParsersAction[argparse.ArgumentParser]") -> None:
    """Register the verb.

    Parameters
    ----------
    sub : argparse subparsers
        The subcommands of ``antisway``.
    """
    ca = sub.add_parser("campaign", help="Monte-Carlo robustness campaign from a configuration file")
    ca.add_argument("config", help="campaign configuration (TOML; see python/antisway/experiments/campaign_config.py)")
    ca.add_argument("--out", required=True, help="output folder")
    ca.add_argument("--n", type=int, default=None, help="override the number of scenarios")
    ca.add_argument("--workers", type=int, default=None, help="local worker processes (default: one per core; "
                                                              "1 = serial)")
    ca.add_argument("--scheduler", default=None, metavar="ADDRESS",
                    help="run on a dask.distributed scheduler (tcp://host:port; 'local[:N]' starts a LocalCluster)")
    ca.add_argument("--no-figures", action="store_true", help="skip the box plots")
    ca.add_argument("--quiet", action="store_true", help="no progress messages")
    ca.set_defaults(func=main)


def main(args: argparse.Namespace) -> int:
    """Run the campaign and write its files into ``--out``; print one line per controller.

    Parameters
    ----------
    args : argparse.Namespace
        The parsed arguments of ``antisway campaign``.

    Returns
    -------
    int
        0, or 2 for an invalid configuration.
    """
    try:
        cfg = load_campaign_config(args.config)
        if args.n is not None:
            cfg = cfg.replace(n=args.n)
    except ValueError as exc:  # CampaignConfigError included
        return fail("campaign", exc)
    with contextlib.ExitStack() as stack:
        executor: Optional[Executor] = None
        workers = args.workers
        label = None
        if args.scheduler:
            dask = stack.enter_context(dask_executor(args.scheduler, args.workers))
            executor, workers, label = dask.executor, None, dask.label
        res = run_campaign(cfg, executor=executor, workers=workers)
    if label is not None:
        res.executor = res.summary["executor"] = label
    names = write_campaign(res, args.out, command=command_line(args.argv), figures=not args.no_figures)
    log.info(f"wrote {', '.join(names)} into {args.out}")
    for c, d in res.summary["controllers"].items():
        f = d["failures"]
        p = d["percentiles"]
        print(f"{c}: {d['runs']} runs, {f['diverged']} diverged, {f['any']} missed a target; transport error p50/p95 "
              f"{100 * p['transport_error_m']['p50']:.2f}/{100 * p['transport_error_m']['p95']:.2f} cm, residual "
              f"payload p50/p95 {p['residual_payload_rad']['p50']:.3g}/{p['residual_payload_rad']['p95']:.3g} rad")
    print(f"{res.summary['n'] * len(cfg.controllers)} runs in {res.wall_time_s:.1f} s on {res.executor}")
    return 0
