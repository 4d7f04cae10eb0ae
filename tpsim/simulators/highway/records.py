"""``RoadUser`` records: everyone on a tpsim highway-env road, in tpsim's right-handed frame."""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any


@dataclass(frozen=True)
class RoadUser:
    """One road user at one instant, in tpsim's frame (x east, y north, heading CCW from +x)."""

    tpsim_id: int
    object_type: int  # AgentType value
    kind: str  # car | truck | bus | bicycle | pedestrian | obstacle
    x: float  # [m] box centre
    y: float  # [m]
    length: float  # [m]
    width: float  # [m]
    height: float  # [m]
    heading: float  # [rad]
    speed: float  # [m/s]
    obj: Any  # the highway-env object itself


def road_users(env: Any) -> list[RoadUser]:
    """All road users of a tpsim highway-env env, ids attached on first sight.

    highway-env's y axis points down, so y and heading change sign; positions are already box
    centres. Vehicles come first (in highway-env's order), then pedestrians.
    """
    road = env.unwrapped.road
    out = []
    for obj in [*road.vehicles, *road.pedestrians]:
        out.append(
            RoadUser(
                tpsim_id=road.uid(obj),
                object_type=int(getattr(obj, "TPSIM_TYPE", 1)),
                kind=getattr(obj, "KIND", "car"),
                x=float(obj.position[0]),
                y=-float(obj.position[1]),
                length=float(obj.LENGTH),
                width=float(obj.WIDTH),
                height=float(getattr(obj, "HEIGHT", 1.5)),
                heading=-float(obj.heading),
                speed=float(obj.speed),
                obj=obj,
            )
        )
    return out
