"""Closed-loop runs of a planner in a tpsim env and their metrics (safety, progress, comfort, latency)."""

from __future__ import annotations

import time
from dataclasses import asdict, dataclass, field
from typing import Any

import numpy as np

from tpsim.envs.road_users import RoadUsers
from tpsim.format.tracks import CATEGORY_NAMES, category_of

TTC_CAP = 10.0  # [s] a TTC above this (or none) counts as this in averages
HARD_BRAKE = -3.0  # [m/s^2] commanded accelerations at or below this are hard braking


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
    """One episode: per-step TTC [s], speed [m/s], commanded acceleration [m/s^2], latency [s]."""

    seed: int
    ttc: list[float] = field(default_factory=list)
    speed: list[float] = field(default_factory=list)
    accel: list[float] = field(default_factory=list)
    latency: list[float] = field(default_factory=list)
    collision: bool = False
    collision_type: int = -1
    arrived: bool = False
    progress: float = 0.0  # [m]
    route_length: float = 1.0  # [m]
    steps: int = 0


def run_episode(env: Any, planner: Any, seed: int, max_steps: int | None = None,
                frames: list[Any] | None = None) -> EpisodeLog:
    """Drive ``env`` (a ``PredictionObservation``-wrapped tpsim env) with ``planner.act(obs)``.

    When ``frames`` is a list, every step's clip frame (``tpsim.planning.render``) is appended.
    """
    obs, info = env.reset(seed=seed)
    wrapper = _prediction_wrapper(env)
    log = EpisodeLog(seed=seed, route_length=float(info["route_length"]))
    n = 0
    while max_steps is None or n < max_steps:
        action = planner.act(obs)
        if frames is not None:
            from tpsim.planning.render import episode_frame

            frames.append(episode_frame(wrapper, planner, obs, n, seed))
        obs, _, terminated, truncated, info = env.step(action)
        users = wrapper.last_users
        log.ttc.append(time_to_collision(users))
        log.speed.append(float(users.ego_speed))
        log.accel.append(float(info["accel"]))
        log.latency.append(float(wrapper.latencies[-1]))
        n += 1
        if terminated or truncated:
            break
    log.steps = n
    log.collision, log.collision_type = bool(info["collision"]), int(info["collision_type"])
    log.arrived, log.progress = bool(info["arrived"]), float(info["progress"])
    return log


def _prediction_wrapper(env: Any) -> Any:
    from tpsim.envs.observation import PredictionObservation

    e = env
    while not isinstance(e, PredictionObservation):
        if not hasattr(e, "env"):
            raise TypeError("env is not wrapped in PredictionObservation")
        e = e.env
    return e


def summarize(logs: list[EpisodeLog], ttc_bound: float = 1.5) -> dict[str, Any]:
    """Closed-loop metrics over episodes (rates are shares of episodes or of steps)."""
    n = max(len(logs), 1)
    ttc = np.concatenate([np.asarray(lg.ttc) for lg in logs]) if logs else np.zeros(0)
    speeds = np.concatenate([np.asarray(lg.speed) for lg in logs]) if logs else np.zeros(0)
    accel = np.concatenate([np.asarray(lg.accel) for lg in logs]) if logs else np.zeros(0)
    lat = np.concatenate([np.asarray(lg.latency) for lg in logs]) if logs else np.zeros(0)
    by_class = dict.fromkeys(CATEGORY_NAMES, 0.0)
    for lg in logs:
        if lg.collision:
            name = CATEGORY_NAMES[int(category_of(lg.collision_type))] if lg.collision_type >= 1 else "other"
            by_class[name] += 1.0 / n
    per_ep_min = [min(min(lg.ttc, default=TTC_CAP), TTC_CAP) for lg in logs]
    return {
        "episodes": len(logs),
        "steps": int(ttc.size),
        "collision_rate": sum(lg.collision for lg in logs) / n,
        "collision_rate_by_class": by_class,
        "min_ttc": float(min(ttc.min(), TTC_CAP)) if ttc.size else TTC_CAP,
        "mean_episode_min_ttc": float(np.mean(per_ep_min)) if per_ep_min else TTC_CAP,
        "ttc_bound": ttc_bound,
        "share_steps_ttc_under_bound": float((ttc < ttc_bound).mean()) if ttc.size else 0.0,
        "route_completion": sum(lg.arrived for lg in logs) / n,
        "mean_progress": float(np.mean([min(lg.progress / max(lg.route_length, 1e-6), 1.0) for lg in logs])) if logs else 0.0,
        "mean_speed": float(speeds.mean()) if speeds.size else 0.0,
        "hard_braking_rate": float((accel <= HARD_BRAKE).mean()) if accel.size else 0.0,
        "latency_ms_mean": float(lat.mean() * 1e3) if lat.size else 0.0,
        "latency_ms_p95": float(np.percentile(lat, 95) * 1e3) if lat.size else 0.0,
    }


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
    v_des = float(env.unwrapped.config["v_ref"] if isinstance(env.unwrapped.config, dict) else env.unwrapped.config.v_ref)
    pl = PredictiveSpeedPlanner(PlannerConfig(v_des=v_des))
    logs = []
    t0 = time.perf_counter()
    seeds = range(seed, seed + episodes)
    if progress:
        from tqdm import tqdm

        seeds = tqdm(seeds, desc=f"{env_id} {predictor}", leave=False)
    try:
        for i, s in enumerate(seeds):
            frames = [] if clips is not None and i < render else None
            logs.append(run_episode(env, pl, s, max_steps, frames))
            if frames is not None:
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
    keep = ("seed", "collision", "collision_type", "arrived", "progress", "route_length", "steps")
    return [{k: v for k, v in asdict(lg).items() if k in keep} for lg in logs]
