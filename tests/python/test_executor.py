"""antisway._executor.executor_scope: one helper decides where batch, campaign and tuning runs go,
and cleans up only what it created; antisway._progress.track: the one progress mechanism."""

from __future__ import annotations

import logging
import threading
from concurrent.futures import ProcessPoolExecutor, ThreadPoolExecutor

import pytest

from antisway._executor import SerialExecutor, dask_executor, executor_scope, workers_of
from antisway._progress import track


def test_given_executor_is_used_and_left_running():
    with ThreadPoolExecutor(max_workers=2) as pool:
        with executor_scope(pool, processes=True) as ex:
            assert ex is pool
        assert pool.submit(lambda: 7).result() == 7  # not shut down


def test_one_worker_or_one_task_is_the_serial_loop_in_the_calling_thread():
    for kw in ({"workers": 1}, {"workers": 4, "tasks": 1}, {"workers": 3, "tasks": 0}):
        with executor_scope(**kw) as ex:
            assert isinstance(ex, SerialExecutor) and workers_of(ex) == 1
            assert ex.submit(lambda: threading.current_thread().name).result() == threading.current_thread().name
    fut = SerialExecutor().submit(lambda: 1 / 0)
    assert isinstance(fut.exception(), ZeroDivisionError)  # delivered through the future, like a pool


def test_own_pools_are_created_and_shut_down():
    with executor_scope(workers=2, processes=False) as ex:
        assert isinstance(ex, ThreadPoolExecutor) and workers_of(ex) == 2
        assert ex.submit(lambda: threading.current_thread().name).result().startswith("antisway-sim")
    with pytest.raises(RuntimeError):
        ex.submit(lambda: 1)  # shut down on exit
    with executor_scope(workers=2, tasks=5) as px:
        assert isinstance(px, ProcessPoolExecutor)
        assert px.submit(abs, -3).result() == 3
    with pytest.raises(RuntimeError):
        px.submit(abs, -3)


def test_own_pool_is_shut_down_when_the_block_fails():
    with pytest.raises(KeyError):
        with executor_scope(workers=2, processes=False) as ex:
            raise KeyError("boom")
    with pytest.raises(RuntimeError):
        ex.submit(lambda: 1)


def test_bad_arguments():
    with ThreadPoolExecutor(max_workers=1) as pool:
        with pytest.raises(TypeError, match="either executor or workers"):
            with executor_scope(pool, 2, owner="f"):
                pass
    with pytest.raises(TypeError, match="Executor"):
        with executor_scope(object()):  # type: ignore[arg-type]
            pass
    for bad in (0, -1, True, 1.5):
        with pytest.raises(ValueError, match="workers"):
            with executor_scope(workers=bad):  # type: ignore[arg-type]
                pass


def test_dask_local_cluster_without_dashboard(dashboard_port_taken):
    with dask_executor("local:1") as d:
        assert d.executor.submit(abs, -2).result() == 2
        assert d.label.startswith("dask.distributed scheduler") and "(1 workers)" in d.label


def test_track_calls_the_callback_and_draws_only_when_progress_is_shown(capsys, caplog):
    seen = []
    with track(3, "work", "steps", lambda d, t: seen.append((d, t))) as advance:
        advance()
        advance(2, note="x")
    assert seen == [(1, 3), (3, 3)]
    assert capsys.readouterr().err == ""  # logging not configured for INFO: no bar
    with caplog.at_level(logging.INFO, logger="antisway"):
        with track(2, "work", "steps") as advance:
            advance(2)
    assert "work: 2/2 steps" in capsys.readouterr().err


def _ended(pid):
    """The process is gone or a zombie (ended, not yet reaped)."""
    try:
        with open(f"/proc/{pid}/stat") as fh:
            return fh.read().rsplit(")", 1)[1].split()[0] == "Z"
    except OSError:
        return True


def test_a_signal_ends_a_local_clusters_workers_before_anything_unwinds(dashboard_port_taken):
    """At SIGTERM the LocalCluster's workers are terminated by the handler, before the code that
    unwinds runs (for a dask executor it cancels each run, one round trip to the scheduler each,
    which under load took longer than a minute while the workers computed on)."""
    import os
    import signal
    import time

    from antisway._interrupt import Terminated, installed

    seen = []
    with installed(), pytest.raises(Terminated):
        with dask_executor("local:1") as d:
            pids = list(d.executor._client.run(os.getpid).values())  # the worker processes
            d.executor.submit(time.sleep, 60)  # a run in flight
            try:
                signal.raise_signal(signal.SIGTERM)
            except Terminated:
                end = time.monotonic() + 20.0  # ample: the worker is ended, not waited for
                while not all(map(_ended, pids)) and time.monotonic() < end:
                    time.sleep(0.05)
                seen = [p for p in pids if not _ended(p)]
                raise
    assert pids and pids[0] != os.getpid() and seen == []


def test_stopping_a_process_pools_workers_waits_for_its_manager_thread_to_close_its_pipe():
    """Interrupted, the pool's workers are ended and its manager thread has closed its wake-up
    pipe when the scope unwinds: concurrent.futures' exit hook, which wakes every manager thread
    without the lock that guards that close, then finds it closed (a wake-up racing the close
    writes to a closed pipe: ``OSError: [Errno 9] Bad file descriptor`` at the command's end)."""
    import time

    from antisway import _executor

    pool = _executor._new_pool(2, processes=True)
    futures = [pool.submit(time.sleep, 30) for _ in range(2)]
    deadline = time.monotonic() + 30
    while len(pool._processes) < 2 and time.monotonic() < deadline:
        time.sleep(0.01)
    manager = pool._executor_manager_thread
    assert manager is not None and manager.is_alive()
    _executor._stop_workers(pool)
    assert not manager.is_alive()
    assert all(not p.is_alive() for p in pool._processes.values()) if pool._processes else True
    assert all(f.done() for f in futures)
