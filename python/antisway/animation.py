"""An animation of the swinging crane: :func:`animate_results` (MP4 or GIF).

One row per controller, each with a 3D view and a top view side by side: the trolley on its
rails, the hook cable and the rigging, hook and payload, the final goal, the reference
trolley position of the cycle and a trail of the payload; a time stamp above. The geometry is
the kinematics of docs/model.md with the true plant's cable lengths (with a hoist the logged
rope length, so the hook rope visibly pays out and hauls in), at true scale unless
``swing_scale`` magnifies the angles (then the title says so).

Rendering is headless (Agg) and blitted: the axes are drawn once, each frame redraws only the
moving artists into the same canvas, and the pixels go straight to the encoder: MP4 through
the ffmpeg binary of imageio-ffmpeg, GIF through Pillow. Frames are taken every
``speed / fps`` seconds of simulated time (the log has 500 samples per second; a video needs
15-25). The file is written under a temporary name beside the destination and renamed when
complete, so a failure never leaves half a video.
"""

from __future__ import annotations

import os
import tempfile
import time
from typing import TYPE_CHECKING, Any, Dict, List, Mapping, Tuple

import numpy as np

from antisway.io import PathLike, current_umask
from antisway.kinematics import crane_points
from antisway.plotting import Run, label_of

if TYPE_CHECKING:  # pragma: no cover - third-party types only
    from matplotlib.figure import Figure

__all__ = ["AnimationError", "FORMATS", "animate_results"]

#: File suffixes the animation can be written as, and the library each needs.
FORMATS: Dict[str, str] = {".mp4": "imageio-ffmpeg", ".gif": "Pillow"}
_DPI = 80
_ROW_IN = 3.6   # inches per controller row: 288 px at 80 dpi, a multiple of 16 for the encoder
_TOP_IN = 0.4   # the time stamp's band: 32 px
_WIDTH_IN = 10.0  # 800 px


class AnimationError(RuntimeError):
    """An animation that cannot be written (no encoder, bad destination); the message says what to do."""


def _check_destination(path: PathLike) -> Tuple[str, str]:
    dest = os.fspath(path)
    suffix = os.path.splitext(dest)[1].lower()
    if suffix not in FORMATS:
        raise AnimationError(f"cannot write {dest}: an animation is written as {' or '.join(FORMATS)} "
                             f"(by the suffix), got {suffix or 'no suffix'!r}")
    folder = os.path.dirname(os.path.abspath(dest))
    if not os.path.isdir(folder):
        raise AnimationError(f"cannot write {dest}: the folder {folder} does not exist (create it first)")
    return dest, suffix


def _ffmpeg() -> Any:
    try:
        import imageio_ffmpeg
    except ImportError:
        raise AnimationError("writing MP4 needs imageio-ffmpeg (pip install imageio-ffmpeg, which ships an ffmpeg "
                             "binary); or write a .gif (Pillow)") from None
    try:
        imageio_ffmpeg.get_ffmpeg_exe()
    except RuntimeError as exc:
        raise AnimationError(f"no ffmpeg found ({exc}); reinstall imageio-ffmpeg (its wheel ships one) or set "
                             "IMAGEIO_FFMPEG_EXE to an ffmpeg binary; or write a .gif (Pillow)") from None
    return imageio_ffmpeg


def _pillow() -> Any:
    try:
        from PIL import Image
    except ImportError:
        raise AnimationError("writing GIF needs Pillow (pip install Pillow); or write an .mp4 (imageio-ffmpeg)") from None
    return Image


def _rope_lengths(r: Run) -> Any:
    """The hook rope length per sample, shape (n, 1), of a run with a hoist (the rope is drawn
    as it pays out or hauls in); the constant plant.l1 otherwise."""
    if getattr(r, "hoisting", False):
        return np.asarray(r.rope_length, dtype=float)[:, None]  # type: ignore[attr-defined]
    return r.scenario.plant.l1


