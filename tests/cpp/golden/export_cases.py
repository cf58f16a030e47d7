"""Writes the golden cases for antisway_golden_log from the Python presets (make golden-cases).

    python tests/cpp/golden/export_cases.py [--check]

For every case of ``tests/python/data/golden_v01.json`` (Scenarios 1 and 2 with each controller)
and of the industrial chain (Scenario 1 with the industrial sensors and drive and the Kalman
estimator, ``INDUSTRIAL``), one ``cases/<scenario>__<controller>.case`` file: every field of the
scenario's SimulationConfig and of the controller's configuration, walked through the binding's
field tables, in C99 hexadecimal floating point so that the C++ program reads back exactly the
numbers Python runs. It also writes ``golden_industrial.json``: the SHA-256 of every logged array
of the industrial cases as the Python binding computes them on this machine (x86-64), the
reference the other platforms are compared with (golden_v01.json is that of the paper's cases).

``--check`` writes nothing and fails when a committed file differs from what would be written
(tests/python/test_golden.py runs it), so the cases cannot drift from the presets.
"""

from __future__ import annotations

import argparse
import hashlib
import json
import sys
from pathlib import Path
from typing import Any, Dict, Iterator, List, Tuple

import numpy as np

import antisway
from antisway.controllers import make_controller, resolve
from antisway.scenario_file import get_scenario
from antisway.sensing import sensing_chain

HERE = Path(__file__).resolve().parent
GOLDEN_V01 = HERE.parents[1] / "python" / "data" / "golden_v01.json"
INDUSTRIAL_FILE = HERE / "golden_industrial.json"
# The industrial chain's cases: name -> (preset, sensors preset, controller).
INDUSTRIAL = {"scenario1_industrial": ("scenario1", "industrial")}
INDUSTRIAL_CONTROLLERS = ("asmc_tde", "tde_lqr")

Line = Tuple[str, str, int, float]


def config_lines(section: str, obj: Any) -> Iterator[Line]:
    """Every field of a configuration (and of its nested configurations) as (section, field, i, value)."""
    cls = type(obj)
    for f in cls.fields():
        name, kind, value = f["name"], f["kind"], getattr(obj, f["name"])
        if kind == "choice":
            yield section, name, 0, float(list(f["choices"]).index(str(value)))
        elif kind in ("flag", "integer"):
            yield section, name, 0, float(int(value))
        else:
            for i, x in enumerate(np.atleast_1d(np.asarray(value, dtype=float))):
                yield section, name, i, float(x)
    for m in cls.members():
        name = m["name"] if isinstance(m, dict) else str(m)
        value = getattr(obj, name, None)
        if value is not None and hasattr(type(value), "fields"):
            yield from config_lines(f"{section}.{name}", value)


def simulation_lines(sim: Any) -> Iterator[Line]:
    """The SimulationConfig: its table, nested configurations, the initial state, moves and disturbance."""
    for f in type(sim).fields():
        if f["size"] == 1:
            yield from config_lines_of_field(sim, f)
    # the case files' sections: sim.reference_limits, sim.reference_start, sim.moves.K
    for name, cfg in (("plant", sim.plant), ("reference_limits", sim.reference.limits), ("sensors", sim.sensors),
                      ("estimator", sim.estimator), ("actuator", sim.actuator)):
        yield from config_lines(f"sim.{name}", cfg)
    for i, x in enumerate(np.asarray(sim.reference.start, dtype=float)):
        yield "sim", "reference_start", i, float(x)
    for field in ("q", "qd"):
        for i, x in enumerate(np.asarray(getattr(sim.initial, field), dtype=float)):
            yield "sim.initial", field, i, float(x)
    for k, move in enumerate(sim.reference.moves):
        yield from config_lines(f"sim.moves.{k}", move)
    yield from disturbance_lines(sim.disturbance)


