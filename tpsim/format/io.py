"""Read and write the ApolloScape trajectory text format (10 or 5 columns, ``.gz`` transparent)."""

from __future__ import annotations

import gzip
import io
import math
import os
import zlib
from collections.abc import Callable, Iterable
from pathlib import Path
from typing import Any, NoReturn

import numpy as np

from tpsim.errors import FormatError
from tpsim.format.outputs import (  # re-exported: the writers' helpers live in tpsim.format.outputs
    check_output_file,
    check_output_folder,
    replace_folder,
    umask_mode,
    write_atomic,
)
from tpsim.format.tracks import AgentType, Tracks

__all__ = [
    "FULL_COLUMNS",
    "GROUND_TRUTH_DIR",
    "MAX_ABS",
    "MAX_FILE_BYTES",
    "MAX_ID",
    "RESULT_COLUMNS",
    "check_output_file",
    "check_output_folder",
    "check_writable",
    "find_track_files",
    "format_tracks",
    "read_folder",
    "read_tracks",
    "replace_folder",
    "umask_mode",
    "validate_paths",
    "write_atomic",
    "write_tracks",
]

FULL_COLUMNS = (
    "frame_id",
    "object_id",
    "object_type",
    "position_x",
    "position_y",
    "position_z",
    "object_length",
    "object_width",
    "object_height",
    "heading",
)
RESULT_COLUMNS = FULL_COLUMNS[:5]  # the test and result layout
_VALID_TYPES = {int(t) for t in AgentType}
MAX_ID = (
    2**32 - 1
)  # frame_id and object_id: exact in float64, and what every reader of the format handles
MAX_ABS = 1e7  # [m] (and rad) bound on every float column: 10,000 km is beyond any real scene
_FLOAT_NAMES = ("x", "y", "z", "length", "width", "height", "heading")
# [bytes] of text one trajectory file may hold (after decompression), so that reading it stays
# within a
# few times this in memory: 50x the largest file tpsim writes (a simulated minute of dense traffic)
# and
# 60x the largest real one (prediction_test.txt, 4 MB)
MAX_FILE_BYTES = 256 * 2**20


def _read_bytes(path: Path) -> bytes:
    """The bytes of ``path`` (gzip transparent): at most ``MAX_FILE_BYTES``, without NUL bytes,
    lines ending in LF or CRLF."""
    too_big = (
        f"larger than {MAX_FILE_BYTES // 2**20} MiB of text, the bound of one trajectory "
        "file (split it)"
    )
    try:
        if path.suffix != ".gz" and path.stat().st_size > MAX_FILE_BYTES:
            raise FormatError(str(path), 0, too_big)
        with gzip.open(path, "rb") if path.suffix == ".gz" else open(path, "rb") as fh:
            data = fh.read(MAX_FILE_BYTES + 1)
    except FileNotFoundError:
        raise FormatError(str(path), 0, "no such file") from None
    except (OSError, EOFError, zlib.error) as exc:  # zlib.error: corrupt deflate data
        raise FormatError(str(path), 0, f"cannot read: {exc}") from None
    if len(data) > MAX_FILE_BYTES:
        raise FormatError(str(path), 0, too_big)
    nul = data.find(b"\0")
    if nul >= 0:
        raise FormatError(
            str(path), data.count(b"\n", 0, nul) + 1, "holds a NUL byte (not a text file)"
        )
    if data.count(b"\r") != data.count(
        b"\r\n"
    ):  # old Mac line ends: numpy's parser takes LF and CRLF only
        data = data.replace(b"\r\n", b"\n").replace(b"\r", b"\n")
    return data


def _decode(path: Path, data: bytes) -> str:
    try:
        return data.decode("utf-8")
    except UnicodeDecodeError as exc:
        raise FormatError(
            str(path), data.count(b"\n", 0, exc.start) + 1, f"cannot read: {exc}"
        ) from None


