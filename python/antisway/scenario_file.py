"""Scenario files (TOML): reading them, resolving a scenario by name or path, gains from a file.

A TOML file describes any scenario; see :func:`load_scenario` for the keys. Unknown keys,
wrong types and out-of-range values raise :class:`ScenarioFileError` naming the file, the key
and the reason. :func:`get_scenario` turns a preset name, a file path or a :class:`Scenario`
into a scenario; :func:`apply_gains_file` takes only the ``[gains.FAMILY]`` tables of a file.
"""

from __future__ import annotations

import os
import re
from typing import Any, Dict, Optional, Union

import numpy as np

from antisway._core import ConfigError, CraneParams, Disturbance, State
from antisway.io import PathLike, TOMLDecodeError, parse_toml
from antisway.design import designed_noise
from antisway.presets import CRANE_PRESETS, PRESETS, crane_scenario_fields, table1_move
from antisway.scenario import (
    CONFIG_FACTORIES,
    merged,
    moved_gain_key,
    GAIN_SETS,
    HALF_PI,
    MAX_DESCRIPTION_LENGTH,
    MAX_FILE_BYTES,
    MAX_NAME_LENGTH,
    MAX_SAMPLES,
    MAX_SUBSTEPS,
    NAME_RE,
    TABLE1_INITIAL_Q,
    TABLE1_START,
    UINT64_MAX,
    Scenario,
)
from antisway._sensing_tables import read_sensing
from antisway._scenario_tables import (
    _RETIRED,
    _TABLES,
    _TOP_KEYS,
    FILE_TABLES,
    ScenarioFileError,
    _core_reason,
    _field_value,
    _file_key,
    _gain_children,
    _read_disturbance,
    _read_reference,
    _Reader,
    _tname,
)

