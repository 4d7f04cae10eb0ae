"""The terms that decide whether a row is detected and under which id: misses, fragmentation."""

from __future__ import annotations

from typing import ClassVar

from tpsim.observation.terms.base import Param, Rate, Rows


class Misses:
    """Independent missed detections (gaps in a track)."""

    name: ClassVar[str] = "misses"
    params: ClassVar[tuple[Param, ...]] = (Param("miss_rate", Rate, "[1/frame]", "rate"),)
    normals: ClassVar[tuple[str, ...]] = ()
    uniforms: ClassVar[tuple[str, ...]] = ("u_miss",)

    def apply(self, rows: Rows) -> None:
        rows.seen &= rows.d["u_miss"] >= rows.p["miss_rate"]


class Fragments:
    """Track fragmentation: the track ends here and continues under a new id."""

    name: ClassVar[str] = "fragments"
    params: ClassVar[tuple[Param, ...]] = (
        Param("fragment_rate", Rate, "[1/frame] hazard that a track restarts as a new id", "rate"),
    )
    normals: ClassVar[tuple[str, ...]] = ()
    uniforms: ClassVar[tuple[str, ...]] = ("u_frag",)

    def apply(self, rows: Rows) -> None:
        rows.cut |= rows.d["u_frag"] < rows.p["fragment_rate"]