def read_tracks(path: str | os.PathLike[str]) -> Tracks:
    """Read one trajectory file, checking it fully.

    Accepts the 10-column layout and the 5-column test/result layout; blank lines are
    skipped, but a file without a row (empty, or blank lines only) is refused. A file beyond
    ``MAX_FILE_BYTES`` of text or holding a NUL byte is refused before it is parsed; parsing
    needs about the file's size again (plus the values). Raises ``FormatError``
    (``FILE:LINE: what is wrong``) on a wrong column count, a non-numeric, NaN or infinite
    field, a float beyond ``MAX_ABS``, a non-integer, negative or too large (> ``MAX_ID``) id,
    an unknown object type, a repeated (frame, object) pair or frame ids going backwards; an
    unreadable (e.g. corrupt gzip) file too.
    """
    path = Path(path)
    data = _read_bytes(path)
    src = str(path)
    if not data.strip():
        raise FormatError(
            src, 0, "no trajectory rows (the file is empty or holds blank lines only)"
        )
    try:
        # numpy's C parser reads the bytes in chunks (no text copy); any irregularity falls through
        # to a line-by-line check of the decoded text
        values = np.loadtxt(
            io.BytesIO(data), dtype=np.float64, comments=None, ndmin=2, encoding="utf-8"
        )
    except (ValueError, UnicodeDecodeError):
        values = None
    if values is None or values.shape[1] not in (10, 5) or not np.isfinite(values).all():
        _raise_first_bad_line(src, _numbered(_decode(path, data)))
    return _checked_tracks(src, values, lambda: [n for n, _ in _numbered(_decode(path, data))])


def _numbered(text: str) -> list[tuple[int, str]]:
    return [(i + 1, ln) for i, ln in enumerate(text.splitlines()) if ln.strip()]


def _raise_first_bad_line(src: str, numbered: list[tuple[int, str]]) -> NoReturn:
    if not numbered:  # (read_tracks refuses a file without rows before)
        raise FormatError(
            src, 0, "no trajectory rows (the file is empty or holds blank lines only)"
        )
    ncol = len(numbered[0][1].split())
    if ncol not in (10, 5):
        raise FormatError(src, numbered[0][0], f"expected 10 or 5 columns, found {ncol}")
    names = FULL_COLUMNS if ncol == 10 else RESULT_COLUMNS
    for lineno, ln in numbered:
        parts = ln.split()
        if len(parts) != ncol:
            raise FormatError(
                src, lineno, f"expected {ncol} columns like the first line, found {len(parts)}"
            )
        for name, part in zip(names, parts, strict=True):
            try:
                v = float(part)
            except ValueError:
                raise FormatError(src, lineno, f"{name} is not a number: {part!r}") from None
            if not math.isfinite(v):
                raise FormatError(src, lineno, f"{name} is {part} (NaN or infinite)")
    raise FormatError(
        src, 0, "cannot be parsed"
    )  # pragma: no cover - loadtxt and the check disagree