def config_lines_of_field(sim: Any, f: Dict[str, Any]) -> Iterator[Line]:
    value = getattr(sim, f["name"])
    if f["kind"] in ("flag", "integer"):
        yield "sim", f["name"], 0, float(int(value))
    else:
        yield "sim", f["name"], 0, float(value)


DISTURBANCE_KINDS = ("none", "harmonic", "white_noise", "table")  # the C++ enum's order


def disturbance_lines(d: Any) -> Iterator[Line]:
    state = d.to_dict()
    yield "sim.disturbance", "kind", 0, float(DISTURBANCE_KINDS.index(str(state["kind"])))
    for name in ("amplitude", "omega", "phase", "stddev", "times", "values"):
        for i, x in enumerate(np.ravel(np.asarray(state[name], dtype=float))):
            yield "sim.disturbance", name, i, float(x)
    yield "sim.disturbance", "seed", 0, float(int(state["seed"]))


def case_text(key: str, scenario: Any, controller: str) -> str:
    concrete = resolve(controller)
    ctrl = make_controller(controller, scenario)
    lines: List[Line] = list(simulation_lines(scenario.simulation_config()))
    lines += list(config_lines("ctrl", ctrl.config))
    out = [f"# {key}: written by tests/cpp/golden/export_cases.py (make golden-cases); do not edit",
           f"controller {concrete}"]
    out += [f"{s} {n} {i} {v.hex()}" for s, n, i, v in lines]
    return "\n".join(out) + "\n"


def industrial_scenario(preset: str, sensors: str) -> Any:
    return get_scenario(preset).replace(**sensing_chain(sensors))


def all_cases() -> Dict[str, Tuple[Any, str]]:
    """Case key ("scenario/controller") -> (scenario, controller name)."""
    cases: Dict[str, Tuple[Any, str]] = {}
    for key in sorted(json.loads(GOLDEN_V01.read_text())):
        scenario, controller = key.split("/")
        cases[key] = (get_scenario(scenario), controller)
    for name, (preset, sensors) in INDUSTRIAL.items():
        for controller in INDUSTRIAL_CONTROLLERS:
            cases[f"{name}/{controller}"] = (industrial_scenario(preset, sensors), controller)
    return cases


def industrial_digests(cases: Dict[str, Tuple[Any, str]]) -> str:
    golden: Dict[str, Dict[str, str]] = {}
    for key, (scenario, controller) in cases.items():
        if key.split("/")[0] not in INDUSTRIAL:
            continue
        arrays = antisway.simulate(scenario, controller).log["arrays"]
        golden[key] = {name: hashlib.sha256(np.ascontiguousarray(a).tobytes()).hexdigest()
                       for name, a in sorted(arrays.items())}
    return json.dumps(golden, indent=1, sort_keys=True) + "\n"


def expected_files() -> Dict[Path, str]:
    cases = all_cases()
    files = {HERE / "cases" / (key.replace("/", "__") + ".case"): case_text(key, sc, c)
             for key, (sc, c) in cases.items()}
    files[INDUSTRIAL_FILE] = industrial_digests(cases)
    return files


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--check", action="store_true", help="compare with the committed files; write nothing")
    args = ap.parse_args(argv)
    files = expected_files()
    if args.check:
        stale = [str(p.relative_to(HERE)) for p, text in files.items() if not p.exists() or p.read_text() != text]
        known = set(files)
        extra = [str(p.relative_to(HERE)) for p in (HERE / "cases").glob("*.case") if p not in known]
        for p in stale + extra:
            print(f"out of date: tests/cpp/golden/{p} (run make golden-cases)")
        return 1 if stale or extra else 0
    (HERE / "cases").mkdir(exist_ok=True)
    for p in (HERE / "cases").glob("*.case"):
        if p not in files:
            p.unlink()
    for p, text in files.items():
        p.write_text(text)
    print(f"wrote {len(files)} files in tests/cpp/golden/")
    return 0


if __name__ == "__main__":
    sys.exit(main())
