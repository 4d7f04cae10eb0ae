"""``RoadMap``: the drawable geometry of a simulated road (lanes, sidewalks, crossings, signals).

Simulators build one (SUMO from its network, highway-env from its road) in tpsim's world frame
(metres, right-handed, the frame of the trajectory files); ``tpsim.viz`` draws it. A highway-env
run stores its map as ``road.json`` next to the trajectory files.
"""

from __future__ import annotations

import json
import os
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from tpsim.errors import TpsimError

# area kinds in drawing order (later ones on top)
AREA_KINDS = ("junction", "road", "bike", "sidewalk", "walkingarea", "crossing")
LINE_KINDS = ("divider", "border")  # dashed line between lanes of one road; solid road edge


@dataclass(frozen=True, eq=False)
class RoadMap:
    """Polygons ``areas`` (kind, ``[K, 2]`` m), polylines ``lines`` (kind, ``[K, 2]`` m) and traffic
    signal positions ``signals`` ``[S, 2]`` m (stop lines of signal-controlled lanes);
    ``signal_links[i]`` = (traffic light id, its link indices) that signal ``i`` shows, where
    known."""

    areas: tuple[tuple[str, np.ndarray], ...]
    lines: tuple[tuple[str, np.ndarray], ...] = ()
    signals: np.ndarray = field(default_factory=lambda: np.zeros((0, 2)))
    source: str = ""
    signal_links: tuple[tuple[str, tuple[int, ...]], ...] = ()

    def bounds(self) -> tuple[np.ndarray, np.ndarray]:
        """(lower-left, upper-right) [m] of every area and line."""
        pts = np.concatenate([p for _, p in (*self.areas, *self.lines)] or [np.zeros((1, 2))])
        return pts.min(axis=0), pts.max(axis=0)

    def to_json(self) -> str:
        """Deterministic JSON text (coordinates rounded to 1 cm)."""

        def pts(a: np.ndarray) -> list[list[float]]:
            return [[round(float(x), 2), round(float(y), 2)] for x, y in a]

        return (
            json.dumps(
                {
                    "areas": [{"kind": k, "points": pts(p)} for k, p in self.areas],
                    "lines": [{"kind": k, "points": pts(p)} for k, p in self.lines],
                    "signals": pts(self.signals),
                },
                sort_keys=True,
                allow_nan=False,
            )
            + "\n"
        )


def read_roadmap(path: str | os.PathLike[str]) -> RoadMap:
    """Read a ``road.json`` written by ``RoadMap.to_json``; a bad file is a ``TpsimError`` naming
    it."""
    path = Path(path)
    try:
        d = json.loads(path.read_text(encoding="utf-8"))
        areas = tuple((str(a["kind"]), _points(a["points"])) for a in d["areas"])
        lines = tuple((str(a["kind"]), _points(a["points"])) for a in d.get("lines", []))
        signals = _points(d.get("signals", [])) if d.get("signals") else np.zeros((0, 2))
    except (OSError, ValueError, KeyError, TypeError) as exc:
        raise TpsimError(f"{path}: not a road map ({exc})") from None
    for kind, _ in areas:
        if kind not in AREA_KINDS:
            raise TpsimError(f"{path}: unknown area kind {kind!r} (known: {', '.join(AREA_KINDS)})")
    return RoadMap(areas=areas, lines=lines, signals=signals, source=str(path))


def _points(v: list) -> np.ndarray:
    a = np.asarray(v, dtype=float)
    if a.ndim != 2 or a.shape[1] != 2 or not np.isfinite(a).all():
        raise ValueError("points must be finite [x, y] pairs")
    return a
