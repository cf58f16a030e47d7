"""antisway.experiments.reproduce: which scenarios the paper's claims apply to, and the report without them."""

from __future__ import annotations

import antisway
from antisway.experiments import reproduce


def test_claims_only_for_the_paper_scenarios(tmp_path):
    own = antisway.scenario1().replace(name="own", duration=2.0, plant=antisway.CraneParams(m2=9.0))
    res = reproduce.run_controllers(own, ["asmc_tde", "smc_sac_plain"])
    ev = reproduce.evaluate_run(own, res)
    assert ev.claims == []
    names = reproduce.write_run(tmp_path, own, res, ev, "antisway run own.toml", figures=False)
    assert "report.md" in names
    assert "Not applicable: the claims C1-C14" in (tmp_path / "report.md").read_text()
    assert reproduce.is_paper_scenario(antisway.scenario1()) and reproduce.is_paper_scenario(antisway.scenario2())
    assert not reproduce.is_paper_scenario(antisway.scenario1().replace(duration=2.0))
