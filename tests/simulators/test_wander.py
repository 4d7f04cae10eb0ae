"""Walkers' drift applied to recorded tracks (SUMO's walkers): bounded, smooth, seeded, walkers
only."""

from __future__ import annotations

import numpy as np

from tpsim.format.tracks import FRAME_DT, Tracks
from tpsim.simulators.wander import Wander, wander_tracks


def _tracks() -> Tracks:
    n = 240
    t = np.arange(n) * FRAME_DT
    z = np.zeros(n)
    walker = dict(
        frame=np.arange(n),
        object_id=np.full(n, 1),
        object_type=np.full(n, 3),
        x=1.3 * t,
        y=z.copy(),
    )
    car = dict(
        frame=np.arange(n), object_id=np.full(n, 2), object_type=np.full(n, 1), x=8.0 * t, y=z + 5
    )
    cols = {k: np.concatenate([walker[k], car[k]]) for k in walker}
    m = 2 * n
    return Tracks.from_columns(
        **cols,
        z=np.zeros(m),
        length=np.ones(m),
        width=np.ones(m),
        height=np.ones(m),
        heading=np.zeros(m),
    )


def test_walkers_drift_within_bounds_and_nobody_else_moves() -> None:
    t = _tracks()
    w = Wander(sigma=0.4, tau=3.0, max_offset=1.0)
    out = wander_tracks(t, w, np.random.default_rng(0))
    walker = t.object_type == 3
    lateral = out.y[walker]
    assert np.abs(lateral).max() > 0.1 and np.abs(lateral).max() <= 1.0 + 1e-9
    assert np.array_equal(out.x[~walker], t.x[~walker]) and np.array_equal(
        out.y[~walker], t.y[~walker]
    )
    # a drift, not a jitter: the offset of one frame is mostly that of the frame before
    assert np.corrcoef(lateral[:-1], lateral[1:])[0, 1] > 0.9
    assert np.median(np.abs(np.diff(out.heading[walker]))) > 0.005  # the heading follows the drift
    same = wander_tracks(t, w, np.random.default_rng(0))
    assert np.array_equal(same.y, out.y)
    assert not np.array_equal(wander_tracks(t, w, np.random.default_rng(1)).y, out.y)
    assert wander_tracks(t, Wander(sigma=0.0), np.random.default_rng(0)) is t  # off: untouched


def test_a_standing_walker_keeps_its_offset() -> None:
    t = _tracks()
    x = t.x.copy()
    walker = np.flatnonzero(t.object_type == 3)
    x[walker[120:]] = x[walker[120]]  # stops half-way
    t = Tracks.from_columns(**{**t.columns(), "x": x})
    out = wander_tracks(t, Wander(sigma=0.5, tau=2.0), np.random.default_rng(3))
    still = out.y[walker[121:]]
    assert np.all(still == still[0])
