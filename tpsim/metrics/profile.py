"""The predictor profile of a data set: each predictor's WSADE as a ratio to constant velocity's.

A stress test carries over to real traffic only if the predictors rank and gain on it as they do on
real data: a set where Kalman gains 20 % over CV while it gains 1 % on the real test split flatters
filtering. The profile puts that in one row per data set: WSADE [m] of CV, and of every other
predictor as a ratio to CV on the same windows (obs 4 / pred 6 by default; the evaluation protocol's
windows, stride ``pred``).
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from dataclasses import dataclass
from typing import Any

from tpsim.datasets.windows import cut_windows
from tpsim.format.tracks import Tracks
from tpsim.metrics.evaluation import evaluate_windows
from tpsim.models.predictors.base import Predictor

PROFILE_MODELS = ("cv", "kalman", "cv-window", "still")  # the physics predictors of every profile
BASELINE = "cv"


@dataclass(frozen=True)
class Profile:
    """WSADE [m] and per-class ADE [m] of each predictor on one data set's windows."""

    obs: int
    pred: int
    windows: int
    wsade: dict[str, float]  # predictor label -> WSADE [m]
    ade: dict[
        str, dict[str, float]
    ]  # predictor label -> class (vehicle, pedestrian, bicycle) -> ADE [m]

    def ratio(self, label: str, baseline: str = BASELINE) -> float:
        """``label``'s WSADE over ``baseline``'s (< 1: better than the baseline)."""
        base = self.wsade.get(baseline, float("nan"))
        return self.wsade[label] / base if base and base == base else float("nan")

    def to_dict(self) -> dict[str, Any]:
        """JSON-ready form (ratios to the baseline included)."""
        return {
            "obs": self.obs,
            "pred": self.pred,
            "windows": self.windows,
            "wsade": dict(self.wsade),
            "ade": {k: dict(v) for k, v in self.ade.items()},
            "ratio_to_cv": {k: self.ratio(k) for k in self.wsade},
        }


def predictor_profile(
    predictors: Mapping[str, Predictor], tracks: Sequence[Tracks], obs: int = 4, pred: int = 6
) -> Profile:
    """Score every predictor (label -> predictor; one of them labelled ``BASELINE`` for the ratios)
    on the same windows of ``tracks``."""
    windows = [w for t in tracks for w in cut_windows(t, obs, pred)]
    if not windows:
        raise ValueError(f"no window of {obs}+{pred} frames with a scored agent in the data")
    wsade, ade = {}, {}
    for label, predictor in predictors.items():
        d = evaluate_windows(predictor, windows).to_dict()
        wsade[label] = float(d["wsade"]) if d["wsade"] is not None else float("nan")
        ade[label] = {
            g: (float(d["groups"][g]["ade"]) if d["groups"][g]["ade"] is not None else float("nan"))
            for g in ("vehicle", "pedestrian", "bicycle")
        }
    return Profile(obs=obs, pred=pred, windows=len(windows), wsade=wsade, ade=ade)
