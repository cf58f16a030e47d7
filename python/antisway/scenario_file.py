"""Scenario files (TOML): a scenario's :meth:`~antisway.scenario.Scenario.to_dict` written out.

A file is read in two steps: the conveniences of a file are resolved into plain data (``base``, a
preset scenario the file changes, and ``preset = "..."`` in ``[plant]``, ``[sensors]`` and
``[actuator]``), then :meth:`Scenario.from_dict` reads it, every value checked by the C++ tables
of the configuration tree. A bad file raises :class:`ScenarioFileError` naming the file, the full
path of the key and the reason. :func:`get_scenario` turns a preset name, a file path or a
:class:`Scenario` into a scenario; :func:`apply_gains_file` takes only the ``[gains.FAMILY]``
tables of a file.

The keys are those of :meth:`Scenario.to_dict`, the names of the C++ members (every field's
range in docs/configuration.md); all optional. Without ``base`` the defaults are the Table 1
conditions with no disturbance and seed 0::

    base = "scenario2"            # start from a preset, then override
    name = "my_run"               # default: the base's name, else the file name
    description = "..."
    seed = 2026                   # 0 <= seed < 2**64, drives the white noise and the sensors
    T = 0.002                     # control period [s]: the one time base
    duration = 50.0               # [s], >= T
    substeps = 4                  # RK4 steps of the plant per control period
    divergence_angle = 1.5707963  # (0, pi/2]

    [plant]                       # true plant: any CraneParams field
    preset = "overhead_10t"       # optional, a crane (docs/cranes.md): lab | overhead_10t | gantry_40t;
    m2 = 6.0                      #   it brings its standard move, limits and duration, and the
                                  #   nominal defaults to the plant; the keys given change them
    [nominal]                     # the controllers' and the estimator's parameters
    l1 = 1.0
    [initial]                     # the initial state
    q = [0, 0, 0.052, 0.052, 0.052, 0.052]
    qd = [0, 0, 0, 0, 0, 0]
    [reference]                   # the reference generator
    start = [0, 0]                # where the reference holds until the first move [m]
    [[reference.moves]]           # each from the reference's state at its time, in order
    at = 0.0                      # [s]
    goal = [3, 3]                 # [m]
    duration = [30, 20]           # T_x, T_y [s]; leave out to derive it from [reference.limits]
    [reference.limits]            # max_velocity, max_acceleration, max_jerk (2 numbers each)
    [disturbance]
    kind = "white_noise"          # none | paper_harmonic | harmonic | white_noise | table
    stddev = [8, 8, 0.4, 0.4, 0.4, 0.4]  # one value per control period T
    # harmonic: amplitude, omega [rad/s], phase [rad] (6 each; phase default 0)
    # table: times = [...], values = [[6 numbers], ...] (one row per time)
    [sensors]                     # SensorConfig fields, or preset = "industrial" and changes
    [estimator]                   # EstimatorConfig fields (its model is [nominal])
    [actuator]                    # ActuatorConfig fields, or preset = "..." (sized for the crane)
    [gains.asmc_tde]              # SlidingModeConfig fields but T and nominal
    Lambda = [1.5, 2.5]
    [gains.asmc_tde.limit]        # its ActuatorLimit ...
    max_force = [800, 800]
    [gains.asmc_tde.faults]       # ... and FaultPolicy, nested as in C++ (any family)
    max_hold_samples = 3
    [gains.smc_sac]               # SlidingModeConfig fields
    [gains.tde_lqr]               # TdeLqrConfig fields
    [gains.shaped_pd]             # ShapedPdConfig fields (the PID of zv_pd, zvd_pd, ei_pd, pd)
"""

from __future__ import annotations

import os
import re
from typing import Any, Dict, Mapping, Optional, Tuple, Union

from antisway._core import ConfigError, CraneParams, Disturbance, State
from antisway._sensing_tables import _SPECS as _SENSING_PRESETS
from antisway._sensing_tables import _crane_preset
from antisway._scenario_tables import RETIRED, FILE_TABLES, ScenarioFileError, reason_of
from antisway.design import designed_noise
from antisway.io import PathLike, TOMLDecodeError, parse_toml
from antisway.presets import CRANE_PRESETS, PRESETS, crane_scenario, crane_scenario_fields, table1_move
from antisway.scenario import MAX_FILE_BYTES, MAX_NAME_LENGTH, TABLE1_INITIAL_Q, TABLE1_START, Scenario, _tname, merged

__all__ = ["FILE_TABLES", "ScenarioFileError", "apply_gains_file", "get_scenario", "load_scenario",
           "scenario_from_toml"]


def _default_scenario() -> Scenario:
    """The scenario of a file without ``base``: Table 1's crane, start, move and initial swing, no
    disturbance, seed 0."""
    return Scenario(name="scenario", plant=CraneParams(), nominal=CraneParams(), initial=State(q=TABLE1_INITIAL_Q),
                    reference_start=TABLE1_START, moves=[table1_move()], disturbance=Disturbance.none())


