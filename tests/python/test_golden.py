"""Scenarios 1 and 2 are one move each and their logs are bit-identical to version 0.1.

``data/golden_v01.json`` holds the SHA-256 of every logged array of every controller on both
scenarios, as version 0.1 (commit e292eaa, reference frozen into each controller's
configuration) computed them on this machine class. Version 0.2 feeds the same quintic move
through the online reference generator; the numbers must not change by a single bit.

Exception, deliberate: the ``tde_lqr`` entries were regenerated for issue 11, whose discrete-time
design (DARE on the sampled swing model with the inner loop's lag) changes TDE-LQR's gain and so
its logs. The ASMC-TDE and SMC-SAC entries are still those of version 0.1, and stay
bit-identical through issue 11's flush-to-zero guard and per-sample disturbance values.
"""

from __future__ import annotations

import hashlib
import json
from pathlib import Path

import numpy as np
import pytest

import antisway

GOLDEN = json.loads((Path(__file__).parent / "data" / "golden_v01.json").read_text())


@pytest.mark.parametrize("key", sorted(GOLDEN))
def test_log_is_bit_identical_to_v01(key):
    scenario, controller = key.split("/")
    r = antisway.simulate(scenario, controller)
    arrays = r.log["arrays"]
    assert set(arrays) == set(GOLDEN[key])
    for name, digest in GOLDEN[key].items():
        got = hashlib.sha256(np.ascontiguousarray(arrays[name]).tobytes()).hexdigest()
        assert got == digest, f"{key}: {name} differs from version 0.1"
