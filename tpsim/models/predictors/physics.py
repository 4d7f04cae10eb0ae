"""Physics baselines: stand-still, constant velocity (two variants) and a constant-velocity Kalman
filter."""

from __future__ import annotations

import numpy as np

from tpsim.datasets.windows import Scene
from tpsim.format.tracks import Category, category_of
from tpsim.models.predictors.base import Prediction, Predictor


def last_positions(scene: Scene) -> np.ndarray:
    """``[N, 2]`` position in the last observed frame (NaN for agents absent there)."""
    return scene.positions[:, -1]


def velocity(scene: Scene, window: bool) -> np.ndarray:
    """``[N, 2]`` velocity [m/s]: over the last two observed points, or over all observed points.

    Gaps are allowed (the time between the points is used); an agent seen in one frame only,
    or absent in the last frame, gets zero velocity.
    """
    present = scene.present
    n, obs = present.shape
    steps = np.arange(obs)
    last = np.where(present, steps, -1).max(axis=1)
    if window:
        first = np.where(present, steps, obs).min(axis=1)
    else:
        # the latest present frame before the last one
        before = np.where(present & (steps < last[:, None]), steps, -1)
        first = before.max(axis=1)
    ok = (first >= 0) & (last > first) & present[:, -1]
    rows = np.arange(n)
    p_last = scene.positions[rows, np.clip(last, 0, obs - 1)]
    p_first = scene.positions[rows, np.clip(first, 0, obs - 1)]
    dt = np.maximum(last - first, 1)[:, None] * scene.frame_dt
    v = np.where(ok[:, None], (p_last - p_first) / dt, 0.0)
    return v


def _rollout(p0: np.ndarray, v: np.ndarray, pred: int, dt: float) -> np.ndarray:
    t = dt * np.arange(1, pred + 1)
    return p0[:, None, :] + v[:, None, :] * t[None, :, None]


class StandStill(Predictor):
    """Every agent stays where it was last seen."""

    name = "still"

    def predict(self, scene: Scene, pred: int) -> Prediction:
        return Prediction(mean=np.repeat(last_positions(scene)[:, None], pred, axis=1))


class ConstantVelocity(Predictor):
    """Constant velocity from the last two observed frames (``window=False``) or the whole
    window."""

    def __init__(self, window: bool = False) -> None:
        self.window = window
        self.name = "cv-window" if window else "cv"

    def predict(self, scene: Scene, pred: int) -> Prediction:
        v = velocity(scene, self.window)
        return Prediction(mean=_rollout(last_positions(scene), v, pred, scene.frame_dt))


# Process noise: white acceleration [m/s^2] per Category, measurement noise [m].
_ACCEL_SIGMA = {
    Category.VEHICLE: 2.0,
    Category.PEDESTRIAN: 0.7,
    Category.BICYCLE: 1.2,
    Category.OTHER: 1.5,
}
_MEAS_SIGMA = 0.15


class KalmanCV(Predictor):
    """Constant-velocity Kalman filter (state x, y, vx, vy) run over the observed frames.

    The filtered state is propagated ``pred`` steps; its position covariance gives the
    predicted Gaussian, so the model supports ``--samples``. Noise levels are per class.
    """

    name = "kalman"

    def predict(self, scene: Scene, pred: int) -> Prediction:
        n, obs = scene.present.shape
        dt = scene.frame_dt
        f = np.eye(4)
        f[0, 2] = f[1, 3] = dt
        g = np.array([[dt**2 / 2, 0], [0, dt**2 / 2], [dt, 0], [0, dt]])
        q_unit = g @ g.T
        acc = (
            np.array([_ACCEL_SIGMA[Category(c)] for c in category_of(scene.object_type)])
            if n
            else np.zeros(0)
        )
        q = acc[:, None, None] ** 2 * q_unit[None]
        r = np.eye(2) * _MEAS_SIGMA**2
        h = np.eye(2, 4)
        x = np.zeros((n, 4))
        p = np.tile(np.diag([1.0, 1.0, 25.0, 25.0]), (n, 1, 1))
        started = np.zeros(n, dtype=bool)
        for t in range(obs):
            seen = scene.present[:, t]
            z = np.nan_to_num(scene.positions[:, t])
            # initialise on first sight; predict then update afterwards
            new = seen & ~started
            x[new, :2] = z[new]
            x_pred = x @ f.T
            p_pred = f @ p @ f.T + q
            upd = seen & started
            s = p_pred[:, :2, :2] + r
            k = p_pred[:, :, :2] @ np.linalg.inv(s)
            innov = z - x_pred[:, :2]
            x_upd = x_pred + (k @ innov[..., None])[..., 0]
            p_upd = (np.eye(4) - k @ h) @ p_pred
            x = np.where(
                upd[:, None], x_upd, np.where(started[:, None] & ~seen[:, None], x_pred, x)
            )
            p = np.where(
                upd[:, None, None],
                p_upd,
                np.where(started[:, None, None] & ~seen[:, None, None], p_pred, p),
            )
            started |= seen
        means = np.zeros((n, pred, 2))
        gauss = np.zeros((n, pred, 5))
        for t in range(pred):
            x = x @ f.T
            p = f @ p @ f.T + q
            means[:, t] = x[:, :2]
            sx, sy = np.sqrt(p[:, 0, 0]), np.sqrt(p[:, 1, 1])
            gauss[:, t] = np.stack([x[:, 0], x[:, 1], sx, sy, p[:, 0, 1] / (sx * sy)], axis=1)
        gone = ~scene.current
        means[gone] = np.nan
        gauss[gone] = np.nan
        return Prediction(mean=means, gaussian=gauss)
