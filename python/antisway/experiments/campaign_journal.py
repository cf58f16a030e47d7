"""The journal of a campaign: one line per finished run, so that an interrupted campaign loses
nothing and ``antisway campaign --resume`` continues it.

The journal is a JSON-lines file: a header ``{"journal": "antisway campaign", "fingerprint":
..., "name": ..., "n": ...}`` (the fingerprint is the SHA-256 of the configuration's TOML form),
then ``{"scenario": i, "controller": c, "row": {...}}`` per finished run, appended, flushed and
``fsync``-ed after each chunk of runs. A torn last line (the process killed while writing) is
ignored on resume. A run's row reads back exactly (floats are written as their shortest repr),
so a resumed campaign gives the same table as an uninterrupted one.
"""

from __future__ import annotations

import hashlib
import json
import os
from typing import Any, Dict, Sequence, Tuple

import numpy as np

from antisway.experiments.campaign_config import CampaignConfig
from antisway.io import PathLike

__all__ = ["CampaignJournal", "JournalError"]

_MAGIC = "antisway campaign"


class JournalError(ValueError):
    """A journal that cannot be used: left by another configuration, or present without resume."""


def _plain(v: Any) -> Any:
    if isinstance(v, np.generic):
        return v.item()
    if isinstance(v, np.ndarray):
        return v.tolist()
    raise TypeError(f"not JSON serialisable: {type(v).__name__}")


class CampaignJournal:
    """Finished runs of one campaign, on disk.

    Parameters
    ----------
    path : str or os.PathLike
        The journal file.
    config : CampaignConfig
        The campaign; a journal of another configuration is refused.
    resume : bool
        Continue from an existing journal (a missing one starts fresh). Without it an existing
        journal is refused rather than overwritten: it holds finished runs.

    Raises
    ------
    JournalError
        An existing journal without ``resume``, or one of another configuration.
    """

    def __init__(self, path: PathLike, config: CampaignConfig, resume: bool) -> None:
        self.path = os.fspath(path)
        self.fingerprint = hashlib.sha256(config.to_toml().encode("utf-8")).hexdigest()
        #: (controller, scenario index) -> the run's row, for every finished run.
        self.done: Dict[Tuple[str, int], Dict[str, Any]] = {}
        exists = os.path.exists(self.path)
        if exists and not resume:
            raise JournalError(f"{self.path} holds the finished runs of an interrupted campaign: continue it with "
                               f"--resume, or delete the file to start again")
        if exists:
            self._read()
        else:
            header = {"journal": _MAGIC, "fingerprint": self.fingerprint, "name": config.name, "n": config.n}
            with open(self.path, "w", encoding="utf-8") as fh:
                fh.write(json.dumps(header) + "\n")
                fh.flush()
                os.fsync(fh.fileno())

    def _read(self) -> None:
        with open(self.path, encoding="utf-8") as fh:
            lines = fh.read().split("\n")
        try:
            header = json.loads(lines[0])
        except (json.JSONDecodeError, IndexError):
            header = {}
        if not isinstance(header, dict) or header.get("journal") != _MAGIC:
            raise JournalError(f"{self.path} is not a campaign journal")
        if header.get("fingerprint") != self.fingerprint:
            raise JournalError(f"{self.path} belongs to another campaign configuration (delete it to start again)")
        for line in lines[1:]:
            try:
                rec = json.loads(line)
            except json.JSONDecodeError:
                continue  # a torn last line: that run is simply run again
            self.done[(str(rec["controller"]), int(rec["scenario"]))] = rec["row"]

    def append(self, controller: str, indices: Sequence[int], rows: Sequence[Dict[str, Any]]) -> None:
        """Record finished runs (flushed and fsync-ed before returning).

        Parameters
        ----------
        controller : str
            The controller of these runs.
        indices : sequence of int
            Their scenario indices.
        rows : sequence of dict
            Their summary rows, in the order of ``indices``.
        """
        text = "".join(json.dumps({"scenario": int(i), "controller": controller, "row": r}, default=_plain) + "\n"
                       for i, r in zip(indices, rows))
        with open(self.path, "a", encoding="utf-8") as fh:
            fh.write(text)
            fh.flush()
            os.fsync(fh.fileno())
        for i, r in zip(indices, rows):
            self.done[(controller, int(i))] = json.loads(json.dumps(r, default=_plain))

    def remove(self) -> None:
        """Delete the journal (after the campaign's files are written)."""
        if os.path.exists(self.path):
            os.remove(self.path)
