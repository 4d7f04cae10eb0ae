"""The road map under a figure: which map a run has, and drawing it (lanes, sidewalks, crossings, signals)."""

from __future__ import annotations

import json
from pathlib import Path
from typing import Any

from tpsim.format.roadmap import AREA_KINDS, RoadMap, read_roadmap

# kind -> (face colour, hatch); roads and junctions share a colour so junctions read as road
_AREA_STYLE = {
    "junction": ("0.66", None), "road": ("0.66", None), "bike": ("#c2ad94", None),
    "sidewalk": ("0.87", None), "walkingarea": ("0.87", None), "crossing": ("0.93", "////"),
}
BACKGROUND = "#f4f6f1"
ROAD_JSON = "road.json"


def run_folder(path: Path) -> Path:
    """The run folder of a trajectory file or folder (where ``metadata.json`` lies)."""
    return path if path.is_dir() else path.parent


def map_for_run(path: Path) -> RoadMap | None:
    """The road map of the run holding ``path`` (a run folder or one of its files), or None.

    A SUMO run names its network in ``metadata.json`` (looked up among the shipped networks,
    then next to the run); a highway-env run stores ``road.json``. Real data has no map.
    """
    folder = run_folder(Path(path))
    if (folder / ROAD_JSON).is_file():
        return read_roadmap(folder / ROAD_JSON)
    meta_path = folder / "metadata.json"
    if not meta_path.is_file():
        return None
    try:
        meta = json.loads(meta_path.read_text(encoding="utf-8"))
    except (OSError, ValueError):
        return None
    if meta.get("simulator") != "sumo" or not meta.get("network"):
        return None
    from tpsim.simulators.sumo.roadmap import sumo_roadmap
    from tpsim.simulators.sumo.tools import NETS_DIR

    for candidate in (NETS_DIR / meta["network"], folder / meta["network"]):
        if candidate.is_file():
            return sumo_roadmap(str(candidate))
    return None


def draw_map(ax: Any, road: RoadMap, zorder: float = 0.0) -> list[Any]:
    """Draw ``road`` on ``ax`` (one collection per kind, so a clip redraws it cheaply); returns the artists."""
    from matplotlib.collections import LineCollection, PolyCollection

    ax.set_facecolor(BACKGROUND)
    artists = []
    for i, kind in enumerate(AREA_KINDS):
        polys = [p for k, p in road.areas if k == kind]
        if not polys:
            continue
        face, hatch = _AREA_STYLE[kind]
        pc = PolyCollection(polys, facecolors=face, edgecolors="0.5" if hatch else face, linewidths=0.3,
                            hatch=hatch, zorder=zorder + 0.01 * i)
        ax.add_collection(pc)
        artists.append(pc)
    for kind, style in (("divider", (0, (4, 4))), ("border", "-")):
        lines = [p for k, p in road.lines if k == kind]
        if lines:
            lc = LineCollection(lines, colors="white", linewidths=0.8, linestyles=style, zorder=zorder + 0.1)
            ax.add_collection(lc)
            artists.append(lc)
    if len(road.signals):
        artists.append(ax.scatter(road.signals[:, 0], road.signals[:, 1], s=14, marker="s", c="gold",
                                  edgecolors="k", linewidths=0.5, zorder=zorder + 0.2))
    return artists
