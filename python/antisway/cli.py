"""Command line of antisway (``antisway --help``).

``antisway run scenario1|scenario2|FILE.toml [--controllers ...] [--out DIR]``
    Runs the scenario with each controller and writes ``metrics.json``, ``details.json``,
    ``report.md``, ``scenario.toml`` and the paper's figures (PNG) into DIR.
``antisway analyze zero-dynamics [--scenario S] [--params k=v ...]``
    The 8x8 matrix B of eq. 16-20, its eigenvalues and whether they lie in the open left
    half-plane.
``antisway analyze alias``
    The measurement behind the ``smc_sac`` alias.
``antisway analyze sweep KIND``
    Indices against swing damping, trolley damping, friction, noise level or seed.
``antisway demo``
    Free-swing energy check of the plant model.
"""

from __future__ import annotations

import argparse
import json
import math
import os
import shlex
import sys
import time
from typing import Any, Dict, List, Optional, Sequence, TextIO

import numpy as np

import antisway


def _demo(args: argparse.Namespace) -> int:
    """Free swing without friction or damping: prints the energy drift of RK4."""
    params = antisway.CraneParams(f_rx=0, f_ry=0, k_rx=0, k_ry=0, d_1=0, d_2=0, d_3=0, d_4=0)
    q0 = np.array([0.0, 0.0, 0.3, -0.2, 0.5, 0.4])
    plant = antisway.Plant(params, q0, np.zeros(6))
    e0 = plant.energy()
    scale = e0 - antisway.minimum_potential_energy(params)
    steps = int(round(args.duration / args.dt))
    worst = 0.0
    for _ in range(steps):
        plant.step([0.0, 0.0], None, args.dt)
        worst = max(worst, abs(plant.energy() - e0))
    print(f"free swing, {args.duration:g} s at dt = {args.dt:g} s ({steps} RK4 steps)")
    print(f"  initial energy E0 = {e0:.9f} J, swing energy E0 - E_min = {scale:.6f} J")
    print(f"  max |E - E0| / (E0 - E_min) = {worst / scale:.3e}")
    print(f"  final q = {np.array2string(plant.q, precision=4)}")
    return 0


class _Progress:
    def __init__(self, stream: TextIO, quiet: bool) -> None:
        self.stream = stream
        self.quiet = quiet
        self.t0 = time.perf_counter()

    def __call__(self, msg: str) -> None:
        if not self.quiet:
            print(f"[{time.perf_counter() - self.t0:6.1f} s] {msg}", file=self.stream, flush=True)


def _controllers(text: str) -> List[str]:
    names = [c.strip() for c in text.split(",") if c.strip()]
    if not names:
        raise argparse.ArgumentTypeError("no controller given")
    for n in names:
        if n not in antisway.CONTROLLER_NAMES:
            raise argparse.ArgumentTypeError(f"unknown controller {n!r} (known: {', '.join(antisway.CONTROLLER_NAMES)})")
    if len(set(names)) != len(names):
        raise argparse.ArgumentTypeError("a controller is listed twice")
    return names


def _run(args: argparse.Namespace) -> int:
    from antisway.plotting import plot_results, save_figure
    from antisway.report import (atomic_write_text, details_document, evaluate_claims, metrics_document,
                                 render_report, write_json)

    progress = _Progress(sys.stderr, args.quiet)
    try:
        scenario = antisway.get_scenario(args.scenario)
    except ValueError as exc:  # ScenarioFileError included
        print(f"antisway run: {exc}", file=sys.stderr)
        return 2
    out = args.out or os.path.join("out", scenario.name)
    os.makedirs(out, exist_ok=True)
    progress(f"scenario {scenario.name}: {scenario.duration:g} s, T = {scenario.T:g} s, "
             f"plant step {scenario.plant_step:g} s, disturbance {scenario.disturbance.kind}; output {out}")
    results: Dict[str, Any] = {}
    for k, name in enumerate(args.controllers, 1):
        t0 = time.perf_counter()
        r = antisway.simulate(scenario, name)
        results[name] = r
        progress(f"[{k}/{len(args.controllers)}] {name}: {r.samples} samples in {time.perf_counter() - t0:.2f} s "
                 f"({r.message})")
    claims = evaluate_claims(results)
    write_json(os.path.join(out, "metrics.json"), metrics_document(scenario.name, results))
    write_json(os.path.join(out, "details.json"), details_document(scenario, results, claims))
    atomic_write_text(os.path.join(out, "scenario.toml"), scenario.to_toml())
    progress("wrote metrics.json, details.json, scenario.toml")
    figures: Dict[str, str] = {}
    if not args.no_figures:
        names = [f for f in ("positions", "hook", "payload", "force", "disturbance")
                 if f != "disturbance" or scenario.disturbance.kind == "white_noise"]
        for k, f in enumerate(names, 1):
            fig = plot_results(results, which=[f])[f]
            fn = f"{f}.png"
            save_figure(fig, os.path.join(out, fn))
            figures[f] = fn
            progress(f"figure {k}/{len(names)}: {fn}")
    command = "antisway " + " ".join(shlex.quote(a) for a in args.argv)
    atomic_write_text(os.path.join(out, "report.md"), render_report(scenario, results, claims, figures, command))
    progress("wrote report.md")
    for c in claims:
        progress(f"{c.id}: {c.verdict}")
    return 0


