"""``antisway run``: run a scenario with each controller; write metrics, report and figures."""

from __future__ import annotations

import argparse
import logging
import os
import sys
from typing import Dict, Optional

from antisway._core import with_designed_noise
from antisway._staging import OutputChangedError, StagedFolder
from antisway.animation import AnimationError, animate_results
from antisway.cli._common import bounded, check_output_file, command_line, controller_list, fail
from antisway.controllers import CONTROLLER_NAMES, DEFAULT_CONTROLLERS, SMC_SAC_ALIAS
from antisway.experiments.reproduce import RunEvaluation, evaluate_run, run_controllers, save_series, write_run
from antisway.metrics import SETTLE_BAND_M
from antisway.presets import CRANE_PRESETS
from antisway.result import SimulationResult
from antisway.scenario import Scenario
from antisway.scenario_file import apply_gains_file, get_scenario
from antisway.sensing import ACTUATOR_PRESETS, SENSOR_PRESETS, sensing_chain, sensing_row, uses_sensing
from antisway.simulation import check_log_budget

__all__ = ["add_parser", "main"]

log = logging.getLogger(__name__)


def add_parser(sub: "argparse._SubParsersAction[argparse.ArgumentParser]") -> None:
    """Register the verb.

    Parameters
    ----------
    sub : argparse subparsers
        The subcommands of ``antisway``.
    """
    run = sub.add_parser("run", help="run a scenario with each controller; write metrics, report and figures")
    run.add_argument("scenario", help=f"scenario1, scenario2, a crane preset ({', '.join(CRANE_PRESETS)}: its "
                                      f"standard experiment) or a scenario file (.toml)")
    run.add_argument("--controllers", type=controller_list, default=list(DEFAULT_CONTROLLERS),
                     help=f"comma-separated, any of {', '.join(CONTROLLER_NAMES)} "
                          f"(default {','.join(DEFAULT_CONTROLLERS)}; smc_sac = {SMC_SAC_ALIAS})")
    run.add_argument("--out", default=None, help="output folder (default out/SCENARIO_NAME)")
    run.add_argument("--gains", default=None, metavar="FILE.toml",
                     help="take the controllers' gains from the [gains] tables of this scenario file "
                          "(e.g. written by antisway tune)")
    run.add_argument("--sensors", choices=SENSOR_PRESETS, default=None,
                     help="run under this sensor preset instead of the scenario's sensors (docs/sensing.md)")
    run.add_argument("--actuator", choices=ACTUATOR_PRESETS, default=None,
                     help="the drive preset (default with --sensors: its namesake, else ideal)")
    run.add_argument("--estimator", choices=("truth", "difference", "kalman"), default=None,
                     help="the estimator (default with --sensors: kalman, or truth for ideal sensors)")
    run.add_argument("--settle-band", type=bounded(float, 0.0, 1e3, lo_open=True), default=SETTLE_BAND_M,
                     metavar="METRES",
                     help="settle_time_s: from the reference's arrival at the goal until the payload stays within "
                          f"this horizontal distance of it [m], in (0, 1000] (default {SETTLE_BAND_M:g})")
    run.add_argument("--no-figures", action="store_true", help="skip the PNG figures")
    run.add_argument("--allow-failures", action="store_true",
                     help="exit 0 even when a run diverged, faulted or had faulty samples (default: exit 1 and "
                          "name them)")
    run.add_argument("--save", action="store_true",
                     help="keep each run's time series beside metrics.json: CONTROLLER.npz (antisway.load_result) "
                          "and, with pyarrow, CONTROLLER.parquet")
    run.add_argument("--animate", nargs="?", const="animation.mp4", default=None, metavar="FILE",
                     help="also write an animation of the crane, every controller side by side (.mp4 or .gif; "
                          "default animation.mp4 in the output folder)")
    run.add_argument("--quiet", action="store_true", help="no progress messages")
    run.set_defaults(func=main)


