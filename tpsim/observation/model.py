"""``observe``: exact tracks -> what a perception stack on a recorder would have logged.

One vectorised pass over all rows (numpy only): the recorder and its range, occlusion, AR(1)
position noise in the heading frame, speed-proportional time jitter, along-track outliers,
heading noise and pi flips, box-size jitter, missed detections and track fragmentation.
Every random draw comes from the generator passed in, in a fixed order, so the same tracks,
config and seed give the same bytes.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, fields
from typing import NamedTuple

import numpy as np

from tpsim.format.tracks import CATEGORY_NAMES, FPS, Tracks, category_of
from tpsim.observation.config import ClassNoise, ObservationConfig
from tpsim.observation.layout import TrackLayout, ar1, markov_flip, velocity
from tpsim.observation.recorder import occluded, recorder_path

_MIN_SIZE = 0.1  # a jittered box keeps at least this fraction of its true size


@dataclass(frozen=True, eq=False)
class Observation:
    """What ``observe_with_truth`` returns; ``tracks`` and ``truth`` are row-aligned.

    ``truth`` holds, for every observed row, the exact row it came from (true object id, true
    position, box and heading). ``id_map`` maps each observed object id to its true id
    (fragments of one true track share the true id).
    """

    tracks: Tracks
    truth: Tracks
    id_map: dict[int, int]


def observe(tracks: Tracks, config: ObservationConfig, rng: np.random.Generator | int) -> Tracks:
    """The observed version of ``tracks`` (sorted by frame, object id); see
    ``observe_with_truth``."""
    return observe_with_truth(tracks, config, rng).tracks


def row_params(config: ObservationConfig, cats: np.ndarray) -> dict[str, np.ndarray]:
    """Per-row effective parameters ``[M]`` (level applied) from the row categories."""
    table = [config.noise(c) for c in range(len(CATEGORY_NAMES))]
    return {f.name: np.array([getattr(t, f.name) for t in table])[cats] for f in fields(ClassNoise)}


def observe_with_truth(
    tracks: Tracks,
    config: ObservationConfig,
    rng: np.random.Generator | int,
    *,
    ranges: np.ndarray | None = None,
) -> Observation:
    """Degrade ``tracks`` (any source: simulated or real) by ``config``, seeded by ``rng``.

    Positions [m] are box centres; the AR(1) noise is drawn along / across the true heading,
    its amplitude times ``1 + range_gain * range`` [m] from the recorder; the time jitter moves
    a row along its true velocity by ``v * tau``. Rows beyond the recorder's range, occluded
    ones and the recorder's own vehicle are not observed; a true track unseen for more than
    ``recorder.reid_after`` frames, or cut by ``fragment_rate``, continues under a new id
    (numbered after the largest true id, in order of first appearance). ``config.is_identity``
    returns ``tracks`` unchanged. ``ranges`` ``[M]`` [m] (rows in ``tracks`` order), if given,
    replaces the distances to the recorder used by ``range_gain`` (calibration passes proxies).
    """
    rng = np.random.default_rng(rng) if not isinstance(rng, np.random.Generator) else rng
    m = len(tracks)
    if config.is_identity or m == 0:
        return Observation(tracks, tracks, {int(i): int(i) for i in tracks.object_ids})
    lay = TrackLayout.of(tracks)
    t = tracks.select(lay.order)  # track order from here on
    cats = category_of(t.object_type)
    p = row_params(config, cats)
    rec = config.recorder
    if rec.mode == "none":
        rx, ry, ego = t.x, t.y, np.zeros(m, dtype=bool)
        rng_m = np.zeros(m)
    else:
        rx, ry, ego = recorder_path(t, rec, rng)
        rng_m = np.hypot(t.x - rx, t.y - ry)
    noise_range = rng_m if ranges is None else np.asarray(ranges, dtype=np.float64)[lay.order]
    # every draw below happens for every row, whatever the parameters, so that changing one
    # parameter does not reshuffle the randomness of the others
    w_al, w_ac, w_tau, w_out, w_out_t, w_head, w_size = (rng.standard_normal(m) for _ in range(7))
    u_out, u_flip, u_miss, u_frag = (rng.random(m) for _ in range(4))
    vx, vy = velocity(t.x, t.frame, lay), velocity(t.y, t.frame, lay)
    flipped = markov_flip(lay, p["flip_on"], p["flip_off"], u_flip)
    x, y, heading, grow = noisy_pose(
        t.x,
        t.y,
        t.heading,
        vx,
        vy,
        ar1(lay, p["rho"], w_al),
        ar1(lay, p["rho"], w_ac),
        noise_range,
        flipped,
        RowDraws(w_tau, w_out, w_out_t, w_head, w_size, u_out),
        p,
    )
    seen = ~ego & (u_miss >= p["miss_rate"])
    if rec.range is not None:
        seen &= rng_m <= rec.range
    if rec.occlusion and rec.mode != "none":
        seen &= ~occluded(t, rx, ry, seen)
    new_id = _fragment(
        t,
        lay,
        seen,
        u_frag < p["fragment_rate"],
        math.inf if rec.reid_after is None else rec.reid_after,
    )
    keep = np.flatnonzero(seen)
    obs = Tracks.from_columns(
        frame=t.frame[keep],
        object_id=new_id[keep],
        object_type=t.object_type[keep],
        x=x[keep],
        y=y[keep],
        z=t.z[keep],
        length=(t.length * grow)[keep],
        width=(t.width * grow)[keep],
        height=(t.height * grow)[keep],
        heading=heading[keep],
        source=tracks.source,
        sort=False,
    )
    truth = t.select(keep)
    order = np.lexsort((obs.object_id, obs.frame))
    obs, truth = obs.select(order), truth.select(order)
    if not tracks.has_box:
        obs = Tracks.from_columns(
            frame=obs.frame,
            object_id=obs.object_id,
            object_type=obs.object_type,
            x=obs.x,
            y=obs.y,
            source=tracks.source,
            sort=False,
        )
    id_map = dict(zip(obs.object_id.tolist(), truth.object_id.tolist(), strict=True))
    return Observation(obs, truth, dict(sorted(id_map.items())))


class RowDraws(NamedTuple):
    """The white draws of one row's pose noise, all ``[M]``: standard normals for the time jitter,
    the outlier jump and its time offset, the heading and the box size, and the outlier's
    uniform."""

    w_tau: np.ndarray
    w_out: np.ndarray
    w_out_t: np.ndarray
    w_head: np.ndarray
    w_size: np.ndarray
    u_out: np.ndarray


def noisy_pose(
    x: np.ndarray,
    y: np.ndarray,
    heading: np.ndarray,
    vx: np.ndarray,
    vy: np.ndarray,
    unit_al: np.ndarray,
    unit_ac: np.ndarray,
    noise_range: np.ndarray,
    flipped: np.ndarray,
    d: RowDraws,
    p: dict[str, np.ndarray],
) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
    """The observed pose of rows ``[M]``: ``(x, y, heading, size factor)``.

    ``x, y`` [m] and ``heading`` [rad] are the truth, ``vx, vy`` its velocity [m/frame],
    ``unit_al, unit_ac`` the unit-variance AR(1) states along / across the heading,
    ``noise_range`` [m] the distance to the recorder, ``flipped`` the flip chain's state and
    ``p`` the per-row parameters. One implementation for the offline model (whole tracks at
    once) and the online observer (``tpsim.observation.online``, one frame at a time).
    """
    amp = 1.0 + p["range_gain"] * noise_range
    e_al = unit_al * p["sigma_along"] * amp
    e_ac = unit_ac * p["sigma_across"] * amp
    outlier = d.u_out < p["outlier_rate"]
    e_al += np.where(outlier, d.w_out * p["outlier_sigma"], 0.0)
    c, s = np.cos(heading), np.sin(heading)
    tau = (
        d.w_tau * p["time_jitter"] + np.where(outlier, d.w_out_t * p["outlier_time"], 0.0)
    ) * FPS  # [frames]
    ox = x + c * e_al - s * e_ac + vx * tau
    oy = y + s * e_al + c * e_ac + vy * tau
    oh = heading + d.w_head * p["heading_sigma"] + np.where(flipped, np.pi, 0.0)
    oh = np.mod(oh + np.pi, 2 * np.pi) - np.pi
    return ox, oy, oh, np.maximum(1.0 + d.w_size * p["size_sigma"], _MIN_SIZE)


def _fragment(
    t: Tracks, lay: TrackLayout, seen: np.ndarray, cut: np.ndarray, reid_after: float
) -> np.ndarray:
    """Observed object id per row (track order): a new id after a cut or an unseen stretch.

    Among the seen rows of one true track, a new segment starts where ``cut`` holds or where
    more than ``reid_after`` frames passed since the previous seen row. The first segment keeps
    the true id; later ones get ids after the largest true id, numbered by (first frame, true id).
    """
    out = t.object_id.copy()
    rows = np.flatnonzero(seen)
    if not len(rows):
        return out
    oid, frame = t.object_id[rows], t.frame[rows]
    first = np.ones(len(rows), dtype=bool)
    first[1:] = oid[1:] != oid[:-1]
    gap = np.zeros(len(rows), dtype=np.int64)
    gap[1:] = frame[1:] - frame[:-1]
    new_seg = ~first & (cut[rows] | (gap > reid_after))
    seg = np.cumsum(first | new_seg) - 1  # segment index over all rows
    starts = np.flatnonzero(first | new_seg)
    is_new = new_seg[starts]
    fresh = starts[is_new]
    ordr = np.lexsort((oid[fresh], frame[fresh]))
    ids = np.empty(len(fresh), dtype=np.int64)
    ids[ordr] = int(t.object_id.max()) + 1 + np.arange(len(fresh))
    seg_id = oid[starts].copy()
    seg_id[is_new] = ids
    out[rows] = seg_id[seg]
    return out
