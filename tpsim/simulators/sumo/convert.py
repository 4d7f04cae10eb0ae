"""SUMO state -> the trajectory format: object types and box centre / heading.

SUMO reports a vehicle's *front bumper centre* and its angle in *degrees clockwise from north*
(0 = +y, 90 = +x). The format wants the box centre and the yaw in radians counter-clockwise
from +x in (-pi, pi]::

    heading = wrap(pi/2 - radians(angle))
    centre  = front - length/2 * (cos(heading), sin(heading))

Persons (pedestrians) are reported at their centre already, so they are not shifted.
"""

from __future__ import annotations

import numpy as np

from tpsim.format.tracks import AgentType
from tpsim.simulators.recording import wrap_angle

# SUMO vehicle classes -> ApolloScape object_type; anything unlisted is OTHER (5)
OBJECT_TYPE_OF_VCLASS: dict[str, int] = {
    "passenger": AgentType.SMALL_VEHICLE,
    "private": AgentType.SMALL_VEHICLE,
    "taxi": AgentType.SMALL_VEHICLE,
    "evehicle": AgentType.SMALL_VEHICLE,
    "emergency": AgentType.SMALL_VEHICLE,
    "authority": AgentType.SMALL_VEHICLE,
    "bus": AgentType.BIG_VEHICLE,
    "coach": AgentType.BIG_VEHICLE,
    "truck": AgentType.BIG_VEHICLE,
    "trailer": AgentType.BIG_VEHICLE,
    "delivery": AgentType.BIG_VEHICLE,
    "pedestrian": AgentType.PEDESTRIAN,
    "bicycle": AgentType.BICYCLE,
    "moped": AgentType.BICYCLE,
    "motorcycle": AgentType.BICYCLE,
}


def object_type_of_vclass(vclass: str) -> int:
    """The ``AgentType`` value of a SUMO vehicle class (``"passenger"`` -> 1, ... ``"ship"`` ->
    5)."""
    return int(OBJECT_TYPE_OF_VCLASS.get(vclass, AgentType.OTHER))


def heading_from_sumo_angle(angle_deg: np.ndarray) -> np.ndarray:
    """``[N]`` SUMO angles [deg, clockwise from north] -> headings [rad, CCW from +x] in (-pi,
    pi]."""
    return wrap_angle(np.pi / 2 - np.radians(np.asarray(angle_deg, dtype=np.float64)))


def sumo_to_centre(
    x: np.ndarray,
    y: np.ndarray,
    angle_deg: np.ndarray,
    length: np.ndarray,
    front: np.ndarray | bool = True,
) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Convert SUMO positions ``[N]`` [m] and angles ``[N]`` [deg] to box centres and headings.

    ``front`` (per agent or for all) says the position is the front bumper (vehicles), so it is
    moved back by ``length/2`` [m] along the heading; persons pass ``front=False``.
    Returns ``(cx [N], cy [N], heading [N] rad)``.
    """
    heading = heading_from_sumo_angle(angle_deg)
    back = 0.5 * np.asarray(length, dtype=np.float64) * np.asarray(front, dtype=np.float64)
    cx = np.asarray(x, dtype=np.float64) - back * np.cos(heading)
    cy = np.asarray(y, dtype=np.float64) - back * np.sin(heading)
    return cx, cy, heading
