"""Clips: agents' boxes frame by frame on the map, with every model's prediction refreshed each
frame.

One drawing path for every source: a sequence of ``ClipFrame`` (built from a trajectory file
by ``frames_from_tracks`` or from a closed-loop episode) goes to ``write_clip``, which draws the
static map once and moves the agents' collections frame by frame. GIFs go through matplotlib's
Pillow writer; MP4 through its FFmpeg writer with the ``imageio-ffmpeg`` binary.
"""

from __future__ import annotations

from collections.abc import Callable, Mapping, Sequence
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np

from tpsim.config import Range
from tpsim.errors import TpsimError
from tpsim.format.geometry import square_view
from tpsim.format.outputs import atomic_output
from tpsim.format.roadmap import RoadMap
from tpsim.format.tracks import FRAME_DT, Tracks, category_of
from tpsim.models.predictors.base import Predictor
from tpsim.viz.style import CLASS_COLOURS, EGO_COLOUR, model_style

FORMATS = (".gif", ".mp4")
FPS_RANGE = Range(
    0.1, 100
)  # [1/s] a GIF frame lasts a whole number of 10 ms: 100 fps is the fastest
MP4_HINT = (
    "writing .mp4 needs an encoder: pip install 'tpsim[video]' (imageio-ffmpeg), or write a .gif"
)


@dataclass(frozen=True, eq=False)
class ClipFrame:
    """What one frame of a clip shows.

    ``xy`` ``[N, 2]`` [m], ``heading`` ``[N]`` [rad], ``length``/``width`` ``[N]`` [m],
    ``object_type``/``object_id`` ``[N]``; ``trail`` ``[N, T, 2]`` recent positions (NaN where
    absent); ``predictions[model]`` ``[N, P, 2]`` means (NaN rows: none); ``ego`` the index of
    the ego among the ``N`` (or -1); ``plan`` ``[K, 2]`` the ego's planned path, if any.
    """

    frame: int
    xy: np.ndarray
    heading: np.ndarray
    length: np.ndarray
    width: np.ndarray
    object_type: np.ndarray
    object_id: np.ndarray
    trail: np.ndarray
    predictions: Mapping[str, np.ndarray] = field(default_factory=dict)
    ego: int = -1
    plan: np.ndarray | None = None
    label: str = ""
    signals: list[str] | None = None  # colour of each of the road map's signals, if logged


def frames_from_tracks(
    tracks: Tracks,
    predictors: Mapping[str, Predictor],
    start: int | None = None,
    n: int | None = None,
    obs: int = 4,
    pred: int = 6,
    batch: int = 32,
    signals: Callable[[int], list[str] | None] | None = None,
) -> list[ClipFrame]:
    """Clip frames for frame ids ``start .. start + n - 1`` of ``tracks`` (default: all).

    Each frame's predictions come from the ``obs`` frames ending at it (agents present then
    are predicted ``pred`` steps ahead), so they are refreshed every frame. ``signals(frame)``
    gives the map's signal colours at a frame id.
    """
    from tpsim.datasets.windows import cut_windows

    if len(tracks) == 0:
        return []
    frames = tracks.frames
    start = int(frames[0]) if start is None else int(start)
    stop = int(frames[-1]) + 1 if n is None else start + int(n)
    wanted = frames[(frames >= start) & (frames < stop)]
    if len(wanted) == 0:
        raise TpsimError(
            f"{tracks.source}: no frame in {start}..{stop - 1} (frames {frames[0]}..{frames[-1]})"
        )
    # windows of obs frames + 1 (their last frame unused) ending at every wanted frame
    sub = tracks.select((tracks.frame >= start - obs + 1) & (tracks.frame < stop))
    pad = _pad_last_frame(sub)
    by_end: dict[int, Any] = {}
    for w in cut_windows(pad, obs, 1, stride=1, min_scored=0):
        by_end[w.start_frame + obs - 1] = w
    scenes = {f: by_end[f].scene() for f in wanted if f in by_end}
    keys = sorted(scenes)
    means: dict[str, dict[int, np.ndarray]] = {m: {} for m in predictors}
    for m, p in predictors.items():
        for lo in range(0, len(keys), batch):
            chunk = keys[lo : lo + batch]
            for f, pr in zip(chunk, p.predict_batch([scenes[f] for f in chunk], pred), strict=True):
                means[m][f] = pr.mean
    out = []
    for f in wanted:
        rows = np.nonzero(tracks.frame == f)[0]
        ids = tracks.object_id[rows]
        trail = np.full((len(rows), obs, 2), np.nan)
        preds = {m: np.full((len(rows), pred, 2), np.nan) for m in predictors}
        if f in scenes:
            sc = scenes[f]
            idx = np.searchsorted(sc.object_id, ids)  # every agent present at f is in its scene
            trail = sc.positions[idx]
            for m in predictors:
                preds[m] = means[m][f][idx]
        out.append(
            ClipFrame(
                frame=int(f),
                xy=tracks.positions[rows],
                heading=tracks.heading[rows],
                length=tracks.length[rows],
                width=tracks.width[rows],
                object_type=tracks.object_type[rows],
                object_id=ids,
                trail=trail,
                predictions=preds,
                label=f"{Path(tracks.source).name} frame {f} (t = {f * FRAME_DT:.1f} s)",
                signals=signals(int(f)) if signals is not None else None,
            )
        )
    return out


