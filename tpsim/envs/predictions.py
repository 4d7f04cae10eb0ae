"""``PredictionObservation``: add the predicted futures of the K nearest road users to an env's
observation."""

from __future__ import annotations

import time
from typing import Any

import gymnasium as gym
import numpy as np
from gymnasium import spaces

from tpsim.config import Range, check_number
from tpsim.datasets.windows import HORIZON_RANGE
from tpsim.envs.history import History
from tpsim.envs.perception import Perception
from tpsim.envs.road_users import RoadUsers, resample_path, road_user_source, to_ego_frame
from tpsim.format.tracks import category_of
from tpsim.models.predictors.base import Prediction, Predictor

N_CLASSES = 4  # tpsim.format.Category: vehicle, pedestrian, bicycle, other
POS_LIMIT = 250.0  # [m] ego-frame coordinates are clipped to +-POS_LIMIT (finite Box bounds)
VEL_LIMIT = 60.0  # [m/s]
SIZE_LIMIT = 30.0  # [m]
SIGMA_LIMIT = 100.0  # [m]
K_RANGE = Range(1, 1000)  # agents reported


def check_sizes(k: int, obs: int, pred: int) -> None:
    """``k``, ``obs`` and ``pred`` in their ranges (``obs``/``pred``: the checkpoint header's),
    before any array or env is made from them; else a ``TpsimError`` naming the argument."""
    for name, value, rng in (
        ("k", k, K_RANGE),
        ("obs", obs, HORIZON_RANGE),
        ("pred", pred, HORIZON_RANGE),
    ):
        check_number(value, f"PredictionObservation: {name}", rng, integer=True)


def prediction_space(k: int, pred: int, path_points: int, base: spaces.Space | None) -> spaces.Dict:
    """The flat ``Dict`` the wrapper returns (every entry a ``Box`` or ``MultiBinary``).

    ``base`` is the wrapped env's own observation space (kept under ``"base"`` if a Box, merged
    if a Dict); the other keys are described in ``PredictionObservation``.
    """
    f32 = np.float32

    def box(shape: tuple[int, ...], lim: float, low: float | None = None) -> spaces.Box:
        return spaces.Box(low=-lim if low is None else low, high=lim, shape=shape, dtype=f32)

    entries: dict[str, spaces.Space] = {}
    if isinstance(base, spaces.Dict):
        entries.update(base.spaces)
    elif base is not None:
        entries["base"] = base
    entries.update(
        {
            "ego": box((4,), POS_LIMIT, low=0.0),
            "ego_path": box((path_points, 2), POS_LIMIT),
            "agent_xy": box((k, 2), POS_LIMIT),
            "agent_velocity": box((k, 2), VEL_LIMIT),
            "agent_heading": box((k,), float(np.pi)),
            "agent_size": box((k, 2), SIZE_LIMIT, low=0.0),
            "agent_class": box((k, N_CLASSES), 1.0, low=0.0),
            "pred_xy": box((k, pred, 2), POS_LIMIT),
            "pred_sigma": box((k, pred, 3), SIGMA_LIMIT, low=-1.0),
            "has_sigma": spaces.MultiBinary(1),
            "valid": spaces.MultiBinary(k),
        }
    )
    return spaces.Dict(entries)


def rotate_gaussian(g: np.ndarray, heading: float) -> np.ndarray:
    """``[..., 3]`` (sigma_x, sigma_y, rho) in the ego frame of the world-frame Gaussians ``g``
    ``[..., 5]``."""
    sx, sy, rho = g[..., 2], g[..., 3], g[..., 4]
    cxy = rho * sx * sy
    c, s = np.cos(heading), np.sin(heading)
    # R = [[c, s], [-s, c]] maps world to ego; Sigma_ego = R Sigma R^T
    vxx = c * c * sx**2 + 2 * c * s * cxy + s * s * sy**2
    vyy = s * s * sx**2 - 2 * c * s * cxy + c * c * sy**2
    vxy = -c * s * sx**2 + (c * c - s * s) * cxy + c * s * sy**2
    ex, ey = np.sqrt(np.maximum(vxx, 0.0)), np.sqrt(np.maximum(vyy, 0.0))
    r = np.where(ex * ey > 1e-12, vxy / np.maximum(ex * ey, 1e-12), 0.0)
    return np.stack([ex, ey, np.clip(r, -1.0, 1.0)], axis=-1)


