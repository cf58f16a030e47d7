"""Running a scenario: :func:`simulate`.

:func:`simulate` runs one scenario with one controller in the C++ simulator (the GIL is
released while it runs) and wraps the log in a :class:`~antisway.result.SimulationResult`
without copying it. Controllers are named as in :mod:`antisway.controllers`.
"""

from __future__ import annotations

from typing import Union

from antisway import _core
from antisway._core import Controller
from antisway.controllers import make_controller
from antisway.io import PathLike
from antisway.result import SimulationResult
from antisway.scenario import Scenario
from antisway.scenario_file import get_scenario

__all__ = ["ControllerSpec", "simulate"]

#: A controller by name (:data:`antisway.controllers.CONTROLLER_NAMES`) or as an object.
ControllerSpec = Union[str, Controller]


def simulate(scenario: Union[Scenario, PathLike], controller: ControllerSpec = "asmc_tde") -> SimulationResult:
    """Run a scenario with a controller.

    Parameters
    ----------
    scenario : Scenario, str or path
        A scenario, a preset name (``"scenario1"``, ``"scenario2"``) or a TOML file.
    controller : str or Controller, optional
        ``"asmc_tde"`` (default), ``"smc_sac"`` (alias of :data:`antisway.SMC_SAC_ALIAS`),
        ``"smc_sac_model"``, ``"smc_sac_plain"``, or a controller object whose period equals
        the scenario's ``T`` (it is reset first; its own reference and nominal plant apply).

    Returns
    -------
    SimulationResult
        The log (zero-copy) and the summary. A diverged run is returned too; check
        ``success``.

    Raises
    ------
    ValueError
        An unknown controller name, or a controller whose period differs from ``T``.
    """
    sc = get_scenario(scenario)
    if isinstance(controller, str):
        name = controller
        ctrl = make_controller(controller, sc)
    elif isinstance(controller, Controller):
        ctrl = controller
        name = str(controller.name)
    else:
        raise TypeError(f"controller must be a name or a Controller, got {type(controller).__name__}")
    log = _core._simulate(sc.plant, sc.q0, sc.qd0, sc.duration, sc.T, sc.substeps, sc.disturbance, ctrl,
                          sc.divergence_angle)
    return SimulationResult(sc, name, ctrl, log)