def _parse_params(items: Sequence[str]) -> Dict[str, float]:
    out: Dict[str, float] = {}
    for it in items:
        key, sep, val = it.partition("=")
        if not sep:
            raise ValueError(f"--params entries must be NAME=VALUE, got {it!r}")
        try:
            out[key.strip()] = float(val)
        except ValueError:
            raise ValueError(f"--params {key.strip()}: {val!r} is not a number") from None
    return out


def _zero_dynamics(args: argparse.Namespace) -> int:
    try:
        if args.scenario:
            sc = antisway.get_scenario(args.scenario)
            params, l1n, l2n = sc.plant, sc.nominal.l1, sc.nominal.l2
        else:
            params, l1n, l2n = antisway.CraneParams(), None, None
        over = _parse_params(args.params or [])
        if over:
            params = params.replace(**over)
        if args.l1n is not None:
            l1n = args.l1n
        if args.l2n is not None:
            l2n = args.l2n
        B = antisway.zero_dynamics_matrix(params, l1n, l2n)
    except (ValueError, TypeError) as exc:
        print(f"antisway analyze zero-dynamics: {exc}", file=sys.stderr)
        return 2
    ev = np.linalg.eigvals(B)
    ev = ev[np.lexsort((ev.imag, ev.real))]
    # Rounding leaves ~1e-17 on eigenvalues that are exactly imaginary (no damping): treat a
    # real part within 1e-9 of the spectral radius as zero, i.e. not in the open half-plane.
    tol = 1e-9 * max(1.0, float(np.max(np.abs(ev))))
    max_re = float(np.max(ev.real))
    stable = bool(max_re < -tol)
    marginal = abs(max_re) <= tol
    if args.json:
        print(json.dumps({"params": params.to_dict(), "l1n": l1n if l1n is not None else params.l1,
                          "l2n": l2n if l2n is not None else params.l2, "B": B.tolist(),
                          "eigenvalues": [[float(e.real), float(e.imag)] for e in ev],
                          "max_real_part": max_re, "on_imaginary_axis": marginal,
                          "open_left_half_plane": stable}, indent=2))
        return 0
    print("Zero dynamics on the sliding surface (eq. 16-20), linearised at rest: z = [q_u, qd_u], zd = B z")
    print(f"  plant: {params}")
    print(f"  K_u lengths (controller nominal): l1n = {l1n if l1n is not None else params.l1:g}, "
          f"l2n = {l2n if l2n is not None else params.l2:g}")
    print("B =")
    with np.printoptions(precision=5, suppress=True, linewidth=140):
        print(B)
    print("eigenvalues:")
    for e in ev:
        tc = f"time constant {-1 / e.real:.4g} s" if e.real < -tol else "not decaying"
        print(f"  {e.real:+.6f} {e.imag:+.6f}j   ({tc})")
    print(f"max real part: {max_re:+.6g}")
    verdict = "yes" if stable else ("no (on the imaginary axis: undamped)" if marginal else "no")
    print(f"all eigenvalues in the open left half-plane: {verdict}")
    return 0


def _alias(args: argparse.Namespace) -> int:
    from antisway.study import alias_distances, choose_alias

    d = alias_distances()
    pick = choose_alias(d)
    if args.json:
        print(json.dumps({"distances": d, "closest": pick, "SMC_SAC_ALIAS": antisway.SMC_SAC_ALIAS}, indent=2))
        return 0
    print("mean |log10(ours / paper)| of the 12 indices against the paper's SMC-SAC rows (Tables 2-3, \"ASMC\"):")
    print(f"  {'scenario':12s} {'smc_sac_model':>14s} {'smc_sac_plain':>14s}")
    for sc, row in d.items():
        print(f"  {sc:12s} {row['smc_sac_model']:14.3f} {row['smc_sac_plain']:14.3f}")
    mean = {r: float(np.mean([row[r] for row in d.values()])) for r in ("smc_sac_model", "smc_sac_plain")}
    print(f"  {'mean':12s} {mean['smc_sac_model']:14.3f} {mean['smc_sac_plain']:14.3f}")
    print(f"closest reading: {pick}; antisway.SMC_SAC_ALIAS = {antisway.SMC_SAC_ALIAS!r}")
    return 0