def _choice(source: str, v: Any, key: str, choices: Tuple[str, ...]) -> str:
    """A file's named preset: a string among ``choices``."""
    if not isinstance(v, str):
        raise ScenarioFileError(source, key, f"must be a string, got {_tname(v)}")
    if v not in choices:
        raise ScenarioFileError(source, key, f"must be one of {', '.join(repr(c) for c in choices)} (got {v!r})")
    return v


def _refuse_retired(doc: Mapping[str, Any], source: str) -> None:
    """A key that was renamed or retired, refused with what replaced it."""
    for key, reason in RETIRED.items():
        table, _, name = key.rpartition(".")
        node = doc.get(table) if table else doc
        if isinstance(node, Mapping) and name in node:
            raise ScenarioFileError(source, key, reason)


def _base(doc: Mapping[str, Any], source: str) -> Tuple[Scenario, Optional[str]]:
    """The scenario the file changes (``base``, then the crane of ``[plant] preset``) and that crane."""
    base = PRESETS[_choice(source, doc["base"], "base", tuple(PRESETS))]() if "base" in doc else _default_scenario()
    plant = doc.get("plant")
    if not isinstance(plant, Mapping) or "preset" not in plant:
        return base, None
    preset = _choice(source, plant["preset"], "plant.preset", CRANE_PRESETS)
    return base.replace(**crane_scenario_fields(preset)), preset


def _sensing_presets(data: Dict[str, Any], crane: Any, source: str) -> None:
    """``[sensors]`` and ``[actuator]`` ``preset = "..."``: the preset's fields, then the keys beside
    it (a drive preset and the sensors' applied-force report sized for the crane, the lab's as is)."""
    for table in ("sensors", "actuator"):
        t = data.get(table)
        if not isinstance(t, Mapping) or "preset" not in t:
            continue
        name = _choice(source, t["preset"], f"{table}.preset", _SENSING_PRESETS[table][2])
        cfg = _crane_preset(table, name, crane)
        own = {k: v for k, v in cfg.to_dict(deep=True).items() if k != "seed"}
        data[table] = {**own, **{k: v for k, v in t.items() if k != "preset"}}


def resolved(doc: Mapping[str, Any], source: str = "<string>") -> Dict[str, Any]:
    """A file's document as the plain data :meth:`Scenario.from_dict` reads: the base scenario's
    :meth:`~Scenario.to_dict` (its designed gains left out, so they are designed again for the
    file's nominal crane) with the file's keys merged in, the named presets replaced by their fields
    and, with an ``[estimator]`` table or a crane preset, the estimator's noise densities the file
    does not give designed for the nominal crane.

    Parameters
    ----------
    doc : mapping
        The parsed file.
    source : str, optional
        The file (its stem names a scenario without ``name`` and ``base``).

    Returns
    -------
    dict
        The keys of :meth:`Scenario.to_dict`.
    """
    _refuse_retired(doc, source)
    base, preset = _base(doc, source)
    data = {**base.to_dict(), "gains": base.given_gains}
    if "name" not in doc and "base" not in doc and source != "<string>":
        stem = re.sub(r"[^A-Za-z0-9_.-]", "_", os.path.splitext(os.path.basename(source))[0]).lstrip("._-")
        data["name"] = stem[:MAX_NAME_LENGTH] or "scenario"
    file = {k: v for k, v in doc.items() if k != "base"}
    plant = file.get("plant")
    if isinstance(plant, Mapping):
        file["plant"] = {k: v for k, v in plant.items() if k != "preset"}
    if preset is not None:  # the nominal defaults to the plant, the file's [plant] keys included
        file["nominal"] = merged(merged(data["plant"], file.get("plant", {})), file.get("nominal", {}))
    dist = file.get("disturbance")
    if isinstance(dist, Mapping) and dist.get("kind", data["disturbance"]["kind"]) != data["disturbance"]["kind"]:
        data["disturbance"] = {}  # another kind: none of the base's keys
    try:
        crane = CraneParams.from_dict(merged(data["plant"], file.get("plant", {})))
    except (ConfigError, TypeError, AttributeError):
        crane = base.plant  # the plant's own error is reported when the scenario is read
    _sensing_presets(file, crane, source)
    out = merged(data, file)
    if "estimator" in doc or preset is not None:
        _design_noise(out, doc.get("estimator"), base.nominal)
    return out


def _design_noise(data: Dict[str, Any], given: Any, fallback: CraneParams) -> None:
    """The estimator's noise densities the file does not give, designed for its nominal crane."""
    est = data.get("estimator")
    if not isinstance(est, Mapping):
        return  # refused when the scenario is read
    try:
        nominal = CraneParams.from_dict(data["nominal"]) if isinstance(data.get("nominal"), Mapping) else fallback
    except ConfigError:
        return  # the nominal's own error is reported when the scenario is read
    given = given if isinstance(given, Mapping) else {}
    data["estimator"] = {**est, **{k: v for k, v in designed_noise(nominal).items() if k not in given}}


