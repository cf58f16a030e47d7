"""Fixtures shared by several test files."""

from __future__ import annotations

import pytest

import antisway
from antisway.controllers import DEFAULT_CONTROLLERS


@pytest.fixture(scope="session")
def paper_runs():
    """Both paper scenarios with every default controller, run once per session (about 1 s)."""
    return {sc: {c: antisway.simulate(sc, c) for c in DEFAULT_CONTROLLERS} for sc in ("scenario1", "scenario2")}


@pytest.fixture
def dashboard_port_taken():
    """Port 8787 (the dask dashboard's default) held for the test, as another program might.

    A cluster that starts a dashboard warns when the port is taken, and under
    ``filterwarnings = ["error"]`` that warning fails the test: clusters must start without one.
    If the port is already held by someone else, the condition holds anyway.
    """
    import socket

    s = socket.socket(socket.AF_INET, socket.SOCK_STREAM)
    try:
        s.bind(("", 8787))
        s.listen(1)
    except OSError:
        pass  # taken already
    try:
        yield 8787
    finally:
        s.close()


@pytest.fixture(scope="session")
def beyond_runs():
    """Full 50 s runs of both scenarios with ASMC-TDE, SMC-SAC and TDE-LQR (about 0.1 s each)."""
    return {sc: {c: antisway.simulate(sc, c) for c in ("asmc_tde", "smc_sac", "tde_lqr")}
            for sc in ("scenario1", "scenario2")}
