"""The logged signals of a run as arrays: the properties of :class:`antisway.result.SimulationResult`
that read its log (the trajectory, the reference, the controller's internals, the sensing chain, the
hoist), kept apart from the summary and the analysis so each reads in one sitting.
"""

from __future__ import annotations

from typing import Dict, Optional, Tuple

import numpy as np

from antisway.kinematics import crane_points


class LoggedSignals:
    """The log of a run as read-only arrays; mixed into :class:`~antisway.result.SimulationResult`,
    which sets ``scenario``, ``_arrays`` and ``_tracking_error``."""

    # -- the log ---------------------------------------------------------------------------

    @property
    def arrays(self) -> Dict[str, np.ndarray]:
        """Every logged signal by its ``_simulate`` name (read-only numpy arrays)."""
        return self._arrays

    @property
    def time(self) -> np.ndarray:
        """Control-sample times ``t_k = k T`` [s], shape (n,)."""
        return self._arrays["t"]

    @property
    def q(self) -> np.ndarray:
        """Coordinates ``[x, y, th1, th2, th3, th4]`` at each sample, shape (n, 6)."""
        return self._arrays["q"]

    @property
    def qd(self) -> np.ndarray:
        """Rates of the coordinates, shape (n, 6)."""
        return self._arrays["qd"]

    @property
    def qdd(self) -> np.ndarray:
        """True plant acceleration at each sample under ``F_k`` and ``D(t_k)``, shape (n, 6)."""
        return self._arrays["qdd"]

    @property
    def force(self) -> np.ndarray:
        """The controller's force command ``F_k = [Fx, Fy]`` (held over each period) [N], shape (n, 2).

        The force the plant receives with the ideal drive; with a drive model see
        :attr:`applied_force` (on a speed-commanded drive, the law's force: the drive is given
        a speed)."""
        return self._arrays["force"]

    @property
    def reference(self) -> np.ndarray:
        """Reference trolley position ``q_r`` [m], shape (n, 2)."""
        return self._arrays["q_ref"]

    @property
    def reference_velocity(self) -> np.ndarray:
        """Reference trolley velocity [m/s], shape (n, 2)."""
        return self._arrays["qd_ref"]

    @property
    def reference_acceleration(self) -> np.ndarray:
        """Reference trolley acceleration [m/s^2], shape (n, 2)."""
        return self._arrays["qdd_ref"]

    @property
    def tracking_error(self) -> np.ndarray:
        """Position tracking error ``e_a = q_a - q_r`` [m], shape (n, 2) (computed once)."""
        if self._tracking_error is None:
            e = self.q[:, :2] - self.reference
            e.setflags(write=False)
            self._tracking_error = e
        return self._tracking_error

    @property
    def error(self) -> np.ndarray:
        """Combined error of eq. 7, ``e = q_a - q_r - q_lu`` [m], shape (n, 2)."""
        return self._arrays["e"]

    @property
    def sliding_surface(self) -> np.ndarray:
        """Sliding surface ``s = ed + Gamma e`` (eq. 8), shape (n, 2)."""
        return self._arrays["s"]

    @property
    def f_hat(self) -> np.ndarray:
        """The controller's estimate of the lumped term ``f_a`` [N], shape (n, 2)."""
        return self._arrays["f_hat"]

    @property
    def disturbance(self) -> np.ndarray:
        """Disturbance ``D(t_k)``, shape (n, 6)."""
        return self._arrays["disturbance"]

    @property
    def estimated_q(self) -> np.ndarray:
        """(n, 6) coordinates the controller was given (``q`` itself with the ideal chain)."""
        return self._arrays.get("q_est", self._arrays["q"])

    @property
    def estimated_qd(self) -> np.ndarray:
        """(n, 6) rates the controller was given (``qd`` itself with the ideal chain)."""
        return self._arrays.get("qd_est", self._arrays["qd"])

    @property
    def readings(self) -> np.ndarray:
        """(n, 6) what the sensors read (NaN: dropped, not measured); ``q`` with the ideal chain."""
        return self._arrays.get("reading", self._arrays["q"])

    @property
    def applied_force(self) -> np.ndarray:
        """(n, 2) the drive's force over the first RK4 step of each period [N] (``force`` with
        the ideal drive)."""
        return self._arrays.get("applied", self._arrays["force"])

    @property
    def hoisting(self) -> bool:
        """True for a run with a hoist (the rope length a coordinate; its signals logged)."""
        return "rope_length" in self._arrays

    @property
    def rope_length(self) -> np.ndarray:
        """(n,) the true hook rope length ``l1`` [m] (the constant ``plant.l1`` without a hoist)."""
        if "rope_length" in self._arrays:
            return self._arrays["rope_length"]
        return np.full(self.time.shape, float(self.scenario.plant.l1))

    @property
    def rope_length_reference(self) -> Optional[np.ndarray]:
        """(n,) the rope-length reference [m]; None without a hoist."""
        return self._arrays.get("rope_length_ref")

    @property
    def hoist_force(self) -> Optional[np.ndarray]:
        """(n,) the hoist force ``F_h`` over the first RK4 step of each period [N]; None without a hoist."""
        return self._arrays.get("hoist_force")

    @property
    def rope_goal(self) -> float:
        """The rope length the run ends at: the scenario's last move's ``rope_length``, else the
        rope-length reference's last value (a run given its hoist goal apart), else ``plant.l1`` [m]."""
        for mv in reversed(self.scenario.moves):
            if not np.isnan(mv.rope_length):
                return float(mv.rope_length)
        if "rope_length_ref" in self._arrays:
            return float(self._arrays["rope_length_ref"][-1])
        return float(self.scenario.plant.l1)

    def payload_goal_distance(self) -> np.ndarray:
        """The payload's distance from where it comes to rest, per sample.

        Returns
        -------
        numpy.ndarray
            (n,) [m]: horizontal from the goal without a hoist, in 3D with one (the goal hanging
            ``rope_goal + l2`` below it).
        """
        payload, goal = self._payload_and_goal()
        return np.sqrt(np.sum((payload - goal) ** 2, axis=1))

    def _arrival_time(self) -> float:
        """When the reference comes to rest: the trolley's arrival, or the hoist's, whichever is later."""
        arrival = float(self.scenario.arrival_time)
        if self.hoisting:
            moving = np.nonzero(self._arrays["rope_rate_ref"] != 0.0)[0]
            if moving.size:
                arrival = max(arrival, float(self.time[min(moving[-1] + 1, self.time.size - 1)]))
        return arrival

    def _payload_and_goal(self) -> Tuple[np.ndarray, np.ndarray]:
        l2 = float(self.scenario.plant.l2)
        goal = np.asarray(self.scenario.goal, dtype=float)
        if not self.hoisting:
            _, _, payload = crane_points(self.q, self.scenario.plant.l1, l2)
            return payload[:, :2], goal
        _, _, payload = crane_points(self.q, self.rope_length[:, None], l2)
        return payload, np.array([goal[0], goal[1], -(self.rope_goal + l2)])

    @property
    def control_status(self) -> np.ndarray:
        """``ControlStatus`` value of each sample (uint8), shape (n,)."""
        return self._arrays["status"]