def _checked_tracks(src: str, values: np.ndarray, line_numbers: Callable[[], list[int]]) -> Tracks:
    """Semantic checks; ``line_numbers`` maps rows to file lines, computed only on error."""
    ints = values[:, :3]
    bad = np.nonzero((ints != np.round(ints)).any(axis=1) | (ints[:, :2] < 0).any(axis=1))[0]
    if len(bad):
        row = bad[0]
        col = int(
            np.nonzero((ints[row] != np.round(ints[row])) | (np.r_[ints[row, :2], 0] < 0))[0][0]
        )
        raise FormatError(
            src,
            line_numbers()[row],
            f"{FULL_COLUMNS[col]} must be a non-negative integer, found {values[row, col]:g}",
        )
    bad = np.nonzero((ints[:, :2] > MAX_ID).any(axis=1))[0]
    if len(bad):
        row = bad[0]
        col = int(np.nonzero(ints[row, :2] > MAX_ID)[0][0])
        raise FormatError(
            src,
            line_numbers()[row],
            f"{FULL_COLUMNS[col]} {values[row, col]:.0f} is beyond the supported bound {MAX_ID} "
            "(2^32 - 1)",
        )
    bad = np.nonzero(~np.isin(ints[:, 2], sorted(_VALID_TYPES)))[0]
    if len(bad):
        raise FormatError(
            src,
            line_numbers()[bad[0]],
            f"object_type {values[bad[0], 2]:g} is unknown (expected 1-5)",
        )
    floats = values[:, 3:]
    bad = np.nonzero((np.abs(floats) > MAX_ABS).any(axis=1))[0]
    if len(bad):
        row = bad[0]
        col = 3 + int(np.nonzero(np.abs(floats[row]) > MAX_ABS)[0][0])
        names = FULL_COLUMNS if values.shape[1] == 10 else RESULT_COLUMNS
        raise FormatError(
            src,
            line_numbers()[row],
            f"{names[col]} {values[row, col]:g} is beyond the bound of +-{MAX_ABS:g}",
        )
    frame = values[:, 0].astype(np.int64)
    oid = values[:, 1].astype(np.int64)
    otype = values[:, 2].astype(np.int64)
    back = np.nonzero(np.diff(frame) < 0)[0]
    if len(back):
        r = back[0] + 1
        raise FormatError(
            src,
            line_numbers()[r],
            f"frame_id {frame[r]} goes backwards (previous line has {frame[r - 1]})",
        )
    order = np.lexsort((oid, frame))  # stable; no packed key, which would overflow for large ids
    same = (np.diff(frame[order]) == 0) & (np.diff(oid[order]) == 0)
    dup = np.nonzero(same)[0]
    if len(dup):
        first, second = sorted((order[dup[0]], order[dup[0] + 1]))
        linenos = line_numbers()
        raise FormatError(
            src,
            linenos[second],
            f"object_id {oid[second]} appears twice in frame {frame[second]} (first on line "
            f"{linenos[first]})",
        )
    cols: dict[str, Any] = dict(
        frame=frame, object_id=oid, object_type=otype, x=values[:, 3], y=values[:, 4]
    )
    if values.shape[1] == 10:
        cols.update(
            z=values[:, 5],
            length=values[:, 6],
            width=values[:, 7],
            height=values[:, 8],
            heading=values[:, 9],
        )
    return Tracks.from_columns(**cols, source=src)


GROUND_TRUTH_DIR = (
    "ground_truth"  # a run's exact tracks beside its observed ones: not the run's data
)


def check_writable(tracks: Tracks, path: str | os.PathLike[str], layout: str = "full") -> None:
    """Raise ``FormatError`` naming ``path`` if ``tracks`` hold a row that ``read_tracks`` would
    refuse.

    Writers call it before writing, so tpsim never writes a file its own validate rejects.
    """
    if len(tracks) == 0:
        raise FormatError(
            str(path), 0, "not written: no rows (an empty file is not a trajectory file)"
        )
    names = ("x", "y") if layout == "result" else _FLOAT_NAMES
    for name in names:
        col = getattr(tracks, name)
        bad = np.nonzero(~np.isfinite(col) | (np.abs(col) > MAX_ABS))[0]
        if len(bad):
            r = bad[0]
            raise FormatError(
                str(path),
                0,
                f"not written: row {r + 1} (frame {tracks.frame[r]}, object "
                f"{tracks.object_id[r]}) has {name} = "
                f"{col[r]:g}, not finite or beyond +-{MAX_ABS:g}",
            )
    for name in ("frame", "object_id"):
        col = getattr(tracks, name)
        if len(col) and (col.min() < 0 or col.max() > MAX_ID):
            raise FormatError(str(path), 0, f"not written: {name} outside 0..{MAX_ID}")


