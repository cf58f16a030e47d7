"""Command line of antisway (``antisway --help``).

``antisway run scenario1|scenario2|FILE.toml [--controllers ...] [--gains FILE.toml] [--out DIR]``
    Runs the scenario with each controller and writes ``metrics.json``, ``details.json``,
    ``report.md``, ``scenario.toml``, the paper's figures and the swing envelope (PNG) into DIR.
``antisway analyze zero-dynamics [--scenario S] [--params k=v ...]``
    The 8x8 matrix B of eq. 16-20, its eigenvalues and whether they lie in the open left
    half-plane.
``antisway analyze closed-loop [--scenario S]``
    Eigenvalues of the TDE-LQR closed loop (``A - B K``, true plant) beside ASMC-TDE's zero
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
    from antisway.report import (atomic_write_text, details_document, evaluate_claims, evaluate_targets,
                                 metrics_document, render_report, write_json)

    progress = _Progress(sys.stderr, args.quiet)
    try:
        scenario = antisway.get_scenario(args.scenario)
        if args.gains:
            scenario = _with_gains(scenario, args.gains)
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
    targets = closed_loop = None
    if "tde_lqr" in results:
        from antisway.analysis import closed_loop_analysis

        closed_loop = closed_loop_analysis(scenario, measure=[c for c in ("asmc_tde", "tde_lqr") if c in results])
        targets = evaluate_targets(scenario, results, closed_loop=closed_loop)
    write_json(os.path.join(out, "metrics.json"), metrics_document(scenario.name, results))
    write_json(os.path.join(out, "details.json"), details_document(scenario, results, claims, targets, closed_loop))
    atomic_write_text(os.path.join(out, "scenario.toml"), scenario.to_toml())
    progress("wrote metrics.json, details.json, scenario.toml")
    figures: Dict[str, str] = {}
    if not args.no_figures:
        names = [f for f in ("positions", "hook", "payload", "force", "disturbance", "swing")
                 if f != "disturbance" or scenario.disturbance.kind == "white_noise"]
        for k, f in enumerate(names, 1):
            fig = plot_results(results, which=[f])[f]
            fn = f"{f}.png"
            save_figure(fig, os.path.join(out, fn))
            figures[f] = fn
            progress(f"figure {k}/{len(names)}: {fn}")
    command = "antisway " + " ".join(shlex.quote(a) for a in args.argv)
    atomic_write_text(os.path.join(out, "report.md"),
                      render_report(scenario, results, claims, figures, command, targets, closed_loop))
    progress("wrote report.md")
    for c in claims:
        progress(f"{c.id}: {c.verdict}")
    for t in targets or ():
        progress(f"TDE-LQR {t.id} {t.verdict}: {t.target}: {t.measured} ({t.threshold})")
    return 0


def _with_gains(scenario: "antisway.Scenario", path: str) -> "antisway.Scenario":
    """The scenario with the [gains.FAMILY] tables that a scenario file sets."""
    from antisway.tuning import apply_gains_file

    return apply_gains_file(scenario, path)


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


def _closed_loop(args: argparse.Namespace) -> int:
    from antisway.analysis import closed_loop_analysis, measured_swing_decay

    try:
        cl = closed_loop_analysis(args.scenario)
        measured = [] if args.no_measure else [measured_swing_decay(args.scenario, c) for c in ("asmc_tde", "tde_lqr")]
    except ValueError as exc:
        print(f"antisway analyze closed-loop: {exc}", file=sys.stderr)
        return 2
    if args.json:
        print(json.dumps({**cl.to_dict(), "measured_decay": measured}, indent=2, allow_nan=True))
        return 0

    def show(ev: np.ndarray) -> None:
        for e in ev:
            print(f"    {e.real:+.6f} {e.imag:+.6f}j")

    sc = antisway.get_scenario(args.scenario)
    print(f"Closed-loop linearisation at rest, scenario {cl.scenario}")
    print(f"  plant:   {sc.plant}")
    print(f"  nominal: {sc.nominal}")
    print("TDE-LQR gain K (rows x, y; z = [e_a, ed_a, th_hook, th_payload, thd_hook, thd_payload]):")
    with np.printoptions(precision=5, suppress=True, linewidth=140):
        print(cl.gain)
    for j, ax in enumerate("xy"):
        print(f"TDE-LQR, {ax} axis: eigenvalues of A - B K (true plant, gain designed on the nominal):")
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
        print("  (A - B K assumes the TDE inner loop delivers the commanded acceleration exactly; the measured rate "
              "includes its delay and finite M_const)")
    return 0


def _gain_grid(args: argparse.Namespace) -> int:
    from antisway.study import gain_grid

    try:
        sc = antisway.get_scenario(args.scenario)
    except ValueError as exc:
        print(f"antisway analyze gain-grid: {exc}", file=sys.stderr)
        return 2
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


def _pair_arg(text: str) -> tuple:
    try:
        vals = tuple(float(v) for v in text.split(","))
    except ValueError:
        raise argparse.ArgumentTypeError(f"expected two comma-separated numbers, got {text!r}") from None
    if len(vals) != 2 or not all(math.isfinite(v) and v > 0 for v in vals):
        raise argparse.ArgumentTypeError(f"expected two comma-separated numbers > 0, got {text!r}")
    return vals


class _Cluster:
    """An executor from ``--scheduler``/``--workers``: a dask.distributed client's executor for
    an address ("local[:N]" starts a LocalCluster here), else None (the default process pool)."""

    def __init__(self, scheduler: Optional[str], workers: Optional[int]) -> None:
        self.client: Any = None
        self.cluster: Any = None
        self.executor: Any = None
        self.workers = workers
        if not scheduler:
            return
        from dask.distributed import Client, LocalCluster

        if scheduler == "local" or scheduler.startswith("local:"):
            n = int(scheduler.partition(":")[2] or workers or os.cpu_count() or 1)
            self.cluster = LocalCluster(n_workers=n, threads_per_worker=1, processes=True, dashboard_address=None)
            self.client = Client(self.cluster)
        else:
            self.client = Client(scheduler)
        self.executor = self.client.get_executor()
        self.workers = None
        n = len(self.client.scheduler_info().get("workers", {}))
        self.label = f"dask.distributed scheduler {self.client.scheduler.address} ({n} workers)"

    def describe(self) -> str:
        if self.client is None:
            return f"local process pool ({self.workers or os.cpu_count()} workers)" if self.workers != 1 else "serial"
        return self.label

    def close(self) -> None:
        if self.client is not None:
            self.client.close()
        if self.cluster is not None:
            self.cluster.close()


def _tune(args: argparse.Namespace) -> int:
    from antisway.report import atomic_write_text, write_json
    from antisway.tuning import CostSpec, tune

    progress = _Progress(sys.stderr, args.quiet)
    try:
        scenarios = [antisway.get_scenario(s.strip()) for s in args.scenarios.split(",") if s.strip()]
        if args.duration is not None:
            scenarios = [s.replace(duration=args.duration) for s in scenarios]
        cost = CostSpec(hook_weight=args.weights[0], payload_weight=args.weights[1], force_limit=args.force_limit,
                        chattering_limit=args.chattering_limit)
    except ValueError as exc:
        print(f"antisway tune: {exc}", file=sys.stderr)
        return 2
    out = args.out or os.path.join("out", f"tuned_{args.controller}.toml")
    os.makedirs(os.path.dirname(os.path.abspath(out)), exist_ok=True)
    cluster = _Cluster(args.scheduler, args.workers)
    try:
        res = tune(args.controller, scenarios, budget=args.budget, seed=args.seed, cost=cost,
                   executor=cluster.executor, workers=cluster.workers, progress=progress, sigma0=args.sigma,
                   population_size=args.popsize)
    except ValueError as exc:
        print(f"antisway tune: {exc}", file=sys.stderr)
        return 2
    finally:
        cluster.close()
    res.command = "antisway " + " ".join(shlex.quote(a) for a in args.argv)
    stem = out[:-5] if out.endswith(".toml") else out
    atomic_write_text(out, res.to_toml())
    atomic_write_text(stem + ".history.csv", res.history_frame().to_csv(index=False))
    write_json(stem + ".json", res.to_dict())
    progress(f"wrote {out}, {stem}.history.csv, {stem}.json")
    print(f"{args.controller}: best cost {res.best_cost:.6g} (start {res.start_cost:.6g}) at evaluation "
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
    print(f"run it: antisway run {out}")
    return 0


def _campaign(args: argparse.Namespace) -> int:
    from antisway.campaign import load_campaign_config, run_campaign, write_campaign

    progress = _Progress(sys.stderr, args.quiet)
    try:
        cfg = load_campaign_config(args.config)
        if args.n is not None:
            cfg = cfg.replace(n=args.n)
    except ValueError as exc:  # CampaignConfigError included
        print(f"antisway campaign: {exc}", file=sys.stderr)
        return 2
    cluster = _Cluster(args.scheduler, args.workers)
    try:
        res = run_campaign(cfg, executor=cluster.executor, workers=cluster.workers, progress=progress)
    finally:
        cluster.close()
    if cluster.client is not None:
        res.executor = res.summary["executor"] = cluster.describe()
    command = "antisway " + " ".join(shlex.quote(a) for a in args.argv)
    names = write_campaign(res, args.out, command=command, figures=not args.no_figures)
    progress(f"wrote {', '.join(names)} into {args.out}")
    for c, d in res.summary["controllers"].items():
        f = d["failures"]
        p = d["percentiles"]
        print(f"{c}: {d['runs']} runs, {f['diverged']} diverged, {f['any']} missed a target; transport error p50/p95 "
              f"{100 * p['transport_error_m']['p50']:.2f}/{100 * p['transport_error_m']['p95']:.2f} cm, residual "
              f"payload p50/p95 {p['residual_payload_rad']['p50']:.3g}/{p['residual_payload_rad']['p95']:.3g} rad")
    print(f"{res.summary['n'] * len(cfg.controllers)} runs in {res.wall_time_s:.1f} s on {res.executor}")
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
    run.add_argument("--gains", default=None, metavar="FILE.toml",
                     help="take the controllers' gains from the [gains] tables of this scenario file "
                          "(e.g. written by antisway tune)")
    run.add_argument("--no-figures", action="store_true", help="skip the PNG figures")
    run.add_argument("--quiet", action="store_true", help="no progress messages")
    run.set_defaults(func=_run)

    tu = sub.add_parser("tune", help="search a controller's gains by CMA-ES; write them as a scenario file")
    tu.add_argument("controller", choices=list(antisway.CONTROLLER_NAMES))
    tu.add_argument("--scenarios", default="scenario1,scenario2",
                    help="comma-separated presets or scenario files of the cost (default scenario1,scenario2)")
    tu.add_argument("--budget", type=int, default=100, help="gain sets evaluated, the start included (default 100)")
    tu.add_argument("--seed", type=int, default=0, help="seed of the search (default 0)")
    tu.add_argument("--out", default=None, help="output scenario file (default out/tuned_CONTROLLER.toml); "
                                                "FILE.history.csv and FILE.json beside it")
    tu.add_argument("--weights", type=_pair_arg, default=(1.0, 1.0), metavar="W_HOOK,W_PAYLOAD",
                    help="weights of the hook and payload ITAE (default 1,1)")
    tu.add_argument("--force-limit", type=_pair_arg, default=(35.0, 180.0), metavar="FX,FY",
                    help="peak force per axis above which the penalty starts [N] (default 35,180)")
    tu.add_argument("--chattering-limit", type=_pair_arg, default=None, metavar="CX,CY",
                    help="chattering per axis above which a penalty starts [N/s] (default: none)")
    tu.add_argument("--duration", type=float, default=None, help="override the scenarios' duration [s]")
    tu.add_argument("--sigma", type=float, default=0.3, help="initial CMA-ES step in log10 units (default 0.3)")
    tu.add_argument("--popsize", type=int, default=None, help="population per generation (default CMA-ES's)")
    tu.add_argument("--workers", type=int, default=None, help="local worker processes (default: one per core)")
    tu.add_argument("--scheduler", default=None, metavar="ADDRESS",
                    help="run on a dask.distributed scheduler (tcp://host:port; 'local[:N]' starts a LocalCluster)")
    tu.add_argument("--quiet", action="store_true", help="no progress messages")
    tu.set_defaults(func=_tune)

    ca = sub.add_parser("campaign", help="Monte-Carlo robustness campaign from a configuration file")
    ca.add_argument("config", help="campaign configuration (TOML; see python/antisway/campaign.py)")
    ca.add_argument("--out", required=True, help="output folder")
    ca.add_argument("--n", type=int, default=None, help="override the number of scenarios")
    ca.add_argument("--workers", type=int, default=None, help="local worker processes (default: one per core; "
                                                              "1 = serial)")
    ca.add_argument("--scheduler", default=None, metavar="ADDRESS",
                    help="run on a dask.distributed scheduler (tcp://host:port; 'local[:N]' starts a LocalCluster)")
    ca.add_argument("--no-figures", action="store_true", help="skip the box plots")
    ca.add_argument("--quiet", action="store_true", help="no progress messages")
    ca.set_defaults(func=_campaign)

    an = sub.add_parser("analyze", help="analyses: zero-dynamics, closed-loop, gain-grid, alias, sweep")
    asub = an.add_subparsers(dest="analysis", required=True)
    zd = asub.add_parser("zero-dynamics", help="eigenvalues of B (eq. 16-20)")
    zd.add_argument("--scenario", default=None, help="take the true plant and the nominal l1, l2 of a scenario")
    zd.add_argument("--params", nargs="*", metavar="NAME=VALUE", help="CraneParams overrides, e.g. m2=6 l1=1.2")
    zd.add_argument("--l1n", type=float, default=None, help="controller's nominal l1 in K_u (default: the plant's)")
    zd.add_argument("--l2n", type=float, default=None, help="controller's nominal l2 in K_u (default: the plant's)")
    zd.add_argument("--json", action="store_true", help="print JSON")
    zd.set_defaults(func=_zero_dynamics)
    cl = asub.add_parser("closed-loop", help="eigenvalues of the TDE-LQR closed loop beside ASMC-TDE's zero dynamics")
    cl.add_argument("--scenario", default="scenario1",
                    help="true plant, nominal plant and tde_lqr gains of this scenario (default scenario1)")
    cl.add_argument("--no-measure", action="store_true", help="skip the decay measured on the full sampled loop")
    cl.add_argument("--json", action="store_true", help="print JSON")
    cl.set_defaults(func=_closed_loop)
    gg = asub.add_parser("gain-grid", help="ASMC-TDE over a grid of Gamma, Lambda, K: the swing that is left")
    gg.add_argument("--scenario", default="scenario1", help="the scenario (default scenario1)")
    gg.add_argument("--controller", default="asmc_tde", choices=["asmc_tde", "smc_sac", "smc_sac_model",
                                                                 "smc_sac_plain"])
    gg.add_argument("--workers", type=int, default=None, help="threads (default one per core)")
    gg.add_argument("--json", action="store_true", help="print JSON rows")
    gg.set_defaults(func=_gain_grid)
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
