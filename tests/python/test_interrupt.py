"""SIGINT/SIGTERM as exceptions (antisway._interrupt): a signal is never lost, also when its
handler runs inside a finalizer, where Python swallows every exception."""

from __future__ import annotations

import signal
import sys
import time

import pytest

from antisway._interrupt import Terminated, deferred, installed


@pytest.fixture(autouse=True)
def python_default_sigint():
    """SIGINT at Python's default handler, which installed() replaces (an earlier test, or the
    program hosting these tests, may have left another one)."""
    previous = signal.signal(signal.SIGINT, signal.default_int_handler)
    yield
    signal.signal(signal.SIGINT, previous)


class _SignalsWhenDropped:
    """An object whose finalizer receives the signal: the handler runs inside ``__del__``."""

    def __init__(self, sig: int) -> None:
        self.sig = sig

    def __del__(self) -> None:
        signal.raise_signal(self.sig)


def _wait_in_the_block(seconds: float = 10.0) -> None:
    """Python code after the finalizer, long enough for a signal sent again to arrive."""
    end = time.monotonic() + seconds
    while time.monotonic() < end:
        time.sleep(0.01)


@pytest.mark.parametrize("sig, kind", [(signal.SIGTERM, Terminated), (signal.SIGINT, KeyboardInterrupt)])
def test_a_signal_whose_handler_runs_inside_a_finalizer_is_raised_in_the_block(monkeypatch, sig, kind):
    printed = []
    monkeypatch.setattr(sys, "unraisablehook", printed.append)
    with pytest.raises(kind):
        with installed():
            _SignalsWhenDropped(sig)  # dropped at once: the handler's exception is swallowed in __del__
            _wait_in_the_block()
    assert printed == []  # nothing printed as "Exception ignored"
    assert sys.unraisablehook == printed.append  # the hook before the block is back


def test_a_swallowed_signal_inside_a_deferred_block_is_raised_when_the_block_ends(monkeypatch):
    monkeypatch.setattr(sys, "unraisablehook", lambda u: None)
    got = []
    with pytest.raises(Terminated):
        with installed():
            _SignalsWhenDropped(signal.SIGTERM)
            with deferred():
                _wait_in_the_block(0.5)  # the signal sent again arrives here and is held back
                got.append("the deferred block ran to its end")
    assert got == ["the deferred block ran to its end"]


def test_other_exceptions_of_finalizers_still_reach_the_previous_hook(monkeypatch):
    printed = []
    monkeypatch.setattr(sys, "unraisablehook", printed.append)

    class Fails:
        def __del__(self):
            raise ValueError("in a finalizer")

    with installed():
        Fails()
    assert [type(u.exc_value) for u in printed] == [ValueError]


def test_nothing_is_sent_again_after_the_block(monkeypatch):
    """A signal swallowed in the block's last finalizer is not sent once the default handler is
    back (it would kill the process): the block ends normally."""
    monkeypatch.setattr(sys, "unraisablehook", lambda u: None)
    previous = signal.getsignal(signal.SIGTERM)
    with installed():
        _SignalsWhenDropped(signal.SIGTERM)
    time.sleep(0.2)  # past the resend delay: this process is still alive to run the asserts
    assert signal.getsignal(signal.SIGTERM) is previous
