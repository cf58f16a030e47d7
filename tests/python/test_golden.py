"""Scenarios 1 and 2 are one move each and their logs are bit-identical to version 0.1.

``data/golden_v01.json`` holds the SHA-256 of every logged array of every controller on both
scenarios, as version 0.1 (commit e292eaa, reference frozen into each controller's
configuration) computed them on this machine class. Version 0.2 feeds the same quintic move
through the online reference generator; the numbers must not change by a single bit.

Exceptions, deliberate, both for issue 11:

* the ``tde_lqr`` entries were regenerated for its discrete-time design (DARE on the sampled
  swing model with the inner loop's lag), which changes TDE-LQR's gain and so its logs, and again
  for issue 27 (the payload as the tracked output: weights on the payload's position, a reference
  that leads the payload; their ``indices_before_angle_addition.json`` entries with them);
* the Scenario 1 entries (harmonic disturbance) were regenerated for its item 7: the disturbance
  at the RK4 stage times comes from one libm sin/cos per control period and the angle-addition
  formula (``DisturbanceEvaluator``), which differs from ``std::sin`` at each stage time in the
  last bits of the phase; and ``scenario2/smc_sac_model`` for the model reading moved onto the
  structured solve of the mass matrix (``force_response``). The other Scenario 2 entries stay
  those of version 0.1 (the flush-to-zero guard and the split of ``forward_dynamics`` into a
  factorisation and a solve are bit-identical).

How far those changes moved the results is bounded by :func:`test_indices_match_before_item7`:
the ISE, ITSE, IAE and ITAE of every output against ``data/indices_before_angle_addition.json``,
computed by the package of the commit before them (c09d4d4), to 1e-12 relative (measured: at
most 1.1e-13).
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


INDICES_BEFORE = json.loads((Path(__file__).parent / "data" / "indices_before_angle_addition.json").read_text())


@pytest.mark.parametrize("key", sorted(INDICES_BEFORE))
def test_indices_match_before_item7(key):
    scenario, controller = key.split("/")
    table = antisway.simulate(scenario, controller).metrics().index_table()
    assert set(table) == set(INDICES_BEFORE[key])
    for output, indices in INDICES_BEFORE[key].items():
        for name, before in indices.items():
            assert table[output][name] == pytest.approx(before, rel=1e-12, abs=0.0), f"{key}: {output} {name}"


CROSS_GOLDEN = Path(__file__).resolve().parents[1] / "cpp" / "golden"


def test_cross_platform_cases_are_those_of_the_presets():
    """The C++ golden-log program's cases (and the industrial chain's x86-64 digests) are what
    tests/cpp/golden/export_cases.py writes from today's presets (make golden-cases)."""
    import runpy

    export = runpy.run_path(str(CROSS_GOLDEN / "export_cases.py"))
    assert export["main"](["--check"]) == 0, "tests/cpp/golden is out of date: run make golden-cases"
