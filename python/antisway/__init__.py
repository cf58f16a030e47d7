"""antisway: real-time anti-sway control of a 3D double-pendulum overhead crane.

The dynamics, controllers and simulator live in the C++ core (``antisway._core``); this
package re-exports them with numpy in and numpy out, and adds the paper's scenarios
(:mod:`antisway.scenarios`), runs and their results (:func:`simulate`, :func:`simulate_many`,
:class:`SimulationResult`), the performance indices (:mod:`antisway.metrics`), the Tables 2-3
comparison (:func:`compare`), figures (:mod:`antisway.plotting`), the measures and
eigenvalues beyond the paper (:mod:`antisway.analysis`), gain tuning (:func:`tune`),
Monte-Carlo campaigns (:func:`run_campaign`) and the command line (``antisway run``,
``antisway analyze``, ``antisway tune``, ``antisway campaign``).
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
    TdeLqr,
    TdeLqrConfig,
    __version__,
    coriolis,
    forward_dynamics,
    gravity,
    mass_matrix,
    minimum_potential_energy,
    potential_energy,
    resistance,
    pendulum_axis_model,
    total_energy,
    zero_dynamics_matrix,
)
from antisway.analysis import ClosedLoopAnalysis, closed_loop_analysis, measured_swing_decay, run_summary
from antisway.batch import simulate_many
from antisway.campaign import CampaignConfig, CampaignResult, draw_scenarios, load_campaign_config, run_campaign
from antisway.controllers import CONTROLLER_NAMES, DEFAULT_CONTROLLERS, SMC_SAC_ALIAS, make_controller
from antisway.metrics import Metrics, StabilityCondition
from antisway.results import SimulationResult, compare, simulate
from antisway.scenarios import Scenario, ScenarioFileError, get_scenario, load_scenario, scenario1, scenario2
from antisway.tuning import CostSpec, TuningResult, tune

__all__ = [
    "AsmcTde",
    "CONTROLLER_NAMES",
    "CampaignConfig",
    "CampaignResult",
    "ClosedLoopAnalysis",
    "ControlStatus",
    "Controller",
    "CostSpec",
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
    "TdeLqr",
    "TdeLqrConfig",
    "TuningResult",
    "__version__",
    "closed_loop_analysis",
    "compare",
    "coriolis",
    "draw_scenarios",
    "forward_dynamics",
    "get_scenario",
    "gravity",
    "load_campaign_config",
    "load_scenario",
    "make_controller",
    "mass_matrix",
    "measured_swing_decay",
    "minimum_potential_energy",
    "pendulum_axis_model",
    "potential_energy",
    "resistance",
    "run_campaign",
    "run_summary",
    "scenario1",
    "scenario2",
    "simulate",
    "simulate_many",
    "total_energy",
    "tune",
    "zero_dynamics_matrix",
]
