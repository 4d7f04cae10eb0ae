"""Perception in the loop: the predictor and the planner see the observation model's report, the
truth stays for scoring; same seed, same noise; the traffic of a seed does not depend on it."""

from __future__ import annotations

import gymnasium as gym
import numpy as np
from gymnasium import spaces

from tpsim.envs.perception import Perception
from tpsim.envs.predictions import PredictionObservation
from tpsim.envs.road_users import RoadUsers
from tpsim.format.tracks import AgentType
from tpsim.models.predictors.registry import make_predictor


class Convoy(gym.Env):
    """Ten cars driving +x at 8 m/s, 5 m to the ego's left; the ego stands at the origin."""

    metadata = {"render_modes": []}
    observation_space = spaces.Box(0.0, 1.0, shape=(1,), dtype=np.float32)
    action_space = spaces.Box(-1.0, 1.0, shape=(1,), dtype=np.float32)

    def reset(self, *, seed=None, options=None):
        super().reset(seed=seed)
        self.t = 0
        return np.zeros(1, np.float32), {}

    def step(self, action):
        self.t += 1
        return np.zeros(1, np.float32), 0.0, False, self.t >= 40, {}

    def road_users(self) -> RoadUsers:
        n = 10
        x = -40.0 + 8.0 * 0.5 * self.t + 8.0 * np.arange(n)
        return RoadUsers(
            time=0.5 * self.t,
            keys=tuple(f"car{i}" for i in range(n)),
            object_type=np.full(n, AgentType.SMALL_VEHICLE),
            xy=np.stack([x, np.full(n, 5.0)], axis=1),
            heading=np.zeros(n),
            velocity=np.tile([8.0, 0.0], (n, 1)),
            length=np.full(n, 4.6),
            width=np.full(n, 1.8),
            ego_xy=np.zeros(2),
            ego_heading=0.0,
            ego_speed=0.0,
            ego_length=4.6,
            ego_width=1.8,
        )


def _episode(spec: str, seed: int, steps: int = 15) -> tuple[list[dict], PredictionObservation]:
    env = PredictionObservation(Convoy(), make_predictor("cv"), k=6, perception=Perception(spec))
    out = [env.reset(seed=seed)[0]]
    for _ in range(steps):
        out.append(env.step(np.zeros(1, np.float32))[0])
    return out, env


def test_same_seed_same_noise_and_the_truth_is_kept():
    a, env = _episode("apollo", 5)
    b, _ = _episode("apollo", 5)
    c, _ = _episode("apollo", 6)
    for x, y in zip(a, b, strict=True):
        for key in x:
            np.testing.assert_array_equal(x[key], y[key])
    assert any(not np.array_equal(x["agent_xy"], y["agent_xy"]) for x, y in zip(a, c, strict=True))
    truth, seen = env.last_truth, env.last_users
    assert truth.keys[0] == "car0" and all(
        isinstance(k, tuple) and k[0].startswith("car") for k in seen.keys
    )
    assert np.allclose(truth.xy[:, 1], 5.0)  # the truth is the simulator's, exact
    assert not np.allclose(seen.xy[:, 1], 5.0)  # what the ego saw is not
    assert all(env.perception.true_key(k) in truth.keys for k in seen.keys)


def test_none_is_exactly_the_env_without_perception():
    plain = PredictionObservation(Convoy(), make_predictor("cv"), k=6)
    ref = [plain.reset(seed=1)[0]] + [plain.step(np.zeros(1, np.float32))[0] for _ in range(10)]
    got, env = _episode("none", 1, 10)
    for x, y in zip(ref, got, strict=True):
        for key in x:
            np.testing.assert_array_equal(x[key], y[key])
    assert env.last_users is env.last_truth
    # the same seed with perception: the agent sees something else, the simulator's truth is the
    # same
    seen, env_a = _episode("apollo", 1, 10)
    assert any(
        not np.array_equal(x["agent_xy"], y["agent_xy"]) for x, y in zip(ref, seen, strict=True)
    )
    np.testing.assert_array_equal(env_a.last_truth.xy, plain.last_truth.xy)


def test_noise_makes_cv_forecasts_worse_and_jumpier():
    """CV on perceived tracks: its forecast for the same instant moves far more between steps."""
    from tpsim.planning.loop_ade import ForecastConsistency

    jit = {}
    for spec in ("none", "apollo*2"):
        _, env = _episode(spec, 0, 0)
        fc = ForecastConsistency()
        for _ in range(20):
            env.step(np.zeros(1, np.float32))
            users, p = env.last_users, env.last_prediction
            rows = np.searchsorted(env.last_scene_ids, env.last_ids)
            fc.update(
                {
                    k: p.mean[r]
                    for k, r in zip(users.keys, rows, strict=True)
                    if np.isfinite(p.mean[r]).all()
                }
            )
        jit[spec] = fc.mean
    assert jit["none"] < 1e-9 < 0.1 < jit["apollo*2"]


def test_sumo_traffic_of_a_seed_does_not_depend_on_perception():
    """The perception draws from its own stream: the simulator's state after reset is the same."""
    truths = {}
    for spec in ("none", "apollo"):
        env = gym.make("tpsim/Crossroad-v0", predictor="none", density=0.5, observation=spec)
        env.reset(seed=4)
        for _ in range(3):
            env.step(np.zeros(1, np.float32))
        truths[spec] = env.unwrapped.road_users()
        env.close()
    a, b = truths["none"], truths["apollo"]
    assert a.keys == b.keys
    np.testing.assert_array_equal(a.xy, b.xy)
