"""The predictor profile: WSADE per predictor on the same windows, ratios to CV."""

from __future__ import annotations

import math

import numpy as np
import pytest

from tpsim.format.tracks import Tracks
from tpsim.metrics.profile import PROFILE_MODELS, predictor_profile
from tpsim.models.predictors.registry import make_predictor


def _tracks(curve: float) -> Tracks:
    # a car at 4 m/s along x, bending by `curve` m per frame^2 along y; a pedestrian standing
    f = np.arange(20)
    return Tracks.from_columns(
        frame=np.r_[f, f],
        object_id=np.r_[np.ones(20), np.full(20, 2)],
        object_type=np.r_[np.ones(20), np.full(20, 3)],
        x=np.r_[2.0 * f, np.zeros(20)],
        y=np.r_[curve * f**2, np.zeros(20)],
        length=np.ones(40),
    )


def test_profile_ratios_on_straight_and_bending_tracks() -> None:
    predictors = {name: make_predictor(name) for name in PROFILE_MODELS}
    straight = predictor_profile(predictors, [_tracks(0.0)])
    assert straight.windows == 2 and straight.wsade["cv"] == pytest.approx(0.0, abs=1e-12)
    assert straight.wsade["still"] > 0 and math.isnan(
        straight.ratio("still")
    )  # no ratio to a zero baseline
    bend = predictor_profile(predictors, [_tracks(0.05)])
    assert bend.ratio("cv") == 1.0
    assert bend.ratio("still") > 1.0  # standing still is worse than CV on a moving car
    d = bend.to_dict()
    assert d["ratio_to_cv"]["still"] == pytest.approx(bend.wsade["still"] / bend.wsade["cv"])
    assert set(d["ade"]["cv"]) == {"vehicle", "pedestrian", "bicycle"}


def test_profile_without_windows_is_an_error() -> None:
    short = Tracks.from_columns(
        frame=np.arange(5),
        object_id=np.ones(5),
        object_type=np.ones(5),
        x=np.arange(5.0),
        y=np.zeros(5),
        length=np.ones(5),
    )
    with pytest.raises(ValueError, match="no window"):
        predictor_profile({"cv": make_predictor("cv")}, [short])
