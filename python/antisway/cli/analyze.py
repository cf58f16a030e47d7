"""``antisway analyze``: zero-dynamics, closed-loop, gain-grid, alias, sweep, shaping, cycle-time, sensing (printed, or JSON)."""

from __future__ import annotations

import argparse
import json
import math
import os
from typing import Dict, Sequence

import numpy as np

from antisway._core import CraneParams, zero_dynamics_matrix
from antisway.analysis import closed_loop_analysis, measured_swing_decay
from antisway.cli._common import MAX_WORKERS, bounded, check_output_files, controller_list, fail
from antisway.cli.analyze_sensing import add_parser as add_sensing_parser
from antisway.controllers import DEFAULT_CONTROLLERS, SMC_SAC_ALIAS
from antisway.experiments.cycle_time import DEFAULT_PERIODS_MS, cycle_time_sweep, plot_cycle_time
from antisway.experiments.shaping import delay_robustness, rows_as_dicts, shaping_table
from antisway.experiments.study import SWEEPS, alias_distances, choose_alias, gain_grid, sweep
from antisway.io import atomic_write_text, json_safe
from antisway.plotting import save_figure
from antisway.scenario_file import get_scenario

__all__ = ["MAX_SWEEP_VALUES", "add_parser", "alias", "closed_loop", "cycle_time", "gain_grid_verb", "shaping_verb",
           "sweep_verb", "zero_dynamics"]

#: Most values of ``analyze sweep --values`` (each runs every controller once).
MAX_SWEEP_VALUES = 100


def add_parser(sub: "argparse._SubParsersAction[argparse.ArgumentParser]") -> None:
    """Register the verb and its analyses.

    Parameters
    ----------
    sub : argparse subparsers
        The subcommands of ``antisway``.
    """
    an = sub.add_parser("analyze", help="analyses: zero-dynamics, closed-loop, gain-grid, alias, sweep, shaping, cycle-time, sensing")
    asub = an.add_subparsers(dest="analysis", required=True)
    _add_eigenvalue_parsers(asub)
    _add_gain_and_sweep_parsers(asub)
    _add_shaping_and_cycle_time_parsers(asub)
    add_sensing_parser(asub)


def _add_eigenvalue_parsers(asub: "argparse._SubParsersAction[argparse.ArgumentParser]") -> None:
    """``analyze zero-dynamics`` and ``analyze closed-loop``."""
    zd = asub.add_parser("zero-dynamics", help="eigenvalues of B (eq. 16-20)")
    zd.add_argument("--scenario", default=None, help="take the true plant and the nominal l1, l2 of a scenario")
    zd.add_argument("--params", nargs="*", metavar="NAME=VALUE", help="CraneParams overrides, e.g. m2=6 l1=1.2")
    zd.add_argument("--l1n", type=float, default=None, help="controller's nominal l1 in K_u (default: the plant's)")
    zd.add_argument("--l2n", type=float, default=None, help="controller's nominal l2 in K_u (default: the plant's)")
    zd.add_argument("--json", action="store_true", help="print JSON")
    zd.set_defaults(func=zero_dynamics)
    cl = asub.add_parser("closed-loop", help="eigenvalues of the TDE-LQR closed loop beside ASMC-TDE's zero dynamics")
    cl.add_argument("--scenario", default="scenario1",
                    help="true plant, nominal plant and tde_lqr gains of this scenario (default scenario1)")
    cl.add_argument("--no-measure", action="store_true", help="skip the decay measured on the full sampled loop")
    cl.add_argument("--json", action="store_true", help="print JSON")
    cl.set_defaults(func=closed_loop)


def _add_gain_and_sweep_parsers(asub: "argparse._SubParsersAction[argparse.ArgumentParser]") -> None:
    """``analyze gain-grid``, ``analyze alias`` and ``analyze sweep``."""
    gg = asub.add_parser("gain-grid", help="ASMC-TDE over a grid of Gamma, Lambda, K: the swing that is left")
    gg.add_argument("--scenario", default="scenario1", help="the scenario (default scenario1)")
    gg.add_argument("--controller", default="asmc_tde", choices=["asmc_tde", "smc_sac", "smc_sac_model",
                                                                 "smc_sac_plain"])
    gg.add_argument("--workers", type=bounded(int, 1, MAX_WORKERS), default=None,
                    help=f"threads, in [1, {MAX_WORKERS}] (default one per core)")
    gg.add_argument("--json", action="store_true", help="print JSON rows")
    gg.set_defaults(func=gain_grid_verb)
    al = asub.add_parser("alias", help="which SMC-SAC reading lies closer to the paper's baseline rows")
    al.add_argument("--json", action="store_true", help="print JSON")
    al.set_defaults(func=alias)
    sw = asub.add_parser("sweep", help="indices against a parameter the paper omits")
    sw.add_argument("kind", choices=["damping", "trolley_damping", "friction", "noise", "seed"])
    sw.add_argument("--values", default=None,
                    help=f"comma-separated finite values, at most {MAX_SWEEP_VALUES} (default: the sweep's own)")
    sw.add_argument("--scenario", default=None, help="base scenario (default scenario1; scenario2 for noise, seed)")
    sw.add_argument("--controllers", type=controller_list, default=list(DEFAULT_CONTROLLERS))
    sw.add_argument("--json", action="store_true", help="print JSON rows")
    sw.set_defaults(func=sweep_verb)


