from __future__ import annotations

import numpy as np
import pytest

from tpsim.datasets.sequences import frame_runs, observed_sequences
from tpsim.format.tracks import Tracks


def _tracks(frames_ids: list[tuple[int, int]], has_box: bool = True) -> Tracks:
    f = np.array([a for a, _ in frames_ids])
    i = np.array([b for _, b in frames_ids])
    box = {"length": np.ones(len(f)), "heading": f * 0.1} if has_box else {}
    return Tracks.from_columns(
        frame=f, object_id=i, object_type=np.ones(len(f)), x=f * 1.0, y=i * 1.0, source="s", **box
    )


def test_frame_runs() -> None:
    assert frame_runs(np.array([3, 4, 5, 9, 10, 20])) == [(3, 5), (9, 10), (20, 20)]
    assert frame_runs(np.array([], dtype=np.int64)) == []


def test_observed_sequences_take_the_last_obs_frames_and_pad_short_runs() -> None:
    rows = [(f, 1) for f in range(0, 8)] + [(f, 2) for f in (6, 7)] + [(20, 1), (21, 3)]
    seqs = observed_sequences(_tracks(rows), obs=4)
    assert [(s.first_frame, s.last_frame) for s in seqs] == [(0, 7), (20, 21)]
    a, b = seqs[0].scene, seqs[1].scene
    assert a.obs == 4 and list(a.object_id) == [1, 2]
    np.testing.assert_array_equal(a.positions[0, :, 0], [4, 5, 6, 7])
    np.testing.assert_array_equal(a.present[1], [False, False, True, True])
    np.testing.assert_allclose(a.heading[0], [0.4, 0.5, 0.6, 0.7])
    # a run of two frames: the two earliest frames of the scene are padding
    assert list(b.object_id) == [1, 3]
    np.testing.assert_array_equal(
        b.present, [[False, False, True, False], [False, False, False, True]]
    )
    np.testing.assert_array_equal(b.current, [False, True])
    assert np.isnan(b.positions[0, :2]).all()


def test_observed_sequences_without_box_have_nan_heading() -> None:
    s = observed_sequences(_tracks([(0, 1), (1, 1)], has_box=False), obs=2)[0].scene
    assert np.isnan(s.heading).all()
    with pytest.raises(ValueError):
        observed_sequences(_tracks([(0, 1)]), obs=0)
