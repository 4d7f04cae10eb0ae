"""Scores: displacement errors per category (pure functions) and whole-dataset evaluation."""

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

__all__ = [
    "CATEGORY_WEIGHTS",
    "DisplacementMetric",
    "EvalReport",
    "displacement_errors",
    "evaluate_tracks",
    "evaluate_windows",
    "predictions_to_tracks",
    "weighted_score",
]
