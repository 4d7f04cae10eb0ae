"""A predictive speed planner: each step, the strongest acceleration whose ego rollout keeps
class-specific margins to every agent's predicted future, else full braking.

It reads only ``PredictionObservation``'s keys (ego frame), so it runs unchanged with any
predictor: ``none``/``still`` (agents assumed static), ``cv``, ``trafficpredict``, ``oracle``.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from tpsim.envs.road_users import A_MAX, A_MIN, accel_to_action
from tpsim.format.tracks import FRAME_DT, Category


def _default_margins() -> dict[int, tuple[float, float]]:
    # (longitudinal, lateral) clearance [m] beyond both boxes, per Category: vulnerable road
    # users get more room
    return {Category.VEHICLE: (2.0, 0.4), Category.PEDESTRIAN: (4.0, 1.2), Category.BICYCLE: (3.0, 1.0),
            Category.OTHER: (2.0, 0.5)}


@dataclass
class PlannerConfig:
    """Settings of ``PredictiveSpeedPlanner``."""

    v_des: float = 11.0  # [m/s] cruising speed wanted
    k_speed: float = 0.8  # [1/s] gain from speed error to wanted acceleration
    candidates: tuple[float, ...] = (A_MAX, 2.0, 1.0, 0.0, -1.0, -2.0, -3.0, -4.5, A_MIN)  # [m/s^2]
    margins: dict[int, tuple[float, float]] = field(default_factory=_default_margins)
    stop_margin: float = 2.0  # [m] before a required stop (red light)
    dt: float = FRAME_DT  # [s] between predicted steps


class PredictiveSpeedPlanner:
    """``act(obs) -> action`` for tpsim's ego envs (``Box([-1], [1])``); ``last_accel`` is the choice [m/s^2]."""

    def __init__(self, config: PlannerConfig | None = None) -> None:
        self.config = config or PlannerConfig()
        self.last_accel = 0.0

    def rollout(self, obs: dict[str, np.ndarray], accel: float) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """Ego centres ``[P, 2]``, headings ``[P]`` (ego frame) and distances driven ``[P]`` [m]
        at the ``P`` predicted steps under constant ``accel`` (speed kept >= 0)."""
        pred = obs["pred_xy"].shape[1]
        v0 = float(obs["ego"][0])
        t = self.config.dt * np.arange(1, pred + 1)
        t_stop = v0 / -accel if accel < 0 else np.inf
        tt = np.minimum(t, t_stop)
        s = v0 * tt + 0.5 * accel * tt**2
        path = obs["ego_path"].astype(np.float64)
        seg = np.linalg.norm(np.diff(path, axis=0), axis=1)
        arc = np.concatenate([[0.0], np.cumsum(seg)])
        x, y = np.interp(s, arc, path[:, 0]), np.interp(s, arc, path[:, 1])
        i = np.clip(np.searchsorted(arc, s) - 1, 0, len(seg) - 1)
        d = path[i + 1] - path[i]
        return np.stack([x, y], axis=1), np.arctan2(d[:, 1], d[:, 0]), s

    def first_conflict(self, obs: dict[str, np.ndarray], accel: float) -> float:
        """Time [s] of the first predicted step where the ego under ``accel`` breaks a margin (inf if none)."""
        c = self.config
        pos, head, s = self.rollout(obs, accel)
        length, width, stop = float(obs["ego"][1]), float(obs["ego"][2]), float(obs["ego"][3])
        times = c.dt * np.arange(1, len(s) + 1)
        hit = np.zeros(len(s), dtype=bool)
        # a required stop is a wall: the ego's front must stay stop_margin short of it
        hit |= s + length / 2 > stop - c.stop_margin
        valid = obs["valid"].astype(bool)
        if valid.any():
            cls = obs["agent_class"][valid].argmax(axis=1)
            size = obs["agent_size"][valid].astype(np.float64)
            r = 0.5 * (size[:, 0] + size[:, 1]) / 2  # agent half-extent, orientation unknown
            m = np.array([c.margins[int(k)] for k in cls])  # [n, 2]
            fut = obs["pred_xy"][valid].astype(np.float64)  # [n, P, 2]
            d = fut - pos[None]
            ch, sh = np.cos(head)[None], np.sin(head)[None]
            lon = ch * d[..., 0] + sh * d[..., 1]
            lat = -sh * d[..., 0] + ch * d[..., 1]
            hit |= ((np.abs(lon) < length / 2 + r[:, None] + m[:, :1]) & (np.abs(lat) < width / 2 + r[:, None] + m[:, 1:])).any(axis=0)
        return float(times[hit][0]) if hit.any() else float("inf")

    def plan(self, obs: dict[str, np.ndarray]) -> float:
        """The acceleration [m/s^2]: the largest candidate up to the speed-tracking wish that is
        conflict-free over the horizon; else the conflict-free one closest below; else full braking."""
        c = self.config
        v = float(obs["ego"][0])
        wish = float(np.clip(c.k_speed * (c.v_des - v) / c.dt * c.dt, A_MIN, A_MAX))
        cands = sorted({min(a, wish) if a > wish else a for a in c.candidates}, reverse=True)
        for a in cands:
            if a <= wish + 1e-9 and self.first_conflict(obs, a) == float("inf"):
                return a
        return A_MIN

    def act(self, obs: dict[str, np.ndarray]) -> np.ndarray:
        """The env action for ``obs``."""
        self.last_accel = self.plan(obs)
        return accel_to_action(self.last_accel)
