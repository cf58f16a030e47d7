"""The operator's pieces: the sway filter, the envelope planner, the motion blocks and the stop.

:class:`SwayFilter` takes the operator's speed command each period and returns a sway-free speed
reference for the drives: the speed ramped within the limits, shaped for both swing modes at the
current rope length (:func:`pendulum_modes`), and in closed loop the payload's measured offset
fed back (:class:`SwayFilterConfig`, :class:`SwayFilterStatus`). :func:`braking_distance` and
:func:`braking_time` are the stop at the acceleration and jerk limits. :func:`sway_filter_for`
builds a filter with the limits of a named crane. :class:`SwayFilterController` is the filter as a
controller (the name ``"sway_filter"`` of :func:`antisway.simulate`), :func:`sway_filter_config`
its configuration for a scenario. :func:`controlled_stop` ramps an ``OnlineReference`` to rest
within its limits, :func:`predict_stop` says where it would come to rest. :class:`EnvelopePlanner`
keeps a reference inside travel limits, a rope range and no-go zones (lift, travel, lower; the
guard's soft approach). :class:`MotionAxis` with :class:`McMoveAbsolute`, :class:`McMoveVelocity`
and :class:`McStop` are the PLCopen Part 1 blocks, called once per cycle as a PLC program calls
them. Design and measurements: docs/operator.md.
"""

from __future__ import annotations

import math
from typing import Any

from antisway._core import (
    CraneParams,
    EnvelopePhase,
    EnvelopePlanner,
    EnvelopeResult,
    McError,
    McMoveAbsolute,
    McMoveVelocity,
    McOutputs,
    McStop,
    MotionAxis,
    SwayFilter,
    SwayFilterConfig,
    SwayFilterController,
    SwayFilterControllerConfig,
    SwayFilterStatus,
    braking_distance,
    braking_time,
    controlled_stop,
    crane_preset,
    pendulum_modes,
    predict_stop,
)

__all__ = ["EnvelopePhase", "EnvelopePlanner", "EnvelopeResult", "McError", "McMoveAbsolute", "McMoveVelocity",
           "McOutputs", "McStop", "MotionAxis", "SwayFilter", "SwayFilterConfig", "SwayFilterController",
           "SwayFilterControllerConfig", "SwayFilterStatus", "braking_distance", "braking_time", "controlled_stop",
           "pendulum_modes", "predict_stop", "sway_filter_config", "sway_filter_for"]

#: The largest value each limit field of SwayFilterConfig allows: what a limit the scenario
#: leaves infinite becomes, so that the filter's ramp does not limit what the reference does not.
_UNLIMITED = {f["name"]: f["hi"] for f in SwayFilterConfig.fields()
              if f["name"] in ("max_velocity", "max_acceleration", "max_jerk")}
#: The default rope range of SwayFilterConfig, widened to hold every length of a scenario.
_ROPE_RANGE = (SwayFilterConfig().min_rope_length, SwayFilterConfig().max_rope_length)


def sway_filter_for(preset: str, mode: str = "open_loop", **config: object) -> SwayFilter:
    """A sway filter with the reference limits and the crane of a named crane preset.

    Parameters
    ----------
    preset : str
        A crane preset name (``antisway.crane_preset_names()``).
    mode : str, optional
        ``"open_loop"`` (the default) or ``"closed_loop"``.
    **config : object
        Further SwayFilterConfig fields (``period``, ``shaper``, ``feedback_damping``, ...).

    Returns
    -------
    SwayFilter
        For the preset's crane, its velocity, acceleration and jerk limits.
    """
    p = crane_preset(preset)
    cfg = SwayFilterConfig(mode=mode, max_velocity=p.max_velocity, max_acceleration=p.max_acceleration,
                           max_jerk=p.max_jerk, **config)
    crane: CraneParams = p.params
    return SwayFilter(cfg, crane)


def _limit(values: Any, field: str) -> list:
    return [float(v) if math.isfinite(float(v)) else float(_UNLIMITED[field]) for v in values]


def sway_filter_config(scenario: Any, mode: str = "closed_loop") -> SwayFilterControllerConfig:
    """The sway-filter controller's configuration for a scenario: no gains, all from the crane.

    Parameters
    ----------
    scenario : Scenario
        Its ``T`` (the filter's period), ``nominal`` crane (the swing modes, the moving mass and
        friction of the force-drive speed loop) and ``reference_limits`` (the ramp's velocity,
        acceleration and jerk; a limit it leaves infinite does not limit the filter: the
        largest value the field allows). The rope range is SwayFilterConfig's default widened to
        hold the nominal l1, every move's rope_length and the shortest rope of the envelope (a lift
        over a zone).
    mode : str, optional
        ``"closed_loop"`` (the default: the simulator always gives the controller the angles,
        measured or estimated) or ``"open_loop"``.

    Returns
    -------
    SwayFilterControllerConfig
        With the default fault policy and actuator limit.

    Notes
    -----
    Inside the scenario's envelope the simulator guards the filter's own output with the
    envelope planner (``SwayFilterController`` in C++, docs/operator.md, "The sway filter and the
    envelope"): a jog or a move toward a travel limit or a zone stops short of it.
    """
    lim = scenario.reference_limits
    lengths = [float(scenario.nominal.l1), float(scenario.simulation.envelope.rope_length[0])]
    lengths += [float(m.rope_length) for m in scenario.moves if math.isfinite(float(m.rope_length))]
    filt = SwayFilterConfig(period=scenario.T, mode=mode, max_velocity=_limit(lim.max_velocity, "max_velocity"),
                            max_acceleration=_limit(lim.max_acceleration, "max_acceleration"),
                            max_jerk=_limit(lim.max_jerk, "max_jerk"), min_rope_length=min([_ROPE_RANGE[0]] + lengths),
                            max_rope_length=max([_ROPE_RANGE[1]] + lengths))
    return SwayFilterControllerConfig(filter=filt, nominal=scenario.nominal)