__all__ = ["ScenarioFileError", "apply_gains_file", "get_scenario", "load_scenario", "scenario_from_toml"]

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
    r = _Reader(source)
    if len(text) > MAX_FILE_BYTES:
        raise r.fail("-", f"too large: at most {MAX_FILE_BYTES} characters, got {len(text)}")
    try:
        doc = parse_toml(text)
    except TOMLDecodeError as exc:
        raise r.fail("-", f"not valid TOML: {exc}") from None
    except RecursionError:
        raise r.fail("-", "not usable TOML: nested too deeply") from None
    for k in doc:
        if k in _RETIRED:
            raise r.fail(k, _RETIRED[k])
        if k not in FILE_TABLES[""]:
            raise r.fail(k, f"unknown key (known: {', '.join(FILE_TABLES[''])})")
        if k in _TABLES and not isinstance(doc[k], dict):
            raise r.fail(k, f"must be a table, got {_tname(doc[k])}")
        if k in _TOP_KEYS and isinstance(doc[k], dict):
            raise r.fail(k, "must be a value, not a table")

    if "base" in doc:
        name = r.string(doc["base"], "base", tuple(PRESETS))
        base = PRESETS[name]()
    else:
        base = Scenario(
            name="scenario", plant=CraneParams(), nominal=CraneParams(), initial=State(q=TABLE1_INITIAL_Q),
            reference_start=TABLE1_START, moves=(table1_move(),), disturbance=Disturbance.none())
    preset = _plant_preset(r, doc)
    if preset is not None:  # the crane, its standard move and limits: the base the file's keys change
        base = base.replace(**crane_scenario_fields(preset))
    kw: Dict[str, Any] = {}
    if "name" in doc:
        kw["name"] = r.string(doc["name"], "name")
        if not NAME_RE.match(kw["name"]) or len(kw["name"]) > MAX_NAME_LENGTH:
            raise r.fail("name", f"must be 1-{MAX_NAME_LENGTH} characters of letters, digits, '_', '.', '-' starting "
                                 f"with a letter or digit (it names output files), got {kw['name']!r}")
    elif "base" not in doc and source != "<string>":
        stem = re.sub(r"[^A-Za-z0-9_.-]", "_", os.path.splitext(os.path.basename(source))[0]).lstrip("._-")
        kw["name"] = stem[:MAX_NAME_LENGTH] or "scenario"
    if "description" in doc:
        kw["description"] = r.string(doc["description"], "description")
        if len(kw["description"]) > MAX_DESCRIPTION_LENGTH:
            raise r.fail("description", f"must be at most {MAX_DESCRIPTION_LENGTH} characters, "
                                        f"got {len(kw['description'])}")
    for k in ("duration", "T"):
        if k in doc:
            kw[k] = r.real(doc[k], k, "positive")
    if "substeps" in doc:
        kw["substeps"] = r.integer(doc["substeps"], "substeps", 1, MAX_SUBSTEPS)
    T = kw.get("T", base.T)
    if kw.get("duration", base.duration) < T:
        raise r.fail("duration", f"must be >= T = {T!r}")
    if kw.get("duration", base.duration) / T > MAX_SAMPLES - 1:
        raise r.fail("duration", f"duration / T must be <= {MAX_SAMPLES - 1} control periods")
    if "seed" in doc:
        kw["seed"] = r.integer(doc["seed"], "seed", 0, UINT64_MAX)
    if "divergence_angle" in doc:
        a = r.real(doc["divergence_angle"], "divergence_angle", "positive")
        if a > HALF_PI:
            raise r.fail("divergence_angle", f"must be <= pi/2 (got {a!r})")
        kw["divergence_angle"] = a

    for table in ("plant", "nominal"):
        t = r.table(doc, table, FILE_TABLES[table])
        # with a crane preset the nominal defaults to the plant, [plant] keys included
        p = kw["plant"] if preset is not None and table == "nominal" else getattr(base, table)
        for k, v in t.items():
            if table == "plant" and k == "preset":
                continue
            x = r.real(v, f"{table}.{k}")
            try:
                p = p.replace(**{k: x})
            except ConfigError as exc:
                raise r.fail(f"{table}.{k}", _core_reason(exc)) from None
        kw[table] = p

    t = r.table(doc, "initial", FILE_TABLES["initial"])
    divergence = kw.get("divergence_angle", base.divergence_angle)
    if "q" in t:
        q = r.vector(t["q"], "initial.q", 6)
        for i in range(2, 6):
            if not abs(q[i]) < divergence:
                raise r.fail(f"initial.q[{i}]", f"angle must be smaller in magnitude than divergence_angle = "
                                               f"{divergence!r} (got {q[i]!r})")
        kw["initial"] = State(q=q, qd=base.initial.qd)
    if "qd" in t:
        kw["initial"] = State(q=kw.get("initial", base.initial).q, qd=r.vector(t["qd"], "initial.qd", 6))

    kw.update(_read_reference(r, doc, base))

    # no handler: the reader refuses every value Disturbance's C++ checks would (docs/mutation.md)
    kw["disturbance"] = _read_disturbance(r, doc, base, kw.get("seed", base.seed))

    g = r.table(doc, "gains", FILE_TABLES["gains"])
    gains = base.given_gains  # the rest are designed for the file's nominal crane
    for fam in GAIN_SETS:
        if fam in g:
            gains[fam] = merged(gains.get(fam, {}), _read_gains(r, g, fam))
    kw["gains"] = gains
    kw.update(read_sensing(r, doc, base, _field_value, _core_reason, crane=kw.get("plant", base.plant)))
    if "estimator" in kw or preset is not None:  # the noise densities not given: designed for the nominal
        given = doc.get("estimator", {})
        noise = {k: v for k, v in designed_noise(kw.get("nominal", base.nominal)).items() if k not in given}
        kw["estimator"] = kw.get("estimator", base.estimator).replace(**noise)
    try:  # Scenario's own Python checks repeat the reader's; only the C++ ones and the cross-field ones can refuse here
        return base.replace(**kw)
    except ConfigError as exc:  # a combination of keys the C++ checks refused: name the file's key
        raise r.fail(_file_key(exc), str(exc).removeprefix(f"{exc.field}: ")) from None
    except ValueError as exc:  # a combination of keys (a fault bound below a goal): the message names both
        raise r.fail("-", str(exc)) from None


def _read_gains(r: _Reader, g: Dict[str, Any], fam: str) -> Dict[str, Any]:
    """The ``[gains.FAMILY]`` table and its nested ``limit`` and ``faults`` tables: each key a field
    of the family's configuration (or of the nested one), checked by its C++ range; a key of a
    nested configuration written flat is refused with the key it moved to."""
    for k in g[fam] if isinstance(g[fam], dict) else ():
        moved = moved_gain_key(fam, k)
        if moved:
            raise r.fail(f"gains.{fam}.{k}", f"moved to gains.{fam}.{moved} (its own table [gains.{fam}."
                                             f"{moved.split('.')[0]}]; antisway migrate rewrites the file)")
    t = r.table(g, f"gains.{fam}", FILE_TABLES[f"gains.{fam}"])
    out: Dict[str, Any] = {}
    for k, v in t.items():
        key = f"gains.{fam}.{k}"
        child = _gain_children(fam).get(k)
        if child is None:
            out[k] = _checked_value(r, v, key, CONFIG_FACTORIES[fam](), k)
            continue
        nested = r.table(t, key, FILE_TABLES[key])
        out[k] = {n: _checked_value(r, x, f"{key}.{n}", child(), n) for n, x in nested.items()}
    return out


