"""The C++ mutation driver's sampling (tests/mutation/cpp_mutants.py, docs/mutation.md): site names
that edits elsewhere do not change, a seeded draw that such an edit changes by at most the sites it
adds, equivalent survivors in docs/mutation_equivalent.toml that name sites of today's sources, and
a timed-out command that leaves nothing of its session running."""

from __future__ import annotations

import importlib.util
import os
import shutil
import sys
import time
import tomllib
from pathlib import Path

ROOT = Path(__file__).resolve().parents[2]


def _driver():
    spec = importlib.util.spec_from_file_location("cpp_mutants", ROOT / "tests" / "mutation" / "cpp_mutants.py")
    mod = importlib.util.module_from_spec(spec)
    sys.modules["cpp_mutants"] = mod
    spec.loader.exec_module(mod)
    return mod


def _copy_sources(tmp_path: Path) -> Path:
    src = tmp_path / "cpp" / "src"
    shutil.copytree(ROOT / "cpp" / "src", src)
    return src


def test_site_names_are_unique_and_survive_a_line_added_above(tmp_path):
    cm = _driver()
    src = _copy_sources(tmp_path)
    before = cm.candidates(src)
    names = [m.site for m in before]
    assert len(names) == len(set(names)) > 2000
    # A new mutable line at the top of one file: every old site keeps its name, and the
    # file's old sites move down one line.
    target = src / "model" / "noise.cpp"
    text = target.read_text()
    target.write_text("static const int kExtraSite = 3 + 4;\n" + text)
    after = cm.candidates(src)
    added = {m.site for m in after} - set(names)
    assert set(names) <= {m.site for m in after}
    assert len(added) == 3  # '+' -> '-', 3 -> 4, 4 -> 5
    old_lines = {m.site: m.line for m in before if m.file.endswith("model/noise.cpp")}
    for m in after:
        if m.site in old_lines:
            assert m.line == old_lines[m.site] + 1


def test_a_draw_changes_by_at_most_the_sites_an_edit_adds(tmp_path):
    cm = _driver()
    src = _copy_sources(tmp_path)
    first = {m.site for m in cm.draw(cm.candidates(src), 7, 150)}
    assert len(first) == 150
    assert first == {m.site for m in cm.draw(cm.candidates(src), 7, 150)}  # deterministic
    assert first != {m.site for m in cm.draw(cm.candidates(src), 8, 150)}  # the seed matters
    target = src / "control" / "lqr.cpp"
    target.write_text("static const int kExtraSite = 3 + 4;\n" + target.read_text())
    second = {m.site for m in cm.draw(cm.candidates(src), 7, 150)}
    assert len(first - second) <= 3 and len(second - first) <= 3


def test_equivalent_cpp_mutants_name_sites_of_todays_sources():
    cm = _driver()
    every = {m.site: m for m in cm.candidates(ROOT / "cpp" / "src")}
    listed = tomllib.loads((ROOT / "docs" / "mutation_equivalent.toml").read_text())
    cpp = {k: v for k, v in listed.items() if k.startswith("cpp/")}
    assert cpp, "no C++ entries"
    for key, entry in cpp.items():
        assert set(entry) == {"site", "change", "reason"}, key
        m = every.get(entry["site"])
        assert m is not None, f"{key}: site {entry['site']} is not a mutation site of cpp/src any more"
        file, old_new = key.split(":", 1)[0], key.split(" ", 1)[1]
        assert m.file == file and f"{m.old!r} -> {m.new!r}" == old_new, (key, m)
    sites = [entry["site"] for entry in cpp.values()]
    twice = sorted({s for s in sites if sites.count(s) > 1})
    assert not twice, f"sites listed more than once: {twice}"


def _alive_in_session(sid: int) -> list:
    alive = []
    for entry in Path("/proc").iterdir():
        if entry.name.isdigit():
            try:
                fields = (entry / "stat").read_text().rsplit(")", 1)[1].split()
            except OSError:
                continue
            if int(fields[3]) == sid and fields[0] != "Z":
                alive.append(int(entry.name))
    return alive


