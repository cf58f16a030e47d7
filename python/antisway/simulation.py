"""Running a scenario: :func:`simulate`.

:func:`simulate` runs one scenario with one controller in the C++ simulator (the GIL is
released while it runs) and wraps the log in a :class:`~antisway.result.SimulationResult`
without copying it. Controllers are named as in :mod:`antisway.controllers`.
"""

from __future__ import annotations

import math
import warnings
from typing import Any, Sequence, Union

from antisway import _core
from antisway._core import Controller
from antisway.controllers import make_controller
from antisway.io import PathLike
from antisway.result import SimulationResult
from antisway.scenario import Scenario
from antisway.scenario_file import get_scenario
from antisway.sensing import uses_sensing

__all__ = ["ControllerSpec", "ScenarioMismatchWarning", "check_log_budget", "check_logs_budget", "log_bytes", "simulate"]


class ScenarioMismatchWarning(UserWarning):
    """A controller object given to :func:`simulate` was designed for another nominal plant."""

_LIMITS = _core.limits()

#: A controller by name (:data:`antisway.controllers.CONTROLLER_NAMES`), a built-in controller
#: object, or any object with ``update(q, qd, reference, t)`` returning the force ``[Fx, Fy]``.
ControllerSpec = Union[str, Controller, Any]


def log_bytes(scenario: Scenario) -> int:
    """Memory of one run's log: samples x the C++ ``kLogBytesPerSample``.

    Parameters
    ----------
    scenario : Scenario
        The scenario.

    Returns
    -------
    int
        Bytes of the log arrays of one run (the Python wrapper adds about 1 kB).
    """
    per_sample = int(_LIMITS["log_bytes_per_sample"])
    if uses_sensing(scenario):
        per_sample += int(_LIMITS["sensing_log_bytes_per_sample"])
    cfg = scenario.simulation_config()
    if cfg.hoist.enabled or any(not math.isnan(m.rope_length) for m in cfg.reference.moves):  # SimulationConfig::hoists()
        per_sample += int(_LIMITS["hoist_log_bytes_per_sample"])
    return int(scenario.samples) * per_sample


def check_log_budget(scenario: Scenario, runs: int) -> None:
    """Refuse ``runs`` logs of the scenario held at once beyond the memory budget.

    The budget is the C++ ``kMaxLogBytes`` (``_core.limits()["max_log_bytes"]``, 1 GiB), which
    the simulator also applies to each run alone.

    Parameters
    ----------
    scenario : Scenario
        The scenario.
    runs : int
        Runs whose logs are held together (e.g. the controllers of ``antisway run``).

    Raises
    ------
    ValueError
        Over the budget; the message states the estimate, the budget and the longest duration
        that fits.
    """
    need, budget = runs * log_bytes(scenario), int(_LIMITS["max_log_bytes"])
    if need > budget:
        longest = budget // (runs * (log_bytes(scenario) // max(int(scenario.samples), 1))) * scenario.T
        raise ValueError(f"{runs} run(s) of {scenario.duration:g} s at T = {scenario.T:g} s need {need / 2**20:.0f} MiB "
                         f"of logs held at once, over the budget of {budget / 2**20:.0f} MiB "
                         f"({_LIMITS['log_bytes_per_sample']} bytes per sample); the longest duration that fits is "
                         f"{longest:g} s (fewer controllers, or a campaign, which keeps one row per run)")


def check_logs_budget(scenarios: Sequence[Scenario], held: int, owner: str) -> None:
    """Refuse work whose logs held at once exceed the memory budget (``kMaxLogBytes``).

    Parameters
    ----------
    scenarios : sequence of Scenario
        The runs.
    held : int
        How many of their logs are held at once: all of them when the results are kept
        (:func:`antisway.batch.simulate_many`), one per worker when each run is reduced to a
        row in its worker (campaigns, tuning). The largest ``held`` logs are counted.
    owner : str
        The calling function, for the message.

    Raises
    ------
    ValueError
        Over the budget; the message states the estimate and the budget.
    """
    sizes = sorted((log_bytes(s) for s in scenarios), reverse=True)[:max(int(held), 1)]
    need, budget = sum(sizes), int(_LIMITS["max_log_bytes"])
    if need > budget:
        raise ValueError(f"{owner}: {len(sizes)} run log(s) held at once need {need / 2**20:.0f} MiB, over the budget "
                         f"of {budget / 2**20:.0f} MiB ({_LIMITS['log_bytes_per_sample']} bytes per sample): shorter "
                         "scenarios, fewer runs at once (workers) or a run that keeps a row per run (run=...)")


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

    Warns
    -----
    ScenarioMismatchWarning
        A built-in controller object whose nominal plant differs from the scenario's (its own
        applies; the result still names the scenario it ran on).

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
    nominal = getattr(getattr(ctrl, "config", None), "nominal", None)
    if isinstance(ctrl, Controller) and nominal is not None and nominal != sc.nominal:
        warnings.warn(f"simulate: the controller's nominal plant differs from scenario {sc.name!r}'s; the "
                      f"controller's own nominal plant and gains apply (pass the name, e.g. 'asmc_tde', to "
                      f"use the scenario's)", ScenarioMismatchWarning, stacklevel=2)
    period = getattr(ctrl, "period", sc.T)
    if abs(float(period) - sc.T) > 1e-12 * sc.T:
        raise ValueError(f"the controller's period ({float(period)!r} s) must equal the scenario's T ({sc.T!r} s)")
    log = _core._simulate(sc.simulation_config(), ctrl, period=sc.T)
    return SimulationResult(sc, name, ctrl, log)
