"""Realism features of trajectory data and their 1-Wasserstein distance to a reference.

Per class (vehicle = types 1 and 2, pedestrian, bicycle) the distributions of what a predictor
sees of motion and of the recording: moving speed, |acceleration|, heading-change rate of moving
agents, the constant-velocity one-step error, nearest-neighbour distance, and per track its
duration and its number of gaps. ``tpsim stats A B --against REAL`` prints them side by side
with the distance of each to the reference; ``benchmarks/realism.py`` writes results/realism.md.

Definitions (frames ``FRAME_DT`` = 0.5 s apart; a *step* joins one object's rows in consecutive
frames, a *triple* two consecutive steps):

- ``speed`` [m/s]: step length / dt, of steps with speed >= ``moving_speed``.
- ``accel`` [m/s^2]: |v(t+1) - v(t)| / dt of every triple, v the step velocities (the vector
  change of velocity). On a uniform frame grid it is exactly ``cv_error`` / dt^2: the two
  features share their distribution up to that factor, so their W1 ratios are equal.
- ``heading_rate`` [rad/s]: |change of motion direction| / dt of triples whose two steps are both
  moving (direction from positions, so the real data's heading flips do not count).
- ``cv_error`` [m]: distance between p(t+1) and the constant-velocity guess 2 p(t) - p(t-1).
- ``nn_distance`` [m]: per row, the distance to the nearest other agent (any type) in the frame.
- ``duration`` [s]: per track (object id of one file), (last frame - first frame + 1) x dt.
- ``gaps``: per track, the number of runs of missing frames between its first and last frame.
"""

from __future__ import annotations

from collections.abc import Callable, Mapping, Sequence
from dataclasses import dataclass
from typing import Any

import numpy as np

from tpsim.datasets.stats import MOVING_SPEED
from tpsim.format.tracks import FRAME_DT, Tracks, category_of

CLASSES = ("vehicle", "pedestrian", "bicycle")  # Category values 0, 1, 2


@dataclass(frozen=True)
class Feature:
    """One realism feature: its label, unit and how many digits it is printed with."""

    name: str
    label: str
    unit: str
    digits: int
    with_mean: bool = False  # print the mean too (a count whose median and p90 are mostly 0)


FEATURES: dict[str, Feature] = {
    f.name: f
    for f in (
        Feature("speed", "moving speed", "m/s", 2),
        Feature("accel", "|acceleration|", "m/s^2", 2),
        Feature("heading_rate", "heading-change rate, moving", "rad/s", 3),
        Feature("cv_error", "CV one-step error", "m", 3),
        Feature("nn_distance", "nearest-neighbour distance", "m", 1),
        Feature("duration", "track duration", "s", 1),
        Feature("gaps", "gaps per track", "", 2, with_mean=True),
    )
}

# feature name -> class name -> samples [n]
Samples = dict[str, dict[str, np.ndarray]]


def wasserstein_1d(u: np.ndarray, v: np.ndarray) -> float:
    """Exact 1-Wasserstein distance between the empirical distributions of samples ``u`` and ``v``.

    The integral of |F_u - F_v| over the real line, F the empirical CDFs (what
    ``scipy.stats.wasserstein_distance`` computes without weights). NaN when either is empty.
    """
    u = np.sort(np.asarray(u, dtype=np.float64).ravel())
    v = np.sort(np.asarray(v, dtype=np.float64).ravel())
    if len(u) == 0 or len(v) == 0:
        return float("nan")
    grid = np.concatenate([u, v])
    grid.sort(kind="mergesort")
    widths = np.diff(grid)
    cdf_u = np.searchsorted(u, grid[:-1], side="right") / len(u)
    cdf_v = np.searchsorted(v, grid[:-1], side="right") / len(v)
    return float(np.sum(np.abs(cdf_u - cdf_v) * widths))


def _by_object(t: Tracks) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
    """Rows ordered by (object, frame): object ids, frames, positions [M, 2], categories."""
    order = np.lexsort((t.frame, t.object_id))
    pos = np.stack([t.x[order], t.y[order]], axis=1)
    return t.object_id[order], t.frame[order], pos, category_of(t.object_type[order])


