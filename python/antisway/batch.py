"""Many independent closed-loop runs in parallel: :func:`simulate_many`.

Each run is one call of :func:`antisway.simulate`. Its C++ loop releases the GIL, so plain
threads run scenarios truly in parallel: the default executor is a
:class:`concurrent.futures.ThreadPoolExecutor` with one worker per core. Any other
:class:`concurrent.futures.Executor` can be passed (a ``ProcessPoolExecutor`` works too, as
scenarios, controllers and results pickle). Measured throughput: docs/performance.md.
"""

from __future__ import annotations

import copy
from concurrent.futures import Executor, Future
from typing import Any, Callable, Iterable, List, Optional, TypeVar, Union

from antisway._core import Controller
from antisway._executor import executor_scope, workers_of
from antisway.io import PathLike
from antisway.scenario import Scenario
from antisway.scenario_file import get_scenario
from antisway.simulation import ControllerSpec, check_logs_budget, simulate

__all__ = ["simulate_many"]

R = TypeVar("R")
ScenarioSpec = Union[Scenario, PathLike]


def simulate_many(
    scenarios: Iterable[ScenarioSpec],
    controller: ControllerSpec = "asmc_tde",
    executor: Optional[Executor] = None,
    max_workers: Optional[int] = None,
    run: Optional[Callable[[Any, ControllerSpec], Any]] = None,
) -> List[Any]:
    """Run independent scenarios in parallel; the results come back in input order.

    Parameters
    ----------
    scenarios : iterable
        Each item is anything :func:`antisway.simulate` accepts as its scenario (a
        :class:`~antisway.Scenario`, a preset name such as ``"scenario1"``, a TOML path).
    controller : str or Controller, optional
        Passed to every run. A controller *object* is stateful, so every run gets its own copy
        (``copy.deepcopy``); the object passed in is never run. Default ``"asmc_tde"``.
    executor : concurrent.futures.Executor, optional
        Where to run. ``None`` (default): a thread pool of ``max_workers`` threads, created and
        shut down by this call. A given executor is used as is and left running.
    max_workers : int, optional
        Size of the default thread pool; default ``os.cpu_count()``. With 1 (or a single
        scenario) the runs happen one after the other in the calling thread. Not allowed
        together with ``executor``.
    run : callable, optional
        ``run(scenario, controller) -> result`` instead of :func:`antisway.simulate` (for tests,
        or to post-process inside the worker). With a process pool it must be picklable.

    Returns
    -------
    list
        One result per scenario, in the order of ``scenarios``
        (:class:`~antisway.SimulationResult` with the default ``run``).

    Raises
    ------
    ValueError
        ``max_workers`` below 1, a scenario file that is not valid, or logs over the memory
        budget (:func:`antisway.simulation.check_logs_budget`: every log when the results are
        kept, one per worker for the scenarios given as :class:`~antisway.Scenario` with a
        ``run`` that reduces them), all before any run.
    TypeError
        Both ``executor`` and ``max_workers`` given, or ``executor`` is not an Executor.
    Exception
        The first failing run (in input order) re-raises its exception once every submitted
        run has finished.
    KeyboardInterrupt
        Ctrl-C: after the runs in flight (a C++ run cannot stop midway); the rest are cancelled.
    """
    items = list(scenarios)
    if run is None:  # read and checked here, before any run (simulate would read them anyway)
        items = [get_scenario(s) for s in items]
    fn: Callable[[Any, ControllerSpec], Any] = simulate if run is None else run
    with executor_scope(executor, max_workers, processes=False, tasks=len(items), owner="simulate_many",
                        workers_name="max_workers") as ex:
        # The results are held together; a run that reduces its log holds one per worker.
        check_logs_budget([s for s in items if isinstance(s, Scenario)],
                          len(items) if run is None else workers_of(ex), "simulate_many")
        controllers = [_own_controller(controller) for _ in items]
        return _run_all(ex, fn, items, controllers)


def _run_all(ex: Executor, fn: Callable[[Any, ControllerSpec], Any], items: List[Any],
             controllers: List[ControllerSpec]) -> List[Any]:
    """Submit every run and collect the results; on an interruption (Ctrl-C) the runs not
    started are cancelled, on a given executor too, so that only the runs in flight remain."""
    futures: List["Future[Any]"] = []
    try:
        for s, c in zip(items, controllers):
            futures.append(ex.submit(fn, s, c))
        return _collect(futures)
    except BaseException:
        for f in futures:
            f.cancel()
        raise


def _own_controller(controller: ControllerSpec) -> ControllerSpec:
    """A name is shared as is; a controller object is copied so that no two runs share state.

    The copy is reset (simulate() resets it anyway), so that a built-in controller that has run
    still pickles to a process pool (a pickle carries the configuration only).
    """
    if isinstance(controller, str):
        return controller
    own = copy.deepcopy(controller)
    if isinstance(own, Controller):
        own.reset()
    return own


def _collect(futures: List["Future[R]"]) -> List[R]:
    """Results in submission order; waits for all before raising the first error."""
    results: List[R] = []
    first_error: Optional[Exception] = None
    for f in futures:
        try:
            results.append(f.result())
        except Exception as exc:  # re-raised below, once every run has finished
            if first_error is None:
                first_error = exc
            results.append(None)  # type: ignore[arg-type] - never returned
    if first_error is not None:
        raise first_error
    return results
