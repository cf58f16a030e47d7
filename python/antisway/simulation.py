"""Running a scenario: :func:`simulate`.

:func:`simulate` runs one scenario with one controller in the C++ simulator (the GIL is
released while it runs) and wraps the log in a :class:`~antisway.result.SimulationResult`
without copying it. Controllers are named as in :mod:`antisway.controllers`.
"""

from __future__ import annotations

from typing import Any, Union

from antisway import _core
from antisway._core import Controller
from antisway.controllers import make_controller
from antisway.io import PathLike
from antisway.result import SimulationResult
from antisway.scenario import Scenario
from antisway.scenario_file import get_scenario

__all__ = ["ControllerSpec", "simulate"]

#: A controller by name (:data:`antisway.controllers.CONTROLLER_NAMES`), a built-in controller
#: object, or any object with ``update(q, qd, reference, t)`` returning the force ``[Fx, Fy]``.
ControllerSpec = Union[str, Controller, Any]


def simulate(scenario: Union[Scenario, PathLike], controller: ControllerSpec = "asmc_tde") -> SimulationResult:
    """Run a scenario with a controller.

    Parameters
    ----------
    scenario : Scenario, str or path
        A scenario, a preset name (``"scenario1"``, ``"scenario2"``) or a TOML file.
    controller : str, Controller or object, optional
        ``"asmc_tde"`` (default), ``"smc_sac"`` (alias of :data:`antisway.SMC_SAC_ALIAS`),
        ``"smc_sac_model"``, ``"smc_sac_plain"``, ``"tde_lqr"``; a controller object whose
        period equals the scenario's ``T`` (it is reset first; its own gains and nominal plant
        apply); or your own controller: any object with a method ``update(q, qd, reference, t)``
        that returns the force ``[Fx, Fy]`` [N] (``reference`` is the cycle's
        :class:`ReferenceSample`), and optionally ``reset()``, ``name`` and ``period`` (default
        the scenario's ``T``). Your controller runs in the same C++ loop with the GIL held, so
        it costs a Python call per control period (docs/architecture.md, "Extending").

    Returns
    -------
    SimulationResult
        The log (zero-copy) and the summary. A diverged run is returned too; check
        ``success``.

    Raises
    ------
    ValueError
        An unknown controller name, or a controller whose period differs from ``T``.
    TypeError
        An object that is neither a name, a Controller nor has an ``update`` method.
    """
    sc = get_scenario(scenario)
    if isinstance(controller, str):
        name = controller
        ctrl = make_controller(controller, sc)
    elif isinstance(controller, Controller) or callable(getattr(controller, "update", None)):
        ctrl = controller
        name = str(getattr(controller, "name", type(controller).__name__))
    else:
        raise TypeError(f"controller must be a name, a Controller or an object with update(q, qd, reference, t), "
                        f"got {type(controller).__name__}")
    period = getattr(ctrl, "period", sc.T)
    if abs(float(period) - sc.T) > 1e-12 * sc.T:
        raise ValueError(f"the controller's period ({float(period)!r} s) must equal the scenario's T ({sc.T!r} s)")
    log = _core._simulate(sc.simulation_config(), ctrl, period=sc.T)
    return SimulationResult(sc, name, ctrl, log)
