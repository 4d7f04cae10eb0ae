import numpy as np
import pytest

from tpsim.datasets.smoothing import smooth_tracks
from tpsim.format.tracks import Tracks


def _tracks(noise: float, seed: int = 0) -> Tracks:
    """Agent 1: a parabola over 20 frames with a gap at frame 10; agent 2: 3 frames only."""
    rng = np.random.default_rng(seed)
    f1 = np.array([f for f in range(20) if f != 10])
    t = f1 * 0.5
    x1, y1 = 3.0 * t + 0.2 * t**2, -t
    f2 = np.arange(5, 8)
    frame = np.concatenate([f1, f2])
    x = np.concatenate([x1, np.array([1.0, 2.0, 3.0])]) + rng.normal(0, noise, len(frame))
    y = np.concatenate([y1, np.zeros(3)]) + rng.normal(0, noise, len(frame))
    oid = np.concatenate([np.ones(len(f1)), 2 * np.ones(3)])
    return Tracks.from_columns(
        frame=frame, object_id=oid, object_type=np.ones(len(frame)), x=x, y=y, source="s"
    )


def test_quadratic_motion_is_kept_exactly():
    t = _tracks(0.0)
    s = smooth_tracks(t, window=7, degree=2)
    np.testing.assert_allclose(s.x, t.x, atol=1e-9)
    np.testing.assert_allclose(s.y, t.y, atol=1e-9)
    assert np.array_equal(s.frame, t.frame) and s.source == t.source


def test_jitter_is_reduced_and_runs_are_not_mixed():
    clean = _tracks(0.0)
    one = clean.object_id == 1
    before, after = [], []
    for seed in range(10):
        noisy = _tracks(0.3, seed)
        before.append(np.abs(noisy.x - clean.x)[one].mean())
        after.append(np.abs(smooth_tracks(noisy).x - clean.x)[one].mean())
    assert np.mean(after) < 0.8 * np.mean(before)
    # agent 2 (3 frames, shorter than the window) gets one quadratic through its own points: exact
    # on 3 points
    two = noisy.object_id == 2
    np.testing.assert_allclose(smooth_tracks(noisy).x[two], noisy.x[two], atol=1e-9)


def test_bad_window_is_refused():
    with pytest.raises(ValueError, match="odd"):
        smooth_tracks(_tracks(0.0), window=6)
    with pytest.raises(ValueError, match="degree"):
        smooth_tracks(_tracks(0.0), window=5, degree=5)
