"""antisway.batch.simulate_many: parallel runs, input order, executors, errors, the GIL."""

from __future__ import annotations

import _thread
import multiprocessing
import sys
import threading
import time
from concurrent.futures import ProcessPoolExecutor, ThreadPoolExecutor

import numpy as np
import pytest
from _helpers import ran_controller

import antisway
from antisway import _core
from antisway.batch import simulate_many


def short_scenarios():
    """Three different short runs (different durations, initial swings and a plant change)."""
    base = antisway.scenario1()
    return [
        base.replace(duration=0.30),
        base.replace(duration=0.20, initial={"q": [0.0, 0.0, 0.03, -0.02, 0.01, 0.04]}),
        antisway.scenario2().replace(duration=0.25),
    ]


def same_run(a, b) -> bool:
    return all(np.array_equal(a.arrays[k], b.arrays[k]) for k in ("t", "q", "qd", "force", "s", "f_hat"))


@pytest.mark.parametrize("workers", [1, 2, 3])
def test_results_come_back_in_input_order_and_equal_sequential_runs(workers):
    items = short_scenarios()
    expected = [antisway.simulate(s) for s in items]
    got = simulate_many(items, max_workers=workers)
    assert len(got) == len(items)
    for e, g in zip(expected, got):
        assert g.samples == e.samples
        assert same_run(e, g)  # bit for bit: the runs are independent and deterministic


@pytest.mark.parametrize("controller", ["asmc_tde", "smc_sac_model", "smc_sac_plain"])
def test_controller_name_is_used_for_every_run(controller):
    items = short_scenarios()[:2]
    got = simulate_many(items, controller=controller, max_workers=2)
    for s, g in zip(items, got):
        assert same_run(antisway.simulate(s, controller), g)


def test_a_controller_object_is_copied_for_every_run():
    original = antisway.AsmcTde()
    seen = []
    lock = threading.Lock()

    def record(scenario, controller):
        with lock:
            seen.append(controller)
        return antisway.simulate(scenario, controller)

    items = short_scenarios()[:2]
    got = simulate_many(items, controller=original, max_workers=2, run=record)
    assert len(seen) == 2
    assert all(c is not original for c in seen)
    assert seen[0] is not seen[1]
    for s, g in zip(items, got):
        assert same_run(antisway.simulate(s, "asmc_tde"), g)


def test_order_holds_when_later_items_finish_first():
    def slow_first(item, controller):
        time.sleep(0.02 * (4 - item))
        return (item, controller)

    got = simulate_many(range(5), controller="x", max_workers=3, run=slow_first)
    assert got == [(i, "x") for i in range(5)]


def test_given_thread_pool_is_used_and_left_running():
    items = short_scenarios()
    with ThreadPoolExecutor(max_workers=2) as pool:
        names = []

        def where(scenario, controller):
            names.append(threading.current_thread().name)
            return antisway.simulate(scenario, controller)

        got = simulate_many(items, executor=pool, run=where)
        assert pool.submit(lambda: 42).result() == 42  # not shut down by simulate_many
    assert all(n != threading.main_thread().name for n in names)
    for s, g in zip(items, got):
        assert same_run(antisway.simulate(s), g)


def test_an_interruption_cancels_the_runs_not_started_on_a_given_executor():
    started = []
    submitted = threading.Event()
    release = threading.Event()

    class Pool(ThreadPoolExecutor):
        def submit(self, fn, /, *args, **kwargs):
            f = super().submit(fn, *args, **kwargs)
            self.count = getattr(self, "count", 0) + 1
            if self.count == 8:
                submitted.set()
            return f

    def run(s, c):
        started.append(s)
        if s == 0:
            submitted.wait(60)
            _thread.interrupt_main()  # Ctrl-C while the caller waits for the results
        elif s == 1:
            release.wait(60)  # in flight when the interruption is raised
        return s

    with Pool(max_workers=1) as ex:
        with pytest.raises(KeyboardInterrupt):
            simulate_many(range(8), "pd", executor=ex, run=run)
        release.set()
    assert set(started) <= {0, 1}, f"runs started after the interruption: {sorted(set(started) - {0, 1})}"


def test_process_pool_executor():
    items = short_scenarios()[:2]
    ctx = multiprocessing.get_context("spawn")
    with ProcessPoolExecutor(max_workers=2, mp_context=ctx) as pool:
        got = simulate_many(items, executor=pool)
    for s, g in zip(items, got):
        assert isinstance(g, antisway.SimulationResult)
        assert same_run(antisway.simulate(s), g)


def test_one_worker_runs_in_the_calling_thread():
    names = []
    simulate_many([1, 2, 3], max_workers=1, run=lambda s, c: names.append(threading.current_thread().name))
    assert names == [threading.current_thread().name] * 3


