"""``calibrate``: fit an ``ObservationConfig`` per class from real (perceived) tracks.

Estimators (all per class, on the files given; each file's ids are its own tracks):
- position noise (sigma_along, sigma_across, rho, range_gain, time_jitter, outliers): indirect
  inference against smoothed stand-ins for the true paths (``fitting.fit_position``);
- heading flips: a two-state Markov chain "heading opposite to the smoothed motion" over moving
  rows (transition counts); heading noise: the median frame-to-frame heading change folded
  modulo pi over moving rows, as a white-noise std (median |N(0, 2 s^2)| = 0.954 s);
- box size: the median absolute relative length change per frame as a white-noise std;
- misses: rows missing inside tracks (gaps up to ``reid_after``) per row; ``reid_after``: the
  longest gap a real track bridges under one id;
- fragmentation: track ends per row inside the inner half of the recorder's range (not at a
  file's last frame), i.e. ends that range cannot explain;
- recorder range: the 99th percentile of the distance from each frame's centroid of agents;
  ride: the median number of frames of a file (each real file is one drive of the recording car).
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass, replace

import numpy as np

from tpsim.errors import TpsimError
from tpsim.format.tracks import CATEGORY_NAMES, FRAME_DT, Tracks, category_of
from tpsim.observation.config import ClassNoise, ObservationConfig, RecorderConfig
from tpsim.observation.features import MOVING, centroid_range, cv_one_step, smooth
from tpsim.observation.fitting import PositionFit, fit_position
from tpsim.observation.layout import TrackLayout
from tpsim.observation.model import observe_with_truth

_MEDIAN_ABS_NORMAL = 0.6745  # median |N(0, 1)|
_FRAME_OFFSET = 100_000  # keeps the frames of different files apart once stacked
MIN_CLASS_ROWS = 50  # rows of one class its position fit needs (a class with fewer is left exact)


@dataclass(frozen=True)
class Calibration:
    """A fitted config plus what the report shows (per class, CATEGORY_NAMES order)."""

    config: ObservationConfig
    position: dict[str, PositionFit]
    cv_real: dict[str, tuple[float, float, int]]  # class -> (median, p90 [m], samples)
    cv_smoothed: dict[str, tuple[float, float, int]]
    cv_refit: dict[str, tuple[float, float, int]]  # the fitted model applied to the smoothed paths


def _stack(files: Sequence[Tracks]) -> tuple[Tracks, Tracks, np.ndarray]:
    """All files as one ``Tracks`` (ids and frames made unique per file), its smoothed twin and
    the rows' centroid ranges; all sorted by (frame, id) and row-aligned."""
    parts, smooth_parts, ranges = [], [], []
    id_step = max(int(t.object_id.max()) for t in files if len(t)) + 1
    for k, t in enumerate(f for f in files if len(f)):
        cols = {
            **t.columns(),
            "object_id": t.object_id + k * id_step,
            "frame": t.frame - t.frame.min() + k * _FRAME_OFFSET,
        }
        u = Tracks.from_columns(**cols)
        parts.append(u)
        smooth_parts.append(smooth(u))
        ranges.append(centroid_range(u))
    real = Tracks.concat(parts)
    prox = Tracks.concat(smooth_parts)
    # concat sorts by (frame, id): parts do not overlap in frames, so order is part order
    return real, prox, np.concatenate(ranges)


def _quantiles(cats: np.ndarray, err: np.ndarray) -> dict[str, tuple[float, float, int]]:
    out = {}
    for c, name in enumerate(CATEGORY_NAMES):
        e = err[cats == c]
        out[name] = (
            (float(np.median(e)), float(np.percentile(e, 90)), int(len(e)))
            if len(e)
            else (np.nan, np.nan, 0)
        )
    return out


def _heading_and_size(real: Tracks, prox: Tracks, cat: int) -> dict[str, float]:
    """heading_sigma, flip_on, flip_off and size_sigma of class ``cat``."""
    lay = TrackLayout.of(real)
    r, p = real.select(lay.order), prox.select(lay.order)
    mine = category_of(r.object_type) == cat
    speed = np.zeros(len(r))
    step = ~lay.start[1:] & (lay.gap[1:] == 1)
    speed[1:] = np.where(step, np.hypot(np.diff(p.x), np.diff(p.y)) / FRAME_DT, 0.0)
    moving = mine & (speed >= MOVING)
    motion = p.heading  # smoothed motion direction where moving
    flipped = np.abs(np.angle(np.exp(1j * (r.heading - motion)))) > np.pi / 2
    pair = np.zeros(len(r), dtype=bool)
    pair[1:] = step & moving[1:] & moving[:-1]
    prev = np.flatnonzero(pair) - 1
    was, now = flipped[prev], flipped[prev + 1]
    flip_on = float((~was & now).sum() / max(1, (~was).sum()))
    flip_off = float((was & ~now).sum() / max(1, was.sum()))
    dh = np.angle(np.exp(1j * (r.heading[1:] - r.heading[:-1])))
    folded = np.abs(np.angle(np.exp(2j * dh)) / 2)  # modulo pi: flips do not count as turns
    both = pair[1:]
    heading_sigma = (
        float(np.median(folded[both]) / (_MEDIAN_ABS_NORMAL * np.sqrt(2))) if both.any() else 0.0
    )
    size_step = np.zeros(len(r), dtype=bool)
    size_step[1:] = step & mine[1:] & (r.length[:-1] > 0)
    rel = r.length[size_step] / r.length[np.flatnonzero(size_step) - 1] - 1.0
    size_sigma = (
        float(np.median(np.abs(rel)) / (_MEDIAN_ABS_NORMAL * np.sqrt(2))) if len(rel) else 0.0
    )
    return {
        "heading_sigma": heading_sigma,
        "flip_on": flip_on,
        "flip_off": flip_off,
        "size_sigma": size_sigma,
    }


