"""Closed-loop episodes as clips: each step's road users, the ego (highlighted), its planned path
and the predictions it saw, drawn by ``tpsim.viz.animation`` like any run."""

from __future__ import annotations

from typing import Any

import numpy as np

from tpsim.format.roadmap import RoadMap
from tpsim.format.tracks import AgentType
from tpsim.viz.animation import ClipFrame

EGO_ID = 0  # the ego's label in clips (road users' ids start at 1)


def env_roadmap(env: Any) -> RoadMap | None:
    """The road map of a tpsim ego env: its SUMO network, or its highway-env road (None if
    neither)."""
    base = env.unwrapped
    net = getattr(base, "net_file", None)
    if net is not None:
        from tpsim.simulators.sumo.roadmap import sumo_roadmap

        return sumo_roadmap(str(net))
    if getattr(base, "road", None) is not None:
        from tpsim.simulators.highway.roadmap import highway_roadmap

        return highway_roadmap(env)
    return None


def episode_frame(
    wrapper: Any, planner: Any, obs: dict[str, np.ndarray], step: int, seed: int
) -> ClipFrame:
    """The clip frame of one step, after ``planner.act(obs)`` and before ``env.step``.

    ``wrapper`` is the env's ``PredictionObservation`` (its ``last_users``, ``last_ids`` and
    ``last_prediction`` are what the ego saw); the ego is the last agent, its plan the planner's
    rollout under the chosen acceleration, turned from the ego frame into the world frame.
    """
    users = wrapper.last_users
    scene = wrapper.history.scene()
    p = wrapper.last_prediction
    n = len(users)
    rows = np.searchsorted(scene.object_id, wrapper.last_ids)
    ego_xy, h = users.ego_xy, users.ego_heading
    local, _, _ = planner.rollout(obs, planner.last_accel)
    c, s = np.cos(h), np.sin(h)
    plan = ego_xy + np.stack(
        [c * local[:, 0] - s * local[:, 1], s * local[:, 0] + c * local[:, 1]], axis=1
    )
    pred = p.mean.shape[1]
    mean = np.full((n + 1, pred, 2), np.nan)
    trail = np.full((n + 1, scene.obs, 2), np.nan)
    if n:
        mean[:n] = p.mean[rows]
        trail[:n] = scene.positions[rows]
    trail[n, -1] = ego_xy
    return ClipFrame(
        frame=step,
        xy=np.vstack([users.xy.reshape(-1, 2), ego_xy[None]]),
        heading=np.append(users.heading, h),
        length=np.append(users.length, users.ego_length),
        width=np.append(users.width, users.ego_width),
        object_type=np.append(users.object_type, int(AgentType.SMALL_VEHICLE)).astype(np.int64),
        object_id=np.append(wrapper.last_ids, EGO_ID).astype(np.int64),
        trail=trail,
        predictions={getattr(wrapper.predictor, "name", "prediction"): mean},
        ego=n,
        plan=np.vstack([ego_xy[None], plan]),
        label=f"seed {seed} step {step}: ego {users.ego_speed:.1f} m/s, "
        f"accel {planner.last_accel:+.1f} m/s²",
    )
