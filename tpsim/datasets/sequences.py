"""Observed sequences of a file to predict beyond: runs of consecutive frame ids.

The challenge's test file holds many short sequences (6 observed frames each, separated by the
frames to predict); a training file is one long run. The scene of a sequence is made of its last
``obs`` frames, and the agents to forecast are those of its last frame.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from tpsim.datasets.windows import Scene, agent_grid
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
        g = agent_grid(t, np.arange(lo, hi), start, obs)
        scene = Scene(
            positions=g.positions,
            present=g.present,
            object_type=g.object_type,
            object_id=g.object_id,
            heading=g.heading,
            box=g.box,
        )
        out.append(
            ObservedSequence(source=t.source, first_frame=first, last_frame=last, scene=scene)
        )
    return out
