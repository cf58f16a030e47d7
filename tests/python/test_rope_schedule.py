"""The rope range of the scheduled designs, as Python sees it: NaN by default (the fixed-length
design), a grid of designs when given, and a clear error naming the field when it is not a range."""
import math

import pytest

import antisway


def test_rope_range_defaults_to_none():
    for cls in (antisway.TdeLqrConfig, antisway.ShaperConfig, antisway.EstimatorConfig):
        c = cls()
        assert math.isnan(c.min_rope_length) and math.isnan(c.max_rope_length)


def test_scheduled_tde_lqr_builds_and_runs():
    ctrl = antisway.TdeLqr(antisway.TdeLqrConfig(min_rope_length=0.5, max_rope_length=2.5))
    assert ctrl.config.max_rope_length == 2.5


@pytest.mark.parametrize("lo, hi, field", [(float("nan"), 2.0, "min_rope_length"), (2.0, 1.0, "max_rope_length")])
def test_a_half_or_reversed_range_names_the_field(lo, hi, field):
    with pytest.raises(antisway.ConfigError, match=field):
        antisway.TdeLqr(antisway.TdeLqrConfig(min_rope_length=lo, max_rope_length=hi))
