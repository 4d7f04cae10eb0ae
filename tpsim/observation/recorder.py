"""The recorder: where the sensor is in each frame, what lies within its range, what is occluded."""

from __future__ import annotations

import numpy as np

from tpsim.format.tracks import Category, Tracks, category_of
from tpsim.observation.config import RecorderConfig

_PAIR_BUDGET = 2_000_000  # agent pairs per occlusion chunk (bounds memory at high densities)


def recorder_path(
    tracks: Tracks, config: RecorderConfig, rng: np.random.Generator
) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Recorder position per row and the ego rows: ``(rx [M], ry [M], is_ego bool [M])`` [m].

    ``fixed``: ``config.position`` everywhere. ``moving``: the recorder rides one vehicle; at
    the first frame, whenever its vehicle's track ends and after ``config.ride`` frames, it
    takes a vehicle present then, drawn with probability proportional to the distance that
    vehicle drives during the next ride (a car that passes through, like ApolloScape's, not one
    parked in a queue for the whole run). Frames without any vehicle keep the last position.
    The ego vehicle's own rows are flagged (a recorder does not see itself).
    """
    m = len(tracks)
    is_ego = np.zeros(m, dtype=bool)
    if config.mode == "fixed" or m == 0:
        return np.full(m, config.position[0]), np.full(m, config.position[1]), is_ego
    frames = tracks.frames
    f0 = int(frames[0])
    veh = category_of(tracks.object_type) == Category.VEHICLE
    ids, inv = np.unique(tracks.object_id[veh], return_inverse=True)
    vf = tracks.frame[veh]
    # distance driven by each vehicle up to each of its rows, rows ordered by (vehicle, frame)
    vorder = np.lexsort((vf, inv))
    vx, vy, vi = tracks.x[veh][vorder], tracks.y[veh][vorder], inv[vorder]
    step = np.r_[0.0, np.hypot(np.diff(vx), np.diff(vy)) * (vi[1:] == vi[:-1])]
    driven = np.cumsum(step)
    start_row = np.searchsorted(vi, np.arange(len(ids)))
    end_row = np.r_[start_row[1:], len(vi)] - 1
    sorted_f = vf[vorder]
    ride = int(
        frames[-1] - f0 + 1 if config.ride is None else min(config.ride, frames[-1] - f0 + 1)
    )
    first = np.full(len(ids), np.iinfo(np.int64).max)
    last = np.full(len(ids), np.iinfo(np.int64).min)
    np.minimum.at(first, inv, vf)
    np.maximum.at(last, inv, vf)
    ego_of_frame = np.full(int(frames[-1]) - f0 + 1, -1, dtype=np.int64)  # index into ids
    t = f0
    while len(ids) and t <= frames[-1]:
        present = (first <= t) & (last >= t)
        if not present.any():
            later = first[first > t]
            if not len(later):
                break
            t = int(later.min())
            continue
        cand = np.flatnonzero(present)
        stop = np.minimum(last[cand], t + ride - 1)  # last frame of the ride on each candidate
        ahead = (
            np.array(
                [
                    driven[_row(sorted_f, start_row[c], end_row[c], e)]
                    - driven[_row(sorted_f, start_row[c], end_row[c], t)]
                    for c, e in zip(cand, stop, strict=True)
                ]
            )
            + 1e-3
        )  # [m] driven during the ride
        k = rng.choice(len(cand), p=ahead / ahead.sum())
        pick, end = cand[k], int(stop[k])
        ego_of_frame[t - f0 : end - f0 + 1] = pick
        t = end + 1
    # the ego's position in each frame (rows of the ego id at that frame)
    rx = np.full(len(ego_of_frame), np.nan)
    ry = np.full(len(ego_of_frame), np.nan)
    vrow = np.flatnonzero(veh)
    mine = ego_of_frame[vf - f0] == inv
    rows = vrow[mine]
    rx[tracks.frame[rows] - f0] = tracks.x[rows]
    ry[tracks.frame[rows] - f0] = tracks.y[rows]
    is_ego[rows] = True
    rx, ry = _fill(rx, config.position[0]), _fill(ry, config.position[1])
    return rx[tracks.frame - f0], ry[tracks.frame - f0], is_ego


def _row(frames: np.ndarray, lo: int, hi: int, frame: int) -> int:
    """The last row in ``frames[lo:hi + 1]`` (one vehicle's sorted frames) at or before
    ``frame``."""
    return lo + max(0, int(np.searchsorted(frames[lo : hi + 1], frame, side="right")) - 1)


def _fill(v: np.ndarray, default: float) -> np.ndarray:
    """NaNs replaced by the last finite value before them (the first finite one at the start)."""
    ok = np.isfinite(v)
    if not ok.any():
        return np.full_like(v, default)
    idx = np.where(ok, np.arange(len(v)), 0)
    np.maximum.accumulate(idx, out=idx)
    first = int(np.flatnonzero(ok)[0])
    idx[:first] = first
    return v[idx]


def occluded(tracks: Tracks, rx: np.ndarray, ry: np.ndarray, candidates: np.ndarray) -> np.ndarray:
    """bool ``[M]``: rows whose centre lies behind a larger box of the same frame.

    Only rows flagged in ``candidates`` take part (as occluders and as targets). A box hides
    a target when it is nearer to the recorder, has a larger footprint (length x width), and
    the bearing to the target falls within the box's apparent half-width seen from the recorder.
    """
    out = np.zeros(len(tracks), dtype=bool)
    rows = np.flatnonzero(candidates)
    if len(rows) < 2:
        return out
    rows = rows[np.argsort(tracks.frame[rows], kind="stable")]
    dx, dy = tracks.x[rows] - rx[rows], tracks.y[rows] - ry[rows]
    dist = np.hypot(dx, dy)
    bearing = np.arctan2(dy, dx)
    area = tracks.length[rows] * tracks.width[rows]
    phi = tracks.heading[rows] - bearing  # box heading relative to the line of sight
    half = 0.5 * (
        np.abs(tracks.length[rows] * np.sin(phi)) + np.abs(tracks.width[rows] * np.cos(phi))
    )
    ang = np.arctan2(half, np.maximum(dist, 1e-6))  # apparent half-width [rad]
    _, starts, counts = np.unique(tracks.frame[rows], return_index=True, return_counts=True)
    hidden = np.zeros(len(rows), dtype=bool)
    b = 0
    while b < len(starts):
        e, pairs = b, 0
        while e < len(starts) and (pairs == 0 or pairs + counts[e] ** 2 <= _PAIR_BUDGET):
            pairs += int(counts[e]) ** 2
            e += 1
        s, n = starts[b:e], counts[b:e]
        rep = np.repeat(n, n)  # per target row: size of its frame
        tgt = np.repeat(np.arange(s[0], s[-1] + n[-1]), rep)
        off = np.repeat(np.repeat(s, n), rep)
        occ = off + (np.arange(len(tgt)) - np.repeat(np.cumsum(rep) - rep, rep))
        d = np.abs(np.angle(np.exp(1j * (bearing[tgt] - bearing[occ]))))
        hit = (occ != tgt) & (dist[occ] < dist[tgt]) & (area[occ] > area[tgt]) & (d < ang[occ])
        np.logical_or.at(hidden, tgt[hit], True)
        b = e
    out[rows[hidden]] = True
    return out
