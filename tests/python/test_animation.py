"""The animation: MP4 through imageio-ffmpeg's own binary, GIF through Pillow, frames that
show the crane where the log says it is, and no half-written file on any failure."""

from __future__ import annotations

import os
import sys

import numpy as np
import pytest

import antisway
from antisway import animation
from antisway.animation import AnimationError, animate_results
from antisway.cli import main


@pytest.fixture(scope="module")
def runs():
    sc = antisway.scenario1().replace(duration=3.0, name="anim")
    return {c: antisway.simulate(sc, c) for c in ("asmc_tde", "zvd_pd")}


def test_mp4_has_the_frames_asked_for(tmp_path, runs):
    imageio_ffmpeg = pytest.importorskip("imageio_ffmpeg")
    path = tmp_path / "a.mp4"
    seconds = animate_results(runs, path, fps=10)
    assert seconds > 0
    frames, secs = imageio_ffmpeg.count_frames_and_secs(str(path))
    assert frames == 31  # t = 0, 0.1, ..., 3.0 s
    assert secs == pytest.approx(3.1, abs=0.05)
    assert os.listdir(tmp_path) == ["a.mp4"]


def test_gif_and_result_animate(tmp_path, runs):
    from PIL import Image

    r = runs["zvd_pd"]
    r.animate(tmp_path / "b.gif", fps=5, speed=2.0)
    with Image.open(tmp_path / "b.gif") as im:
        assert im.n_frames == 8  # t = 0, 0.4, ..., 2.8 s
        assert im.size == (800, 288 + 32)


def test_frames_follow_the_log(runs):
    # The payload marker of the top view is drawn where the kinematics put the payload.
    scene = animation._Scene({"asmc_tde": runs["asmc_tde"]}, trail=1.0, swing_scale=1.0)
    scene.frame(2.0)
    r = runs["asmc_tde"]
    i = int(np.searchsorted(r.time, 2.0, side="right")) - 1
    _, _, pl = antisway.kinematics.crane_points(r.q, r.scenario.plant.l1, r.scenario.plant.l2)
    x, y = scene.artists[0]["load2"].get_data()
    assert (x[0], y[0]) == (pl[i, 0], pl[i, 1])
    assert r.time[i] <= 2.0 < r.time[i] + r.scenario.T


def test_missing_folder_and_bad_suffix(tmp_path, runs):
    with pytest.raises(AnimationError, match="does not exist"):
        animate_results(runs, tmp_path / "no" / "a.mp4")
    with pytest.raises(AnimationError, match=".mp4 or .gif"):
        animate_results(runs, tmp_path / "a.avi")
    assert os.listdir(tmp_path) == []


def test_missing_ffmpeg_is_a_clear_message(tmp_path, runs, monkeypatch):
    imageio_ffmpeg = pytest.importorskip("imageio_ffmpeg")

    def none():
        raise RuntimeError("No ffmpeg exe could be found")

    monkeypatch.setattr(imageio_ffmpeg, "get_ffmpeg_exe", none)
    with pytest.raises(AnimationError, match="no ffmpeg found.*IMAGEIO_FFMPEG_EXE.*gif"):
        animate_results(runs, tmp_path / "a.mp4")
    monkeypatch.setitem(sys.modules, "imageio_ffmpeg", None)
    with pytest.raises(AnimationError, match="pip install imageio-ffmpeg"):
        animate_results(runs, tmp_path / "a.mp4")
    assert os.listdir(tmp_path) == []


def test_failure_while_rendering_leaves_no_file(tmp_path, runs, monkeypatch):
    pytest.importorskip("imageio_ffmpeg")
    calls = {"n": 0}
    real = animation._Scene.frame

    def flaky(self, t):
        calls["n"] += 1
        if calls["n"] > 5:
            raise RuntimeError("renderer died")
        return real(self, t)

    monkeypatch.setattr(animation._Scene, "frame", flaky)
    for name in ("a.mp4", "a.gif"):
        calls["n"] = 0
        with pytest.raises(RuntimeError, match="renderer died"):
            animate_results(runs, tmp_path / name, fps=10)
    assert os.listdir(tmp_path) == []


