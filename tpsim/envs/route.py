"""The ego's route as a polyline: arc length, projection of a position onto it, the path ahead."""

from __future__ import annotations

from typing import Any

import numpy as np

from tpsim.envs.road_users import resample_path


class Route:
    """A polyline ``points`` ``[P, 2]`` [m] (repeated points dropped) with its arc length ``s``
    ``[P]``."""

    def __init__(self, points: np.ndarray) -> None:
        p = np.asarray(points, dtype=np.float64)
        keep = np.concatenate([[True], np.linalg.norm(np.diff(p, axis=0), axis=1) > 1e-6])
        self.points = p[keep]
        self.s = np.concatenate(
            [[0.0], np.cumsum(np.linalg.norm(np.diff(self.points, axis=0), axis=1))]
        )

    @property
    def length(self) -> float:
        """[m] from the first point to the last."""
        return float(self.s[-1])

    def project(self, xy: np.ndarray, s_prev: float, window: int = 12) -> float:
        """Arc length [m] of the point of the route closest to ``xy``, searching ``window``
        segments forward from ``s_prev`` (never behind it: progress does not go back)."""
        p, s = self.points, self.s
        i0 = max(int(np.searchsorted(s, s_prev)) - 1, 0)
        i1 = min(i0 + window, len(p) - 1)
        best, best_d = s_prev, np.inf
        for i in range(i0, max(i1, i0 + 1)):
            if i + 1 >= len(p):
                break
            a, b = p[i], p[i + 1]
            ab = b - a
            u = float(np.clip(np.dot(xy - a, ab) / max(np.dot(ab, ab), 1e-12), 0.0, 1.0))
            d = float(np.linalg.norm(a + u * ab - xy))
            if d < best_d:
                best, best_d = s[i] + u * (s[i + 1] - s[i]), d
        return max(best, s_prev)

    def ahead(self, s: float, step: float, count: int) -> np.ndarray:
        """``[count, 2]`` points from arc length ``s`` on, ``step`` metres apart (straight beyond
        the end)."""
        return resample_path(self.points, s, step, count)


def sumo_route(ls: Any, vehicle: str) -> Route:
    """The lane centre lines ``vehicle`` will drive in the running libsumo simulation ``ls``: its
    lanes and the junctions' internal lanes between them, along its route's edges."""
    edges = ls.vehicle.getRoute(vehicle)
    lane = ls.vehicle.getLaneID(vehicle)
    pts = list(ls.lane.getShape(lane))
    for nxt in edges[1:]:
        links = [lk for lk in ls.lane.getLinks(lane) if ls.lane.getEdgeID(lk[0]) == nxt]
        if not links:
            break
        via, lane = links[0][4], links[0][0]
        # a connection with an internal junction (a turn that waits inside the junction) runs over
        # several internal lanes: follow them all, or the path cuts the corner
        while via:
            pts += list(ls.lane.getShape(via))
            inner = ls.lane.getLinks(via)
            via = inner[0][4] if inner else ""
        pts += list(ls.lane.getShape(lane))
    return Route(np.array(pts, dtype=np.float64))
