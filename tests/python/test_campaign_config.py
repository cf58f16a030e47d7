"""antisway.experiments.campaign_config: a campaign file's defaults, its TOML round trip, and every
bad key, type or value refused with the file, the key and the reason (the distributions' ranges:
test_campaign_distributions.py)."""

from __future__ import annotations

import pytest

from antisway.experiments.campaign import draw_scenarios
from antisway.experiments.campaign_config import (DEFAULT_DISTRIBUTIONS, CampaignConfigError, campaign_config_from_toml,
                                                  load_campaign_config)

SMALL = """
n = 6
seed = 11
controllers = ["asmc_tde", "tde_lqr"]
base = "scenario2"
duration = 2.0
"""


@pytest.fixture(scope="module")
def small():
    return campaign_config_from_toml(SMALL, "small.toml")


def test_defaults_and_round_trip(small, tmp_path):
    assert small.n == 6 and small.controllers == ("asmc_tde", "tde_lqr") and small.nominal == "base"
    assert small.distributions == DEFAULT_DISTRIBUTIONS
    assert small.base.duration == 2.0 and small.base.disturbance.kind == "white_noise"
    # white noise on the payload: only the transport error is a failure target by default
    assert small.targets["settled_swing_rad"] is None and small.targets["final_error_m"] is None
    assert small.targets["transport_error_m"] == 0.04
    p = tmp_path / "again.toml"
    p.write_text(small.to_toml(), encoding="utf-8")
    again = load_campaign_config(p)
    assert again.to_toml() == small.to_toml().replace('name = "small"', 'name = "small"')
    assert [s for _, s in draw_scenarios(again)] == [s for _, s in draw_scenarios(small)]
    s1 = campaign_config_from_toml('base = "scenario1"\n')
    assert s1.targets["settled_swing_rad"] == 0.005 and s1.targets["final_error_m"] == 0.005


@pytest.mark.parametrize("text, key, reason", [
    ("bogus = 1\n", "bogus", "unknown key"),
    ("n = 0\n", "n", "must be an integer"),
    ("controllers = ['pid']\n", "controllers[0]", "unknown controller"),
    ("[distributions]\nmass = {uniform = [1, 2]}\n", "distributions.mass", "unknown parameter"),
    ("[distributions]\nm2 = {uniform = [3, 2]}\n", "distributions.m2.uniform", "a < b"),
    ("[distributions]\nm2 = {gauss = [3, 2]}\n", "distributions.m2.gauss", "unknown distribution"),
    ("[distributions]\nl1 = {loguniform = [0, 2]}\n", "distributions.l1.loguniform", "0 < a"),
    ("[distributions]\nd_1 = 0.1\n", "distributions.d_1", "conflicts with distributions.damping"),
    ("[distributions]\nm2 = 'big'\n", "distributions.m2", "must be \"base\""),
    ("[targets]\nfinal = 1\n", "targets.final", "unknown key"),
    ("base = 'nosuch'\n", "base", "unknown scenario"),
])
def test_bad_configs_name_file_key_and_reason(text, key, reason):
    with pytest.raises(CampaignConfigError) as e:
        campaign_config_from_toml(text, "bad.toml")
    assert e.value.path == "bad.toml" and e.value.key == key and reason in e.value.reason


def test_a_configuration_saved_as_toml_loads_back_equal_with_its_targets(tmp_path):
    head = 'n = 3\nseed = 2\ncontrollers = ["tde_lqr"]\nbase = "scenario1"\nduration = 1.0\n[distributions]\n'
    cfg = campaign_config_from_toml(head + "m2 = {uniform = [4, 6]}\n[targets]\nsettled_swing_rad = 0.01\n"
                                    "transport_error_m = false\n")
    assert cfg.targets["settled_swing_rad"] == 0.01 and cfg.targets["transport_error_m"] is None
    path = tmp_path / "c.toml"
    path.write_text(cfg.to_toml(), encoding="utf-8")
    back = load_campaign_config(path)
    assert back.targets == cfg.targets and back.distributions == cfg.distributions
    assert (back.n, back.seed, back.controllers, back.base.duration) == (cfg.n, cfg.seed, cfg.controllers, 1.0)


def test_a_campaign_without_a_name_is_named_after_its_file(tmp_path):
    assert campaign_config_from_toml(SMALL, "night_shift.toml").name == "night_shift"
    assert campaign_config_from_toml(SMALL, "/some/folder/night_shift.toml").name == "night_shift"
    assert campaign_config_from_toml(SMALL).name == "campaign"  # a text with no file
    path = tmp_path / "weekend.toml"
    path.write_text(SMALL, encoding="utf-8")
    assert load_campaign_config(path).name == "weekend"
    assert campaign_config_from_toml('name = "given"\n' + SMALL, "night_shift.toml").name == "given"
