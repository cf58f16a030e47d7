"""The operator's pieces: the sway filter of a speed-controlled crane and the controlled stop.

:class:`SwayFilter` takes the operator's speed command each period and returns a sway-free speed
reference for the drives: the speed ramped within the limits, shaped for both swing modes at the
current rope length (:func:`pendulum_modes`), and in closed loop the payload's measured offset
fed back (:class:`SwayFilterConfig`, :class:`SwayFilterStatus`). :func:`braking_distance` and
:func:`braking_time` are the stop at the acceleration and jerk limits. :func:`sway_filter_for`
builds a filter with the limits of a named crane. Design, measurements and the C++ envelope planner
and PLCopen blocks: docs/operator.md.
"""

from __future__ import annotations

from antisway._core import (
    CraneParams,
    SwayFilter,
    SwayFilterConfig,
    SwayFilterStatus,
    braking_distance,
    braking_time,
    crane_preset,
    pendulum_modes,
)

__all__ = ["SwayFilter", "SwayFilterConfig", "SwayFilterStatus", "braking_distance", "braking_time",
           "pendulum_modes", "sway_filter_for"]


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
