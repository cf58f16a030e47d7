"""Counting the processes a command leaves behind (the CLI's signal tests)."""

from __future__ import annotations

import os
import signal
import subprocess
import sys
import time
from typing import Callable, Dict, Iterator, List, Sequence, Tuple

import pytest


def session_members(sid: int) -> List[int]:
    """Every live process of session ``sid`` (zombies excluded), read from /proc."""
    out = []
    for entry in os.listdir("/proc"):
        if not entry.isdigit():
            continue
        try:
            with open(f"/proc/{entry}/stat") as fh:
                fields = fh.read().rsplit(")", 1)[1].split()
        except OSError:  # gone meanwhile
            continue
        if fields[0] != "Z" and int(fields[3]) == sid:
            out.append(int(entry))
    return out


def start_in_own_session(argv: Sequence[str]) -> "subprocess.Popen[str]":
    """``python -m antisway.cli ARGV`` as the leader of a new session, SIGINT at its default (a
    shell without job control starts background jobs with SIGINT ignored, which is inherited)."""
    return subprocess.Popen([sys.executable, "-m", "antisway.cli", *argv], stdout=subprocess.DEVNULL,
                            stderr=subprocess.PIPE, text=True, start_new_session=True,
                            preexec_fn=lambda: signal.signal(signal.SIGINT, signal.SIG_DFL))


@pytest.fixture
def own_session() -> Iterator[Callable[[Sequence[str]], "subprocess.Popen[str]"]]:
    """:func:`start_in_own_session` for one test; when the test ends, however it ends, every
    process left in the sessions it started is killed and the command's stderr pipe closed, so
    that a failed assertion leaves neither processes nor an open pipe (a ResourceWarning in a
    later test) behind."""
    started: List["subprocess.Popen[str]"] = []

    def start(argv: Sequence[str]) -> "subprocess.Popen[str]":
        started.append(start_in_own_session(argv))
        return started[-1]

    yield start
    for proc in started:
        for pid in session_members(proc.pid):
            try:
                os.kill(pid, signal.SIGKILL)
            except ProcessLookupError:
                pass
        if proc.poll() is None:
            proc.kill()
        proc.wait()
        proc.stderr.close()


def wait_for_members(sid: int, count: int, proc: "subprocess.Popen[str]", timeout: float = 120.0) -> None:
    """Wait until the session holds at least ``count`` processes (the command and its helpers)."""
    deadline = time.monotonic() + timeout
    while len(session_members(sid)) < count:
        assert proc.poll() is None, f"the command ended before its workers started: {proc.stderr.read()}"
        assert time.monotonic() < deadline, "the workers did not start"
        time.sleep(0.05)


class Left(list):
    """The pids :func:`left_after` found alive, with how the time since the signal was spent:
    ``wall_s`` in all, ``waited_s`` of it with a process of the session ready to run and waiting
    for a CPU, ``own_s`` the rest (the bound is on it)."""

    wall_s = 0.0
    waited_s = 0.0

    @property
    def own_s(self) -> float:
        return self.wall_s - self.waited_s

    def timing(self) -> str:
        return (f"{self.own_s:.2f} s of the session's own time: {self.wall_s:.2f} s since the signal, "
                f"{self.waited_s:.2f} s of it waiting for a CPU")


def run_queue_waits(pids: Sequence[int]) -> Dict[Tuple[int, int], int]:
    """The time [ns] each thread of ``pids`` has spent ready to run and waiting for a CPU, by
    (pid, tid), from /proc/PID/task/TID/schedstat (empty where the kernel keeps no schedstat)."""
    out = {}
    for pid in pids:
        try:
            tids = os.listdir(f"/proc/{pid}/task")
        except OSError:
            continue
        for tid in tids:
            try:
                with open(f"/proc/{pid}/task/{tid}/schedstat") as fh:
                    out[(pid, int(tid))] = int(fh.read().split()[1])
            except (OSError, IndexError, ValueError):
                continue
    return out


def left_after(proc: "subprocess.Popen[str]", sig: int, within: float, cap: float = 60.0) -> Left:
    """Send ``sig`` to the command only (not its group), then give its session ``within``
    seconds of its own time from the signal to empty; return what is still alive then.

    The session's own time is the time since the signal less the time its processes were ready
    to run and waited for a CPU (counted per poll as the longest wait of any one thread, a lower
    bound of that time), so a machine loaded by others does not count against the command,
    while anything the command waits for (a sleep, a graceful close, a join, a child that does
    not exit) counts in full. ``cap`` bounds the wall time of the wait.
    """
    sid = proc.pid
    seen = run_queue_waits(session_members(sid))
    t0 = last = time.monotonic()
    os.kill(proc.pid, sig)
    left = Left(session_members(sid))
    while left and left.own_s < within and left.wall_s < cap:
        time.sleep(0.02)
        proc.poll()  # the command, once it ends, is no zombie of the session
        left[:] = session_members(sid)
        now, t = run_queue_waits(left), time.monotonic()
        waits = [w - seen[k] for k, w in now.items() if k in seen]
        left.waited_s += min(t - last, max(waits, default=0) / 1e9)
        seen.update(now)
        left.wall_s, last = t - t0, t
    for pid in left:  # do not leave them to the next test
        try:
            os.kill(pid, signal.SIGKILL)
        except ProcessLookupError:
            pass
    if proc.poll() is None:
        proc.kill()
        proc.wait()
    return left
