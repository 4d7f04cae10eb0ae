"""The structure function: flat in the lag for white noise, growing for manoeuvres, gaps honoured."""

from __future__ import annotations

import numpy as np
import pytest

from tpsim.datasets.structure import lag_second_differences, noise_floor, structure_function
from tpsim.format.tracks import FRAME_DT, Tracks


def _tracks(xy: np.ndarray, frames: np.ndarray | None = None, otype: int = 1, oid: int = 1) -> Tracks:
    n = len(xy)
    frames = np.arange(n) if frames is None else frames
    z = np.zeros(n)
    return Tracks.from_columns(frame=frames, object_id=np.full(n, oid), object_type=np.full(n, otype), x=xy[:, 0],
                               y=xy[:, 1], z=z, length=z + 4, width=z + 2, height=z + 1.5, heading=z)


def test_white_noise_is_flat_in_the_lag_and_motion_grows() -> None:
    rng = np.random.default_rng(0)
    t = np.arange(4000) * FRAME_DT
    straight = np.stack([8.0 * t, np.zeros_like(t)], axis=1)  # constant velocity: no second difference
    sigma = 0.2
    noisy = _tracks(straight + rng.normal(0, sigma, straight.shape))
    sf = structure_function([noisy])
    ms = sf.mean_square("vehicle", clip=100.0)
    assert np.allclose(ms, 12 * sigma**2, rtol=0.08)  # 2 axes x Var(e1 - 2 e0 + e-1) = 2 x 6 sigma^2
    flat, growth = noise_floor(sf.lags, ms)
    assert flat == pytest.approx(12 * sigma**2, rel=0.08) and growth < 1e-3
    # a constant acceleration a gives |D_k| = a (k dt)^2 exactly: grows as k^2
    a = 0.4
    accel = _tracks(np.stack([0.5 * a * t**2, np.zeros_like(t)], axis=1), otype=4)
    med = structure_function([accel]).quantile("bicycle", 50)
    assert np.allclose(med, a * (np.arange(1, 7) * FRAME_DT) ** 2)
    flat, growth = noise_floor(sf.lags, structure_function([accel]).mean_square("bicycle"))
    assert flat == pytest.approx(0.0, abs=1e-6) and growth > 0


def test_lags_use_frames_not_rows_and_stay_within_a_track() -> None:
    xy = np.stack([np.arange(6.0) ** 2, np.zeros(6)], axis=1)
    frames = np.array([0, 1, 2, 4, 5, 6])  # frame 3 missing
    v, cat = lag_second_differences(_tracks(xy, frames), 1)
    # centres with both neighbours present: frames 1 and 5 only (2, 4 border the gap; 0, 6 the ends)
    assert len(v) == 2 and np.all(cat == 0)
    v2, _ = lag_second_differences(_tracks(xy, frames), 2)  # centres 2 (0, 4) and 4 (2, 6)
    assert len(v2) == 2
    other = _tracks(xy + 100, frames, oid=2)
    both = Tracks.concat([_tracks(xy, frames), other])
    assert len(lag_second_differences(both, 1)[0]) == 4  # no difference spans two objects
    with pytest.raises(ValueError):
        lag_second_differences(both, 0)


def test_classes_are_kept_apart_and_empty_input_is_empty() -> None:
    walk = _tracks(np.stack([np.arange(10.0), np.zeros(10)], axis=1), otype=3)
    sf = structure_function([walk, Tracks.empty()])
    assert sf.count("pedestrian")[0] == 8 and sf.count("vehicle")[0] == 0
    assert np.isnan(sf.quantile("vehicle", 50)).all()
    assert np.isnan(noise_floor(sf.lags, sf.mean_square("vehicle"))[0])
