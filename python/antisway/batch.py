"""Many independent closed-loop runs in parallel: :func:`simulate_many`.

Each run is one call of :func:`antisway.simulate`. Its C++ loop releases the GIL, so plain
threads run scenarios truly in parallel: the default executor is a
:class:`concurrent.futures.ThreadPoolExecutor` with one worker per core. Any other
:class:`concurrent.futures.Executor` can be passed (a ``ProcessPoolExecutor`` works too, as
scenarios, controllers and results pickle). Measured throughput: docs/performance.md.
"""

from __future__ import annotations

import copy
import os
from concurrent.futures import Executor, ThreadPoolExecutor
from typing import Any, Callable, Iterable, List, Optional

__all__ = ["simulate_many"]


def _run_default(scenario: Any, controller: Any) -> Any:
    from antisway.results import simulate  # lazily: batch.py imports nothing heavy at import time

    return simulate(scenario, controller)


def simulate_many(
    scenarios: Iterable[Any],
    controller: Any = "asmc_tde",
    executor: Optional[Executor] = None,
    max_workers: Optional[int] = None,
    run: Optional[Callable[[Any, Any], Any]] = None,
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
        ``max_workers`` below 1.
    TypeError
        Both ``executor`` and ``max_workers`` given, or ``executor`` is not an Executor.
    Exception
        The first failing run (in input order) re-raises its exception once every submitted
        run has finished.
    """
    items = list(scenarios)
    fn = _run_default if run is None else run
    if executor is not None and max_workers is not None:
        raise TypeError("simulate_many: pass either executor or max_workers, not both")
    if executor is not None and not isinstance(executor, Executor):
        raise TypeError(f"simulate_many: executor must be a concurrent.futures.Executor, got {type(executor).__name__}")
    if max_workers is not None and (isinstance(max_workers, bool) or not isinstance(max_workers, int) or max_workers < 1):
        raise ValueError(f"simulate_many: max_workers must be an integer >= 1, got {max_workers!r}")
    controllers = [_own_controller(controller) for _ in items]
    if not items:
        return []
    if executor is not None:
        return _collect([executor.submit(fn, s, c) for s, c in zip(items, controllers)])
    workers = min(max_workers or os.cpu_count() or 1, len(items))
    if workers == 1:
        return [fn(s, c) for s, c in zip(items, controllers)]
    with ThreadPoolExecutor(max_workers=workers, thread_name_prefix="antisway-sim") as pool:
        return _collect([pool.submit(fn, s, c) for s, c in zip(items, controllers)])


def _own_controller(controller: Any) -> Any:
    """A name is shared as is; a controller object is copied so that no two runs share state."""
    if isinstance(controller, str):
        return controller
    return copy.deepcopy(controller)


def _collect(futures: List[Any]) -> List[Any]:
    """Results in submission order; waits for all before raising the first error."""
    results: List[Any] = []
    first_error: Optional[Exception] = None
    for f in futures:
        try:
            results.append(f.result())
        except Exception as exc:  # re-raised below, once every run has finished
            if first_error is None:
                first_error = exc
            results.append(None)
    if first_error is not None:
        raise first_error
    return results
