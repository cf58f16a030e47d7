"""The one place that decides where runs execute: :func:`executor_scope`.

Batch runs (:func:`antisway.batch.simulate_many`), Monte-Carlo campaigns and gain tuning all
take ``executor=None, workers=N`` and run on what :func:`executor_scope` yields:

* a given :class:`concurrent.futures.Executor`, used as is and left running;
* with one worker (or one task): a :class:`SerialExecutor`, which runs each call in the calling
  thread, one after the other;
* otherwise a pool created here (threads, or processes started by ``forkserver``/``spawn``)
  and shut down when the block ends, whatever happens in it.

:func:`dask_executor` turns a ``dask.distributed`` scheduler address (or ``"local[:N]"``, a
LocalCluster started here with its HTTP server on a free port) into an executor, and closes what it started.
"""

from __future__ import annotations

import contextlib
import functools
import logging
import multiprocessing
import os
import time
from concurrent.futures import Executor, Future, ProcessPoolExecutor, ThreadPoolExecutor
from dataclasses import dataclass
from typing import Any, Callable, Iterator, Optional, TypeVar

from antisway._interrupt import deferred, on_signal

__all__ = ["DaskExecutor", "SerialExecutor", "check_workers", "dask_executor", "executor_scope", "workers_of"]

T = TypeVar("T")
#: Seconds a terminated worker gets to exit before it is killed.
_STOP_GRACE_S = 1.0


class SerialExecutor(Executor):
    """An executor that runs every call at once in the calling thread (the serial loop).

    ``submit`` returns a finished :class:`~concurrent.futures.Future` holding the result or
    the exception (``KeyboardInterrupt`` and other ``BaseException`` propagate at once).
    """

    _max_workers = 1

    def submit(self, fn: Callable[..., T], /, *args: Any, **kwargs: Any) -> "Future[T]":
        """Run ``fn(*args, **kwargs)`` now.

        Parameters
        ----------
        fn : callable
            The call.
        *args, **kwargs
            Its arguments.

        Returns
        -------
        concurrent.futures.Future
            Already done.
        """
        fut: "Future[T]" = Future()
        try:
            fut.set_result(fn(*args, **kwargs))
        except Exception as exc:  # delivered through the future, like a pool does
            fut.set_exception(exc)
        return fut


def check_workers(workers: Optional[int], name: str = "workers", owner: str = "antisway") -> None:
    """Refuse a worker count that is not an integer >= 1 (None is allowed).

    Parameters
    ----------
    workers : int or None
        The count.
    name : str, optional
        The argument's name, for the message.
    owner : str, optional
        The function's name, for the message.

    Raises
    ------
    ValueError
        ``workers`` is not None and not an integer >= 1 (booleans are refused).
    """
    if workers is not None and (isinstance(workers, bool) or not isinstance(workers, int) or workers < 1):
        raise ValueError(f"{owner}: {name} must be an integer >= 1, got {workers!r}")


def workers_of(executor: Executor) -> int:
    """How many calls an executor runs at once, as far as it says (else the number of cores).

    Parameters
    ----------
    executor : concurrent.futures.Executor
        Any executor.

    Returns
    -------
    int
        Its ``_max_workers`` when it has one, else ``os.cpu_count()``.
    """
    return int(getattr(executor, "_max_workers", 0) or os.cpu_count() or 1)


