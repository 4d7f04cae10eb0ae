"""SUMO -> format conversion: heading convention, front-bumper to centre, vehicle classes."""

from __future__ import annotations

import numpy as np

from tpsim.format.tracks import AgentType
from tpsim.simulators.sumo.convert import (
    heading_from_sumo_angle,
    object_type_of_vclass,
    sumo_to_centre,
)


def test_heading_is_ccw_from_x_in_half_open_interval() -> None:
    got = heading_from_sumo_angle(np.array([0.0, 90.0, 180.0, 270.0, 45.0, 360.0]))
    want = np.array([np.pi / 2, 0.0, -np.pi / 2, np.pi, np.pi / 4, np.pi / 2])
    np.testing.assert_allclose(got, want, atol=1e-12)
    assert np.all((got > -np.pi) & (got <= np.pi))


def test_front_bumper_moves_back_half_a_length() -> None:
    # a 4 m car heading east (SUMO 90 deg) with its front at x=10; a pedestrian is not moved
    cx, cy, h = sumo_to_centre(
        np.array([10.0, 3.0]),
        np.array([5.0, 3.0]),
        np.array([90.0, 0.0]),
        np.array([4.0, 0.4]),
        np.array([True, False]),
    )
    np.testing.assert_allclose(cx, [8.0, 3.0], atol=1e-12)
    np.testing.assert_allclose(cy, [5.0, 3.0], atol=1e-12)
    # heading north: the centre lies south of the front
    cx, cy, _ = sumo_to_centre(np.array([0.0]), np.array([0.0]), np.array([0.0]), np.array([6.0]))
    np.testing.assert_allclose([cx[0], cy[0]], [0.0, -3.0], atol=1e-12)


def test_vehicle_classes_map_to_apolloscape_types() -> None:
    assert object_type_of_vclass("passenger") == AgentType.SMALL_VEHICLE
    for vc in ("bus", "truck", "coach", "trailer", "delivery"):
        assert object_type_of_vclass(vc) == AgentType.BIG_VEHICLE
    assert object_type_of_vclass("pedestrian") == AgentType.PEDESTRIAN
    for vc in ("bicycle", "moped", "motorcycle"):
        assert object_type_of_vclass(vc) == AgentType.BICYCLE
    assert object_type_of_vclass("rail") == AgentType.OTHER
