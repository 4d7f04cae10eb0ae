"""PredictionObservation on a scripted scene: a pedestrian walking straight gets a straight path."""

import gymnasium as gym
import numpy as np
from gymnasium import spaces

from tpsim.envs.predictions import PredictionObservation
from tpsim.envs.road_users import RoadUsers
from tpsim.format.tracks import AgentType
from tpsim.models.predictors.registry import make_predictor


class ScriptedEnv(gym.Env):
    """The ego stands at (10, 5) facing +y; a pedestrian walks +x at 1.4 m/s from (0, 15)."""

    metadata = {"render_modes": []}
    observation_space = spaces.Box(0.0, 1.0, shape=(1,), dtype=np.float32)
    action_space = spaces.Box(-1.0, 1.0, shape=(1,), dtype=np.float32)

    def reset(self, *, seed=None, options=None):
        super().reset(seed=seed)
        self.t = 0
        return np.zeros(1, np.float32), {}

    def step(self, action):
        self.t += 1
        return np.zeros(1, np.float32), 0.0, False, self.t >= 20, {}

    def road_users(self) -> RoadUsers:
        x = 0.0 + 1.4 * 0.5 * self.t
        return RoadUsers(
            time=0.5 * self.t,
            keys=("walker",),
            object_type=np.array([AgentType.PEDESTRIAN]),
            xy=np.array([[x, 15.0]]),
            heading=np.array([0.0]),
            velocity=np.array([[1.4, 0.0]]),
            length=np.array([0.4]),
            width=np.array([0.5]),
            ego_xy=np.array([10.0, 5.0]),
            ego_heading=np.pi / 2,
            ego_speed=0.0,
            ego_length=4.6,
            ego_width=1.8,
        )


def test_straight_walker_has_straight_prediction_in_ego_frame():
    env = PredictionObservation(ScriptedEnv(), make_predictor("cv"), k=3)
    obs, _ = env.reset(seed=0)
    for _ in range(4):
        obs, *_ = env.step(env.action_space.sample())
    assert obs in env.observation_space
    assert obs["valid"].tolist() == [1, 0, 0]
    assert obs["agent_class"][0].tolist() == [0, 1, 0, 0]  # pedestrian
    path = obs["pred_xy"][0].astype(np.float64)  # [6, 2]
    # the walker goes +x in the world = -y (to the ego's right) in the ego frame, 0.7 m a step,
    # at a constant 10 m ahead
    np.testing.assert_allclose(path[:, 0], 10.0, atol=1e-4)
    np.testing.assert_allclose(np.diff(path[:, 1]), -0.7, atol=1e-4)
    now = obs["agent_xy"][0]
    np.testing.assert_allclose(now, [10.0, 10.0 - 2.8], atol=1e-4)
    assert obs["has_sigma"][0] == 0
    # a straight line: every point on the line through the first and last
    d = path[-1] - path[0]
    cross = d[0] * (path[:, 1] - path[0, 1]) - d[1] * (path[:, 0] - path[0, 0])
    assert np.abs(cross).max() < 1e-3


def test_kalman_uncertainty_is_rotated_into_the_ego_frame():
    env = PredictionObservation(ScriptedEnv(), make_predictor("kalman"), k=2)
    obs, _ = env.reset(seed=0)
    for _ in range(4):
        obs, *_ = env.step(env.action_space.sample())
    assert obs["has_sigma"][0] == 1
    sig = obs["pred_sigma"][0]
    assert np.all(np.diff(sig[:, 0]) > 0) and np.all(sig[:, :2] > 0)  # grows with the horizon
