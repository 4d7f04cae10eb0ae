"""Junction traffic that reacts to the ego: highway-env's regulation with the ego as a priority road user.

highway-env's ``RegulatedRoad`` checks every pair of vehicles for a possible conflict over the
next 3 s (constant-speed paths) and makes the one on the lower-priority lane yield (target
speed 0), but it never makes a vehicle yield to an agent-driven ``MDPVehicle``, so its traffic
drives through the ego whatever the ego does. Here every conflict that involves the ego is
resolved by the other vehicle yielding (cars, trucks, buses and bicycles alike: IDM braking, at
most highway-env's 6 m/s^2, so a vehicle already too close still arrives). Within a lane
highway-env's IDM already follows the ego as its leader. What is left to the ego is what a
careful driver must do anyway: not run into vehicles that cannot stop any more, walkers on a
crosswalk (tpsim's pedestrians wait at the kerb for approaching vehicles, the ego included)
and the vehicle ahead.
"""

from __future__ import annotations

from functools import cache
from typing import Any


class EgoPriorityMixin:
    """Put before a ``RegulatedRoad`` subclass; ``priority_ego`` is the vehicle every other yields to."""

    priority_ego: Any = None

    def respect_priorities(self, v1: Any, v2: Any) -> Any:
        """The vehicle that yields in a conflict of ``v1`` and ``v2`` (never the ego)."""
        if v1 is self.priority_ego:
            return v2
        if v2 is self.priority_ego:
            return v1
        return super().respect_priorities(v1, v2)  # type: ignore[misc]


@cache
def ego_priority_class(base: type) -> type:
    """``EgoPriorityMixin`` on top of the road class ``base``."""
    return type(f"EgoPriority{base.__name__}", (EgoPriorityMixin, base), {})


def yield_to_ego(road: Any, ego: Any) -> None:
    """Make ``road`` (a ``RegulatedRoad``) resolve every conflict with ``ego`` in the ego's favour, in place."""
    road.__class__ = ego_priority_class(type(road))
    road.priority_ego = ego
