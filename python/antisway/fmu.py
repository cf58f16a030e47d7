"""The FMI 2.0 Co-Simulation FMUs built with the package (``antisway export fmu``).

``antisway_controller.fmu`` holds a controller with its reference generator,
``antisway_crane.fmu`` the plant and ``antisway_sway_filter.fmu`` the sway filter of a
speed-controlled crane (operator speed in, speed reference out); their variables are listed in ``docs/fmu_variables.md``
(generated from the C++ field tables) and their use in ``docs/integration.md``.
"""

from __future__ import annotations

import os
import shutil
from pathlib import Path
from typing import Union

from antisway.io import atomic_writer

__all__ = ["FMU_NAMES", "fmu_path", "export_fmu"]

#: The FMUs the package ships, by the name ``antisway export fmu`` takes.
FMU_NAMES = ("controller", "crane", "sway_filter")


def fmu_path(which: str) -> Path:
    """The packaged FMU file.

    Parameters
    ----------
    which : {"controller", "crane", "sway_filter"}
        Which FMU.

    Returns
    -------
    pathlib.Path
        ``antisway/fmu/antisway_<which>.fmu`` inside the installed package.

    Raises
    ------
    ValueError
        For another name.
    FileNotFoundError
        When the package was built without FMUs (``ANTISWAY_BUILD_FMU=OFF``).
    """
    if which not in FMU_NAMES:
        raise ValueError(f"the FMU is one of {', '.join(FMU_NAMES)} (got {which!r})")
    path = Path(__file__).with_name("fmu") / f"antisway_{which}.fmu"
    if not path.is_file():
        raise FileNotFoundError(
            f"{path} is missing: this build of antisway has no FMUs (rebuild with ANTISWAY_BUILD_FMU=ON "
            "and FMPy installed, which provides the FMI headers)")
    return path


def export_fmu(which: str, out: Union[str, os.PathLike]) -> Path:
    """Copy a packaged FMU to ``out``: written beside it, then renamed, so ``out`` is never a
    half-written file (its mode: an existing file's, else what the umask allows).

    Parameters
    ----------
    which : {"controller", "crane", "sway_filter"}
        Which FMU.
    out : path
        The file to write (its folder must exist).

    Returns
    -------
    pathlib.Path
        ``out``.

    Raises
    ------
    FileNotFoundError
        When the folder of ``out`` does not exist, or the package has no FMUs.
    """
    src = fmu_path(which)
    out = Path(out)
    if not out.parent.is_dir():
        raise FileNotFoundError(f"{out.parent} does not exist: create the folder first")
    with open(src, "rb") as fh_in, atomic_writer(out, suffix=".fmu") as fh_out:
        shutil.copyfileobj(fh_in, fh_out)
    return out