class _Scene:
    """The figure and its moving artists for a set of runs."""

    def __init__(self, results: Mapping[str, Run], trail: float, swing_scale: float) -> None:
        from matplotlib.backends.backend_agg import FigureCanvasAgg
        from matplotlib.figure import Figure

        self.runs = list(results.items())
        n = len(self.runs)
        self.fig: "Figure" = Figure(figsize=(_WIDTH_IN, _ROW_IN * n + _TOP_IN), dpi=_DPI)
        self.canvas = FigureCanvasAgg(self.fig)
        self.trail = trail
        self.points: List[Tuple[np.ndarray, np.ndarray, np.ndarray]] = []
        for _, r in self.runs:
            q = np.array(r.q, dtype=float)
            q[:, 2:] *= swing_scale
            self.points.append(crane_points(q, _rope_lengths(r), r.scenario.plant.l2))
        lo, hi, depth = self._extent()
        head = _ROW_IN * n / (_ROW_IN * n + _TOP_IN)
        scale = "" if swing_scale == 1.0 else f", angles x{swing_scale:g}"
        # The time stamp is drawn by Pillow into the frame's pixels: matplotlib's text layout
        # per frame would cost more than all the moving artists together.
        from matplotlib import font_manager
        from PIL import ImageFont

        self.font = ImageFont.truetype(font_manager.findfont("DejaVu Sans Mono"), 16)
        self.label = self.runs[0][1].scenario.name
        self.artists: List[Dict[str, Any]] = []
        for k, (name, r) in enumerate(self.runs):
            bottom = head * (n - 1 - k) / n
            h = head / n
            ax3 = self.fig.add_axes((-0.03, bottom, 0.64, h), projection="3d")
            ax2 = self.fig.add_axes((0.62, bottom + 0.12 * h, 0.35, 0.76 * h))
            _draw_3d_view(ax3, f"{label_of(name)}: 3D view{scale}", r.scenario.goal, lo, hi, depth)
            _draw_top_view(ax2, f"top view (x goal, o reference){scale}", r.scenario.goal, lo, hi)
            self.artists.append(_moving_artists(ax3, ax2))
        self.canvas.draw()
        self.background = self.canvas.copy_from_bbox(self.fig.bbox)
        self.width, self.height = (int(v) for v in self.canvas.get_width_height())

    def _extent(self) -> Tuple[np.ndarray, np.ndarray, float]:
        """The x-y box of every point and goal (0.3 m margin) and the depth below the rail."""
        allp = np.concatenate([np.concatenate(p) for p in self.points])
        goals = np.array([r.scenario.goal for _, r in self.runs])
        lo = np.minimum(allp[:, :2].min(axis=0), goals.min(axis=0)) - 0.3
        hi = np.maximum(allp[:, :2].max(axis=0), goals.max(axis=0)) + 0.3
        return lo, hi, float(-allp[:, 2].min()) + 0.2

    def frame(self, t: float) -> np.ndarray:
        """The RGBA pixels of the scene at simulated time ``t``, shape (height, width, 4)."""
        from PIL import Image, ImageDraw

        self.canvas.restore_region(self.background)
        for (name, r), (tr, hk, pl), a in zip(self.runs, self.points, self.artists):
            tt = r.time
            i = min(int(np.searchsorted(tt, t, side="right")) - 1, len(tt) - 1)
            i = max(i, 0)
            j0 = int(np.searchsorted(tt, tt[i] - self.trail))
            step = max(1, (i - j0) // 400)  # a trail of at most ~400 points
            tail = pl[j0:i + 1:step]
            ref = r.reference[i]
            cable = np.array([tr[i], hk[i], pl[i]])
            a["trail3"].set_data_3d(tail[:, 0], tail[:, 1], tail[:, 2])
            a["cable3"].set_data_3d(cable[:, 0], cable[:, 1], cable[:, 2])
            a["ref3"].set_data_3d([ref[0]], [ref[1]], [0.0])
            a["trolley3"].set_data_3d([tr[i, 0]], [tr[i, 1]], [0.0])
            a["hook3"].set_data_3d([hk[i, 0]], [hk[i, 1]], [hk[i, 2]])
            a["load3"].set_data_3d([pl[i, 0]], [pl[i, 1]], [pl[i, 2]])
            a["trail2"].set_data(tail[:, 0], tail[:, 1])
            a["cable2"].set_data(cable[:, 0], cable[:, 1])
            a["ref2"].set_data([ref[0]], [ref[1]])
            a["trolley2"].set_data([tr[i, 0]], [tr[i, 1]])
            a["hook2"].set_data([hk[i, 0]], [hk[i, 1]])
            a["load2"].set_data([pl[i, 0]], [pl[i, 1]])
            for art in a.values():
                art.axes.draw_artist(art)
        # RGBA as the canvas holds it (no copy); the encoders take RGBA.
        img = Image.frombuffer("RGBA", (self.width, self.height), self.canvas.buffer_rgba(), "raw", "RGBA", 0, 1)
        ImageDraw.Draw(img).text((self.width // 2, int(_DPI * _TOP_IN) // 2), f"{self.label}   t = {t:6.2f} s",
                                 fill=(0, 0, 0, 255), font=self.font, anchor="mm")
        return np.asarray(img)



def _draw_3d_view(ax3: Any, title: str, g: np.ndarray, lo: np.ndarray, hi: np.ndarray, depth: float) -> None:
    """The still parts of a run's 3D view: limits, labels, the goal and its plumb line."""
    ax3.set_xlim(lo[0], hi[0])
    ax3.set_ylim(lo[1], hi[1])
    ax3.set_zlim(-depth, 0.15)
    ax3.set_box_aspect((hi[0] - lo[0], hi[1] - lo[1], depth + 0.15), zoom=1.2)
    ax3.view_init(elev=22, azim=-60)
    ax3.set_xlabel("x [m]", labelpad=-6, fontsize=8)
    ax3.set_ylabel("y [m]", labelpad=-6, fontsize=8)
    ax3.set_zlabel("z [m]", labelpad=-8, fontsize=8)
    ax3.tick_params(labelsize=6, pad=-2)
    ax3.text2D(0.06, 0.92, title, transform=ax3.transAxes, fontsize=9)
    ax3.plot([g[0]], [g[1]], [0.0], marker="x", color="C3", markersize=8, linestyle="none")
    ax3.plot([g[0], g[0]], [g[1], g[1]], [0.0, -depth], color="C3", linestyle=":", linewidth=0.8)


def _draw_top_view(ax2: Any, title: str, g: np.ndarray, lo: np.ndarray, hi: np.ndarray) -> None:
    """The still parts of a run's top view: limits, grid, labels and the goal."""
    ax2.set_xlim(lo[0], hi[0])
    ax2.set_ylim(lo[1], hi[1])
    ax2.set_aspect("equal")
    ax2.grid(True, alpha=0.3)
    ax2.tick_params(labelsize=7)
    ax2.set_xlabel("x [m]", fontsize=8)
    ax2.set_ylabel("y [m]", fontsize=8)
    ax2.set_title(title, fontsize=9)
    ax2.plot([g[0]], [g[1]], marker="x", color="C3", markersize=9, linestyle="none")


def _moving_artists(ax3: Any, ax2: Any) -> Dict[str, Any]:
    """The animated lines and markers of one run, in both views (empty until a frame sets them)."""
    a: Dict[str, Any] = {}
    a["trail3"], = ax3.plot([], [], [], color="C1", linewidth=0.8, alpha=0.8, animated=True)
    a["cable3"], = ax3.plot([], [], [], color="0.3", linewidth=1.2, animated=True)
    a["ref3"], = ax3.plot([], [], [], marker="o", markersize=7, markerfacecolor="none", color="C2",
                          linestyle="none", animated=True)
    a["trolley3"], = ax3.plot([], [], [], marker="s", markersize=8, color="k", linestyle="none", animated=True)
    a["hook3"], = ax3.plot([], [], [], marker="o", markersize=4, color="C0", linestyle="none", animated=True)
    a["load3"], = ax3.plot([], [], [], marker="o", markersize=9, color="C1", linestyle="none", animated=True)
    a["trail2"], = ax2.plot([], [], color="C1", linewidth=0.8, alpha=0.8, animated=True)
    a["cable2"], = ax2.plot([], [], color="0.3", linewidth=1.2, animated=True)
    a["ref2"], = ax2.plot([], [], marker="o", markersize=8, markerfacecolor="none", color="C2",
                          linestyle="none", animated=True)
    a["trolley2"], = ax2.plot([], [], marker="s", markersize=8, color="k", linestyle="none", animated=True)
    a["hook2"], = ax2.plot([], [], marker="o", markersize=4, color="C0", linestyle="none", animated=True)
    a["load2"], = ax2.plot([], [], marker="o", markersize=8, color="C1", linestyle="none", animated=True)
    return a

def animate_results(results: Mapping[str, Run], path: PathLike, fps: float = 15.0, speed: float = 1.0,
                    trail: float = 8.0, swing_scale: float = 1.0, max_controllers: int = 6) -> float:
    """Write an animation of one or more runs of the same scenario, side by side.

    Parameters
    ----------
    results : mapping of str to SimulationResult
        Runs by controller name, one row each (at most ``max_controllers``).
    path : str or os.PathLike
        ``.mp4`` (needs imageio-ffmpeg) or ``.gif`` (needs Pillow); its folder must exist.
    fps : float, optional
        Frames per second of the video (default 15; a GIF plays at most 50).
    speed : float, optional
        Simulated seconds per second of video (default 1: real time).
    trail : float, optional
        Length of the payload's trail [s] (default 8).
    swing_scale : float, optional
        Magnifies the swing angles drawn (default 1: true scale); the titles say so.
    max_controllers : int, optional
        The most rows one video holds (default 6).

    Returns
    -------
    float
        Wall-clock seconds the rendering took.

    Raises
    ------
    AnimationError
        An unknown suffix, a missing folder, no encoder (imageio-ffmpeg or its ffmpeg binary
        for MP4, Pillow for GIF), or too many controllers; nothing is written.
    ValueError
        For fps, speed, trail or swing_scale not > 0, or no runs.
    """
    dest, suffix = _check_destination(path)
    _check_animation_arguments(results, dest, fps, speed, trail, swing_scale, max_controllers)
    encoder = _ffmpeg() if suffix == ".mp4" else _pillow()
    t0 = time.perf_counter()
    scene = _Scene(results, float(trail), float(swing_scale))
    t_end = max(float(r.time[-1]) for r in results.values())
    times = np.arange(0.0, t_end + 1e-9, speed / fps)
    fd, tmp = tempfile.mkstemp(prefix=".tmp-", suffix=suffix, dir=os.path.dirname(os.path.abspath(dest)))
    os.close(fd)
    try:
        if suffix == ".mp4":
            _write_mp4(encoder, tmp, scene, times, fps)
        else:
            _write_gif(encoder, tmp, scene, times, fps)
        os.chmod(tmp, 0o666 & ~current_umask())
        os.replace(tmp, dest)
    except BaseException:
        if os.path.exists(tmp):
            os.unlink(tmp)
        raise
    return time.perf_counter() - t0


def _check_animation_arguments(results: Mapping[str, Run], dest: str, fps: float, speed: float, trail: float,
                               swing_scale: float, max_controllers: int) -> None:
    for name, v in (("fps", fps), ("speed", speed), ("trail", trail), ("swing_scale", swing_scale)):
        if not (isinstance(v, (int, float)) and np.isfinite(v) and v > 0):
            raise ValueError(f"animate: {name} must be > 0 and finite, got {v!r}")
    if not results:
        raise ValueError("animate: no runs to draw")
    if len(results) > max_controllers:
        raise AnimationError(f"cannot write {dest}: {len(results)} controllers, at most {max_controllers} per video")


def _write_mp4(encoder: Any, tmp: str, scene: _Scene, times: np.ndarray, fps: float) -> None:
    """Encode the frames at ``times`` with imageio-ffmpeg's H.264 writer."""
    writer = encoder.write_frames(tmp, (scene.width, scene.height), pix_fmt_in="rgba", fps=float(fps),
                                  codec="libx264", quality=6, macro_block_size=16, ffmpeg_log_level="error",
                                  output_params=["-preset", "veryfast"])
    writer.send(None)
    try:
        for t in times:
            writer.send(scene.frame(float(t)))
    finally:
        writer.close()


def _write_gif(encoder: Any, tmp: str, scene: _Scene, times: np.ndarray, fps: float) -> None:
    """Quantise the frames at ``times`` to 64 colours and save them as a looping GIF with Pillow."""
    frames = [encoder.fromarray(scene.frame(float(t))).convert("RGB").quantize(colors=64, method=2)
              for t in times]
    frames[0].save(tmp, save_all=True, append_images=frames[1:], duration=max(20, int(round(1000 / fps))),
                   loop=0, optimize=False)
