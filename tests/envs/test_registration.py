"""Every registered id, in every scenario family and with perception in the loop, passes gymnasium's
and Stable-Baselines3's env checkers; make_vec works."""

import warnings

import gymnasium as gym
import numpy as np
import pytest
from gymnasium.utils.env_checker import check_env

import tpsim  # noqa: F401
from tpsim.envs.registration import ENV_IDS, ENV_SPECS

CASES = [(s.id, f) for s in ENV_SPECS for f in s.families]


@pytest.mark.parametrize(
    ("env_id", "family"), CASES, ids=[f"{i.split('/')[-1]}-{f}" for i, f in CASES]
)
def test_env_checkers(env_id, family):
    from stable_baselines3.common.env_checker import check_env as sb3_check_env

    env = gym.make(
        env_id, predictor="cv", density=0.5, scenario_family=family, observation="apollo"
    )
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")  # "env is wrapped" notes; errors still raise
        check_env(env, skip_render_check=True)
        sb3_check_env(env, warn=False)
    env.close()


def test_unknown_family_is_refused_naming_the_known_ones():
    from tpsim.errors import TpsimError

    with pytest.raises(TpsimError, match="is not one of mixed, left_turn"):
        gym.make("tpsim/Crossroad-v0", scenario_family="roundabout")


def test_reregistration_is_a_no_op():
    from tpsim.envs import register_envs

    register_envs()
    assert all(i in gym.registry for i in ENV_IDS)


def test_second_sumo_env_in_one_process_is_refused():
    from tpsim.errors import TpsimError

    a = gym.make("tpsim/Crossroad-v0", predictor="none", density=0.3)
    b = gym.make("tpsim/Crossroad-v0", predictor="none", density=0.3)
    a.reset(seed=0)
    with pytest.raises(TpsimError, match="one simulation per process"):
        b.reset(seed=0)
    b.close()  # closing the env that never started leaves the other's simulation alone
    a.step(np.zeros(1, np.float32))
    a.close()


def test_async_vector_env_with_two_sumo_envs_steps():
    envs = gym.make_vec(
        "tpsim/Crossroad-v0",
        num_envs=2,
        vectorization_mode="async",
        vector_kwargs={"context": "fork"},
        predictor="cv",
        density=0.5,
    )
    obs, _ = envs.reset(seed=[0, 1])
    assert obs["pred_xy"].shape == (2, 8, 6, 2)
    for _ in range(3):
        obs, reward, term, trunc, info = envs.step(np.zeros((2, 1), np.float32))
    assert reward.shape == (2,) and obs["ego"].shape == (2, 4)
    assert not np.array_equal(obs["agent_xy"][0], obs["agent_xy"][1])  # two different simulations
    envs.close()


@pytest.mark.parametrize("env_id", ["tpsim/Crossroad-v0", "tpsim/HighwayPredict-v0"])
@pytest.mark.parametrize(
    ("kwargs", "message"),
    [
        (
            {"pred": 10**9},
            r"pred: must be in \[1, 1000\]",
        ),  # the checkpoint header's bound, before any array
        ({"obs": 0}, r"obs: must be in \[1, 1000\]"),
        ({"k": 10**7}, r"k: must be in \[1, 1000\]"),
    ],
)
def test_sizes_are_bounded_before_the_env_is_made(env_id: str, kwargs: dict, message: str) -> None:
    from tpsim.errors import TpsimError

    with pytest.raises(TpsimError, match=message):
        gym.make(env_id, predictor="cv", **kwargs)


@pytest.mark.parametrize("spec", [s for s in ENV_SPECS if s.kind == "highway"], ids=lambda s: s.id)
def test_the_time_limit_covers_every_familys_episode(spec) -> None:
    # the street's gymnasium TimeLimit (60 + 10 steps) once cut its 45 s episodes at 35 s, so the
    # oracle ran out of time 0.4 m before arrival while its observation still showed time left
    import importlib

    from tpsim.envs.highway import EGO_DEFAULTS

    module, name = spec.entry.split(":")
    cls = getattr(importlib.import_module(module), name)
    for family in spec.families:
        cfg = {**EGO_DEFAULTS, **cls.EGO_SCENARIO, **cls.FAMILIES[family]}
        assert cfg["episode_duration"] / 0.5 <= spec.max_steps, (spec.id, family)
