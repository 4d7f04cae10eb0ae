"""Open-loop ADE of the predictions a planner saw in closed loop, scored against what then happened."""

from __future__ import annotations

from collections import deque
from collections.abc import Hashable

import numpy as np

from tpsim.envs.road_users import RoadUsers


class LoopADE:
    """Collects the ``[pred, 2]`` forecasts (world frame, metres) made at each step and scores
    every predicted point against the agent's real position ``h`` steps later, where the agent
    is still there. ``total`` [m] / ``count`` is the ADE over all scored points."""

    def __init__(self, pred: int) -> None:
        self.pred = pred
        self._pending: deque[dict[Hashable, np.ndarray]] = deque(maxlen=pred)
        self.total, self.count = 0.0, 0

    def update(self, users: RoadUsers, forecasts: dict[Hashable, np.ndarray]) -> None:
        """Score older forecasts against ``users`` (the snapshot one step after the last call),
        then keep ``forecasts`` (key -> ``[pred, 2]``) made at this snapshot."""
        where = {k: j for j, k in enumerate(users.keys)}
        for age, made in enumerate(reversed(self._pending)):  # age 0: made one step ago
            for key, path in made.items():
                j = where.get(key)
                if j is not None and age < len(path):
                    self.total += float(np.linalg.norm(path[age] - users.xy[j]))
                    self.count += 1
        self._pending.append(forecasts)

    @property
    def ade(self) -> float:
        """[m] mean displacement over the scored points (NaN if none)."""
        return self.total / self.count if self.count else float("nan")