def _motion(t: Tracks, moving_speed: float) -> dict[str, tuple[np.ndarray, np.ndarray]]:
    """Step and triple features of one file: name -> (values, categories)."""
    oid, frame, pos, cat = _by_object(t)
    step = (oid[1:] == oid[:-1]) & (np.diff(frame) == 1)  # [M-1] row i -> i+1
    vel = np.diff(pos, axis=0) / FRAME_DT  # [M-1, 2] m/s
    spd = np.hypot(vel[:, 0], vel[:, 1])
    out = {"speed": (spd[step & (spd >= moving_speed)], cat[1:][step & (spd >= moving_speed)])}
    triple = step[1:] & step[:-1]  # [M-2] rows i, i+1, i+2
    dv = np.hypot(*(vel[1:] - vel[:-1]).T)  # m/s
    out["accel"] = (dv[triple] / FRAME_DT, cat[1:-1][triple])
    out["cv_error"] = (dv[triple] * FRAME_DT, cat[1:-1][triple])
    moving = triple & (spd[1:] >= moving_speed) & (spd[:-1] >= moving_speed)
    turn = np.arctan2(vel[1:, 1], vel[1:, 0]) - np.arctan2(vel[:-1, 1], vel[:-1, 0])
    turn = np.abs((turn + np.pi) % (2 * np.pi) - np.pi)
    out["heading_rate"] = (turn[moving] / FRAME_DT, cat[1:-1][moving])
    ids, first, counts = np.unique(oid, return_index=True, return_counts=True)
    last = first + counts - 1
    span = frame[last] - frame[first] + 1
    breaks = np.r_[(np.diff(frame) > 1) & (oid[1:] == oid[:-1]), False].astype(np.int64)
    gaps = np.add.reduceat(breaks, first) if len(ids) else np.zeros(0, dtype=np.int64)
    out["duration"] = (span * FRAME_DT, cat[first])
    out["gaps"] = (gaps.astype(np.float64), cat[first])
    return out


def nearest_neighbour(t: Tracks) -> tuple[np.ndarray, np.ndarray]:
    """Per row with another agent in its frame: the distance [m] to the nearest one, and its
    category."""
    frames, start, counts = np.unique(t.frame, return_index=True, return_counts=True)
    dist = np.full(len(t), np.nan)
    pos = np.stack([t.x, t.y], axis=1)
    for lo, n in zip(start, counts, strict=True):  # rows are sorted by frame
        if n < 2:
            continue
        p = pos[lo : lo + n]
        d = np.hypot(p[:, None, 0] - p[None, :, 0], p[:, None, 1] - p[None, :, 1])
        np.fill_diagonal(d, np.inf)
        dist[lo : lo + n] = d.min(axis=1)
    ok = np.isfinite(dist)
    return dist[ok], category_of(t.object_type)[ok]


def feature_samples(tracks_list: Sequence[Tracks], moving_speed: float = MOVING_SPEED) -> Samples:
    """Samples of every feature per class over several files (each file's ids are its own
    tracks)."""
    parts: dict[str, list[tuple[np.ndarray, np.ndarray]]] = {name: [] for name in FEATURES}
    for t in tracks_list:
        if len(t) == 0:
            continue
        for name, vc in _motion(t, moving_speed).items():
            parts[name].append(vc)
        parts["nn_distance"].append(nearest_neighbour(t))
    out: Samples = {}
    for name, pairs in parts.items():
        vals = np.concatenate([v for v, _ in pairs]) if pairs else np.zeros(0)
        cats = np.concatenate([c for _, c in pairs]) if pairs else np.zeros(0, dtype=np.int64)
        out[name] = {cls: vals[cats == k] for k, cls in enumerate(CLASSES)}
    return out


@dataclass(frozen=True)
class Summary:
    """One feature of one class of one source: sample count, mean, median, p90, W1 to the
    reference."""

    n: int
    mean: float
    median: float
    p90: float
    w1: float  # [unit of the feature] NaN when either side has no sample


