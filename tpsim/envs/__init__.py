"""Gymnasium envs for planning with predictions: the SUMO crossroad ego env, tpsim's highway-env
scenarios with an agent-driven ego (``highway``, ``families``), one episode core for both
(``episode``: progress, collision, fault, reward, info), perception in the loop (``perception``)
and ``PredictionObservation`` (the K nearest road users' predicted futures in the ego frame).
Ids are one table of specs (``registration.ENV_SPECS``), registered at ``import tpsim``; heavy
modules load only when an env is made.
"""

from tpsim.envs.registration import ENV_IDS, ENV_SPECS, register_envs

__all__ = ["ENV_IDS", "ENV_SPECS", "PredictionObservation", "register_envs"]


def __getattr__(name: str):
    if name == "PredictionObservation":
        from tpsim.envs.predictions import PredictionObservation

        return PredictionObservation
    raise AttributeError(name)
