"""Agents: boxes with a heading mark, ids, and other agents' tracks as grey context."""

from __future__ import annotations

from collections.abc import Sequence
from typing import Any

import numpy as np

from tpsim.format.geometry import box_corners
from tpsim.viz.style import CONTEXT_COLOUR

MIN_BOX = (0.6, 0.6)  # [m] length, width drawn for agents logged without a size (5-column files)
MIN_CHORD = 1.0  # [m] a recent path at least this long gives the drawn heading


def drawn_heading(trail: np.ndarray, heading: np.ndarray) -> np.ndarray:
    """``[N]`` yaw [rad] to draw: the direction of each agent's recent path ``trail`` ``[N, T, 2]``
    (first to last finite point, last point = now) where it is at least ``MIN_CHORD`` long, else
    the logged ``heading`` ``[N]`` (NaN: 0).

    The real data's heading column does not follow the direction of motion (for vehicles moving
    over 6 m/s the median gap is about 78 degrees), so boxes drawn with it point across the road;
    the simulators' headings agree with the motion, so for them the choice changes nothing.
    """
    trail = np.asarray(trail, dtype=float)
    h = np.nan_to_num(np.asarray(heading, dtype=float))
    if trail.ndim != 3 or trail.shape[1] < 2 or len(trail) == 0:
        return h
    ok = np.isfinite(trail).all(axis=2)  # [N, T]
    first = np.argmax(ok, axis=1)
    last = trail.shape[1] - 1 - np.argmax(ok[:, ::-1], axis=1)
    rows = np.arange(len(trail))
    chord = trail[rows, last] - trail[rows, first]
    long_enough = ok.any(axis=1) & (np.hypot(chord[:, 0], chord[:, 1]) >= MIN_CHORD)
    return np.where(long_enough, np.arctan2(chord[:, 1], chord[:, 0]), h)


def box_arrays(
    xy: np.ndarray, heading: np.ndarray, length: np.ndarray, width: np.ndarray
) -> tuple[np.ndarray, np.ndarray]:
    """Box corners ``[N, 4, 2]`` and heading marks ``[N, 2, 2]`` (centre to front) [m].

    Missing headings (NaN) draw as 0 rad; sizes below ``MIN_BOX`` are raised to it so every
    agent stays visible.
    """
    h = np.nan_to_num(np.asarray(heading, dtype=float))
    length = np.maximum(np.nan_to_num(np.asarray(length, dtype=float)), MIN_BOX[0])
    width = np.maximum(np.nan_to_num(np.asarray(width, dtype=float)), MIN_BOX[1])
    corners = box_corners(xy, h, length, width)
    front = xy + (length / 2)[:, None] * np.stack([np.cos(h), np.sin(h)], axis=1)
    return corners, np.stack([xy, front], axis=1)


def draw_boxes(
    ax: Any,
    xy: np.ndarray,
    heading: np.ndarray,
    length: np.ndarray,
    width: np.ndarray,
    colours: Sequence[Any],
    zorder: float = 5.0,
    alpha: float = 0.85,
) -> tuple[Any, Any]:
    """Filled boxes and heading marks for ``N`` agents; returns the two collections (for clips)."""
    from matplotlib.collections import LineCollection, PolyCollection

    corners, marks = box_arrays(xy, heading, length, width)
    boxes = PolyCollection(
        list(corners),
        facecolors=list(colours),
        edgecolors="k",
        linewidths=0.5,
        alpha=alpha,
        zorder=zorder,
    )
    heads = LineCollection(list(marks), colors="k", linewidths=0.8, zorder=zorder + 0.1)
    ax.add_collection(boxes)
    ax.add_collection(heads)
    return boxes, heads


def update_boxes(
    boxes: Any,
    heads: Any,
    xy: np.ndarray,
    heading: np.ndarray,
    length: np.ndarray,
    width: np.ndarray,
    colours: Sequence[Any],
) -> None:
    """Move the collections of ``draw_boxes`` to a new frame's agents."""
    corners, marks = box_arrays(xy, heading, length, width)
    boxes.set_verts(list(corners))
    boxes.set_facecolors(list(colours))
    heads.set_segments(list(marks))


def draw_context_tracks(ax: Any, positions: np.ndarray, zorder: float = 2.0) -> Any:
    """Grey polylines of agents' positions ``[N, T, 2]`` [m] (NaN gaps split a track)."""
    from matplotlib.collections import LineCollection

    segs = []
    for p in positions:
        ok = np.isfinite(p).all(axis=1)
        # split at gaps so an agent that leaves and returns is not joined by a straight line
        for run in np.split(np.arange(len(p)), np.nonzero(np.diff(ok.astype(int)))[0] + 1):
            if ok[run[0]] and len(run) > 1:
                segs.append(p[run])
    lc = LineCollection(segs, colors=CONTEXT_COLOUR, linewidths=0.9, zorder=zorder)
    ax.add_collection(lc)
    return lc


def draw_ids(
    ax: Any, xy: np.ndarray, ids: Sequence[int] | np.ndarray, zorder: float = 7.0
) -> list[Any]:
    """Object ids as small labels just above each agent."""
    return [
        ax.annotate(
            str(int(i)),
            (float(x), float(y)),
            xytext=(0, 4),
            textcoords="offset points",
            fontsize=6,
            ha="center",
            zorder=zorder,
        )
        for (x, y), i in zip(xy, ids, strict=True)
    ]
