"""``MixedRoadMixin``: a highway-env road that also carries pedestrians and crosswalks.

The class is mixed into whatever road class the highway-env environment builds (``Road``, or
``RegulatedRoad`` for the intersection), so highway-env's own vehicle logic is untouched. On top
of it the road steps the pedestrians, tells vehicles how hard to brake for someone on, or
about to step into, their lane on a crosswalk ahead, tells pedestrians whether a crosswalk is
clear, and counts collisions
(distinct pairs of road users whose boxes overlapped at some simulation step).
"""

from __future__ import annotations

from functools import cache
from typing import Any

import numpy as np
from highway_env import utils
from highway_env.road.lane import StraightLane
from highway_env.road.road import Road
from highway_env.vehicle.objects import Landmark, Obstacle

from tpsim.simulators.highway.lanes import EPS, fast_lane_class, on_lane_candidates
from tpsim.simulators.highway.pedestrian import Crosswalk, Pedestrian

VEHICLE_HORIZON = 120.0  # [m] how far along its path a vehicle looks for an occupied crosswalk
PEDESTRIAN_HORIZON = 100.0  # [m] how far a waiting pedestrian looks for approaching vehicles
COMFORT_BRAKE = 2.5  # [m/s2] a pedestrian only steps out if every vehicle can stop at this
REACTION_TIME = 0.8  # [s]
STOP_MARGIN = 1.0  # [m] a vehicle this far or more before the crosswalk, stopped, lets people go
LANE_MARGIN = 1.0  # [m] beside its lane a walker still makes a vehicle wait
CLEAR_MARGIN = (
    1.5  # [s] a vehicle passes a walker's path only this long before the walker reaches it
)
STOPPED = 0.5  # [m/s] below this a vehicle counts as waiting


