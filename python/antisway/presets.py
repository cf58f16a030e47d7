"""The paper's two scenarios (Table 1, section 4) and the table of presets by name.

``scenario1()``
    Table 1: initial angles ``th1..th4 = 0.052 rad``, ``q(0) = [0, 0, ...]``, ``qd(0) = 0``,
    50 s, quintic reference from (0, 0) to (3, 3) m in ``T_x = 30 s``, ``T_y = 20 s``, the
    harmonic disturbance of Table 1, plant = nominal = the paper's parameters (plus the
    friction and damping values the paper omits, docs/model.md).
``scenario2()``
    Scenario 1 with the true payload ``m2 = 6 kg`` and hook cable ``l1 = 1.2 m`` while the
    controllers keep the nominal ``m2 = 5 kg``, ``l1 = 1 m``, and white noise instead of the
    harmonic disturbance. The paper does not give the noise level; this project's
    interpretation: Gaussian, a new value every control sample (2 ms), standard deviation per
    coordinate equal to the Scenario 1 amplitudes ``[8, 8, 0.4, 0.4, 0.4, 0.4]``, seed 2026.
    Every part is an argument of ``scenario2()``.
"""

from __future__ import annotations

from typing import Callable, Dict, Optional, Sequence


from antisway._core import (CraneParams, Disturbance, Move, ReferenceConfig, ReferenceLimits, State, crane_preset,
                            crane_preset_names)
from antisway.scenario import (
    DEFAULT_NOISE_SEED,
    DEFAULT_NOISE_STDDEV,
    SCENARIO2_L1,
    SCENARIO2_M2,
    TABLE1_DURATION,
    TABLE1_GOAL,
    TABLE1_INITIAL_Q,
    TABLE1_START,
    TABLE1_T,
    TABLE1_TRAVEL_TIMES,
    DEFAULT_SUBSTEPS,
    Scenario,
)


def table1_move() -> Move:
    """The move of Table 1: to (3, 3) m at ``t = 0`` in ``T_x = 30 s``, ``T_y = 20 s``.

    Returns
    -------
    Move
        A new move.
    """
    return Move(at=0.0, goal=TABLE1_GOAL, duration=TABLE1_TRAVEL_TIMES)

__all__ = ["PRESETS", "crane_scenario", "crane_scenario_fields", "scenario1", "scenario2", "table1_move"]

def scenario1(
    plant: Optional[CraneParams] = None,
    nominal: Optional[CraneParams] = None,
    duration: float = TABLE1_DURATION,
    T: float = TABLE1_T,
    substeps: int = DEFAULT_SUBSTEPS,
) -> Scenario:
    """Scenario 1 of the paper: harmonic disturbance of Table 1, nominal plant.

    Parameters
    ----------
    plant : CraneParams, optional
        The true plant (default: ``CraneParams()``, the paper's parameters plus the assumed
        friction and damping of docs/model.md).
    nominal : CraneParams, optional
        The controllers' parameters (default: equal to the plant).
    duration : float, optional
        Simulated time [s] (Table 1: 50).
    T : float, optional
        Control period [s] (Table 1: 0.002).
    substeps : int, optional
        RK4 steps of the plant per control period (default 4: plant step ``T / 4``).

    Returns
    -------
    Scenario
        ``D = [8 sin(105 pi t + pi/6), 8 sin(85 pi t + 2 pi/3), 0.4 sin(85 pi t) (x2),
        0.4 sin(100 pi t) (x2)]``, ``q(0) = [0, 0, 0.052 x 4]``, goal (3, 3) m in
        ``T_x = 30 s``, ``T_y = 20 s``.
    """
    p = CraneParams() if plant is None else plant
    return Scenario(
        name="scenario1",
        plant=p,
        nominal=p if nominal is None else nominal,
        initial=State(q=TABLE1_INITIAL_Q),
        reference=ReferenceConfig(start=TABLE1_START, moves=[table1_move()]),
        disturbance=Disturbance.paper_harmonic(),
        duration=duration,
        T=T,
        substeps=substeps,
        seed=0,
        description="Paper, Scenario 1: harmonic disturbance of Table 1, nominal parameters, "
                    "initial swing 0.052 rad on all four angles.",
    )


