"""A highway-env road's lanes, lane markings and tpsim's crosswalks as a ``RoadMap`` (tpsim's frame)."""

from __future__ import annotations

import math
from typing import Any

import numpy as np

from tpsim.format.geometry import ribbon
from tpsim.format.roadmap import RoadMap

SAMPLE_STEP = 2.0  # [m] between points sampled along a curved lane


def highway_roadmap(env: Any) -> RoadMap:
    """The map of ``env``'s road: every lane as a ribbon of its width, its striped sides as dividers
    and continuous sides as borders, tpsim's crosswalks as crossings; y flipped (highway-env's
    y axis points down)."""
    from highway_env.road.lane import LineType, StraightLane

    road = env.unwrapped.road
    flip = np.array([1.0, -1.0])
    areas: list[tuple[str, np.ndarray]] = []
    lines: list[tuple[str, np.ndarray]] = []
    for lane in road.network.lanes_list():
        n = 2 if isinstance(lane, StraightLane) else max(3, math.ceil(lane.length / SAMPLE_STEP) + 1)
        s = np.linspace(0.0, lane.length, n)
        centre = np.array([lane.position(v, 0.0) for v in s]) * flip
        width = float(lane.width_at(0.0))
        areas.append(("road", ribbon(centre, width)))
        for side, kind in enumerate(lane.line_types):
            if kind == LineType.NONE:
                continue
            edge = np.array([lane.position(v, (side - 0.5) * width) for v in s]) * flip
            lines.append(("divider" if kind == LineType.STRIPED else "border", edge))
    for cw in getattr(road, "crosswalks", []):
        areas.append(("crossing", cw.polygon()[:-1] * flip))
    return RoadMap(areas=tuple(areas), lines=tuple(lines))
