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


def test_every_figure_the_report_shows_is_a_file_of_the_run_folder(tmp_path, monkeypatch):
    # Tiny stand-ins for the figures (the drawing itself is test_figures.py's): what matters is
    # that each image the report links is the file written beside it, the loop figure included.
    import re

    from matplotlib.figure import Figure

    def tiny(*args, **kw):
        fig = Figure(figsize=(1, 1))
        fig.add_subplot().plot([0, 1])
        return fig

    monkeypatch.setattr(reproduce, "plot_results", lambda results, which: {w: tiny() for w in which})
    monkeypatch.setattr(reproduce, "plot_loop", tiny)
    sc = antisway.scenario1().replace(name="own", duration=1.0)
    res = reproduce.run_controllers(sc, ["tde_lqr"])
    names = reproduce.write_run(tmp_path, sc, res, reproduce.evaluate_run(sc, res), "x", figures=True)
    links = re.findall(r"\]\(([^)]+\.png)\)", (tmp_path / "report.md").read_text())
    assert "loop.png" in links and "loop.png" in names
    assert all((tmp_path / link).is_file() for link in links), links


def test_run_controllers_reports_each_run_done_of_all(monkeypatch):
    seen = []
    sc = antisway.scenario1().replace(name="own", duration=0.5)
    reproduce.run_controllers(sc, ["asmc_tde", "tde_lqr"], progress=lambda done, total: seen.append((done, total)))
    assert seen == [(1, 2), (2, 2)]
