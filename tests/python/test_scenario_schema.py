"""Every table of the scenario-file schema refuses an unknown key, with the cases derived from the
schema itself (``FILE_TABLES``), so a new table gets its case without anyone writing it; and
every key that accepts a table is itself a table of the schema (so it cannot be read with a
plain ``get`` that lets unknown keys through unseen)."""

from __future__ import annotations

from pathlib import Path

import pytest

from antisway._core import disturbance_keys
from antisway._scenario_tables import FILE_TABLES
from antisway.io import parse_toml
from antisway.scenario_file import ScenarioFileError, scenario_from_toml

import tomli_w

ROOT = Path(__file__).resolve().parents[2]
UNKNOWN = "no_such_key"


def _doc_with(path: str, table: dict) -> dict:
    """A document whose table at ``path`` is ``table`` (``a.b[]`` is an array holding it)."""
    doc: dict = table
    for part in reversed(path.split(".") if path else []):
        doc = {part[:-2]: [doc]} if part.endswith("[]") else {part: doc}
    return doc


def _load(doc: dict):
    return scenario_from_toml(tomli_w.dumps(doc), source="schema.toml")


def _error_key(path: str, key: str) -> str:
    return ".".join(p for p in (path.replace("[]", "[0]"), key) if p)


def test_the_schema_lists_every_table():
    assert set(FILE_TABLES) >= {"", "plant", "nominal", "initial", "reference", "reference.limits", "reference.moves[]",
                                "disturbance", "gains", "gains.asmc_tde", "gains.smc_sac", "gains.tde_lqr"}
    for path in FILE_TABLES:  # every table hangs off a key of its parent
        if path:
            parent, _, name = path.rpartition(".")
            assert name.removesuffix("[]") in FILE_TABLES[parent], path


@pytest.mark.parametrize("path", sorted(FILE_TABLES))
def test_every_table_refuses_an_unknown_key(path):
    with pytest.raises(ScenarioFileError) as info:
        _load(_doc_with(path, {UNKNOWN: 1}))
    assert info.value.key == _error_key(path, UNKNOWN), str(info.value)
    assert "unknown key" in info.value.reason


@pytest.mark.parametrize("kind", sorted(disturbance_keys()))
def test_disturbance_refuses_a_key_of_another_kind_or_none(kind):
    keys = {k: v[0] for k, v in disturbance_keys().items()}
    for key in [UNKNOWN] + sorted({k for ks in keys.values() for k in ks} - set(keys[kind])):
        with pytest.raises(ScenarioFileError) as info:
            _load({"disturbance": {"kind": kind, key: 1}})
        assert info.value.key == f"disturbance.{key}" and "unknown key" in info.value.reason, str(info.value)


@pytest.mark.parametrize("path", sorted(FILE_TABLES))
def test_a_key_that_takes_a_table_is_a_table_of_the_schema(path):
    extra = {"kind": "none"} if path == "disturbance" else {}
    for key in FILE_TABLES[path]:
        try:
            _load(_doc_with(path, {**extra, key: {}}))
        except ScenarioFileError:
            continue  # a value, not a table
        child = _error_key(path, key)
        assert child in FILE_TABLES, f"{child} accepts a table but is not in FILE_TABLES"


def _tables_in(doc: dict, path: str = ""):
    yield path
    for k, v in doc.items():
        sub = f"{path}.{k}" if path else k
        if isinstance(v, dict):
            yield from _tables_in(v, sub)
        elif isinstance(v, list) and v and all(isinstance(x, dict) for x in v):
            for x in v:
                yield from _tables_in(x, sub + "[]")


def test_the_shipped_scenario_files_use_only_tables_of_the_schema():
    # every TOML file under docs/ is a scenario file but the campaigns and the list of equivalent mutants
    files = [f for f in sorted((ROOT / "docs").rglob("*.toml"))
             if f.parent.name != "campaigns" and f.name != "mutation_equivalent.toml"]
    seen = set()
    for f in files:
        _load(parse_toml(f.read_text()))  # a scenario file indeed
        seen |= set(_tables_in(parse_toml(f.read_text())))
    assert seen, "no scenario files found"
    assert seen <= set(FILE_TABLES), seen - set(FILE_TABLES)


def test_the_schema_of_a_gains_table_lists_only_keys_the_loader_takes_there():
    # FILE_TABLES is what a user (and antisway migrate) reads as the keys a table takes: a gains
    # table never takes the scenario's own T and nominal, and takes every key it lists.
    for fam in FILE_TABLES["gains"]:
        keys = FILE_TABLES[f"gains.{fam}"]
        assert "T" not in keys and "nominal" not in keys, fam
        for key in keys:
            try:
                _load({"gains": {fam: {key: 1}}})
            except ScenarioFileError as e:  # a value of the wrong kind is fine; a refused key is not
                assert "unknown key" not in e.reason and "may not be set here" not in e.reason, (fam, key, str(e))
