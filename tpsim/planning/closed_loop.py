"""Closed-loop runs of a planner in a tpsim env and their metrics (safety, progress, comfort,
prediction error and consistency, latency). Everything is measured on the simulator's truth; the
planner and the predictor see what the env's perception reported (``tpsim.envs.perception``)."""

from __future__ import annotations

import time
from dataclasses import dataclass, field
from typing import Any

import numpy as np

from tpsim.envs.fault import BEHIND_ANGLE, STOPPED_SPEED, discs
from tpsim.envs.road_users import RoadUsers
from tpsim.format.tracks import CATEGORY_NAMES, category_of
from tpsim.planning.loop_ade import ForecastConsistency, LoopADE
from tpsim.planning.score import ROUTE_CORRIDOR
from tpsim.planning.summary import HARD_BRAKE, TTC_CAP, episode_dicts, summarize

__all__ = [
    "HARD_BRAKE",
    "TTC_CAP",
    "EpisodeLog",
    "episode_dicts",
    "evaluate",
    "run_episode",
    "summarize",
    "time_to_collision",
]


def time_to_collision(users: RoadUsers, ahead_only: bool = False) -> float:
    """[s] smallest constant-velocity time until the ego's box and any agent's box touch (inf if none).

    Boxes are three discs of half their width along their axis (a pedestrian is about one
    disc); discs that already overlap give 0. ``ahead_only`` is nuPlan's TTC: road users behind
    the ego (their centre more than 150 degrees off its heading) are left out, and a standing
    ego has none (inf).
    """
    if len(users) == 0 or (ahead_only and users.ego_speed <= STOPPED_SPEED):
        return float("inf")
    keep = np.ones(len(users), dtype=bool)
    if ahead_only:
        d = users.xy - users.ego_xy
        f = np.array([np.cos(users.ego_heading), np.sin(users.ego_heading)])
        cos = (d @ f) / np.maximum(np.linalg.norm(d, axis=1), 1e-9)
        keep = np.arccos(np.clip(cos, -1.0, 1.0)) <= BEHIND_ANGLE
        if not keep.any():
            return float("inf")
    ec, er = discs(
        users.ego_xy[None],
        np.array([users.ego_heading]),
        np.array([users.ego_length]),
        np.array([users.ego_width]),
    )
    ac, ar = discs(users.xy[keep], users.heading[keep], users.length[keep], users.width[keep])
    d = ac[:, None, :, :] - ec[0][None, :, None, :]  # [N, 3 ego, 3 agent, 2]
    v = (users.velocity[keep] - users.ego_velocity)[:, None, None, :]
    r = (er[0] + ar)[:, None, None]
    a = (v**2).sum(axis=-1)
    b = 2 * (d * v).sum(axis=-1)
    c = (d**2).sum(axis=-1) - r**2
    disc = b**2 - 4 * a * c
    with np.errstate(divide="ignore", invalid="ignore"):
        t = np.where(
            (a > 1e-12) & (disc >= 0),
            (-b - np.sqrt(np.maximum(disc, 0))) / (2 * np.maximum(a, 1e-12)),
            np.inf,
        )
    t = np.where(c <= 0, 0.0, np.where(t >= 0, t, np.inf))
    return float(t.min())


def distance_to_path(xy: np.ndarray, path: np.ndarray | None) -> float:
    """[m] from ``xy`` ``[2]`` to the polyline ``path`` ``[M, 2]`` (0 without a path)."""
    if path is None or len(path) < 2:
        return 0.0
    a, b = path[:-1], path[1:]
    ab = b - a
    u = np.clip(((xy - a) * ab).sum(axis=1) / np.maximum((ab * ab).sum(axis=1), 1e-12), 0.0, 1.0)
    return float(np.linalg.norm(a + u[:, None] * ab - xy, axis=1).min())


@dataclass
class EpisodeLog:
    """One episode on the simulator's truth: per-step TTC [s] (all road users; ``score_ttc``
    nuPlan's, ahead of a moving ego), speed [m/s], heading [rad], commanded acceleration
    [m/s^2], latency [s]; the collision (class of the other party, nuPlan kind, ego at fault),
    whether the ego stayed in its route corridor, the loop ADE sums (all and per Category) and
    the forecasts' consistency sums."""

    seed: int
    ttc: list[float] = field(default_factory=list)
    score_ttc: list[float] = field(default_factory=list)
    speed: list[float] = field(default_factory=list)
    heading: list[float] = field(default_factory=list)
    accel: list[float] = field(default_factory=list)
    latency: list[float] = field(default_factory=list)
    collision: bool = False
    collision_type: int = -1
    other_class: str = ""  # CATEGORY_NAMES entry or "other"; "" without a collision
    collision_kind: str = ""  # tpsim.envs.fault.CollisionKind value
    at_fault: bool = False
    arrived: bool = False
    drivable: bool = True
    progress: float = 0.0  # [m]
    route_length: float = 1.0  # [m]
    steps: int = 0
    ade_total: float = 0.0  # [m] summed over ade_count predicted points
    ade_count: int = 0
    ade_class_total: list[float] = field(default_factory=lambda: [0.0] * len(CATEGORY_NAMES))
    ade_class_count: list[int] = field(default_factory=lambda: [0] * len(CATEGORY_NAMES))
    jitter_total: float = (
        0.0  # [m] forecast consistency: movement of a forecast point between steps
    )
    jitter_count: int = 0


