"""A logged experiment as identification reads it: uniform samples of the trolley position, the
drive's command and applied force, and the swing angles, from a result file (``antisway run
--save``), a CSV or a Parquet file (docs/commissioning.md, "The log")."""

from __future__ import annotations

import dataclasses
import os
from typing import Any, Dict, Optional

import numpy as np

from antisway._core import CraneParams, FaultPolicy
from antisway._result_file import MAX_RESULT_FILE_BYTES
from antisway.io import PathLike
from antisway.saved import load_result

__all__ = ["ExperimentLog", "LogError", "log_from_result", "read_log"]

#: Gravitational acceleration assumed for a log that does not say (``CraneParams().g``).
DEFAULT_G = 9.8
_AXES = ("x", "y")
_ANGLES = ("th1", "th2", "th3", "th4")
#: Largest CSV or Parquet log read [bytes]: a result file's cap (the 1 GiB log budget and its text).
MAX_LOG_FILE_BYTES = MAX_RESULT_FILE_BYTES
_POLICY = {f["name"]: f for f in FaultPolicy.fields()}
#: A logged trolley position beyond the plausibility bound a controller applies is no measurement [m].
MAX_ABS_POSITION = float(_POLICY["max_abs_position"]["default"])
#: A swing angle reaches the singular chart at pi/2 [rad] (FaultPolicy.max_abs_angle's bound).
MAX_ABS_ANGLE = float(_POLICY["max_abs_angle"]["hi"])
_G = next(f for f in CraneParams.fields() if f["name"] == "g")


class LogError(ValueError):
    """A log identification cannot use; the message names the file and the column."""


@dataclasses.dataclass(frozen=True)
class ExperimentLog:
    """Uniformly sampled signals of one experiment; NaN marks a sample not measured or dropped.

    Attributes
    ----------
    t : numpy.ndarray, shape (n,)
        Sample times [s], uniform.
    position : numpy.ndarray, shape (n, 2)
        Trolley position x, y [m] (the encoder's reading).
    angles : numpy.ndarray, shape (n, 4)
        th1 .. th4 [rad] as read (a held reading repeats; NaN: not measured, dropped).
    command : numpy.ndarray or None, shape (n, 2)
        The force the controller commanded [N].
    applied : numpy.ndarray or None, shape (n, 2)
        The force the drive reports it applied [N].
    g : float
        Gravitational acceleration [m/s^2].
    source : str
        Where the log came from (for messages).
    speed_drive : bool
        The command was a speed (a speed-commanded drive): no force balance on the command.
    """

    t: np.ndarray
    position: np.ndarray
    angles: np.ndarray
    command: Optional[np.ndarray] = None
    applied: Optional[np.ndarray] = None
    g: float = DEFAULT_G
    source: str = "log"
    speed_drive: bool = False

    @property
    def T(self) -> float:
        """The sample period [s]."""
        return float(self.t[1] - self.t[0])


def _check(log: ExperimentLog) -> ExperimentLog:
    t = log.t
    if t.ndim != 1 or t.size < 100:
        raise LogError(f"{log.source}: needs at least 100 samples (got {t.size})")
    dt = np.diff(t)
    if not np.all(np.isfinite(t)) or dt.min() <= 0 or (dt.max() - dt.min()) > 1e-6 * dt.mean():
        raise LogError(f"{log.source}: column t must be uniformly sampled and increasing (steps from "
                       f"{dt.min():g} to {dt.max():g} s); resample the log first")
    if not np.all(np.isfinite(log.position)):
        raise LogError(f"{log.source}: the trolley position (x, y) must be finite in every sample")
    if not np.all(np.abs(log.position) <= MAX_ABS_POSITION):
        raise LogError(f"{log.source}: the trolley position (x, y) must be within +-{MAX_ABS_POSITION:g} m in every "
                       f"sample (got {np.max(np.abs(log.position)):g} m)")
    if np.any(np.abs(log.angles) >= MAX_ABS_ANGLE):  # NaN (not measured) compares False
        raise LogError(f"{log.source}: a swing angle (th1 .. th4) must be below pi/2 in magnitude (got "
                       f"{np.nanmax(np.abs(log.angles)):g} rad)")
    for what, force in (("the commanded force (F_x, F_y)", log.command), ("the applied force", log.applied)):
        if force is not None and np.isinf(force).any():
            raise LogError(f"{log.source}: {what} must be finite or NaN (not logged) in every sample")
    return log


def log_from_result(result: Any) -> ExperimentLog:
    """The log of a run (a :class:`~antisway.result.SimulationResult`): what its sensors read
    (the exact state without a sensing chain), its commanded force and, with a drive model,
    the applied force.

    Parameters
    ----------
    result : SimulationResult

    Returns
    -------
    ExperimentLog
    """
    a = result.arrays
    read = np.asarray(a["reading"] if "reading" in a else a["q"], dtype=float)
    sc = result.scenario
    return _check(ExperimentLog(t=np.asarray(a["t"], dtype=float), position=read[:, :2].copy(), angles=read[:, 2:].copy(),
                                command=np.asarray(a["force"], dtype=float),
                                applied=np.asarray(a["applied"], dtype=float) if "applied" in a else None,
                                g=float(sc.plant.g), source=f"{result.controller_name} on {sc.name}",
                                speed_drive=str(sc.actuator.mode) == "speed"))


