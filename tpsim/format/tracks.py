"""``Tracks``: the in-memory form of a trajectory file (one row per agent per frame)."""

from __future__ import annotations

from dataclasses import dataclass, field, replace
from enum import IntEnum

import numpy as np

FPS = 2  # [frames/s] of the ApolloScape trajectory set, and of everything tpsim writes
FRAME_DT = 1.0 / FPS  # [s] between consecutive frame ids


class AgentType(IntEnum):
    """``object_type`` column of the ApolloScape format."""

    SMALL_VEHICLE = 1
    BIG_VEHICLE = 2
    PEDESTRIAN = 3
    BICYCLE = 4  # bicyclist or motorcyclist
    OTHER = 5


class Category(IntEnum):
    """The classes that are scored (and that models keep apart); ``OTHER`` is context only."""

    VEHICLE = 0
    PEDESTRIAN = 1
    BICYCLE = 2
    OTHER = 3


CATEGORY_NAMES = ("vehicle", "pedestrian", "bicycle", "other")
# index: object_type -> Category (index 0 is unused: types start at 1)
_CATEGORY_OF_TYPE = np.array([3, 0, 0, 1, 2, 3], dtype=np.int64)
# object_type (as text, the checkpoint header's JSON keys) -> category name
CLASS_MAP = {str(t): CATEGORY_NAMES[int(c)] for t, c in enumerate(_CATEGORY_OF_TYPE) if t >= 1}
# The ApolloScape trajectory challenge's WSADE / WSFDE weights of the scored categories.
CHALLENGE_WEIGHTS = {Category.VEHICLE: 0.20, Category.PEDESTRIAN: 0.58, Category.BICYCLE: 0.22}


def category_of(object_type: np.ndarray | int) -> np.ndarray:
    """Map ApolloScape ``object_type`` values (1-5) to ``Category`` values (0-3)."""
    return _CATEGORY_OF_TYPE[np.asarray(object_type, dtype=np.int64)]


_INT_COLUMNS = ("frame", "object_id", "object_type")
_FLOAT_COLUMNS = ("x", "y", "z", "length", "width", "height", "heading")


