"""The rope range of the scheduled designs, as Python sees it: [0, 0] by default (no range, the
fixed-length design), a grid of designs when given, equal configurations comparing equal, and a
clear error naming the field when it is not a range."""
import pickle

import numpy as np
import pytest

import antisway

CONFIGS = (antisway.TdeLqrConfig, antisway.ShaperConfig, antisway.EstimatorConfig)


@pytest.mark.parametrize("cls", CONFIGS)
def test_rope_range_defaults_to_none_and_compares_equal(cls):
    c = cls()
    assert np.array_equal(c.rope_range, [0.0, 0.0])
    assert c == cls() and pickle.loads(pickle.dumps(c)) == c
    ranged = cls(rope_range=[0.5, 2.5])
    assert ranged == cls(rope_range=[0.5, 2.5]) and ranged != c


def test_scheduled_tde_lqr_builds():
    ctrl = antisway.TdeLqr(antisway.TdeLqrConfig(rope_range=[0.5, 2.5]))
    assert np.array_equal(ctrl.config.rope_range, [0.5, 2.5])


@pytest.mark.parametrize("cls", CONFIGS)
@pytest.mark.parametrize("bad, field", [([0.0, 2.0], r"rope_range\[0\]"), ([2.0, 1.0], r"rope_range\[1\]"),
                                        ([2.0, 0.0], r"rope_range\[1\]"), ([-1.0, 2.0], r"rope_range\[0\]")])
def test_a_half_or_reversed_range_names_the_field(cls, bad, field):
    with pytest.raises(antisway.ConfigError, match=f"{cls.__name__}.{field}"):
        cls(rope_range=bad)
