"""``antisway analyze``: an --out that cannot be written fails before the sweep, in one line."""

from __future__ import annotations

import pytest

from antisway.cli import main


@pytest.mark.parametrize("verb, module, sweep, name", [
    (["analyze", "cycle-time", "--periods", "2"], "antisway.cli.analyze", "cycle_time_sweep", "cycle_time.json"),
    (["analyze", "sensing"], "antisway.cli.analyze_sensing", "sensing_sweep", "sensing.json"),
])
def test_an_unusable_out_fails_before_the_sweep(tmp_path, monkeypatch, capsys, verb, module, sweep, name):
    import importlib

    monkeypatch.setattr(importlib.import_module(module), sweep, lambda *a, **k: pytest.fail("swept before the check"))
    (tmp_path / "blocker").write_text("a file")
    assert main([*verb, "--out", str(tmp_path / "blocker")]) == 2
    assert len(capsys.readouterr().err.strip().splitlines()) == 1
    (tmp_path / "d").mkdir()
    (tmp_path / "d" / name).mkdir()  # a folder where a file goes
    assert main([*verb, "--out", str(tmp_path / "d")]) == 2
    err = capsys.readouterr().err
    assert len(err.strip().splitlines()) == 1 and name in err and "is a folder" in err


def test_analyze_alias_prints_both_readings_per_scenario_and_their_mean(monkeypatch, capsys):
    # Made-up distances (nothing is simulated): the table the user reads, and the closest reading.
    from antisway.cli import analyze

    d = {"scenario1": {"smc_sac_model": 0.125, "smc_sac_plain": 0.5},
         "scenario2": {"smc_sac_model": 0.375, "smc_sac_plain": 0.25}}
    monkeypatch.setattr(analyze, "alias_distances", lambda: d)
    assert main(["analyze", "alias"]) == 0
    out = capsys.readouterr().out.splitlines()
    assert out[1].split() == ["scenario", "smc_sac_model", "smc_sac_plain"]
    assert out[2].split() == ["scenario1", "0.125", "0.500"] and out[3].split() == ["scenario2", "0.375", "0.250"]
    assert out[4].split() == ["mean", "0.250", "0.375"]
    assert out[5].startswith("closest reading: smc_sac_model; SMC_SAC_ALIAS = ")
