"""antisway.experiments.tuning_space: the bounds of every family's search hold its defaults on the
lab crane and follow the crane's scale on any other."""

from __future__ import annotations

import pytest

import antisway
from antisway.experiments.tuning import SPACES, family_of, search_space


def test_spaces_hold_the_defaults():
    for fam, space in SPACES.items():
        defaults = antisway.scenario1().gains[fam]
        for p in space:
            assert 0 < p.lo < float(defaults[p.key][p.index]) < p.hi, (fam, p)
        assert len(space) == 8
    assert "R" not in {p.key for p in SPACES["tde_lqr"]}  # K depends on Q / R only
    assert family_of("smc_sac") == "smc_sac" and family_of("smc_sac_model") == "smc_sac"
    assert family_of("tde_lqr") == "tde_lqr"


def test_the_search_space_follows_the_crane_and_is_the_lab_table_on_the_lab():
    from antisway.design import designed_gains

    for fam in SPACES:
        assert search_space(fam, antisway.scenario1()) == SPACES[fam]
    big = antisway.get_scenario("overhead_10t")
    lab = designed_gains(antisway.crane_scenario("lab").nominal, big.T)
    for fam in ("asmc_tde", "smc_sac", "tde_lqr", "shaped_pd"):
        designed = designed_gains(big.nominal, big.T)[fam]
        for p in search_space(fam, big):
            v = float(designed[p.key][p.index])
            assert p.lo < v < p.hi, (fam, p, v)  # the designed gain inside, whatever the crane's scale
            if fam in SPACES:
                lab_p = next(q for q in SPACES[fam] if q.label == p.label)
                ratio = v / float(lab[fam][p.key][p.index])
                assert (p.lo, p.hi) == pytest.approx((lab_p.lo * ratio, lab_p.hi * ratio), rel=1e-12)
    m_const = next(p for p in search_space("tde_lqr", big) if p.label == "M_const[0]")
    assert m_const.hi > 20.0 * 100  # not the lab's 20 kg on a 7 t axis