@contextlib.contextmanager
def executor_scope(executor: Optional[Executor] = None, workers: Optional[int] = None, *, processes: bool = True,
                   tasks: Optional[int] = None, owner: str = "antisway",
                   workers_name: str = "workers") -> Iterator[Executor]:
    """The executor to run on, created and cleaned up here only if it was not given.

    Parameters
    ----------
    executor : concurrent.futures.Executor, optional
        Used as is and left running.
    workers : int, optional
        Size of the pool created when no executor is given (default ``os.cpu_count()``).
        Not allowed together with ``executor``.
    processes : bool, optional
        Create a process pool (``forkserver`` where available, else ``spawn``; default) or a
        thread pool (named ``antisway-sim-*``).
    tasks : int, optional
        Number of calls that will be submitted: the pool gets no more workers than that.
    owner : str, optional
        Name of the calling function, for error messages.
    workers_name : str, optional
        Name of the calling function's worker argument, for error messages.

    Yields
    ------
    concurrent.futures.Executor
        The given executor, a :class:`SerialExecutor` for a single worker or task, or the new
        pool (shut down on exit, waiting for its calls and cancelling the ones not started).

    Raises
    ------
    TypeError
        Both ``executor`` and ``workers`` given, or ``executor`` is not an Executor.
    ValueError
        ``workers`` is not an integer >= 1.
    """
    _check_executor_arguments(executor, workers, owner, workers_name)
    if executor is not None:
        yield executor
        return
    n = workers or os.cpu_count() or 1
    if tasks is not None:
        n = min(n, max(int(tasks), 1))
    if n <= 1:
        yield SerialExecutor()
        return
    pool = _new_pool(n, processes)
    try:
        yield pool
    except BaseException as exc:
        if not isinstance(exc, Exception):  # KeyboardInterrupt (Ctrl-C, SIGTERM in the CLI), SystemExit
            _stop_workers(pool)
        raise
    finally:
        pool.shutdown(wait=True, cancel_futures=True)


def _check_executor_arguments(executor: Optional[Executor], workers: Optional[int], owner: str,
                              workers_name: str) -> None:
    """executor_scope's arguments: an Executor or a number of workers, not both (TypeError, ValueError)."""
    if executor is not None and workers is not None:
        raise TypeError(f"{owner}: pass either executor or {workers_name}, not both")
    if executor is not None and not isinstance(executor, Executor):
        raise TypeError(f"{owner}: executor must be a concurrent.futures.Executor, got {type(executor).__name__}")
    check_workers(workers, workers_name, owner)


def _new_pool(n: int, processes: bool) -> Executor:
    """A pool of ``n`` processes (forkserver where available, else spawn) or of ``n`` threads."""
    if processes:
        method = "forkserver" if "forkserver" in multiprocessing.get_all_start_methods() else "spawn"
        return _ProcessPool(max_workers=n, mp_context=multiprocessing.get_context(method))
    return ThreadPoolExecutor(max_workers=n, thread_name_prefix="antisway-sim")


class _ProcessPool(ProcessPoolExecutor):
    """A process pool whose ``submit`` (which starts a worker when one is missing) finishes
    before a Ctrl-C or SIGTERM of the command line is raised: a worker whose start was cut off
    would be unknown to the pool, outlive it, and fail on the parent's removed semaphores."""

    def submit(self, fn: Callable[..., T], /, *args: Any, **kwargs: Any) -> "Future[T]":  # noqa: D102
        with deferred():
            return super().submit(fn, *args, **kwargs)


def _stop_workers(pool: Executor) -> None:
    """End a process pool's workers now, without waiting for their calls.

    A worker blocked on a run would otherwise finish it (minutes, for a long scenario) or,
    when the parent dies, wait forever on the call queue whose write end it holds itself, and
    keep the forkserver and the resource tracker alive with it. SIGKILL after a short grace:
    the runs hold nothing that needs cleaning up.
    """
    if not isinstance(pool, ProcessPoolExecutor):
        return
    procs = list((getattr(pool, "_processes", None) or {}).values())
    manager = getattr(pool, "_executor_manager_thread", None)  # shutdown() forgets it
    pool.shutdown(wait=False, cancel_futures=True)
    for p in procs:
        if p.is_alive():
            p.terminate()
    deadline = time.monotonic() + _STOP_GRACE_S
    for p in procs:
        p.join(max(deadline - time.monotonic(), 0.0))
        if p.is_alive():
            p.kill()
            p.join(_STOP_GRACE_S)
    # The pool's manager thread sees the workers gone and closes its wake-up pipe. Wait for it:
    # at the interpreter's exit concurrent.futures wakes every manager thread without the lock
    # that guards that close (CPython 3.11 process.py, _python_exit), and a wake-up that races
    # the close writes to a closed pipe, printing "OSError: [Errno 9] Bad file descriptor".
    if manager is not None:
        manager.join(_STOP_GRACE_S)


