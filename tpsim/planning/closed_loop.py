"""Closed-loop runs of a planner in a tpsim env and their metrics (safety, progress, comfort, latency)."""

from __future__ import annotations

import time
from dataclasses import asdict, dataclass, field
from typing import Any

import numpy as np

from tpsim.envs.road_users import RoadUsers
from tpsim.format.tracks import CATEGORY_NAMES, FRAME_DT, category_of
from tpsim.planning.fault import Box, Verdict, classify
from tpsim.planning.loop_ade import LoopADE
from tpsim.planning.summary import HARD_BRAKE, TTC_CAP, summarize

__all__ = ["HARD_BRAKE", "TTC_CAP", "EpisodeLog", "collision_verdict", "evaluate", "run_episode", "summarize", "time_to_collision"]


def _discs(xy: np.ndarray, heading: np.ndarray, length: np.ndarray, width: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Three discs per box along its axis: centres ``[N, 3, 2]`` and radius ``[N]`` (half the width)."""
    off = np.maximum(length - width, 0.0)[:, None] / 2 * np.array([-1.0, 0.0, 1.0])  # [N, 3]
    d = np.stack([np.cos(heading), np.sin(heading)], axis=1)  # [N, 2]
    return xy[:, None, :] + off[..., None] * d[:, None, :], width / 2


def time_to_collision(users: RoadUsers) -> float:
    """[s] smallest constant-velocity time until the ego's box and any agent's box touch (inf if none).

    Boxes are three discs of half their width along their axis (a pedestrian is about one
    disc); discs that already overlap give 0.
    """
    if len(users) == 0:
        return float("inf")
    ec, er = _discs(users.ego_xy[None], np.array([users.ego_heading]), np.array([users.ego_length]),
                    np.array([users.ego_width]))
    ac, ar = _discs(users.xy, users.heading, users.length, users.width)
    d = ac[:, None, :, :] - ec[0][None, :, None, :]  # [N, 3 ego, 3 agent, 2]
    v = (users.velocity - users.ego_velocity)[:, None, None, :]
    r = (er[0] + ar)[:, None, None]
    a = (v**2).sum(axis=-1)
    b = 2 * (d * v).sum(axis=-1)
    c = (d**2).sum(axis=-1) - r**2
    disc = b**2 - 4 * a * c
    with np.errstate(divide="ignore", invalid="ignore"):
        t = np.where((a > 1e-12) & (disc >= 0), (-b - np.sqrt(np.maximum(disc, 0))) / (2 * np.maximum(a, 1e-12)), np.inf)
    t = np.where(c <= 0, 0.0, np.where(t >= 0, t, np.inf))
    return float(t.min())


@dataclass
class EpisodeLog:
    """One episode: per-step TTC [s], speed [m/s], commanded acceleration [m/s^2], latency [s];
    the collision (class of the other party, nuPlan kind, ego at fault) and the loop ADE sums."""

    seed: int
    ttc: list[float] = field(default_factory=list)
    speed: list[float] = field(default_factory=list)
    accel: list[float] = field(default_factory=list)
    latency: list[float] = field(default_factory=list)
    collision: bool = False
    collision_type: int = -1
    other_class: str = ""  # CATEGORY_NAMES entry or "other"; "" without a collision
    collision_kind: str = ""  # tpsim.planning.fault.CollisionKind value
    at_fault: bool = False
    arrived: bool = False
    progress: float = 0.0  # [m]
    route_length: float = 1.0  # [m]
    steps: int = 0
    ade_total: float = 0.0  # [m] summed over ade_count predicted points
    ade_count: int = 0


def _other_party(users: RoadUsers, collision_type: int) -> int | None:
    """Row of ``users`` the ego collided with: the nearest box (disc gap) of the reported class."""
    if len(users) == 0:
        return None
    ac, ar = _discs(users.xy, users.heading, users.length, users.width)
    ec, er = _discs(users.ego_xy[None], np.array([users.ego_heading]), np.array([users.ego_length]), np.array([users.ego_width]))
    gap = (np.linalg.norm(ac[:, :, None, :] - ec[0][None, None], axis=-1) - ar[:, None, None] - er[0]).reshape(len(users), -1).min(axis=1)
    if collision_type >= 1:
        same = category_of(users.object_type) == category_of(np.array([collision_type]))[0]
        if same.any():
            gap = np.where(same, gap, np.inf)
    return int(np.argmin(gap))


def collision_verdict(before: RoadUsers, after: RoadUsers, collision_type: int, accel: float, dt: float) -> Verdict | None:
    """nuPlan's verdict on the ego's collision logged in ``after`` (boxes at contact), with the
    velocities of ``before`` (one step earlier; the ego's advanced by its commanded ``accel``)."""
    j = _other_party(after, collision_type)
    if j is None:
        return None
    v_ego = max(0.0, before.ego_speed + accel * dt)
    ego = Box(after.ego_xy, after.ego_heading, after.ego_length, after.ego_width,
              v_ego * np.array([np.cos(before.ego_heading), np.sin(before.ego_heading)]))
    key = after.keys[j]
    prev = {k: i for i, k in enumerate(before.keys)}.get(key)
    vel = before.velocity[prev] if prev is not None else after.velocity[j]
    other = Box(after.xy[j], float(after.heading[j]), float(after.length[j]), float(after.width[j]), vel)
    return classify(ego, other)


def _forecasts(wrapper: Any) -> dict[Any, np.ndarray]:
    """Key -> ``[pred, 2]`` world-frame forecast of the agents the wrapper put into the observation."""
    users, p = wrapper.last_users, wrapper.last_prediction
    if users is None or p is None or len(users) == 0:
        return {}
    dist = np.linalg.norm(users.xy - users.ego_xy, axis=1)
    sel = [j for j in np.argsort(dist, kind="stable") if dist[j] <= wrapper.radius][: wrapper.k]
    rows = np.searchsorted(wrapper.last_scene_ids, wrapper.last_ids[sel]) if sel else []
    return {users.keys[j]: p.mean[r] for j, r in zip(sel, rows, strict=True) if np.isfinite(p.mean[r]).all()}


def run_episode(env: Any, planner: Any, seed: int, max_steps: int | None = None,
                frames: list[Any] | None = None) -> EpisodeLog:
    """Drive ``env`` (a ``PredictionObservation``-wrapped tpsim env) with ``planner.act(obs)``.

    When ``frames`` is a list, every step's clip frame (``tpsim.planning.render``) is appended.
    """
    obs, info = env.reset(seed=seed)
    wrapper = _prediction_wrapper(env)
    log = EpisodeLog(seed=seed, route_length=float(info["route_length"]))
    ade = LoopADE(wrapper.pred)
    ade.update(wrapper.last_users, _forecasts(wrapper))
    reset_plan = getattr(planner, "reset", None)
    if callable(reset_plan):
        reset_plan()
    n = 0
    while max_steps is None or n < max_steps:
        action = planner.act(obs)
        if frames is not None:
            from tpsim.planning.render import episode_frame

            frames.append(episode_frame(wrapper, planner, obs, n, seed))
        share = getattr(wrapper.predictor, "set_ego_plan", None)
        if callable(share):  # a reactive oracle looks ahead with the ego following this plan
            share(planner.planned_accels())
        before = wrapper.last_users
        obs, _, terminated, truncated, info = env.step(action)
        users = wrapper.last_users
        ade.update(users, _forecasts(wrapper))
        log.ttc.append(time_to_collision(users))
        log.speed.append(float(users.ego_speed))
        log.accel.append(float(info["accel"]))
        log.latency.append(float(wrapper.latencies[-1]))
        n += 1
        if info["collision"] and not log.collision_kind:
            verdict = collision_verdict(before, users, int(info["collision_type"]), float(info["accel"]), FRAME_DT)
            if verdict is not None:
                log.collision_kind, log.at_fault = verdict.kind.value, verdict.at_fault
        if terminated or truncated:
            break
    log.steps = n
    log.collision, log.collision_type = bool(info["collision"]), int(info["collision_type"])
    if log.collision:
        log.other_class = CATEGORY_NAMES[int(category_of(np.array([log.collision_type]))[0])] if log.collision_type >= 1 else "other"
        if not log.collision_kind:  # no road user to judge against: count it as the ego's
            log.collision_kind, log.at_fault = "unknown", True
    log.arrived, log.progress = bool(info["arrived"]), float(info["progress"])
    log.ade_total, log.ade_count = ade.total, ade.count
    return log


def _prediction_wrapper(env: Any) -> Any:
    from tpsim.envs.observation import PredictionObservation

    e = env
    while not isinstance(e, PredictionObservation):
        if not hasattr(e, "env"):
            raise TypeError("env is not wrapped in PredictionObservation")
        e = e.env
    return e


def evaluate(env_id: str, predictor: str, episodes: int, seed: int = 0, density: float = 1.0,
             max_steps: int | None = None, planner: str = "predictive", progress: bool = False,
             env_kwargs: dict[str, Any] | None = None, render: int = 0,
             clips: list[Any] | None = None) -> tuple[dict[str, Any], list[EpisodeLog]]:
    """Run ``episodes`` seeded episodes (seeds ``seed, seed+1, ...``) and summarize them.

    With ``render = N`` and a list ``clips``, the first N episodes are recorded: ``clips`` gets
    ``(seed, frames, road map)`` per episode, for ``tpsim.viz.animation.write_clip``.

    Latency figures are wall time and vary between runs; every other figure is determined by the seeds.
    """
    import gymnasium as gym

    from tpsim.errors import TpsimError

    if planner != "predictive":
        raise TpsimError(f"unknown planner {planner!r} (known: predictive)")
    from tpsim.planning.predictive import PlannerConfig, PredictiveSpeedPlanner

    env = gym.make(env_id, predictor=predictor, density=density, **(env_kwargs or {}))
    base: Any = env.unwrapped  # a tpsim ego env: its config is a dict (highway) or a dataclass (SUMO)
    v_des = float(base.config["v_ref"] if isinstance(base.config, dict) else base.config.v_ref)
    pl = PredictiveSpeedPlanner(PlannerConfig(v_des=v_des))
    logs = []
    t0 = time.perf_counter()
    seeds = range(seed, seed + episodes)
    if progress:
        from tqdm import tqdm

        seeds = tqdm(seeds, desc=f"{env_id} {predictor}", leave=False)
    try:
        for i, s in enumerate(seeds):
            frames: list[Any] | None = [] if clips is not None and i < render else None
            logs.append(run_episode(env, pl, s, max_steps, frames))
            if frames is not None and clips is not None:
                from tpsim.planning.render import env_roadmap

                clips.append((s, frames, env_roadmap(env)))
    finally:
        env.close()
    summary = summarize(logs)
    summary.update({"env": env_id, "planner": planner, "predictor": predictor, "density": density,
                    "seed": seed, "max_steps": max_steps, "wall_s": time.perf_counter() - t0})
    return summary, logs


def episode_dicts(logs: list[EpisodeLog]) -> list[dict[str, Any]]:
    """Per-episode outcomes (no per-step lists) for result files."""
    keep = ("seed", "collision", "collision_type", "other_class", "collision_kind", "at_fault", "arrived", "progress",
            "route_length", "steps", "ade_total", "ade_count")
    return [{k: v for k, v in asdict(lg).items() if k in keep} for lg in logs]
