"""A rolling 2 Hz history of every road user, turned into the ``Scene`` a predictor reads."""

from __future__ import annotations

from collections import deque
from collections.abc import Hashable

import numpy as np

from tpsim.datasets.windows import Scene
from tpsim.envs.road_users import RoadUsers
from tpsim.format.tracks import FRAME_DT, AgentType

EGO_KEY = "__ego__"  # the ego is context for the predictor (learned models read neighbours)


class History:
    """The last ``obs`` snapshots (one per env step of ``frame_dt`` seconds).

    Simulator keys get stable integer ids (1, 2, ... in order of first sight; the ego is
    always id 0), so the ``Scene`` ids and the oracle's ids agree.
    """

    def __init__(self, obs: int = 4, frame_dt: float = FRAME_DT) -> None:
        if obs < 1:
            raise ValueError(f"obs must be >= 1 (got {obs})")
        self.obs = obs
        self.frame_dt = frame_dt
        self.reset()

    def reset(self) -> None:
        """Forget everything (new episode)."""
        self._frames: deque[dict[int, tuple[float, float, float, int]]] = deque(maxlen=self.obs)
        self._ids: dict[Hashable, int] = {EGO_KEY: 0}
        self._keys: list[Hashable] = [EGO_KEY]  # id -> key (ids are allocated in order)

    def object_id(self, key: Hashable, allocate: bool = True) -> int | None:
        """The id of ``key`` (``None`` for an unseen key when not ``allocate``)."""
        oid = self._ids.get(key)
        if oid is None and allocate:
            oid = self._ids[key] = len(self._ids)
        return oid

    def key_of(self, object_id: int) -> Hashable | None:
        """The key behind an id (``None`` if unknown)."""
        if len(self._keys) != len(self._ids):
            self._keys = list(self._ids)
        return self._keys[object_id] if 0 <= object_id < len(self._keys) else None

    def push(self, users: RoadUsers) -> np.ndarray:
        """Add a snapshot; returns the ``[N]`` ids of ``users`` (ego excluded)."""
        ids = np.array([self.object_id(k) for k in users.keys], dtype=np.int64)
        frame = {
            int(i): (
                float(users.xy[j, 0]),
                float(users.xy[j, 1]),
                float(users.heading[j]),
                int(users.object_type[j]),
            )
            for j, i in enumerate(ids)
        }
        frame[0] = (
            float(users.ego_xy[0]),
            float(users.ego_xy[1]),
            float(users.ego_heading),
            int(AgentType.SMALL_VEHICLE),
        )
        self._frames.append(frame)
        return ids

    def __len__(self) -> int:
        return len(self._frames)

    def scene(self) -> Scene:
        """The observed ``Scene`` ``[N, obs, 2]`` (frames missing at an episode start are
        absent)."""
        if not self._frames:
            raise ValueError("history is empty: push a snapshot first")
        ids = sorted(set().union(*self._frames))
        row = {i: r for r, i in enumerate(ids)}
        n, obs = len(ids), self.obs
        positions = np.full((n, obs, 2), np.nan)
        heading = np.full((n, obs), np.nan)
        present = np.zeros((n, obs), dtype=bool)
        otype = np.full(n, int(AgentType.OTHER), dtype=np.int64)
        offset = obs - len(self._frames)  # right-align: the last column is now
        for t, frame in enumerate(self._frames):
            for i, (x, y, h, ty) in frame.items():
                r = row[i]
                positions[r, offset + t] = (x, y)
                heading[r, offset + t] = h
                present[r, offset + t] = True
                otype[r] = ty
        return Scene(
            positions=positions,
            present=present,
            object_type=otype,
            object_id=np.array(ids, dtype=np.int64),
            heading=heading,
            frame_dt=self.frame_dt,
        )