def scenario2(
    seed: int = DEFAULT_NOISE_SEED,
    noise_stddev: Sequence[float] = DEFAULT_NOISE_STDDEV,
    m2: float = SCENARIO2_M2,
    l1: float = SCENARIO2_L1,
    plant: Optional[CraneParams] = None,
    nominal: Optional[CraneParams] = None,
    duration: float = TABLE1_DURATION,
    T: float = TABLE1_T,
    substeps: int = DEFAULT_SUBSTEPS,
) -> Scenario:
    """Scenario 2 of the paper: changed payload and cable, white-noise disturbance.

    The paper gives neither the noise level nor its spectrum; the defaults are this project's
    documented interpretation (docs/reproduction.md).

    Parameters
    ----------
    seed : int, optional
        Seed of the noise (default 2026).
    noise_stddev : sequence of 6 floats, optional
        Standard deviation per coordinate, N for x, y and N m for the angles (default: the
        Scenario 1 amplitudes ``[8, 8, 0.4, 0.4, 0.4, 0.4]``).
    m2, l1 : float, optional
        True payload mass [kg] and hook cable length [m] (paper: 6 kg and 1.2 m).
    plant : CraneParams, optional
        Base of the true plant before ``m2`` and ``l1`` are applied (default ``CraneParams()``).
    nominal : CraneParams, optional
        The controllers' parameters (default ``CraneParams()``, i.e. ``m2 = 5``, ``l1 = 1``).
    duration, T : float, optional
        As in :func:`scenario1`.
    substeps : int, optional
        As in :func:`scenario1`.

    Returns
    -------
    Scenario
        The scenario; its ``seed`` drives the noise.
    """
    base = CraneParams() if plant is None else plant
    return Scenario(
        name="scenario2",
        plant=base.replace(m2=m2, l1=l1),
        nominal=CraneParams() if nominal is None else nominal,
        initial=State(q=TABLE1_INITIAL_Q),
        reference=ReferenceConfig(start=TABLE1_START, moves=[table1_move()]),
        disturbance=Disturbance.white_noise(list(noise_stddev), seed),
        duration=duration,
        T=T,
        substeps=substeps,
        seed=seed,
        description="Paper, Scenario 2: true m2 = 6 kg and l1 = 1.2 m (controllers keep 5 kg, 1 m); "
                    "Gaussian white noise held per control period, standard deviation [8, 8, 0.4, 0.4, "
                    "0.4, 0.4] (level not given by the paper), seed 2026.",
    )


def crane_scenario_fields(name: str) -> Dict[str, object]:
    """The Scenario fields a crane preset brings (docs/cranes.md): plant and nominal, the standard
    move from rest (or Table 1's initial swing on the lab crane), its reference limits, the
    duration and the description.

    Parameters
    ----------
    name : str
        One of ``crane_preset_names()``: ``"lab"``, ``"overhead_10t"``, ``"gantry_40t"``.

    Returns
    -------
    dict
        Keywords of :class:`Scenario` (``plant``, ``nominal``, ``initial``, ``reference`` (its
        start, move and limits), ``duration``, ``description``).

    Raises
    ------
    ConfigError
        An unknown name (the message lists the known ones).
    """
    c = crane_preset(name)
    limits = ReferenceLimits(max_velocity=c.max_velocity, max_acceleration=c.max_acceleration, max_jerk=c.max_jerk)
    reference = ReferenceConfig(start=c.start, moves=[Move(at=0.0, goal=c.goal, duration=c.travel_time)], limits=limits)
    return {"plant": c.params, "nominal": c.params, "initial": State(q=c.q0), "reference": reference,
            "duration": float(c.duration), "description": c.description}


def crane_scenario(name: str) -> Scenario:
    """The standard experiment of a crane preset: its standard move, no disturbance, ideal
    sensors and drive, every controller's gains designed from the crane.

    Parameters
    ----------
    name : str
        ``"lab"``, ``"overhead_10t"`` or ``"gantry_40t"`` (``crane_preset_names()``).

    Returns
    -------
    Scenario
        Named after the preset; change sensors, drive or estimator with ``replace``.
    """
    return Scenario(name=name, disturbance=Disturbance.none(), **crane_scenario_fields(name))  # type: ignore[arg-type]


#: The crane presets by name (docs/cranes.md).
CRANE_PRESETS = tuple(crane_preset_names())

#: Preset scenarios by name.
PRESETS: Dict[str, Callable[[], Scenario]] = {"scenario1": scenario1, "scenario2": scenario2}

