"""Pedestrians for highway-env: walking along road sides and crossing on crosswalks.

A pedestrian follows a polyline of waypoints (a route on sidewalks); some segments of the
route are crossings of a ``Crosswalk``. At the kerb it waits until every vehicle heading for
the crosswalk is either past it or far enough away to stop comfortably (gap acceptance), then
commits and crosses; while anyone is committed on a crosswalk, vehicles yield to it
(``road.MixedRoadMixin.crosswalk_acceleration``). Coordinates are highway-env's (y down).
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any

import numpy as np
from highway_env.vehicle.objects import RoadObject

from tpsim.format.tracks import AgentType
from tpsim.simulators.wander import Wander, drift

__all__ = ["Crosswalk", "Pedestrian", "PedestrianRoute", "Wander", "keep_right"]


@dataclass
class Crosswalk:
    """A zebra crossing: a strip ``width`` metres wide across the road at ``centre``."""

    centre: np.ndarray  # [2] [m]
    across: np.ndarray  # [2] unit vector across the road
    half_length: float  # [m] from the centre to each kerb
    width: float = 3.0  # [m] along the road
    # (lane index, longitudinal coordinate of the crosswalk centre on that lane [m]); set by the
    # road
    lanes: list[tuple[tuple[str, str, int], float]] = field(default_factory=list)
    users: set[int] = field(default_factory=set)  # ids of pedestrians committed to crossing
    marked: bool = True  # False: a place where walkers cross without a crosswalk (jaywalking)

    def polygon(self, margin: float = 0.0) -> np.ndarray:
        """Corners [5, 2] (closed) of the strip, ``margin`` metres larger along the road [m]."""
        along = np.array([-self.across[1], self.across[0]])
        a, w = self.half_length, self.width / 2 + margin
        corners = [
            self.centre + sa * a * self.across + sw * w * along
            for sa, sw in ((-1, -1), (-1, 1), (1, 1), (1, -1), (-1, -1))
        ]
        return np.array(corners)

    def kerb(self, side: int) -> np.ndarray:
        """The waiting point on kerb ``side`` (+1 or -1) [m]."""
        return self.centre + side * self.half_length * self.across


@dataclass
class PedestrianRoute:
    """Waypoints [K, 2] [m] and the crosswalk crossed by each segment that is a crossing."""

    waypoints: np.ndarray
    crossings: dict[int, Crosswalk]


def keep_right(points: np.ndarray, offset: float) -> np.ndarray:
    """The polyline [K, 2] shifted ``offset`` metres to the walker's right (highway-env frame)."""
    d = np.diff(points, axis=0)
    d /= np.maximum(np.linalg.norm(d, axis=1, keepdims=True), 1e-9)
    # y points down in highway-env, so (-dy, dx) is the right-hand side of a heading (dx, dy).
    right = np.stack([-d[:, 1], d[:, 0]], axis=1)
    normals = np.vstack([right[:1], right[:-1] + right[1:], right[-1:]])
    normals /= np.maximum(np.linalg.norm(normals, axis=1, keepdims=True), 1e-9)
    return points + offset * normals


