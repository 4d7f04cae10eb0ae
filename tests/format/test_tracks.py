from __future__ import annotations

import numpy as np

from tpsim.format import Category, Tracks, category_of


def test_category_of_types() -> None:
    assert category_of(np.array([1, 2, 3, 4, 5])).tolist() == [
        Category.VEHICLE, Category.VEHICLE, Category.PEDESTRIAN, Category.BICYCLE, Category.OTHER,
    ]


def test_from_columns_sorts_and_fills_box() -> None:
    t = Tracks.from_columns(frame=[1, 0, 0], object_id=[5, 9, 2], object_type=[1, 1, 3], x=[0, 1, 2], y=[0, 0, 0])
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
