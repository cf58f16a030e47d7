"""tests/python/_processes.py, the CLI signal tests' clock: a process that stays after the signal
is reported whether it sleeps or spins, and one that ends at the signal is not."""

from __future__ import annotations

import signal
import subprocess
import sys

import pytest

from _processes import left_after

STAYS = {"sleeping": "time.sleep(60)", "spinning": "while True: pass"}


def _start(body: str) -> "subprocess.Popen[str]":
    code = f"import signal, sys, time\n{body}"
    proc = subprocess.Popen([sys.executable, "-c", code], stdout=subprocess.PIPE, text=True, start_new_session=True)
    assert proc.stdout.readline() == "ready\n"
    return proc


@pytest.mark.parametrize("how", sorted(STAYS))
def test_a_process_that_ignores_the_signal_is_left_after_its_own_time(how):
    proc = _start(f"signal.signal(signal.SIGTERM, signal.SIG_IGN)\nprint('ready', flush=True)\n{STAYS[how]}")
    with proc.stdout:
        left = left_after(proc, signal.SIGTERM, within=0.3)
    assert left == [proc.pid] and left.own_s >= 0.3
    assert proc.returncode == -signal.SIGKILL  # ended by left_after, not by the signal


def test_a_process_that_ends_at_the_signal_is_not_left():
    proc = _start("print('ready', flush=True)\ntime.sleep(60)")
    with proc.stdout:
        left = left_after(proc, signal.SIGTERM, within=3.0)
    assert left == [] and left.wall_s < 3.0 + left.waited_s
    assert proc.returncode == -signal.SIGTERM
