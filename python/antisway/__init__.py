"""antisway: real-time anti-sway control of a 3D double-pendulum overhead crane.

The dynamics, controllers and simulator live in the C++ core (``antisway._core``); this
package re-exports them with numpy in and numpy out. The Python layer is in two parts, and
this module re-exports the public names of both.

The library (data flows one way, each module imports only those before it):
:mod:`antisway.io` (atomic files, JSON, TOML), :mod:`antisway.scenario` (:class:`Scenario`),
:mod:`antisway.presets` (:func:`scenario1`, :func:`scenario2`), :mod:`antisway.scenario_file`
(:func:`load_scenario`, :func:`get_scenario`), :mod:`antisway.controllers` (names,
:func:`make_controller`), :mod:`antisway.metrics` (the indices), :mod:`antisway.plotting`
(figures), :mod:`antisway.result` (:class:`SimulationResult`), :mod:`antisway.simulation`
(:func:`simulate`), :mod:`antisway.batch` (:func:`simulate_many`), :mod:`antisway.analysis`
(:func:`compare`, :func:`run_summary`, eigenvalues).

The applications, which use the library and never the other way round:
:mod:`antisway.experiments` (the paper's claims and Tables 2-3, the report, the sweeps, gain
tuning (:func:`tune`), Monte-Carlo campaigns (:func:`run_campaign`)) and :mod:`antisway.cli`
(the command line: ``antisway run``, ``analyze``, ``tune``, ``campaign``, ``demo``).

``import antisway`` loads the library only. The names of the applications re-exported here
(:func:`tune`, :func:`run_campaign`, :class:`CampaignConfig`, ...) and the two packages
themselves are loaded on first use, by the module's ``__getattr__`` (PEP 562).
"""

import importlib
from typing import Any, List

from antisway._core import (
    ActuatorConfig,
    ActuatorLimit,
    EstimatorConfig,
    EstimatorStatus,
    SensorConfig,
    StateEstimator,
    actuator_preset,
    sensor_preset,
    AsmcTde,
    ConfigError,
    ControllerDesign,
    CranePreset,
    crane_actuator_preset,
    crane_preset,
    crane_preset_names,
    design_controllers,
    with_designed_noise,
    FaultPolicy,
    Move,
    OnlineReference,
    RealtimeLoopConfig,
    ReferenceLimits,
    ReferenceResult,
    ReferenceSample,
    SimulationConfig,
    Controller,
    ControlStatus,
    CraneParams,
    Disturbance,
    DynamicsStatus,
    MeasurementFault,
    Plant,
    QuinticReference,
    ShapedAsmcTde,
    ShapedPd,
    ShapedPdConfig,
    ShaperConfig,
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
    residual_vibration,
    swing_modes,
    total_energy,
    zero_dynamics_matrix,
)
from antisway.analysis import ClosedLoopAnalysis, closed_loop_analysis, compare, measured_swing_decay, run_summary
from antisway.batch import simulate_many
from antisway.controllers import CONTROLLER_NAMES, DEFAULT_CONTROLLERS, SMC_SAC_ALIAS, make_controller
from antisway.metrics import Metrics, StabilityCondition
from antisway.presets import crane_scenario, scenario1, scenario2
from antisway.result import SimulationResult
from antisway.saved import ResultFileError, load_result
from antisway.scenario import Scenario
from antisway.sensing import estimation_error, sensing_chain
from antisway.scenario_file import ScenarioFileError, get_scenario, load_scenario
from antisway.simulation import simulate
from antisway import hoist  # the crane with a hoist: antisway.hoist.mass_matrix(p, q), ... (docs/hoisting.md)

__all__ = [
    "ControllerDesign",
    "CranePreset",
    "crane_actuator_preset",
    "crane_preset",
    "crane_preset_names",
    "crane_scenario",
    "design_controllers",
    "with_designed_noise",
    "sensing_chain",
    "estimation_error",
    "sensor_preset",
    "actuator_preset",
    "StateEstimator",
    "SensorConfig",
    "EstimatorStatus",
    "EstimatorConfig",
    "ActuatorConfig",
    "ActuatorLimit",
    "AsmcTde",
    "CONTROLLER_NAMES",
    "CampaignConfig",
    "CampaignResult",
    "ClosedLoopAnalysis",
    "ConfigError",
    "ControlStatus",
    "Controller",
    "CostSpec",
    "CraneParams",
    "DEFAULT_CONTROLLERS",
    "Disturbance",
    "DynamicsStatus",
    "FaultPolicy",
    "MeasurementFault",
    "Metrics",
    "Move",
    "OnlineReference",
    "Plant",
    "QuinticReference",
    "RealtimeLoopConfig",
    "ReferenceLimits",
    "ReferenceResult",
    "ReferenceSample",
    "ResultFileError",
    "SMC_SAC_ALIAS",
    "Scenario",
    "ScenarioFileError",
    "SimulationConfig",
    "SimulationResult",
    "ShapedAsmcTde",
    "ShapedPd",
    "ShapedPdConfig",
    "ShaperConfig",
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
    "load_result",
    "load_scenario",
    "make_controller",
    "mass_matrix",
    "measured_swing_decay",
    "minimum_potential_energy",
    "pendulum_axis_model",
    "potential_energy",
    "residual_vibration",
    "resistance",
    "run_campaign",
    "run_summary",
    "scenario1",
    "scenario2",
    "simulate",
    "simulate_many",
    "swing_modes",
    "total_energy",
    "tune",
    "zero_dynamics_matrix",
]

#: The names of the applications that this module serves lazily: name -> the module defining it.
_LAZY = {
    "CampaignResult": "antisway.experiments.campaign",
    "draw_scenarios": "antisway.experiments.campaign",
    "run_campaign": "antisway.experiments.campaign",
    "CampaignConfig": "antisway.experiments.campaign_config",
    "load_campaign_config": "antisway.experiments.campaign_config",
    "CostSpec": "antisway.experiments.tuning",
    "TuningResult": "antisway.experiments.tuning",
    "tune": "antisway.experiments.tuning",
}
#: The subpackages of the applications, imported on first access as ``antisway.experiments``.
_LAZY_PACKAGES = ("experiments", "cli")


def __getattr__(name: str) -> Any:
    """Import an application's name (or package) on its first use and keep it in the module."""
    if name in _LAZY:
        value = getattr(importlib.import_module(_LAZY[name]), name)
    elif name in _LAZY_PACKAGES:
        value = importlib.import_module(f"{__name__}.{name}")
    else:
        raise AttributeError(f"module {__name__!r} has no attribute {name!r}")
    globals()[name] = value
    return value


def __dir__() -> List[str]:
    return sorted(set(globals()) | set(_LAZY) | set(_LAZY_PACKAGES))