def test_a_timed_out_command_leaves_nothing_of_its_session_running(tmp_path):
    cm = _driver()
    started = []
    real_popen = cm.subprocess.Popen

    def recording_popen(*args, **kwargs):
        p = real_popen(*args, **kwargs)
        started.append(p.pid)
        return p

    cm.subprocess.Popen = recording_popen
    try:
        # The leader hangs; its child, in the same session, would outlive it (as a test does ctest).
        rc, seconds = cm.run(["bash", "-c", "(sleep 300 &); sleep 300"], 0.5, tmp_path / "hang.log")
        assert rc is None and seconds < 30
        # It exits on its own, but leaves a child behind: that child is ended too.
        rc, _ = cm.run(["bash", "-c", "(sleep 300 &); exit 3"], 30.0, tmp_path / "exit.log")
        assert rc == 3
    finally:
        cm.subprocess.Popen = real_popen
    deadline = time.monotonic() + 5.0
    while any(_alive_in_session(sid) for sid in started) and time.monotonic() < deadline:
        time.sleep(0.05)
    assert [_alive_in_session(sid) for sid in started] == [[], []]
    assert os.getsid(0) not in started


def _py_driver():
    spec = importlib.util.spec_from_file_location("py_mutants", ROOT / "tests" / "mutation" / "py_mutants.py")
    mod = importlib.util.module_from_spec(spec)
    sys.modules["py_mutants"] = mod
    spec.loader.exec_module(mod)
    return mod


def test_every_python_module_has_test_files_to_run_its_mutants_against():
    pm = _py_driver()
    mods = pm.modules()
    assert "python/antisway/cli/run.py" in mods and "python/antisway/experiments/claims.py" in mods
    for module in mods:
        tests = pm.tests_of(module)
        assert tests, f"{module}: no test file would run against its mutants"
        assert all((ROOT / "tests" / "python" / t).is_file() for t in tests), (module, tests)
    assert pm.tests_of("python/antisway/cli/run.py")[0] == "test_cli_run.py"
    assert pm.tests_of("python/antisway/_result_file.py")[0] == "test_result_file.py"


def test_a_python_draw_is_reproducible_and_grows_by_its_prefix():
    pm = _py_driver()
    mutants = {f"python/antisway/m{i}.py": [f"antisway.m{i}.x_f__mutmut_{k}" for k in range(1, 60)] for i in range(7)}
    first = pm.draw(mutants, 7, 40)
    assert sum(map(len, first.values())) == 40 and len(first) > 1  # drawn across modules
    assert first == pm.draw(mutants, 7, 40)
    assert first != pm.draw(mutants, 8, 40)
    more = pm.draw(mutants, 7, 60)
    assert all(set(v) <= set(more[m]) for m, v in first.items())
    # one module lost mutants (an edit): every other module keeps what it had drawn
    changed = dict(mutants, **{"python/antisway/m0.py": ["antisway.m0.x_g__mutmut_1"]})
    again = {n for v in pm.draw(changed, 7, 40).values() for n in v}
    assert {n for m, v in first.items() if m != "python/antisway/m0.py" for n in v} <= again


def test_a_subpackage_module_is_not_given_another_modules_test_file_of_the_same_name():
    pm = _py_driver()
    # test_report.py tests experiments/report.py; identification/report.py is tested in test_identify.py
    assert "test_report.py" in pm.tests_of("python/antisway/experiments/report.py")
    assert pm.tests_of("python/antisway/identification/report.py") == ("test_identify.py",)