def _pad_last_frame(t: Tracks) -> Tracks:
    """``t`` plus a copy of its last frame one frame later, so ``cut_windows`` with ``pred=1``
    also ends a window at the real last frame (the copy is never predicted or drawn)."""
    last = t.frame == t.frame.max()
    extra = t.select(last)
    cols: dict[str, Any] = {**extra.columns(), "frame": extra.frame + 1}
    return Tracks.concat([t, Tracks.from_columns(**cols)], source=t.source)


def write_clip(
    frames: Sequence[ClipFrame],
    out: Path,
    road: RoadMap | None = None,
    fps: float = 2.0,
    ids: bool = False,
    title: str = "",
    size: float = 6.0,
    dpi: int = 100,
    view: tuple[np.ndarray, np.ndarray] | None = None,
    overwrite: bool = True,
) -> Path:
    """Animate ``frames`` into ``out`` (``.gif`` or ``.mp4``), written to a temporary name of this
    process and published whole (without ``overwrite``, only if ``out`` still does not exist).

    The view is a square around every agent of every frame (or ``view`` = (lower-left,
    upper-right) [m]), at equal scale with a scale bar; ``fps`` 2 is real time.
    """
    from matplotlib.animation import FFMpegWriter

    from tpsim.viz.agents import draw_boxes, drawn_heading, update_boxes
    from tpsim.viz.axes import frame_axes
    from tpsim.viz.maps import draw_map, draw_signals
    from tpsim.viz.predictions import path_xy
    from tpsim.viz.style import pyplot

    out = Path(out)
    if out.suffix not in FORMATS:
        raise TpsimError(f"{out}: unknown clip format {out.suffix!r} (use {' or '.join(FORMATS)})")
    if not frames:
        raise TpsimError(f"{out}: nothing to draw (no frame)")
    FPS_RANGE.check(fps, f"{out}: fps")
    if out.suffix == ".mp4":
        # matplotlib's stub says int; the writer passes fps on to ffmpeg's -r, which takes any rate
        writer = FFMpegWriter(fps=fps, codec="libx264", extra_args=["-pix_fmt", "yuv420p"])  # type: ignore[arg-type]
        _use_imageio_ffmpeg()
    else:
        writer = _gif_writer(fps)
    plt = pyplot()
    fig, ax = plt.subplots(figsize=(size, size))
    lights = None
    if road is not None:
        draw_map(ax, road, with_signals=False)
        lights = draw_signals(ax, road, frames[0].signals)
    if view is None:
        view = square_view(
            np.concatenate([f.xy for f in frames] + [f.trail.reshape(-1, 2) for f in frames]),
            margin=5.0,
        )
    frame_axes(ax, *view)
    boxes, heads = draw_boxes(
        ax, np.zeros((0, 2)), np.zeros(0), np.zeros(0), np.zeros(0), [], zorder=5
    )
    from matplotlib.collections import LineCollection

    trails = LineCollection([], linewidths=1.0, alpha=0.6, zorder=4)
    ax.add_collection(trails)
    models = list(frames[0].predictions)
    lines = {}
    for k, m in enumerate(models):
        colour, marker, ls = model_style(k)
        (lines[m],) = ax.plot(
            [],
            [],
            color=colour,
            ls=ls,
            lw=1.0,
            marker=marker,
            ms=2,
            mfc="none",
            zorder=4.8,
            label=f"{m} prediction",
        )
    has_plan = any(f.plan is not None for f in frames)
    (plan,) = ax.plot(
        [],
        [],
        color=EGO_COLOUR,
        lw=2.5,
        alpha=0.7,
        zorder=4.5,
        label="ego plan" if has_plan else None,
    )
    # a dot at every centre keeps pedestrians visible when a whole junction is in view
    dots = ax.scatter(np.zeros(0), np.zeros(0), s=5, zorder=5.5, linewidths=0)
    if models or has_plan:
        ax.legend(loc="upper right", fontsize=7, framealpha=0.8)
    text = ax.text(
        0.01,
        0.99,
        "",
        transform=ax.transAxes,
        va="top",
        fontsize=8,
        bbox={"facecolor": "white", "alpha": 0.8, "lw": 0},
    )
    if title:
        ax.set_title(title, fontsize=9)
    labels: list[Any] = []
    fig.tight_layout()
    out.parent.mkdir(parents=True, exist_ok=True)
    try:
        with (
            atomic_output(out, suffix=out.suffix, overwrite=overwrite) as tmp,
            writer.saving(fig, str(tmp), dpi),
        ):
            for f in frames:
                colours = [CLASS_COLOURS[int(c)] for c in category_of(f.object_type)]
                if 0 <= f.ego < len(colours):
                    colours[f.ego] = EGO_COLOUR
                update_boxes(
                    boxes,
                    heads,
                    f.xy,
                    drawn_heading(f.trail, f.heading),
                    f.length,
                    f.width,
                    colours,
                )
                dots.set_offsets(f.xy)
                dots.set_facecolors(colours)
                trails.set_segments([t[np.isfinite(t).all(axis=1)] for t in f.trail])
                trails.set_colors(colours)
                for m in models:
                    p = f.predictions[m]
                    lines[m].set_data(*path_xy(f.xy, p) if len(p) else ([], []))
                plan.set_data(*(f.plan.T if f.plan is not None else ([], [])))
                text.set_text(f.label)
                if lights is not None and f.signals is not None:
                    lights.set_facecolors(f.signals)
                for lab in labels:
                    lab.remove()
                labels = _id_labels(ax, f) if ids else []
                writer.grab_frame()
    finally:
        plt.close(fig)
    return out


