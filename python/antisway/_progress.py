"""The one progress mechanism: :func:`track`, a tqdm bar plus an optional callback.

Long work (a campaign, a tuning, the runs of ``antisway run``) reports how far it is through
:func:`track`; messages go through :mod:`logging` (module loggers under ``"antisway"``).

* The bar is drawn on stderr when the ``"antisway"`` logger is enabled for INFO, i.e. when the
  application asked for progress messages: ``antisway`` does (``--quiet`` sets WARNING and
  silences both). A library user who has not configured logging sees neither.
* A callback, where a caller wants one, always has the signature :data:`ProgressCallback`,
  ``callback(done, total)``, and is called after every step.
"""

from __future__ import annotations

import contextlib
import logging
import sys
from typing import Callable, Iterator, Optional

from tqdm import tqdm

__all__ = ["ProgressCallback", "bars_enabled", "track"]

#: ``callback(done, total)``: called with the number of steps done so far and the total.
ProgressCallback = Callable[[int, int], None]

_BAR_FORMAT = "{desc}: {n_fmt}/{total_fmt} {unit} |{bar:24}| {percentage:3.0f}% [{elapsed}<{remaining}{postfix}]"


def bars_enabled() -> bool:
    """Whether progress bars are drawn: the ``"antisway"`` logger is enabled for INFO.

    Returns
    -------
    bool
        True when the application shows progress messages.
    """
    return logging.getLogger("antisway").isEnabledFor(logging.INFO)


class _Advance:
    """What :func:`track` yields: ``advance(n, note)`` moves the bar and calls the callback."""

    def __init__(self, total: int, bar: Optional[tqdm], callback: Optional[ProgressCallback]) -> None:
        self.total = total
        self.done = 0
        self.bar = bar
        self.callback = callback

    def __call__(self, n: int = 1, note: Optional[str] = None) -> None:
        self.done += n
        if self.bar is not None:
            if note is not None:
                self.bar.set_postfix_str(note, refresh=False)
            self.bar.update(n)
        if self.callback is not None:
            self.callback(self.done, self.total)


@contextlib.contextmanager
def track(total: int, desc: str, unit: str, callback: Optional[ProgressCallback] = None) -> Iterator[_Advance]:
    """Report the progress of ``total`` steps of work.

    Parameters
    ----------
    total : int
        Number of steps.
    desc : str
        What is being done (the bar's label).
    unit : str
        What a step is (``"runs"``, ``"evaluations"``).
    callback : ProgressCallback, optional
        ``callback(done, total)`` after every step.

    Yields
    ------
    callable
        ``advance(n=1, note=None)``: ``n`` more steps are done; ``note`` is shown beside the bar.
    """
    bar = None
    if bars_enabled():
        # Drawn at every step (no rate limit): the steps of this package are coarse (a chunk of
        # runs, a generation), and a log read afterwards shows each of them.
        bar = tqdm(total=total, desc=desc, unit=unit, file=sys.stderr, mininterval=0, miniters=1,
                   bar_format=_BAR_FORMAT, dynamic_ncols=False, leave=True)
    try:
        yield _Advance(total, bar, callback)
    finally:
        if bar is not None:
            bar.close()