def test_empty_input():
    assert simulate_many([]) == []
    assert simulate_many(iter(())) == []


def test_accepts_preset_names():
    got = simulate_many(["scenario1"], run=lambda s, c: (s, c))
    assert got == [("scenario1", "asmc_tde")]


def test_first_error_in_input_order_is_raised_after_all_runs():
    done = []

    def fail_on_odd(item, controller):
        time.sleep(0.01 * (5 - item))
        done.append(item)
        if item % 2:
            raise RuntimeError(f"item {item}")
        return item

    with pytest.raises(RuntimeError, match="item 1"):
        simulate_many(range(5), max_workers=2, run=fail_on_odd)
    assert sorted(done) == [0, 1, 2, 3, 4]


def test_a_failing_real_run_propagates():
    bad = antisway.scenario1().replace(duration=0.1)
    with pytest.raises(ValueError):
        simulate_many([bad, bad], controller="no_such_controller", max_workers=2)


@pytest.mark.parametrize("workers", [0, -1, 1.5, True, "2"])
def test_invalid_max_workers(workers):
    with pytest.raises(ValueError, match="max_workers"):
        simulate_many([1], max_workers=workers, run=lambda s, c: s)


def test_executor_and_max_workers_together_or_wrong_executor():
    with ThreadPoolExecutor(max_workers=1) as pool:
        with pytest.raises(TypeError, match="either executor or max_workers"):
            simulate_many([1], executor=pool, max_workers=2, run=lambda s, c: s)
    with pytest.raises(TypeError, match="Executor"):
        simulate_many([1], executor=object(), run=lambda s, c: s)


def test_the_cpp_loop_releases_the_gil():
    """A Python thread keeps counting while the main thread is inside the C++ loop.

    If the loop held the GIL, the counter could only move in the few Python bytecodes around
    the call (a switch interval of 0.5 ms each); released, it moves for most of the call.
    """
    sc = antisway.scenario1()
    counter = [0]
    stop = threading.Event()

    def spin():
        while not stop.is_set():
            counter[0] += 1

    old = sys.getswitchinterval()
    sys.setswitchinterval(0.0005)
    spinner = threading.Thread(target=spin, daemon=True)
    spinner.start()
    try:
        time.sleep(0.05)
        c0, t0 = counter[0], time.perf_counter()
        time.sleep(0.05)
        rate = (counter[0] - c0) / (time.perf_counter() - t0)  # counts per second, unhindered
        c1, t1 = counter[0], time.perf_counter()
        _core._simulate(sc.replace(duration=200.0).simulation_config(), antisway.AsmcTde())
        elapsed = time.perf_counter() - t1
        moved = counter[0] - c1
    finally:
        stop.set()
        spinner.join()
        sys.setswitchinterval(old)
    assert elapsed > 0.05, "the run was too short to tell"
    # Held: at most a few switch intervals' worth (~0.002 s); released: most of `elapsed`.
    assert moved > rate * 0.02, (moved, rate, elapsed)


# -- the log budget applies here too, before any run -------------------------------------------------

def _no_run(monkeypatch):
    from antisway import batch

    monkeypatch.setattr(batch, "simulate", lambda *a, **k: pytest.fail("a run started before the budget check"))


def test_results_held_together_over_the_log_budget_are_refused_before_any_run(monkeypatch):
    _no_run(monkeypatch)
    long = antisway.scenario1().replace(duration=3000.0)  # 1.5e6 samples, 471 MB of log each
    with pytest.raises(ValueError, match="simulate_many: 4 run log.s. held at once need .* over the budget"):
        simulate_many([long] * 4, "tde_lqr", max_workers=1)
    with pytest.raises(ValueError, match="over the budget"):
        simulate_many([long] * 3, "tde_lqr", max_workers=3)


def test_a_run_that_reduces_its_log_is_counted_once_per_worker(monkeypatch):
    long = antisway.scenario1().replace(duration=3000.0)
    assert simulate_many([long] * 4, run=lambda s, c: s.duration, max_workers=1) == [3000.0] * 4
    assert simulate_many([long] * 4, run=lambda s, c: s.duration, max_workers=2) == [3000.0] * 4
    with pytest.raises(ValueError, match="3 run log.s. held at once"):
        simulate_many([long] * 4, run=lambda s, c: s.duration, max_workers=3)


def test_a_used_controller_still_runs_in_a_process_pool():
    from concurrent.futures import ProcessPoolExecutor

    used = ran_controller(antisway.AsmcTde())
    sc = antisway.scenario1().replace(duration=0.2)
    with ProcessPoolExecutor(1) as ex:  # simulate_many hands each run a reset copy, which pickles
        got = antisway.simulate_many([sc], used, executor=ex)
    assert got[0].samples == antisway.simulate(sc, antisway.AsmcTde()).samples
