from __future__ import annotations

import numpy as np

from tpsim.format.geometry import box_corners, ellipse_params, nice_length, ribbon, square_view


def test_box_corners_turn_with_heading() -> None:
    c = box_corners(
        np.array([[10.0, 5.0]]), np.array([np.pi / 2]), np.array([4.0]), np.array([2.0])
    )[0]
    # facing +y: the front corners are 2 m up, the right side is at +x
    np.testing.assert_allclose(c, [[11, 3], [11, 7], [9, 7], [9, 3]], atol=1e-12)


def test_ribbon_has_the_lane_width_also_at_a_bend() -> None:
    shape = np.array([[0.0, 0.0], [10.0, 0.0], [10.0, 10.0]])
    poly = ribbon(shape, 3.0)
    left, right = poly[:3], poly[3:][::-1]
    np.testing.assert_allclose(left[0], [0, 1.5])
    np.testing.assert_allclose(right[-1], [11.5, 10])
    # at the 90 degree corner the mitre point lies sqrt(2) * half-width from the vertex
    np.testing.assert_allclose(np.linalg.norm(left[1] - shape[1]), 1.5 * np.sqrt(2))


def test_ellipse_matches_the_covariance() -> None:
    rng = np.random.default_rng(0)
    g = np.column_stack(
        [
            np.zeros(20),
            np.zeros(20),
            rng.uniform(0.2, 3, 20),
            rng.uniform(0.2, 3, 20),
            rng.uniform(-0.9, 0.9, 20),
        ]
    )
    w, h, a = ellipse_params(g)
    for (_, _, sx, sy, rho), wi, hi, ai in zip(g, w, h, a, strict=True):
        cov = np.array([[sx * sx, rho * sx * sy], [rho * sx * sy, sy * sy]])
        u = np.array([np.cos(np.radians(ai)), np.sin(np.radians(ai))])
        v = np.array([-u[1], u[0]])
        # the ellipse's axes are the covariance's eigenvectors with half-lengths sqrt(eigenvalue)
        np.testing.assert_allclose(u @ cov @ u, (wi / 2) ** 2, rtol=1e-9)
        np.testing.assert_allclose(v @ cov @ v, (hi / 2) ** 2, rtol=1e-9)
        assert abs(u @ cov @ v) < 1e-9 and wi >= hi


def test_square_view_and_scale_bar_length() -> None:
    lo, hi = square_view(np.array([[0.0, 0.0], [40.0, 10.0], [np.nan, 1.0]]), margin=5)
    np.testing.assert_allclose(lo, [-5, -20])
    np.testing.assert_allclose(hi, [45, 30])
    assert [nice_length(s) for s in (50, 240, 7, 1000)] == [10, 20, 1, 200]
