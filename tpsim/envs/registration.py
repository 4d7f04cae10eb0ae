"""Gymnasium ids of tpsim's envs; ``register_envs()`` runs at ``import tpsim`` (cheap: strings only).

Each id makes the ego env wrapped in ``PredictionObservation`` with the predictor named by
``predictor`` (``none``/``still``, ``cv``, ``kalman``, ``trafficpredict``, ``oracle``, or a
checkpoint path): ``gymnasium.make("tpsim/Crossroad-v0", predictor="oracle", density=2.0)``.
"""

from __future__ import annotations

from typing import Any

ENV_IDS = ("tpsim/Crossroad-v0", "tpsim/HighwayPredict-v0", "tpsim/IntersectionPredict-v0")
_ENTRY = {
    "tpsim/Crossroad-v0": "tpsim.envs.registration:make_crossroad",
    "tpsim/HighwayPredict-v0": "tpsim.envs.registration:make_highway",
    "tpsim/IntersectionPredict-v0": "tpsim.envs.registration:make_intersection",
}
_STEPS = {"tpsim/Crossroad-v0": 160, "tpsim/HighwayPredict-v0": 60, "tpsim/IntersectionPredict-v0": 50}


def register_envs() -> None:
    """Register every tpsim id with gymnasium (idempotent)."""
    from gymnasium.envs.registration import register, registry

    for env_id, entry in _ENTRY.items():
        if env_id not in registry:
            register(id=env_id, entry_point=entry, max_episode_steps=_STEPS[env_id] + 10,
                     kwargs={"predictor": "cv", "k": 8})


def _wrap(env: Any, predictor: str, k: int, obs: int, pred: int) -> Any:
    from tpsim.envs.observation import PredictionObservation
    from tpsim.envs.oracle import make_env_predictor

    return PredictionObservation(env, make_env_predictor(predictor, obs, pred), k=k, obs=obs, pred=pred)


def make_crossroad(predictor: str = "cv", k: int = 8, obs: int = 4, pred: int = 6, density: float = 1.0,
                   config: dict | None = None, render_mode: str | None = None) -> Any:
    """``tpsim/Crossroad-v0``: the SUMO ego env (``tpsim.envs.sumo_ego``) with predictions."""
    from tpsim.envs.observation import check_sizes
    from tpsim.envs.sumo_ego import CrossroadEnv

    check_sizes(k, obs, pred)  # before SUMO starts
    return _wrap(CrossroadEnv({**(config or {}), "density": density}, render_mode=render_mode), predictor, k, obs, pred)


def make_highway(predictor: str = "cv", k: int = 8, obs: int = 4, pred: int = 6, density: float = 1.0,
                 config: dict | None = None, render_mode: str | None = None) -> Any:
    """``tpsim/HighwayPredict-v0``: tpsim's mixed-traffic highway (``tpsim.envs.highway``) with predictions."""
    from tpsim.envs.highway import HighwayPredictEnv
    from tpsim.envs.observation import check_sizes

    check_sizes(k, obs, pred)
    return _wrap(HighwayPredictEnv(config, render_mode=render_mode, density=density), predictor, k, obs, pred)


def make_intersection(predictor: str = "cv", k: int = 8, obs: int = 4, pred: int = 6, density: float = 1.0,
                      config: dict | None = None, render_mode: str | None = None) -> Any:
    """``tpsim/IntersectionPredict-v0``: tpsim's mixed-traffic junction with predictions."""
    from tpsim.envs.highway import IntersectionPredictEnv
    from tpsim.envs.observation import check_sizes

    check_sizes(k, obs, pred)
    return _wrap(IntersectionPredictEnv(config, render_mode=render_mode, density=density), predictor, k, obs, pred)


# gymnasium reads render modes from the creator before calling it
make_crossroad.metadata = {"render_modes": []}  # type: ignore[attr-defined]
make_highway.metadata = {"render_modes": []}  # type: ignore[attr-defined]
make_intersection.metadata = {"render_modes": []}  # type: ignore[attr-defined]
