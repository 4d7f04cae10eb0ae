"""tpsim's gymnasium ids: one table of env specs (``ENV_SPECS``), registered at ``import tpsim``
(cheap: strings only; each simulator loads when its env is made).

Every id makes the ego env wrapped in ``PredictionObservation`` with the predictor named by
``predictor`` (``none``/``still``, ``cv``, ``kalman``, ``trafficpredict``, ``oracle``,
``<spec>+noise<sigma>`` or a checkpoint path) and the perception named by ``observation``
(``none``, ``apollo``, ``apollo*2``, a TOML path; ``observation_level`` multiplies its level):
``gymnasium.make("tpsim/Crossroad-v0", predictor="trafficpredict", observation="apollo",
scenario_family="left_turn")``. ``scenario_family`` is one of the spec's ``families`` (the
first is the default).
"""

from __future__ import annotations

import functools
import importlib
from dataclasses import dataclass
from typing import Any


@dataclass(frozen=True)
class EgoEnvSpec:
    """One tpsim ego env: its id, the class (``module:Class``) that simulates it, its step limit,
    the scenario families it offers (the first is the default) and its render modes."""

    id: str
    entry: str
    # env steps of 0.5 s in the env's time limit (its longest episode_duration over 0.5 s;
    # gymnasium's TimeLimit gets 10 more, so that the env's own truncation comes first)
    max_steps: int
    families: tuple[str, ...]
    render_modes: tuple[str, ...] = ()
    kind: str = (
        "highway"  # "sumo" (config dataclass, density in the config) or "highway" (config dict)
    )


ENV_SPECS: tuple[EgoEnvSpec, ...] = (
    EgoEnvSpec(
        "tpsim/Crossroad-v0",
        "tpsim.envs.sumo_ego:CrossroadEnv",
        160,
        ("mixed", "left_turn"),
        kind="sumo",
    ),
    EgoEnvSpec(
        "tpsim/HighwayPredict-v0",
        "tpsim.envs.highway:HighwayPredictEnv",
        60,
        ("mixed",),
        ("rgb_array",),
    ),
    EgoEnvSpec(
        "tpsim/IntersectionPredict-v0",
        "tpsim.envs.highway:IntersectionPredictEnv",
        60,
        ("yielding", "left_turn"),
        ("rgb_array",),
    ),
    EgoEnvSpec(
        "tpsim/MergePredict-v0",
        "tpsim.envs.families:MergePredictEnv",
        70,
        ("dense_merge", "cyclist_merge"),
        ("rgb_array",),
    ),
    EgoEnvSpec(
        "tpsim/StreetPredict-v0",
        "tpsim.envs.families:StreetPredictEnv",
        90,
        ("pedestrian_stepout",),
        ("rgb_array",),
    ),
)
SPECS = {s.id: s for s in ENV_SPECS}
ENV_IDS = tuple(SPECS)


def register_envs() -> None:
    """Register every tpsim id with gymnasium (idempotent)."""
    from gymnasium.envs.registration import register, registry

    for spec in ENV_SPECS:
        if spec.id not in registry:
            creator = functools.partial(make_env, spec.id)
            creator.metadata = {"render_modes": list(spec.render_modes)}  # type: ignore[attr-defined]
            register(
                id=spec.id,
                entry_point=creator,
                max_episode_steps=spec.max_steps + 10,
                kwargs={"predictor": "cv", "k": 8},
            )


def make_env(
    env_id: str,
    predictor: str = "cv",
    k: int = 8,
    obs: int = 4,
    pred: int = 6,
    density: float = 1.0,
    observation: str = "none",
    observation_level: float = 1.0,
    scenario_family: str | None = None,
    config: dict | None = None,
    render_mode: str | None = None,
) -> Any:
    """The ego env of ``env_id`` (an ``ENV_SPECS`` id) in ``PredictionObservation``."""
    from tpsim.envs.oracle import make_env_predictor
    from tpsim.envs.perception import Perception
    from tpsim.envs.predictions import PredictionObservation, check_sizes
    from tpsim.errors import TpsimError

    check_sizes(k, obs, pred)  # before the simulator starts
    spec = SPECS[env_id]
    family = spec.families[0] if scenario_family is None else scenario_family
    if family not in spec.families:
        raise TpsimError(
            f"{env_id}: scenario_family {family!r} is not one of {', '.join(spec.families)}"
        )
    perception = Perception(
        observation, observation_level
    )  # a bad name or file fails before the simulator starts
    predict = make_env_predictor(predictor, obs, pred)
    module, name = spec.entry.split(":")
    cls = getattr(importlib.import_module(module), name)
    cfg = {**(config or {}), "scenario_family": family}
    if spec.kind == "sumo":
        env = cls({**cfg, "density": density}, render_mode=render_mode)
    else:
        env = cls(cfg, render_mode=render_mode, density=density)
    return PredictionObservation(env, predict, k=k, obs=obs, pred=pred, perception=perception)
