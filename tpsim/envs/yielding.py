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

One more rule, for every pair: a vehicle is never made to yield to the vehicle that follows it
(whose IDM leader it is). highway-env's regulation can stop a vehicle for a conflict with its own
follower, which then waits behind it for good: two cars merging into one lane, the second
following the first, held each other for a whole episode, and a bus turning ahead of the ego
stopped for the ego behind it (seed 17 at density 1 timed out that way).
"""

from __future__ import annotations

from functools import cache
from typing import Any


class EgoPriorityMixin:
    """Put before a ``RegulatedRoad`` subclass; ``priority_ego`` is the vehicle every other yields to."""

    priority_ego: Any = None

    def respect_priorities(self, v1: Any, v2: Any) -> Any:
        """The vehicle that yields in a conflict of ``v1`` and ``v2``: the follower where one
        follows the other (the ego is never stopped: highway-env skips it), else not the ego."""
        if self.neighbour_vehicles(v2)[0] is v1:  # type: ignore[attr-defined]
            return v2
        if self.neighbour_vehicles(v1)[0] is v2:  # type: ignore[attr-defined]
            return v1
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
    road.__class__ = ego_priority_class(road.__class__)
    road.priority_ego = ego
