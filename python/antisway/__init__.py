"""antisway: real-time anti-sway control of a 3D double-pendulum overhead crane.

The dynamics, controllers and simulator live in the C++ core (``antisway._core``); this
package re-exports them with numpy in and numpy out.
"""

from antisway._core import (
    CraneParams,
    DynamicsStatus,
    Plant,
    __version__,
    coriolis,
    forward_dynamics,
    gravity,
    mass_matrix,
    minimum_potential_energy,
    potential_energy,
    resistance,
    total_energy,
)

__all__ = [
    "CraneParams",
    "DynamicsStatus",
    "Plant",
    "__version__",
    "coriolis",
    "forward_dynamics",
    "gravity",
    "mass_matrix",
    "minimum_potential_energy",
    "potential_energy",
    "resistance",
    "total_energy",
]
