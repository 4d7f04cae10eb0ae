"""Open-loop error of the predictions a planner saw in closed loop, scored against what then happened,
and their temporal consistency (how far a forecast for one instant moves from one step to the next)."""

from __future__ import annotations

from collections import deque
from collections.abc import Hashable

import numpy as np

from tpsim.envs.road_users import RoadUsers
from tpsim.format.tracks import CATEGORY_NAMES, CHALLENGE_WEIGHTS, Category, category_of


class LoopADE:
    """Collects the ``[pred, 2]`` forecasts (world frame, metres) made at each step and scores
    every predicted point against the agent's true position ``h`` steps later, where the agent
    is still there. ``total`` [m] / ``count`` is the ADE over all scored points; ``by_class``
    holds the same sums per Category (vehicle, pedestrian, bicycle, other)."""

    def __init__(self, pred: int) -> None:
        self.pred = pred
        self._pending: deque[dict[Hashable, np.ndarray]] = deque(maxlen=pred)
        self.total, self.count = 0.0, 0
        self.class_total = np.zeros(len(CATEGORY_NAMES))
        self.class_count = np.zeros(len(CATEGORY_NAMES), dtype=np.int64)

    def update(self, users: RoadUsers, forecasts: dict[Hashable, np.ndarray]) -> None:
        """Score older forecasts against ``users`` (the true snapshot one step after the last
        call), then keep ``forecasts`` (simulator key -> ``[pred, 2]``) made at this snapshot."""
        where = {k: j for j, k in enumerate(users.keys)}
        cats = category_of(users.object_type) if len(users) else np.zeros(0, dtype=np.int64)
        for age, made in enumerate(reversed(self._pending)):  # age 0: made one step ago
            for key, path in made.items():
                j = where.get(key)
                if j is not None and age < len(path):
                    e = float(np.linalg.norm(path[age] - users.xy[j]))
                    self.total += e
                    self.count += 1
                    self.class_total[cats[j]] += e
                    self.class_count[cats[j]] += 1
        self._pending.append(forecasts)

    @property
    def ade(self) -> float:
        """[m] mean displacement over the scored points (NaN if none)."""
        return self.total / self.count if self.count else float("nan")


def weighted_ade(class_total: np.ndarray, class_count: np.ndarray) -> float:
    """The challenge's WSADE of per-class sums ``[4]``: ``CHALLENGE_WEIGHTS`` over the classes that
    have points, renormalised to sum 1 (a family without walkers weighs its vehicles and bicycles
    only); NaN without points."""
    w = np.array([CHALLENGE_WEIGHTS.get(c, 0.0) for c in Category])
    have = (np.asarray(class_count) > 0) & (w > 0)
    if not have.any():
        return float("nan")
    ade = np.asarray(class_total, dtype=np.float64)[have] / np.asarray(class_count)[have]
    return float((w[have] * ade).sum() / w[have].sum())


class ForecastConsistency:
    """How far the forecast of one agent for one future instant moves between consecutive steps.

    At step t a forecast ``f_t[h]`` is for time t + h + 1; at t + 1 the same instant is
    ``f_{t+1}[h - 1]``. ``total`` [m] sums ``|f_{t+1}[h - 1] - f_t[h]|`` over every agent the
    planner saw at both steps (under the same key) and every shared instant, ``count`` counts them.
    """

    def __init__(self) -> None:
        self._last: dict[Hashable, np.ndarray] = {}
        self.total, self.count = 0.0, 0

    def update(self, forecasts: dict[Hashable, np.ndarray]) -> None:
        """Compare ``forecasts`` (key -> ``[pred, 2]``) with the previous step's, then keep them."""
        for key, path in forecasts.items():
            old = self._last.get(key)
            if old is not None and len(path) > 1:
                d = np.linalg.norm(path[:-1] - old[1:], axis=1)
                self.total += float(d.sum())
                self.count += int(d.size)
        self._last = forecasts

    @property
    def mean(self) -> float:
        """[m] mean movement of a forecast point between steps (NaN if none)."""
        return self.total / self.count if self.count else float("nan")
