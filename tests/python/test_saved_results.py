"""Save and reload: the round trip is bit-identical; bad files give messages naming them;
``antisway run --save`` and ``antisway compare``."""

from __future__ import annotations

import json
import os
import zipfile

import numpy as np
import pytest

import antisway
from antisway import ResultFileError, load_result
from antisway._result_file import FORMAT_VERSION
from antisway.cli import main


@pytest.fixture(scope="module")
def short():
    return antisway.scenario2().replace(duration=4.0, name="short2")


@pytest.mark.parametrize("name", ["asmc_tde", "smc_sac_model", "tde_lqr", "zvd_pd", "ei_asmc_tde"])
def test_round_trip_is_bit_identical(tmp_path, short, name):
    r = antisway.simulate(short, name)
    path = tmp_path / "run.npz"
    r.save(path)
    back = load_result(path)
    assert set(back.arrays) == set(r.arrays)
    for k, a in r.arrays.items():
        b = back.arrays[k]
        assert b.dtype == a.dtype and b.shape == a.shape
        assert a.tobytes() == b.tobytes(), k  # NaN included
    assert back.scenario == r.scenario
    assert back.controller_name == name
    assert type(back.controller) is type(r.controller)
    assert back.controller.config == r.controller.config
    assert back.controller.name == r.controller.name
    assert back.status == r.status and back.samples == r.samples and back.t_end == r.t_end
    assert back.metrics().to_dict() == r.metrics().to_dict()
    # The reloaded controller is the one that ran: running it again gives the same log.
    again = antisway.simulate(back.scenario, back.controller)
    assert again.force.tobytes() == r.force.tobytes()


def test_python_controller_is_kept_by_name(tmp_path, short):
    class Zero:
        name = "zero"

        def update(self, q, qd, reference, t):
            return [0.0, 0.0]

    r = antisway.simulate(short, Zero())
    r.save(tmp_path / "z.npz")
    back = load_result(tmp_path / "z.npz")
    assert back.controller is None and back.controller_name == "zero"
    assert back.q.tobytes() == r.q.tobytes()


def _rewrite_meta(src, dst, **changes):
    with np.load(src) as z:
        entries = {k: z[k] for k in z.files}
    meta = json.loads(str(entries["meta"][()]))
    meta.update(changes)
    entries["meta"] = np.array(json.dumps(meta))
    np.savez(dst, **entries)


def test_newer_version_file_says_upgrade(tmp_path, short):
    r = antisway.simulate(short, "asmc_tde")
    r.save(tmp_path / "a.npz")
    _rewrite_meta(tmp_path / "a.npz", tmp_path / "new.npz", format_version=FORMAT_VERSION + 1, package_version="9.0.0")
    with pytest.raises(ResultFileError) as e:
        load_result(tmp_path / "new.npz")
    msg = str(e.value)
    assert "new.npz" in msg and "9.0.0" in msg and "upgrade antisway" in msg


