"""A closed-loop score per episode in the style of nuPlan's (``nuplan/planning/metrics``, CLS).

``score = prod(multipliers) * (5 ttc + 5 progress + 2 comfort) / 12`` with

- multipliers: ``no_at_fault_collision`` (0 after an at-fault collision with a vehicle, bicycle
  or pedestrian, 0.5 with anything else, such as an obstacle; nuPlan's at-fault rules,
  ``tpsim.envs.fault``: a collision while the ego stood, or from behind, is not the ego's),
  ``drivable`` (0 once the ego's centre left its route corridor, ``ROUTE_CORRIDOR`` metres
  beside the path it was on), ``making_progress`` (0 below ``MIN_PROGRESS_RATIO`` of the
  reference's progress, nuPlan's ``ego_is_making_progress``);
- weighted (nuPlan's weights): ``ttc`` 1 if the episode's least time to collision, over road
  users not behind the ego and while the ego moves, stays at or above ``TTC_BOUND`` (nuPlan's
  ``time_to_collision_within_bound``); ``progress`` the ego's route progress over the
  reference's on the same seed, clipped to [0, 1] (1 where the reference made under
  ``MIN_REFERENCE_PROGRESS``); ``comfort`` the share of steps whose longitudinal jerk and
  lateral acceleration stay within nuPlan's bounds (``MAX_JERK``, ``MAX_LAT_ACCEL``).

The reference ("expert" in nuPlan) is the same planner fed by the ``oracle`` predictor on the same
seed with the same perception (``benchmarks/closed_loop.py``); without one (``tpsim plan-eval``) it
is the whole route. Two departures from nuPlan, both because of what an episode here
is: nuPlan's comfort is one flag over six signals for the whole episode, and its longitudinal
acceleration bounds ([-4.05, 2.40] m/s^2) fail nearly every episode of a planner whose
candidates reach 3 and -6 m/s^2, so the flag would not separate anything; and speed-limit
compliance (weight 4) is left out, since the planner cruises at the limit and never exceeds it.
"""

from __future__ import annotations

from collections.abc import Mapping
from typing import Any

import numpy as np

TTC_BOUND = 0.95  # [s] nuPlan's least_min_ttc
MAX_JERK = 4.13  # [m/s^3] nuPlan's max_abs_lon_jerk
MAX_LAT_ACCEL = 4.89  # [m/s^2] nuPlan's max_abs_lat_accel
MIN_PROGRESS_RATIO = 0.2  # nuPlan's ego_is_making_progress threshold
MIN_REFERENCE_PROGRESS = 5.0  # [m] nuPlan's min_progress_threshold for the expert
ROUTE_CORRIDOR = 2.0  # [m] beside the path the ego was on, the drivable corridor
WEIGHTS = {"ttc": 5.0, "progress": 5.0, "comfort": 2.0}
VULNERABLE_OR_VEHICLE = ("vehicle", "pedestrian", "bicycle")


def comfort_share(speed: np.ndarray, heading: np.ndarray, dt: float) -> tuple[float, float, float]:
    """``(share of comfortable steps, max |jerk| [m/s^3], max |lateral acceleration| [m/s^2])`` of
    an ego's speeds ``[T]`` [m/s] and headings ``[T]`` [rad] at steps ``dt`` apart (one value per
    step, the episode's start first). Jerk is the second difference of the speed, the lateral
    acceleration speed times yaw rate; a step is comfortable when both are within bounds."""
    v = np.asarray(speed, dtype=np.float64)
    h = np.unwrap(np.asarray(heading, dtype=np.float64))
    if v.size < 2:
        return 1.0, 0.0, 0.0
    a = np.diff(v) / dt  # [T-1]
    jerk = np.concatenate([[0.0], np.diff(a) / dt])  # [T-1], one per step after the first
    lat = v[1:] * np.diff(h) / dt  # [T-1]
    ok = (np.abs(jerk) <= MAX_JERK) & (np.abs(lat) <= MAX_LAT_ACCEL)
    return float(ok.mean()), float(np.abs(jerk).max()), float(np.abs(lat).max())


def episode_score(ep: Mapping[str, Any], reference_progress: float | None) -> dict[str, float]:
    """The score's terms and ``score`` of one episode dict (``closed_loop.episode_dicts``: keys
    ``collision``, ``at_fault``, ``other_class``, ``progress`` [m], ``min_score_ttc`` [s],
    ``comfort`` [0-1], ``drivable``), against the reference's progress [m] on the same seed
    (``None``: the whole route, ``route_length``, where there is no reference run)."""
    if ep["collision"] and ep["at_fault"]:
        fault = 0.0 if ep.get("other_class", "") in VULNERABLE_OR_VEHICLE else 0.5
    else:
        fault = 1.0
    ref = (
        float(ep.get("route_length", ep["progress"]))
        if reference_progress is None
        else float(reference_progress)
    )
    ratio = (
        1.0
        if ref < MIN_REFERENCE_PROGRESS
        else float(np.clip(float(ep["progress"]) / ref, 0.0, 1.0))
    )
    terms = {
        "no_at_fault_collision": fault,
        "drivable": 1.0 if ep.get("drivable", True) else 0.0,
        "making_progress": 1.0 if ratio >= MIN_PROGRESS_RATIO else 0.0,
        "ttc": 1.0 if float(ep["min_score_ttc"]) >= TTC_BOUND else 0.0,
        "progress": ratio,
        "comfort": float(ep["comfort"]),
    }
    weighted = sum(WEIGHTS[k] * terms[k] for k in WEIGHTS) / sum(WEIGHTS.values())
    terms["score"] = (
        terms["no_at_fault_collision"] * terms["drivable"] * terms["making_progress"] * weighted
    )
    return terms
