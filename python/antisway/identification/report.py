"""What identification found: each estimate with its standard deviation and how it was
computed, the crane it gives and the scenario file that holds it."""

from __future__ import annotations

import dataclasses
import math
from typing import Any, Dict, List, Mapping, Optional

import numpy as np

from antisway._core import CraneParams
from antisway.io import dumps_toml

__all__ = ["Estimate", "Identification"]


@dataclasses.dataclass(frozen=True)
class Estimate:
    """One identified quantity.

    Attributes
    ----------
    value, std : float
        The estimate and one standard deviation.
    unit : str
    method : str
        How both were computed.
    """

    value: float
    std: float
    unit: str
    method: str


def _combined(a: Estimate, b: Estimate) -> Estimate:
    """Inverse-variance weighted mean of two estimates of one quantity."""
    wa, wb = 1.0 / max(a.std, 1e-300) ** 2, 1.0 / max(b.std, 1e-300) ** 2
    return Estimate((wa * a.value + wb * b.value) / (wa + wb), math.sqrt(1.0 / (wa + wb)), a.unit,
                    a.method + "; both axes, inverse-variance weighted")


def _balance_estimates(balance: Mapping[str, Any], g: float) -> Dict[str, Estimate]:
    how = "force balance of the trolley, least squares; delete-one-group jackknife (10 groups)"
    out: Dict[str, Estimate] = {}
    weights = []
    for axis, fb in balance.items():
        sd = np.sqrt(np.maximum(np.diag(fb.cov), 0.0))
        out["M1" if axis == "x" else "M2"] = Estimate(float(fb.values[0]), float(sd[0]), "kg", how)
        out[f"f_r{axis}"] = Estimate(float(fb.values[2]), float(sd[2]), "N", how)
        out[f"k_r{axis}"] = Estimate(float(fb.values[3]), float(sd[3]), "N s^2/m^2", how)
        weights.append(Estimate(float(fb.values[1] / g), float(sd[1] / g), "kg", how + " (W / g)"))
    out["hanging_mass"] = weights[0] if len(weights) == 1 else _combined(*weights)
    return out


