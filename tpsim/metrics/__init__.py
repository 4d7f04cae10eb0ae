"""Scores: displacement errors per category (pure functions), the ``Metric`` protocol and its
registry, whole-dataset evaluation, error strata."""

from tpsim.metrics.base import Column, Metric, MetricOutput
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
from tpsim.metrics.registry import METRICS, make_metrics, register_metric
from tpsim.metrics.strata import STRATA, AgentStrata, StrataMetric, strata_errors, window_strata

__all__ = [
    "CATEGORY_WEIGHTS",
    "METRICS",
    "STRATA",
    "AgentStrata",
    "Column",
    "DisplacementMetric",
    "EvalReport",
    "Metric",
    "MetricOutput",
    "StrataMetric",
    "displacement_errors",
    "evaluate_tracks",
    "evaluate_windows",
    "make_metrics",
    "predictions_to_tracks",
    "register_metric",
    "strata_errors",
    "weighted_score",
    "window_strata",
]
