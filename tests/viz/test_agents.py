from __future__ import annotations

import numpy as np

from tpsim.viz.agents import box_arrays, drawn_heading


def test_drawn_heading_follows_the_motion_where_there_is_some() -> None:
    trail = np.array(
        [
            [[0, 0], [1, 1], [2, 2]],  # moving north-east, logged heading wrong
            [[5, 5], [5, 5.2], [5, 5.4]],  # 0.4 m: too short, the logged heading stays
            [[np.nan, np.nan], [3, 0], [3, -2]],  # entered one frame ago, moving south
            [[np.nan, np.nan], [np.nan, np.nan], [1, 1]],  # seen once
        ],
        dtype=float,
    )
    h = drawn_heading(trail, np.array([2.0, 1.0, 0.0, np.nan]))
    np.testing.assert_allclose(h, [np.pi / 4, 1.0, -np.pi / 2, 0.0])


def test_box_marks_point_to_the_front() -> None:
    corners, marks = box_arrays(
        np.array([[0.0, 0.0]]), np.array([np.pi]), np.array([4.0]), np.array([0.1])
    )
    np.testing.assert_allclose(marks[0], [[0, 0], [-2, 0]], atol=1e-12)
    assert corners.shape == (1, 4, 2)
    np.testing.assert_allclose(
        np.ptp(corners[0], axis=0), [4.0, 0.6], atol=1e-12
    )  # width raised to MIN_BOX
