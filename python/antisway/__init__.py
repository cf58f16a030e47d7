"""antisway: real-time anti-sway control of a 3D double-pendulum overhead crane.

The dynamics, controllers and simulator live in the C++ core (``antisway._core``); this
package re-exports them with numpy in and numpy out, and adds the paper's scenarios
(:mod:`antisway.scenarios`), runs and their results (:func:`simulate`,
:class:`SimulationResult`), the performance indices (:mod:`antisway.metrics`), the Tables 2-3
comparison (:func:`compare`), figures (:mod:`antisway.plotting`) and the command line
(``antisway run``, ``antisway analyze``).
"""

from antisway._core import (
    AsmcTde,
    Controller,
    ControlStatus,
    CraneParams,
    Disturbance,
    DynamicsStatus,
    MeasurementFault,
    Plant,
    QuinticReference,
    SimulationStatus,
    SlidingModeConfig,
    SmcSac,
    __version__,
    coriolis,
    forward_dynamics,
    gravity,
    mass_matrix,
    minimum_potential_energy,
    potential_energy,
    resistance,
    total_energy,
    zero_dynamics_matrix,
)
from antisway.controllers import CONTROLLER_NAMES, DEFAULT_CONTROLLERS, SMC_SAC_ALIAS, make_controller
from antisway.metrics import Metrics, StabilityCondition
from antisway.results import SimulationResult, compare, simulate
from antisway.scenarios import Scenario, ScenarioFileError, get_scenario, load_scenario, scenario1, scenario2

__all__ = [
    "AsmcTde",
    "CONTROLLER_NAMES",
    "ControlStatus",
    "Controller",
    "CraneParams",
    "DEFAULT_CONTROLLERS",
    "Disturbance",
    "DynamicsStatus",
    "MeasurementFault",
    "Metrics",
    "Plant",
    "QuinticReference",
    "SMC_SAC_ALIAS",
    "Scenario",
    "ScenarioFileError",
    "SimulationResult",
    "SimulationStatus",
    "SlidingModeConfig",
    "SmcSac",
    "StabilityCondition",
    "__version__",
    "compare",
    "coriolis",
    "forward_dynamics",
    "get_scenario",
    "gravity",
    "load_scenario",
    "make_controller",
    "mass_matrix",
    "minimum_potential_energy",
    "potential_energy",
    "resistance",
    "scenario1",
    "scenario2",
    "simulate",
    "total_energy",
    "zero_dynamics_matrix",
]
