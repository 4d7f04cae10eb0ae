"""Predictors: given a ``Scene``, forecast every current agent's next ``pred`` positions."""

from tpsim.models.base import Prediction, Predictor
from tpsim.models.registry import available_predictors, make_predictor

__all__ = ["Prediction", "Predictor", "available_predictors", "make_predictor"]
