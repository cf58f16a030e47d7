"""antisway.experiments.campaign_distributions, through campaign files: every value a distribution
can draw is in its parameter's range, checked when the file is read (before any work), naming the
key and the range."""

from __future__ import annotations

import math
import random

import pytest

from antisway.experiments.campaign import draw_scenarios
from antisway.experiments.campaign_config import CampaignConfigError, campaign_config_from_toml

HEAD = 'n = 3\nseed = 2\ncontrollers = ["tde_lqr"]\nbase = "scenario1"\nduration = 1.0\n[distributions]\n'


@pytest.mark.parametrize("entry, key, why", [
    ("m2 = -3", "distributions.m2", "outside the range of m2 (0, 1e+06]"),
    ("m2 = 0", "distributions.m2", "outside the range of m2"),
    ("m2 = {uniform = [-5, -1]}", "distributions.m2", "outside the range of m2"),
    ("m2 = {uniform = [1, 2e6]}", "distributions.m2", "outside the range of m2"),
    ("m2 = {uniform = [-1.7e308, 1.7e308]}", "distributions.m2", "outside the range of m2"),
    ("m2 = {normal = [1, 3]}", "distributions.m2", "a normal distribution can draw any value"),
    ("m2 = {choice = [1, -2]}", "distributions.m2", "outside the range of m2"),
    ("l1 = {loguniform = [0.5, 5000]}", "distributions.l1", "outside the range of l1 (0, 1000]"),
    ("g = {integers = [0, 5]}", "distributions.g", "outside the range of g"),
    ("d_x = -0.1", "distributions.d_x", "outside the range of d_x [0, 1e+07]"),
    ("damping = {uniform = [-1, 1]}", "distributions.damping", "outside the range of d_1"),
    ("friction_scale = {uniform = [-1, 1]}", "distributions.friction_scale", "outside the range of f_rx"),
    ("friction_scale = 1e7", "distributions.friction_scale", "times the base's f_rx"),
    ("disturbance_scale = -1", "distributions.disturbance_scale", "must be >= 0 and finite"),
    ("disturbance_scale = {normal = [1, 1]}", "distributions.disturbance_scale", "must be >= 0"),
    ("noise_seed = -1", "distributions.noise_seed", "integer in [0, 2**64)"),
    ("noise_seed = 1.5", "distributions.noise_seed", "integer in [0, 2**64)"),
    ("noise_seed = {uniform = [0, 10]}", "distributions.noise_seed", "integer in [0, 2**64)"),
    ("noise_seed = {choice = [1, 2.5]}", "distributions.noise_seed", "integer in [0, 2**64)"),
    ("noise_seed = 18446744073709551616", "distributions.noise_seed", "integer in [0, 2**64)"),
    ("m2 = true", "distributions.m2", "must be a number"),
    ("m2 = {uniform = [1, true]}", "distributions.m2.uniform", "two finite numbers"),
])
def test_a_distribution_that_can_draw_out_of_range_is_refused(entry, key, why):
    with pytest.raises(CampaignConfigError) as e:
        campaign_config_from_toml(HEAD + entry + "\n", "c.toml")
    assert e.value.key == key and why in e.value.reason, str(e.value)


@pytest.mark.parametrize("entry", ["m2 = {uniform = [1, 1e6]}", "d_x = 0", "noise_seed = {choice = [0, 7]}",
                                   "noise_seed = 18446744073709551615", "m2 = {normal = [5, 0]}",
                                   "friction_scale = 0", "disturbance_scale = {uniform = [0, 3]}"])
def test_the_edges_of_the_ranges_load(entry):
    campaign_config_from_toml(HEAD + entry + "\n", "c.toml")


def _random_entry(rng):
    name = rng.choice(["m2", "l1", "l2", "M1", "d_1", "f_rx", "eps_x", "g", "damping", "friction_scale",
                       "disturbance_scale", "noise_seed"])
    def num():
        return rng.choice([-1.0, 1.0, 1.0]) * 10 ** rng.uniform(-3, 8) if rng.random() > 0.05 else 0.0
    kind = rng.choice(["fixed", "uniform", "loguniform", "normal", "integers", "choice"])
    a, b = sorted((num(), num()))
    if kind == "fixed":
        v = f"{a!r}" if rng.random() < 0.7 else str(int(abs(a)))
    elif kind == "integers":
        v = f"{{integers = [{int(abs(a))}, {int(abs(a)) + int(abs(b))}]}}"
    elif kind == "choice":
        v = "{choice = [" + ", ".join(repr(num()) for _ in range(3)) + "]}"
    elif kind == "normal":
        v = f"{{normal = [{a!r}, {rng.choice([0.0, abs(b)])!r}]}}"
    else:
        v = f"{{{kind} = [{a!r}, {b!r}]}}"
    return f"{name} = {v}"


def test_whatever_loads_draws_scenarios_the_plant_accepts():
    """A seeded sweep over distributions of every kind and scale: a file that loads never fails
    when its scenarios are drawn (the values reach CraneParams and Scenario's checks there)."""
    rng = random.Random(30)
    loaded = refused = 0
    for _ in range(150):
        entry = _random_entry(rng)
        try:
            cfg = campaign_config_from_toml(HEAD + entry + "\n", "c.toml")
        except CampaignConfigError:
            refused += 1
            continue
        loaded += 1
        for drawn, sc in draw_scenarios(cfg):
            assert all(math.isfinite(float(v)) for v in drawn.values()), entry
    assert loaded >= 20 and refused >= 20  # both sides of the check were exercised


@pytest.mark.parametrize("entry", ["m2 = " + "9" * 400, "m2 = {uniform = [1, " + "9" * 400 + "]}",
                                   "m2 = {choice = [" + "9" * 400 + "]}"])
def test_an_integer_beyond_the_float_range_is_refused(entry):
    with pytest.raises(CampaignConfigError, match="distributions.m2"):
        campaign_config_from_toml(HEAD + entry + "\n", "c.toml")


@pytest.mark.parametrize("entry, key, why", [
    ("m2 = [1, 2]", "distributions.m2", 'must be a number, "base" or a table {uniform|loguniform|normal|integers|choice'),
    ("m2 = {gauss = [1, 2]}", "distributions.m2.gauss",
     "unknown distribution (known: uniform, loguniform, normal, integers, choice)"),
])
def test_a_distribution_of_no_known_form_is_refused_saying_the_forms(entry, key, why):
    with pytest.raises(CampaignConfigError) as e:
        campaign_config_from_toml(HEAD + entry + "\n", source="c.toml")
    assert e.value.key == key and e.value.reason.startswith(why), str(e.value)