def _summary(x: np.ndarray, ref: np.ndarray) -> Summary:
    if len(x) == 0:
        return Summary(0, float("nan"), float("nan"), float("nan"), float("nan"))
    return Summary(
        len(x),
        float(np.mean(x)),
        float(np.median(x)),
        float(np.percentile(x, 90)),
        wasserstein_1d(x, ref),
    )


@dataclass(frozen=True)
class Realism:
    """Per source, class and feature the ``Summary``; ``reference`` names the source compared
    against."""

    reference: str
    sources: tuple[str, ...]  # the reference first
    summaries: dict[str, dict[str, dict[str, Summary]]]  # source -> class -> feature -> Summary
    moving_speed: float

    def get(self, source: str, cls: str, feature: str) -> Summary:
        """The summary of one cell."""
        return self.summaries[source][cls][feature]

    def to_dict(self) -> dict[str, Any]:
        """JSON-ready form: NaN becomes None (strict JSON)."""

        def clean(v: float | int) -> float | int | None:
            return None if isinstance(v, float) and not np.isfinite(v) else v

        return {
            "reference": self.reference,
            "moving_speed": self.moving_speed,
            "sources": list(self.sources),
            "features": {k: {"label": f.label, "unit": f.unit} for k, f in FEATURES.items()},
            "summaries": {
                s: {
                    c: {
                        f: {k: clean(getattr(v, k)) for k in ("n", "mean", "median", "p90", "w1")}
                        for f, v in fs.items()
                    }
                    for c, fs in cs.items()
                }
                for s, cs in self.summaries.items()
            },
        }


def compare(
    samples: Mapping[str, Samples], reference: str, moving_speed: float = MOVING_SPEED
) -> Realism:
    """Summaries of every source in ``samples`` and their W1 distance to ``samples[reference]``."""
    ref = samples[reference]
    names = (reference, *(s for s in samples if s != reference))
    summaries = {
        s: {c: {f: _summary(samples[s][f][c], ref[f][c]) for f in FEATURES} for c in CLASSES}
        for s in names
    }
    return Realism(
        reference=reference, sources=names, summaries=summaries, moving_speed=moving_speed
    )


def _fmt(v: float, digits: int) -> str:
    return "-" if not np.isfinite(v) else f"{v:.{digits}f}"


def _cell(s: Summary, f: Feature) -> str:
    text = f"{_fmt(s.median, f.digits)} / {_fmt(s.p90, f.digits)}"
    return text + f" (mean {_fmt(s.mean, f.digits)})" if f.with_mean else text


def realism_rows(
    r: Realism, cls: str, cell: Callable[[Summary, Feature], str] | None = None
) -> tuple[list[str], list[list[str]]]:
    """Header and rows of one class's table: per feature, median / p90 / W1 of each source."""
    cell = cell or _cell
    header = ["feature [unit]"]
    for s in r.sources:
        header.append(f"{s}: median / p90")
        if s != r.reference:
            header.append(f"{s}: W1")
    rows = []
    for name, f in FEATURES.items():
        row = [f"{f.label} [{f.unit}]" if f.unit else f.label]
        for s in r.sources:
            summ = r.get(s, cls, name)
            row.append(cell(summ, f))
            if s != r.reference:
                row.append(_fmt(summ.w1, f.digits))
        rows.append(row)
    return header, rows


def realism_markdown(r: Realism) -> str:
    """One markdown table per class (medians / p90 per source, W1 to the reference)."""
    text = ""
    for cls in CLASSES:
        header, rows = realism_rows(r, cls)
        text += f"\n**{cls}** (W1 to `{r.reference}`)\n\n"
        text += "| " + " | ".join(header) + " |\n|---|" + "---:|" * (len(header) - 1) + "\n"
        text += "".join(
            "| " + " | ".join(c.replace("|", "\\|") for c in row) + " |\n" for row in rows
        )
    return text
