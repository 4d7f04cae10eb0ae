"""The classifier two-sample test: windows built as documented, AUC ~0.5 for one distribution,
~1 for clearly different ones, deterministic, and too little data is no test."""

from __future__ import annotations

import math

import numpy as np
import pytest

from tpsim.datasets.discriminator import WINDOW, discriminate, motion_windows, two_sample_test
from tpsim.format.tracks import Tracks


def _walkers(
    seed: int,
    noise: float,
    n_objects: int = 60,
    frames: int = 40,
    object_type: int = 3,
    box: float = 0.5,
) -> Tracks:
    """Pedestrian-like tracks: 1.3 m/s in a random direction that wanders, plus white position noise
    [m]."""
    rng = np.random.default_rng(seed)
    rows = []
    for k in range(n_objects):
        ang = rng.uniform(0, 2 * np.pi) + np.cumsum(rng.normal(0, 0.1, frames))
        step = 0.65 * np.stack([np.cos(ang), np.sin(ang)], axis=1)
        pos = rng.uniform(-50, 50, 2) + np.cumsum(step, axis=0) + rng.normal(0, noise, (frames, 2))
        rows.append((np.arange(frames), np.full(frames, k), pos, ang))
    f = np.concatenate([r[0] for r in rows])
    n = len(f)
    return Tracks.from_columns(
        frame=f,
        object_id=np.concatenate([r[1] for r in rows]),
        object_type=np.full(n, object_type),
        x=np.concatenate([r[2][:, 0] for r in rows]),
        y=np.concatenate([r[2][:, 1] for r in rows]),
        length=np.full(n, box),
        width=np.full(n, box),
        heading=np.concatenate([r[3] for r in rows]),
    )


def test_windows_are_rotated_steps_of_one_object() -> None:
    # one object moving 1 m per frame north-east; another with a missing frame gives no window
    # across it
    f = np.arange(WINDOW + 1)
    a = Tracks.from_columns(
        frame=f,
        object_id=np.ones(len(f)),
        object_type=np.ones(len(f)),
        x=f / math.sqrt(2),
        y=f / math.sqrt(2),
        length=np.full(len(f), 4.0),
        width=np.full(len(f), 2.0),
        heading=np.full(len(f), math.pi / 4),
    )
    g = np.r_[np.arange(4), np.arange(5, 12)]
    b = Tracks.from_columns(
        frame=g,
        object_id=np.full(len(g), 2),
        object_type=np.full(len(g), 3),
        x=g * 1.0,
        y=np.zeros(len(g)),
        length=np.ones(len(g)),
    )
    w = motion_windows([Tracks.concat([a, b])])
    assert w.features.shape == (
        2 + 0,
        2 * (WINDOW - 1),
    )  # object 1: starts 0 and 1; object 2: none (gap, then 7 frames)
    np.testing.assert_allclose(
        w.features[:, : WINDOW - 1], 1.0, atol=1e-12
    )  # along the chord: 1 m per step
    np.testing.assert_allclose(w.features[:, WINDOW - 1 :], 0.0, atol=1e-12)  # across: nothing
    assert w.track.tolist() == [0, 0] and w.category.tolist() == [0, 0]
    wb = motion_windows([a], with_box=True)
    assert wb.features.shape == (2, 2 * (WINDOW - 1) + 4 * WINDOW)
    box = wb.features[0, 2 * (WINDOW - 1) :]
    np.testing.assert_allclose(box[:WINDOW], 4.0)  # lengths
    np.testing.assert_allclose(
        box[2 * WINDOW : 3 * WINDOW], 1.0, atol=1e-12
    )  # cos(heading - chord): aligned


def test_same_distribution_gives_half_and_different_gives_one() -> None:
    ref = motion_windows([_walkers(0, noise=0.05)]).of_class("pedestrian")
    same = motion_windows([_walkers(1, noise=0.05)]).of_class("pedestrian")
    noisy = motion_windows([_walkers(2, noise=0.3)]).of_class("pedestrian")
    for clf in ("mlp", "gbt"):
        t = two_sample_test(ref, same, seed=0, classifier=clf, max_per_side=300)
        assert t.n_per_side == 300 and len(t.fold_auc) == 5
        assert 0.38 < t.auc < 0.62, (clf, t)
        d = two_sample_test(ref, noisy, seed=0, classifier=clf, max_per_side=300)
        assert d.auc > 0.95, (clf, d)
    again = two_sample_test(ref, noisy, seed=0, max_per_side=300)
    assert (
        again.fold_auc == two_sample_test(ref, noisy, seed=0, max_per_side=300).fold_auc
    )  # deterministic


def test_box_variant_sees_what_motion_does_not() -> None:
    # same motion, boxes of 0.5 m against 0.9 m: only the motion+box windows tell them apart
    r = discriminate([_walkers(0, 0.05)], [_walkers(1, 0.05, box=0.9)], seed=0, max_per_side=400)
    assert r["motion"]["pedestrian"].auc < 0.65
    assert r["motion+box"]["pedestrian"].auc > 0.95
    assert (
        math.isnan(r["motion"]["vehicle"].auc) and r["motion"]["vehicle"].n_per_side == 0
    )  # no vehicles: no test
    assert r["motion"]["vehicle"].to_dict()["auc"] is None


def test_bad_input_is_refused() -> None:
    five = Tracks.from_columns(
        frame=np.arange(10),
        object_id=np.ones(10),
        object_type=np.ones(10),
        x=np.arange(10.0),
        y=np.zeros(10),
    )
    with pytest.raises(ValueError, match="no box columns"):
        motion_windows([five], with_box=True)
    with pytest.raises(ValueError, match="unknown variant"):
        discriminate([five], [five], variants=("speed",))
    ref = motion_windows([_walkers(0, 0.05, n_objects=3)]).of_class("pedestrian")
    with pytest.raises(ValueError, match="unknown classifier"):
        two_sample_test(ref, ref, classifier="svm")


def test_real_against_real_is_the_floor_and_noise_is_seen(real_train) -> None:
    # the real train split against the real test split: what a perfect simulator scores (the floor
    # of results/realism.md, 0.56-0.63 there at 4000 windows); the same test split with 0.3 m of
    # white position noise is told apart at once, so the floor is not a blind classifier's
    import dataclasses

    from tpsim.datasets.splits import load_split

    train, test = load_split(real_train, "train"), load_split(real_train, "test")
    rng = np.random.default_rng(0)
    noisy = [
        dataclasses.replace(
            t, x=t.x + rng.normal(0, 0.3, len(t)), y=t.y + rng.normal(0, 0.3, len(t))
        )
        for t in test
    ]
    ref, same, other = motion_windows(train), motion_windows(test), motion_windows(noisy)
    for cls in ("vehicle", "pedestrian", "bicycle"):
        floor = two_sample_test(
            ref.of_class(cls), same.of_class(cls), seed=0, classifier="gbt", max_per_side=600
        )
        assert floor.n_per_side == 600 and floor.auc < 0.70, (cls, floor)
        seen = two_sample_test(
            ref.of_class(cls), other.of_class(cls), seed=0, classifier="gbt", max_per_side=600
        )
        assert seen.auc > 0.90, (cls, seen)
