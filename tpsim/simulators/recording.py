"""Log simulated road users at 2 Hz into ``Tracks`` and write an output folder like the real
data."""

from __future__ import annotations

import os
from collections.abc import Hashable, Sequence
from pathlib import Path
from typing import Any

import numpy as np

from tpsim import __version__
from tpsim.errors import TpsimError
from tpsim.format.io import GROUND_TRUTH_DIR, check_output_folder, write_atomic, write_tracks
from tpsim.format.jsonio import write_json
from tpsim.format.outputs import staged_folder
from tpsim.format.tracks import CATEGORY_NAMES, FPS, Tracks, category_of

FRAMES_PER_FILE = 60 * FPS  # one file per simulated minute, like the ApolloScape files


class TrackRecorder:
    """Collects per-frame agent states and gives each simulator key a stable integer id.

    Simulators name agents by strings (SUMO) or by nothing stable at all (highway-env
    objects); ``record`` takes any hashable key per agent and numbers keys 1, 2, ... in the
    order they are first seen, so ids are deterministic for a deterministic simulation.
    """

    def __init__(self) -> None:
        self._ids: dict[Hashable, int] = {}
        self._chunks: list[dict[str, np.ndarray]] = []

    def object_id(self, key: Hashable) -> int:
        """The stable id of ``key``, allocating the next one on first sight."""
        oid = self._ids.get(key)
        if oid is None:
            oid = self._ids[key] = len(self._ids) + 1
        return oid

    def record(
        self,
        frame: int | np.ndarray,
        keys: Sequence[Hashable],
        object_type: Sequence[int] | np.ndarray,
        x: Sequence[float] | np.ndarray,
        y: Sequence[float] | np.ndarray,
        length: Sequence[float] | np.ndarray,
        width: Sequence[float] | np.ndarray,
        height: Sequence[float] | np.ndarray,
        heading: Sequence[float] | np.ndarray,
        z: Sequence[float] | np.ndarray | None = None,
    ) -> None:
        """Add one frame (``frame`` an int), or rows of several (``frame`` ``[n]``, in the order
        their keys are first seen): centre positions [m], box sizes [m], heading [rad, CCW from
        +x]."""
        n = len(keys)
        if n == 0:
            return
        self._chunks.append(
            {
                "frame": np.broadcast_to(np.asarray(frame, dtype=np.int64), (n,)).copy(),
                "object_id": np.array([self.object_id(k) for k in keys], dtype=np.int64),
                "object_type": np.asarray(object_type, dtype=np.int64),
                "x": np.asarray(x, dtype=np.float64),
                "y": np.asarray(y, dtype=np.float64),
                "z": np.zeros(n) if z is None else np.asarray(z, dtype=np.float64),
                "length": np.asarray(length, dtype=np.float64),
                "width": np.asarray(width, dtype=np.float64),
                "height": np.asarray(height, dtype=np.float64),
                "heading": wrap_angle(np.asarray(heading, dtype=np.float64)),
            }
        )

    def tracks(self, source: str = "") -> Tracks:
        """Everything recorded so far."""
        if not self._chunks:
            return Tracks.empty(source)
        cols: dict[str, Any] = {
            k: np.concatenate([c[k] for c in self._chunks]) for k in self._chunks[0]
        }
        return Tracks.from_columns(**cols, source=source)


def wrap_angle(a: np.ndarray) -> np.ndarray:
    """Angles wrapped into (-pi, pi]."""
    w = np.mod(a + np.pi, 2 * np.pi) - np.pi
    return np.where(w == -np.pi, np.pi, w)


def minutes(
    tracks: Tracks, frames_per_file: int = FRAMES_PER_FILE, first_frame: int | None = None
) -> list[tuple[int, Tracks]]:
    """Cut a long run into ``(k, part)``: minute ``k`` of ``frames_per_file`` frames, frame ids
    restarting at 0; empty minutes are left out.

    Object ids stay as they are, so an agent keeps its id across files. Minutes count from
    ``first_frame`` (default: the first frame of ``tracks``).
    """
    if len(tracks) == 0:
        return []
    first = int(tracks.frame.min()) if first_frame is None else int(first_frame)
    part = (tracks.frame - first) // frames_per_file
    out = []
    for k in np.unique(part):
        sub = tracks.select(part == k)
        out.append(
            (
                int(k),
                Tracks.from_columns(
                    **{**sub.columns(), "frame": sub.frame - first - k * frames_per_file}
                ),
            )
        )
    return out