def _checked_value(r: _Reader, v: Any, key: str, cfg: Any, field: str) -> Any:
    """A TOML value of one field of cfg's table, of the field's kind and within its C++ range."""
    val = _field_value(r, v, key, next(f for f in type(cfg).fields() if f["name"] == field))
    try:
        cfg.replace(**{field: val})
    except ConfigError as exc:
        raise r.fail(key, _core_reason(exc)) from None
    return val


def _plant_preset(r: _Reader, doc: Dict[str, Any]) -> Optional[str]:
    """The crane preset of ``[plant] preset``, or None."""
    t = r.table(doc, "plant", FILE_TABLES["plant"])
    if "preset" not in t:
        return None
    return r.string(t["preset"], "plant.preset", CRANE_PRESETS)


def load_scenario(path: PathLike) -> Scenario:
    """Read a scenario file (TOML).

    Keys (all optional; without ``base`` the defaults are the Table 1 conditions with no
    disturbance and seed 0)::

        base = "scenario2"            # start from a preset, then override
        name = "my_run"               # default: the base's name, else the file name
        description = "..."
        duration = 50.0               # [s], > 0
        T = 0.002                     # control period [s], > 0: the one time base
        substeps = 4                  # RK4 steps of the plant per control period
        seed = 2026                   # 0 <= seed < 2**64, drives the white noise
        divergence_angle = 1.5707963  # (0, pi/2]

        [plant]                       # true plant: any CraneParams field
        preset = "overhead_10t"       # optional, a crane (docs/cranes.md): lab | overhead_10t | gantry_40t;
        m2 = 6.0                      #   it brings its standard move, limits and duration, and the
                                      #   nominal defaults to the plant; the keys given change them
        [nominal]                     # the controllers' parameters
        l1 = 1.0
        [initial]
        q = [0, 0, 0.052, 0.052, 0.052, 0.052]
        qd = [0, 0, 0, 0, 0, 0]
        [reference]                   # one move at t = 0 (shorthand) ...
        start = [0, 0]
        goal = [3, 3]
        duration = [30, 20]           # T_x, T_y [s]
        # ... or a list of moves, each from the reference's state at its time:
        # [[reference.moves]]
        # at = 12.0                   # [s], in order
        # goal = [1.0, 4.0]           # [m]
        # duration = [60.0, 60.0]     # [s]; leave out to derive it from [reference.limits]
        # [reference.limits]          # max_velocity, max_acceleration, max_jerk (2 numbers each)
        [disturbance]
        kind = "white_noise"          # none | paper_harmonic | harmonic | white_noise | table
        stddev = [8, 8, 0.4, 0.4, 0.4, 0.4]  # one value per control period T
        # harmonic: amplitude, omega [rad/s], phase [rad] (6 each; phase default 0)
        # table: times = [...], values = [[6 numbers], ...] (one row per time)
        [gains.asmc_tde]              # SlidingModeConfig fields (docs/configuration.md) but T
        Lambda = [1.5, 2.5]
        [gains.asmc_tde.limit]        # its ActuatorLimit ...
        max_force = [800, 800]
        [gains.asmc_tde.faults]       # ... and FaultPolicy, nested as in C++ (any family)
        max_hold_samples = 3
        [gains.smc_sac]
        Lambda = [10, 13]
        [gains.tde_lqr]               # TdeLqrConfig fields but T
        Q = [400, 40, 200, 200, 20, 20]
        [gains.shaped_pd]             # ShapedPdConfig fields but T (the PID of zv_pd, zvd_pd, ei_pd, pd)
        Kp = [625, 1125]

    With ``base``, every key given replaces the base's value; inside ``[disturbance]`` keys
    merge with the base's when the kind is unchanged (or omitted).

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
        if len(raw) > MAX_FILE_BYTES:
            raise ScenarioFileError(p, "-", f"too large: at most {MAX_FILE_BYTES} bytes")
    except OSError as exc:
        raise ScenarioFileError(p, "-", f"cannot be read: {exc.strerror or exc}") from None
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
        ``"scenario1"``, ``"scenario2"``, a path to a ``.toml`` file, or a scenario (returned
        as is).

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