class MixedRoadMixin:
    """Pedestrians, crosswalks and collision counts on top of a highway-env road."""

    # Set by the highway-env ``Road`` this is mixed into (declared for the type checker only)
    network: Any
    vehicles: list[Any]
    objects: list[Any]
    neighbour_vehicles_connected_lanes: Any  # Road's method (vehicle, lane_index) -> (front, rear)
    # and, for enforce_road_rules, by highway-env's ``RegulatedRoad``
    YIELD_DURATION: float  # [s]
    REGULATION_FREQUENCY: int  # [Hz]
    YIELDING_COLOR: Any
    respect_priorities: Any  # RegulatedRoad's method (vehicle, vehicle) -> the one that yields

    def init_mixed(self, crosswalks: list[Crosswalk]) -> None:
        """Attach the crosswalks (matched to the straight lanes they cross) and empty counters."""
        self.pedestrians: list[Pedestrian] = []
        self.crosswalks = crosswalks
        for cw in crosswalks:
            cw.lanes = _lanes_across(self.network, cw)
        self.collision_pairs: dict[str, set[frozenset[int]]] = {
            "vehicle_vehicle": set(),
            "vehicle_bicycle": set(),
            "vehicle_pedestrian": set(),
            "vehicle_obstacle": set(),
        }
        self._next_uid = 1
        # id(vehicle) -> (lane index, longitudinal [m]) of a line it must stop at this frame
        self.give_way: dict[int, tuple[tuple[str, str, int], float]] = {}

    def uid(self, obj: Any) -> int:
        """A stable id for a road user, attached to the object when first seen."""
        uid = getattr(obj, "tpsim_id", None)
        if uid is None:
            uid = obj.tpsim_id = self._next_uid
            self._next_uid += 1
        return uid

    # -- stepping --------------------------------------------------------------------------
    def step(self, dt: float) -> None:
        """Vehicles (highway-env), then pedestrians, then the collision count."""
        for v in self.vehicles:
            v.tpsim_wait = getattr(v, "tpsim_wait", 0.0) + dt if v.speed < STOPPED else 0.0
        super().step(dt)  # type: ignore[misc]
        for p in self.pedestrians:
            p.step(dt)
        self._count_collisions()

    def _count_collisions(self) -> None:
        from tpsim.simulators.highway.vehicles import Bicycle

        vehicles = self.vehicles
        for i, a in enumerate(vehicles):
            if not a.crashed:
                continue
            for b in vehicles[i + 1 :] + self.objects:
                if _overlap(a, b):
                    if isinstance(b, Obstacle):
                        kind = "vehicle_obstacle"
                    elif isinstance(a, Bicycle) or isinstance(b, Bicycle):
                        kind = "vehicle_bicycle"
                    else:
                        kind = "vehicle_vehicle"
                    self.collision_pairs[kind].add(frozenset((self.uid(a), self.uid(b))))
        walkers = self.pedestrians
        if not walkers or not vehicles:
            return
        # _overlap's own distance test, vectorised with EPS to spare: the exact test runs on the
        # rest
        pw, pv = np.array([p.position for p in walkers]), np.array([v.position for v in vehicles])
        reach = (
            np.array([p.diagonal for p in walkers])[:, None]
            + np.array([v.diagonal for v in vehicles])[None]
        ) / 2
        close = np.linalg.norm(pw[:, None] - pv[None], axis=-1) <= reach + EPS
        for i, j in zip(*np.nonzero(close), strict=True):
            p, v = walkers[i], vehicles[j]
            if _overlap(p, v):
                self.collision_pairs["vehicle_pedestrian"].add(
                    frozenset((self.uid(p), self.uid(v)))
                )

    def act(self) -> None:
        """Every vehicle decides (highway-env's). Nobody moves while they decide, so the road users
        on a lane are worked out once for all the neighbour searches of this step
        (``_RoadUsers``)."""
        self._users: _RoadUsers | None = _RoadUsers(self)
        try:
            super().act()  # type: ignore[misc]
        finally:
            self._users = None

    def neighbour_vehicles(self, vehicle: Any, lane_index: Any = None) -> tuple[Any, Any]:
        """The vehicles ahead of and behind ``vehicle`` on ``lane_index`` (highway-env's search).

        As highway-env's with ``neighbour_vehicles_connected_lanes``, except that a connected
        segment running back the way the lane came (a U-turn in the road graph) is not searched:
        the segment after an intersection's exit lane is the same arm's entry lane, so a queue on
        the exit took the vehicles just spawned on the entry for its leaders, and the junction
        gridlocked within two minutes at density 1.

        Each road user is tested on the searched lanes in highway-env's order with highway-env's
        ``local_coordinates`` and ``on_lane``; ``_RoadUsers`` keeps those answers per lane, so the
        result is the same as testing everyone for every search.
        """
        lane_index = lane_index or vehicle.lane_index
        if not lane_index:
            return None, None
        lane = self.network.get_lane(lane_index)
        s = lane.local_coordinates(vehicle.position)[0]
        searched = self._searched_lanes(lane_index)
        users = getattr(self, "_users", None) or _RoadUsers(self)
        on = [users.on(search_lane) for search_lane, _ in searched]
        s_front = s_rear = None
        v_front = v_rear = None
        for k in sorted(set().union(*on)):
            v = users.users[k]
            if v is vehicle:
                continue
            for (_, offset), on_lane in zip(searched, on, strict=True):
                if k not in on_lane:
                    continue
                s_v = on_lane[k] + offset
                if s <= s_v and (s_front is None or s_v <= s_front):
                    s_front, v_front = s_v, v
                if s_v < s and (s_rear is None or s_v > s_rear):
                    s_rear, v_rear = s_v, v
                break
        return v_front, v_rear

    def _searched_lanes(self, lane_index: Any) -> list[tuple[Any, float]]:
        """The lanes ``neighbour_vehicles`` searches for ``lane_index`` with the offsets [m] of
        their longitudinal coordinates (the network is fixed: worked out once per lane)."""
        cache = self.__dict__.setdefault("_searched", {})
        hit = cache.get(lane_index)
        if hit is not None:
            return hit
        net = self.network
        lane = net.get_lane(lane_index)
        searched = [(lane, 0.0)]
        if self.neighbour_vehicles_connected_lanes:
            _from, _to, _id = lane_index
            end = lane.heading_at(lane.length)
            for nxt in net.graph.get(_to, {}).values():
                if nxt:
                    n = nxt[min(_id, len(nxt) - 1)]
                    if np.cos(n.heading_at(0.0) - end) > 0:
                        searched.append((n, lane.length))
            start = lane.heading_at(0.0)
            for to_dict in net.graph.values():
                prev = to_dict.get(_from)
                if prev:
                    p = prev[min(_id, len(prev) - 1)]
                    if np.cos(p.heading_at(p.length) - start) > 0:
                        searched.append((p, -p.length))
        cache[lane_index] = searched
        return searched

    def enforce_road_rules(self) -> None:
        """highway-env's ``RegulatedRoad.enforce_road_rules`` (the same decisions in the same
        order), with each vehicle's constant-speed path predicted once instead of once per pair, and
        the pairs whose paths never come within a vehicle length (vectorised, 1e-6 m margin) skipped
        without the exact test."""
        from highway_env.vehicle.controller import ControlledVehicle, MDPVehicle

        for v in self.vehicles:
            if getattr(v, "is_yielding", False):
                if v.yield_timer >= self.YIELD_DURATION * self.REGULATION_FREQUENCY:
                    v.target_speed = v.lane.speed_limit
                    delattr(v, "color")
                    v.is_yielding = False
                else:
                    v.yield_timer += 1
        vehicles = self.vehicles
        for i, j in conflicting_pairs(vehicles):  # the checks do not depend on who yields
            yielding = self.respect_priorities(vehicles[i], vehicles[j])
            if (
                yielding is not None
                and isinstance(yielding, ControlledVehicle)
                and not isinstance(yielding, MDPVehicle)
            ):
                yielding.color = self.YIELDING_COLOR
                yielding.target_speed = 0
                yielding.is_yielding = True
                yielding.yield_timer = 0

    def collision_counts(self) -> dict[str, int]:
        """Distinct colliding pairs so far, by kind (bicycle pairs are not in vehicle_vehicle)."""
        return {k: len(v) for k, v in sorted(self.collision_pairs.items())}

    def remove_pedestrian(self, p: Pedestrian) -> None:
        p.release()
        self.pedestrians.remove(p)

    # -- yielding --------------------------------------------------------------------------
    def crosswalk_acceleration(self, vehicle: Any) -> float | None:
        """IDM acceleration [m/s2] to stop before the first occupied crosswalk on the path (or a
        give-way line it was told to respect), or None."""
        acc = None
        stop = self.give_way.get(id(vehicle))
        if stop is not None:
            d = path_distance(vehicle, stop[0], stop[1], VEHICLE_HORIZON)
            if d is not None and d - vehicle.LENGTH / 2 > -0.5:
                acc = vehicle.yield_acceleration(max(d - vehicle.LENGTH / 2, 0.0))
        for cw in self.crosswalks:
            if not cw.users:
                continue
            walkers = [p for p in self.pedestrians if id(p) in cw.users]
            for lane_index, s_centre in cw.lanes:
                d = path_distance(vehicle, lane_index, s_centre - cw.width / 2, VEHICLE_HORIZON)
                if d is None:
                    continue
                gap = d - vehicle.LENGTH / 2
                if gap < -0.5:
                    continue  # already on it: clearing the crosswalk beats stopping on it
                # the time it needs to be past the crosswalk, were it to go on at its speed
                t_clear = (max(gap, 0.0) + cw.width + vehicle.LENGTH) / max(
                    vehicle.speed, 2.0
                ) + CLEAR_MARGIN
                if not any(
                    # the walkers are on the other side and will not reach this lane in time
                    _in_lane_within(self.network.get_lane(lane_index), p, t_clear)
                    for p in walkers
                ):
                    continue
                a = vehicle.yield_acceleration(max(gap, 0.0))
                acc = a if acc is None else min(acc, a)
        return acc

    def crosswalk_clear(self, cw: Crosswalk, brake: float = COMFORT_BRAKE) -> bool:
        """Whether a pedestrian may step onto ``cw``: no vehicle on it, all others can stop
        braking at ``brake`` [m/s2] (a hasty walker accepts harder braking)."""
        strip = cw.polygon(margin=0.5)
        zero = np.zeros(2)
        for v in self.vehicles:
            if np.linalg.norm(v.position - cw.centre) < v.diagonal / 2 + cw.half_length + cw.width:
                if utils.are_polygons_intersecting(v.polygon(), strip, zero, zero)[0]:
                    return False
            for lane_index, s_centre in cw.lanes:
                d = path_distance(v, lane_index, s_centre - cw.width / 2, PEDESTRIAN_HORIZON)
                if d is None:
                    continue
                if d + v.LENGTH / 2 < -cw.width - 0.5:
                    continue  # its rear is past the far edge
                gap = d - v.LENGTH / 2
                speed = max(v.speed, 0.0)
                if (
                    gap < STOP_MARGIN
                    or gap < speed * speed / (2 * brake) + speed * REACTION_TIME + STOP_MARGIN
                ):
                    return False
        return True