class PredictionObservation(gym.ObservationWrapper):
    """Keeps a 2 Hz history of every road user, runs ``predictor`` and adds its forecasts.

    The wrapped env must step at the predictor's frame rate (0.5 s) and implement
    ``road_users()`` (``tpsim.envs.road_users``). Added keys, all in the ego frame (x forward,
    y left, metres) for the ``k`` nearest road users within ``radius`` (nearest first, padding
    rows zero with ``valid`` 0):

    - ``ego`` ``[4]``: speed [m/s], length, width [m], distance to a required stop (red
      light) [m], ``POS_LIMIT`` when none; ``ego_path`` ``[path_points, 2]``: the
      ego's route ahead, ``path_step`` metres apart (straight ahead when the env gives none);
    - ``agent_xy``, ``agent_velocity`` ``[k, 2]``, ``agent_heading`` ``[k]`` [rad],
      ``agent_size`` ``[k, 2]`` (length, width), ``agent_class`` ``[k, 4]`` one-hot Category;
    - ``pred_xy`` ``[k, pred, 2]``: predicted centres 0.5 s, 1 s, ... ahead;
      ``pred_sigma`` ``[k, pred, 3]`` (sigma_x, sigma_y, rho) where ``has_sigma`` is 1;
    - ``valid`` ``[k]``.

    With a ``perception`` (``tpsim.envs.perception``) every road user passes through the
    observation model before anything else sees it: the history, the predictor and these keys
    hold what the ego perceived (``last_users``); the simulator's truth stays in ``last_truth``
    for collisions, fault and scoring.

    ``latencies`` holds the wall time [s] of every predictor call (kept out of ``info`` so
    seeded episodes stay identical).
    """

    def __init__(
        self,
        env: gym.Env,
        predictor: Predictor,
        k: int = 8,
        obs: int = 4,
        pred: int = 6,
        radius: float = 60.0,  # [m] agents farther away are not reported
        path_points: int = 32,
        path_step: float = 2.5,  # [m]
        perception: Perception | None = None,
    ) -> None:
        check_sizes(k, obs, pred)
        super().__init__(env)
        self.source = road_user_source(env)
        self.predictor = predictor
        self.k, self.obs, self.pred = k, obs, pred
        self.radius, self.path_points, self.path_step = radius, path_points, path_step
        self.history = History(obs)
        self.perception = perception or Perception("none")
        self.latencies: list[float] = []
        self.last_users: RoadUsers | None = None  # what the ego perceived
        self.last_truth: RoadUsers | None = None  # what was there
        self.last_prediction: Prediction | None = None
        self.last_ids: np.ndarray = np.zeros(0, dtype=np.int64)
        self.last_scene_ids: np.ndarray = np.zeros(0, dtype=np.int64)  # rows of last_prediction
        bind = getattr(predictor, "bind", None)
        if callable(bind):
            bind(self.source, self.history, self.perception.true_key)
        self.observation_space = prediction_space(k, pred, path_points, env.observation_space)

    def reset(self, *, seed: int | None = None, options: dict[str, Any] | None = None):
        self.history.reset()
        self.perception.reset(seed)
        reseed = getattr(self.predictor, "reseed", None)
        if callable(reseed) and seed is not None:
            reseed(
                seed
            )  # a noisy predictor's noise depends on the episode, not on the order of episodes
        return super().reset(seed=seed, options=options)

    def observation(self, observation: Any) -> dict[str, np.ndarray]:
        truth = self.source.road_users()
        users = self.perception.apply(truth)
        ids = self.history.push(users)
        scene = self.history.scene()
        t0 = time.perf_counter()
        prediction = self.predictor.predict(scene, self.pred)
        self.latencies.append(time.perf_counter() - t0)
        self.last_users, self.last_truth, self.last_prediction, self.last_ids = (
            users,
            truth,
            prediction,
            ids,
        )
        self.last_scene_ids = scene.object_id
        out = self._agents(users, ids, scene.object_id, prediction)
        base = self.env.observation_space
        if isinstance(base, spaces.Dict):
            out.update({key: np.array(v, copy=True) for key, v in observation.items()})
        else:
            out["base"] = np.array(observation, dtype=base.dtype, copy=True)
        return out

    def _agents(
        self, users: RoadUsers, ids: np.ndarray, scene_ids: np.ndarray, p: Prediction
    ) -> dict[str, np.ndarray]:
        k, pred = self.k, self.pred
        ego_xy, ego_h = users.ego_xy, users.ego_heading
        f32 = np.float32
        out = {
            "ego": np.clip(
                np.array([users.ego_speed, users.ego_length, users.ego_width, users.stop_distance]),
                0.0,
                POS_LIMIT,
            ).astype(f32),
            "ego_path": np.clip(
                to_ego_frame(self._path(users), ego_xy, ego_h), -POS_LIMIT, POS_LIMIT
            ).astype(f32),
            "agent_xy": np.zeros((k, 2), f32),
            "agent_velocity": np.zeros((k, 2), f32),
            "agent_heading": np.zeros(k, f32),
            "agent_size": np.zeros((k, 2), f32),
            "agent_class": np.zeros((k, N_CLASSES), f32),
            "pred_xy": np.zeros((k, pred, 2), f32),
            "pred_sigma": np.zeros((k, pred, 3), f32),
            "has_sigma": np.array([p.gaussian is not None], dtype=np.int8),
            "valid": np.zeros(k, np.int8),
        }
        if len(users) == 0:
            return out
        dist = np.linalg.norm(users.xy - ego_xy, axis=1)
        order = [j for j in np.argsort(dist, kind="stable") if dist[j] <= self.radius][:k]
        if not order:
            return out
        sel = np.array(order)
        rows = np.searchsorted(scene_ids, ids[sel])
        mean = p.mean[rows].copy()
        # a model may leave NaN (e.g. an agent seen once); hold the current position there
        cur = users.xy[sel]
        mean = np.where(np.isnan(mean), cur[:, None, :], mean)
        n = len(sel)
        c, s = np.cos(ego_h), np.sin(ego_h)
        vel = users.velocity[sel]
        out["agent_xy"][:n] = np.clip(to_ego_frame(cur, ego_xy, ego_h), -POS_LIMIT, POS_LIMIT)
        out["agent_velocity"][:n] = np.clip(
            np.stack([c * vel[:, 0] + s * vel[:, 1], -s * vel[:, 0] + c * vel[:, 1]], 1),
            -VEL_LIMIT,
            VEL_LIMIT,
        )
        out["agent_heading"][:n] = np.angle(np.exp(1j * (users.heading[sel] - ego_h)))
        out["agent_size"][:n] = np.clip(
            np.stack([users.length[sel], users.width[sel]], 1), 0.0, SIZE_LIMIT
        )
        out["agent_class"][np.arange(n), category_of(users.object_type[sel])] = 1.0
        out["pred_xy"][:n] = np.clip(to_ego_frame(mean, ego_xy, ego_h), -POS_LIMIT, POS_LIMIT)
        if p.gaussian is not None:
            g = np.nan_to_num(p.gaussian[rows], nan=0.0)
            sig = rotate_gaussian(g, ego_h)
            sig[..., :2] = np.clip(sig[..., :2], 0.0, SIGMA_LIMIT)
            out["pred_sigma"][:n] = sig
        out["valid"][:n] = 1
        return out

    def _path(self, users: RoadUsers) -> np.ndarray:
        if users.ego_path is not None and len(users.ego_path) >= 2:
            return resample_path(users.ego_path, 0.0, self.path_step, self.path_points)
        ahead = np.array([np.cos(users.ego_heading), np.sin(users.ego_heading)])
        return users.ego_xy + self.path_step * np.arange(self.path_points)[:, None] * ahead