def _sweep(args: argparse.Namespace) -> int:
    from antisway.study import SWEEPS, sweep

    try:
        values = None if args.values is None else [float(v) for v in args.values.split(",")]
        sc = antisway.get_scenario(args.scenario) if args.scenario else None
        rows = sweep(args.kind, values, sc, args.controllers)
    except ValueError as exc:
        print(f"antisway analyze sweep: {exc}", file=sys.stderr)
        return 2
    if args.json:
        print(json.dumps(rows, indent=2, allow_nan=True))
        return 0
    print(f"sweep {args.kind}: {SWEEPS[args.kind][0]}; scenario {rows[0]['scenario'] if rows else '-'}")
    hdr = ("value", "controller", "IAE trolley", "IAE hook", "IAE payload", "ISE trolley", "dist", "max e [cm]",
           "resid e [mm]", "max payload", "chatter x [N/s]", "cond holds")
    print("| " + " | ".join(hdr) + " |")
    print("|" + "|".join("---" for _ in hdr) + "|")
    for r in rows:
        ind = r["indices"]
        cond = r["condition_fraction"]
        print("| " + " | ".join([
            f"{r['value']:g}", r["controller"], f"{ind['trolley_position']['IAE']:.3f}",
            f"{ind['hook_swing']['IAE']:.3f}", f"{ind['payload_swing']['IAE']:.3f}",
            f"{ind['trolley_position']['ISE']:.4f}", f"{r['distance_to_paper']:.2f}",
            f"{100 * max(r['max_tracking_error_m']):.2f}", f"{1000 * max(r['residual_tracking_error_m']):.2f}",
            f"{r['max_payload_swing_rad']:.4f}", f"{r['chattering_N_per_s'][0]:.4g}",
            "-" if cond is None else f"{100 * cond:.1f} %"]) + " |")
    return 0


def _build_parser() -> argparse.ArgumentParser:
    parser = argparse.ArgumentParser(prog="antisway", description=__doc__,
                                     formatter_class=argparse.RawDescriptionHelpFormatter)
    sub = parser.add_subparsers(dest="command", required=True)

    demo = sub.add_parser("demo", help="free-swing energy check of the plant model")
    demo.add_argument("--duration", type=float, default=20.0, help="simulated time [s]")
    demo.add_argument("--dt", type=float, default=1e-3, help="RK4 step [s]")
    demo.set_defaults(func=_demo)

    run = sub.add_parser("run", help="run a scenario with each controller; write metrics, report and figures")
    run.add_argument("scenario", help="scenario1, scenario2 or a scenario file (.toml)")
    run.add_argument("--controllers", type=_controllers, default=list(antisway.DEFAULT_CONTROLLERS),
                     help=f"comma-separated, any of {', '.join(antisway.CONTROLLER_NAMES)} "
                          f"(default {','.join(antisway.DEFAULT_CONTROLLERS)}; smc_sac = {antisway.SMC_SAC_ALIAS})")
    run.add_argument("--out", default=None, help="output folder (default out/SCENARIO_NAME)")
    run.add_argument("--no-figures", action="store_true", help="skip the PNG figures")
    run.add_argument("--quiet", action="store_true", help="no progress messages")
    run.set_defaults(func=_run)

    an = sub.add_parser("analyze", help="analyses: zero-dynamics, alias, sweep")
    asub = an.add_subparsers(dest="analysis", required=True)
    zd = asub.add_parser("zero-dynamics", help="eigenvalues of B (eq. 16-20)")
    zd.add_argument("--scenario", default=None, help="take the true plant and the nominal l1, l2 of a scenario")
    zd.add_argument("--params", nargs="*", metavar="NAME=VALUE", help="CraneParams overrides, e.g. m2=6 l1=1.2")
    zd.add_argument("--l1n", type=float, default=None, help="controller's nominal l1 in K_u (default: the plant's)")
    zd.add_argument("--l2n", type=float, default=None, help="controller's nominal l2 in K_u (default: the plant's)")
    zd.add_argument("--json", action="store_true", help="print JSON")
    zd.set_defaults(func=_zero_dynamics)
    al = asub.add_parser("alias", help="which SMC-SAC reading lies closer to the paper's baseline rows")
    al.add_argument("--json", action="store_true", help="print JSON")
    al.set_defaults(func=_alias)
    sw = asub.add_parser("sweep", help="indices against a parameter the paper omits")
    sw.add_argument("kind", choices=["damping", "trolley_damping", "friction", "noise", "seed"])
    sw.add_argument("--values", default=None, help="comma-separated values (default: the sweep's own)")
    sw.add_argument("--scenario", default=None, help="base scenario (default scenario1; scenario2 for noise, seed)")
    sw.add_argument("--controllers", type=_controllers, default=list(antisway.DEFAULT_CONTROLLERS))
    sw.add_argument("--json", action="store_true", help="print JSON rows")
    sw.set_defaults(func=_sweep)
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
        Exit status: 0 on success, 2 for invalid input.
    """
    argv = list(sys.argv[1:] if argv is None else argv)
    args = _build_parser().parse_args(argv)
    args.argv = argv
    return int(args.func(args))


if __name__ == "__main__":
    sys.exit(main())