def _add_shaping_and_cycle_time_parsers(asub: "argparse._SubParsersAction[argparse.ArgumentParser]") -> None:
    """``analyze shaping`` and ``analyze cycle-time``."""
    sh = asub.add_parser("shaping", help="input-shaping baselines beside the others, and delay against robustness")
    sh.add_argument("--workers", type=bounded(int, 1, MAX_WORKERS), default=None,
                    help=f"threads, in [1, {MAX_WORKERS}] (default one per core)")
    sh.add_argument("--json", action="store_true", help="print JSON")
    sh.set_defaults(func=shaping_verb)
    ct = asub.add_parser("cycle-time", help="every controller across control periods (the paper's section 5.1)")
    ct.add_argument("--scenario", default="scenario1", help="base scenario (default scenario1)")
    ct.add_argument("--controllers", type=controller_list, default=["asmc_tde", "tde_lqr"])
    ct.add_argument("--periods", default=",".join(f"{p:g}" for p in DEFAULT_PERIODS_MS),
                    help="comma-separated control periods in ms (default 1,2,4,6,8,10)")
    ct.add_argument("--substeps", type=bounded(int, 1, 10000), default=4,
                    help="RK4 steps per period, in [1, 10000] (default 4: plant step T/4)")
    ct.add_argument("--scaled-asmc", action="store_true", help="also ASMC-TDE with M_const x T / 2 ms")
    ct.add_argument("--noise-as-given", action="store_true",
                    help="keep white noise's per-sample deviation at every T (default: scaled by sqrt(T0 / T))")
    ct.add_argument("--out", default=None, help="directory for cycle_time.json and cycle_time.png")
    ct.add_argument("--workers", type=bounded(int, 1, MAX_WORKERS), default=None,
                    help=f"threads, in [1, {MAX_WORKERS}] (default one per core)")
    ct.add_argument("--json", action="store_true", help="print JSON rows")
    ct.set_defaults(func=cycle_time)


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


def zero_dynamics(args: argparse.Namespace) -> int:
    """The 8x8 matrix B of eq. 16-20, its eigenvalues and whether they lie in the open left half-plane.

    Parameters
    ----------
    args : argparse.Namespace
        The parsed arguments of ``antisway analyze zero-dynamics``.

    Returns
    -------
    int
        0, or 2 for invalid parameters.
    """
    try:
        if args.scenario:
            sc = get_scenario(args.scenario)
            params, l1n, l2n = sc.plant, sc.nominal.l1, sc.nominal.l2
        else:
            params, l1n, l2n = CraneParams(), None, None
        over = _parse_params(args.params or [])
        if over:
            params = params.replace(**over)
        if args.l1n is not None:
            l1n = args.l1n
        if args.l2n is not None:
            l2n = args.l2n
        B = zero_dynamics_matrix(params, l1n, l2n)
    except (ValueError, TypeError) as exc:
        return fail("analyze zero-dynamics", exc)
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


