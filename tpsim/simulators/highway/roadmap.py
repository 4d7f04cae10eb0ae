"""A highway-env road's lanes, lane markings and tpsim's crosswalks as a ``RoadMap`` (tpsim's
frame)."""

from __future__ import annotations

import math
from typing import Any

import numpy as np

from tpsim.format.geometry import ribbon
from tpsim.format.roadmap import RoadMap

SAMPLE_STEP = 2.0  # [m] between points sampled along a curved lane
SIDEWALK_WIDTH = 2.0  # [m] drawn width of the lines pedestrians walk along
ROUTE_DRAWS = 64  # pedestrian routes sampled to find a junction's sidewalks


def highway_roadmap(env: Any) -> RoadMap:
    """The map of ``env``'s road: every lane as a ribbon of its width, its striped sides as dividers
    and continuous sides as borders, tpsim's crosswalks as crossings, the lines pedestrians walk
    along as sidewalks; y flipped (highway-env's y axis points down)."""
    from highway_env.road.lane import LineType, StraightLane

    road = env.unwrapped.road
    flip = np.array([1.0, -1.0])
    areas: list[tuple[str, np.ndarray]] = []
    lines: list[tuple[str, np.ndarray]] = []
    for lane in road.network.lanes_list():
        n = (
            2
            if isinstance(lane, StraightLane)
            else max(3, math.ceil(lane.length / SAMPLE_STEP) + 1)
        )
        s = np.linspace(0.0, lane.length, n)
        centre = np.array([lane.position(v, 0.0) for v in s]) * flip
        width = float(lane.width_at(0.0))
        areas.append(("road", ribbon(centre, width)))
        for side, kind in enumerate(lane.line_types):
            if kind == LineType.NONE:
                continue
            edge = np.array([lane.position(v, (side - 0.5) * width) for v in s]) * flip
            lines.append(("divider" if kind == LineType.STRIPED else "border", edge))
    areas += [
        ("sidewalk", ribbon(seg * flip, SIDEWALK_WIDTH))
        for seg in _sidewalk_segments(env.unwrapped)
    ]
    for cw in getattr(road, "crosswalks", []):
        if getattr(cw, "marked", True):  # jaywalkers' crossing points are no crosswalk
            areas.append(("crossing", cw.polygon()[:-1] * flip))
    return RoadMap(areas=tuple(areas), lines=tuple(lines))


def _sidewalk_segments(base: Any) -> list[np.ndarray]:
    """``[2, 2]`` segments (highway-env frame) of where the scenario's pedestrians walk.

    Straight roads list their sidewalks; junctions only know how to draw a route, so routes are
    drawn with a generator of their own (the env's is untouched) and their non-crossing segments
    kept once each: a junction's routes are made of a few fixed pieces.
    """
    walks = getattr(base, "_sidewalks", None)
    if walks is not None:
        try:
            return [np.array([[x0, y], [x1, y]], dtype=float) for y, x0, x1 in walks()]
        except NotImplementedError:
            return []
    route = getattr(base, "_pedestrian_route", None)
    if route is None:
        return []
    rng = np.random.default_rng(0)
    seen: dict[tuple[float, ...], np.ndarray] = {}
    for _ in range(ROUTE_DRAWS):
        r = route(rng)
        if r is None:
            continue
        for i in range(len(r.waypoints) - 1):
            if i in r.crossings:
                continue
            seg = np.round(r.waypoints[i : i + 2], 1)
            key = tuple(sorted(map(tuple, seg.tolist())))
            seen.setdefault(tuple(v for p in key for v in p), seg)
    return [seen[k] for k in sorted(seen)]
