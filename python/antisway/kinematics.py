"""Where the crane's bodies are: :func:`crane_points` (docs/model.md, "Kinematics")."""

from __future__ import annotations

from typing import Tuple

import numpy as np

__all__ = ["crane_points"]


def crane_points(q: np.ndarray, l1: float, l2: float) -> Tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Trolley, hook and payload positions from the coordinates.

    ``p1 = (x + l1 S1 C2, y + l1 S2, -l1 C1 C2)``, ``p2 = p1 + (l2 S3 C4, l2 S4, -l2 C3 C4)``.

    Parameters
    ----------
    q : numpy.ndarray, shape (n, 6)
        Coordinates ``[x, y, th1, th2, th3, th4]``.
    l1, l2 : float
        Hook cable and rigging lengths [m].

    Returns
    -------
    tuple of numpy.ndarray, each shape (n, 3)
        Trolley ``(x, y, 0)``, hook ``p1`` and payload ``p2`` [m].
    """
    q = np.asarray(q, dtype=float)
    s, c = np.sin(q[:, 2:]), np.cos(q[:, 2:])
    trolley = np.column_stack([q[:, 0], q[:, 1], np.zeros(len(q))])
    hook = trolley + l1 * np.column_stack([s[:, 0] * c[:, 1], s[:, 1], -c[:, 0] * c[:, 1]])
    payload = hook + l2 * np.column_stack([s[:, 2] * c[:, 3], s[:, 3], -c[:, 2] * c[:, 3]])
    return trolley, hook, payload
