"""Command line of antisway (``antisway --help``).

``antisway run scenario1|scenario2|FILE.toml [--controllers ...] [--gains FILE.toml] [--out DIR]``
    Runs the scenario with each controller and writes ``metrics.json``, ``details.json``,
    ``report.md``, ``scenario.toml``, the paper's figures and the swing envelope (PNG) into DIR.
    With ``--save`` it keeps each run's time series (``CONTROLLER.npz``, ``.parquet``); with
    ``--animate [FILE]`` it writes an animation of the crane (MP4 or GIF).
``antisway compare DIR1 DIR2 [--out DIR]``
    The numbers of two run folders' ``metrics.json`` side by side with the relative change,
    and overlay figures of the runs both saved.
``antisway analyze zero-dynamics [--scenario S] [--params k=v ...]``
    The 8x8 matrix B of eq. 16-20, its eigenvalues and whether they lie in the open left
    half-plane.
``antisway analyze closed-loop [--scenario S]``
    Eigenvalues of the TDE-LQR closed loop (``Phi - G K``, true plant) beside ASMC-TDE's zero
    dynamics, the slowest real part of each, and the decay measured on the full loop.
``antisway analyze gain-grid [--scenario S]``
    ASMC-TDE over a grid of Gamma, Lambda, K: the swing left after arrival for each gain set.
``antisway analyze alias``
    The measurement behind the ``smc_sac`` alias.
``antisway analyze sweep KIND``
    Indices against swing damping, trolley damping, friction, noise level or seed.
``antisway tune CONTROLLER [--scenarios ...] [--budget N]``
    Searches the controller's gains by CMA-ES for the smallest stated cost over the scenarios
    and writes them as a scenario file that ``antisway run`` accepts.
``antisway campaign CONFIG.toml --out DIR [--scheduler ADDRESS]``
    Monte-Carlo robustness campaign: randomised scenarios for each controller, a table of every
    run, a summary with percentiles and failure counts, box plots.
``antisway demo``
    Free-swing energy check of the plant model.
``antisway design SCENARIO [--out gains.toml]``
    Every controller's gains designed from the scenario's nominal crane (or a crane preset:
    lab, overhead_10t, gantry_40t), each with the rule behind it; ``--out`` writes them as
    ``[gains.FAMILY]`` tables for ``antisway run --gains``.
``antisway identify LOG [--out crane.toml]``
    The crane of a logged experiment (rope lengths, masses, friction, the drive), each value
    with its standard deviation, as a scenario file; ``--experiment SCENARIO`` writes the
    experiment to log (docs/commissioning.md).
``antisway migrate OLD.toml``
    Prints the scenario file with its retired keys rewritten in today's form (comments kept).
``antisway export fmu controller|crane --out FILE.fmu``
    The FMI 2.0 Co-Simulation FMU of the controller (with its reference generator) or of the
    crane, for FMPy, Simulink, OpenModelica or Dymola (docs/integration.md).

Each verb is a module of this package (:mod:`~antisway.cli.run`, :mod:`~antisway.cli.compare`, :mod:`~antisway.cli.analyze`,
:mod:`~antisway.cli.export`,
:mod:`~antisway.cli.tune`, :mod:`~antisway.cli.campaign`, :mod:`~antisway.cli.demo`,
:mod:`~antisway.cli.design`) with an
``add_parser`` and a ``main``. Progress messages go to stderr through :mod:`logging` (and tqdm
bars for long work); ``--quiet`` shows warnings only. Results go to stdout.
"""

from __future__ import annotations

from __future__ import annotations

import argparse
import contextlib
import logging
import signal
import sys
import time
from typing import Iterator, List, Optional

from tqdm import tqdm

from antisway._core import __version__
from antisway._interrupt import Terminated, installed
from antisway.cli import analyze, campaign, compare, demo, design, export, migrate, run, tune
from antisway.cli import identify
from antisway.cli._common import plain_text

__all__ = ["Terminated", "main"]


class _TqdmHandler(logging.Handler):
    """Writes records to the current stderr through ``tqdm.write`` (bars are redrawn below)."""

    def emit(self, record: logging.LogRecord) -> None:
        try:
            tqdm.write(self.format(record), file=sys.stderr)
        except Exception:  # pragma: no cover - logging must not raise
            self.handleError(record)


class _Elapsed(logging.Formatter):
    """``[  12.3 s] message``: seconds since the command started."""

    def __init__(self) -> None:
        super().__init__()
        self.t0 = time.time()

    def format(self, record: logging.LogRecord) -> str:
        return f"[{record.created - self.t0:6.1f} s] {record.getMessage()}"


@contextlib.contextmanager
def _logging_to_stderr(quiet: bool) -> Iterator[None]:
    """The ``antisway`` loggers print on stderr for the command (INFO, or WARNING when quiet);
    their previous configuration is restored afterwards (main() may be called in-process)."""
    logger = logging.getLogger("antisway")
    saved = (logger.level, logger.propagate, list(logger.handlers))
    handler = _TqdmHandler()
    handler.setFormatter(_Elapsed())
    logger.handlers = [handler]
    logger.setLevel(logging.WARNING if quiet else logging.INFO)
    logger.propagate = False
    try:
        yield
    finally:
        logger.setLevel(saved[0])
        logger.propagate = saved[1]
        logger.handlers = saved[2]


def _build_parser() -> argparse.ArgumentParser:
    parser = argparse.ArgumentParser(prog="antisway", description=plain_text(__doc__ or ""),
                                     formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--version", action="version", version=f"antisway {__version__}")
    sub = parser.add_subparsers(dest="command", required=True)
    for verb in (demo, run, compare, tune, campaign, analyze, export, design, migrate, identify):
        verb.add_parser(sub)
    return parser


def main(argv: Optional[List[str]] = None) -> int:
    """Entry point of the ``antisway`` command.

    Parameters
    ----------
    argv : list of str, optional
        Arguments (default ``sys.argv[1:]``).

    Returns
    -------
    int
        Exit status: 0 on success, 1 when a run failed (``antisway run`` without
        ``--allow-failures``), 2 for invalid input or an unusable output folder, 130 after
        Ctrl-C (SIGINT) and 143 after SIGTERM (one line on stderr, no traceback; the output
        folders are left as they were, staging folders removed, worker processes ended).
    """
    argv = list(sys.argv[1:] if argv is None else argv)
    args = _build_parser().parse_args(argv)
    args.argv = argv
    try:
        with _logging_to_stderr(bool(getattr(args, "quiet", False))), installed():
            return int(args.func(args))
    except Terminated:
        print(f"antisway {args.command}: terminated", file=sys.stderr)
        return 128 + signal.SIGTERM
    except KeyboardInterrupt:
        print(f"antisway {args.command}: interrupted", file=sys.stderr)
        return 130