def _gif_writer(fps: float) -> Any:
    """matplotlib's Pillow writer with one palette for the whole clip.

    The stock writer lets Pillow pick an adaptive palette per frame (about half of the clip's
    time) and the palette, hence the colours, may change between frames; here the palette is
    taken once from a sample of the frames and every frame is mapped to it without dithering
    (the figures are flat colours), which is faster, steadier and deterministic.
    """
    from matplotlib.animation import PillowWriter
    from PIL import Image

    class SharedPaletteWriter(PillowWriter):
        _frames: list[Any]  # PillowWriter's own list of frames, made in its setup()

        def grab_frame(self, **savefig_kwargs: Any) -> None:
            canvas: Any = (
                self.fig.canvas
            )  # an Agg canvas (savefig's); the base class declares no buffer_rgba
            canvas.draw()
            buf = canvas.buffer_rgba()
            self._frames.append(
                Image.frombuffer("RGBA", (buf.shape[1], buf.shape[0]), bytes(buf)).convert("RGB")
            )

        def finish(self) -> None:
            frames = self._frames
            sample = frames[:: max(1, len(frames) // 8)]
            w, h = sample[0].size
            sheet = Image.new("RGB", (w, h * len(sample)))
            for i, im in enumerate(sample):
                sheet.paste(im, (0, i * h))
            palette = sheet.quantize(colors=255, method=Image.Quantize.FASTOCTREE)
            out = [im.quantize(palette=palette, dither=Image.Dither.NONE) for im in frames]
            out[0].save(
                self.outfile,
                save_all=True,
                append_images=out[1:],
                duration=int(1000 / self.fps),
                loop=0,
                optimize=False,
            )

    return SharedPaletteWriter(fps=fps)  # type: ignore[arg-type]  # the stub says int; Pillow's frame duration is 1000 / fps


def _id_labels(ax: Any, f: ClipFrame) -> list[Any]:
    from tpsim.viz.agents import draw_ids

    return draw_ids(ax, f.xy, f.object_id)


def _use_imageio_ffmpeg() -> None:
    """Point matplotlib at the ffmpeg binary of ``imageio-ffmpeg``, or fail with a one-line hint."""
    import matplotlib

    try:
        import imageio_ffmpeg
    except ImportError:
        raise TpsimError(MP4_HINT) from None
    matplotlib.rcParams["animation.ffmpeg_path"] = imageio_ffmpeg.get_ffmpeg_exe()
