"""The structure function of positions: how the second difference of a track grows with the lag.

For one object at frame t and a lag of L frames the second difference is

    D2_L(t) = p(t + L) - 2 p(t) + p(t - L)    [m]

i.e. the miss of a constant-velocity guess whose velocity is measured over the same L frames
(p(t) + (p(t) - p(t - L)) against p(t + L)). Its mean square over objects and frames, per lag,
is the (second-order) structure function ``S(L) = E|D2_L|^2`` [m^2]:

- white sensor noise of variance s^2 per axis gives ``S(L) = 12 s^2`` at every lag (three
  independent draws with weights 1, -2, 1, on two axes): flat in the lag;
- a constant acceleration a gives ``|D2_L| = a (L dt)^2``, so ``S`` grows as L^4; a velocity that
  wanders as a random walk (manoeuvring) gives L^3;
- noise correlated over a few frames rises at small lags and flattens beyond its correlation time.

So the shape of ``S`` over lags 1-6 separates sensor noise (the floor) from manoeuvring (the
growth), which a one-step statistic (``D2_1`` is the CV one-step error of
``tpsim.datasets.realism``) cannot. ``growth`` sums the shape up in one number: the log-log slope
from the first to the last lag (0 flat, 3-4 for manoeuvres).

The median of ``|D2_L|^2`` is given beside the mean: the real data's rare id switches and jumps
move the mean square by far more than the typical object's.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass
from typing import Any

import numpy as np

from tpsim.format.tracks import Tracks, category_of

LAGS = (1, 2, 3, 4, 5, 6)  # [frames]; 0.5 s to 3 s at 2 Hz
# [m^2] below this S is the files' 1 mm rounding of positions, not motion: no growth is measured
# from it
FLOOR = 1e-6
CLASSES = (
    "vehicle",
    "pedestrian",
    "bicycle",
)  # Category values 0, 1, 2 (as tpsim.datasets.realism)


def second_differences(tracks: Tracks, lag: int) -> tuple[np.ndarray, np.ndarray]:
    """``D2_lag`` of every (object, frame t) with rows at t - lag, t and t + lag (frames between
    may be missing): vectors ``[K, 2]`` [m] and the object's category ``[K]``."""
    if lag < 1:
        raise ValueError(f"lag must be at least 1 frame, not {lag}")
    if len(tracks) == 0:
        return np.zeros((0, 2)), np.zeros(0, dtype=np.int64)
    _, rank = np.unique(tracks.object_id, return_inverse=True)
    f0 = int(tracks.frame.min())
    span = int(tracks.frame.max()) - f0 + 2 * lag + 1  # room for the probes t +- lag
    key = rank.astype(np.int64) * span + (tracks.frame - f0 + lag)
    order = np.argsort(key, kind="stable")
    skey = key[order]

    def find(k: np.ndarray) -> np.ndarray:
        """Row (in ``order``) holding key ``k``, or -1."""
        i = np.minimum(np.searchsorted(skey, k), len(skey) - 1)
        return np.where(skey[i] == k, i, -1)

    ahead, behind = find(skey + lag), find(skey - lag)
    ok = (ahead >= 0) & (behind >= 0)
    pos = np.stack([tracks.x[order], tracks.y[order]], axis=1)
    d2 = pos[ahead[ok]] - 2.0 * pos[ok] + pos[behind[ok]]
    return d2, category_of(tracks.object_type[order][ok])


def d2_samples(
    tracks_list: Sequence[Tracks], lags: Sequence[int] = LAGS
) -> dict[int, dict[str, np.ndarray]]:
    """``|D2_lag|`` [m] per lag and class over several files (each file's ids are its own
    objects)."""
    out: dict[int, dict[str, np.ndarray]] = {}
    for lag in lags:
        parts = [second_differences(t, lag) for t in tracks_list]
        mag = (
            np.concatenate([np.hypot(d[:, 0], d[:, 1]) for d, _ in parts]) if parts else np.zeros(0)
        )
        cat = np.concatenate([c for _, c in parts]) if parts else np.zeros(0, dtype=np.int64)
        out[lag] = {cls: mag[cat == k] for k, cls in enumerate(CLASSES)}
    return out


@dataclass(frozen=True)
class StructureFunction:
    """Per class, over ``lags``: mean and median of ``|D2_L|^2`` [m^2] and how many samples each
    has."""

    lags: tuple[int, ...]
    mean_square: dict[str, np.ndarray]  # class -> [len(lags)] m^2 (NaN without samples)
    median_square: dict[str, np.ndarray]  # class -> [len(lags)] m^2
    count: dict[str, np.ndarray]  # class -> [len(lags)] int

    def growth(self, cls: str, median: bool = False) -> float:
        """Log-log slope of S from the first to the last lag: 0 for white noise, 3-4 for
        manoeuvres."""
        return growth(self.lags, (self.median_square if median else self.mean_square)[cls])

    def to_dict(self) -> dict[str, Any]:
        """JSON-ready form (NaN as None)."""

        def clean(a: np.ndarray) -> list[float | None]:
            return [float(v) if np.isfinite(v) else None for v in a]

        def num(v: float) -> float | None:
            return v if math.isfinite(v) else None

        return {
            "lags": list(self.lags),
            "classes": {
                c: {
                    "mean_square": clean(self.mean_square[c]),
                    "median_square": clean(self.median_square[c]),
                    "count": [int(n) for n in self.count[c]],
                    "growth": num(self.growth(c)),
                    "growth_median": num(self.growth(c, median=True)),
                }
                for c in self.mean_square
            },
        }


def growth(lags: Sequence[int], s: Sequence[float] | np.ndarray) -> float:
    """Log-log slope of ``s`` [m^2] from the first lag to the last; NaN where ``s`` at the first lag
    is below ``FLOOR`` (the position rounding: standing or perfectly smooth agents) or not
    finite."""
    if len(lags) < 2 or not (s[0] >= FLOOR and s[-1] > 0):  # NaN fails both comparisons
        return float("nan")
    return math.log(s[-1] / s[0]) / math.log(lags[-1] / lags[0])


def structure_function(
    tracks_list: Sequence[Tracks], lags: Sequence[int] = LAGS
) -> StructureFunction:
    """The structure function of positions per class over ``lags`` (see the module's docstring)."""
    lags = tuple(int(v) for v in lags)
    samples = d2_samples(tracks_list, lags)
    mean_sq, median_sq, count = {}, {}, {}
    for cls in CLASSES:
        sq = [samples[lag][cls] ** 2 for lag in lags]
        mean_sq[cls] = np.array([float(np.mean(s)) if len(s) else np.nan for s in sq])
        median_sq[cls] = np.array([float(np.median(s)) if len(s) else np.nan for s in sq])
        count[cls] = np.array([len(s) for s in sq], dtype=np.int64)
    return StructureFunction(lags=lags, mean_square=mean_sq, median_square=median_sq, count=count)
