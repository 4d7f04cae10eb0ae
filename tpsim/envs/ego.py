"""What every tpsim ego env shares: its observation ``[4]`` and its reward."""

from __future__ import annotations

import numpy as np
from gymnasium import spaces

from tpsim.envs.road_users import A_MAX, A_MIN


def ego_space(v_max: float, duration: float) -> spaces.Box:
    """``[4]`` float32: speed [m/s], last acceleration [m/s^2], route progress [0-1], time left [s]."""
    return spaces.Box(low=np.array([0.0, A_MIN, 0.0, 0.0], dtype=np.float32),
                      high=np.array([v_max, A_MAX, 1.0, duration], dtype=np.float32), dtype=np.float32)


def ego_observation(space: spaces.Box, speed: float, accel: float, progress: float, time_left: float) -> np.ndarray:
    """The ``[4]`` observation, clipped into ``space``."""
    x = np.array([speed, accel, progress, time_left], dtype=np.float32)
    return np.clip(x, space.low, space.high)


def ego_reward(progress: float, accel: float, collided: bool, v_ref: float, dt: float,
               comfort_weight: float = 0.1, collision_penalty: float = 10.0) -> float:
    """``progress / (v_ref * dt) - comfort_weight * (a / a_lim)^2 - collision_penalty * collided``.

    ``progress`` [m] along the route this step, ``accel`` [m/s^2] commanded, ``a_lim`` the
    limit on its side (``A_MAX`` or ``-A_MIN``).
    """
    lim = A_MAX if accel >= 0 else -A_MIN
    r = progress / (v_ref * dt) - comfort_weight * (accel / lim) ** 2
    return float(r - collision_penalty if collided else r)
