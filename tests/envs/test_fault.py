import numpy as np
import pytest

from tpsim.envs.fault import Box, CollisionKind, classify


def car(x, y, heading_deg, speed, length=4.6, width=1.8):
    h = np.deg2rad(heading_deg)
    return Box(np.array([x, y], float), h, length, width, speed * np.array([np.cos(h), np.sin(h)]))


@pytest.mark.parametrize(
    ("ego", "other", "kind", "fault"),
    [
        # ego drives into the back of a slower car ahead: its front edge touches the other's rear
        (car(0, 0, 0, 10), car(4.7, 0, 0, 3), CollisionKind.ACTIVE_FRONT, True),
        # a faster car runs into the back of the moving ego
        (car(0, 0, 0, 5), car(-4.7, 0, 0, 12), CollisionKind.ACTIVE_REAR, False),
        # the ego stands still and is hit (from any side)
        (car(0, 0, 0, 0), car(0, 3.0, -90, 8), CollisionKind.STOPPED_EGO, False),
        # a walker standing in the lane is hit
        (car(0, 0, 0, 8), car(2.5, 0.5, 90, 0, 0.5, 0.5), CollisionKind.STOPPED_TRACK, True),
        # the ego's nose hits the side of a car crossing in front of it (ego T-bones it)
        (car(0, 0, 0, 8), car(3.3, 0.0, 90, 8), CollisionKind.ACTIVE_FRONT, True),
        # a crossing car T-bones the side of the ego: lateral, the other closes, not the ego
        (car(0, 0, 0, 8), car(0.0, 2.2, -90, 8), CollisionKind.ACTIVE_LATERAL, False),
        # the ego drifts sideways into a slow car beside it: lateral, the ego closes
        (
            Box(np.zeros(2), 0.0, 4.6, 1.8, np.array([6.0, 3.0])),
            car(-1.0, 1.9, 0, 5.5),
            CollisionKind.ACTIVE_LATERAL,
            True,
        ),
    ],
)
def test_nuplan_collision_types(ego, other, kind, fault):
    v = classify(ego, other)
    assert v.kind == kind
    assert v.at_fault is fault


def test_front_needs_contact_with_the_nose():
    # the same crossing car, once in front of the nose and once beside the rear half:
    # the verdict must depend on where the contact is (the test is not vacuous)
    ego = car(0, 0, 0, 8)
    assert classify(ego, car(3.3, 0.0, 90, 8)).kind == CollisionKind.ACTIVE_FRONT
    assert classify(ego, car(-1.0, 2.2, -90, 8)).kind == CollisionKind.ACTIVE_LATERAL