def find_track_files(path: str | os.PathLike[str]) -> list[Path]:
    """``path`` itself if it is a file, else the ``*.txt`` / ``*.txt.gz`` files under it, sorted by
    name.

    ``ground_truth/`` folders below ``path`` are skipped (they repeat an observed run's agents
    exactly); read one by naming it.
    """
    path = Path(path)
    if path.is_file():
        return [path]
    if not path.is_dir():
        if path.exists():  # a FIFO, a socket, a device: there, but nothing to read as a file
            raise FormatError(str(path), 0, "not a regular file or a folder")
        raise FormatError(str(path), 0, "no such file or folder")
    files = [
        p
        for p in path.rglob("*")
        if p.is_file()
        and (p.name.endswith(".txt") or p.name.endswith(".txt.gz"))
        and GROUND_TRUTH_DIR not in p.relative_to(path).parts[:-1]
    ]
    return sorted(files, key=lambda p: (p.name, str(p)))


def read_folder(path: str | os.PathLike[str]) -> list[Tracks]:
    """Read every trajectory file of ``find_track_files(path)``, in that order."""
    return [read_tracks(p) for p in find_track_files(path)]


def format_tracks(tracks: Tracks, layout: str = "full", decimals: int = 3) -> str:
    """The file text of ``tracks``: ``layout`` is ``"full"`` (10 columns) or ``"result"`` (5)."""
    if layout not in ("full", "result"):
        raise ValueError(f"layout must be 'full' or 'result', not {layout!r}")
    t = tracks.sorted()
    floats = (
        [t.x, t.y]
        if layout == "result"
        else [t.x, t.y, t.z, t.length, t.width, t.height, t.heading]
    )
    # Round once so that -0.000 never appears and the text is stable across platforms.
    floats = [np.round(c, decimals) + 0.0 for c in floats]
    cols = [
        t.frame.tolist(),
        t.object_id.tolist(),
        t.object_type.tolist(),
        *(c.tolist() for c in floats),
    ]
    row = (
        " ".join(["%d"] * 3 + [f"%.{int(decimals)}f"] * len(floats)) + "\n"
    )  # as str.format: repr rounding
    # one % per block of rows: the formatting runs in C, not once per value in Python
    out, block = [], 4096
    for lo in range(0, len(t), block):
        part = [v for r in zip(*(c[lo : lo + block] for c in cols), strict=True) for v in r]
        out.append((row * (len(part) // len(cols))) % tuple(part))
    return "".join(out)


def write_tracks(
    tracks: Tracks,
    path: str | os.PathLike[str],
    layout: str = "full",
    decimals: int = 3,
    *,
    overwrite: bool = True,
) -> Path:
    """Write ``tracks`` atomically (temporary file, then rename); ``.gz`` paths are gzipped.

    Floats are written with ``decimals`` places (1 mm by default, the real data's precision),
    so ``read_tracks(write_tracks(t))`` equals ``t`` rounded to that grid. Tracks that
    ``read_tracks`` would refuse (no row, non-finite or out-of-bound values) raise ``FormatError``;
    so does an existing ``path`` without ``overwrite``.
    """
    path = Path(path)
    check_writable(tracks, path, layout)
    try:
        path.parent.mkdir(parents=True, exist_ok=True)
    except (
        FileExistsError,
        NotADirectoryError,
    ):  # a part of the path is a file ("File exists" said nothing)
        blocker = next(p for p in (path.parent, *path.parent.parents) if p.exists())
        raise FormatError(
            str(path), 0, f"cannot create its folder: {blocker} is not a folder"
        ) from None
    data = format_tracks(tracks, layout, decimals).encode()
    if path.suffix == ".gz":
        data = gzip.compress(data, mtime=0)  # mtime=0: byte-identical output for identical input
    write_atomic(path, data, overwrite=overwrite)
    return path


def validate_paths(paths: Iterable[str | os.PathLike[str]]) -> tuple[int, list[FormatError]]:
    """Check every trajectory file under ``paths``; returns (files checked, errors found)."""
    errors: list[FormatError] = []
    count = 0
    for p in paths:
        try:
            files = find_track_files(p)
        except FormatError as exc:
            errors.append(exc)
            continue
        if not files:
            errors.append(
                FormatError(str(p), 0, "no trajectory files (*.txt, *.txt.gz) in this folder")
            )
        for f in files:
            count += 1
            try:
                read_tracks(f)
            except FormatError as exc:
                errors.append(exc)
    return count, errors