@dataclasses.dataclass(frozen=True)
class Identification:
    """The identified crane.

    Attributes
    ----------
    estimates : dict of str to Estimate
        ``l1``, ``l2``, ``payload_share`` (m2 / (m1 + m2)), ``mass_ratio`` (m2 / m1),
        ``omega_slow``, ``omega_fast`` (swing frequencies with the trolley's motion as the
        input), ``latency`` (of the angle readings), ``hanging_mass`` (m1 + m2), ``m1``, ``m2``,
        ``M1``, ``M2``, ``f_rx``, ``k_rx``, ``f_ry``, ``k_ry``, ``d_1`` .. ``d_4``, and per
        identified drive ``lag_x``, ``rate_limit_x`` ...
    notes : list of str
        What could not be identified and what was assumed instead.
    g : float
    T : float
        The log's sample period [s].
    duration : float
    start, goal : numpy.ndarray
        The trolley's first and last position [m].
    rate_reached : dict of str to bool
        Per identified drive, whether its rate limit bound in the log.
    move_time : numpy.ndarray
        Per axis, the duration of a quintic move like the logged one [s] (:func:`_move_time`).
    """

    estimates: Dict[str, Estimate]
    notes: List[str]
    g: float
    T: float
    duration: float
    start: np.ndarray
    goal: np.ndarray
    rate_reached: Dict[str, bool]
    move_time: np.ndarray

    @classmethod
    def assemble(cls, log: Any, fit: Any, est: Dict[str, Estimate], balance: Mapping[str, Any],
                 drives: Mapping[str, Any]) -> "Identification":
        """Gather the fits into estimates (the classmethod :func:`~antisway.identification.identify` calls).

        Parameters
        ----------
        log : ExperimentLog
        fit : PendulumFit
        est : dict
            The pendulum's estimates.
        balance : mapping
            Axis -> ForceBalance.
        drives : mapping
            Axis -> DriveFit.

        Returns
        -------
        Identification
        """
        est = dict(est)
        est.update(_balance_estimates(balance, log.g))
        notes = [f"eps_x, eps_y (the Coulomb friction's velocity scale) are not identified: {0.01} m/s assumed"]
        _masses(est)
        _damping(est, fit)
        for axis in "xy":
            if axis not in balance:
                notes.append(f"no force balance on {axis}: M{1 if axis == 'x' else 2}, f_r{axis}, k_r{axis} take the "
                             "other axis' values")
                other = "y" if axis == "x" else "x"
                est[f"M{1 if axis == 'x' else 2}"] = est[f"M{1 if other == 'x' else 2}"]
                est[f"f_r{axis}"], est[f"k_r{axis}"] = est[f"f_r{other}"], est[f"k_r{other}"]
        reached = _drive_estimates(est, drives, notes)
        if not drives:
            notes.append("the drive is not identified (no command and applied force logged, or a speed drive)")
        return cls(est, notes, float(log.g), log.T, float(log.t[-1] - log.t[0]), log.position[0].copy(),
                   log.position[-1].copy(), reached, _move_time(log.t, log.position))

    def value(self, name: str) -> float:
        """The value of one estimate.

        Parameters
        ----------
        name : str

        Returns
        -------
        float
        """
        return self.estimates[name].value

    def crane(self) -> CraneParams:
        """The identified crane.

        Returns
        -------
        CraneParams
            ``eps`` and the viscous ``d_x``, ``d_y`` at their defaults; negative friction or
            damping estimates as 0.

        Raises
        ------
        ValueError
            A mass or a rope length identified as not positive (the log did not determine it):
            the message names it with its standard deviation.
        """
        keys = ("M1", "M2", "m1", "m2", "l1", "l2", "f_rx", "k_rx", "f_ry", "k_ry", "d_1", "d_2", "d_3", "d_4")
        vals = {k: self.value(k) for k in keys}
        for k in ("M1", "M2", "m1", "m2", "l1", "l2"):
            if not vals[k] > 0.0:
                e = self.estimates[k]
                raise ValueError(f"the identified {k} = {e.value:.4g} +- {e.std:.2g} {e.unit} is not positive: the log "
                                 f"does not determine it (hanging mass {self.estimates['hanging_mass'].value:.4g} +- "
                                 f"{self.estimates['hanging_mass'].std:.2g} kg, l1 {self.value('l1'):.4g} m, "
                                 f"l2 {self.value('l2'):.4g} m)")
        for k in ("f_rx", "k_rx", "f_ry", "k_ry", "d_1", "d_2", "d_3", "d_4"):
            vals[k] = max(vals[k], 0.0)
        return CraneParams(g=self.g, **vals)

    def drive(self) -> Dict[str, List[float]]:
        """The ``[actuator]`` keys identified.

        Returns
        -------
        dict
            ``lag`` and ``rate_limit`` per axis (inf: not reached); empty without both drives.
        """
        if "lag_x" not in self.estimates or "lag_y" not in self.estimates:
            return {}
        rate = [self.value(f"rate_limit_{a}") if self.rate_reached.get(a) else math.inf for a in "xy"]
        return {"lag": [max(self.value(f"lag_{a}"), 0.0) for a in "xy"], "rate_limit": rate}

    def table(self) -> str:
        """The estimates as a text table.

        Returns
        -------
        str
            Name, value, standard deviation, unit and method per row, then the notes.
        """
        rows = [f"{'quantity':<14} {'value':>14} {'std':>12}  unit        method"]
        for k, e in self.estimates.items():
            rows.append(f"{k:<14} {e.value:>14.6g} {e.std:>12.3g}  {e.unit:<11} {e.method}")
        return "\n".join(rows + [f"note: {n}" for n in self.notes])

    def scenario_doc(self, name: str = "identified") -> Dict[str, Any]:
        """The scenario file's document.

        Parameters
        ----------
        name : str, optional
            The scenario's name.

        Returns
        -------
        dict
            ``[plant]`` and ``[nominal]`` (and ``[actuator]`` when the drive is identified), the
            log's period, duration and move.
        """
        travel = self.goal - self.start
        crane = {k: float(v) for k, v in self.crane().to_dict().items()}
        # the nominal too: the controllers are designed from it
        doc: Dict[str, Any] = {"name": name, "T": self.T, "duration": self.duration, "plant": crane,
                               "nominal": dict(crane),
                               "reference": {"start": [float(v) for v in self.start],
                                             "moves": [{"at": 0.0, "goal": [float(v) for v in self.goal],
                                                        "duration": [float(v) for v in self.move_time]}]}}
        if not np.any(np.abs(travel) > 0):
            del doc["reference"]
        drive = self.drive()
        if drive:
            doc["actuator"] = drive
        return doc


    def scenario_toml(self, name: str = "identified", source: str = "a log") -> str:
        """The scenario file, each estimate with its standard deviation in its head's comments.

        Parameters
        ----------
        name : str, optional
            The scenario's name.
        source : str, optional
            The log, for the head.

        Returns
        -------
        str
            TOML text (:meth:`scenario_doc`).
        """
        head = [f"antisway identify {source}: the crane identified from the log (docs/commissioning.md)",
                "estimate +- one standard deviation, and how it was computed:"]
        head += [f"  {k} = {e.value:.6g} +- {e.std:.3g} {e.unit}: {e.method}" for k, e in self.estimates.items()]
        head += [f"note: {n}" for n in self.notes]
        return dumps_toml(self.scenario_doc(name), comments=head)


