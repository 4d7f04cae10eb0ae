"""The structure function of positions: how the k-frame second difference grows with the lag k.

For a track sampled every ``FRAME_DT`` seconds, the lag-k second difference is

    D_k(t) = p(t + k) - 2 p(t) + p(t - k)        [m]  (2-D; rows t - k, t, t + k of one track)

(at k = 1 it is the constant-velocity one-step error). It separates the two things a predictor
meets in recorded tracks: *sensor noise* and *manoeuvring*. White position noise of std s per
axis gives E|D_k|^2 = 12 s^2 at every lag (flat in k; correlated noise rises to that level within
a few lags), while a change of velocity builds up: constant acceleration a gives |D_k| = a (k dt)^2,
a random (white) acceleration E|D_k|^2 ~ k^3. First differences are no use for this: they are
dominated by the speed times the lag.

``structure_function`` gives per class (vehicle, pedestrian, bicycle) the samples of |D_k| for
lags 1..6 frames; ``StructureFunction.quantile`` and ``.mean_square`` summarise them, and
``noise_floor`` splits the mean square into a flat part (what a sensor may account for) and a
part that grows as k^3 (what the behaviour must account for).
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np

from tpsim.format.tracks import Tracks, category_of

LAGS = (1, 2, 3, 4, 5, 6)  # [frames] 0.5 s to 3 s
CLASSES = ("vehicle", "pedestrian", "bicycle")  # Category values 0, 1, 2
GROWTH_POWER = 3.0  # E|D_k|^2 of a random-acceleration path grows as k^3


def _by_track(t: Tracks) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
    order = np.lexsort((t.frame, t.object_id))
    return t.object_id[order], t.frame[order], np.stack([t.x[order], t.y[order]], axis=1), category_of(t.object_type[order])


def lag_second_differences(t: Tracks, lag: int) -> tuple[np.ndarray, np.ndarray]:
    """``(|D_lag| [n] in metres, category [n])`` over every row t of one file whose track has rows
    at frames t - lag and t + lag (gaps in between are allowed: the frames, not the rows, count)."""
    if lag < 1:
        raise ValueError(f"lag must be >= 1, not {lag}")
    oid, frame, pos, cat = _by_track(t)
    if len(oid) == 0:
        return np.zeros(0), np.zeros(0, dtype=np.int64)
    # row of (object, frame) by a sorted key, so that t +- lag is found even across gaps
    key = oid * (int(frame.max()) + 2 * lag + 2) + frame
    want_lo, want_hi = key - lag, key + lag
    lo = np.searchsorted(key, want_lo)
    hi = np.searchsorted(key, want_hi)
    lo_ok = (lo < len(key)) & (key[np.minimum(lo, len(key) - 1)] == want_lo)
    hi_ok = (hi < len(key)) & (key[np.minimum(hi, len(key) - 1)] == want_hi)
    ok = lo_ok & hi_ok
    i = np.flatnonzero(ok)
    d = pos[hi[i]] - 2 * pos[i] + pos[lo[i]]
    return np.hypot(d[:, 0], d[:, 1]), cat[i]


@dataclass(frozen=True)
class StructureFunction:
    """Per class and lag the samples of |D_k| [m] (``samples[cls][j]`` for lag ``lags[j]``)."""

    lags: tuple[int, ...]
    samples: dict[str, list[np.ndarray]]

    def quantile(self, cls: str, q: float) -> np.ndarray:
        """``[len(lags)]`` the ``q``-th percentile of |D_k| [m] per lag (NaN where no sample)."""
        return np.array([np.percentile(s, q) if len(s) else np.nan for s in self.samples[cls]])

    def mean_square(self, cls: str, clip: float = 99.0) -> np.ndarray:
        """``[len(lags)]`` E|D_k|^2 [m^2] per lag, over the samples up to their ``clip``-th
        percentile (a few metre-sized jumps of a real track would dominate the mean)."""
        out = []
        for s in self.samples[cls]:
            if not len(s):
                out.append(np.nan)
                continue
            lim = np.percentile(s, clip)
            out.append(float(np.mean(np.minimum(s, lim) ** 2)))
        return np.array(out)

    def count(self, cls: str) -> np.ndarray:
        """``[len(lags)]`` samples per lag."""
        return np.array([len(s) for s in self.samples[cls]])


def structure_function(tracks_list: Sequence[Tracks], lags: Sequence[int] = LAGS) -> StructureFunction:
    """The structure function over several files (each file's ids are its own tracks)."""
    lags = tuple(int(k) for k in lags)
    parts: dict[str, list[list[np.ndarray]]] = {c: [[] for _ in lags] for c in CLASSES}
    for t in tracks_list:
        if len(t) == 0:
            continue
        for j, k in enumerate(lags):
            v, c = lag_second_differences(t, k)
            for ci, name in enumerate(CLASSES):
                parts[name][j].append(v[c == ci])
    return StructureFunction(
        lags=lags, samples={c: [np.concatenate(p) if p else np.zeros(0) for p in parts[c]] for c in CLASSES}
    )


def noise_floor(lags: Sequence[int], mean_square: np.ndarray, power: float = GROWTH_POWER) -> tuple[float, float]:
    """``(flat [m^2], growth [m^2])``: the least-squares fit ``E|D_k|^2 = flat + growth * k^power``
    over ``lags``, both parts non-negative. ``flat / 12`` is the variance per axis of white
    position noise that would explain the flat part; the rest is manoeuvring."""
    k = np.asarray(lags, dtype=np.float64)
    y = np.asarray(mean_square, dtype=np.float64)
    ok = np.isfinite(y)
    if ok.sum() < 2:
        return float("nan"), float("nan")
    a = np.stack([np.ones(ok.sum()), k[ok] ** power], axis=1)
    (flat, growth), *_ = np.linalg.lstsq(a, y[ok], rcond=None)
    if flat < 0:  # all growth: refit through the origin
        flat, growth = 0.0, float(np.dot(a[:, 1], y[ok]) / np.dot(a[:, 1], a[:, 1]))
    elif growth < 0:  # all flat
        flat, growth = float(np.mean(y[ok])), 0.0
    return float(flat), float(growth)