def path_distance(vehicle: Any, lane_index: tuple, s_target: float, horizon: float) -> float | None:
    """Distance [m] from ``vehicle``'s centre along its planned path to ``s_target`` on a lane.

    The path is the lane the vehicle follows (its target lane) and then its route; ``None`` when
    the lane is not on the path within ``horizon`` metres. Negative when already past.
    """
    net = vehicle.road.network
    current = getattr(vehicle, "target_lane_index", None) or vehicle.lane_index
    if current is None:
        return None
    for index in (vehicle.lane_index, current):  # where it is, and the lane it already steers for
        if index is not None and index[:2] == lane_index[:2]:
            d = s_target - net.get_lane(index).local_coordinates(vehicle.position)[0]
            return d if d <= horizon else None
    lane = net.get_lane(current)
    s_v = lane.local_coordinates(vehicle.position)[0]
    dist = lane.length - s_v
    route = getattr(vehicle, "route", None) or []
    roads = [r[:2] for r in route]
    start = roads.index(current[:2]) + 1 if current[:2] in roads else 0
    for _from, _to in roads[start:]:
        if dist > horizon:
            return None
        if (_from, _to) == lane_index[:2]:
            return dist + s_target
        dist += net.graph[_from][_to][0].length
    return None


class _RoadUsers:
    """The vehicles and objects a neighbour search looks at (landmarks left out), in highway-env's
    order, their positions, and per lane the ones on it (``on``)."""

    def __init__(self, road: Any) -> None:
        self.users = [v for v in road.vehicles + road.objects if not isinstance(v, Landmark)]
        self.pos = np.array([v.position for v in self.users], dtype=float).reshape(-1, 2)
        self._on: dict[int, dict[int, float]] = {}

    def on(self, lane: Any) -> dict[int, float]:
        """``{user index: longitudinal [m]}`` of the users on ``lane`` by highway-env's test
        (``on_lane`` with margin 1), run on the candidates a vectorised test leaves
        (``lanes.on_lane_candidates``, 1e-6 m to spare)."""
        hit = self._on.get(id(lane))
        if hit is None:
            hit = {}
            for k in np.flatnonzero(on_lane_candidates(lane, self.pos, 1.0)).tolist():
                position = self.users[k].position
                s_v, lat_v = lane.local_coordinates(position)
                if lane.on_lane(position, s_v, lat_v, margin=1):
                    hit[k] = s_v
            self._on[id(lane)] = hit
        return hit


