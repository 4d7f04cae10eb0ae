"""Summary statistics of trajectory data (real or synthetic): density, track lengths, speeds, mix.

Used by ``tpsim stats`` and by the real-vs-synthetic benchmark that tunes the SUMO scenarios.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import asdict, dataclass
from typing import Any

import numpy as np

from tpsim.format.tracks import CATEGORY_NAMES, FRAME_DT, Tracks, category_of

MOVING_SPEED = 0.5  # [m/s] below this a step counts as standing (perception jitter, queues)


@dataclass(frozen=True)
class ClassStats:
    """Statistics of one ``Category``; speeds are over moving steps only."""

    tracks: int  # number of (file, object id) tracks
    rows: int  # agent-frames
    share: float  # rows of this class / all rows
    track_duration_mean: float  # [s] observed frames x FRAME_DT
    track_duration_median: float  # [s]
    track_path_mean: float  # [m] distance travelled along the track (gaps bridged)
    speed_median: float  # [m/s] NaN when no moving step
    speed_p90: float  # [m/s]
    moving_steps: int  # consecutive-frame steps with speed >= MOVING_SPEED


@dataclass(frozen=True)
class DataStats:
    """What ``tpsim stats`` prints for a set of files."""

    files: int
    frames: int
    rows: int
    agents_per_frame_mean: float
    agents_per_frame_max: int
    classes: dict[str, ClassStats]  # CATEGORY_NAMES -> stats

    def to_dict(self) -> dict[str, Any]:
        """JSON-ready form (NaN becomes None)."""
        d = asdict(self)
        for cs in d["classes"].values():
            for k, v in cs.items():
                if isinstance(v, float) and not np.isfinite(v):
                    cs[k] = None
        return d


def _step_speeds(t: Tracks) -> tuple[np.ndarray, np.ndarray]:
    """Speeds [m/s] of consecutive-frame steps and the object type of each step."""
    order = np.lexsort((t.frame, t.object_id))
    oid, frame = t.object_id[order], t.frame[order]
    x, y, typ = t.x[order], t.y[order], t.object_type[order]
    step = (oid[1:] == oid[:-1]) & (frame[1:] - frame[:-1] == 1)
    d = np.hypot(np.diff(x), np.diff(y))[step]
    return d / FRAME_DT, typ[1:][step]


def _track_table(t: Tracks) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Per object id of one file: its category, its frame count and its path length [m]."""
    order = np.lexsort((t.frame, t.object_id))
    oid = t.object_id[order]
    ids, first, counts = np.unique(oid, return_index=True, return_counts=True)
    same = oid[1:] == oid[:-1]
    seg = np.hypot(np.diff(t.x[order]), np.diff(t.y[order])) * same
    path = np.add.reduceat(np.r_[seg, 0.0], first) if len(ids) else np.zeros(0)
    # reduceat over [first_i, first_{i+1}) includes the jump to the next track, masked to 0 above
    cats = category_of(t.object_type[order][first])
    return cats, counts, path


def compute_stats(tracks_list: Sequence[Tracks], moving_speed: float = MOVING_SPEED) -> DataStats:
    """Statistics over several files; each file's object ids are its own tracks.

    Agents per frame are counted per (file, frame); speeds come from positions of the same
    object in consecutive frames (``FRAME_DT`` apart), steps slower than ``moving_speed`` [m/s]
    are left out of the speed percentiles.
    """
    per_frame: list[np.ndarray] = []
    speeds: list[np.ndarray] = []
    speed_types: list[np.ndarray] = []
    track_cats: list[np.ndarray] = []
    track_counts: list[np.ndarray] = []
    track_paths: list[np.ndarray] = []
    row_cats: list[np.ndarray] = []
    for t in tracks_list:
        if len(t) == 0:
            continue
        per_frame.append(np.unique(t.frame, return_counts=True)[1])
        s, typ = _step_speeds(t)
        speeds.append(s)
        speed_types.append(typ)
        cats, n, p = _track_table(t)
        track_cats.append(cats)
        track_counts.append(n)
        track_paths.append(p)
        row_cats.append(category_of(t.object_type))
    if not per_frame:
        empty = np.zeros(0, dtype=np.int64)
        per_frame, speeds, speed_types = [empty], [np.zeros(0)], [empty]
        track_cats, track_counts, track_paths, row_cats = [empty], [empty], [np.zeros(0)], [empty]
    pf = np.concatenate(per_frame)
    sp, sp_cat = np.concatenate(speeds), category_of(np.concatenate(speed_types))
    tc, tn, tp = (
        np.concatenate(track_cats),
        np.concatenate(track_counts),
        np.concatenate(track_paths),
    )
    rc = np.concatenate(row_cats)
    rows = len(rc)
    classes = {}
    for c, name in enumerate(CATEGORY_NAMES):
        mine = tc == c
        moving = sp[(sp_cat == c) & (sp >= moving_speed)]
        dur = tn[mine] * FRAME_DT
        classes[name] = ClassStats(
            tracks=int(mine.sum()),
            rows=int((rc == c).sum()),
            share=float((rc == c).sum() / rows) if rows else 0.0,
            track_duration_mean=float(dur.mean()) if len(dur) else float("nan"),
            track_duration_median=float(np.median(dur)) if len(dur) else float("nan"),
            track_path_mean=float(tp[mine].mean()) if mine.any() else float("nan"),
            speed_median=float(np.median(moving)) if len(moving) else float("nan"),
            speed_p90=float(np.percentile(moving, 90)) if len(moving) else float("nan"),
            moving_steps=int(len(moving)),
        )
    return DataStats(
        files=len([t for t in tracks_list if len(t)]),
        frames=int(len(pf)),
        rows=rows,
        agents_per_frame_mean=float(pf.mean()) if len(pf) else 0.0,
        agents_per_frame_max=int(pf.max()) if len(pf) else 0,
        classes=classes,
    )


def _fmt(v: float, digits: int = 2) -> str:
    return "-" if not np.isfinite(v) else f"{v:.{digits}f}"


def stats_rows(stats: Sequence[DataStats]) -> tuple[list[str], list[list[str]]]:
    """Row labels and one column of formatted values per ``DataStats`` (for side-by-side tables)."""
    labels = ["files", "frames", "agents per frame (mean)", "agents per frame (max)"]
    cols: list[list[str]] = [
        [str(s.files), str(s.frames), _fmt(s.agents_per_frame_mean), str(s.agents_per_frame_max)]
        for s in stats
    ]
    fields = (
        ("share of agent-frames", "share", 3),
        ("tracks", "tracks", 0),
        ("track duration mean [s]", "track_duration_mean", 1),
        ("track duration median [s]", "track_duration_median", 1),
        ("track path mean [m]", "track_path_mean", 1),
        ("speed median, moving [m/s]", "speed_median", 2),
        ("speed p90, moving [m/s]", "speed_p90", 2),
    )
    for name in CATEGORY_NAMES:
        for label, attr, digits in fields:
            labels.append(f"{name}: {label}")
            for col, s in zip(cols, stats, strict=True):
                v = getattr(s.classes[name], attr)
                col.append(str(v) if digits == 0 else _fmt(v, digits))
    rows = [[lab, *(c[i] for c in cols)] for i, lab in enumerate(labels)]
    return labels, rows


def stats_markdown(named: dict[str, DataStats]) -> str:
    """A markdown table with one column per named data set."""
    _, rows = stats_rows(list(named.values()))
    head = "| statistic | " + " | ".join(named) + " |\n"
    sep = "|---|" + "---:|" * len(named) + "\n"
    return head + sep + "".join("| " + " | ".join(r) + " |\n" for r in rows)