@dataclass(frozen=True, eq=False)
class Tracks:
    """Columns of a trajectory file, rows sorted by (frame, object_id).

    All arrays have shape ``[M]``. Positions are the agent's box centre in metres in a
    right-handed world frame; ``heading`` is the box yaw in radians, counter-clockwise from
    the x axis. Files in the 5-column layout have ``has_box=False`` and zeros in
    ``z, length, width, height, heading``.
    """

    frame: np.ndarray  # int64, frame id at FPS
    object_id: np.ndarray  # int64
    object_type: np.ndarray  # int64, AgentType values
    x: np.ndarray  # [m]
    y: np.ndarray  # [m]
    z: np.ndarray  # [m]
    length: np.ndarray  # [m]
    width: np.ndarray  # [m]
    height: np.ndarray  # [m]
    heading: np.ndarray  # [rad]
    has_box: bool = True
    source: str = field(default="", compare=False)

    @classmethod
    def from_columns(
        cls,
        *,
        frame: np.ndarray,
        object_id: np.ndarray,
        object_type: np.ndarray,
        x: np.ndarray,
        y: np.ndarray,
        z: np.ndarray | None = None,
        length: np.ndarray | None = None,
        width: np.ndarray | None = None,
        height: np.ndarray | None = None,
        heading: np.ndarray | None = None,
        source: str = "",
        sort: bool = True,
    ) -> Tracks:
        """Build tracks from column arrays; missing box columns become zeros (5-column layout)."""
        n = len(frame)
        has_box = length is not None
        zeros = np.zeros(n)
        cols = {
            "frame": np.asarray(frame, dtype=np.int64),
            "object_id": np.asarray(object_id, dtype=np.int64),
            "object_type": np.asarray(object_type, dtype=np.int64),
            "x": np.asarray(x, dtype=np.float64),
            "y": np.asarray(y, dtype=np.float64),
        }
        for name, value in (
            ("z", z),
            ("length", length),
            ("width", width),
            ("height", height),
            ("heading", heading),
        ):
            cols[name] = zeros.copy() if value is None else np.asarray(value, dtype=np.float64)
        tracks = cls(**cols, has_box=has_box, source=source)
        return tracks.sorted() if sort else tracks

    @classmethod
    def empty(cls, source: str = "") -> Tracks:
        """Tracks with no rows."""
        return cls.from_columns(
            frame=np.zeros(0),
            object_id=np.zeros(0),
            object_type=np.zeros(0),
            x=np.zeros(0),
            y=np.zeros(0),
            length=np.zeros(0),
            source=source,
        )

    def __len__(self) -> int:
        return len(self.frame)

    def columns(self) -> dict[str, np.ndarray]:
        """The ten columns by name, in file order."""
        return {name: getattr(self, name) for name in (*_INT_COLUMNS, *_FLOAT_COLUMNS)}

    def select(self, mask: np.ndarray) -> Tracks:
        """Rows where ``mask`` (bool ``[M]`` or integer indices) holds."""
        return replace(self, **{k: v[mask] for k, v in self.columns().items()})

    def sorted(self) -> Tracks:
        """The same rows ordered by (frame, object_id)."""
        order = np.lexsort((self.object_id, self.frame))
        if np.all(order[1:] > order[:-1]):
            return self
        return self.select(order)

    @staticmethod
    def concat(parts: list[Tracks], source: str = "") -> Tracks:
        """Stack several tracks (their ids must not collide) into one, sorted."""
        if not parts:
            return Tracks.empty(source)
        cols = {
            name: np.concatenate([getattr(p, name) for p in parts]) for name in parts[0].columns()
        }
        return Tracks(**cols, has_box=all(p.has_box for p in parts), source=source).sorted()

    @property
    def positions(self) -> np.ndarray:
        """``[M, 2]`` x, y in metres."""
        return np.stack([self.x, self.y], axis=1)

    @property
    def frames(self) -> np.ndarray:
        """Sorted unique frame ids."""
        return np.unique(self.frame)

    @property
    def object_ids(self) -> np.ndarray:
        """Sorted unique object ids."""
        return np.unique(self.object_id)

    def equals(self, other: Tracks, atol: float = 0.0) -> bool:
        """Same rows (and box layout), floats within ``atol`` (headings modulo 2 pi)."""
        return self.difference(other, atol) is None

    def difference(self, other: Tracks, atol: float = 0.0) -> str | None:
        """The first way ``other`` differs from these tracks, or None.

        Rows are compared by (frame, object_id): a row only one side has, another object type,
        or a float column further apart than ``atol`` ([m] or [rad]; headings modulo 2 pi, so
        -pi and pi agree). The answer names the first frame and agent that differ, in row order.
        """
        if self.has_box != other.has_box:
            return f"box columns: {self.has_box} vs {other.has_box}"
        keys_a = np.stack([self.frame, self.object_id], axis=1)
        keys_b = np.stack([other.frame, other.object_id], axis=1)
        if len(self) != len(other) or not np.array_equal(keys_a, keys_b):
            both = np.unique(np.concatenate([keys_a, keys_b]), axis=0)
            in_a = _rows_in(both, keys_a)
            in_b = _rows_in(both, keys_b)
            k = int(np.flatnonzero(in_a != in_b)[0])
            side = "expected only" if in_a[k] else "actual only"
            return (
                f"frame {both[k, 0]}, agent {both[k, 1]}: row {side} ({len(self)} vs "
                f"{len(other)} rows)"
            )
        bad = np.flatnonzero(self.object_type != other.object_type)
        if len(bad):
            i = int(bad[0])
            return (
                f"frame {self.frame[i]}, agent {self.object_id[i]}: type {self.object_type[i]} "
                f"vs {other.object_type[i]}"
            )
        first: tuple[int, str, float] | None = None
        for name in _FLOAT_COLUMNS:
            d = np.abs(getattr(self, name) - getattr(other, name))
            if name == "heading":
                d = np.abs((d + np.pi) % (2 * np.pi) - np.pi)
            over = np.flatnonzero(~(d <= atol))  # NaN on one side only counts as a difference
            both_nan = np.isnan(getattr(self, name)[over]) & np.isnan(getattr(other, name)[over])
            over = over[~both_nan]
            if len(over) and (first is None or over[0] < first[0]):
                first = (int(over[0]), name, float(d[over[0]]))
        if first is None:
            return None
        i, name, d = first
        a, b = getattr(self, name)[i], getattr(other, name)[i]
        return (
            f"frame {self.frame[i]}, agent {self.object_id[i]}: {name} {a:.6g} vs {b:.6g} (|d| "
            f"{d:.3g} > {atol:g})"
        )


def _rows_in(rows: np.ndarray, table: np.ndarray) -> np.ndarray:
    """Whether each ``[K, 2]`` integer row occurs in ``table`` ``[M, 2]``."""
    view = np.dtype([("a", np.int64), ("b", np.int64)])
    return np.isin(
        np.ascontiguousarray(rows, np.int64).view(view).ravel(),
        np.ascontiguousarray(table, np.int64).view(view).ravel(),
    )
