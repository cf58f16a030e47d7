"""SIGINT and SIGTERM as exceptions that can wait for the end of a short critical section.

The command line (:func:`antisway.cli.main`) installs :func:`raising` handlers: Ctrl-C raises
``KeyboardInterrupt`` and SIGTERM raises :class:`Terminated` in the main thread, so that a
command unwinds (staging folders and temporary files removed, worker processes ended) instead
of dying where it stands. Inside :func:`deferred` (starting a worker process, which must be
known to its pool before the pool can end it) the exception is raised when the block ends.

A handler runs wherever the main thread is at the signal, also inside a finalizer (a
``__del__`` or a weakref callback that the garbage collector runs), where Python swallows any
exception (``Exception ignored in ...``): the command would go on as if no signal had come,
waiting for its runs while the workers compute. While :func:`installed` is in force, such a
swallowed exception is caught by ``sys.unraisablehook`` and the signal is sent to the main
thread again, so that it is raised in the code the finalizer had interrupted.

:func:`on_signal` registers an action that a handler runs at the signal, before it raises:
what must not wait for the unwinding (worker processes that would compute on while the
unwinding waits, under load, for a CPU they share) is ended there.
"""

from __future__ import annotations

import contextlib
import signal
import sys
import threading
from types import FrameType
from typing import Any, Callable, Iterator, List, Optional, Tuple, Type

__all__ = ["Terminated", "deferred", "installed", "on_signal", "raising"]


class Terminated(KeyboardInterrupt):
    """Raised in the main thread by SIGTERM while a command runs; it unwinds like Ctrl-C."""


_depth = 0
_pending: List[Type[BaseException]] = []
#: Seconds after a swallowed signal before it is sent again (time for the main thread to leave
#: the finalizer and the hook).
_RESEND_DELAY_S = 0.01
#: The last exception a handler raised and its signal (to know it again in the unraisable hook).
_last_raised: Optional[Tuple[BaseException, int]] = None
#: True while installed() is in force; held with _resend_lock, so that a signal is sent again
#: only while its handler is still the raising one (never to a default handler, which would kill).
_active = False
_in_hook = False
_resend_lock = threading.Lock()
#: Actions run by a handler at the signal, before it raises (on_signal).
_actions: List[Callable[[], None]] = []


def raising(kind: Type[BaseException]) -> Callable[[int, Optional[FrameType]], None]:
    """A signal handler that raises ``kind()``, or holds it back inside :func:`deferred`.

    Parameters
    ----------
    kind : type
        The exception (``KeyboardInterrupt``, :class:`Terminated`).

    Returns
    -------
    callable
        For :func:`signal.signal`.
    """
    def handler(signum: int, frame: Optional[FrameType]) -> None:
        global _last_raised
        if _depth > 0:
            if not _pending:
                _pending.append(kind)
            return
        if _in_hook:  # raised here, the hook's own error would be printed and lost: later
            _send_again(signum)
            return
        _run_actions()
        exc = kind()
        _last_raised = (exc, signum)
        raise exc

    return handler


def _run_actions() -> None:
    """The :func:`on_signal` actions, newest first; one that fails does not stop the signal."""
    for action in reversed(list(_actions)):
        try:
            action()
        except Exception:  # noqa: BLE001 - the signal is raised whatever an action does
            pass


@contextlib.contextmanager
def on_signal(action: Callable[[], None]) -> Iterator[None]:
    """Run ``action()`` at a signal in the block, before its exception is raised.

    For what must end at once rather than when the unwinding reaches it. It runs in the main
    thread, between two steps of whatever code was running, and may run again (a signal sent
    again, see :func:`installed`): it must be short, never block, and be harmless to repeat.
    Inside :func:`deferred` it runs when the held-back exception is raised.

    Parameters
    ----------
    action : callable
        Called with no arguments; its exceptions are ignored.

    Yields
    ------
    None
    """
    _actions.append(action)
    try:
        yield
    finally:
        _actions.remove(action)


@contextlib.contextmanager
def deferred() -> Iterator[None]:
    """Hold back the exceptions of :func:`raising` handlers until the block ends.

    Main thread only (elsewhere no handler runs anyway). The first signal held back is raised
    when the outermost block ends.

    Yields
    ------
    None
    """
    global _depth
    if threading.current_thread() is not threading.main_thread():
        yield
        return
    _depth += 1
    try:
        yield
    finally:
        _depth -= 1
        if _depth == 0 and _pending:
            kind = _pending.pop()
            _pending.clear()
            _run_actions()
            raise kind()


@contextlib.contextmanager
def installed() -> Iterator[None]:
    """SIGINT raises ``KeyboardInterrupt`` and SIGTERM :class:`Terminated` for the block.

    Both through :func:`raising`; the previous handlers are restored. Nothing changes outside
    the main thread, and a SIGINT that is not at Python's default handler (ignored, as for a
    background job, or handled by the host program) is left as it is.

    Yields
    ------
    None
    """
    if threading.current_thread() is not threading.main_thread():
        yield
        return
    global _active
    previous = {s: signal.getsignal(s) for s in (signal.SIGINT, signal.SIGTERM)}
    previous_hook = sys.unraisablehook
    sys.unraisablehook = _unraisable_hook(previous_hook)
    signal.signal(signal.SIGTERM, raising(Terminated))
    if previous[signal.SIGINT] is signal.default_int_handler:
        signal.signal(signal.SIGINT, raising(KeyboardInterrupt))
    was_active, _active = _active, True
    try:
        yield
    finally:
        with _resend_lock:
            _active = was_active
            for s, h in previous.items():
                signal.signal(s, h)
            sys.unraisablehook = previous_hook


def _unraisable_hook(previous: Callable[[Any], None]) -> Callable[[Any], None]:
    """``sys.unraisablehook`` for :func:`installed`: the exception of a :func:`raising` handler
    that a finalizer swallowed is not printed, and its signal is sent again; anything else goes
    to ``previous``."""
    def hook(unraisable: Any) -> None:
        global _in_hook
        raised = _last_raised
        if raised is None or unraisable.exc_value is not raised[0]:
            previous(unraisable)
            return
        _in_hook = True
        try:
            _send_again(raised[1])
        finally:
            _in_hook = False

    return hook


def _send_again(signum: int) -> None:
    """Send ``signum`` to the main thread after :data:`_RESEND_DELAY_S`, from a helper thread,
    if the raising handlers are still installed then."""
    main = threading.main_thread().ident

    def send() -> None:
        with _resend_lock:
            if _active and main is not None:
                signal.pthread_kill(main, signum)

    timer = threading.Timer(_RESEND_DELAY_S, send)
    timer.daemon = True
    timer.start()
