"""Planners that use predictions, and closed-loop metrics of their runs in tpsim's envs."""

from tpsim.planning.closed_loop import evaluate, run_episode, summarize, time_to_collision
from tpsim.planning.predictive import PlannerConfig, PredictiveSpeedPlanner

__all__ = ["PlannerConfig", "PredictiveSpeedPlanner", "evaluate", "run_episode", "summarize", "time_to_collision"]
