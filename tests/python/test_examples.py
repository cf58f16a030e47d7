"""The Python examples run and print what their docstrings promise (so they cannot rot)."""

from __future__ import annotations

import pathlib
import subprocess
import sys

import pytest

EXAMPLES = pathlib.Path(__file__).resolve().parents[2] / "examples"


@pytest.mark.parametrize("script, must_print", [
    ("python_controller.py", ("trolley_pd", "tde_lqr", "x slower")),
    ("tde_lqr_weight_sweep.py", ("ASMC-TDE (Table 1)", "COMPLETED")),
    ("cycle_time_seeds.py --seeds 2 --periods 2,6", ("T = 6 ms: pinned seed 0.0283 rad", "2 seeds mean")),
])
def test_example_runs(script, must_print):
    script, *args = script.split()
    run = subprocess.run([sys.executable, str(EXAMPLES / script), *args], capture_output=True, text=True, timeout=600)
    assert run.returncode == 0, run.stderr
    for text in must_print:
        assert text in run.stdout, run.stdout