def closed_loop(args: argparse.Namespace) -> int:
    """Eigenvalues of the TDE-LQR closed loop beside ASMC-TDE's zero dynamics, and the measured decay.

    Parameters
    ----------
    args : argparse.Namespace
        The parsed arguments of ``antisway analyze closed-loop``.

    Returns
    -------
    int
        0, or 2 for an unknown scenario.
    """
    try:
        cl = closed_loop_analysis(args.scenario)
        measured = [] if args.no_measure else [measured_swing_decay(args.scenario, c) for c in ("asmc_tde", "tde_lqr")]
    except ValueError as exc:
        return fail("analyze closed-loop", exc)
    if args.json:
        print(json.dumps({**cl.to_dict(), "measured_decay": measured}, indent=2, allow_nan=True))
        return 0

    def show(ev: np.ndarray) -> None:
        for e in ev:
            print(f"    {e.real:+.6f} {e.imag:+.6f}j")

    sc = get_scenario(args.scenario)
    print(f"Closed-loop linearisation at rest, scenario {cl.scenario}")
    print(f"  plant:   {sc.plant}")
    print(f"  nominal: {sc.nominal}")
    print("TDE-LQR gain K (rows x, y; z = [e_a, ed_a, th_hook, th_payload, thd_hook, thd_payload]):")
    with np.printoptions(precision=5, suppress=True, linewidth=140):
        print(cl.gain)
    for j, ax in enumerate("xy"):
        print(f"TDE-LQR, {ax} axis: log(z) / T of the eigenvalues z of Phi - G K (true plant, gain designed on the nominal):")
        show(cl.tde_lqr_true[j])
    for j, ax in enumerate("xy"):
        print(f"TDE-LQR, {ax} axis, nominal plant (the design): max real part "
              f"{float(np.max(cl.tde_lqr_nominal[j].real)):+.6f}")
    print("ASMC-TDE zero dynamics on the sliding surface (eq. 16-20), true plant, nominal lengths in K_u:")
    show(cl.zero_dynamics)
    print(f"slowest real part: TDE-LQR {cl.tde_lqr_slowest:+.6g} 1/s, ASMC-TDE zero dynamics "
          f"{cl.zero_dynamics_slowest:+.6g} 1/s; ratio {cl.ratio:.4g}")
    for m in measured:
        print(f"measured on the full sampled loop ({m['controller']}, reference held, no disturbance): swing envelope "
              f"decays at {m['rate']:+.4g} 1/s (fit over {m['windows']} windows of 3 s)")
    if measured:
        print("  (Phi - G K assumes the linear inner-loop model (one-sample lag); the measured rate "
              "includes its delay and finite M_const)")
    return 0


def gain_grid_verb(args: argparse.Namespace) -> int:
    """ASMC-TDE (or an SMC-SAC reading) over a grid of Gamma, Lambda, K: the swing that is left.

    Parameters
    ----------
    args : argparse.Namespace
        The parsed arguments of ``antisway analyze gain-grid``.

    Returns
    -------
    int
        0, or 2 for an unknown scenario.
    """
    try:
        sc = get_scenario(args.scenario)
    except ValueError as exc:
        return fail("analyze gain-grid", exc)
    rows = gain_grid(sc, controller=args.controller, workers=args.workers)
    if args.json:
        print(json.dumps(rows, indent=2, allow_nan=True))
        return 0
    print(f"{args.controller} on {sc.name} over Gamma x Lambda x K (same value on both axes, M_const as in the "
          f"scenario): {len(rows)} gain sets")
    hdr = ("Gamma", "Lambda", "K", "status", "settled hook [rad]", "settled payload [rad]", "residual payload [rad]",
           "max e transport [cm]", "peak F x/y [N]")
    print("| " + " | ".join(hdr) + " |")
    print("|" + "|".join("---" for _ in hdr) + "|")
    for r in rows:
        print(f"| {r['Gamma']:g} | {r['Lambda']:g} | {r['K']:g} | {r['status'].lower()} | "
              f"{r['settled_hook_rad']:.4f} | {r['settled_payload_rad']:.4f} | {r['residual_payload_rad']:.4f} | "
              f"{100 * r['transport_error_m']:.2f} | {r['peak_force_x_N']:.3g} / {r['peak_force_y_N']:.3g} |")
    ok = [r for r in rows if r["completed"]]
    key = "settled_payload_rad" if sc.disturbance.kind != "white_noise" else "residual_payload_rad"
    if ok:
        lo = min(ok, key=lambda r: r[key])
        hi = max(ok, key=lambda r: r[key])
        print(f"{len(ok)} of {len(rows)} completed; {key.replace('_', ' ')}: smallest {lo[key]:.4f} rad (Gamma "
              f"{lo['Gamma']:g}, Lambda {lo['Lambda']:g}, K {lo['K']:g}), largest {hi[key]:.4f} rad")
    return 0


def alias(args: argparse.Namespace) -> int:
    """The measurement behind the ``smc_sac`` alias.

    Parameters
    ----------
    args : argparse.Namespace
        The parsed arguments of ``antisway analyze alias``.

    Returns
    -------
    int
        0.
    """
    d = alias_distances()
    pick = choose_alias(d)
    if args.json:
        print(json.dumps({"distances": d, "closest": pick, "SMC_SAC_ALIAS": SMC_SAC_ALIAS}, indent=2))
        return 0
    print("mean |log10(ours / paper)| of the 12 indices against the paper's SMC-SAC rows (Tables 2-3, \"ASMC\"):")
    print(f"  {'scenario':12s} {'smc_sac_model':>14s} {'smc_sac_plain':>14s}")
    for sc, row in d.items():
        print(f"  {sc:12s} {row['smc_sac_model']:14.3f} {row['smc_sac_plain']:14.3f}")
    mean = {r: float(np.mean([row[r] for row in d.values()])) for r in ("smc_sac_model", "smc_sac_plain")}
    print(f"  {'mean':12s} {mean['smc_sac_model']:14.3f} {mean['smc_sac_plain']:14.3f}")
    print(f"closest reading: {pick}; SMC_SAC_ALIAS = {SMC_SAC_ALIAS!r}")
    return 0


