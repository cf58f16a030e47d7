"""Measures on runs and plants: Tables 2-3 of a set of runs, the flat summary of a run, and the
closed-loop eigenvalues.

:func:`compare`
    Tables 2-3 of the paper for a set of runs, with the % change of each index.
:func:`run_summary`
    One run as a flat ``{name: number}`` row: the paper's 12 indices, the targets of
    docs/beyond.md (tracking error during transport and at the end, the swing that is left
    ``settle_delay`` seconds after the reference has arrived, the residual payload swing), the
    force and its chattering. Tuning and the Monte-Carlo campaigns (:mod:`antisway.experiments`)
    compute it inside the worker (:func:`summary_run`), so only the row travels back.
:func:`closed_loop_analysis`
    Why TDE-LQR damps the swing and ASMC-TDE does not, as eigenvalues: ``Phi - G K`` of the
    per-axis discrete design model (``tde_lqr_axis_model``: the swing sampled at ``T`` with the
    inner loop's one-sample lag) of the scenario's *true* plant with the gain the controller
    designed on its *nominal* plant, as ``log(z) / T`` [1/s], beside the zero dynamics of
    ASMC-TDE on its sliding surface (eq. 16-20, ``zero_dynamics_matrix``) for the same plant.
:func:`measured_swing_decay`
    The same slowest decay rate measured on the full nonlinear, sampled closed loop (the
    eigenvalues above assume the linear inner-loop model).
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from typing import TYPE_CHECKING, Any, Dict, Iterable, List, Mapping, Sequence, Tuple, Union

import numpy as np

from antisway import _core
from antisway._core import CraneParams, Disturbance
from antisway.io import PathLike
from antisway.metrics import INDICES, OUTPUT_LABELS, OUTPUTS, RESIDUAL_WINDOW_S, SETTLE_BAND_M
from antisway.result import SimulationResult
from antisway.scenario import Scenario
from antisway.scenario_file import get_scenario
from antisway.sensing import sensing_row, uses_sensing
from antisway.simulation import ControllerSpec, simulate

if TYPE_CHECKING:  # pragma: no cover - third-party types only
    import pandas

__all__ = [
    "ClosedLoopAnalysis",
    "SETTLE_DELAY_S",
    "closed_loop_analysis",
    "compare",
    "measured_swing_decay",
    "run_summary",
    "summary_run",
]

#: The swing target starts this long after the reference has arrived [s] (t > 40 s for the 30 s move).
SETTLE_DELAY_S = 10.0
_OUTS = (("trolley", "trolley_position"), ("hook", "hook_swing"), ("payload", "payload_swing"))


def _max_abs(a: np.ndarray) -> float:
    return float(np.max(np.abs(a))) if a.size else math.nan


def _swing_columns(m) -> Dict[str, Any]:
    """The swing and payload measures of :func:`run_summary` over the whole run and its residual window."""
    return {"max_hook_rad": float(m.max_hook_swing_rad), "max_payload_rad": float(m.max_payload_swing_rad),
            "residual_hook_rad": float(m.residual_hook_swing_rad),
            "residual_payload_rad": float(m.residual_payload_swing_rad),
            "payload_position_error_m": float(m.payload_position_error_m), "settle_time_s": float(m.settle_time_s)}


def _force_columns(m, result: SimulationResult) -> Dict[str, Any]:
    """The force measures of :func:`run_summary` per axis, then the saturated and faulty counts."""
    row: Dict[str, Any] = {}
    for j, ax in enumerate("xy"):
        row[f"peak_force_{ax}_N"] = float(m.force_peak_N[j])
        row[f"rms_force_{ax}_N"] = float(m.force_rms_N[j])
        row[f"chattering_{ax}_N_per_s"] = float(m.chattering_N_per_s[j])
    row["max_force_step_x_N"], row["max_force_step_y_N"] = (float(v) for v in m.max_force_step_N)
    row["saturated_samples"] = int(result.saturated_samples)
    row["faulty_samples"] = int(result.faulty_samples)
    row["holding_samples"] = int(result.holding_samples)
    row["fault_latched_samples"] = int(result.fault_latched_samples)
    return row


def run_summary(result: SimulationResult, settle_delay: float = SETTLE_DELAY_S,
                residual_window: float = RESIDUAL_WINDOW_S, settle_band: float = SETTLE_BAND_M) -> Dict[str, Any]:
    """One run as a flat row of plain numbers (the unit of tuning and campaigns).

    Parameters
    ----------
    result : SimulationResult
        A run (a diverged one too: its measures cover the samples written).
    settle_delay : float, optional
        The settled swing is measured for ``t > arrival + settle_delay`` [s].
    residual_window : float, optional
        Length of the final window of the residual measures [s]
        (:data:`antisway.metrics.RESIDUAL_WINDOW_S`, 5 s).
    settle_band : float, optional
        Band around the goal of ``settle_time_s`` [m] (:data:`antisway.metrics.SETTLE_BAND_M`).

    Returns
    -------
    dict
        ``controller``, ``status`` (the ``SimulationStatus`` name), ``completed`` (the whole
        duration was simulated), ``success`` (completed with every controller sample valid),
        ``t_end``; ``{trolley,hook,payload}_
        {ISE,ITSE,IAE,ITAE}``; ``max_error_{x,y}_m``; ``transport_error_m`` (max ``|e_a|``
        over both axes for ``t <= arrival``); ``final_error_m`` (the same over the last
        ``residual_window``); ``settled_hook_rad``, ``settled_payload_rad`` (max ``|th|`` for
        ``t > arrival + settle_delay``; NaN when the run ends before); ``max_hook_rad``,
        ``max_payload_rad``, ``residual_hook_rad``, ``residual_payload_rad``;
        ``payload_position_error_m``, ``settle_time_s`` (:func:`antisway.metrics.settle_time`);
        ``peak_force_{x,y}_N``, ``rms_force_{x,y}_N``, ``chattering_{x,y}_N_per_s``,
        ``max_force_step_{x,y}_N``; ``saturated_samples``, ``faulty_samples`` (of them
        ``holding_samples`` and ``fault_latched_samples``); with a sensing chain
        (:func:`antisway.sensing.uses_sensing`) also :func:`antisway.sensing.sensing_row`.
        Every measure is of the true plant state.
    """
    m = result.metrics(residual_window=residual_window, settle_band=settle_band)
    t = result.time
    arrival = float(result.scenario.arrival_time)
    e = result.tracking_error
    q = result.q
    row: Dict[str, Any] = {
        "controller": str(result.controller_name),
        "status": str(result.status.name),
        "completed": bool(result.completed),
        "success": bool(result.success),
        "t_end": float(result.t_end),
    }
    for short, key in _OUTS:
        for idx, v in m.indices[key].items():
            row[f"{short}_{idx}"] = float(v)
    row["max_error_x_m"], row["max_error_y_m"] = (float(v) for v in m.max_tracking_error_m)
    row["transport_error_m"] = _max_abs(e[t <= arrival + 1e-12])
    row["final_error_m"] = float(max(m.residual_tracking_error_m))
    settled = t > arrival + settle_delay + 1e-12
    row["settled_hook_rad"] = _max_abs(q[settled, 2:4]) if result.completed else math.nan
    row["settled_payload_rad"] = _max_abs(q[settled, 4:6]) if result.completed else math.nan
    row.update(_swing_columns(m))
    row.update(_force_columns(m, result))
    if uses_sensing(result.scenario):
        row.update(sensing_row(result))
    return row


def summary_run(scenario: Union[Scenario, PathLike], controller: ControllerSpec,
                settle_delay: float = SETTLE_DELAY_S) -> Dict[str, Any]:
    """Simulate and keep only the :func:`run_summary` row: the worker side of batch studies.

    A full 50 s log is about 8 MB; a row is about 1 kB. Module-level, so process pools and
    ``dask.distributed`` can pickle it.

    Parameters
    ----------
    scenario : Scenario, str or path
        The scenario.
    controller : str or Controller
        The controller.
    settle_delay : float, optional
        Passed to :func:`run_summary`.

    Returns
    -------
    dict
        The row.
    """
    return run_summary(simulate(scenario, controller), settle_delay=settle_delay)


def _named(results: Union[Mapping[str, SimulationResult], Iterable[SimulationResult]]) -> Dict[str, SimulationResult]:
    if isinstance(results, Mapping):
        return dict(results)
    out: Dict[str, SimulationResult] = {}
    for r in results:
        if r.controller_name in out:
            raise ValueError(f"two results are named {r.controller_name!r}; pass a dict to name them")
        out[r.controller_name] = r
    return out


def compare(
    results: Union[Mapping[str, SimulationResult], Iterable[SimulationResult]],
    proposed: str = "asmc_tde",
) -> "pandas.DataFrame":
    """Tables 2-3 of the paper for a set of runs, with the % change of each index.

    Parameters
    ----------
    results : dict or iterable of SimulationResult
        Runs by controller name (an iterable is keyed by ``controller_name``).
    proposed : str, optional
        The controller whose change is reported against each other one (the paper: ASMC-TDE
        against SMC-SAC).

    Returns
    -------
    pandas.DataFrame
        Index (output, row), columns ISE, ITSE, IAE, ITAE. Per output one row per controller
        with its index values, then for each other controller B a row
        ``"<proposed> vs B [%]"`` holding ``100 (proposed - B) / B`` (negative = reduction;
        the paper's "reduced by 60.4 %" is -60.4 here). Without ``proposed`` among the
        results, no % rows.
    """
    import pandas as pd  # only when asked: importing antisway does not import pandas

    named = _named(results)
    rows: List[Tuple[str, str]] = []
    data: List[List[float]] = []
    tables = {k: r.metrics().index_table() for k, r in named.items()}
    for out in OUTPUTS:
        label = OUTPUT_LABELS[out]
        for k, tab in tables.items():
            rows.append((label, k))
            data.append([tab[out][i] for i in INDICES])
        if proposed in tables:
            for k, tab in tables.items():
                if k == proposed:
                    continue
                rows.append((label, f"{proposed} vs {k} [%]"))
                data.append([_pct(tables[proposed][out][i], tab[out][i]) for i in INDICES])
    index = pd.MultiIndex.from_tuples(rows, names=["output", "row"])
    return pd.DataFrame(data, index=index, columns=list(INDICES))


def _pct(new: float, base: float) -> float:
    return 100.0 * (new - base) / base if base != 0 else math.nan


def _sorted(ev: np.ndarray) -> np.ndarray:
    return ev[np.lexsort((ev.imag, ev.real))]


def _ev_list(ev: np.ndarray) -> List[List[float]]:
    return [[float(e.real), float(e.imag)] for e in ev]


@dataclass(frozen=True)
class ClosedLoopAnalysis:
    """Closed-loop eigenvalues of TDE-LQR beside the zero dynamics of ASMC-TDE, one plant.

    Attributes
    ----------
    scenario : str
        Name of the scenario whose plant and nominal parameters were used.
    gain : numpy.ndarray, shape (2, 7)
        The discrete TDE-LQR gain (rows x, y), designed on the nominal plant.
    tde_lqr_true : numpy.ndarray, shape (2, 7), complex
        ``log(z) / T`` of the eigenvalues ``z`` of ``Phi - G K`` per axis (x with ``d_1, d_3``,
        y with ``d_2, d_4``; the lag gain of the true moving mass) for the true plant, sorted
        by real part [1/s].
    tde_lqr_nominal : numpy.ndarray, shape (2, 7), complex
        The same for the nominal plant (the design).
    zero_dynamics : numpy.ndarray, shape (8,), complex
        Eigenvalues of ASMC-TDE's zero-dynamics matrix B (eq. 19), true plant, nominal lengths
        in ``K_u``.
    measured_decay : dict of str to float
        Controller name to the swing decay rate measured on the full sampled loop
        (:func:`measured_swing_decay`) [1/s]; empty unless requested.
    """

    scenario: str
    gain: np.ndarray
    tde_lqr_true: np.ndarray
    tde_lqr_nominal: np.ndarray
    zero_dynamics: np.ndarray
    measured_decay: Dict[str, float] = field(default_factory=dict)

    @property
    def tde_lqr_slowest(self) -> float:
        """Largest real part of the TDE-LQR closed loop on the true plant (both axes) [1/s]."""
        return float(np.max(self.tde_lqr_true.real))

    @property
    def zero_dynamics_slowest(self) -> float:
        """Largest real part of ASMC-TDE's zero dynamics [1/s]."""
        return float(np.max(self.zero_dynamics.real))

    @property
    def ratio(self) -> float:
        """``tde_lqr_slowest / zero_dynamics_slowest``: how many times faster the slowest mode
        decays (inf when the zero dynamics do not decay at all)."""
        z = self.zero_dynamics_slowest
        if z >= 0:
            return math.inf if self.tde_lqr_slowest < 0 else math.nan
        return self.tde_lqr_slowest / z

    def to_dict(self) -> Dict[str, Any]:
        """Plain-data form (eigenvalues as ``[re, im]`` pairs).

        Returns
        -------
        dict
            Every attribute and the three properties.
        """
        return {
            "scenario": self.scenario,
            "gain": self.gain.tolist(),
            "tde_lqr_true": {ax: _ev_list(self.tde_lqr_true[j]) for j, ax in enumerate("xy")},
            "tde_lqr_nominal": {ax: _ev_list(self.tde_lqr_nominal[j]) for j, ax in enumerate("xy")},
            "zero_dynamics": _ev_list(self.zero_dynamics),
            "tde_lqr_slowest": self.tde_lqr_slowest,
            "zero_dynamics_slowest": self.zero_dynamics_slowest,
            "ratio": self.ratio,
            "measured_decay": dict(self.measured_decay),
        }


def moving_mass(p: CraneParams, axis: int) -> float:
    """The nominal moving mass of an axis, ``M1 + m1 + m2`` (x) or ``M2 + m1 + m2`` (y) [kg].

    Parameters
    ----------
    p : CraneParams
        The crane.
    axis : int
        0 for x, 1 for y.

    Returns
    -------
    float
        The mass the trolley force accelerates.
    """
    return float((p.M1 if axis == 0 else p.M2) + p.m1 + p.m2)


def _axis_params(p: CraneParams, axis: int) -> CraneParams:
    # pendulum_axis_model reads d_1 (hook) and d_3 (payload); the y-plane has d_2, d_4.
    return p if axis == 0 else p.replace(d_1=p.d_2, d_3=p.d_4)


def closed_loop_analysis(scenario: Union[Scenario, PathLike] = "scenario1", measure: Sequence[str] = ()) -> ClosedLoopAnalysis:
    """Eigenvalues of the TDE-LQR closed loop and of ASMC-TDE's zero dynamics for a scenario.

    Parameters
    ----------
    scenario : Scenario, str or path, optional
        Supplies the true plant, the nominal plant and the ``tde_lqr`` gains.
    measure : sequence of str, optional
        Controllers whose swing decay is also measured on the full sampled loop
        (:func:`measured_swing_decay`, one 50 s run each).

    Returns
    -------
    ClosedLoopAnalysis
        ``log(z) / T`` of ``Phi - G K`` of ``tde_lqr_axis_model`` per axis (true and nominal
        plant, the gain of ``TdeLqr`` built on the nominal) and the eigenvalues of
        ``zero_dynamics_matrix(plant, nominal.l1, nominal.l2)``.
    """
    sc = get_scenario(scenario)
    ctrl = _core.TdeLqr(sc.controller_config("tde_lqr"))
    K = np.asarray(ctrl.gain, dtype=float)
    inertia = np.asarray(ctrl.inertia, dtype=float)
    T = float(sc.T)
    true = np.empty((2, 7), dtype=complex)
    nom = np.empty((2, 7), dtype=complex)
    for j in range(2):
        for params, out in ((sc.plant, true), (sc.nominal, nom)):
            gamma = inertia[j] / moving_mass(params, j)
            Phi, G = _core.tde_lqr_axis_model(_axis_params(params, j), T, gamma)
            z = np.linalg.eigvals(np.asarray(Phi) - np.outer(np.asarray(G)[:, 0], K[j]))
            out[j] = _sorted(np.log(z.astype(complex)) / T)
    zd = _sorted(np.linalg.eigvals(_core.zero_dynamics_matrix(sc.plant, sc.nominal.l1, sc.nominal.l2)))
    measured = {c: measured_swing_decay(sc, c)["rate"] for c in measure}
    return ClosedLoopAnalysis(scenario=sc.name, gain=K, tde_lqr_true=true, tde_lqr_nominal=nom, zero_dynamics=zd,
                              measured_decay=measured)


def measured_swing_decay(
    scenario: Union[Scenario, PathLike] = "scenario1",
    controller: str = "tde_lqr",
    window: float = 3.0,
    floor: float = 1e-5,
    max_duration: float = 60.0,
) -> Dict[str, Any]:
    """The slowest swing decay rate of the full sampled closed loop, measured.

    The scenario's plant, nominal and initial swing are kept; the reference is held at its
    start and the disturbance removed, so only the initial swing decays. The envelope (max of
    ``|th1..th4|`` per window) is fitted by ``log env = a + rate t`` over the later half
    (at least 3) of the windows above ``floor``, where the faster modes have died out.

    Parameters
    ----------
    scenario : Scenario, str or path, optional
        The plant and the initial swing.
    controller : str, optional
        A controller name.
    window : float, optional
        Envelope window [s], about one period of the slow swing mode (3.05 s at the defaults).
    floor : float, optional
        Envelope values below this [rad] are left out of the fit (noise floor).
    max_duration : float, optional
        The free-swing run lasts the scenario's duration, at most this [s] (default 60: 20
        periods of the slow mode; the swing is below ``floor`` long before, and a 2,000 s
        scenario does not cost a second 2,000 s run).

    Returns
    -------
    dict
        ``controller``, ``rate`` [1/s] (NaN when fewer than 3 windows lie above ``floor``),
        ``windows`` (used), ``completed`` (the run did not diverge).
    """
    sc = get_scenario(scenario)
    # the reference holds its start; the duration is bounded (see max_duration)
    free = sc.replace(moves=(), disturbance=Disturbance.none(), duration=min(sc.duration, float(max_duration)))
    r = simulate(free, controller)
    t, th = r.time, np.max(np.abs(r.q[:, 2:6]), axis=1)
    n = int(math.floor((t[-1] - t[0]) / window))
    centres, env = [], []
    for k in range(n):
        sel = (t >= t[0] + k * window) & (t < t[0] + (k + 1) * window)
        v = float(np.max(th[sel])) if np.any(sel) else 0.0
        if v <= floor:
            break
        centres.append(t[0] + (k + 0.5) * window)
        env.append(v)
    # The later half of the decay: the faster modes have died out there and the slowest one,
    # which the eigenvalues predict, is left.
    use = max(3, (len(env) + 1) // 2)
    c, v = centres[-use:], env[-use:]
    rate = float(np.polyfit(c, np.log(v), 1)[0]) if len(env) >= 3 else math.nan
    return {"controller": controller, "rate": rate, "windows": min(use, len(env)), "completed": bool(r.completed)}
