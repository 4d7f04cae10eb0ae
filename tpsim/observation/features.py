"""Measurements the calibration fits and reports: smoothed paths, second differences, CV errors.

All functions take ``Tracks`` of one file (object ids are tracks within it) and return numpy
arrays; positions in metres, frames at ``FPS``.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from tpsim.format.tracks import FRAME_DT, Tracks, category_of
from tpsim.observation.layout import TrackLayout, velocity

SMOOTH_WINDOW = 5  # [frames] (2 s): long enough to average out jitter, short enough to keep turns
MOVING = 0.5  # [m/s] a smoothed speed below this counts as standing


def centroid_range(tracks: Tracks) -> np.ndarray:
    """``[M]`` distance [m] of each row from the mean position of all agents in its frame.

    The real data does not log its recording car; the centroid of what it saw stands in for it.
    """
    frames, inv = np.unique(tracks.frame, return_inverse=True)
    n = np.bincount(inv, minlength=len(frames)).astype(np.float64)
    cx = np.bincount(inv, tracks.x, minlength=len(frames)) / n
    cy = np.bincount(inv, tracks.y, minlength=len(frames)) / n
    return np.hypot(tracks.x - cx[inv], tracks.y - cy[inv])


def _running(v: np.ndarray, lay: TrackLayout, window: int, stat: str) -> np.ndarray:
    """A centred running median or mean over ``window`` rows of each track (shrinking at its
    ends)."""
    m = len(v)
    half = window // 2
    pos = np.arange(m)
    first = np.maximum.accumulate(np.where(lay.start, pos, 0))
    end = np.ones(m, dtype=bool)
    end[:-1] = lay.start[1:]
    last = np.minimum.accumulate(np.where(end, pos, m - 1)[::-1])[::-1]
    reach = np.minimum(
        np.minimum(pos - first, last - pos), half
    )  # symmetric, so turns are not shifted
    offsets = np.arange(-half, half + 1)
    idx = np.clip(pos[:, None] + offsets[None, :], 0, max(m - 1, 0))
    vals = v[idx]
    use = np.abs(offsets)[None, :] <= reach[:, None]
    vals = np.where(use, vals, np.nan)
    return np.nanmedian(vals, axis=1) if stat == "median" else np.nanmean(vals, axis=1)


def smooth(tracks: Tracks, window: int = SMOOTH_WINDOW) -> Tracks:
    """A stand-in for the true paths: per track a running median then a running mean of x, y.

    The heading becomes the direction of the smoothed motion where the smoothed speed is at least
    ``MOVING``, else stays as recorded. Rows and order are those of ``tracks`` (row-aligned).
    """
    if len(tracks) == 0:
        return tracks
    lay = TrackLayout.of(tracks)
    t = tracks.select(lay.order)
    x = _running(_running(t.x, lay, window, "median"), lay, window, "mean")
    y = _running(_running(t.y, lay, window, "median"), lay, window, "mean")
    vx, vy = velocity(x, t.frame, lay), velocity(y, t.frame, lay)
    moving = np.hypot(vx, vy) / FRAME_DT >= MOVING
    heading = np.where(moving, np.arctan2(vy, vx), t.heading)
    out = Tracks.from_columns(
        **{**t.columns(), "x": x, "y": y, "heading": heading}, source=tracks.source, sort=False
    )
    back = np.empty_like(lay.order)
    back[lay.order] = np.arange(len(back))
    return out.select(back)


@dataclass(frozen=True)
class SecondDifferences:
    """One entry per run of three consecutive frames of one track, all ``[K]``.

    ``along`` / ``across`` [m]: the observed x_{t+1} - 2 x_t + x_{t-1} (= the constant-velocity
    one-step error) in the frame of the reference heading at t; ``speed`` [m/s] and ``range`` [m]
    of the reference at t; ``track`` numbers the tracks so that lags stay within a track.
    """

    category: np.ndarray
    along: np.ndarray
    across: np.ndarray
    speed: np.ndarray
    range: np.ndarray
    track: np.ndarray
    frame: np.ndarray


def second_differences(
    observed: Tracks, reference: Tracks, ranges: np.ndarray
) -> SecondDifferences:
    """Second differences of ``observed`` in the frame of the row-aligned ``reference`` tracks."""
    lay = TrackLayout.of(observed)
    o, r, rg = (
        observed.select(lay.order),
        reference.select(lay.order),
        np.asarray(ranges)[lay.order],
    )
    same = ~lay.start[1:-1] & ~lay.start[2:] if len(o) >= 3 else np.zeros(0, dtype=bool)
    ok = same & (lay.gap[1:-1] == 1) & (lay.gap[2:] == 1)
    mid = np.flatnonzero(ok) + 1
    dx = o.x[mid + 1] - 2 * o.x[mid] + o.x[mid - 1]
    dy = o.y[mid + 1] - 2 * o.y[mid] + o.y[mid - 1]
    c, s = np.cos(r.heading[mid]), np.sin(r.heading[mid])
    speed = np.hypot(r.x[mid + 1] - r.x[mid - 1], r.y[mid + 1] - r.y[mid - 1]) / (2 * FRAME_DT)
    return SecondDifferences(
        category=category_of(o.object_type[mid]),
        along=c * dx + s * dy,
        across=-s * dx + c * dy,
        speed=speed,
        range=rg[mid],
        track=np.cumsum(lay.start)[mid],
        frame=o.frame[mid],
    )


def cv_one_step(tracks: Tracks) -> tuple[np.ndarray, np.ndarray]:
    """``(category [K], error [K] m)``: |x_{t+1} - (2 x_t - x_{t-1})| over consecutive-frame
    triples."""
    d = second_differences(tracks, tracks, np.zeros(len(tracks)))
    return d.category, np.hypot(d.along, d.across)


@dataclass(frozen=True)
class Residuals:
    """Per row (in track order, all ``[M]``) the offset of ``tracks`` from ``smooth(tracks)``, along
    and across the smoothed heading [m]; ``track`` / ``frame`` locate rows for lags."""

    category: np.ndarray
    along: np.ndarray
    across: np.ndarray
    track: np.ndarray
    frame: np.ndarray


def residuals(tracks: Tracks) -> Residuals:
    """What smoothing removes from ``tracks``: the fast part of its noise (and of its motion)."""
    lay = TrackLayout.of(tracks)
    s = smooth(tracks).select(lay.order)
    t = tracks.select(lay.order)
    dx, dy = t.x - s.x, t.y - s.y
    c, n = np.cos(s.heading), np.sin(s.heading)
    return Residuals(
        category=category_of(t.object_type),
        along=c * dx + n * dy,
        across=-n * dx + c * dy,
        track=np.cumsum(lay.start),
        frame=t.frame,
    )