def sweep_verb(args: argparse.Namespace) -> int:
    """Indices against a parameter the paper omits.

    Parameters
    ----------
    args : argparse.Namespace
        The parsed arguments of ``antisway analyze sweep``.

    Returns
    -------
    int
        0, or 2 for invalid input.
    """
    try:
        values = None if args.values is None else [float(v) for v in args.values.split(",")]
        if values is not None and (len(values) > MAX_SWEEP_VALUES or not all(math.isfinite(v) for v in values)):
            raise ValueError(f"--values must be at most {MAX_SWEEP_VALUES} finite numbers, got {args.values!r}")
        sc = get_scenario(args.scenario) if args.scenario else None
        rows = sweep(args.kind, values, sc, args.controllers)
    except ValueError as exc:
        return fail("analyze sweep", exc)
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


def shaping_verb(args: argparse.Namespace) -> int:
    """The input-shaping study of docs/input_shaping.md, as two Markdown tables (or JSON).

    Parameters
    ----------
    args : argparse.Namespace
        The parsed arguments.

    Returns
    -------
    int
        0.
    """
    table = shaping_table(max_workers=args.workers)
    delay = delay_robustness(max_workers=args.workers)
    if args.json:
        print(json.dumps({"table": rows_as_dicts(table), "delay": rows_as_dicts(delay)}, indent=1))
        return 0
    print("| scenario | true l1 | controller | transport time [s] | residual payload swing [rad] | "
          "max tracking error [m] | residual tracking error [m] | peak force [N] | RMS force [N] | "
          "chattering [N/s] |")
    print("| --- | --- | --- | ---: | ---: | ---: | ---: | ---: | ---: | ---: |")
    for r in table:
        print(f"| {r.scenario} | {1 + r.cable_error:.1f} m | {r.controller} | {r.transport_time_s:.2f} | "
              f"{r.residual_payload_swing_rad:.2e} | {r.max_tracking_error_m:.3f} | {r.residual_tracking_error_m:.1e} | "
              f"{r.force_peak_N:.1f} | {r.force_rms_N:.2f} | {r.chattering_N_per_s:.3g} |")
    print()
    print("| shaper | true l1 | delay [s] | predicted residual (slow mode) | residual payload swing [rad] | "
          "residual hook swing [rad] | transport time [s] |")
    print("| --- | --- | ---: | ---: | ---: | ---: | ---: |")
    for d in delay:
        print(f"| {d.shaper} | {1 + d.cable_error:.1f} m | {d.delay_s:.3f} | {d.predicted_residual:.3f} | "
              f"{d.residual_payload_swing_rad:.2e} | {d.residual_hook_swing_rad:.2e} | {d.transport_time_s:.2f} |")
    return 0

def cycle_time(args: argparse.Namespace) -> int:
    """The table of the controllers across control periods, and its figure.

    Parameters
    ----------
    args : argparse.Namespace
        The parsed arguments of ``antisway analyze cycle-time``.

    Returns
    -------
    int
        0, or 2 for invalid arguments (a period outside a controller's range included).
    """
    try:
        periods = [float(p) for p in args.periods.split(",") if p.strip()]
        if not periods:
            raise ValueError("--periods: give at least one period in ms")
        if args.out:  # before the sweep
            check_output_files(args.out, ("cycle_time.json", "cycle_time.md", "cycle_time.png"), f"--out {args.out}")
        res = cycle_time_sweep(args.scenario, args.controllers, periods, substeps=args.substeps,
                               scaled_asmc=args.scaled_asmc, workers=args.workers,
                               noise_as_given=args.noise_as_given)
    except (ValueError, TypeError, OSError) as exc:
        return fail("analyze cycle-time", exc)
    if args.json:
        print(json.dumps(json_safe(res.to_dict()), indent=2))
    else:
        print(f"{res.scenario}: plant step T/{args.substeps}; targets ({res.kind}) against ASMC-TDE at 2 ms")
        print(res.table_markdown())
    if args.out:
        os.makedirs(args.out, exist_ok=True)
        atomic_write_text(os.path.join(args.out, "cycle_time.json"), json.dumps(json_safe(res.to_dict()), indent=2) + "\n")
        atomic_write_text(os.path.join(args.out, "cycle_time.md"), res.table_markdown() + "\n")
        fig = plot_cycle_time(res)
        save_figure(fig, os.path.join(args.out, "cycle_time.png"), dpi=120)  # atomic, as every output
        print(f"wrote {args.out}/cycle_time.json, cycle_time.md, cycle_time.png")
    return 0