def _move_time(t: np.ndarray, position: np.ndarray) -> np.ndarray:
    """Per axis, from the last sample within 0.5 % of the travel of the start to the first after
    it within 0.5 % of the end, over 0.84 (a quintic covers 0.5 % .. 99.5 % in 0.84 of its
    duration); 1 s for an axis that did not travel."""
    out = np.ones(2)
    for i in range(2):
        x = position[:, i]
        travel = x[-1] - x[0]
        if abs(travel) == 0.0:
            continue
        near_start = np.nonzero(np.abs(x - x[0]) <= 0.005 * abs(travel))[0]
        depart = near_start[np.searchsorted(near_start, 0):][0]
        runs = np.nonzero(np.diff(near_start) > 1)[0]
        depart = near_start[runs[0]] if runs.size else near_start[-1]
        after = np.nonzero((np.abs(x - x[-1]) <= 0.005 * abs(travel)) & (np.arange(x.size) > depart))[0]
        if after.size:
            out[i] = max((t[after[0]] - t[depart]) / 0.84, 1.0)
    return out


def _masses(est: Dict[str, Estimate]) -> None:
    """m1, m2 from the hanging mass and the payload's share."""
    W, r = est["hanging_mass"], est["payload_share"]
    how = "hanging mass times the payload's share, propagated (independent errors)"
    est["m2"] = Estimate(W.value * r.value, math.hypot(W.std * r.value, W.value * r.std), "kg", how)
    est["m1"] = Estimate(W.value * (1 - r.value), math.hypot(W.std * (1 - r.value), W.value * r.std), "kg", how)


def _damping(est: Dict[str, Estimate], fit: Any) -> None:
    """d_1 .. d_4 from the planes' damping rates and the masses (a plane not read gets the other's)."""
    l1, l2, m1, m2 = (est[k].value for k in ("l1", "l2", "m1", "m2"))
    how = "damping rate of the swing fit times the stage's inertia"
    planes = {n.split("_")[1] for n in fit.names if n.startswith("b1_")}
    for plane, (hook, payload) in (("x", ("d_1", "d_3")), ("y", ("d_2", "d_4"))):
        src = plane if plane in planes else sorted(planes)[0]
        for key, rate, inertia in ((hook, f"b1_{src}", (m1 + m2) * l1 ** 2), (payload, f"b3_{src}", m2 * l2 ** 2)):
            est[key] = Estimate(fit.value(rate) * inertia, fit.std(rate) * inertia, "N m s/rad", how)


def _drive_estimates(est: Dict[str, Estimate], drives: Mapping[str, Any], notes: List[str]) -> Dict[str, bool]:
    reached = {}
    for a, d in drives.items():
        est[f"lag_{a}"] = Estimate(d.lag, d.lag_std, "s", "ARX fit F+ = a F + c1 u+ + c0 u where the rate limit does "
                                   "not bind: lag = -T / ln a, its std from the fit's covariance")
        est[f"rate_limit_{a}"] = Estimate(d.rate_limit, d.rate_std, "N/s", "largest force step per sample over T; "
                                          "std: spread of the steps at the limit")
        reached[a] = d.rate_reached
        if not d.rate_reached:
            notes.append(f"the rate limit of {a} never bound in the log: at least {d.rate_limit:.4g} N/s; the scenario "
                         "leaves it unlimited")
    return reached