CONFLICT_TIMES = np.arange(
    0.25, 3, 0.25
)  # [s] highway-env's is_conflict_possible: horizon 3, step 0.25


def conflicting_pairs(vehicles: list[Any]) -> list[tuple[int, int]]:
    """The pairs ``(i, j)``, ``i < j``, in highway-env's order, for which
    ``RegulatedRoad.is_conflict_possible`` holds: each path predicted once, the pairs that never
    come within a vehicle length skipped."""
    if len(vehicles) < 2:
        return []
    paths = [v.predict_trajectory_constant_speed(CONFLICT_TIMES) for v in vehicles]
    xy = np.array([np.asarray(p[0], dtype=float) for p in paths])  # [V, T, 2]
    length = np.array([v.LENGTH for v in vehicles], dtype=float)
    near = (np.linalg.norm(xy[None, :] - xy[:, None], axis=-1) <= length[:, None, None] + EPS).any(
        axis=-1
    )
    return [
        (i, j)
        for i in range(len(vehicles) - 1)
        for j in (np.flatnonzero(near[i, i + 1 :]) + i + 1).tolist()
        if _conflict(vehicles[i], vehicles[j], paths[i], paths[j])
    ]


def _conflict(v1: Any, v2: Any, path1: tuple, path2: tuple) -> bool:
    """highway-env's ``RegulatedRoad.is_conflict_possible`` on the two vehicles' predicted paths."""
    for position_1, heading_1, position_2, heading_2 in zip(*path1, *path2, strict=False):
        if np.linalg.norm(position_2 - position_1) > v1.LENGTH:
            continue
        if utils.rotated_rectangles_intersect(
            (position_1, 1.5 * v1.LENGTH, 0.9 * v1.WIDTH, heading_1),
            (position_2, 1.5 * v2.LENGTH, 0.9 * v2.WIDTH, heading_2),
        ):
            return True
    return False