def _forecasts(wrapper: Any) -> dict[Any, np.ndarray]:
    """Perceived key -> ``[pred, 2]`` world-frame forecast of the agents the wrapper put into the observation."""
    users, p = wrapper.last_users, wrapper.last_prediction
    if users is None or p is None or len(users) == 0:
        return {}
    dist = np.linalg.norm(users.xy - users.ego_xy, axis=1)
    sel = [j for j in np.argsort(dist, kind="stable") if dist[j] <= wrapper.radius][: wrapper.k]
    rows = np.searchsorted(wrapper.last_scene_ids, wrapper.last_ids[sel]) if sel else []
    return {
        users.keys[j]: p.mean[r]
        for j, r in zip(sel, rows, strict=True)
        if np.isfinite(p.mean[r]).all()
    }


class _Scores:
    """The per-step measurements of an episode on the truth (loop ADE, consistency, TTC, route corridor)."""

    def __init__(self, wrapper: Any, log: EpisodeLog) -> None:
        self.wrapper, self.log = wrapper, log
        self.ade = LoopADE(wrapper.pred)
        self.jitter = ForecastConsistency()
        self._path = None
        self.update(first=True)

    def update(self, first: bool = False) -> None:
        w, log = self.wrapper, self.log
        truth = w.last_truth
        made = _forecasts(w)
        self.ade.update(truth, {w.perception.true_key(k): f for k, f in made.items()})
        self.jitter.update(made)
        if not first:
            log.ttc.append(time_to_collision(truth))
            log.score_ttc.append(time_to_collision(truth, ahead_only=True))
            log.drivable = (
                log.drivable and distance_to_path(truth.ego_xy, self._path) <= ROUTE_CORRIDOR
            )
        log.speed.append(float(truth.ego_speed))
        log.heading.append(float(truth.ego_heading))
        self._path = truth.ego_path

    def close(self) -> None:
        log = self.log
        log.ade_total, log.ade_count = self.ade.total, self.ade.count
        log.ade_class_total, log.ade_class_count = (
            self.ade.class_total.tolist(),
            self.ade.class_count.tolist(),
        )
        log.jitter_total, log.jitter_count = self.jitter.total, self.jitter.count


def run_episode(
    env: Any, planner: Any, seed: int, max_steps: int | None = None, frames: list[Any] | None = None
) -> EpisodeLog:
    """Drive ``env`` (a ``PredictionObservation``-wrapped tpsim env) with ``planner.act(obs)``.

    When ``frames`` is a list, every step's clip frame (``tpsim.planning.render``) is appended.
    ``speed`` and ``heading`` hold the start and every step after it; the other lists one value per step.
    """
    obs, info = env.reset(seed=seed)
    wrapper = _prediction_wrapper(env)
    log = EpisodeLog(seed=seed, route_length=float(info["route_length"]))
    scores = _Scores(wrapper, log)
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
        obs, _, terminated, truncated, info = env.step(action)
        scores.update()
        log.accel.append(float(info["accel"]))
        log.latency.append(float(wrapper.latencies[-1]))
        n += 1
        if terminated or truncated:
            break
    scores.close()
    log.steps = n
    log.collision, log.collision_type = bool(info["collision"]), int(info["collision_type"])
    log.collision_kind, log.at_fault = str(info["collision_kind"]), bool(info["at_fault"])
    if log.collision:
        log.other_class = (
            CATEGORY_NAMES[int(category_of(np.array([log.collision_type]))[0])]
            if log.collision_type >= 1
            else "other"
        )
    log.arrived, log.progress = bool(info["arrived"]), float(info["progress"])
    return log


def _prediction_wrapper(env: Any) -> Any:
    from tpsim.envs.predictions import PredictionObservation

    e = env
    while not isinstance(e, PredictionObservation):
        if not hasattr(e, "env"):
            raise TypeError("env is not wrapped in PredictionObservation")
        e = e.env
    return e


def evaluate(
    env_id: str,
    predictor: str,
    episodes: int,
    seed: int = 0,
    density: float = 1.0,
    max_steps: int | None = None,
    planner: str = "predictive",
    progress: bool = False,
    env_kwargs: dict[str, Any] | None = None,
    render: int = 0,
    clips: list[Any] | None = None,
    observation: str = "none",
    scenario_family: str | None = None,
) -> tuple[dict[str, Any], list[EpisodeLog]]:
    """Run ``episodes`` seeded episodes (seeds ``seed, seed+1, ...``) and summarize them.

    ``observation`` is the perception in the loop (an observation spec: ``none``, ``apollo``,
    ``apollo*2``, a TOML path); ``scenario_family`` one of the env's families (its default if None).

    With ``render = N`` and a list ``clips``, the first N episodes are recorded: ``clips`` gets
    ``(seed, frames, road map)`` per episode, for ``tpsim.viz.animation.write_clip``.

    Latency figures are wall time and vary between runs; every other figure is determined by the seeds.
    """
    import gymnasium as gym

    from tpsim.errors import TpsimError

    if planner != "predictive":
        raise TpsimError(f"unknown planner {planner!r} (known: predictive)")
    from tpsim.planning.predictive import PlannerConfig, PredictiveSpeedPlanner

    kwargs = dict(env_kwargs or {})
    kwargs["observation"] = observation
    if scenario_family is not None:
        kwargs["scenario_family"] = scenario_family
    env = gym.make(env_id, predictor=predictor, density=density, **kwargs)
    base: Any = (
        env.unwrapped
    )  # a tpsim ego env: its config is a dict (highway) or a dataclass (SUMO)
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
    summary.update(
        {
            "env": env_id,
            "planner": planner,
            "predictor": predictor,
            "density": density,
            "observation": observation,
            "scenario_family": base.scenario_family,
            "seed": seed,
            "max_steps": max_steps,
            "wall_s": time.perf_counter() - t0,
        }
    )
    return summary, logs