class Pedestrian(RoadObject):
    """A walker (type 3), 0.5 x 0.5 m, following a ``PedestrianRoute`` at its own speed."""

    TPSIM_TYPE: int = int(AgentType.PEDESTRIAN)
    KIND = "pedestrian"
    LENGTH = 0.5  # [m]
    WIDTH = 0.5  # [m]
    HEIGHT = 1.7  # [m]
    CROSSING_SPEEDUP = 1.1  # people walk a little faster on a crossing
    accept_brake: float | None = (
        None  # [m/s2] braking it expects of drivers before it steps out (None: the road's)
    )
    position: np.ndarray  # [2] m, highway-env's RoadObject's (declared for the type checker)

    def __init__(
        self,
        road: Any,
        route: PedestrianRoute,
        speed: float,
        segment: int = 0,
        position: np.ndarray | None = None,
        wander: Wander | None = None,
        rng: np.random.Generator | None = None,
        pause: tuple[float, float] | None = None,
    ) -> None:
        start = route.waypoints[segment] if position is None else position
        # road=None: a pedestrian is not on a lane; highway-env must not snap it to one.
        super().__init__(None, start, 0.0, 0.0)
        self.road = road  # a road.MixedRoadMixin (typed Any: road.py imports this module)
        self.route = route
        self.walking_speed = float(speed)  # [m/s]
        self.segment = segment
        self.waiting = False
        self.committed = False
        self.finished = False
        self.collidable = False  # highway-env's own collision physics must not push it around
        self.heading = self._segment_heading()
        # wandering (None: on the route): where the route puts the walker, the offset [m] from
        # there and the deviation psi [rad] of the direction of travel
        self.wander = wander if wander is not None and wander.sigma > 0 else None
        if self.wander is not None and rng is None:
            raise ValueError("a wandering pedestrian needs its own random generator")
        self._rng = rng
        self._on_route = np.asarray(self.position, dtype=np.float64).copy()
        self._offset = np.zeros(2)
        self._psi = 0.0
        # (metres walked, seconds): stand that long once it has walked that far (not on a crossing)
        self._pause = pause
        self._walked = 0.0  # [m]

    def _segment_heading(self) -> float:
        wp = self.route.waypoints
        d = wp[self.segment + 1] - wp[self.segment]
        return float(np.arctan2(d[1], d[0]))

    def step(self, dt: float) -> None:
        """Walk ``dt`` seconds along the route (waiting at kerbs for a gap, standing a while if it
        pauses), wandering off it if set."""
        if self._pause is not None:
            at, left = self._pause
            if (
                left > 0
                and self._walked >= at
                and not self.committed
                and self.segment not in self.route.crossings
            ):
                self._pause = (at, left - dt)
                self.speed = 0.0
                return
        if self.wander is None:
            self._walk(dt)
            return
        shown = self.position
        self.position = self._on_route
        self._walk(dt)
        self._on_route = self.position
        rng = self._rng
        if (
            self.speed > 0 and rng is not None
        ):  # a waiting walker stands where it is (a wanderer has an rng)
            # y points down in highway-env: (-sin, cos) of the heading is the walker's right
            right = np.array([-np.sin(self.heading), np.cos(self.heading)])
            self._offset, self._psi = drift(
                self.wander,
                self._offset,
                self._psi,
                right,
                self.speed,
                dt,
                float(rng.standard_normal()),
            )
        self.position = self._on_route + self._offset
        moved = self.position - shown
        if float(np.linalg.norm(moved)) > 1e-6:
            self.heading = float(np.arctan2(moved[1], moved[0]))

    def _walk(self, dt: float) -> None:
        """Move ``position`` ``dt`` seconds along the route, waiting at kerbs for a gap."""
        wp = self.route.waypoints
        budget = dt
        self.speed = 0.0
        while budget > 1e-9 and not self.finished:
            cw = self.route.crossings.get(self.segment)
            if cw is not None and not self.committed:
                clear = (
                    self.road.crosswalk_clear(cw)
                    if self.accept_brake is None
                    else self.road.crosswalk_clear(cw, self.accept_brake)
                )
                if not clear:
                    self.waiting = True
                    self.heading = self._segment_heading()
                    return
                self.waiting = False
                self.committed = True
                cw.users.add(id(self))
            speed = self.walking_speed * (self.CROSSING_SPEEDUP if cw is not None else 1.0)
            target = wp[self.segment + 1]
            to_go = target - self.position
            dist = float(np.linalg.norm(to_go))
            self.heading = float(np.arctan2(to_go[1], to_go[0])) if dist > 1e-6 else self.heading
            reach = speed * budget
            self.speed = speed
            if reach < dist:
                self.position = self.position + to_go / dist * reach
                self._walked += reach
                return
            self.position = target.astype(np.float64).copy()
            self._walked += dist
            budget -= dist / speed
            if cw is not None:
                cw.users.discard(id(self))
                self.committed = False
            self.segment += 1
            if self.segment >= len(wp) - 1:
                self.finished = True

    def release(self) -> None:
        """Leave any crosswalk this pedestrian is committed to (when it is removed)."""
        for cw in self.route.crossings.values():
            cw.users.discard(id(self))

    @property
    def velocity(self) -> np.ndarray:
        return self.speed * self.direction

    def to_dict(self, origin_vehicle: Any = None, observe_intentions: bool = True) -> dict:
        """highway-env's observation row, with this walker's velocity."""
        d = super().to_dict(None, observe_intentions)
        d["vx"], d["vy"] = (float(v) for v in self.velocity)
        d["heading"] = self.heading
        if origin_vehicle is not None:
            origin = origin_vehicle.to_dict()
            for key in ("x", "y", "vx", "vy"):
                d[key] -= origin[key]
        return d
