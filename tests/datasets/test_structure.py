"""The structure function: known second differences, flat for white noise, growing for a turn."""

from __future__ import annotations

import math

import numpy as np
import pytest

from tpsim.datasets.structure import (
    LAGS,
    d2_samples,
    growth,
    second_differences,
    structure_function,
)
from tpsim.format.tracks import Tracks


def _track(
    xy: np.ndarray, object_type: int = 1, object_id: int = 1, frames: np.ndarray | None = None
) -> Tracks:
    n = len(xy)
    f = np.arange(n) if frames is None else frames
    return Tracks.from_columns(
        frame=f,
        object_id=np.full(n, object_id),
        object_type=np.full(n, object_type),
        x=xy[:, 0],
        y=xy[:, 1],
        length=np.ones(n),
    )


def test_second_difference_of_known_points() -> None:
    # constant acceleration 1 m/frame^2 along x: D2_L = L^2 at every centre frame
    f = np.arange(10, dtype=float)
    t = _track(np.stack([0.5 * f**2, np.zeros(10)], axis=1))
    for lag in (1, 3):
        d2, cat = second_differences(t, lag)
        assert len(d2) == 10 - 2 * lag
        np.testing.assert_allclose(d2[:, 0], lag**2)
        np.testing.assert_allclose(d2[:, 1], 0.0)
        np.testing.assert_array_equal(cat, 0)
    with pytest.raises(ValueError, match="lag"):
        second_differences(t, 0)


def test_missing_frames_and_other_objects_do_not_count() -> None:
    # object 1 moves 1 m per frame and is missing in frame 3; object 2 (a pedestrian) stands
    frames = np.array([0, 1, 2, 4, 5, 6])
    a = _track(np.stack([frames, np.zeros(6)], axis=1).astype(float), frames=frames)
    b = _track(np.array([[100.0, 0], [100, 0], [100, 0]]), object_type=3, object_id=2)
    t = Tracks.concat([a, b])
    d2, cat = second_differences(t, 1)
    # object 1: centres 1 and 5 (2 and 4 miss frame 3); object 2: centre 1
    assert sorted(cat.tolist()) == [0, 0, 1]
    np.testing.assert_allclose(d2, 0.0)  # uniform motion and standing: no second difference
    d2, cat = second_differences(t, 2)  # across the gap: centres 2 (0, 4) and 4 (2, 6)
    assert cat.tolist() == [0, 0]
    assert len(second_differences(t, 3)[0]) == 0  # centre 3 is the missing frame
    s = d2_samples([t, Tracks.empty()], lags=(1,))
    assert len(s[1]["vehicle"]) == 2 and len(s[1]["pedestrian"]) == 1 and len(s[1]["bicycle"]) == 0


def test_white_noise_is_flat_in_the_lag() -> None:
    rng = np.random.default_rng(0)
    sigma = 0.3
    tracks = [
        _track(
            np.stack([1.5 * np.arange(400), np.zeros(400)], axis=1)
            + rng.normal(0, sigma, (400, 2)),
            object_id=k,
        )
        for k in range(20)
    ]
    sf = structure_function(tracks)
    s = sf.mean_square["vehicle"]
    np.testing.assert_allclose(s, 12 * sigma**2, rtol=0.05)  # 6 s^2 per axis, two axes
    assert abs(sf.growth("vehicle")) < 0.05
    assert abs(sf.growth("vehicle", median=True)) < 0.1
    assert sf.count["vehicle"].tolist() == [20 * (400 - 2 * lag) for lag in LAGS]
    assert math.isnan(sf.growth("pedestrian"))  # no samples
    assert sf.to_dict()["classes"]["pedestrian"]["mean_square"] == [None] * len(LAGS)


def test_a_turning_track_grows_with_the_lag() -> None:
    # a circle of radius 20 m at 1 rad per 20 frames (5 m/s at 2 Hz): |D2_L| = 2 R (1 - cos(L w)) ~
    # R (L w)^2
    w, r = 1 / 20, 20.0
    a = w * np.arange(200)
    sf = structure_function([_track(np.stack([r * np.cos(a), r * np.sin(a)], axis=1))])
    s = sf.mean_square["vehicle"]
    np.testing.assert_allclose(
        np.sqrt(s), [2 * r * (1 - math.cos(lag * w)) for lag in LAGS], rtol=1e-9
    )
    assert np.all(np.diff(s) > 0)
    assert 3.9 < sf.growth("vehicle") < 4.0  # |D2| ~ L^2, so S ~ L^4


def test_growth_needs_motion_above_the_rounding() -> None:
    assert growth((1, 6), [1e-8, 1e-4]) != growth(
        (1, 6), [1e-8, 1e-4]
    )  # NaN: below the 1 mm rounding
    assert growth((1, 6), [1e-4, 1e-4]) == 0.0
    assert growth((1, 6), [float("nan"), 1.0]) != growth((1, 6), [float("nan"), 1.0])