def test_a_recheck_keeps_the_earlier_kills_and_refuses_another_draw(tmp_path):
    import json
    from types import SimpleNamespace

    import pytest

    pm = _py_driver()
    drawn = {"python/antisway/a.py": ["antisway.a.x_f__mutmut_1", "antisway.a.x_f__mutmut_2"],
             "python/antisway/b.py": ["antisway.b.x_g__mutmut_1"]}
    earlier = {"sample": {"count": 3, "seed": 9}, "groups": {
        "a.py": {"mutants": 2, "not_checked": 0, "survivors": {"antisway.a.x_f__mutmut_2": "survived"}},
        "b.py": {"mutants": 5, "not_checked": 0, "survivors": {}}}}  # another draw of b.py: run it all
    path = tmp_path / "python.json"
    path.write_text(json.dumps(earlier))
    args = SimpleNamespace(recheck=path, sample=3, seed=9)
    assert pm._earlier_outcomes(args, drawn) == {"python/antisway/a.py": {"antisway.a.x_f__mutmut_1": "killed",
                                                                            "antisway.a.x_f__mutmut_2": "survived"}}
    with pytest.raises(SystemExit, match="drew --sample 3 --seed 9, not --sample 3 --seed 10"):
        pm._earlier_outcomes(SimpleNamespace(recheck=path, sample=3, seed=10), drawn)


def test_a_cli_verb_runs_against_the_files_that_run_it():
    pm = _py_driver()
    # `antisway design` has no test_cli_design.py: its command lines are in test_design.py
    design = pm.tests_of("python/antisway/cli/design.py")
    assert "test_design.py" in design and "test_cli.py" not in design  # test_cli.py never runs it
    assert pm.tests_of("python/antisway/cli/migrate.py") == ("test_cli_migrate.py",)
    assert "test_cli.py" in pm.tests_of("python/antisway/cli/run.py")  # it runs `antisway run`


def test_a_draw_run_together_runs_every_test_file_of_every_drawn_module_once():
    pm = _py_driver()
    drawn = ["python/antisway/experiments/campaign_report.py", "python/antisway/cli/campaign.py",
             "python/antisway/experiments/campaign.py"]
    together = pm.tests_together(drawn)
    assert len(together) == len(set(together))
    for module in drawn:  # each module's own files, and those of the other drawn modules
        assert set(pm.tests_of(module)) <= set(together)
    assert together[:len(pm.tests_of(drawn[0]))] == pm.tests_of(drawn[0])


def test_together_is_refused_where_it_has_no_meaning(capsys):
    import pytest

    pm = _py_driver()
    for argv in (["--together"], ["--together", "--sample", "3", "--recheck", "x.json"]):
        with pytest.raises(SystemExit):
            pm.main(argv)
        assert "--together is for --sample or --only" in capsys.readouterr().err


def test_mutmut_runs_its_clean_run_only_where_its_statistics_did_not_just_run_those_tests(monkeypatch, capfd):
    """The driver's mutmut (_RUN) skips the clean run after a full statistics run in the same
    process (every test of the selection just passed there without a mutant), and runs it after
    an incremental one (statistics loaded from an earlier run: the tests may not have run)."""
    import types

    import pytest

    pm = _py_driver()
    calls = []

    class Runner:
        def run_clean_tests(self, tests):
            calls.append(list(tests))
            return 3

    def load(full: bool):
        fake = types.ModuleType("mutmut.__main__")
        fake.run_stats_collection = lambda runner, tests=None: calls.append(("stats", tests))
        fake.get_mutant_runner = lambda *a, **k: Runner()
        fake.state = lambda: types.SimpleNamespace(duration_by_test={"t1": 1.5, "t2": 2.0})
        fake.cli = lambda: 0
        monkeypatch.setitem(sys.modules, "mutmut.__main__", fake)
        monkeypatch.setitem(sys.modules, "mutmut", types.ModuleType("mutmut"))
        sys.modules["mutmut"].__main__ = fake
        with pytest.raises(SystemExit):
            exec(pm._RUN, {"__name__": "driver"})
        fake.run_stats_collection(None, None if full else ["t2"])
        return fake.get_mutant_runner(2).run_clean_tests(tests=["t1", "t2"])

    assert load(full=True) == 0
    assert calls == [("stats", None)]  # the clean run did not run
    assert "clean run of 2 tests skipped" in capfd.readouterr().err
    calls.clear()
    assert load(full=False) == 3  # the clean run's own exit code
    assert calls == [("stats", ["t2"]), ["t1", "t2"]]
