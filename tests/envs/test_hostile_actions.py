"""Bad actions and use after close: a clear error from every registered env, never NaN or a crash
inside."""

from __future__ import annotations

import warnings

import gymnasium as gym
import numpy as np
import pytest

import tpsim  # noqa: F401
from tpsim.envs.registration import ENV_IDS
from tpsim.envs.road_users import action_to_accel
from tpsim.errors import TpsimError

BAD_ACTIONS = {
    "nan": (np.array([np.nan], dtype=np.float32), "finite"),
    "inf": (np.array([np.inf], dtype=np.float32), "finite"),
    "-inf": (np.array([-np.inf], dtype=np.float32), "finite"),
    "two values": (np.array([0.1, 0.2], dtype=np.float32), "shape (1,)"),
    "empty": (np.zeros(0, dtype=np.float32), "shape (1,)"),
    "nested": (np.zeros((1, 1), dtype=np.float32), "shape (1,)"),
    "text": ("fast", "number"),
    "none": (None, "finite"),
}


@pytest.mark.parametrize("case", list(BAD_ACTIONS))
def test_action_to_accel_refuses(case: str) -> None:
    action, message = BAD_ACTIONS[case]
    with pytest.raises(ValueError, match=message.replace("(", r"\(").replace(")", r"\)")):
        action_to_accel(action)


def test_action_to_accel_accepts_scalars_and_clips() -> None:
    assert action_to_accel(0.0) == 0.0
    assert action_to_accel(np.array([5.0])) == action_to_accel(1.0) > 0
    assert action_to_accel(np.float32(-7)) == action_to_accel([-1.0]) < 0


def _bad_actions_then_close(env_id: str) -> None:
    """The checks of the test below (module level: the SUMO env runs them in a worker of its
    own)."""
    env = gym.make(env_id, predictor="none", density=0.3).unwrapped
    env.reset(seed=0)
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        for action, _ in BAD_ACTIONS.values():
            with pytest.raises(ValueError, match="action must"):
                env.step(action)
        obs, reward, *_ = env.step(
            np.array([0.5], dtype=np.float32)
        )  # the refusals changed nothing
    assert np.isfinite(reward) and env.observation_space.contains(obs)
    env.close()
    with pytest.raises(TpsimError, match="needs reset"):
        env.step(np.array([0.0], dtype=np.float32))
    env.close()  # closing twice is harmless


@pytest.mark.parametrize("env_id", ENV_IDS)
def test_env_refuses_bad_actions_then_steps_and_refuses_step_after_close(env_id: str) -> None:
    if "Crossroad" in env_id:
        # libsumo keeps state across close()/start() within a process, and other tests expect this
        # process's first SUMO env to be theirs: run the SUMO env in a fresh worker
        from tpsim.simulators.process import run_in_process

        run_in_process(_bad_actions_then_close, env_id, what="Crossroad check")
    else:
        _bad_actions_then_close(env_id)
