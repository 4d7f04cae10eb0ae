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
    return {
        Category.VEHICLE: (2.0, 0.4),
        Category.PEDESTRIAN: (4.0, 1.2),
        Category.BICYCLE: (3.0, 1.0),
        Category.OTHER: (2.0, 0.5),
    }


@dataclass
class PlannerConfig:
    """Settings of ``PredictiveSpeedPlanner``."""

    v_des: float = 11.0  # [m/s] cruising speed wanted
    k_speed: float = 0.8  # [1/s] gain from speed error to wanted acceleration
    candidates: tuple[float, ...] = (
        A_MAX,
        2.0,
        1.0,
        0.5,
        0.0,
        -1.0,
        -2.0,
        -3.0,
        -4.5,
        A_MIN,
    )  # [m/s^2]
    margins: dict[int, tuple[float, float]] = field(default_factory=_default_margins)
    stop_margin: float = 2.0  # [m] before a required stop (red light)
    dt: float = FRAME_DT  # [s] between predicted steps
    fallback_brake: float = -5.0  # [m/s^2] the contingency: brake this hard after the first step
    creep_accel: float = 1.0  # [m/s^2] the strongest first step accepted on the contingency alone
    full_margin_speed: float = 5.0  # [m/s] margins are full from this ego speed, half at standstill
    # conflict checks per predicted step: at 1 (the ladder's runs so far) only the predicted
    # instants are checked, and a car crossing in front of the ego at 9 m/s sweeps 4.5 m
    # between two of them unseen (junction seed 6, oracle, exact perception: an at-fault side
    # collision); at k the ego's rollout and each forecast (from the agent's position now) are
    # also checked k - 1 times in between, linearly interpolated
    substeps: int = 1


