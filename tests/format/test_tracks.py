from __future__ import annotations

import numpy as np

from tpsim.format import Category, Tracks, category_of


def test_category_of_types() -> None:
    assert category_of(np.array([1, 2, 3, 4, 5])).tolist() == [
        Category.VEHICLE,
        Category.VEHICLE,
        Category.PEDESTRIAN,
        Category.BICYCLE,
        Category.OTHER,
    ]


def test_from_columns_sorts_and_fills_box() -> None:
    t = Tracks.from_columns(
        frame=[1, 0, 0], object_id=[5, 9, 2], object_type=[1, 1, 3], x=[0, 1, 2], y=[0, 0, 0]
    )
    assert t.frame.tolist() == [0, 0, 1] and t.object_id.tolist() == [2, 9, 5]
    assert not t.has_box and t.length.tolist() == [0, 0, 0]
    assert t.frames.tolist() == [0, 1] and t.object_ids.tolist() == [2, 5, 9]


def test_concat_and_select() -> None:
    a = Tracks.from_columns(frame=[0], object_id=[1], object_type=[1], x=[0], y=[0], length=[4.0])
    b = Tracks.from_columns(frame=[0], object_id=[0], object_type=[3], x=[1], y=[1], length=[0.5])
    c = Tracks.concat([a, b])
    assert c.object_id.tolist() == [0, 1] and c.has_box
    assert c.select(c.object_type == 3).x.tolist() == [1.0]
    assert c.positions.shape == (2, 2)


def _two_agents(**changes: list[float]) -> Tracks:
    cols = {
        "frame": [0, 0, 1, 1],
        "object_id": [1, 2, 1, 2],
        "object_type": [1, 3, 1, 3],
        "x": [0.0, 5.0, 1.0, 5.5],
        "y": [0.0, 0.0, 0.0, 0.1],
        "length": [4.5, 0.5, 4.5, 0.5],
        "heading": [np.pi, 0.0, np.pi, 0.1],
    }
    cols.update(changes)
    return Tracks.from_columns(**{k: np.array(v) for k, v in cols.items()})


def test_difference_names_the_first_frame_and_agent() -> None:
    a = _two_agents()
    assert a.difference(_two_agents()) is None
    # -pi and pi are the same heading; a move within the tolerance is no difference
    assert (
        a.difference(
            _two_agents(heading=[-np.pi, 0.0, np.pi, 0.1], x=[0.0, 5.0, 1.001, 5.5]), atol=2e-3
        )
        is None
    )
    moved = a.difference(_two_agents(x=[0.0, 5.0, 1.0, 5.6]), atol=2e-3)
    assert moved is not None and moved.startswith("frame 1, agent 2: x")
    retyped = a.difference(_two_agents(object_type=[1, 4, 1, 4]))
    assert retyped is not None and retyped.startswith("frame 0, agent 2: type")
    fewer = a.difference(a.select(np.array([0, 1, 2])))
    assert fewer is not None and fewer.startswith("frame 1, agent 2: row expected only")
    nan = a.difference(_two_agents(y=[0.0, 0.0, np.nan, 0.1]))
    assert nan is not None and nan.startswith("frame 1, agent 1: y")
    assert not a.equals(_two_agents(x=[0.0, 5.0, 1.0, 5.6]), atol=2e-3)
