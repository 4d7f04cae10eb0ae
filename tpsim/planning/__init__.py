"""Planners that use predictions, and closed-loop metrics of their runs in tpsim's envs."""

from tpsim.envs.fault import CollisionKind, classify
from tpsim.planning.closed_loop import evaluate, run_episode, time_to_collision
from tpsim.planning.predictive import PlannerConfig, PredictiveSpeedPlanner
from tpsim.planning.summary import summarize

__all__ = [
    "CollisionKind",
    "PlannerConfig",
    "PredictiveSpeedPlanner",
    "classify",
    "evaluate",
    "run_episode",
    "summarize",
    "time_to_collision",
]
