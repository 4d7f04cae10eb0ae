"""A window drawn on its map: observed path, ground truth, every model's prediction, the others as
context."""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from typing import Any

import numpy as np

from tpsim.datasets.windows import Window
from tpsim.format.geometry import square_view
from tpsim.format.roadmap import RoadMap
from tpsim.format.tracks import CATEGORY_NAMES, category_of
from tpsim.models.predictors.base import Prediction
from tpsim.viz.agents import draw_boxes, draw_context_tracks, drawn_heading
from tpsim.viz.axes import frame_axes
from tpsim.viz.maps import draw_map
from tpsim.viz.predictions import draw_ellipses, draw_paths
from tpsim.viz.style import CLASS_COLOURS, CONTEXT_COLOUR, model_style


def draw_window(
    ax: Any,
    w: Window,
    shown: Sequence[int] | np.ndarray,
    predictions: Mapping[str, Prediction],
    road: RoadMap | None = None,
    ellipses: bool = True,
    margin: float = 5.0,
    signals: list[str] | None = None,
) -> None:
    """Draw window ``w`` on ``ax``: the map (if any), every other agent's track in grey and
    every agent's box at the last observed frame; for the ``shown`` agents the observed path
    (solid, dots), ground truth (dashed) and each model's mean path (model's marker and line
    style) with its 1-sigma ellipses per step. Colours are the class colours; the view is a
    square around the shown agents and their predictions, at equal scale, with a scale bar.
    ``signals`` colours the map's traffic signals (their state at the last observed frame).
    """
    o = w.obs
    shown_idx = np.asarray(shown, dtype=np.int64)
    cats = category_of(w.object_type)
    if road is not None:
        draw_map(ax, road, signals=signals)
    others = np.setdiff1d(np.arange(len(w.object_id)), shown_idx)
    draw_context_tracks(ax, w.positions[others])
    now = w.present[:, o - 1]
    size = w.size if w.size is not None else np.zeros((len(w.object_id), 2))
    colours = [
        CLASS_COLOURS[int(c)] if i in set(shown_idx.tolist()) else CONTEXT_COLOUR
        for i, c in zip(np.nonzero(now)[0], cats[now], strict=True)
    ]
    draw_boxes(
        ax,
        w.positions[now, o - 1],
        _heading_now(w)[now],
        size[now, 0],
        size[now, 1],
        colours,
        zorder=5,
    )
    for a in shown_idx:
        c = CLASS_COLOURS[int(cats[a])]
        p = w.positions[a]
        ax.plot(p[:o, 0], p[:o, 1], color=c, lw=2, marker=".", ms=4, zorder=6)
        ax.plot(p[o - 1 :, 0], p[o - 1 :, 1], color=c, lw=1.5, ls="--", zorder=6)
    for k, pr in enumerate(predictions.values()):
        _, marker, ls = model_style(k)
        for a in shown_idx:
            c = CLASS_COLOURS[int(cats[a])]
            draw_paths(
                ax, w.positions[a : a + 1, o - 1], pr.mean[a : a + 1], c, marker, ls, zorder=7
            )
            if ellipses and pr.gaussian is not None:
                draw_ellipses(ax, pr.gaussian[a : a + 1], c)
    pts = [w.positions[shown_idx].reshape(-1, 2)] + [
        pr.mean[shown_idx].reshape(-1, 2) for pr in predictions.values()
    ]
    lo, hi = square_view(np.concatenate(pts), margin=margin)
    frame_axes(ax, lo, hi)


def _heading_now(w: Window) -> np.ndarray:
    """``[N]`` yaw [rad] to draw at the last observed frame (``drawn_heading`` of the observed
    path)."""
    return drawn_heading(w.positions[:, : w.obs], w.heading[:, w.obs - 1])


def legend_handles(models: Sequence[str], with_gaussian: bool = False) -> list[Any]:
    """Legend entries shared by every window figure: path styles, models, classes, context."""
    from matplotlib.lines import Line2D
    from matplotlib.patches import Patch

    hs: list[Any] = [
        Line2D([], [], color="k", lw=2, marker=".", label="observed"),
        Line2D([], [], color="k", ls="--", label="ground truth"),
    ]
    hs += [
        Line2D(
            [], [], color="k", ls=model_style(k)[2], marker=model_style(k)[1], mfc="none", label=m
        )
        for k, m in enumerate(models)
    ]
    if with_gaussian:
        hs.append(Patch(facecolor="k", alpha=0.15, label="1-sigma per step"))
    hs += [Line2D([], [], color=CLASS_COLOURS[c], lw=3, label=CATEGORY_NAMES[c]) for c in range(3)]
    hs.append(Line2D([], [], color=CONTEXT_COLOUR, label="other agents"))
    return hs


def case_figure(
    w: Window,
    agent: int,
    predictions: Mapping[str, Prediction],
    road: RoadMap | None,
    title: str,
    path: Any,
    size: float = 5.0,
    signals: list[str] | None = None,
) -> Any:
    """One agent's case as a PNG at ``path``: ``draw_window`` around it, a legend and ``title``."""
    from tpsim.viz.style import pyplot, save_png

    plt = pyplot()
    fig, ax = plt.subplots(figsize=(size, size + 0.9))
    draw_window(ax, w, [agent], predictions, road, signals=signals)
    gaussian = any(p.gaussian is not None for p in predictions.values())
    ax.legend(
        handles=legend_handles(list(predictions), gaussian),
        loc="upper center",
        bbox_to_anchor=(0.5, -0.01),
        ncol=4,
        fontsize=7,
        frameon=False,
    )
    ax.set_title(title, fontsize=8)
    fig.tight_layout()
    return save_png(fig, path)
