"""Vectorised tests on highway-env's lanes that skip, exactly, what its per-object tests would
reject.

highway-env answers "which lane is this vehicle on" and "who is on this lane" one lane or one road
user at a time in Python (``RoadNetwork.get_closest_lane_index`` and the neighbour search call
``local_coordinates`` for every lane or vehicle, every simulation step). Here the same geometry
of its ``StraightLane`` and ``CircularLane`` is computed for all lanes or positions at once, only
to find what could possibly be the answer (with ``EPS`` to spare for rounding); highway-env's own
test then runs on those alone, in highway-env's order, so the result is the one it would give.
Lanes of any other kind are always kept.
"""

from __future__ import annotations

from functools import cache
from typing import Any

import numpy as np
from highway_env import utils
from highway_env.road.lane import CircularLane, StraightLane

EPS = (
    1e-6  # [m, rad]: far above the rounding of these sums (1e-13 m at 1 km), far below any real gap
)


def on_lane_candidates(lane: Any, pos: np.ndarray, margin: float) -> np.ndarray:
    """``[V]`` bool: the positions ``pos`` ``[V, 2]`` that may be on ``lane`` (``lane.on_lane`` with
    ``margin``); every position for a lane kind other than straight and circular."""
    if type(lane) is StraightLane:
        d = pos - lane.start
        lon, lat = d @ lane.direction, d @ lane.direction_lateral
        wrap = None
    elif type(lane) is CircularLane:
        d = pos - lane.center
        turned = utils.wrap_to_pi(np.arctan2(d[:, 1], d[:, 0]) - lane.start_phase)
        lon = lane.direction * turned * lane.radius
        lat = lane.direction * (lane.radius - np.hypot(d[:, 0], d[:, 1]))
        wrap = (
            np.abs(np.abs(turned) - np.pi) < EPS
        )  # where rounding may put the angle on either side
    else:
        return np.ones(len(pos), dtype=bool)
    across = np.abs(lat) <= lane.width / 2 + margin + EPS
    along = (lon >= -lane.VEHICLE_LENGTH - EPS) & (lon < lane.length + lane.VEHICLE_LENGTH + EPS)
    return across & (along if wrap is None else along | wrap)


class LaneTable:
    """The lanes of a road network in ``get_closest_lane_index``'s order, as arrays."""

    def __init__(self, network: Any) -> None:
        self.indexes = [
            (f, t, i)
            for f, to in network.graph.items()
            for t, lanes in to.items()
            for i in range(len(lanes))
        ]
        self.lanes = [network.graph[f][t][i] for f, t, i in self.indexes]
        n = len(self.lanes)
        self.straight = np.array([type(lane) is StraightLane for lane in self.lanes], dtype=bool)
        self.circular = np.array([type(lane) is CircularLane for lane in self.lanes], dtype=bool)
        self.origin = np.zeros((n, 2))  # start (straight) or centre (circular)
        self.along = np.zeros((n, 2))
        self.across = np.zeros((n, 2))
        self.heading = np.zeros(n)
        self.radius = np.ones(n)
        self.phase = np.zeros(n)
        self.turn = np.ones(n)  # +1 clockwise, -1 not (CircularLane.direction)
        self.length = np.array([float(lane.length) for lane in self.lanes])
        for k, lane in enumerate(self.lanes):
            if self.straight[k]:
                self.origin[k], self.along[k], self.across[k] = (
                    lane.start,
                    lane.direction,
                    lane.direction_lateral,
                )
                self.heading[k] = lane.heading
            elif self.circular[k]:
                self.origin[k] = lane.center
                self.radius[k], self.phase[k], self.turn[k] = (
                    lane.radius,
                    lane.start_phase,
                    lane.direction,
                )

    def closest(self, position: np.ndarray, heading: float | None) -> tuple[str, str, int]:
        """``RoadNetwork.get_closest_lane_index(position, heading)``: the exact distance of
        highway-env (``distance_with_heading``) on the lanes whose vectorised distance is within ``2
        EPS`` of the smallest, the first of the smallest."""
        d = np.asarray(position, dtype=float) - self.origin
        lon_s, lat_s = (d * self.along).sum(axis=1), (d * self.across).sum(axis=1)
        turned = utils.wrap_to_pi(np.arctan2(d[:, 1], d[:, 0]) - self.phase)
        lon_c = self.turn * turned * self.radius
        lat_c = self.turn * (self.radius - np.hypot(d[:, 0], d[:, 1]))
        lon = np.where(self.straight, lon_s, lon_c)
        lat = np.where(self.straight, lat_s, lat_c)
        dist = np.abs(lat) + np.maximum(lon - self.length, 0) + np.maximum(-lon, 0)
        if heading is not None:
            lane_heading = np.where(
                self.straight,
                self.heading,
                self.turn * lon / self.radius + self.phase + np.pi / 2 * self.turn,
            )
            dist = dist + np.abs(utils.wrap_to_pi(heading - lane_heading))
        unsure = ~(self.straight | self.circular) | (
            self.circular & (np.abs(np.abs(turned) - np.pi) < EPS)
        )
        if not np.isfinite(dist).all():
            unsure[:] = True
        best = dist[~unsure].min() if (~unsure).any() else np.inf
        keep = np.flatnonzero(unsure | (dist <= best + 2 * EPS)).tolist()
        exact = [self.lanes[k].distance_with_heading(position, heading) for k in keep]
        return self.indexes[keep[int(np.argmin(exact))]]


class FastLaneMixin:
    """``get_closest_lane_index`` through a ``LaneTable`` (rebuilt when the number of lanes
    changes)."""

    # Set by the highway-env ``RoadNetwork`` this is mixed into (declared for the type checker
    # only): start node -> end node -> the lanes between them
    graph: dict[str, dict[str, list[Any]]]

    def get_closest_lane_index(self, position: np.ndarray, heading: float | None = None) -> Any:
        n = sum(len(lanes) for to in self.graph.values() for lanes in to.values())
        table = self.__dict__.get("_lane_table")
        if table is None or len(table.lanes) != n:
            table = self.__dict__["_lane_table"] = LaneTable(self)
        if n == 0:
            return super().get_closest_lane_index(position, heading)  # type: ignore[misc]
        return table.closest(position, heading)


@cache
def fast_lane_class(base: type) -> type:
    """``FastLaneMixin`` on top of highway-env's network class ``base``."""
    return type(f"FastLane{base.__name__}", (FastLaneMixin, base), {})
