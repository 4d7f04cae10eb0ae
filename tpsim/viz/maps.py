"""The road map under a figure: which map a run has, and drawing it (lanes, sidewalks, crossings,
signals)."""

from __future__ import annotations

import json
from pathlib import Path
from typing import Any

from tpsim.format.roadmap import AREA_KINDS, RoadMap, read_roadmap

# kind -> (face colour, hatch); roads and junctions share a colour so junctions read as road
_AREA_STYLE = {
    "junction": ("0.66", None),
    "road": ("0.66", None),
    "bike": ("#c2ad94", None),
    "sidewalk": ("0.87", None),
    "walkingarea": ("0.87", None),
    "crossing": ("0.93", "////"),
}
BACKGROUND = "#f4f6f1"
ROAD_JSON = "road.json"
SIGNALS_JSON = "signals.json"  # written by SUMO runs (tpsim.simulators.sumo.generate)
UNKNOWN_SIGNAL = "gold"  # a signal whose state was not logged
# SUMO's signal letters -> what a driver sees, most permissive first
_SIGNAL_STATES = (("Ggs", "limegreen"), ("yu", "gold"), ("r", "red"))


def run_folder(path: Path) -> Path:
    """The run folder of a trajectory file or folder (where ``metadata.json`` lies)."""
    return path if path.is_dir() else path.parent


def map_for_run(path: Path) -> RoadMap | None:
    """The road map of the run holding ``path`` (a run folder or one of its files), or None.

    A run whose backend declares a ``roadmap`` (``tpsim.simulators.base.SIMULATORS``: SUMO looks
    up the network its ``metadata.json`` names) gets that; a run that stores ``road.json``
    (highway-env) gets it. Real data has no map.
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
    from tpsim.simulators.base import SIMULATORS, load_attribute

    backend = SIMULATORS.get(str(meta.get("simulator"))) if isinstance(meta, dict) else None
    if backend is None or backend.roadmap is None:
        return None
    road: RoadMap | None = load_attribute(backend.roadmap)(meta, folder)
    return road


def minute_of(path: str | Path) -> int:
    """``k`` of a run's file ``<name>_<k>_frame.txt`` (0 for any other name)."""
    parts = Path(path).name.split("_")
    return int(parts[-2]) if len(parts) >= 3 and parts[-2].isdigit() else 0


def signal_states(path: Path) -> dict[str, list[str]] | None:
    """Traffic light id -> SUMO state string per run frame, from the run holding ``path`` (or
    None)."""
    f = run_folder(Path(path)) / SIGNALS_JSON
    if not f.is_file():
        return None
    try:
        return {
            str(k): list(v)
            for k, v in json.loads(f.read_text(encoding="utf-8"))["traffic_lights"].items()
        }
    except (OSError, ValueError, KeyError, AttributeError):
        return None


def signal_colours(
    road: RoadMap, states: dict[str, list[str]] | None, run_frame: int
) -> list[str] | None:
    """Colour of each of ``road``'s signals at ``run_frame`` (green if any of its links is green,
    else yellow, else red; grey when off), or None when the run logged no states."""
    if not states or not road.signal_links:
        return None
    out = []
    for tl, links in road.signal_links:
        seq = states.get(tl)
        state = seq[run_frame] if seq is not None and 0 <= run_frame < len(seq) else ""
        letters = {state[i] for i in links if i < len(state)}
        out.append(
            next(
                (c for chars, c in _SIGNAL_STATES if letters & set(chars)),
                "0.5" if letters else UNKNOWN_SIGNAL,
            )
        )
    return out


def draw_signals(
    ax: Any, road: RoadMap, colours: list[str] | None = None, zorder: float = 0.2
) -> Any:
    """A square at each signal's stop line, in its state's colour (gold when unknown); None if no
    signal."""
    if not len(road.signals):
        return None
    return ax.scatter(
        road.signals[:, 0],
        road.signals[:, 1],
        s=14,
        marker="s",
        c=colours or UNKNOWN_SIGNAL,
        edgecolors="k",
        linewidths=0.5,
        zorder=zorder,
    )


def draw_map(
    ax: Any,
    road: RoadMap,
    zorder: float = 0.0,
    signals: list[str] | None = None,
    with_signals: bool = True,
) -> list[Any]:
    """Draw ``road`` on ``ax`` (one collection per kind, so a clip redraws it cheaply); returns the
    artists.

    ``signals`` colours the signals (see ``signal_colours``); ``with_signals=False`` leaves them
    to the caller (a clip recolours them every frame).
    """
    from matplotlib.collections import LineCollection, PolyCollection

    ax.set_facecolor(BACKGROUND)
    artists: list[Any] = []
    for i, kind in enumerate(AREA_KINDS):
        polys = [p for k, p in road.areas if k == kind]
        if not polys:
            continue
        face, hatch = _AREA_STYLE[kind]
        pc = PolyCollection(
            polys,
            facecolors=face,
            edgecolors="0.5" if hatch else face,
            linewidths=0.3,
            hatch=hatch,
            zorder=zorder + 0.01 * i,
        )
        ax.add_collection(pc)
        artists.append(pc)
    for kind, style in (("divider", (0, (4, 4))), ("border", "-")):
        lines = [p for k, p in road.lines if k == kind]
        if lines:
            lc = LineCollection(
                lines, colors="white", linewidths=0.8, linestyles=style, zorder=zorder + 0.1
            )
            ax.add_collection(lc)
            artists.append(lc)
    if with_signals and len(road.signals):
        artists.append(draw_signals(ax, road, signals, zorder + 0.2))
    return artists