def _column(frame: Any, source: str, *names: str) -> Optional[np.ndarray]:
    """The first of ``names`` that is a column, as floats; a column of booleans, text or any
    other kind than integers and reals is refused, naming it."""
    for n in names:
        if n in frame.columns:
            column = frame[n]
            if column.dtype.kind not in "iuf":
                raise LogError(f"{source}: column {n} must hold numbers (integers or reals), not {column.dtype}")
            return column.to_numpy(dtype=float)
    return None


def _pair(frame: Any, source: str, pattern: str) -> Optional[np.ndarray]:
    cols = [_column(frame, source, pattern.format(c)) for c in _AXES]
    if all(c is None for c in cols):
        return None
    return np.column_stack([np.full(len(frame), np.nan) if c is None else c for c in cols])


def _position(frame: Any, t: np.ndarray, source: str) -> np.ndarray:
    out = np.zeros((t.size, 2))
    for i, c in enumerate(_AXES):
        pos = _column(frame, source, f"{c}_meas", c)
        if pos is None:
            speed = _column(frame, source, f"{c}d_meas", f"{c}d")
            if speed is None:
                raise LogError(f"{source}: no trolley position ({c}_meas or {c}) or speed ({c}d) column")
            pos = np.concatenate([[0.0], np.cumsum(0.5 * (speed[1:] + speed[:-1]) * np.diff(t))])
        out[:, i] = pos
    return out


def log_from_frame(frame: Any, source: str = "frame", g: float = DEFAULT_G) -> ExperimentLog:
    """A log from a table with the column names of ``SimulationResult.to_pandas()``.

    Columns: ``t`` (or the index named ``t``, or ``time``); per axis the position ``x_meas`` or
    ``x`` (or the speed ``xd``, integrated from 0); ``th1_meas`` or ``th1`` .. ``th4`` where
    measured; the command ``F_x``, ``F_y``; the applied force ``F_x_applied``, ``F_y_applied``.

    Parameters
    ----------
    frame : pandas.DataFrame
    source : str, optional
        Name for messages.
    g : float, optional
        Gravitational acceleration [m/s^2].

    Returns
    -------
    ExperimentLog
    """
    if "t" not in frame.columns and frame.index.name in ("t", "time"):
        frame = frame.reset_index()
    t = _column(frame, source, "t", "time")
    if t is None:
        raise LogError(f"{source}: no time column (t or time)")
    angles = np.column_stack([_column(frame, source, f"{c}_meas", c) if any(n in frame.columns for n in (f"{c}_meas", c))
                              else np.full(t.size, np.nan) for c in _ANGLES])
    return _check(ExperimentLog(t=t, position=_position(frame, t, source), angles=angles,
                                command=_pair(frame, source, "F_{}"), applied=_pair(frame, source, "F_{}_applied"),
                                g=g, source=source))


def read_log(path: PathLike, g: Optional[float] = None) -> ExperimentLog:
    """Read a logged experiment: a result file (``.npz``, ``antisway run --save``), a CSV or a
    Parquet file (the columns of :func:`log_from_frame`).

    Parameters
    ----------
    path : str or os.PathLike
    g : float, optional
        Gravitational acceleration [m/s^2]; default: the result file's scenario, else 9.8.

    Returns
    -------
    ExperimentLog

    Raises
    ------
    FileNotFoundError
        If there is no such file.
    LogError
        An unknown format, a missing column or a non-uniform time base.
    """
    p = os.fspath(path)
    if not os.path.isfile(p):
        raise FileNotFoundError(f"no log file {p}")
    if g is not None:
        _check_g(g)
    ext = os.path.splitext(p)[1].lower()
    if ext == ".npz":
        log = log_from_result(load_result(p))
        return dataclasses.replace(log, source=p, g=log.g if g is None else float(g))
    return log_from_frame(_read_frame(p, ext), source=p, g=DEFAULT_G if g is None else float(g))


def _check_g(g: Any) -> None:
    """``g`` a real number in CraneParams.g's range (its field table's)."""
    if isinstance(g, (bool, np.bool_)) or not isinstance(g, (int, float, np.integer, np.floating)):
        raise LogError(f"g must be a real number [m/s^2] (got {g!r})")
    if not (float(g) > _G["lo"] and float(g) <= _G["hi"]):
        raise LogError(f"g must be {_G['rule']} [m/s^2] (got {float(g)!r})")


def _read_frame(p: str, ext: str) -> Any:
    """The table of a CSV or Parquet log, its size checked before it is read."""
    import pandas as pd

    readers: Dict[str, Any] = {".csv": pd.read_csv, ".parquet": pd.read_parquet}
    if ext not in readers:
        raise LogError(f"{p}: unknown log format {ext or '(none)'}; give a .npz result file, a .csv or a .parquet")
    size = os.path.getsize(p)
    if size > MAX_LOG_FILE_BYTES:
        raise LogError(f"{p}: {size} bytes, over the {MAX_LOG_FILE_BYTES} bytes a log may hold")
    try:
        return readers[ext](p)
    except (ValueError, OSError, UnicodeDecodeError) as exc:  # pandas' and pyarrow's parse errors are ValueErrors
        raise LogError(f"{p}: cannot be read as a {ext[1:]} table ({exc})") from None