@dataclass(frozen=True)
class DaskExecutor:
    """An executor on a ``dask.distributed`` scheduler, from :func:`dask_executor`.

    Attributes
    ----------
    executor : concurrent.futures.Executor
        ``client.get_executor()``.
    label : str
        ``"dask.distributed scheduler ADDRESS (N workers)"``.
    """

    executor: Executor
    label: str


@contextlib.contextmanager
def dask_executor(scheduler: str, workers: Optional[int] = None) -> Iterator[DaskExecutor]:
    """Connect to a ``dask.distributed`` scheduler, or start a local cluster, for the block.

    Parameters
    ----------
    scheduler : str
        ``"tcp://host:port"``, or ``"local"`` / ``"local:N"`` to start a LocalCluster of N
        single-threaded worker processes here (default N: ``workers``, else the number of
        cores), its HTTP server (dashboard) on a free port: ``dashboard_address=None``
        still binds 8787, and a busy 8787 then fails the start.
    workers : int, optional
        Worker processes of a local cluster when ``scheduler`` does not say.

    Yields
    ------
    DaskExecutor
        The client's executor and a description of the scheduler. The client, and a cluster
        started here, are closed when the block ends.
    """
    from dask.distributed import Client

    with contextlib.ExitStack() as stack:
        quiet = logging.getLogger("distributed")
        stack.callback(quiet.setLevel, quiet.level)  # runs last: after the cluster is closed
        cluster = None
        try:
            if scheduler == "local" or scheduler.startswith("local:"):
                n = int(scheduler.partition(":")[2] or workers or os.cpu_count() or 1)
                # A start cut off by a signal would leave worker processes that the cluster
                # neither lists nor can close (its close then fails on an assertion): a signal of
                # the command line waits for the start to finish, then ends them below.
                with deferred():
                    cluster = stack.enter_context(_local_cluster(n))
                    # At a signal the workers end first: the unwinding then cancels each run
                    # (a round trip to the scheduler each), which under load took longer than
                    # a minute while the workers computed on beside it.
                    stack.enter_context(on_signal(functools.partial(_interrupt_local_cluster, cluster, quiet)))
                client = stack.enter_context(Client(cluster))
            else:
                client = stack.enter_context(Client(scheduler))
            n_workers = len(client.scheduler_info().get("workers", {}))
            yield DaskExecutor(client.get_executor(),
                               f"dask.distributed scheduler {client.scheduler.address} ({n_workers} workers)")
        except BaseException as exc:
            if not isinstance(exc, Exception) and cluster is not None:  # interrupted: no graceful wait
                _interrupt_local_cluster(cluster, quiet)
            raise


def _local_cluster(n: int) -> Any:
    """A LocalCluster of ``n`` single-threaded worker processes, its HTTP server (dashboard) on
    any free port, never 8787."""
    from dask.distributed import LocalCluster  # optional dependency (the ``cluster`` extra)

    return LocalCluster(n_workers=n, threads_per_worker=1, processes=True, dashboard_address=":0")


def _interrupt_local_cluster(cluster: Any, quiet: logging.Logger) -> None:
    """An interrupt's end of a LocalCluster: dask's logs silenced until it is closed (its
    connections closing are expected), its worker processes terminated."""
    quiet.setLevel(logging.CRITICAL)
    _stop_local_cluster(cluster)


def _stop_local_cluster(cluster: Any) -> None:
    """Terminate a LocalCluster's worker processes now (its close then finds them gone).

    A graceful close waits for the running tasks, and a nanny whose worker dies starts it again
    unless it is marked closing first.
    """
    for nanny in list(getattr(cluster, "workers", {}).values()):
        if hasattr(nanny, "close_gracefully"):
            nanny.close_gracefully(reason="interrupted")
        process = getattr(getattr(nanny, "process", None), "process", None)
        if process is not None and hasattr(process, "terminate"):
            try:
                process.terminate()
            except ValueError:  # closed already: this worker has ended (a second interrupt's call)
                pass