def test_truncated_and_foreign_files(tmp_path, short):
    r = antisway.simulate(short, "asmc_tde")
    r.save(tmp_path / "a.npz")
    data = (tmp_path / "a.npz").read_bytes()
    (tmp_path / "cut.npz").write_bytes(data[: len(data) // 2])
    with pytest.raises(ResultFileError, match="cut.npz is not a readable antisway result file"):
        load_result(tmp_path / "cut.npz")
    np.savez(tmp_path / "other.npz", x=np.arange(3))
    with pytest.raises(ResultFileError, match="other.npz is an .npz file but not an antisway result"):
        load_result(tmp_path / "other.npz")
    (tmp_path / "text.npz").write_text("hello")
    with pytest.raises(ResultFileError, match="text.npz"):
        load_result(tmp_path / "text.npz")
    _rewrite_meta(tmp_path / "a.npz", tmp_path / "fmt.npz", format="something-else")
    with pytest.raises(ResultFileError, match="not an antisway result"):
        load_result(tmp_path / "fmt.npz")
    with pytest.raises(FileNotFoundError, match="no result file"):
        load_result(tmp_path / "missing.npz")


def test_save_refuses_missing_folder_and_leaves_nothing(tmp_path, short):
    r = antisway.simulate(short, "asmc_tde")
    with pytest.raises(FileNotFoundError, match="does not exist"):
        r.save(tmp_path / "nope" / "a.npz")
    with pytest.raises(ValueError, match=".npz"):
        r.save(tmp_path / "a.txt")
    assert os.listdir(tmp_path) == []


def test_interrupted_save_leaves_the_old_file(tmp_path, short, monkeypatch):
    r = antisway.simulate(short, "asmc_tde")
    path = tmp_path / "a.npz"
    r.save(path)
    before = path.read_bytes()

    def boom(*args, **kwargs):
        raise KeyboardInterrupt

    monkeypatch.setattr(np, "savez", boom)
    with pytest.raises(KeyboardInterrupt):
        r.save(path)
    assert path.read_bytes() == before
    assert os.listdir(tmp_path) == ["a.npz"]
    assert zipfile.is_zipfile(path)


def test_parquet_export(tmp_path, short):
    pd = pytest.importorskip("pandas")
    pytest.importorskip("pyarrow")
    r = antisway.simulate(short, "zvd_pd")
    r.to_parquet(tmp_path / "r.parquet")
    back = pd.read_parquet(tmp_path / "r.parquet")
    pd.testing.assert_frame_equal(back, r.to_pandas())


def test_run_save_and_compare(tmp_path, short, capsys):
    sc2 = short.replace(plant=short.plant.replace(l1=1.3))
    f1, f2 = tmp_path / "a.toml", tmp_path / "b.toml"
    f1.write_text(short.to_toml())
    f2.write_text(sc2.to_toml())
    d1, d2 = tmp_path / "one", tmp_path / "two"
    for f, d in ((f1, d1), (f2, d2)):
        assert main(["run", str(f), "--controllers", "asmc_tde,zvd_pd", "--out", str(d), "--save", "--no-figures",
                     "--quiet"]) == 0
        for c in ("asmc_tde", "zvd_pd"):
            assert (d / f"{c}.npz").is_file()
            assert (d / f"{c}.parquet").is_file()
    back = load_result(d2 / "zvd_pd.npz")
    assert back.scenario.plant.l1 == 1.3
    capsys.readouterr()
    assert main(["compare", str(d1), str(d2), "--out", str(tmp_path / "cmp"), "--quiet"]) == 0
    out = capsys.readouterr().out
    lines = [ln for ln in out.splitlines() if ln.startswith("zvd_pd ") and "indices.payload_swing.ISE" in ln]
    assert len(lines) == 1
    m1 = json.loads((d1 / "metrics.json").read_text())["controllers"]["zvd_pd"]["indices"]["payload_swing"]["ISE"]
    m2 = json.loads((d2 / "metrics.json").read_text())["controllers"]["zvd_pd"]["indices"]["payload_swing"]["ISE"]
    assert f"{100 * (m2 - m1) / abs(m1):+8.2f}%" in lines[0]
    assert sorted(os.listdir(tmp_path / "cmp")) == sorted(f"{c}_{f}.png" for c in ("asmc_tde", "zvd_pd")
                                                          for f in ("positions", "payload", "force", "swing"))
    assert main(["compare", str(d1), str(tmp_path / "nothing")]) == 2
    assert "no metrics.json" in capsys.readouterr().err


# -- every signal of a run with a sensing chain survives the round trip ------------------------------

@pytest.mark.parametrize("preset", ["industrial", "lab"])
def test_every_signal_of_a_run_with_sensors_survives_save_and_load_exactly(tmp_path, preset):
    sc = antisway.scenario1().replace(duration=2.0, name="sensed", **antisway.sensing_chain(preset))
    r = antisway.simulate(sc, "tde_lqr")
    assert {"reading", "q_est", "qd_est", "applied", "estimator_status"} <= set(r.arrays)
    r.save(tmp_path / "s.npz")
    back = load_result(tmp_path / "s.npz")
    assert set(back.arrays) == set(r.arrays)
    for k, a in r.arrays.items():
        assert back.arrays[k].dtype == a.dtype and back.arrays[k].tobytes() == a.tobytes(), k
    # what a user reads: the estimate, the readings and the drive's force, not the true state
    for prop in ("estimated_q", "estimated_qd", "readings", "applied_force", "q", "qd", "force"):
        assert getattr(back, prop).tobytes() == getattr(r, prop).tobytes(), prop
    assert not np.array_equal(back.estimated_q, back.q)  # the sensors made a difference to show
    assert back.scenario == r.scenario


def test_a_file_that_lost_a_sensing_signal_is_refused(tmp_path):
    sc = antisway.scenario1().replace(duration=1.0, name="sensed", **antisway.sensing_chain("industrial"))
    antisway.simulate(sc, "tde_lqr").save(tmp_path / "s.npz")
    with zipfile.ZipFile(tmp_path / "s.npz") as zf:
        entries = {n: zf.read(n) for n in zf.namelist()}
    for lost in ("arrays/q_est.npy", "arrays/reading.npy"):
        with zipfile.ZipFile(tmp_path / "lost.npz", "w") as zf:
            for n, data in entries.items():
                if n != lost:
                    zf.writestr(n, data)
        with pytest.raises(ResultFileError, match="missing"):
            load_result(tmp_path / "lost.npz")
    # every sensing signal gone: the file no longer matches its scenario's sensing chain
    with zipfile.ZipFile(tmp_path / "none.npz", "w") as zf:
        for n, data in entries.items():
            if not any(n == f"arrays/{k}.npy" for k in ("reading", "q_est", "qd_est", "applied", "estimator_status",
                                                                "applied_report")):
                zf.writestr(n, data)
    with pytest.raises(ResultFileError, match="sensing chain"):
        load_result(tmp_path / "none.npz")


def test_a_file_of_a_newer_format_names_the_antisway_version_that_wrote_it(tmp_path, short):
    antisway.simulate(short, "asmc_tde").save(tmp_path / "a.npz")
    _rewrite_meta(tmp_path / "a.npz", tmp_path / "new.npz", format_version=FORMAT_VERSION + 1)
    with pytest.raises(ResultFileError) as e:
        load_result(tmp_path / "new.npz")
    assert f"antisway {antisway.__version__}" in str(e.value)
