"""The traffic regime of a set of files: how much stands, how fast the rest moves, how often
agents meet. A sweep cell reports it, so that an error is read against the traffic it came from
(a jammed crossroad is easy to predict for the wrong reason).

- **Stopped vehicle frames**: a vehicle row (types 1, 2) whose speed, measured over a baseline of
  up to ``BASELINE_FRAMES`` frames either side (bridging gaps, shorter at a track's ends), is
  below ``STOPPED_SPEED``. The baseline makes the speed robust to position jitter.
- **Vehicle median moving speed**: the median of those speeds over the vehicle rows that move.
- **Close encounters per minute by class pair**: how often two agents of scored classes come
  within their class pair's radius (``tpsim.datasets.proximity.PAIR_RADIUS``): each onset (the
  pair is within the radius in a frame and was not in the frame before) counts once, per minute
  of recorded time (frames x 0.5 s). A track that breaks and restarts under a new id starts a new
  encounter.
- **Jammed**: more than ``JAMMED_SHARE`` of the vehicle frames are stopped.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import asdict, dataclass
from typing import Any

import numpy as np

from tpsim.datasets.proximity import SCORED_PAIRS, default_radius, pair_name
from tpsim.datasets.stats import MOVING_SPEED as STOPPED_SPEED  # [m/s] the one moving threshold
from tpsim.format.tracks import CATEGORY_NAMES, FRAME_DT, Category, Tracks, category_of

BASELINE_FRAMES = 2  # frames either side of a row over which its speed is measured (1 s each way)
JAMMED_SHARE = 0.5  # a cell is jammed when more than this share of vehicle frames is stopped
PAIRS = tuple(f"{a}-{b}" for a, b in SCORED_PAIRS)


@dataclass(frozen=True)
class Regime:
    """The regime of one cell (or any set of files); NaN where undefined (no vehicle)."""

    minutes: float  # [min] recorded time summed over the files
    vehicle_frames: int  # vehicle rows
    stopped_share: float  # share of vehicle rows that stand
    vehicle_moving_speed_median: float  # [m/s]
    encounters_per_minute: dict[str, float]  # PAIRS -> onsets per minute

    @property
    def jammed(self) -> bool:
        return bool(self.stopped_share > JAMMED_SHARE)

    def to_dict(self) -> dict[str, Any]:
        """JSON-ready (NaN becomes None), with ``jammed``."""
        d = asdict(self)
        d["jammed"] = self.jammed
        return {
            k: (None if isinstance(v, float) and not math.isfinite(v) else v) for k, v in d.items()
        }


def row_speeds(
    tracks: Tracks, baseline: int = BASELINE_FRAMES, frame_dt: float = FRAME_DT
) -> np.ndarray:
    """``[M]`` speed [m/s] of every row (in ``tracks``' row order) over up to ``baseline`` rows of
    its track either side; NaN for a track of one row."""
    order = np.lexsort((tracks.frame, tracks.object_id))
    oid = tracks.object_id[order]
    m = len(order)
    if m == 0:
        return np.zeros(0)
    pos = np.arange(m)
    new = np.r_[True, oid[1:] != oid[:-1]]
    first = np.maximum.accumulate(np.where(new, pos, 0))
    last_of = np.r_[np.nonzero(new)[0][1:] - 1, m - 1]
    last = last_of[np.cumsum(new) - 1]
    lo, hi = np.maximum(pos - baseline, first), np.minimum(pos + baseline, last)
    x, y, f = tracks.x[order], tracks.y[order], tracks.frame[order]
    dt = (f[hi] - f[lo]) * frame_dt
    with np.errstate(invalid="ignore", divide="ignore"):
        speed = np.where(dt > 0, np.hypot(x[hi] - x[lo], y[hi] - y[lo]) / dt, np.nan)
    out = np.empty(m)
    out[order] = speed
    return out


def encounter_counts(tracks: Tracks, radius: np.ndarray | None = None) -> dict[str, int]:
    """Onsets of close encounters per class pair (``PAIRS``) in one file."""
    radius = default_radius() if radius is None else radius
    counts = dict.fromkeys(PAIRS, 0)
    t = tracks.sorted()
    keep = category_of(t.object_type) != Category.OTHER
    t = t.select(keep)
    if len(t) == 0:
        return counts
    cat = category_of(t.object_type)
    bounds = np.asarray(np.searchsorted(t.frame, np.r_[t.frame[0] : t.frame[-1] + 2]))
    frames = np.arange(t.frame[0], t.frame[-1] + 1)
    before: set[tuple[int, int]] = set()
    n_cat = len(CATEGORY_NAMES)
    tally = np.zeros((n_cat, n_cat), dtype=np.int64)
    for k in range(len(frames)):
        lo, hi = int(bounds[k]), int(bounds[k + 1])
        now: set[tuple[int, int]] = set()
        if hi - lo > 1:
            xy = np.stack([t.x[lo:hi], t.y[lo:hi]], axis=1)
            c = cat[lo:hi]
            d = np.linalg.norm(xy[:, None] - xy[None], axis=-1)
            i, j = np.nonzero(np.triu(d < radius[c[:, None], c[None, :]], 1))
            ids = t.object_id[lo:hi]
            now = {(int(ids[a]), int(ids[b])) for a, b in zip(i, j, strict=True)}
            for a, b in zip(i, j, strict=True):
                if (int(ids[a]), int(ids[b])) not in before:
                    tally[c[a], c[b]] += 1
        before = now
    for ca in range(n_cat - 1):
        for cb in range(n_cat - 1):
            if tally[ca, cb]:
                counts[pair_name(ca, cb)] += int(tally[ca, cb])
    return counts


def traffic_regime(tracks_list: Sequence[Tracks]) -> Regime:
    """The regime over several files (one recording each: ids are per file)."""
    speeds: list[np.ndarray] = []
    counts, minutes = dict.fromkeys(PAIRS, 0), 0.0
    for t in tracks_list:
        if len(t) == 0:
            continue
        minutes += (int(t.frame.max()) - int(t.frame.min()) + 1) * FRAME_DT / 60.0
        veh = category_of(t.object_type) == Category.VEHICLE
        speeds.append(row_speeds(t)[veh])
        for k, n in encounter_counts(t).items():
            counts[k] += n
    v = np.concatenate(speeds) if speeds else np.zeros(0)
    v = v[np.isfinite(v)]
    moving = v[v >= STOPPED_SPEED]
    return Regime(
        minutes=minutes,
        vehicle_frames=int(len(v)),
        stopped_share=float((v < STOPPED_SPEED).mean()) if len(v) else math.nan,
        vehicle_moving_speed_median=float(np.median(moving)) if len(moving) else math.nan,
        encounters_per_minute={
            k: (c / minutes if minutes else math.nan) for k, c in counts.items()
        },
    )
