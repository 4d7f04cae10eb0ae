"""Scores: displacement errors per category (pure functions), whole-dataset evaluation, error strata."""

from tpsim.metrics.displacement import (
    CATEGORY_WEIGHTS,
    DisplacementMetric,
    displacement_errors,
    weighted_score,
)
from tpsim.metrics.evaluation import (
    EvalReport,
    evaluate_tracks,
    evaluate_windows,
    predictions_to_tracks,
)
from tpsim.metrics.strata import STRATA, AgentStrata, StrataMetric, strata_errors, window_strata

__all__ = [
    "CATEGORY_WEIGHTS",
    "STRATA",
    "AgentStrata",
    "DisplacementMetric",
    "EvalReport",
    "StrataMetric",
    "displacement_errors",
    "evaluate_tracks",
    "evaluate_windows",
    "predictions_to_tracks",
    "strata_errors",
    "weighted_score",
    "window_strata",
]
