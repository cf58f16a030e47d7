"""docs/commissioning.md: its marked commands run, in order, in one shell in an empty folder, and
the crane they identify is the one that stood in for the real crane."""

from __future__ import annotations

import os
import pathlib
import re
import subprocess
import sys

import pytest

ROOT = pathlib.Path(__file__).resolve().parents[2]
GUIDE = ROOT / "docs" / "commissioning.md"
RT_HOST = ROOT / "build" / "rt_host" / "rt_host"
_BLOCK = re.compile(r"<!-- run(: (?P<kind>[\w-]+))? -->\n```sh\n(?P<body>.*?)```", re.S)


def blocks(kind=None):
    """The shell blocks of the guide marked ``<!-- run -->`` (or ``<!-- run: KIND -->``), in order."""
    return [m["body"] for m in _BLOCK.finditer(GUIDE.read_text()) if m["kind"] == kind]


def test_the_guide_marks_its_steps():
    steps = "\n".join(blocks())
    for command in ("antisway design", "antisway run", "antisway identify --experiment", "antisway identify runs/",
                    "antisway export fmu"):
        assert command in steps, command
    assert len(blocks("rt_host")) == 1


@pytest.fixture(scope="module")
def guide_run(tmp_path_factory):
    """Every marked block of the guide run in one bash in an empty folder."""
    work = tmp_path_factory.mktemp("commissioning")
    env = dict(os.environ, PATH=f"{pathlib.Path(sys.executable).parent}{os.pathsep}{os.environ.get('PATH', '')}",
               ANTISWAY_ROOT=str(ROOT))
    script = "set -euo pipefail\n" + "\n".join(blocks())
    run = subprocess.run(["bash", "-c", script], cwd=work, env=env, capture_output=True, text=True, timeout=900)
    return work, run


def test_the_guides_commands_run_and_identify_the_crane(guide_run):
    import antisway
    from antisway.scenario_file import get_scenario

    work, run = guide_run
    assert run.returncode == 0, run.stdout[-3000:] + run.stderr[-3000:]
    crane = get_scenario(str(work / "crane.toml"))
    true = antisway.crane_preset("overhead_10t").params
    assert abs(crane.nominal.l1 / true.l1 - 1) < 0.02, crane.nominal.l1
    assert crane.plant == crane.nominal
    for name in ("datasheet", "crane", "commissioned"):
        assert (work / "runs" / name / "metrics.json").is_file(), name
    assert "tde_lqr.Q[0] = " in run.stdout and "nominal.l1 = " in run.stdout
    assert (work / "controller.fmu").is_file()


@pytest.mark.skipif(not RT_HOST.is_file(), reason="build/rt_host/rt_host not built (docs/commissioning.md, step 5)")
def test_the_guides_rt_host_step_runs():
    env = dict(os.environ, ANTISWAY_ROOT=str(ROOT))
    run = subprocess.run(["bash", "-c", "set -euo pipefail\n" + blocks("rt_host")[0]], env=env, capture_output=True,
                         text=True, timeout=120)
    assert run.returncode == 0, run.stderr
    assert "wake-up latency" in run.stdout
