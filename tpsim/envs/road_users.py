"""The protocol envs implement so the prediction wrapper can see every road user.

An env exposes ``env.unwrapped.road_users() -> RoadUsers`` (everyone but the ego, plus the
ego pose) and, where the simulator can look ahead, ``env.unwrapped.lookahead(steps, ego_accel)``
(the same snapshot for each of the next ``steps`` env steps, the ego driving the given
accelerations, or holding its speed without them).
Positions are box centres in metres in a right-handed world frame; headings are radians,
counter-clockwise from +x, like ``tpsim.format.Tracks``.
"""

from __future__ import annotations

from collections.abc import Hashable
from dataclasses import dataclass
from typing import Protocol, runtime_checkable

import numpy as np

from tpsim.errors import TpsimError

# The common action of every tpsim env: u in [-1, 1] maps piecewise-linearly to an
# acceleration in [A_MIN, 0] (u <= 0) or [0, A_MAX] (u >= 0).
A_MIN = -6.0  # [m/s^2] full braking
A_MAX = 3.0  # [m/s^2] full throttle


def action_to_accel(action: np.ndarray | float) -> float:
    """Acceleration [m/s^2] of a normalised action ``u`` in ``[-1, 1]`` (shape ``[1]`` or scalar).

    Values outside ``[-1, 1]`` are clipped (what a policy's Gaussian samples need); a non-finite
    or non-numeric action, or one of another shape, is a ``ValueError`` that says so.
    """
    try:
        a = np.asarray(action, dtype=np.float64)
    except (TypeError, ValueError):
        raise ValueError(
            f"action must be a number or an array of shape (1,), got {action!r}"
        ) from None
    if a.shape not in ((), (1,)):
        raise ValueError(
            "action must have shape (1,) (the action space is Box(-1, 1, (1,))), "
            f"got shape {a.shape}"
        )
    u = float(a.reshape(-1)[0])
    if not np.isfinite(u):
        raise ValueError(f"action must be finite, got {u}")
    u = float(np.clip(u, -1.0, 1.0))
    return u * (-A_MIN if u < 0 else A_MAX)


def accel_to_action(accel: float) -> np.ndarray:
    """The normalised ``[1]`` float32 action for an acceleration [m/s^2] (clipped to the limits)."""
    a = float(np.clip(accel, A_MIN, A_MAX))
    return np.array([a / (-A_MIN) if a < 0 else a / A_MAX], dtype=np.float32)


@dataclass(frozen=True, eq=False)
class RoadUsers:
    """A snapshot of every road user other than the ego, and the ego itself.

    ``keys`` are simulator-stable hashable names (``N``); ``object_type`` ``[N]`` AgentType
    values; ``xy`` ``[N, 2]`` [m]; ``heading`` ``[N]`` [rad]; ``velocity`` ``[N, 2]`` [m/s];
    ``length``/``width`` ``[N]`` [m]. ``ego_path`` ``[M, 2]`` is the ego's route ahead (world
    frame, starting at the ego, points ~``path_step`` metres apart) or ``None`` when unknown.
    """

    time: float  # [s] simulation time
    keys: tuple[Hashable, ...]
    object_type: np.ndarray
    xy: np.ndarray
    heading: np.ndarray
    velocity: np.ndarray
    length: np.ndarray
    width: np.ndarray
    ego_xy: np.ndarray  # [2] [m]
    ego_heading: float  # [rad]
    ego_speed: float  # [m/s]
    ego_length: float  # [m]
    ego_width: float  # [m]
    ego_path: np.ndarray | None = None
    stop_distance: float = float(
        "inf"
    )  # [m] to where the ego must stop (red light), inf if nowhere

    def __len__(self) -> int:
        return len(self.keys)

    @property
    def ego_velocity(self) -> np.ndarray:
        """``[2]`` ego velocity [m/s]."""
        return self.ego_speed * np.array([np.cos(self.ego_heading), np.sin(self.ego_heading)])


@runtime_checkable
class RoadUserSource(Protocol):
    """What ``PredictionObservation`` needs from ``env.unwrapped``."""

    def road_users(self) -> RoadUsers:
        """Everyone now."""


@runtime_checkable
class LookaheadSource(Protocol):
    """Envs that can give the simulator's own future (for the ``oracle`` predictor)."""

    def lookahead(self, steps: int, ego_accel: np.ndarray | None = None) -> list[RoadUsers]:
        """Snapshots after each of the next ``steps`` env steps, the ego driving ``ego_accel``
        ``[steps]`` [m/s^2] (holding its speed if ``None``); state unchanged."""


def road_user_source(env: object) -> RoadUserSource:
    """``env.unwrapped`` if it implements ``road_users()``, else a clear error."""
    base = getattr(env, "unwrapped", env)
    if not isinstance(base, RoadUserSource):
        raise TpsimError(
            f"{type(base).__name__}: env has no road_users() method (see tpsim.envs.road_users)"
        )
    return base


def to_ego_frame(xy: np.ndarray, ego_xy: np.ndarray, ego_heading: float) -> np.ndarray:
    """Points ``[..., 2]`` [m] in the ego frame: x forward, y to the left, origin at the ego
    centre."""
    c, s = np.cos(ego_heading), np.sin(ego_heading)
    d = np.asarray(xy, dtype=np.float64) - ego_xy
    return np.stack([c * d[..., 0] + s * d[..., 1], -s * d[..., 0] + c * d[..., 1]], axis=-1)


def resample_path(points: np.ndarray, start: float, step: float, count: int) -> np.ndarray:
    """``[count, 2]`` points of the polyline ``points`` ``[P, 2]`` at arc lengths ``start + i *
    step`` [m].

    Beyond the polyline's end the last segment is extended straight.
    """
    seg = np.linalg.norm(np.diff(points, axis=0), axis=1)
    keep = np.concatenate([[True], seg > 1e-9])
    points = points[keep]
    if len(points) == 1:
        return np.repeat(points, count, axis=0)
    s = np.concatenate([[0.0], np.cumsum(np.linalg.norm(np.diff(points, axis=0), axis=1))])
    q = start + step * np.arange(count)
    out = np.stack([np.interp(q, s, points[:, 0]), np.interp(q, s, points[:, 1])], axis=1)
    beyond = q > s[-1]
    if beyond.any():
        d = points[-1] - points[-2]
        d = d / np.linalg.norm(d)
        out[beyond] = points[-1] + (q[beyond] - s[-1])[:, None] * d
    return out
