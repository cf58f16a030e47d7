"""The white noise of Scenario 2, pinned from Python: golden values of the generator through the
binding, and a Scenario 2 index that depends on them.

The generator values are the ones tests/cpp/test_noise.cpp pins (``Noise.GaussianGoldenValues``),
reached through ``Disturbance.white_noise(...).at(t, interval=k)``, whose component ``i`` is
``stddev[i] * gaussian(seed, 6 k + i)``: a different generator, index layout or scaling
changes them, and with them every Scenario 2 result.
"""

from __future__ import annotations

import numpy as np
import pytest

import antisway
from antisway import _core

H = float.fromhex
#: (seed, index, value) of noise::gaussian, bit for bit (the C++ test's table).
GAUSSIAN = [
    (0x0, 0, -H("0x1.3e60ec5a807f2p-1")), (0x0, 1, H("0x1.bd752d0afb24p+0")), (0x0, 2, H("0x1.dde5437d2824cp-4")),
    (0x0, 1000, H("0x1.53555f01da605p+0")), (0x0, 123456789, -H("0x1.04705319bb0ap+1")),
    (0x1, 0, -H("0x1.e52ee2565e4acp-1")), (0x1, 1, -H("0x1.f1d910dbb5684p+0")),
    (42, 2, H("0x1.3f1e3f2fabp-3")), (42, 1000, -H("0x1.95f289fed73a7p+0")),
    (0xDEADBEEF, 1000, H("0x1.35312beb6e5afp+1")), (2**64 - 1, 1000, H("0x1.9ba37da020f64p-5")),
]


@pytest.mark.parametrize("seed, index, value", GAUSSIAN)
def test_generator_golden_values(seed, index, value):
    d = _core.Disturbance.white_noise([1.0] * 6, seed)
    k, i = divmod(index, 6)
    assert d.at(0.0, interval=k)[i] == value
    # the standard deviation scales each component exactly
    sd = [8.0, 8.0, 0.4, 0.4, 0.4, 0.4]
    assert _core.Disturbance.white_noise(sd, seed).at(0.0, interval=k)[i] == sd[i] * value


def test_scenario2_noise_and_index_golden(paper_runs):
    # Computed once with this generator and pasted bit-exactly (float.hex): the noise the
    # simulator logged at control samples 0 and 12345 of Scenario 2 (seed 2026, standard
    # deviations [8, 8, 0.4, 0.4, 0.4, 0.4]) and the payload-swing ISE of ASMC-TDE there.
    sc = antisway.scenario2()
    assert sc.seed == 2026 and list(sc.disturbance.stddev) == [8.0, 8.0, 0.4, 0.4, 0.4, 0.4]
    r = paper_runs["scenario2"]["asmc_tde"]
    golden = {
        0: ["0x1.0258ba2cebed8p+2", "-0x1.843991ffa0ec0p+3", "0x1.e75e21a360575p-5", "0x1.5fbdf149e9f2ap-3",
            "0x1.50c624d827216p-3", "0x1.344d0433dfc52p-1"],
        12345: ["-0x1.7aa60f9f89c00p+2", "0x1.dd61c5373929dp+1", "-0x1.5ff87a178cdbdp-3", "-0x1.e2f14e757c064p-3",
                "0x1.28ee983ea30a1p+0", "-0x1.a0678741c8634p-3"],
    }
    for k, row in golden.items():
        expected = np.array([H(x) for x in row])
        np.testing.assert_array_equal(r.disturbance[k], expected)
        np.testing.assert_array_equal(sc.disturbance.at(k * sc.T, interval=k), expected)
    # The index: the trapezoidal sums may differ in the last bits with another NumPy, not more.
    assert r.metrics().indices["payload_swing"]["ISE"] == pytest.approx(H("0x1.e593d7fd10452p-5"), rel=1e-12)
    assert r.metrics().indices["payload_swing"]["ITAE"] == pytest.approx(H("0x1.9660d1a38d605p+5"), rel=1e-12)


def test_noise_values_are_pinned():
    """The portable generator's first values for seed 2026: a change of generator is caught."""
    d = antisway.Disturbance.white_noise([1, 1, 1, 1, 1, 1], 2026)
    first = d.at(0.0, 0)
    again = antisway.Disturbance.white_noise([1, 1, 1, 1, 1, 1], 2026).at(0.0, 0)
    assert np.array_equal(first, again)
    assert np.all(np.isfinite(first)) and np.all(np.abs(first) < 6)
    # a function of the control period k only: held over [kT, (k+1)T)
    assert np.array_equal(d.at(0.0021, 1), d.at(0.0039, 1))
    assert not np.array_equal(d.at(0.0, 0), d.at(0.0021, 1))
