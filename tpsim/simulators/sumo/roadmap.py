"""A SUMO network's lanes, sidewalks, crossings and signals as a ``RoadMap`` (read with sumolib)."""

from __future__ import annotations

from functools import lru_cache
from pathlib import Path
from typing import Any

import numpy as np

from tpsim.errors import TpsimError
from tpsim.format.geometry import ribbon
from tpsim.format.roadmap import RoadMap


def _kind(permissions: set[str]) -> str:
    if permissions == {"pedestrian"}:
        return "sidewalk"
    if permissions and permissions <= {"bicycle", "pedestrian"}:
        return "bike"
    return "road"


@lru_cache(maxsize=8)
def sumo_roadmap(net_path: str) -> RoadMap:
    """The map of the SUMO network ``net_path`` in its own (= the trajectory files') coordinates.

    Normal lanes become ribbons of their width (road, bike lane or sidewalk by their
    permissions), junction outlines the junction areas, walking areas and crossings their own
    shapes; dividers separate neighbouring road lanes; signals sit at the stop line of every
    lane a traffic light controls, with the light's link indices of that lane.
    """
    import sumolib

    try:
        net = sumolib.net.readNet(net_path, withInternal=True, withPedestrianConnections=True)
    except Exception as exc:  # sumolib raises plain XML / IO errors
        raise TpsimError(f"{net_path}: cannot read SUMO network ({exc})") from None
    areas: list[tuple[str, np.ndarray]] = []
    lines: list[tuple[str, np.ndarray]] = []
    for node in net.getNodes():
        shape = np.asarray(node.getShape(), dtype=float)
        if len(shape) >= 3:
            areas.append(("junction", shape))
    for edge in net.getEdges(withInternal=True):
        fn = edge.getFunction()
        for lane in edge.getLanes():
            shape = np.asarray(lane.getShape(), dtype=float)[:, :2]
            if fn == "walkingarea":
                areas.append(("walkingarea", shape))
            elif fn == "crossing":
                areas.append(("crossing", ribbon(shape, lane.getWidth())))
            elif fn == "":
                areas.append((_kind(set(lane.getPermissions())), ribbon(shape, lane.getWidth())))
        if fn == "":
            road = [ln for ln in edge.getLanes() if _kind(set(ln.getPermissions())) == "road"]
            for ln in road[:-1]:  # the left boundary of every road lane but the leftmost
                r = ribbon(np.asarray(ln.getShape(), dtype=float)[:, :2], ln.getWidth())
                lines.append(("divider", r[: len(r) // 2]))
    stops: dict[tuple[float, float], tuple[str, set[int]]] = {}
    for tls in net.getTrafficLights():
        for in_lane, _, link in tls.getConnections():
            if not in_lane.getEdge().getFunction():  # a road lane's stop line (not a crossing's)
                x, y = (float(v) for v in np.round(in_lane.getShape()[-1][:2], 2))
                key = (x, y)
                stops.setdefault(key, (tls.getID(), set()))[1].add(int(link))
    order = {
        k: i
        for i, k in enumerate(("junction", "road", "bike", "sidewalk", "walkingarea", "crossing"))
    }
    areas.sort(key=lambda a: order[a[0]])  # stable: network order within a kind
    keys = sorted(stops)
    signals = np.array(keys, dtype=float).reshape(-1, 2)
    links = tuple((stops[k][0], tuple(sorted(stops[k][1]))) for k in keys)
    return RoadMap(
        areas=tuple(areas),
        lines=tuple(lines),
        signals=signals,
        source=str(Path(net_path)),
        signal_links=links,
    )


def run_roadmap(meta: dict[str, Any], folder: Path) -> RoadMap | None:
    """The map of a SUMO run from its ``metadata.json`` (``meta``): the network it names, looked up
    among the shipped networks, then next to the run (``folder``); None when there is none."""
    from tpsim.simulators.sumo.tools import nets_dir

    network = meta.get("network")
    if not isinstance(network, str) or not network:
        return None
    for candidate in (nets_dir() / network, folder / network):
        if candidate.is_file():
            return sumo_roadmap(str(candidate))
    return None