def scenario_from_doc(doc: Mapping[str, Any], source: str = "<string>") -> Scenario:
    """A scenario from a parsed file (:func:`resolved`, then :meth:`Scenario.from_dict`).

    Parameters
    ----------
    doc : mapping
        The parsed file.
    source : str, optional
        Name used in error messages (the file path).

    Returns
    -------
    Scenario

    Raises
    ------
    ScenarioFileError
        Naming the file, the key and the reason.
    """
    try:
        return Scenario.from_dict(resolved(doc, source))
    except ScenarioFileError:
        raise
    except ConfigError as exc:
        raise ScenarioFileError(source, exc.field or "-", reason_of(exc)) from None
    except ValueError as exc:  # a combination of keys (a fault bound below a goal): the message names both
        raise ScenarioFileError(source, "-", str(exc)) from None


def scenario_from_toml(text: str, source: str = "<string>") -> Scenario:
    """Build a scenario from TOML text.

    Parameters
    ----------
    text : str
        The document (keys as in :func:`load_scenario`).
    source : str, optional
        Name used in error messages (the file path).

    Returns
    -------
    Scenario
        The scenario.

    Raises
    ------
    ScenarioFileError
        Invalid TOML, an unknown key, a wrong type or an out-of-range value.
    """
    if len(text) > MAX_FILE_BYTES:
        raise ScenarioFileError(source, "-", f"too large: at most {MAX_FILE_BYTES} characters, got {len(text)}")
    try:
        doc = parse_toml(text)
    except TOMLDecodeError as exc:
        raise ScenarioFileError(source, "-", f"not valid TOML: {exc}") from None
    except RecursionError:
        raise ScenarioFileError(source, "-", "not usable TOML: nested too deeply") from None
    return scenario_from_doc(doc, source)


def load_scenario(path: PathLike) -> Scenario:
    """Read a scenario file (TOML).

    The keys are those of :meth:`Scenario.to_dict`, the names of the C++ members (the module
    docstring shows a file with each; every field's range in docs/configuration.md).

    With ``base``, every key given replaces the base's value; a table merges into the base's
    (``[disturbance]`` only when its kind is unchanged or omitted), an array (``[[moves]]``)
    replaces it.

    Parameters
    ----------
    path : str or os.PathLike
        The file.

    Returns
    -------
    Scenario
        The scenario.

    Raises
    ------
    ScenarioFileError
        The file cannot be read or parsed, or holds an unknown key, a wrong type or an
        out-of-range value; the message names the file, the key and the reason.
    """
    p = os.fspath(path)
    try:
        with open(p, "rb") as fh:
            raw = fh.read(MAX_FILE_BYTES + 1)  # never more: the size is checked before parsing
    except OSError as exc:
        raise ScenarioFileError(p, "-", f"cannot be read: {exc.strerror or exc}") from None
    if len(raw) > MAX_FILE_BYTES:
        raise ScenarioFileError(p, "-", f"too large: at most {MAX_FILE_BYTES} bytes")
    try:
        text = raw.decode("utf-8")
    except UnicodeDecodeError as exc:
        raise ScenarioFileError(p, "-", f"not UTF-8: {exc}") from None
    return scenario_from_toml(text, source=p)


def get_scenario(spec: Union[PathLike, Scenario]) -> Scenario:
    """A scenario from a preset name, a TOML file path or a :class:`Scenario`.

    Parameters
    ----------
    spec : str, path or Scenario
        ``"scenario1"``, ``"scenario2"``, a crane preset (``"lab"``, ``"overhead_10t"``,
        ``"gantry_40t"``: :func:`antisway.presets.crane_scenario`), a path to a ``.toml`` file,
        or a scenario (returned as is).

    Returns
    -------
    Scenario
        The scenario.

    Raises
    ------
    ScenarioFileError
        The file is invalid.
    ValueError
        Neither a preset nor an existing file.
    """
    if isinstance(spec, Scenario):
        return spec
    s = os.fspath(spec)
    if s in PRESETS:
        return PRESETS[s]()
    if s in CRANE_PRESETS:
        return crane_scenario(s)
    if os.path.isfile(s):
        return load_scenario(s)
    raise ValueError(f"unknown scenario {s!r}: not a preset ({', '.join(PRESETS)}) and not a file")


def apply_gains_file(scenario: Scenario, path: PathLike) -> Scenario:
    """A scenario with the ``[gains.FAMILY]`` tables that a scenario file sets.

    The families the file does not name keep the scenario's gains; everything else in the file
    (its plant, disturbance, ...) is ignored. This is how the file ``antisway tune`` writes
    reaches another scenario (``antisway run scenario2 --gains FILE``, ``gains = FILE`` in a
    campaign).

    Parameters
    ----------
    scenario : Scenario
        The scenario to change.
    path : str or os.PathLike
        A scenario file (TOML).

    Returns
    -------
    Scenario
        The scenario with those gains.

    Raises
    ------
    ScenarioFileError
        The file is invalid (the message names the file and the key).
    """
    source = load_scenario(path)  # validates the whole file
    with open(path, "rb") as fh:
        named = list(parse_toml(fh.read().decode("utf-8")).get("gains", {}))
    return scenario.replace(gains={**scenario.gains, **{fam: source.gains[fam] for fam in named}})
