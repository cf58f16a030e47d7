"""What a closed-loop run returns: :class:`SimulationResult`.

:func:`antisway.simulation.simulate` wraps the simulator's log in a :class:`SimulationResult`.
The result's arrays *are* the numpy arrays the simulator wrote into: nothing is copied on
return (they are made read-only so a result cannot be changed by accident). The performance
indices (:meth:`SimulationResult.metrics`) are computed on first use and kept.
"""

from __future__ import annotations

import copy
import dataclasses
from typing import TYPE_CHECKING, Any, Dict, Optional, Sequence, Tuple, Union

import numpy as np

from antisway._core import Controller, RunLog, SimulationStatus, SimulationSummary, __version__
from antisway._result_file import LOG_SIGNALS, write_result_file
from antisway._result_signals import LoggedSignals
from antisway.animation import animate_results
from antisway.controllers import resolve
from antisway.io import PathLike, atomic_writer
from antisway.metrics import (CONVERGED_ERROR_M, RESIDUAL_WINDOW_S, SETTLE_BAND_M, ConvergenceThresholds, HoistTrace,
                              Metrics, StabilityCondition, compute_metrics, stability_condition)
from antisway.plotting import plot_results
from antisway.scenario import Scenario

if TYPE_CHECKING:  # pragma: no cover - third-party types only
    import pandas
    from matplotlib.figure import Figure

__all__ = ["SimulationResult"]

_COORDS = ("x", "y", "th1", "th2", "th3", "th4")
_RAN_TO_THE_END = frozenset({SimulationStatus.COMPLETED, SimulationStatus.COMPLETED_WITH_FAULTS,
                             SimulationStatus.FAULTED})


def signal_columns(signal: Dict[str, Any]) -> Tuple[str, ...]:
    """The :meth:`SimulationResult.to_pandas` columns of one signal of the log table.

    Parameters
    ----------
    signal : dict
        One entry of ``_core.log_signals()``.

    Returns
    -------
    tuple of str
        One name per column of the signal (its ``columns`` pattern with ``{c}`` the coordinate
        and ``{i}`` the 1-based index); empty for a signal kept out of the frame.
    """
    pattern, width = signal["columns"], int(signal["width"])
    if not pattern:
        return ()
    coords = _COORDS[:width]
    return tuple(pattern.format(c=coords[j] if j < len(coords) else "", i=j + 1) for j in range(width))


def _plain(v: Any) -> Any:
    """numpy values as lists and floats, recursively (a configuration's to_dict())."""
    if isinstance(v, dict):
        return {k: _plain(x) for k, x in v.items()}
    if isinstance(v, np.ndarray):
        return v.tolist()
    if isinstance(v, (list, tuple)):
        return [_plain(x) for x in v]
    if isinstance(v, np.generic):
        return v.item()
    if hasattr(v, "to_dict"):  # a nested configuration (limit, faults, nominal, shaper)
        return _plain(v.to_dict())
    return v