def _detection(
    files: Sequence[Tracks], range_m: float
) -> tuple[dict[int, dict[str, float]], float]:
    """Per class miss_rate and fragment_rate, and the recorder's reid_after [frames]."""
    gaps, cats_g, ends, inner_rows = [], [], np.zeros(4), np.zeros(4)
    for t in files:
        if not len(t):
            continue
        lay = TrackLayout.of(t)
        o = t.select(lay.order)
        cat = category_of(o.object_type)
        gaps.append(lay.gap[~lay.start])
        cats_g.append(cat[~lay.start])
        rg = centroid_range(t)[lay.order]
        end = np.ones(len(o), dtype=bool)
        end[:-1] = lay.start[1:]
        inner = rg < range_m / 2
        last = o.frame == t.frame.max()
        np.add.at(ends, cat[end & inner & ~last], 1)
        np.add.at(inner_rows, cat[inner & ~last], 1)
    g, cg = np.concatenate(gaps), np.concatenate(cats_g)
    reid_after = float(max(1, int(g.max()))) if len(g) else 1.0
    out = {}
    for c in range(4):
        mine = g[cg == c]
        missing = float(np.sum(mine - 1))
        rows = float(len(mine)) + missing
        out[c] = {
            "miss_rate": missing / rows if rows else 0.0,
            "fragment_rate": float(ends[c] / inner_rows[c]) if inner_rows[c] else 0.0,
        }
    return out, reid_after


def calibrate(files: Sequence[Tracks], *, seed: int = 0, iters: int = 150) -> Calibration:
    """Fit every parameter per class from ``files`` (real tracks, one ``Tracks`` per file)."""
    files = [f for f in files if len(f)]
    if not files:
        raise TpsimError("calibrate: no rows in the given files")
    if not all(f.has_box for f in files):
        raise TpsimError("calibrate: needs the 10-column layout (headings and boxes)")
    per_class = np.bincount(
        np.concatenate([category_of(f.object_type) for f in files]), minlength=len(CATEGORY_NAMES)
    )
    if per_class.max() < MIN_CLASS_ROWS:
        rows = ", ".join(f"{n} {name}" for n, name in zip(per_class, CATEGORY_NAMES, strict=True))
        raise TpsimError(
            f"too little data to calibrate: {int(per_class.sum())} rows ({rows}); "
            f"a class needs at least {MIN_CLASS_ROWS} rows to fit its noise"
        )
    real, prox, ranges = _stack(files)
    range_m = float(np.percentile(ranges, 99))
    if not range_m > 0:
        raise TpsimError(
            "too little data to calibrate: no frame holds two agents apart, so the recorder's "
            "range "
            "(from the distances to each frame's centroid) comes out 0 m"
        )
    detection, reid_after = _detection(files, range_m)
    cats = category_of(real.object_type)
    noises, fits = {}, {}
    for c, name in enumerate(CATEGORY_NAMES):
        mine = cats == c
        if mine.sum() < MIN_CLASS_ROWS:
            noises[name] = ClassNoise()
            continue
        fit = fit_position(real.select(mine), prox.select(mine), ranges[mine], c, seed, iters)
        fits[name] = fit
        noises[name] = replace(fit.noise, **_heading_and_size(real, prox, c), **detection[c])
    config = ObservationConfig(
        **noises,
        recorder=RecorderConfig(
            mode="moving",
            range=round(range_m, 1),
            reid_after=reid_after,
            ride=float(np.median([len(f.frames) for f in files])),
        ),
        level=1.0,
        name="calibrated",
    )
    config.check("calibrate")
    # how well it matches: the fitted position noise re-applied to the smoothed paths (recorder
    # off: the real rows are already those a recorder saw; no misses: rows stay aligned)
    refit_cfg = replace(
        config,
        recorder=RecorderConfig(),
        **{
            n: replace(getattr(config, n), miss_rate=0.0, fragment_rate=0.0) for n in CATEGORY_NAMES
        },
    )
    refit = observe_with_truth(prox, refit_cfg, seed, ranges=ranges)
    return Calibration(
        config=config,
        position=fits,
        cv_real=_quantiles(*cv_one_step(real)),
        cv_smoothed=_quantiles(*cv_one_step(prox)),
        cv_refit=_quantiles(*cv_one_step(refit.tracks)),
    )
