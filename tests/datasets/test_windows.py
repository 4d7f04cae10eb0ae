from __future__ import annotations

import numpy as np
import pytest

from tpsim.datasets import cut_windows, scene_extent
from tpsim.format import Tracks


def _tracks(rows: list[tuple[int, int, int, float, float]]) -> Tracks:
    f, i, t, x, y = (np.array(c) for c in zip(*rows, strict=True))
    return Tracks.from_columns(
        frame=f, object_id=i, object_type=t, x=x, y=y, length=np.ones(len(f))
    )


def _scene_rows() -> list[tuple[int, int, int, float, float]]:
    rows = []
    for f in range(12):
        rows.append((f, 1, 1, float(f), 0.0))  # car present throughout
        if f >= 2:
            rows.append((f, 2, 3, 0.0, float(f)))  # pedestrian enters at frame 2
        if f <= 5:
            rows.append((f, 3, 4, -float(f), 0.0))  # bicycle leaves after frame 5
        rows.append((f, 4, 5, 3.0, 3.0))  # type 5: context, never scored
    return rows


def test_window_starts_every_pred_frames_and_fit() -> None:
    ws = cut_windows(_tracks(_scene_rows()), obs=2, pred=3)
    # T = 5, frames 0..11: starts 0, 3, 6 (start 9 would need frame 13)
    assert [w.start_frame for w in ws] == [0, 3, 6]
    assert all(w.positions.shape[1] == 5 for w in ws)


def test_scored_agents_present_in_every_frame_and_typed_1_to_4() -> None:
    ws = cut_windows(_tracks(_scene_rows()), obs=2, pred=3)
    w0, w1, w2 = ws
    by_id = lambda w: dict(zip(w.object_id.tolist(), w.scored.tolist(), strict=True))  # noqa: E731
    assert by_id(w0) == {1: True, 2: False, 3: True, 4: False}  # pedestrian enters at frame 2
    assert by_id(w1) == {1: True, 2: True, 3: False, 4: False}  # bicycle leaves after frame 5
    assert by_id(w2) == {1: True, 2: True, 4: False}
    # agents entering and leaving are context in the frames where they exist
    ped = list(w0.object_id).index(2)
    assert w0.present[ped].tolist() == [False, False, True, True, True]
    assert np.isnan(w0.positions[ped, 0]).all() and w0.positions[ped, 2, 1] == 2.0


def test_scene_is_observed_part() -> None:
    w = cut_windows(_tracks(_scene_rows()), obs=2, pred=3)[1]
    s = w.scene()
    assert s.positions.shape == (len(w.object_id), 2, 2)
    assert np.array_equal(s.positions, w.positions[:, :2], equal_nan=True)
    assert w.future.shape == (len(w.object_id), 3, 2)
    assert s.current.tolist() == w.present[:, 1].tolist()


def test_stride_and_min_scored() -> None:
    t = _tracks(_scene_rows())
    assert len(cut_windows(t, obs=2, pred=3, stride=1)) == 8
    assert cut_windows(t, obs=2, pred=3, min_scored=5) == []
    with pytest.raises(ValueError):
        cut_windows(t, obs=0, pred=3)


def test_extent_uses_scored_agents() -> None:
    t = _tracks([(0, 1, 1, 0.0, 0.0), (0, 2, 3, 30.0, 10.0), (0, 3, 5, 1000.0, 1000.0)])
    assert scene_extent(t) == 30.0


def test_real_window_counts(real_train) -> None:
    from tpsim.datasets import load_split

    test = load_split(real_train, "test")
    ws = [w for t in test for w in cut_windows(t, 6, 6)]
    assert len(test) == 10 and len(ws) > 100
    assert all(w.present[w.scored].all() for w in ws)
