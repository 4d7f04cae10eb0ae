"""Cut tracks into prediction windows of ``obs`` observed and ``pred`` predicted frames."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from tpsim.config import Range
from tpsim.format.tracks import FRAME_DT, AgentType, Tracks

SCORED_TYPES = (
    AgentType.SMALL_VEHICLE,
    AgentType.BIG_VEHICLE,
    AgentType.PEDESTRIAN,
    AgentType.BICYCLE,
)
# observed / predicted frames (1000 = 500 s at 2 Hz): the one bound of every --obs / --pred flag,
# sweep config and checkpoint header, checked before any array is sized by it
HORIZON_RANGE = Range(1, 1000)


@dataclass(frozen=True, eq=False)
class Scene:
    """What a predictor sees: the observed frames of every agent in a window.

    ``positions`` is ``[N, obs, 2]`` in metres (NaN where the agent is absent), ``present``
    ``[N, obs]``, ``object_type`` and ``object_id`` ``[N]``, ``heading`` ``[N, obs]`` radians
    (NaN where absent or unknown), ``box`` ``[N, obs, 2]`` box length and width [m] per frame (NaN
    where absent or unknown; ``None``: not given). Frames are ``frame_dt`` seconds apart.
    """

    positions: np.ndarray
    present: np.ndarray
    object_type: np.ndarray
    object_id: np.ndarray
    heading: np.ndarray
    frame_dt: float = FRAME_DT
    box: np.ndarray | None = None

    @property
    def n_agents(self) -> int:
        return int(self.positions.shape[0])

    @property
    def obs(self) -> int:
        return int(self.positions.shape[1])

    @property
    def current(self) -> np.ndarray:
        """``[N]`` bool: agents present in the last observed frame (those a predictor must
        forecast)."""
        return self.present[:, -1]


@dataclass(frozen=True, eq=False)
class Window:
    """One prediction sample: ``obs`` observed frames then ``pred`` future frames.

    Arrays cover every agent present in any frame of the window: ``positions`` ``[N, T, 2]``
    metres (NaN where absent), ``heading`` ``[N, T]``, ``present`` ``[N, T]``, with
    ``T = obs + pred``. ``scored`` ``[N]`` marks agents of types 1-4 present in all ``T``
    frames. ``extent`` [m] is the larger side of the source file's bounding box, the unit of
    the paper's normalised errors. ``size`` ``[N, 2]`` is each agent's box length and width [m]
    at the last observed frame where it is present then, else at its last row (zeros for
    5-column files), for drawing; ``box`` ``[N, T, 2]`` the box length and width [m] per frame (NaN
    where absent or unknown), for models that take them as inputs.
    """

    source: str
    start_frame: int
    obs: int
    pred: int
    object_id: np.ndarray
    object_type: np.ndarray
    positions: np.ndarray
    heading: np.ndarray
    present: np.ndarray
    scored: np.ndarray
    extent: float
    size: np.ndarray | None = None
    box: np.ndarray | None = None

    def scene(self) -> Scene:
        """The observed part, as given to a predictor."""
        o = self.obs
        return Scene(
            positions=self.positions[:, :o],
            present=self.present[:, :o],
            object_type=self.object_type,
            object_id=self.object_id,
            heading=self.heading[:, :o],
            box=None if self.box is None else self.box[:, :o],
        )

    @property
    def future(self) -> np.ndarray:
        """``[N, pred, 2]`` ground-truth future positions (NaN where absent)."""
        return self.positions[:, self.obs :]


@dataclass(frozen=True, eq=False)
class AgentGrid:
    """The rows of ``length`` consecutive frames from ``start`` laid out per agent and frame.

    ``agent`` [R] and ``step`` [R] index each row into the grid; ``positions`` [N, T, 2] and ``box``
    (length, width) [N, T, 2] in metres and ``heading`` [N, T] in radians are NaN where an agent is
    absent (heading and box also for files without box columns); ``present`` [N, T].
    """

    object_id: np.ndarray
    object_type: np.ndarray
    agent: np.ndarray
    step: np.ndarray
    positions: np.ndarray
    heading: np.ndarray
    box: np.ndarray
    present: np.ndarray


def agent_grid(t: Tracks, rows: np.ndarray, start: int, length: int) -> AgentGrid:
    """Lay the ``rows`` of sorted tracks ``t`` (frames ``start`` .. ``start + length - 1``) out per
    agent."""
    ids, agent = np.unique(t.object_id[rows], return_inverse=True)
    step = t.frame[rows] - start
    n = len(ids)
    positions = np.full((n, length, 2), np.nan)
    heading = np.full((n, length), np.nan)
    box = np.full((n, length, 2), np.nan)
    present = np.zeros((n, length), dtype=bool)
    positions[agent, step, 0] = t.x[rows]
    positions[agent, step, 1] = t.y[rows]
    if t.has_box:
        heading[agent, step] = t.heading[rows]
        box[agent, step, 0], box[agent, step, 1] = t.length[rows], t.width[rows]
    present[agent, step] = True
    otype = np.zeros(n, dtype=np.int64)
    otype[agent] = t.object_type[rows]
    return AgentGrid(ids, otype, agent, step, positions, heading, box, present)


def scene_extent(tracks: Tracks) -> float:
    """Larger side [m] of the bounding box of the scored agents (types 1-4) of ``tracks``."""
    keep = np.isin(tracks.object_type, SCORED_TYPES)
    if not keep.any():
        return 1.0
    x, y = tracks.x[keep], tracks.y[keep]
    return float(max(x.max() - x.min(), y.max() - y.min(), 1.0))


def cut_windows(
    tracks: Tracks, obs: int = 4, pred: int = 6, stride: int | None = None, min_scored: int = 1
) -> list[Window]:
    """Windows of ``obs + pred`` consecutive frame ids.

    They start at the file's first frame and then every ``stride`` frames (``pred`` by
    default: the evaluation protocol) while the whole window fits in the file. Windows with
    fewer than ``min_scored`` scored agents are dropped. Every agent is kept as context in
    the frames where it exists, including type 5 and agents entering or leaving.
    """
    if obs < 1 or pred < 1:
        raise ValueError(f"obs and pred must be >= 1 (got {obs}, {pred})")
    stride = pred if stride is None else stride
    if len(tracks) == 0:
        return []
    t = tracks.sorted()
    total = obs + pred
    first, last = int(t.frame[0]), int(t.frame[-1])
    extent = scene_extent(t)
    windows = []
    for start in range(first, last - total + 2, stride):
        lo, hi = np.searchsorted(t.frame, [start, start + total])
        if lo == hi:
            continue
        rows = np.arange(lo, hi)
        g = agent_grid(t, rows, start, total)
        ids, agent, step, positions, heading, box, present, otype = (
            g.object_id,
            g.agent,
            g.step,
            g.positions,
            g.heading,
            g.box,
            g.present,
            g.object_type,
        )
        n = len(ids)
        size = np.zeros((n, 2))
        # rows are in frame order, so the last assignment per agent wins: any row, then observed
        # ones
        for sel in (slice(None), step < obs):
            size[agent[sel], 0] = t.length[rows][sel]
            size[agent[sel], 1] = t.width[rows][sel]
        scored = present.all(axis=1) & np.isin(otype, SCORED_TYPES)
        if scored.sum() < min_scored:
            continue
        windows.append(
            Window(
                source=t.source,
                start_frame=start,
                obs=obs,
                pred=pred,
                object_id=ids,
                object_type=otype,
                positions=positions,
                heading=heading,
                present=present,
                scored=scored,
                extent=extent,
                size=size,
                box=box,
            )
        )
    return windows
