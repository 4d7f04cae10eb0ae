"""``EgoEpisode``: what every tpsim ego env does the same way, whatever simulates the traffic.

One episode's bookkeeping: route progress [m], elapsed time, the ego's collision (the class of
the other party, and nuPlan's verdict on who caused it, judged on the simulator's true boxes:
``tpsim.envs.fault``), arrival, the observation ``[4]``, the reward and the ``info`` dict. A
simulator-specific env (``sumo_ego.CrossroadEnv``, ``highway.EgoAccelMixin``) moves the traffic and
the ego, measures the step and hands the result to ``advance``.

Reward per step: ``progress / (v_ref dt) - comfort_weight (a / a_lim)^2 - collision_penalty *
collided`` (``a_lim`` the action's limit on the side of ``a``). Terminated on a collision of the
ego or on arrival; truncated after ``duration`` seconds.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any

import numpy as np
from gymnasium import spaces

from tpsim.envs.fault import collision_verdict
from tpsim.envs.road_users import A_MAX, A_MIN, RoadUsers
from tpsim.format.tracks import FRAME_DT


def ego_space(v_max: float, duration: float) -> spaces.Box:
    """``[4]`` float32: speed [m/s], last acceleration [m/s^2], route progress [0-1], time left
    [s]."""
    return spaces.Box(
        low=np.array([0.0, A_MIN, 0.0, 0.0], dtype=np.float32),
        high=np.array([v_max, A_MAX, 1.0, duration], dtype=np.float32),
        dtype=np.float32,
    )


def ego_reward(
    progress: float,
    accel: float,
    collided: bool,
    v_ref: float,
    dt: float,
    comfort_weight: float = 0.1,
    collision_penalty: float = 10.0,
) -> float:
    """``progress / (v_ref * dt) - comfort_weight * (a / a_lim)^2 - collision_penalty * collided``.

    ``progress`` [m] along the route this step, ``accel`` [m/s^2] commanded, ``a_lim`` the
    limit on its side (``A_MAX`` or ``-A_MIN``).
    """
    lim = A_MAX if accel >= 0 else -A_MIN
    r = progress / (v_ref * dt) - comfort_weight * (accel / lim) ** 2
    return float(r - collision_penalty if collided else r)


@dataclass(frozen=True)
class EpisodeRules:
    """The reward's and the time limit's settings of an env (its config's ``v_ref``, ...)."""

    v_ref: float  # [m/s] progress normalisation
    duration: float  # [s] truncation
    comfort_weight: float = 0.1
    collision_penalty: float = 10.0
    dt: float = FRAME_DT  # [s] one env step


class EgoEpisode:
    """One episode of an ego along a route of ``route_length`` metres (see the module doc)."""

    def __init__(
        self, rules: EpisodeRules, route_length: float, users: RoadUsers | None = None
    ) -> None:
        self.rules = rules
        self.route_length = float(route_length)
        self.progress = 0.0  # [m]
        self.elapsed = 0.0  # [s]
        self.accel = 0.0  # [m/s^2] last command
        self.collided, self.other_type, self.arrived = False, -1, False
        self.collision_kind, self.at_fault = "", False
        self._last = users

    @property
    def done(self) -> bool:
        """Collided or arrived: the simulator should not move the ego any more."""
        return self.collided or self.arrived

    def advance(
        self,
        step_progress: float,
        accel: float,
        collided: bool,
        other_type: int,
        arrived: bool,
        users: RoadUsers | None = None,
    ) -> tuple[float, bool, bool]:
        """Account one step: ``step_progress`` [m] along the route, the commanded ``accel``
        [m/s^2], whether the ego collided (with an ``AgentType`` value ``other_type``, -1 if
        unknown) or arrived, and the true snapshot ``users`` after the step (for the verdict).
        Returns ``(reward, terminated, truncated)``."""
        r = self.rules
        new_collision = collided and not self.collided
        self.progress += step_progress
        self.elapsed += r.dt
        self.accel = accel
        self.collided = self.collided or collided
        if new_collision:
            self.other_type = int(other_type)
            verdict = None
            if self._last is not None and users is not None:
                verdict = collision_verdict(self._last, users, self.other_type, accel, r.dt)
            # no road user to judge against: count it as the ego's
            self.collision_kind, self.at_fault = (
                (verdict.kind.value, verdict.at_fault) if verdict else ("unknown", True)
            )
        self.arrived = self.arrived or (arrived and not self.collided)
        if users is not None:
            self._last = users
        reward = ego_reward(
            step_progress,
            accel,
            new_collision,
            r.v_ref,
            r.dt,
            r.comfort_weight,
            r.collision_penalty,
        )
        terminated = self.done
        truncated = bool(not terminated and self.elapsed >= r.duration - 1e-6)
        return reward, terminated, truncated

    def observation(self, space: spaces.Box, speed: float) -> np.ndarray:
        """The ``[4]`` observation, clipped into ``space``."""
        x = np.array(
            [
                speed,
                self.accel,
                self.progress / max(self.route_length, 1e-6),
                self.rules.duration - self.elapsed,
            ],
            dtype=np.float32,
        )
        return np.clip(x, space.low, space.high)

    def info(self, step_progress: float = 0.0) -> dict[str, Any]:
        """``collision``, ``collision_type`` (AgentType of the other party, -1), ``collision_kind``
        (nuPlan's, "" without a collision), ``at_fault``, ``arrived``, ``progress`` [m],
        ``step_progress`` [m], ``route_length`` [m], ``accel`` [m/s^2]."""
        return {
            "collision": bool(self.collided),
            "collision_type": int(self.other_type),
            "collision_kind": self.collision_kind,
            "at_fault": bool(self.at_fault),
            "arrived": bool(self.arrived),
            "progress": float(self.progress),
            "step_progress": float(step_progress),
            "route_length": float(self.route_length),
            "accel": float(self.accel),
        }