def test_cli_animate(tmp_path, monkeypatch):
    sc = antisway.scenario1().replace(duration=2.0, name="cli_anim")
    f = tmp_path / "s.toml"
    f.write_text(sc.to_toml())
    out = tmp_path / "out"
    assert main(["run", str(f), "--controllers", "tde_lqr,zvd_pd", "--out", str(out), "--no-figures", "--quiet",
                 "--animate", "crane.gif"]) == 0
    assert (out / "crane.gif").is_file()
    assert main(["run", str(f), "--controllers", "tde_lqr", "--out", str(out), "--no-figures", "--quiet",
                 "--animate", str(tmp_path / "missing" / "x.mp4")]) == 2


def test_each_body_looks_the_same_in_both_views():
    # The 3D view and the top view side by side: the viewer matches the trolley, hook, payload
    # and reference across them by colour, marker and size; the payload is the largest body.
    from matplotlib.colors import to_rgba
    from matplotlib.figure import Figure

    fig = Figure()
    a = animation._moving_artists(fig.add_subplot(1, 2, 1, projection="3d"), fig.add_subplot(1, 2, 2))
    for body in ("trolley", "hook", "load", "ref", "trail", "cable"):
        three, top = a[f"{body}3"], a[f"{body}2"]
        assert to_rgba(three.get_color()) == to_rgba(top.get_color()), body
        assert three.get_marker() == top.get_marker(), body
        assert abs(three.get_markersize() - top.get_markersize()) <= 1.0, body
        assert three.get_linewidth() == top.get_linewidth(), body
    for view in "32":
        assert a[f"load{view}"].get_markersize() > a[f"hook{view}"].get_markersize()
        assert to_rgba(a[f"load{view}"].get_color()) != to_rgba(a[f"hook{view}"].get_color())


def test_the_view_box_holds_every_point_and_goal_with_its_margin():
    # Made-up points and goals (nothing is drawn): a goal the trolley has not reached yet, below
    # the path in y, still lies inside the box, 0.3 m from its edge.
    from types import SimpleNamespace

    pts = np.array([[0.0, 0.0, -1.0], [0.5, 0.2, -1.2]])
    runs = [(name, SimpleNamespace(scenario=SimpleNamespace(goal=np.array(goal))))
            for name, goal in (("a", [1.0, -2.0]), ("b", [3.0, 0.5]))]
    lo, hi, depth = animation._Scene._extent(SimpleNamespace(points=[(pts, pts, pts)] * 2, runs=runs))
    np.testing.assert_allclose(lo, [0.0 - 0.3, -2.0 - 0.3])
    np.testing.assert_allclose(hi, [3.0 + 0.3, 0.5 + 0.3])
    assert depth == pytest.approx(1.2 + 0.2)


def test_the_top_view_draws_the_cable_from_above_through_trolley_hook_and_payload(runs):
    scene = animation._Scene({"asmc_tde": runs["asmc_tde"]}, trail=1.0, swing_scale=1.0)
    scene.frame(2.0)
    r = runs["asmc_tde"]
    i = int(np.searchsorted(r.time, 2.0, side="right")) - 1
    tr, hk, pl = antisway.kinematics.crane_points(r.q, r.scenario.plant.l1, r.scenario.plant.l2)
    x, y = scene.artists[0]["cable2"].get_data()
    assert list(x) == [tr[i, 0], hk[i, 0], pl[i, 0]] and list(y) == [tr[i, 1], hk[i, 1], pl[i, 1]]


def test_the_payload_trail_is_equally_translucent_in_both_views():
    from matplotlib.figure import Figure

    fig = Figure()
    a = animation._moving_artists(fig.add_subplot(1, 2, 1, projection="3d"), fig.add_subplot(1, 2, 2))
    assert a["trail3"].get_alpha() == a["trail2"].get_alpha() < 1.0  # the bodies stay visible over it
