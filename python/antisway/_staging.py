"""An output folder that is always one complete run or the previous one.

:class:`StagedFolder` creates a staging folder next to the target at once (so an unusable
target fails before any work), the caller writes every file into it, and :meth:`commit`
swaps it in place of the target under an exclusive lock (``fcntl.flock`` on a hidden lock file
beside the target), so that two runs into one folder never mix: the last to finish wins, whole.
:meth:`discard` (also on leaving a ``with`` block without commit) removes the staging folder.
"""

from __future__ import annotations

import fcntl
import os
import shutil
import tempfile
from types import TracebackType
from typing import Optional, Type

from antisway.io import PathLike, current_umask

__all__ = ["StagedFolder"]


class StagedFolder:
    """A staging folder beside ``target``, swapped in by :meth:`commit`.

    Parameters
    ----------
    target : str or os.PathLike
        The output folder; it may exist (a folder: replaced whole at commit) or not.
    marker : str
        A file every output of this kind holds (``metrics.json``, ``summary.json``): an
        existing non-empty folder without it is not a previous output and is refused, so that
        ``--out ~/Documents`` cannot replace a folder of other files.

    Raises
    ------
    OSError
        ``target`` exists and is not a folder, or is a non-empty folder without ``marker``,
        or its parent folder cannot be created or written (a read-only file system, no
        permission); the message names the path.
    """

    def __init__(self, target: PathLike, marker: str) -> None:
        self.target = os.path.abspath(os.fspath(target))
        parent, base = os.path.split(self.target)
        if os.path.lexists(self.target) and not os.path.isdir(self.target):
            raise NotADirectoryError(f"{self.target} exists and is not a folder")
        if os.path.isdir(self.target) and os.listdir(self.target) and \
                not os.path.exists(os.path.join(self.target, marker)):
            raise FileExistsError(f"{self.target} is not empty and holds no previous output (no {marker}); it "
                                  f"would be replaced whole: choose another folder")
        os.makedirs(parent, exist_ok=True)
        self._parent, self._base = parent, base
        #: The staging folder: write every file here.
        self.path: Optional[str] = tempfile.mkdtemp(prefix=f".{base}.staging-", dir=parent)
        os.chmod(self.path, 0o777 & ~current_umask())  # mkdtemp's 0700 would outlive the swap

    def commit(self) -> None:
        """Replace the target by the staging folder (the previous target is removed)."""
        if self.path is None:
            raise RuntimeError("StagedFolder: already committed or discarded")
        lock_path = os.path.join(self._parent, f".{self._base}.lock")
        old: Optional[str] = None
        with open(lock_path, "a") as lock:
            fcntl.flock(lock, fcntl.LOCK_EX)
            if os.path.lexists(self.target):
                if not os.path.isdir(self.target):
                    raise NotADirectoryError(f"{self.target} exists and is not a folder")
                old = tempfile.mkdtemp(prefix=f".{self._base}.old-", dir=self._parent)
                os.rename(self.target, os.path.join(old, "previous"))
            os.rename(self.path, self.target)
            self.path = None
        if old is not None:
            shutil.rmtree(old, ignore_errors=True)

    def discard(self) -> None:
        """Remove the staging folder (nothing happens after :meth:`commit`)."""
        if self.path is not None:
            shutil.rmtree(self.path, ignore_errors=True)
            self.path = None

    def __enter__(self) -> "StagedFolder":
        return self

    def __exit__(self, kind: Optional[Type[BaseException]], exc: Optional[BaseException],
                 tb: Optional[TracebackType]) -> None:
        self.discard()
