"""``antisway design``: what its ``--out`` may be (the gains file is written only where it
replaces none of the command's inputs) and a header that stays a comment whatever the name."""

from __future__ import annotations

import os
from pathlib import Path

import pytest

from antisway.cli import main as cli_main
from antisway.io import parse_toml



def _scenario_file(folder: Path, name: str = "mine.toml") -> Path:
    path = folder / name
    path.write_text('name = "mine"\nbase = "scenario1"\nduration = 5.0\n')
    return path


@pytest.mark.parametrize("how", ["same", "dotted", "hard_link"])
def test_an_out_that_is_the_scenario_file_itself_is_refused_and_the_file_kept(tmp_path, monkeypatch, capsys, how):
    monkeypatch.chdir(tmp_path)
    scenario = _scenario_file(tmp_path)
    before = scenario.read_bytes()
    out = {"same": "mine.toml", "dotted": "./mine.toml", "hard_link": "other.toml"}[how]
    if how == "hard_link":
        os.link(scenario, tmp_path / "other.toml")
    assert cli_main(["design", "mine.toml", "--out", out]) == 2
    err = capsys.readouterr().err
    assert err.startswith(f"antisway design: --out {out}: is the input mine.toml") and err.count("\n") == 1
    assert scenario.read_bytes() == before


def test_a_scenario_name_with_line_breaks_stays_in_the_header_comment(tmp_path, capsys):
    folder = tmp_path / "a\n[plant]\nm1 = 1"
    folder.mkdir()
    scenario = _scenario_file(folder)
    out = tmp_path / "gains.toml"
    assert cli_main(["design", str(scenario), "--out", str(out)]) == 0
    doc = parse_toml(out.read_text())
    assert doc["plant"]["m1"] != 1 and set(doc) == {"T", "plant", "nominal", "gains"}
