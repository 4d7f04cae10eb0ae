"""Observed sequences of a file to predict beyond: runs of consecutive frame ids.

The challenge's test file holds many short sequences (6 observed frames each, separated by the
frames to predict); a training file is one long run. The scene of a sequence is made of its last
``obs`` frames, and the agents to forecast are those of its last frame.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from tpsim.datasets.windows import Scene
from tpsim.format.tracks import Tracks


@dataclass(frozen=True, eq=False)
class ObservedSequence:
    """The scene of one run of consecutive frames ``first_frame .. last_frame`` of ``source``.

    ``scene`` covers frames ``last_frame - obs + 1 .. last_frame``; when the run is shorter
    than ``obs`` its earliest frames are padding where no agent is present.
    """

    source: str
    first_frame: int
    last_frame: int
    scene: Scene


def frame_runs(frames: np.ndarray) -> list[tuple[int, int]]:
    """``(first, last)`` of each run of consecutive ids in sorted unique ``frames``."""
    if len(frames) == 0:
        return []
    breaks = np.nonzero(np.diff(frames) != 1)[0]
    starts = np.concatenate([[0], breaks + 1])
    ends = np.concatenate([breaks, [len(frames) - 1]])
    return [(int(frames[s]), int(frames[e])) for s, e in zip(starts, ends, strict=True)]


def observed_sequences(tracks: Tracks, obs: int) -> list[ObservedSequence]:
    """One ``ObservedSequence`` per run of consecutive frame ids of ``tracks``, in frame order.

    Every agent present in one of the scene's ``obs`` frames is in the scene (NaN positions and
    ``present`` False where absent); ``heading`` and ``box`` are NaN for files without box columns.
    """
    if obs < 1:
        raise ValueError(f"obs must be >= 1 (got {obs})")
    t = tracks.sorted()
    out = []
    for first, last in frame_runs(t.frames):
        start = last - obs + 1
        lo, hi = np.searchsorted(t.frame, [max(start, first), last + 1])
        rows = np.arange(lo, hi)
        ids, agent = np.unique(t.object_id[rows], return_inverse=True)
        step = t.frame[rows] - start
        n = len(ids)
        positions = np.full((n, obs, 2), np.nan)
        heading = np.full((n, obs), np.nan)
        box = np.full((n, obs, 2), np.nan)
        present = np.zeros((n, obs), dtype=bool)
        positions[agent, step, 0] = t.x[rows]
        positions[agent, step, 1] = t.y[rows]
        if t.has_box:
            heading[agent, step] = t.heading[rows]
            box[agent, step, 0], box[agent, step, 1] = t.length[rows], t.width[rows]
        present[agent, step] = True
        otype = np.zeros(n, dtype=np.int64)
        otype[agent] = t.object_type[rows]
        scene = Scene(positions=positions, present=present, object_type=otype, object_id=ids, heading=heading, box=box)
        out.append(ObservedSequence(source=t.source, first_frame=first, last_frame=last, scene=scene))
    return out