def _in_lane_within(lane: Any, walker: Pedestrian, horizon: float) -> bool:
    """Whether ``walker`` is on ``lane`` (give or take ``LANE_MARGIN``) or reaches it within
    ``horizon`` seconds at its current velocity: drivers wait for people on or heading into
    their own lane, not for anyone anywhere on a wide crossing."""
    half = lane.width_at(0.0) / 2 + LANE_MARGIN
    lat_now = lane.local_coordinates(walker.position)[1]
    lat_then = lane.local_coordinates(walker.position + walker.velocity * horizon)[1]
    lo, hi = min(lat_now, lat_then), max(lat_now, lat_then)
    return bool(lo <= half and hi >= -half)


def _lanes_across(network: Any, cw: Crosswalk) -> list[tuple[tuple[str, str, int], float]]:
    lanes = []
    for index, lane in network.lanes_dict().items():
        if (
            not isinstance(lane, StraightLane)
            or abs(float(np.dot(lane.direction, cw.across))) > 0.3
        ):
            continue
        s, lat = lane.local_coordinates(cw.centre)
        if 0 <= s <= lane.length and abs(lat) <= cw.half_length:
            lanes.append((index, float(s)))
    return lanes


def _overlap(a: Any, b: Any) -> bool:
    if np.linalg.norm(a.position - b.position) > (a.diagonal + b.diagonal) / 2:
        return False
    zero = np.zeros(2)
    return bool(utils.are_polygons_intersecting(a.polygon(), b.polygon(), zero, zero)[0])


@cache
def mixed_road_class(base: type) -> type:
    """``MixedRoadMixin`` on top of highway-env's road class ``base``."""
    return type(f"Mixed{base.__name__}", (MixedRoadMixin, base), {})


def make_mixed(road: Road, crosswalks: list[Crosswalk]) -> MixedRoadMixin:
    """Turn the road an environment just built into a mixed road, in place."""
    base: type = type(road)
    road.__class__ = mixed_road_class(base)
    # the same answers, vectorised (lanes.py)
    road.network.__class__ = fast_lane_class(road.network.__class__)
    mixed: MixedRoadMixin = road
    mixed.init_mixed(crosswalks)
    return mixed
