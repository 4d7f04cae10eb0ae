"""Predictors: given a ``Scene``, forecast every current agent's next ``pred`` positions."""

from tpsim.models.predictors.base import Prediction, Predictor
from tpsim.models.predictors.registry import available_predictors, make_predictor

__all__ = ["Prediction", "Predictor", "available_predictors", "make_predictor"]