class PredictiveSpeedPlanner:
    """``act(obs) -> action`` for tpsim's ego envs (``Box([-1], [1])``); ``last_accel`` is the
    choice [m/s^2].

    Each step it scores acceleration profiles over the prediction horizon against every agent's
    predicted future (class-specific margins around both boxes; agents whose centre is behind
    the ego's rear are ignored: a follower is responsible for its own gap, as in nuPlan's
    at-fault rule):

    1. the largest constant acceleration up to the speed-tracking wish that stays clear;
    2. else, gap acceptance by creeping: the largest first-step acceleration up to
       ``creep_accel`` after which braking at ``fallback_brake`` still stays clear (the ego
       edges forward while it can always stop short of a predicted conflict, which resolves
       the deadlock of waiting for a gap that a stopped ego never sees);
    3. else full braking.

    ``planned_accels()`` is the profile chosen (``[P]`` m/s^2), which a reactive oracle uses to
    predict the others given the ego's plan.
    """

    def __init__(self, config: PlannerConfig | None = None) -> None:
        self.config = config or PlannerConfig()
        self.last_accel = 0.0
        self._profile = np.zeros(0)

    def reset(self) -> None:
        """Forget the last plan (new episode)."""
        self.last_accel, self._profile = 0.0, np.zeros(0)

    def planned_accels(self) -> np.ndarray:
        """``[P]`` [m/s^2] the profile behind the last action (empty before the first)."""
        return self._profile.copy()

    def rollout(
        self, obs: dict[str, np.ndarray], accel: float | np.ndarray, substeps: int = 1
    ) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """Ego centres ``[P, 2]``, headings ``[P]`` (ego frame) and distances driven ``[P]`` [m]
        at the ``P`` predicted steps under ``accel`` (a constant or one value per step ``[P]``;
        speed kept in ``[0, inf)``, the stop inside a step resolved exactly)."""
        pred = obs["pred_xy"].shape[1]
        dt = self.config.dt / substeps
        acc = np.repeat(np.broadcast_to(np.asarray(accel, dtype=np.float64), (pred,)), substeps)
        v, s_now, s = float(obs["ego"][0]), 0.0, np.zeros(pred * substeps)
        for k in range(pred * substeps):
            a = float(acc[k])
            tau = dt if a >= 0 or v + a * dt >= 0 else v / -a
            s_now += v * tau + 0.5 * a * tau**2
            v = max(0.0, v + a * dt)
            s[k] = s_now
        path = obs["ego_path"].astype(np.float64)
        seg = np.linalg.norm(np.diff(path, axis=0), axis=1)
        arc = np.concatenate([[0.0], np.cumsum(seg)])
        x, y = np.interp(s, arc, path[:, 0]), np.interp(s, arc, path[:, 1])
        i = np.clip(np.searchsorted(arc, s) - 1, 0, len(seg) - 1)
        d = path[i + 1] - path[i]
        return np.stack([x, y], axis=1), np.arctan2(d[:, 1], d[:, 0]), s

    def first_conflict(self, obs: dict[str, np.ndarray], accel: float | np.ndarray) -> float:
        """Time [s] of the first checked instant (each predicted step, and ``substeps - 1`` in
        between) where the ego under ``accel`` breaks a margin (inf if none)."""
        c = self.config
        k_sub = int(c.substeps)
        pos, head, s = self.rollout(obs, accel, k_sub)
        length, width, stop = float(obs["ego"][1]), float(obs["ego"][2]), float(obs["ego"][3])
        dt = c.dt / k_sub
        times = dt * np.arange(1, len(s) + 1)
        hit = np.zeros(len(s), dtype=bool)
        # a required stop is a wall: the ego's front must stay stop_margin short of it
        hit |= s + length / 2 > stop - c.stop_margin
        valid = obs["valid"].astype(bool)
        if valid.any():
            cls = obs["agent_class"][valid].argmax(axis=1)
            size = obs["agent_size"][valid].astype(np.float64)
            # margins shrink to half at walking pace, so a creeping ego can pass close to a
            # stopped car
            v_step = np.diff(np.concatenate([[0.0], s])) / dt  # [P] [m/s]
            scale = 0.5 + 0.5 * np.minimum(v_step / c.full_margin_speed, 1.0)
            m = (
                np.array([c.margins[int(k)] for k in cls])[:, :, None] * scale[None, None]
            )  # [n, 2, P]
            fut = obs["pred_xy"][valid].astype(np.float64)  # [n, P, 2]
            if k_sub > 1:  # from the agent's position now through every forecast point
                knots = np.concatenate([obs["agent_xy"][valid][:, None].astype(np.float64), fut], 1)
                w = (np.arange(1, k_sub + 1) / k_sub)[None, None, :, None]
                fut = (knots[:, :-1, None] * (1 - w) + knots[:, 1:, None] * w).reshape(
                    len(knots), -1, 2
                )
            d = fut - pos[None]
            ch, sh = np.cos(head)[None], np.sin(head)[None]
            lon = ch * d[..., 0] + sh * d[..., 1]
            lat = -sh * d[..., 0] + ch * d[..., 1]
            # separating-axis test of the ego's box grown by the margins against the agent's box
            # (held at its current heading) on the four box axes
            rel = obs["agent_heading"][valid].astype(np.float64)[:, None] - head[None]  # [n, P]
            cr, sr = np.abs(np.cos(rel)), np.abs(np.sin(rel))
            a1, a2 = length / 2 + m[:, 0], width / 2 + m[:, 1]
            b1, b2 = size[:, :1] / 2, size[:, 1:] / 2
            near = (
                (np.abs(lon) < a1 + b1 * cr + b2 * sr)
                & (np.abs(lat) < a2 + b1 * sr + b2 * cr)
                & (np.abs(lon * np.cos(rel) + lat * np.sin(rel)) < a1 * cr + a2 * sr + b1)
                & (np.abs(-lon * np.sin(rel) + lat * np.cos(rel)) < a1 * sr + a2 * cr + b2)
            )
            hit |= (near & (lon > -length / 2)).any(axis=0)
        return float(times[hit][0]) if hit.any() else float("inf")

    def plan(self, obs: dict[str, np.ndarray]) -> float:
        """The acceleration [m/s^2] of the first step of the chosen profile (see the class doc)."""
        c = self.config
        pred = obs["pred_xy"].shape[1]
        v = float(obs["ego"][0])
        wish = float(np.clip(c.k_speed * (c.v_des - v), A_MIN, A_MAX))
        cands = sorted({min(a, wish) if a > wish else a for a in c.candidates}, reverse=True)
        for a in cands:
            if a <= wish + 1e-9 and self.first_conflict(obs, a) == float("inf"):
                self._profile = np.full(pred, a)
                return a
        for a in cands:
            if a <= min(wish, c.creep_accel) + 1e-9 and a > c.fallback_brake:
                profile = np.concatenate([[a], np.full(pred - 1, c.fallback_brake)])
                if self.first_conflict(obs, profile) == float("inf"):
                    self._profile = profile
                    return a
        self._profile = np.full(pred, A_MIN)
        return A_MIN

    def act(self, obs: dict[str, np.ndarray]) -> np.ndarray:
        """The env action for ``obs``."""
        self.last_accel = self.plan(obs)
        return accel_to_action(self.last_accel)
