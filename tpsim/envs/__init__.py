"""Gymnasium envs for planning with predictions: the SUMO crossroad ego env, tpsim's highway-env
scenarios with an agent-driven ego, and ``PredictionObservation`` (the K nearest road users'
predicted futures in the ego frame). Ids are registered at ``import tpsim``; heavy modules
load only when an env is made.
"""

from tpsim.envs.registration import ENV_IDS, register_envs

__all__ = ["ENV_IDS", "PredictionObservation", "register_envs"]


def __getattr__(name: str):
    if name == "PredictionObservation":
        from tpsim.envs.observation import PredictionObservation

        return PredictionObservation
    raise AttributeError(name)