class SimulationResult(LoggedSignals):
    """The log of one closed-loop run and its summary.

    Built by :func:`simulate`; not meant to be constructed directly.

    Parameters
    ----------
    scenario : Scenario
        The scenario that was run.
    controller_name : str
        The name the controller was requested by (``"smc_sac"`` stays ``"smc_sac"``).
    controller : Controller
        The controller object that ran.
    log : RunLog or dict
        What ``antisway._core._simulate`` returned (a dict with the keys ``arrays`` and
        ``summary`` is wrapped in a :class:`RunLog`).

    Attributes
    ----------
    scenario : Scenario
    controller_name : str
    controller : Controller
    log : RunLog
        The return value of ``_simulate``; ``log.arrays`` (and ``log.q``, ...) hold the very
        arrays the properties below return.
    summary : SimulationSummary
        How the run ended (``log.summary``): samples, status, reason, the fault counts.
    """

    def __init__(self, scenario: Scenario, controller_name: str, controller: Controller,
                 log: Union[RunLog, Dict[str, Any]]) -> None:
        self.scenario = scenario
        self.controller_name = controller_name
        self.controller = controller
        self.log: RunLog = log if isinstance(log, RunLog) else RunLog(**log)
        self.summary: SimulationSummary = self.log.summary
        n = int(self.summary.samples)
        arrays = self.log.arrays
        for a in arrays.values():
            a.setflags(write=False)
        full = all(a.shape[0] == n for a in arrays.values())
        # A diverged run wrote fewer rows than allocated: views of the written part (no copy).
        self._arrays: Dict[str, np.ndarray] = arrays if full else {k: v[:n] for k, v in arrays.items()}
        self._tracking_error: Optional[np.ndarray] = None
        self._metrics: Dict[Tuple[float, float], Metrics] = {}

    def __getstate__(self) -> Dict[str, Any]:
        """Pickle state (a process pool returns results so): the controller travels reset.

        A built-in controller that has run refuses to pickle (its TDE history would be lost
        silently); the result's controller is there for its configuration, so a reset copy of
        it is pickled instead.

        Returns
        -------
        dict
            The attributes, the controller replaced by a reset copy.
        """
        state = dict(self.__dict__)
        if isinstance(self.controller, Controller):
            own = copy.deepcopy(self.controller)
            own.reset()
            state["controller"] = own
        return state

    # -- the summary -----------------------------------------------------------------------
    @property
    def status(self) -> SimulationStatus:
        """How the run ended (``SimulationStatus``)."""
        return self.summary.status

    @property
    def status_name(self) -> str:
        """The status in lower case, as ``metrics.json`` writes it: ``"completed"``,
        ``"completed_with_faults"``, ``"faulted"``, ``"diverged"``, ``"plant_failure"`` or
        ``"interrupted"``."""
        return self.status.name.lower()

    @property
    def success(self) -> bool:
        """True only when the run simulated its whole duration with every controller sample
        valid: a latched fault (``FAULTED``) or held samples (``COMPLETED_WITH_FAULTS``) are
        never a success, nor a divergence, a plant failure or an interruption."""
        return self.status == SimulationStatus.COMPLETED

    @property
    def completed(self) -> bool:
        """True when the whole duration was simulated (``COMPLETED``, ``COMPLETED_WITH_FAULTS``
        or ``FAULTED``): the measures cover the whole run, whatever its faults."""
        return self.status in _RAN_TO_THE_END

    @property
    def message(self) -> str:
        """``"completed"``, or why the run stopped or which faults it had."""
        return "completed" if self.success else (self.summary.reason or str(self.status))

    @property
    def samples(self) -> int:
        """Number of control samples written."""
        return int(self.summary.samples)

    @property
    def t_end(self) -> float:
        """Time of the last sample [s]."""
        return float(self.summary.t_end)

    @property
    def faulty_samples(self) -> int:
        """Samples with a controller status other than OK or SATURATED."""
        return int(self.summary.faulty_samples)

    @property
    def holding_samples(self) -> int:
        """Of the faulty samples, those that held the last valid force (``HOLDING_FORCE``)."""
        return int(self.summary.holding_samples)

    @property
    def fault_latched_samples(self) -> int:
        """Of the faulty samples, those after the controller's fault latched (``FAULT``)."""
        return int(self.summary.fault_latched_samples)

    @property
    def fault_latched_at(self) -> float:
        """When the controller's fault latched [s] (NaN if it did not)."""
        return float(self.summary.fault_latched_at)

    @property
    def saturated_samples(self) -> int:
        """Samples whose command was clipped to the actuator limit."""
        return int(self.summary.saturated_samples)

    @property
    def controller_kind(self) -> str:
        """The concrete controller (``"asmc_tde"``, ``"smc_sac_model"``, ``"smc_sac_plain"``,
        or the object's own name)."""
        try:
            return resolve(self.controller_name)
        except ValueError:
            return str(self.controller.name)

    def __repr__(self) -> str:
        return (f"SimulationResult(scenario={self.scenario.name!r}, controller={self.controller_name!r}, "
                f"samples={self.samples}, t_end={self.t_end:g}, message={self.message!r})")

    # -- analysis --------------------------------------------------------------------------
    def metrics(self, residual_window: float = RESIDUAL_WINDOW_S, converged_error: float = CONVERGED_ERROR_M,
                settle_band: float = SETTLE_BAND_M) -> Metrics:
        """Performance indices of the run (see :mod:`antisway.metrics`), with its status.

        The payload's position is of the true plant (its rope lengths ``l1``, ``l2``), the goal
        the scenario's last one, the settle time's start the reference's arrival there. With a
        hoist the payload is placed with the logged rope length and counted in 3D, its goal
        ``rope_goal + l2`` below the trolley's goal.

        Parameters
        ----------
        residual_window : float, optional
            Length of the final window for the residual measures [s]
            (:data:`antisway.metrics.RESIDUAL_WINDOW_S`, 5 s).
        converged_error : float, optional
            Threshold for the convergence time [m] (:data:`antisway.metrics.CONVERGED_ERROR_M`).
        settle_band : float, optional
            Band around the goal for the settle time [m] (:data:`antisway.metrics.SETTLE_BAND_M`,
            0.05 m).

        Returns
        -------
        Metrics
            ISE/ITSE/IAE/ITAE of the three outputs and the additional measures.
        """
        key = (residual_window, converged_error, settle_band)
        if key not in self._metrics:
            payload, goal = self._payload_and_goal()
            hoist = HoistTrace(self.rope_length, self.rope_goal, self._arrays["hoist_force"]) if self.hoisting else None
            m = compute_metrics(self.time, self.q, self.reference, self.force,
                                ConvergenceThresholds(residual_window, converged_error, settle_band),
                                payload_xy=payload, goal=goal, arrival_time=self._arrival_time(), hoist=hoist)
            self._metrics[key] = dataclasses.replace(m, status=self.status_name, success=self.success)
        return self._metrics[key]

    def stability_condition(self) -> Optional[StabilityCondition]:
        """How often ``Lambda_min > ||M_const^-1 sigma||`` (eq. 14) holds along the run.

        Returns
        -------
        StabilityCondition or None
            None when the controller exposes no sliding-mode ``config`` (no ``Lambda``).
        """
        cfg = getattr(self.controller, "config", None)
        if cfg is None or not hasattr(cfg, "Lambda") or not hasattr(cfg, "M_const"):
            return None
        return stability_condition(self.time, self.force, self.f_hat, self.qdd, cfg.M_const, cfg.Lambda,
                                   arrival_time=self.scenario.arrival_time)

    def to_pandas(self) -> "pandas.DataFrame":
        """The log as a DataFrame indexed by time.

        Returns
        -------
        pandas.DataFrame
            The columns of every logged signal, in log order, as the log table names them
            (``_core.log_signals()``, :func:`signal_columns`): ``x, y, th1..th4``, their rates
            (``xd``, ..., ``th4d``), ``x_ref, y_ref``, ``F_x, F_y``, ``s_x, s_y``,
            ``f_hat_x, f_hat_y``, ``D1..D6``, the accelerations (``xdd``, ...) and ``status``;
            with a sensing chain also the readings (``x_meas``, ...), the estimate the
            controller was given (``x_est``, ..., ``xd_est``, ...) and the applied force
            (``F_x_applied``, ...); then ``e_x, e_y``, the tracking error.
        """
        import pandas as pd

        cols: Dict[str, np.ndarray] = {}
        for signal in LOG_SIGNALS:
            data = self._arrays.get(signal["name"])
            if data is None:
                continue
            for j, c in enumerate(signal_columns(signal)):
                cols[c] = data if data.ndim == 1 else data[:, j]
        for j, c in enumerate(("x", "y")):
            cols[f"e_{c}"] = self.tracking_error[:, j]
        return pd.DataFrame(cols, index=pd.Index(self.time, name="t"))

    def controller_description(self) -> Dict[str, Any]:
        """The controller as data: its class and configuration (what a result file keeps).

        Returns
        -------
        dict
            ``class`` (the ``_core`` class name, or the Python type's), ``config`` (the
            configuration's ``to_dict()``, or None for a controller without one) and, for
            ``ShapedAsmcTde``, ``shaper``.
        """
        c = self.controller
        cfg = getattr(c, "config", None)
        out: Dict[str, Any] = {"class": type(c).__name__ if c is not None else None,
                               "config": _plain(cfg.to_dict()) if hasattr(cfg, "to_dict") else None}
        if isinstance(getattr(c, "reading", None), str):
            out["reading"] = c.reading
        shaper = getattr(c, "shaper", None)
        if hasattr(shaper, "to_dict"):
            out["shaper"] = _plain(shaper.to_dict())
        return out

    def save(self, path: PathLike) -> None:
        """Write the run to one ``.npz`` file (read back by :func:`antisway.load_result`).

        The file holds the scenario (TOML), the controller's class and configuration, the
        package version, the summary and every logged signal; reading it back gives the same
        arrays bit for bit. It is written to a temporary file and renamed, so a failed write
        leaves no half file.

        Parameters
        ----------
        path : str or os.PathLike
            Destination ending in ``.npz``; its folder must exist.

        Raises
        ------
        ValueError
            If the name does not end in ``.npz``.
        FileNotFoundError
            If the folder does not exist.
        """
        summary = self.summary.to_dict()
        summary["status"] = int(summary["status"])
        meta = {"package_version": __version__, "controller_name": self.controller_name,
                "controller": self.controller_description(), "log": _plain(summary)}
        write_result_file(path, meta, self.scenario.to_toml(), self._arrays)

    def to_parquet(self, path: PathLike) -> None:
        """Write :meth:`to_pandas` as a Parquet file (needs pyarrow), atomically.

        Parameters
        ----------
        path : str or os.PathLike
            Destination, e.g. ``run.parquet``; its folder must exist.

        Raises
        ------
        ImportError
            Without pyarrow (``pip install pyarrow``).
        """
        try:
            import pyarrow  # noqa: F401 - pandas' Parquet engine
        except ImportError:
            raise ImportError(f"cannot write {path}: Parquet needs pyarrow (pip install pyarrow); "
                              "SimulationResult.save() writes an .npz without it") from None
        df = self.to_pandas()
        with atomic_writer(path, suffix=".parquet") as fh:
            df.to_parquet(fh, engine="pyarrow")

    def animate(self, path: PathLike, **options: Any) -> float:
        """Write an animation of the crane in this run (MP4 or GIF, by the suffix of ``path``).

        Parameters
        ----------
        path : str or os.PathLike
            ``.mp4`` (imageio-ffmpeg) or ``.gif`` (Pillow); its folder must exist.
        **options
            Passed to :func:`antisway.animation.animate_results` (``fps``, ``speed``,
            ``trail``, ``dpi``).

        Returns
        -------
        float
            Seconds the rendering took.
        """
        return animate_results({self.controller_name: self}, path, **options)

    def plot(self, which: Optional[Sequence[str]] = None) -> Dict[str, "Figure"]:
        """The paper's figures for this run (matplotlib, Agg backend, no display needed).

        Parameters
        ----------
        which : sequence of str, optional
            Any of ``"positions"``, ``"hook"``, ``"payload"``, ``"force"``, ``"disturbance"``
            (default: the first four, plus ``"disturbance"`` for white noise).

        Returns
        -------
        dict
            Figure name to ``matplotlib.figure.Figure``.
        """
        return plot_results({self.controller_name: self}, which=which)