def split_minutes(tracks: Tracks, frames_per_file: int = FRAMES_PER_FILE) -> list[Tracks]:
    """The parts of ``minutes(tracks, frames_per_file)``, in order."""
    return [p for _, p in minutes(tracks, frames_per_file)]


def _write_minutes(folder: Path, tracks: Tracks, prefix: str, first_frame: int | None) -> list[str]:
    files = []
    for k, part in minutes(tracks, first_frame=first_frame):
        name = f"{prefix}_{k}_frame.txt"
        write_tracks(part, folder / name)
        files.append(name)
    return files


def summarize(tracks: Tracks) -> dict[str, Any]:
    """Counts per class and agents per frame, for the metadata file."""
    if len(tracks) == 0:
        return {
            "frames": 0,
            "tracks": 0,
            "tracks_per_class": {},
            "agents_per_frame": {"mean": 0.0, "max": 0},
        }
    cats = category_of(tracks.object_type)
    ids_per_class = {
        name: int(len(np.unique(tracks.object_id[cats == c])))
        for c, name in enumerate(CATEGORY_NAMES)
    }
    _, per_frame = np.unique(tracks.frame, return_counts=True)
    return {
        "frames": int(len(per_frame)),
        "tracks": int(len(tracks.object_ids)),
        "tracks_per_class": ids_per_class,
        "agents_per_frame": {
            "mean": round(float(per_frame.mean()), 3),
            "max": int(per_frame.max()),
        },
    }


def write_run(
    out: str | os.PathLike[str],
    tracks: Tracks,
    metadata: dict[str, Any],
    *,
    prefix: str,
    overwrite: bool = False,
    extra_files: dict[str, str] | None = None,
    ground_truth: tuple[Tracks, dict[int, int]] | None = None,
) -> Path:
    """Write a simulated run as an output folder, atomically.

    The folder holds ``<prefix>_<k>_frame.txt`` (one per simulated minute, 10 columns),
    ``metadata.json`` (``metadata`` plus counts, tpsim version and file list) and any
    ``extra_files`` (name -> text, e.g. the resolved scenario). ``ground_truth`` = (exact
    tracks, observed id -> true id) of an observed run also writes ``ground_truth/`` with the
    same file names (minutes cut on the exact run's frames, so both line up) and
    ``ground_truth/id_map.json``. Everything is written into a temporary sibling folder that is
    renamed into place only when complete, so a crash never leaves a partial output (a SIGKILL
    leaves the hidden sibling, which the next write removes:
    ``tpsim.format.outputs.staged_folder``). ``out`` is checked by ``check_output_folder``: an
    existing folder is replaced only with ``overwrite`` and only if tpsim wrote it (it has a
    ``metadata.json``).
    """
    out = check_output_folder(out, overwrite=overwrite, marker="metadata.json")
    if len(tracks) == 0:
        raise TpsimError(
            f"{out}: the simulation logged no road user; nothing written (more demand or a longer "
            "--duration?)"
        )
    with staged_folder(out, overwrite=overwrite) as tmp:
        exact = tracks if ground_truth is None else ground_truth[0]
        first = int(exact.frame.min()) if len(exact) else None
        files = _write_minutes(tmp, tracks, prefix, first)
        if ground_truth is not None:
            (tmp / GROUND_TRUTH_DIR).mkdir()
            _write_minutes(tmp / GROUND_TRUTH_DIR, exact, prefix, first)
            write_json(
                tmp / GROUND_TRUTH_DIR / "id_map.json",
                {str(k): v for k, v in ground_truth[1].items()},
            )
        meta = {**metadata, "tpsim_version": __version__, **summarize(tracks), "files": files}
        write_json(tmp / "metadata.json", meta)
        for name, text in (extra_files or {}).items():
            write_atomic(tmp / name, text.encode())
    return out