def main(args: argparse.Namespace) -> int:
    """Run the scenario with each controller, evaluate, and write every file into ``--out``.

    Parameters
    ----------
    args : argparse.Namespace
        The parsed arguments of ``antisway run``.

    Returns
    -------
    int
        0; 1 when a run was not a success (diverged, faulted, completed with faulty samples:
        unless ``--allow-failures``; the files
        are written either way); 2 for an invalid scenario or gains file, a scenario over the
        memory budget, an unusable ``--out`` (checked before anything runs), or an animation
        that cannot be written.
    """
    try:
        scenario = _scenario_of(args)
    except ValueError as exc:  # ScenarioFileError included
        return fail("run", exc)
    out = args.out or os.path.join("out", scenario.name)
    try:
        video = _video_path(args, out)
    except (ValueError, OSError) as exc:
        return fail("run", exc)
    try:  # a staging folder beside --out: an unusable --out fails now, and --out is never mixed
        staged = StagedFolder(out, marker="metrics.json")
    except OSError as exc:
        return fail("run", f"--out {out}: cannot write there ({exc})")
    with staged:
        log.info(f"scenario {scenario.name}: {scenario.duration:g} s, T = {scenario.T:g} s, "
                 f"plant step {scenario.plant_step:g} s, disturbance {scenario.disturbance.kind}; output {out}")
        results = run_controllers(scenario, args.controllers)
        evaluation = evaluate_run(scenario, results)
        write_run(staged.path, scenario, results, evaluation, command_line(args.argv), figures=not args.no_figures,
                  settle_band=args.settle_band)
        if args.save:
            save_series(staged.path, results)
        try:
            staged.commit()
        except OutputChangedError as exc:
            return fail("run", f"--out {out}: {exc}")
    if video:  # after the swap: a failed animation (no ffmpeg, say) never costs the run's files
        try:
            seconds = animate_results(results, video)
        except AnimationError as exc:
            return fail("run", exc)
        log.info(f"wrote {video} in {seconds:.1f} s")
    _log_evaluation(scenario, results, evaluation)
    failed = {name: r for name, r in results.items() if not r.success}
    for name, r in failed.items():
        print(f"antisway run: {name} failed: {_failure_text(r)}", file=sys.stderr)
    return 1 if failed and not args.allow_failures else 0


def _failure_text(r: SimulationResult) -> str:
    """Why a run is not a success: its message, or for a run that went to the end with faults,
    ``completed (STATUS: ..., N faulty samples)``."""
    if not r.completed:
        return r.message + (f" ({r.faulty_samples} faulty samples)" if r.faulty_samples else "")
    if r.fault_latched_samples:
        what = f"the controller's fault latched at t = {r.fault_latched_at:g} s"
    else:
        what = f"{r.holding_samples} samples held the last valid force"
    return f"completed ({r.status_name}: {what}; {r.faulty_samples} of {r.samples} faulty samples)"


def _scenario_of(args: argparse.Namespace) -> Scenario:
    """The scenario to run: ``--scenario`` with ``--gains`` and the sensing options applied, its
    logs checked against the memory budget (ValueError)."""
    scenario = get_scenario(args.scenario)
    if args.gains:
        scenario = apply_gains_file(scenario, args.gains)
    if args.sensors or args.actuator or args.estimator:
        # the drive sized for the crane it moves, the estimator's model the controllers' nominal
        chain = sensing_chain(args.sensors or "ideal", args.actuator, args.estimator, crane=scenario.plant)
        chain["estimator"] = with_designed_noise(chain["estimator"].replace(nominal=scenario.nominal))
        if not args.sensors:  # keep the scenario's sensors, change only what was asked
            chain["sensors"] = scenario.sensors
            if not args.estimator:
                chain["estimator"] = scenario.estimator
        if not args.actuator and not args.sensors:
            chain["actuator"] = scenario.actuator
        scenario = scenario.replace(**chain)
    check_log_budget(scenario, len(args.controllers))
    return scenario


def _video_path(args: argparse.Namespace, out: str) -> Optional[str]:
    """Where ``--animate`` writes (None without it); a bad suffix is a ValueError, a folder that
    cannot take the file an OSError (a file inside ``--out`` is checked with the folder)."""
    if not args.animate:
        return None
    video = args.animate if os.path.dirname(args.animate) else os.path.join(out, args.animate)
    if os.path.splitext(video)[1].lower() not in (".mp4", ".gif"):
        raise ValueError(f"--animate {args.animate}: the animation is written as .mp4 or .gif")
    folder = os.path.dirname(os.path.abspath(video))
    if os.path.abspath(folder) != os.path.abspath(out):  # else written into --out after the swap
        check_output_file(video, f"--animate {args.animate}")
    return video


def _log_evaluation(scenario: Scenario, results: Dict[str, SimulationResult], evaluation: RunEvaluation) -> None:
    """The verdicts of the claims and the TDE-LQR targets, and each run's sensing figures."""
    if not evaluation.claims:
        log.info("claims C1-C14: not applicable (the paper ran Scenarios 1 and 2 only)")
    for c in evaluation.claims:
        log.info(f"{c.id}: {c.verdict}")
    for name, r in results.items():
        if uses_sensing(scenario):
            row = sensing_row(r)
            log.info(f"{name}: estimator RMS error th3/th4 {row['estimator_rms_th3']:.3g}/{row['estimator_rms_th4']:.3g} "
                     f"rad, {row['dropped_readings']} dropped readings, {row['estimator_faults']} estimator faults, "
                     f"latched: {row['latched']}")
    for t in evaluation.targets or ():
        log.info(f"TDE-LQR {t.id} {t.verdict}: {t.target}: {t.measured} ({t.threshold})")
